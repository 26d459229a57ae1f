#include "stratagem/validation/trajectory.h"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>

#include "stratagem/core/error.h"
#include "stratagem/core/pose.h"

namespace stratagem::validation {
namespace {

using Json = nlohmann::json;

/// Throws the InputError of `problem` at `key` of the file.
[[noreturn]] void fail(const std::string& file, const std::string& problem,
                       const std::string& key) {
  throw InputError(SourceLocation{file, 0, 0}, problem, key);
}

/// The member `name` of `object`; InputError when missing or not of the wanted kind.
const Json& member(const Json& object, const std::string& name, const std::string& path,
                   Json::value_t type, const std::string& file) {
  const std::string key = path.empty() ? name : path + "." + name;
  const auto it = object.find(name);
  if (it == object.end()) fail(file, "missing member", key);
  const bool number = type == Json::value_t::number_float && it->is_number();
  if (!number && it->type() != type)
    fail(file, std::string("expected ") + Json(type).type_name(), key);
  return *it;
}

/// A finite number (JSON has no infinities, but a literal such as 1e999 overflows to one).
double number(const Json& value, const std::string& key, const std::string& file) {
  if (!value.is_number()) fail(file, "expected a number", key);
  const double v = value.get<double>();
  if (!std::isfinite(v)) fail(file, "expected a finite number", key);
  return v;
}

std::vector<std::string> readJointNames(const Json& root, const robot::RobotModel& robot,
                                        const std::string& file) {
  const Json& names = member(root, "joint_names", "", Json::value_t::array, file);
  const std::vector<std::string> expected = robot.jointNames();
  std::vector<std::string> result;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string key = "joint_names[" + std::to_string(i) + "]";
    if (!names[i].is_string()) fail(file, "expected a string", key);
    result.push_back(names[i].get<std::string>());
    if (i >= expected.size())
      fail(file, "robot has only " + std::to_string(expected.size()) + " joints", key);
    if (result.back() != expected[i])
      fail(file, "joint '" + result.back() + "' differs from the robot's '" + expected[i] + "'",
           key);
  }
  if (result.size() != expected.size())
    fail(file, "missing joint '" + expected[result.size()] + "'", "joint_names");
  return result;
}

/// `size` finite numbers of the array `name` of `value`.
std::vector<double> readVector(const Json& value, const std::string& name, std::size_t size,
                               const std::string& key, const std::string& file) {
  const Json& array = member(value, name, key, Json::value_t::array, file);
  if (array.size() != size)
    fail(file, "expected " + std::to_string(size) + " numbers", key + "." + name);
  std::vector<double> numbers;
  for (std::size_t i = 0; i < size; ++i) {
    numbers.push_back(number(array[i], key + "." + name + "[" + std::to_string(i) + "]", file));
    if (!std::isfinite(numbers.back()))
      fail(file, "expected a finite number", key + "." + name + "[" + std::to_string(i) + "]");
  }
  return numbers;
}

/// A pose {"xyz": [3], "quat_wxyz": [4]} (the quaternion normalised).
Eigen::Isometry3d readPose(const Json& value, const std::string& key, const std::string& file) {
  if (!value.is_object()) fail(file, "expected an object with xyz and quat_wxyz", key);
  const std::vector<double> xyz = readVector(value, "xyz", 3, key, file);
  for (std::size_t i = 0; i < 3; ++i) {
    if (!(std::abs(xyz[i]) <= kWorkspaceBoundMetres))
      fail(file, "coordinate beyond the workspace bound (at most 1000 m from the origin per axis)",
           key + ".xyz[" + std::to_string(i) + "]");
  }
  const std::vector<double> wxyz = readVector(value, "quat_wxyz", 4, key, file);
  Eigen::Quaterniond rotation(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
  if (!(rotation.norm() > 1e-9)) fail(file, "a quaternion of norm 0", key + ".quat_wxyz");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rotation.normalized().toRotationMatrix();
  pose.translation() = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
  return pose;
}

TrajectoryPoint readPoint(const Json& value, const std::string& key, int dof,
                          const std::string& file) {
  if (!value.is_object()) fail(file, "expected an object", key);
  TrajectoryPoint point;
  point.t = number(member(value, "t", key, Json::value_t::number_float, file), key + ".t", file);
  const Json& q = member(value, "q", key, Json::value_t::array, file);
  if (static_cast<int>(q.size()) != dof)
    fail(file, "expected " + std::to_string(dof) + " values, got " + std::to_string(q.size()),
         key + ".q");
  point.q.resize(dof);
  for (int j = 0; j < dof; ++j)
    point.q[j] = number(q[j], key + ".q[" + std::to_string(j) + "]", file);
  if (const auto objects = value.find("objects"); objects != value.end()) {
    if (!objects->is_object()) fail(file, "expected an object", key + ".objects");
    for (const auto& [name, pose] : objects->items()) {
      point.objects[name] = readPose(pose, key + ".objects." + name, file);
    }
  }
  return point;
}

std::vector<TrajectoryPoint> readPoints(const Json& root, int dof, const std::string& file) {
  const Json& points = member(root, "points", "", Json::value_t::array, file);
  if (points.empty()) fail(file, "expected at least one point", "points");
  std::vector<TrajectoryPoint> result;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string key = "points[" + std::to_string(i) + "]";
    result.push_back(readPoint(points[i], key, dof, file));
    if (i > 0 && !(result[i].t > result[i - 1].t))
      fail(file, "times must strictly increase", key + ".t");
  }
  return result;
}

std::map<std::string, double> readNodeTimes(const Json& root, const std::string& file) {
  const Json& times = member(root, "node_times", "", Json::value_t::object, file);
  std::map<std::string, double> result;
  for (const auto& [id, value] : times.items())
    result[id] = number(value, "node_times." + id, file);
  return result;
}

std::string optionalString(const Json& root, const std::string& name, const std::string& file) {
  const auto it = root.find(name);
  if (it == root.end()) return {};
  if (!it->is_string()) fail(file, "expected a string", name);
  return it->get<std::string>();
}

}  // namespace

