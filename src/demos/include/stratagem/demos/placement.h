#pragma once
/// @file Varied object placement: a scene whose fixed objects are moved a little on their
/// support, for demonstrations in varied scenes and for "new scenes" in evaluation.

#include "stratagem/core/rng.h"
#include "stratagem/robot/robot_model.h"
#include "stratagem/robot/scene.h"
#include "stratagem/strategy/strategy_graph.h"

#include <string>
#include <vector>

namespace stratagem::demos {

/// Largest yaw turn of a placed object by default, degrees.
inline constexpr double kDefaultPlacementYawDeg = 10.0;

/// Fixed objects placed within a wider square than the jitter: the objects a task is about (a
/// cup to pour into, a block to grasp), so that demonstrations and new scenes show them at
/// places far apart.
struct TaskArea {
  std::vector<std::string> objects;  ///< names of fixed objects of the scene
  double half_width_m = 0.15;        ///< x and y within +- this of the scene's place, >= 0
};

/// `scene` with its fixed objects (no `held_by`) moved by up to `jitter_m` in world x and y
/// (uniform; the objects of `area` by up to its half width instead) and turned by up to
/// `yaw_deg` about the world z axis through their origin.
///
/// Which objects move: a fixed box that another fixed object stands on (the other's lowest
/// point within 1 cm of the box's top, its centre over the box's top face) is a support, such
/// as a table: it stays, so what stands on it stays on it. Every other fixed object moves; its
/// centre stays over its support's top face. Held objects move with their holder anyway.
/// Collision-free: two objects whose heights overlap keep their footprints (circles around
/// their axis-aligned bounding boxes) apart when they were apart, and otherwise come no closer
/// than they were; and, when `robot` is given, the robot at the scene's start configuration,
/// with its held objects, touches no placed object. An object is drawn again (at most 20 times
/// each) when it breaks a rule and stays where it was when no draw keeps them. Pre-condition:
/// jitter_m >= 0, yaw_deg >= 0, area.half_width_m >= 0 (UsageError).
robot::Scene placedScene(const robot::Scene& scene, double jitter_m, Rng& rng,
                         double yaw_deg = kDefaultPlacementYawDeg,
                         const robot::RobotModel* robot = nullptr, const TaskArea& area = {});

/// `scene` with the grasp of every held object turned about the object's own z axis by a
/// uniform angle within +-yaw_deg (one draw per held object, in scene order; none when yaw_deg
/// is 0): a bottle grasped at another turn about its axis. Pre-condition: yaw_deg in [0, 180]
/// (UsageError).
robot::Scene turnedGrasps(const robot::Scene& scene, double yaw_deg, Rng& rng);

/// How a scene is varied for a demonstration or a new scene (variedScene).
struct SceneVariation {
  double jitter_m = 0.05;                    ///< fixed objects' move in x and y, >= 0
  double yaw_deg = kDefaultPlacementYawDeg;  ///< and turn about the vertical, >= 0
  double task_area_m = 0.15;                 ///< the strategy's own fixed objects' move, >= 0
  double grasp_yaw_deg = 0;                  ///< held objects' grasp turn, in [0, 180]
};

/// `scene` varied for `strategy`: its grasps turned (turnedGrasps), then placed (placedScene
/// with the robot check when `robot` is given) with the strategy's own fixed objects
/// (taskObjects) within the task area. Throws UsageError as those do.
robot::Scene variedScene(const robot::Scene& scene, const strategy::StrategyGraph& strategy,
                         const SceneVariation& variation, Rng& rng,
                         const robot::RobotModel* robot = nullptr);

/// The fixed objects of `scene` that `strategy`'s node and arc constraints name, as the
/// constrained object or as the region's frame (`Cup` for `Cup.opening`), in scene order.
std::vector<std::string> taskObjects(const strategy::StrategyGraph& strategy,
                                     const robot::Scene& scene);

}  // namespace stratagem::demos
