#include "stratagem/planning/trajectory_writer.h"
#include "stratagem/core/file_output.h"

#include <fstream>
#include <nlohmann/json.hpp>

#include "stratagem/core/error.h"

namespace stratagem::planning {

std::string trajectoryJson(const TimedPath& path, const std::string& strategy,
                           const robot::RobotModel& robot, const PlannerRecord& planner) {
  using Json = nlohmann::ordered_json;
  Json points = Json::array();
  for (std::size_t i = 0; i < path.times.size(); ++i) {
    const Eigen::VectorXd& q = path.configurations[i];
    points.push_back(
        {{"t", path.times[i]}, {"q", std::vector<double>(q.data(), q.data() + q.size())}});
    if (i < path.objects.size() && !path.objects[i].empty()) {
      Json objects = Json::object();
      for (const auto& [name, pose] : path.objects[i]) {
        const Eigen::Vector3d xyz = pose.translation();
        const Eigen::Quaterniond r(pose.linear());
        objects[name] = {{"xyz", {xyz.x(), xyz.y(), xyz.z()}},
                         {"quat_wxyz", {r.w(), r.x(), r.y(), r.z()}}};
      }
      points.back()["objects"] = objects;
    }
  }
  Json node_times = Json::object();
  for (const auto& [id, t] : path.node_times) node_times[id] = t;
  const Json document{{"format", "stratagem.trajectory/1"},
                      {"strategy", strategy},
                      {"robot", robot.name()},
                      {"joint_names", robot.jointNames()},
                      {"points", points},
                      {"node_times", node_times},
                      {"planner",
                       {{"name", planner.name},
                        {"seed", planner.seed},
                        {"time_s", planner.stats.time_s},
                        {"iterations", planner.stats.iterations},
                        {"tree_nodes", planner.stats.tree_nodes}}}};
  return document.dump(1) + "\n";
}

void writeTrajectory(const std::filesystem::path& file, const TimedPath& path,
                     const std::string& strategy, const robot::RobotModel& robot,
                     const PlannerRecord& planner) {
  writeFileAtomically(file, trajectoryJson(path, strategy, robot, planner));
}

}  // namespace stratagem::planning