Eigen::VectorXd Trajectory::at(double t) const {
  if (t <= points.front().t) return points.front().q;
  if (t >= points.back().t) return points.back().q;
  const auto next = std::upper_bound(points.begin(), points.end(), t,
                                     [](double v, const TrajectoryPoint& p) { return v < p.t; });
  const auto& b = *next;
  const auto& a = *(next - 1);
  const double s = (t - a.t) / (b.t - a.t);
  return a.q + s * (b.q - a.q);
}

Trajectory parseTrajectory(const std::string& text, const std::string& file,
                           const robot::RobotModel& robot) {
  Json root;
  try {
    root = Json::parse(text);
  } catch (const Json::exception& e) {  // parse_error, and out_of_range for a number overflow
    fail(file, std::string("invalid JSON: ") + e.what(), "");
  }
  if (!root.is_object()) fail(file, "expected a JSON object", "");
  const Json& format = member(root, "format", "", Json::value_t::string, file);
  if (format.get<std::string>() != "stratagem.trajectory/1")
    fail(file, "expected \"stratagem.trajectory/1\"", "format");
  Trajectory trajectory;
  trajectory.strategy = optionalString(root, "strategy", file);
  trajectory.robot = optionalString(root, "robot", file);
  trajectory.joint_names = readJointNames(root, robot, file);
  trajectory.points = readPoints(root, robot.dof(), file);
  trajectory.node_times = readNodeTimes(root, file);
  return trajectory;
}

Trajectory loadTrajectory(const std::filesystem::path& file, const robot::RobotModel& robot) {
  std::ifstream in(file);
  if (!in) fail(file.string(), "cannot read the file", "");
  std::error_code error;
  if (const auto bytes = std::filesystem::file_size(file, error);
      !error && bytes > kMaxTrajectoryBytes)
    fail(file.string(),
         "file too large: " + std::to_string(bytes) + " bytes, at most " +
             std::to_string(kMaxTrajectoryBytes) + " (256 MiB) are read",
         "");
  std::ostringstream text;
  text << in.rdbuf();
  return parseTrajectory(text.str(), file.string(), robot);
}

}  // namespace stratagem::validation
