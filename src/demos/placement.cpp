#include "stratagem/demos/placement.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <optional>
#include <vector>

#include "stratagem/core/error.h"
#include "stratagem/robot/collision.h"
#include "stratagem/robot/kinematics.h"

namespace stratagem::demos {
namespace {

constexpr int kDrawsPerObject = 20;
constexpr double kSupportGap_m = 0.01;

/// Half extents of the object's world axis-aligned bounding box.
Eigen::Vector3d worldHalfExtents(const robot::SceneObject& object) {
  const Eigen::Vector3d& size = object.shape.size;
  Eigen::Vector3d half;
  switch (object.shape.kind) {
    case robot::CollisionShape::Kind::kSphere:
      half.setConstant(size.x());
      break;
    case robot::CollisionShape::Kind::kCylinder:
      half = Eigen::Vector3d(size.x(), size.x(), size.y() / 2);
      break;
    default:
      half = size / 2;
  }
  return object.pose.linear().cwiseAbs() * half;
}

double footprintRadius(const robot::SceneObject& object) {
  return worldHalfExtents(object).head<2>().norm();
}

/// Whether `object` stands on the fixed box `support` (see placedScene).
bool standsOn(const robot::SceneObject& object, const robot::SceneObject& support) {
  if (&object == &support || support.shape.kind != robot::CollisionShape::Kind::kBox) return false;
  const Eigen::Vector3d s = worldHalfExtents(support);
  const Eigen::Vector3d o = worldHalfExtents(object);
  const Eigen::Vector3d gap = object.pose.translation() - support.pose.translation();
  const double bottom_above_top = gap.z() - o.z() - s.z();
  return std::abs(bottom_above_top) <= kSupportGap_m && std::abs(gap.x()) <= s.x() &&
         std::abs(gap.y()) <= s.y();
}

bool isFixed(const robot::SceneObject& object) { return !object.held_by.has_value(); }

/// The support each fixed object stands on (index), or nullopt.
std::vector<std::optional<std::size_t>> supportsOf(const robot::Scene& scene) {
  std::vector<std::optional<std::size_t>> supports(scene.objects.size());
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    for (std::size_t j = 0; j < scene.objects.size() && isFixed(scene.objects[i]); ++j) {
      if (isFixed(scene.objects[j]) && standsOn(scene.objects[i], scene.objects[j])) {
        supports[i] = j;
        break;
      }
    }
  }
  return supports;
}

bool heightsOverlap(const robot::SceneObject& a, const robot::SceneObject& b) {
  const double gap = std::abs(a.pose.translation().z() - b.pose.translation().z());
  return gap < worldHalfExtents(a).z() + worldHalfExtents(b).z();
}

double planarDistance(const robot::SceneObject& a, const robot::SceneObject& b) {
  return (a.pose.translation() - b.pose.translation()).head<2>().norm();
}

/// Whether object i, placed, keeps the footprint rule against every other non-support object.
bool keepsClear(const robot::Scene& placed, const robot::Scene& original, std::size_t i,
                const std::vector<bool>& is_support) {
  const auto& object = placed.objects[i];
  for (std::size_t j = 0; j < placed.objects.size(); ++j) {
    if (j == i || is_support[j] || !isFixed(placed.objects[j])) continue;
    const auto& other = placed.objects[j];
    if (!heightsOverlap(object, other)) continue;
    const double clear = footprintRadius(object) + footprintRadius(other);
    const double before = planarDistance(original.objects[i], original.objects[j]);
    if (planarDistance(object, other) < std::min(before, clear)) return false;
  }
  return true;
}

bool overSupport(const robot::SceneObject& object, const robot::SceneObject& support) {
  const Eigen::Vector3d s = worldHalfExtents(support);
  const Eigen::Vector3d gap = object.pose.translation() - support.pose.translation();
  return std::abs(gap.x()) <= s.x() && std::abs(gap.y()) <= s.y();
}

Eigen::Isometry3d jittered(const Eigen::Isometry3d& pose, double jitter_m, double yaw_rad,
                           Rng& rng) {
  const double dx = rng.uniform(-jitter_m, jitter_m);
  const double dy = rng.uniform(-jitter_m, jitter_m);
  const double yaw = rng.uniform(-yaw_rad, yaw_rad);
  Eigen::Isometry3d moved = pose;
  moved.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * pose.linear();
  moved.translation() += Eigen::Vector3d(dx, dy, 0);
  return moved;
}

/// Whether the robot at the scene's start configuration touches anything.
bool robotCollides(const robot::RobotModel& robot, const robot::Scene& scene) {
  const robot::CollisionModel model(robot, scene);
  robot::CollisionData data(model);
  robot::RobotData kinematics(robot);
  robot::forwardKinematics(robot, kinematics, robot::startConfiguration(robot, scene));
  return robot::inCollision(model, data, kinematics);
}

}  // namespace

