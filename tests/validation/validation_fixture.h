#pragma once
// The bimanual robot in the kitchen, a small strategy whose constraints hold at the start
// configuration, and a stationary trajectory there.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>
#include <string>

#include "stratagem/robot/robot_model.h"
#include "stratagem/robot/scene.h"
#include "stratagem/strategy/strategy_graph.h"
#include "stratagem/validation/trajectory.h"

namespace stratagem::test {

/// Robot, scene, strategy and a valid stationary trajectory.
class ValidationFixture : public ::testing::Test {
 protected:
  ValidationFixture();

  /// The trajectory as FORMATS.md JSON.
  nlohmann::json toJson(const validation::Trajectory& trajectory) const;
  /// The configuration index of an active joint (fails the test, and gives 0, for another name).
  int index(const std::string& joint) const;

  robot::RobotModel robot_;
  robot::Scene scene_;
  Eigen::VectorXd start_;      ///< the scene's start configuration
  Eigen::Vector3d cup_start_;  ///< the Cup's world position at start_
  /// start -> mid ([0, 10] s, Cup position within 5 cm of its start) -> end ([0, 10] s);
  /// mid in the window [0, 5] with the Cup upright (10 degrees).
  strategy::StrategyGraph strategy_;
  /// Points at t = 0..4 s at start_; node times start 0, mid 2, end 4.
  validation::Trajectory trajectory_;
};

}  // namespace stratagem::test
