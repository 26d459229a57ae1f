#pragma once
// Loading a strategy with its default robot and scene for the planning tests, and checking a
// plan with the independent validator.
#include <gtest/gtest.h>

#include <Eigen/Core>
#include <filesystem>
#include <string>

#include "stratagem/planning/planner.h"
#include "stratagem/robot/robot_model.h"
#include "stratagem/robot/scene.h"
#include "stratagem/strategy/strategy_graph.h"
#include "stratagem/validation/trajectory.h"

namespace stratagem::test {

/// A strategy (relative to the source tree), expanded, with its robot, scene and start.
struct PlanningData {
  /// Loads `strategy` and the robot and scene it names (or the given ones, relative to the
  /// source tree).
  explicit PlanningData(const std::string& strategy, const std::string& robot = "",
                        const std::string& scene = "");
  strategy::StrategyGraph loaded;    ///< as loaded
  strategy::StrategyGraph expanded;  ///< sub-strategies inlined
  robot::RobotModel robot;           ///< the robot
  robot::Scene scene;                ///< the scene
  Eigen::VectorXd start;             ///< the scene's start configuration
};

/// The plan as a trajectory of the validation module (times in seconds).
validation::Trajectory toTrajectory(const planning::TimedPath& path, const PlanningData& data);

/// Runs the independent validator on a solved plan's path; a failure names the violation.
::testing::AssertionResult passesValidator(const planning::TimedPath& path,
                                           const PlanningData& data);

}  // namespace stratagem::test
