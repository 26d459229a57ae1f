#pragma once
/// @file Strict reading of the project's JSON files (trajectory, execution): every problem an
/// InputError at the file, with the JSON path of the value as key ("points[3].q[2]").

#include <Eigen/Geometry>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stratagem/robot/robot_model.h"
#include "stratagem/validation/trajectory.h"

namespace stratagem::validation {

/// The values of one JSON file, read strictly.
class JsonFile {
 public:
  using Json = nlohmann::json;  ///< the JSON value type read

  /// Reads values of `file` (its name, for errors).
  explicit JsonFile(std::string file) : file_(std::move(file)) {}

  /// Parses `text` as one JSON object whose `format` is `format`. InputError for malformed JSON
  /// (a number too large for a double included), another root, or another format.
  Json parse(const std::string& text, const std::string& format) const;
  /// Throws the InputError of `problem` at `key` of the file.
  [[noreturn]] void fail(const std::string& problem, const std::string& key) const;
  /// The member `name` of `object` (at `path`, "" for the root), of `type` (number_float takes
  /// any number). InputError when missing or of another type.
  const Json& member(const Json& object, const std::string& name, const std::string& path,
                     Json::value_t type) const;
  /// A finite number; InputError otherwise.
  double number(const Json& value, const std::string& key) const;
  /// The array `name` of `value` (at `key`) of exactly `size` finite numbers.
  std::vector<double> numbers(const Json& value, const std::string& name, std::size_t size,
                              const std::string& key) const;
  /// A pose {"xyz": [3] within kWorkspaceBoundMetres, "quat_wxyz": [4] of positive norm},
  /// the quaternion normalised.
  Eigen::Isometry3d pose(const Json& value, const std::string& key) const;
  /// The string member `name` of the root, or "" when it has none.
  std::string optionalString(const Json& root, const std::string& name) const;
  /// `joint_names`: exactly robot.jointNames(), in order.
  std::vector<std::string> jointNames(const Json& root, const robot::RobotModel& robot) const;
  /// A point {"t", "q": [dof], optional "objects": {NAME: pose}} (other members are ignored).
  TrajectoryPoint point(const Json& value, const std::string& key, int dof) const;
  /// `node_times`: node id -> finite seconds.
  std::map<std::string, double> nodeTimes(const Json& root) const;

 private:
  std::string file_;
};

}  // namespace stratagem::validation
