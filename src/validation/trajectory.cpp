#include "stratagem/validation/trajectory.h"

#include "stratagem/validation/json_reading.h"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "stratagem/core/error.h"
#include "stratagem/core/file_input.h"
#include "stratagem/core/pose.h"

namespace stratagem::validation {
namespace {

using Json = JsonFile::Json;

std::vector<TrajectoryPoint> readPoints(const Json& root, int dof, const JsonFile& in) {
  const Json& points = in.member(root, "points", "", Json::value_t::array);
  if (points.empty()) in.fail("expected at least one point", "points");
  std::vector<TrajectoryPoint> result;
  for (std::size_t i = 0; i < points.size(); ++i) {
    const std::string key = "points[" + std::to_string(i) + "]";
    result.push_back(in.point(points[i], key, dof));
    if (i > 0 && !(result[i].t > result[i - 1].t))
      in.fail("times must strictly increase", key + ".t");
  }
  return result;
}

}  // namespace

Json JsonFile::parse(const std::string& text, const std::string& format) const {
  Json root;
  try {
    root = Json::parse(text);
  } catch (const Json::exception& e) {  // parse_error, and out_of_range for a number overflow
    fail(std::string("invalid JSON: ") + e.what(), "");
  }
  if (!root.is_object()) fail("expected a JSON object", "");
  if (member(root, "format", "", Json::value_t::string).get<std::string>() != format)
    fail("expected \"" + format + "\"", "format");
  return root;
}

void JsonFile::fail(const std::string& problem, const std::string& key) const {
  throw InputError(SourceLocation{file_, 0, 0}, problem, key);
}

const Json& JsonFile::member(const Json& object, const std::string& name, const std::string& path,
                             Json::value_t type) const {
  const std::string key = path.empty() ? name : path + "." + name;
  const auto it = object.find(name);
  if (it == object.end()) fail("missing member", key);
  const bool number = type == Json::value_t::number_float && it->is_number();
  if (!number && it->type() != type) fail(std::string("expected ") + Json(type).type_name(), key);
  return *it;
}

double JsonFile::number(const Json& value, const std::string& key) const {
  if (!value.is_number()) fail("expected a number", key);
  const double v = value.get<double>();
  // JSON has no infinities, but a literal such as 1e999 overflows to one.
  if (!std::isfinite(v)) fail("expected a finite number", key);
  return v;
}

std::vector<double> JsonFile::numbers(const Json& value, const std::string& name, std::size_t size,
                                      const std::string& key) const {
  const Json& array = member(value, name, key, Json::value_t::array);
  if (array.size() != size) fail("expected " + std::to_string(size) + " numbers", key + "." + name);
  std::vector<double> result;
  for (std::size_t i = 0; i < size; ++i)
    result.push_back(number(array[i], key + "." + name + "[" + std::to_string(i) + "]"));
  return result;
}

Eigen::Isometry3d JsonFile::pose(const Json& value, const std::string& key) const {
  if (!value.is_object()) fail("expected an object with xyz and quat_wxyz", key);
  const std::vector<double> xyz = numbers(value, "xyz", 3, key);
  for (std::size_t i = 0; i < 3; ++i) {
    if (!(std::abs(xyz[i]) <= kWorkspaceBoundMetres))
      fail("coordinate beyond the workspace bound (at most 1000 m from the origin per axis)",
           key + ".xyz[" + std::to_string(i) + "]");
  }
  const std::vector<double> wxyz = numbers(value, "quat_wxyz", 4, key);
  Eigen::Quaterniond rotation(wxyz[0], wxyz[1], wxyz[2], wxyz[3]);
  if (!(rotation.norm() > 1e-9)) fail("a quaternion of norm 0", key + ".quat_wxyz");
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = rotation.normalized().toRotationMatrix();
  pose.translation() = Eigen::Vector3d(xyz[0], xyz[1], xyz[2]);
  return pose;
}

std::string JsonFile::optionalString(const Json& root, const std::string& name) const {
  const auto it = root.find(name);
  if (it == root.end()) return {};
  if (!it->is_string()) fail("expected a string", name);
  return it->get<std::string>();
}

std::vector<std::string> JsonFile::jointNames(const Json& root,
                                              const robot::RobotModel& robot) const {
  const Json& names = member(root, "joint_names", "", Json::value_t::array);
  const std::vector<std::string> expected = robot.jointNames();
  std::vector<std::string> result;
  for (std::size_t i = 0; i < names.size(); ++i) {
    const std::string key = "joint_names[" + std::to_string(i) + "]";
    if (!names[i].is_string()) fail("expected a string", key);
    result.push_back(names[i].get<std::string>());
    if (i >= expected.size())
      fail("robot has only " + std::to_string(expected.size()) + " joints", key);
    if (result.back() != expected[i])
      fail("joint '" + result.back() + "' differs from the robot's '" + expected[i] + "'", key);
  }
  if (result.size() != expected.size())
    fail("missing joint '" + expected[result.size()] + "'", "joint_names");
  return result;
}

TrajectoryPoint JsonFile::point(const Json& value, const std::string& key, int dof) const {
  if (!value.is_object()) fail("expected an object", key);
  TrajectoryPoint point;
  point.t = number(member(value, "t", key, Json::value_t::number_float), key + ".t");
  const Json& q = member(value, "q", key, Json::value_t::array);
  if (static_cast<int>(q.size()) != dof)
    fail("expected " + std::to_string(dof) + " values, got " + std::to_string(q.size()),
         key + ".q");
  point.q.resize(dof);
  for (int j = 0; j < dof; ++j) point.q[j] = number(q[j], key + ".q[" + std::to_string(j) + "]");
  if (const auto objects = value.find("objects"); objects != value.end()) {
    if (!objects->is_object()) fail("expected an object", key + ".objects");
    for (const auto& [name, pose_json] : objects->items())
      point.objects[name] = pose(pose_json, key + ".objects." + name);
  }
  return point;
}

std::map<std::string, double> JsonFile::nodeTimes(const Json& root) const {
  const Json& times = member(root, "node_times", "", Json::value_t::object);
  std::map<std::string, double> result;
  for (const auto& [id, value] : times.items()) result[id] = number(value, "node_times." + id);
  return result;
}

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
  const JsonFile in(file);
  const Json root = in.parse(text, "stratagem.trajectory/1");
  Trajectory trajectory;
  trajectory.strategy = in.optionalString(root, "strategy");
  trajectory.robot = in.optionalString(root, "robot");
  trajectory.joint_names = in.jointNames(root, robot);
  trajectory.points = readPoints(root, robot.dof(), in);
  trajectory.node_times = in.nodeTimes(root);
  return trajectory;
}

Trajectory loadTrajectory(const std::filesystem::path& file, const robot::RobotModel& robot) {
  return parseTrajectory(readFileText(file, "trajectory file", kMaxTrajectoryBytes), file.string(),
                         robot);
}

}  // namespace stratagem::validation
