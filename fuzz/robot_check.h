#pragma once
/// @file What the robot harnesses do with a loaded robot: `stratagem robot check` without a
/// scene (forward kinematics at the start configuration, the self-collision model and a check).

#include "stratagem/robot/collision.h"
#include "stratagem/robot/kinematics.h"
#include "stratagem/robot/robot_model.h"
#include "stratagem/robot/scene.h"

namespace stratagem::fuzz {

/// Builds the collision model of `model` in an empty scene and checks its start configuration.
inline void checkRobot(const robot::RobotModel& model) {
  const robot::Scene empty;
  const robot::CollisionModel collision(model, empty);
  robot::RobotData robot_data(model);
  robot::forwardKinematics(model, robot_data, model.startConfiguration());
  robot::CollisionData collision_data(collision);
  robot::checkCollisions(collision, collision_data, robot_data);
}

}  // namespace stratagem::fuzz
