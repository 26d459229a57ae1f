#pragma once
/// @file Strict reading of the YAML files people write (strategies, robot setups, scenes):
/// every value knows its key and its place in the file, every mapping refuses unknown and
/// duplicate keys, and every problem throws InputError with file, line, column, key and value.

#include <yaml-cpp/yaml.h>

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <initializer_list>
#include <string>
#include <string_view>
#include <vector>

#include "stratagem/core/error.h"
#include "stratagem/core/interval_union.h"
#include "stratagem/core/pose.h"

namespace stratagem::yaml_io {

/// A parsed file: its name as shown in messages, its folder (where relative paths in it
/// resolve) and its root node.
struct Document {
  std::string file;              ///< display name
  std::filesystem::path folder;  ///< folder of the file
  YAML::Node root;               ///< the parsed content (never null)
};

/// The largest YAML file read, bytes (64 MiB; the files people write are kilobytes).
inline constexpr std::uintmax_t kMaxYamlBytes = 64u << 20;
/// The most nodes a YAML document may have with its aliases expanded (each `*name` counts the
/// whole anchored node again): refuses alias bombs ("billion laughs") before any reader walks them.
inline constexpr std::size_t kMaxYamlNodes = 1'000'000;

/// Parses `file`; throws InputError for an unreadable or empty file, a YAML syntax error, a file
/// larger than kMaxYamlBytes and a document of more than kMaxYamlNodes nodes, aliases expanded.
/// `what` names the kind of file in messages ("strategy file", "scene file", ...).
Document parseFile(const std::filesystem::path& file, std::string_view what);

/// Parses `text` as parseFile parses a file's content; messages name `as_file`, and the
/// document's folder is its folder.
Document parseText(const std::string& text, const std::filesystem::path& as_file,
                   std::string_view what);

/// One value in a file with the key it stands under and where it is.
struct Field {
  const Document* document;  ///< the file it is in
  std::string key;           ///< the key it stands under (for messages)
  YAML::Node value;          ///< the value itself
  YAML::Mark fallback;       ///< the key's mark, used when the value has none of its own

  /// The root of a document, as a field with no key.
  static Field root(const Document& document) {
    return {&document, "", document.root, document.root.Mark()};
  }
  /// Where the value is (1-based line and column).
  SourceLocation where() const;
  /// The value as short flow-style text, for messages.
  std::string text() const;
  /// Throws InputError at this field with `problem`, its key and its value.
  [[noreturn]] void fail(const std::string& problem) const;
  /// Element i of this sequence, under the same key.
  Field element(std::size_t i) const { return {document, key, value[i], value[i].Mark()}; }
};

/// The fields of a mapping, checked against the keys it may hold (unknown and duplicate
/// keys throw at construction).
class MapReader {
 public:
  /// Reads `self`, which must be a mapping whose keys are all in `allowed`.
  MapReader(const Field& self, std::initializer_list<std::string_view> allowed);
  /// The field under key, or nullptr.
  const Field* find(std::string_view key) const;
  /// The field under key; throws InputError when it is missing.
  const Field& required(std::string_view key) const;
  /// All fields, in file order.
  const std::vector<Field>& fields() const { return fields_; }

 private:
  Field self_;
  std::vector<Field> fields_;
};

/// A non-empty string.
std::string readString(const Field& field);
/// A number (`.inf` and `-.inf` allowed; quoted numbers and NaN refused).
double readNumber(const Field& field);
/// An integer within [lo, hi].
long long readInteger(const Field& field, long long lo, long long hi);
/// true or false.
bool readBool(const Field& field);
/// Throws unless the field is a sequence; `what` describes the expected content.
void requireSequence(const Field& field, const std::string& what);

/// The elements of a sequence field, each read by `read(Field)`.
template <class Read>
auto readList(const Field& field, const std::string& what, Read read) {
  requireSequence(field, what);
  std::vector<decltype(read(field))> items;
  for (std::size_t i = 0; i < field.value.size(); ++i) items.push_back(read(field.element(i)));
  return items;
}

/// A list of numbers.
std::vector<double> readNumbers(const Field& field);
/// [lo, hi], in any order (check the order with requireOrdered and a message of your own).
Interval<double> readPair(const Field& field);
/// Throws `problem` at the field when i.lo > i.hi.
void requireOrdered(const Field& field, const Interval<double>& i, const std::string& problem);
/// [l, u] or [[l1, u1], [l2, u2], ...], each ordered.
TimeUnion readIntervals(const Field& field);
/// Exactly 3 numbers.
Eigen::Vector3d readVector3(const Field& field);
/// {xyz: [3], rpy_deg: [3]}, either optional: every coordinate within the workspace bound
/// (|x| <= kWorkspaceBoundMetres = 1000 m) and every angle within +-kMaxRpyDegrees (360); a
/// value beyond either (or infinite) throws InputError at that value.
Pose readPose(const Field& field);
/// A coordinate in metres within the workspace bound (|v| <= kWorkspaceBoundMetres).
double readCoordinate(const Field& field);
/// Whether `path` is a regular file; false, never an exception, for a path the system refuses
/// (a name too long, a loop of links): every loader asks this of paths taken from files.
bool isRegularFile(const std::filesystem::path& path) noexcept;
/// Whether `path` is a directory; false, never an exception, for a path the system refuses.
bool isDirectory(const std::filesystem::path& path) noexcept;

/// A path string, resolved against the document's folder when relative.
std::filesystem::path readPath(const Field& field);

}  // namespace stratagem::yaml_io
