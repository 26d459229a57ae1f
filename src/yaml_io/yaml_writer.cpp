#include "stratagem/yaml_io/yaml_writer.h"

#include <charconv>
#include <cmath>

#include "stratagem/core/error.h"

namespace stratagem::yaml_io {

std::string numberText(double value) {
  if (std::isnan(value)) throw UsageError("numberText: NaN has no YAML form here");
  if (std::isinf(value)) return value > 0 ? ".inf" : "-.inf";
  char buffer[32];
  const auto result = std::to_chars(buffer, buffer + sizeof buffer, value);
  return std::string(buffer, result.ptr);
}

void emitNumber(YAML::Emitter& out, double value) { out << numberText(value); }

void emitNumbers(YAML::Emitter& out, const std::vector<double>& values) {
  out << YAML::Flow << YAML::BeginSeq;
  for (const double value : values) emitNumber(out, value);
  out << YAML::EndSeq;
}

void emitPair(YAML::Emitter& out, const Interval<double>& interval) {
  emitNumbers(out, {interval.lo, interval.hi});
}

void emitPose(YAML::Emitter& out, const Pose& pose) {
  out << YAML::Flow << YAML::BeginMap;
  if (!pose.xyz.isZero()) {
    out << YAML::Key << "xyz" << YAML::Value;
    emitNumbers(out, {pose.xyz.x(), pose.xyz.y(), pose.xyz.z()});
  }
  if (!pose.rpy_deg.isZero()) {
    out << YAML::Key << "rpy_deg" << YAML::Value;
    emitNumbers(out, {pose.rpy_deg.x(), pose.rpy_deg.y(), pose.rpy_deg.z()});
  }
  out << YAML::EndMap;
}

std::string pathText(const std::filesystem::path& path, const std::filesystem::path& folder) {
  if (folder.empty()) return path.string();
  const std::filesystem::path target = std::filesystem::absolute(path).lexically_normal();
  std::filesystem::path base = std::filesystem::absolute(folder).lexically_normal();
  if (!base.has_filename()) base = base.parent_path();  // "dir/" normalises with a trailing "/"
  const std::filesystem::path relative = target.lexically_relative(base);
  return relative.empty() ? target.string() : relative.string();
}

}  // namespace stratagem::yaml_io
