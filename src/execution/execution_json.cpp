#include "stratagem/execution/execution_json.h"

#include <mujoco/mujoco.h>

#include <cmath>
#include <nlohmann/json.hpp>

#include "stratagem/planning/trajectory_writer.h"

namespace stratagem::execution {
namespace {

using Json = nlohmann::ordered_json;

Json vector3(const Eigen::Vector3d& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json poseJson(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.rotation());
  return {{"xyz", vector3(pose.translation())}, {"quat_wxyz", {q.w(), q.x(), q.y(), q.z()}}};
}

Json values(const Eigen::VectorXd& v) { return std::vector<double>(v.data(), v.data() + v.size()); }

Json sampleJson(const ExecutedSample& s) {
  Json objects = Json::object(), sensors = Json::object();
  for (const auto& [name, pose] : s.objects) objects[name] = poseJson(pose);
  for (const auto& [name, w] : s.sensors) {
    sensors[name] = {{"force", vector3(w.force)}, {"torque", vector3(w.torque)}};
  }
  Json json{{"t", s.t}, {"q", values(s.q)}, {"q_ref", values(s.q_ref)}};
  if (!objects.empty()) json["objects"] = objects;
  if (!sensors.empty()) json["sensors"] = sensors;
  return json;
}

Json eventJson(const ExecutionEvent& e) {
  Json json{{"t", e.t}, {"kind", e.kind}};
  if (e.kind == "conditional_arc") {
    json["from"] = e.from;
    json["to"] = e.to;
    json["priority"] = e.priority;
  } else if (e.kind == "replan") {
    json["from_node"] = e.node;
    json["planning_s"] = e.planning_s;
    json["why"] = e.message;
  } else {
    json["node"] = e.node;
  }
  if (!e.object.empty()) json["object"] = e.object;
  if (e.kind == "failure") json["message"] = e.message;
  return json;
}

Json monitorJson(const MonitoredConstraint& m) {
  Json json = Json::object();
  if (m.where.rfind("arc ", 0) == 0) {
    std::string arc = m.where.substr(4);
    arc.replace(arc.find(" -> "), 4, "->");
    json["arc"] = arc;
  } else {
    json["node"] = m.where.substr(5);
  }
  json["constraint"] = m.constraint;
  json["what"] = m.what;
  json["min_margin"] = std::isfinite(m.min_margin) ? Json(m.min_margin) : Json(nullptr);
  json["violated_s"] = m.violated_s;
  json["samples"] = m.samples;
  return json;
}

/// Per object of the world placed elsewhere than in the plan's scene, the offset (world - plan).
Json perturbationJson(const WorldRecord& w) {
  Json json = Json::object();
  for (const robot::SceneObject& o : w.world.objects) {
    const robot::SceneObject* planned = w.plan_scene.findObject(o.name);
    if (planned == nullptr || planned->held_by) continue;
    const Eigen::Vector3d offset = o.pose.translation() - planned->pose.translation();
    if (offset.norm() > 0) json[o.name] = {{"xyz", vector3(offset)}};
  }
  return json;
}

}  // namespace

std::string executionJson(const Execution& execution, const std::string& strategy,
                          const robot::RobotModel& robot, const ExecutionOptions& options,
                          const WorldRecord& world) {
  Json samples = Json::array(), events = Json::array(), monitor = Json::array();
  for (const ExecutedSample& s : execution.samples) samples.push_back(sampleJson(s));
  for (const ExecutionEvent& e : execution.events) events.push_back(eventJson(e));
  for (const MonitoredConstraint& m : execution.monitor) monitor.push_back(monitorJson(m));
  Json world_json{{"perturbation", perturbationJson(world)}};
  if (world.seed) world_json["seed"] = *world.seed;
  const Json document{{"format", "stratagem.execution/1"},
                      {"strategy", strategy},
                      {"robot", robot.name()},
                      {"simulator",
                       {{"name", "mujoco"},
                        {"version", mj_versionString()},
                        {"timestep_s", options.sim.timestep_s},
                        {"control_rate_hz", options.sim.control_rate_hz},
                        {"grip", gripName(options.sim.grip)}}},
                      {"world", world_json},
                      {"joint_names", execution.joint_names},
                      {"samples", samples},
                      {"events", events},
                      {"monitor", monitor},
                      {"node_times", execution.node_times},
                      {"outcome",
                       {{"success", execution.outcome.success},
                        {"reached", execution.outcome.reached},
                        {"message", execution.outcome.message}}},
                      {"wall_s", execution.wall_s}};
  return document.dump(1) + "\n";
}

std::string executedTrajectoryJson(const Execution& execution, const std::string& strategy,
                                   const robot::RobotModel& robot) {
  planning::TimedPath path;
  for (const ExecutedSample& s : execution.samples) {
    if (!path.times.empty() && s.t <= path.times.back()) continue;
    path.times.push_back(s.t);
    path.configurations.push_back(s.q);
    path.objects.push_back(s.objects);
  }
  path.node_times = execution.node_times;
  return planning::trajectoryJson(path, strategy, robot, {"executed", 0, {}});
}

}  // namespace stratagem::execution
