#include "stratagem/yaml_io/yaml_reader.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <sstream>

namespace stratagem::yaml_io {

namespace fs = std::filesystem;

namespace {

/// Sets the flow style on the node and everything in it.
void setFlowStyle(YAML::Node node) {
  node.SetStyle(YAML::EmitterStyle::Flow);
  for (auto it = node.begin(); it != node.end(); ++it) {
    if (node.IsMap()) {
      setFlowStyle(it->second);
    } else {
      setFlowStyle(*it);
    }
  }
}

SourceLocation locate(const Document& document, const YAML::Mark& mark) {
  if (mark.line < 0) return {document.file};
  return {document.file, mark.line + 1, mark.column + 1};
}

bool isQuoted(const YAML::Node& node) { return node.IsScalar() && node.Tag() == "!"; }

/// Throws InputError when `root`, its aliases expanded (every visit of a node counts, as every
/// reader of the document would make it), has more than kMaxYamlNodes nodes. Iterative, so a
/// deep document does not exhaust the stack; stops counting at the limit, so an alias bomb
/// ("billion laughs") or an alias cycle costs at most kMaxYamlNodes steps.
void requireBoundedExpansion(const YAML::Node& root, const std::string& file) {
  std::vector<YAML::Node> pending{root};
  std::size_t visited = 0;
  while (!pending.empty()) {
    const YAML::Node node = pending.back();
    pending.pop_back();
    if (++visited > kMaxYamlNodes) {
      const YAML::Mark mark = node.Mark();
      throw InputError({file, mark.line + 1, mark.column + 1},
                       "document too large: at most " + std::to_string(kMaxYamlNodes) +
                           " YAML nodes, aliases (*name) expanded, are read");
    }
    if (node.IsMap()) {
      for (auto it = node.begin(); it != node.end(); ++it) {
        pending.push_back(it->first);
        pending.push_back(it->second);
      }
    } else if (node.IsSequence()) {
      for (auto it = node.begin(); it != node.end(); ++it) pending.push_back(*it);
    }
  }
}

}  // namespace

Document parseFile(const fs::path& file, std::string_view what) {
  std::ifstream in(file);
  if (!in || isDirectory(file)) {
    throw InputError({file.string()}, "cannot read " + std::string(what));
  }
  std::error_code error;
  const std::uintmax_t bytes = fs::file_size(file, error);
  if (!error && bytes > kMaxYamlBytes) {
    throw InputError({file.string()}, std::string(what) + " too large: " + std::to_string(bytes) +
                                          " bytes, at most " + std::to_string(kMaxYamlBytes) +
                                          " (64 MiB) are read");
  }
  std::stringstream text;
  text << in.rdbuf();
  return parseText(text.str(), file, what);
}

Document parseText(const std::string& text, const fs::path& as_file, std::string_view what) {
  if (text.size() > kMaxYamlBytes) {  // a pipe or special file that has no size
    throw InputError({as_file.string()}, std::string(what) + " too large: at most " +
                                             std::to_string(kMaxYamlBytes) + " bytes (64 MiB)");
  }
  try {
    YAML::Node root = YAML::Load(text);
    if (root.IsNull()) throw InputError({as_file.string(), 1, 1}, "empty " + std::string(what));
    requireBoundedExpansion(root, as_file.string());
    return {as_file.string(), as_file.parent_path(), root};
  } catch (const YAML::Exception& e) {
    throw InputError({as_file.string(), e.mark.line + 1, e.mark.column + 1},
                     "YAML syntax error: " + e.msg);
  }
}

SourceLocation Field::where() const {
  return locate(*document, value.IsNull() ? fallback : value.Mark());
}

std::string Field::text() const {
  if (value.IsNull()) return {};
  if (value.IsScalar()) return value.Scalar();
  YAML::Node flow_copy = YAML::Clone(value);
  setFlowStyle(flow_copy);
  YAML::Emitter out;
  out << flow_copy;
  const std::string flow = out.c_str();
  return flow.size() <= 80 ? flow : flow.substr(0, 77) + "...";
}

void Field::fail(const std::string& problem) const {
  throw InputError(where(), problem, key, text());
}

MapReader::MapReader(const Field& self, std::initializer_list<std::string_view> allowed)
    : self_(self) {
  if (!self.value.IsMap()) self.fail("expected a mapping");
  for (auto it = self.value.begin(); it != self.value.end(); ++it) {
    const SourceLocation at_key = locate(*self.document, it->first.Mark());
    if (!it->first.IsScalar()) {
      Field{self.document, "", it->first, it->first.Mark()}.fail("a key must be a plain string");
    }
    Field field{self.document, it->first.Scalar(), it->second, it->first.Mark()};
    if (std::find(allowed.begin(), allowed.end(), field.key) == allowed.end()) {
      throw InputError(at_key, "unknown key", field.key, field.text());
    }
    if (find(field.key)) throw InputError(at_key, "duplicate key", field.key, field.text());
    fields_.push_back(std::move(field));
  }
}

const Field* MapReader::find(std::string_view key) const {
  const auto it =
      std::find_if(fields_.begin(), fields_.end(), [&](const Field& f) { return f.key == key; });
  return it == fields_.end() ? nullptr : &*it;
}

const Field& MapReader::required(std::string_view key) const {
  const Field* field = find(key);
  if (!field) throw InputError(self_.where(), "missing required key", std::string(key));
  return *field;
}

std::string readString(const Field& field) {
  if (!field.value.IsScalar() || field.value.Scalar().empty()) field.fail("expected a string");
  return field.value.Scalar();
}

double readNumber(const Field& field) {
  double v = 0;
  if (!field.value.IsScalar() || isQuoted(field.value) ||
      !YAML::convert<double>::decode(field.value, v) || std::isnan(v)) {
    field.fail("expected a number");
  }
  return v;
}

long long readInteger(const Field& field, long long lo, long long hi) {
  long long value = 0;
  if (!field.value.IsScalar() || isQuoted(field.value) ||
      !YAML::convert<long long>::decode(field.value, value)) {
    field.fail("expected an integer");
  }
  if (value < lo || value > hi) {
    field.fail("integer out of range [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
  return value;
}

bool readBool(const Field& field) {
  bool value = false;
  if (!field.value.IsScalar() || isQuoted(field.value) ||
      !YAML::convert<bool>::decode(field.value, value)) {
    field.fail("expected true or false");
  }
  return value;
}

void requireSequence(const Field& field, const std::string& what) {
  if (!field.value.IsSequence()) field.fail("expected " + what);
}

std::vector<double> readNumbers(const Field& field) {
  return readList(field, "a list of numbers", readNumber);
}

Interval<double> readPair(const Field& field) {
  requireSequence(field, "[lower, upper]");
  if (field.value.size() != 2) field.fail("expected [lower, upper]");
  return {readNumber(field.element(0)), readNumber(field.element(1))};
}

void requireOrdered(const Field& field, const Interval<double>& i, const std::string& problem) {
  if (i.lo > i.hi) field.fail(problem);
}

TimeUnion readIntervals(const Field& field) {
  requireSequence(field, "[l, u] or a list of [l, u]");
  if (field.value.size() == 0) field.fail("expected [l, u] or a list of [l, u]");
  std::vector<Field> items{field};
  if (field.value[0].IsSequence()) {
    items.clear();
    for (std::size_t i = 0; i < field.value.size(); ++i) items.push_back(field.element(i));
  }
  std::vector<Interval<double>> intervals;
  for (const Field& item : items) {
    intervals.push_back(readPair(item));
    requireOrdered(item, intervals.back(), "reversed interval (lower bound exceeds upper)");
  }
  return TimeUnion::fromIntervals(std::move(intervals));
}

Eigen::Vector3d readVector3(const Field& field) {
  const std::vector<double> v = readNumbers(field);
  if (v.size() != 3) field.fail("expected 3 values");
  return {v[0], v[1], v[2]};
}

double readCoordinate(const Field& field) {
  const double v = readNumber(field);
  if (!(std::abs(v) <= kWorkspaceBoundMetres)) {
    field.fail("coordinate beyond the workspace bound (at most 1000 m from the origin per axis)");
  }
  return v;
}

Pose readPose(const Field& field) {
  const MapReader map(field, {"xyz", "rpy_deg"});
  Pose pose;
  if (const Field* xyz = map.find("xyz")) {
    pose.xyz = readVector3(*xyz);
    for (std::size_t i = 0; i < 3; ++i) readCoordinate(xyz->element(i));
  }
  if (const Field* rpy = map.find("rpy_deg")) {
    pose.rpy_deg = readVector3(*rpy);
    for (std::size_t i = 0; i < 3; ++i) {
      if (!(std::abs(pose.rpy_deg[static_cast<Eigen::Index>(i)]) <= kMaxRpyDegrees)) {
        rpy->element(i).fail("angle outside [-360, 360] degrees");
      }
    }
  }
  return pose;
}

bool isRegularFile(const fs::path& path) noexcept {
  std::error_code error;
  return fs::is_regular_file(path, error);
}

bool isDirectory(const fs::path& path) noexcept {
  std::error_code error;
  return fs::is_directory(path, error);
}

fs::path readPath(const Field& field) {
  const fs::path written(readString(field));
  return written.is_absolute() ? written : (field.document->folder / written).lexically_normal();
}

}  // namespace stratagem::yaml_io