robot::Scene placedScene(const robot::Scene& scene, double jitter_m, Rng& rng, double yaw_deg,
                         const robot::RobotModel* robot, const TaskArea& area) {
  if (!(jitter_m >= 0) || !(yaw_deg >= 0) || !(area.half_width_m >= 0))
    throw UsageError("placedScene: jitter, yaw and the task area must be >= 0");
  const auto supports = supportsOf(scene);
  std::vector<bool> is_support(scene.objects.size(), false);
  for (const auto& s : supports)
    if (s) is_support[*s] = true;
  const double yaw_rad = yaw_deg * std::numbers::pi / 180.0;
  robot::Scene placed = scene;
  for (std::size_t i = 0; i < placed.objects.size(); ++i) {
    if (!isFixed(placed.objects[i]) || is_support[i]) continue;
    const Eigen::Isometry3d before = placed.objects[i].pose;
    const bool task = std::find(area.objects.begin(), area.objects.end(), scene.objects[i].name) !=
                      area.objects.end();
    const double reach = task ? area.half_width_m : jitter_m;
    bool kept = false;
    for (int draw = 0; draw < kDrawsPerObject && !kept; ++draw) {
      placed.objects[i].pose = jittered(scene.objects[i].pose, reach, yaw_rad, rng);
      kept = keepsClear(placed, scene, i, is_support) &&
             (!supports[i] || overSupport(placed.objects[i], placed.objects[*supports[i]])) &&
             (robot == nullptr || !robotCollides(*robot, placed));
    }
    if (!kept) placed.objects[i].pose = before;
  }
  return placed;
}

robot::Scene turnedGrasps(const robot::Scene& scene, double yaw_deg, Rng& rng) {
  if (!(yaw_deg >= 0 && yaw_deg <= 180))
    throw UsageError("turnedGrasps: the grasp yaw must lie in [0, 180] degrees");
  robot::Scene turned = scene;
  if (yaw_deg == 0) return turned;
  const double yaw_rad = yaw_deg * std::numbers::pi / 180.0;
  for (robot::SceneObject& object : turned.objects) {
    if (isFixed(object)) continue;
    object.grasp =
        object.grasp * Eigen::AngleAxisd(rng.uniform(-yaw_rad, yaw_rad), Eigen::Vector3d::UnitZ());
  }
  return turned;
}

std::vector<std::string> taskObjects(const strategy::StrategyGraph& strategy,
                                     const robot::Scene& scene) {
  std::vector<std::string> named;
  const auto note = [&](const std::vector<strategy::DomainConstraint>& constraints) {
    for (const strategy::DomainConstraint& c : constraints)
      for (const std::string& name : {c.object, c.region.frame})
        named.push_back(name.substr(0, name.find('.')));
  };
  for (const strategy::Node& node : strategy.nodes) note(node.constraints);
  for (const strategy::Arc& arc : strategy.arcs) note(arc.constraints);
  std::vector<std::string> objects;
  for (const robot::SceneObject& object : scene.objects)
    if (isFixed(object) && std::find(named.begin(), named.end(), object.name) != named.end())
      objects.push_back(object.name);
  return objects;
}

robot::Scene variedScene(const robot::Scene& scene, const strategy::StrategyGraph& strategy,
                         const SceneVariation& variation, Rng& rng,
                         const robot::RobotModel* robot) {
  const TaskArea area{taskObjects(strategy, scene), variation.task_area_m};
  return placedScene(turnedGrasps(scene, variation.grasp_yaw_deg, rng), variation.jitter_m, rng,
                     variation.yaw_deg, robot, area);
}

}  // namespace stratagem::demos
