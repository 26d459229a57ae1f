#include "planning_support.h"

#include "stratagem/strategy/hierarchy.h"
#include "stratagem/strategy/strategy_io.h"
#include "stratagem/validation/validator.h"

namespace stratagem::test {
namespace {

std::filesystem::path inSource(const std::string& path) {
  return std::filesystem::path(STRATAGEM_SOURCE_DIR) / path;
}

}  // namespace

PlanningData::PlanningData(const std::string& strategy, const std::string& robot_file,
                           const std::string& scene_file)
    : loaded(strategy::loadStrategy(inSource(strategy))),
      expanded(strategy::expandHierarchy(loaded)),
      robot(robot::RobotModel::load(robot_file.empty() ? loaded.robot : inSource(robot_file))),
      scene(robot::loadScene(scene_file.empty() ? loaded.scene : inSource(scene_file))),
      start(robot::startConfiguration(robot, scene)) {}

validation::Trajectory toTrajectory(const planning::TimedPath& path, const PlanningData& data) {
  validation::Trajectory trajectory;
  trajectory.strategy = data.loaded.name;
  trajectory.robot = data.robot.name();
  trajectory.joint_names = data.robot.jointNames();
  for (std::size_t i = 0; i < path.times.size(); ++i) {
    trajectory.points.push_back(
        {path.times[i], path.configurations[i],
         i < path.objects.size() ? path.objects[i] : std::map<std::string, Eigen::Isometry3d>{}});
  }
  trajectory.node_times = path.node_times;
  return trajectory;
}

::testing::AssertionResult passesValidator(const planning::TimedPath& path,
                                           const PlanningData& data) {
  const auto report =
      validation::validate(data.expanded, data.robot, data.scene, toTrajectory(path, data));
  if (report.valid()) return ::testing::AssertionSuccess();
  const auto& v = *report.violation;
  return ::testing::AssertionFailure()
         << validation::toString(v.kind) << " at t = " << v.time << " s, " << v.where << ": "
         << v.what << " (by " << v.amount << ")";
}

}  // namespace stratagem::test
