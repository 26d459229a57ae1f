#include "demo_measures.h"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>

#include "stratagem/core/pose.h"
#include "stratagem/learning/constrained_values.h"

namespace stratagem::learning {

std::size_t nearestSample(const std::vector<double>& times, double t) {
  const auto next = std::lower_bound(times.begin(), times.end(), t);
  if (next == times.begin()) return 0;
  if (next == times.end()) return times.size() - 1;
  const auto i = static_cast<std::size_t>(next - times.begin());
  return t - times[i - 1] <= times[i] - t ? i - 1 : i;
}

SampleRange segmentOf(const Demonstration& demo, const std::vector<double>& keyframes,
                      std::size_t k) {
  return {nearestSample(demo.times, keyframes[k]), nearestSample(demo.times, keyframes[k + 1])};
}

std::pair<double, double> drift(const Demonstration& demo, std::string_view entity,
                                std::string_view frame, SampleRange range) {
  const auto relative = [&](std::size_t i) {
    return framePose(demo, frame, i).inverse() * framePose(demo, entity, i);
  };
  const Eigen::Isometry3d first = relative(range.first);
  double distance = 0, angle = 0;
  for (std::size_t i = range.first; i <= range.second; ++i) {
    const Eigen::Isometry3d now = relative(i);
    distance = std::max(distance, (now.translation() - first.translation()).norm());
    const Eigen::AngleAxisd turn(first.linear().transpose() * now.linear());
    angle = std::max(angle, radToDeg(std::abs(turn.angle())));
  }
  return {distance, angle};
}

bool staysPut(const Demonstration& demo, std::string_view entity, const StillThresholds& still) {
  const auto [distance, angle] = drift(demo, entity, "world", {0, demo.times.size() - 1});
  return distance <= still.distance && angle <= still.angle_deg;
}

bool isFixedObject(const Demonstration& demo, std::string_view entity,
                   const StillThresholds& still) {
  const robot::SceneObject* object = demo.scene.findObject(entity.substr(0, entity.find('.')));
  if (!object || object->held_by) return false;
  return !demo.poses.contains(object->name) || staysPut(demo, object->name, still);
}

std::vector<std::string> freeObjects(const Demonstration& demo, const StillThresholds& still) {
  std::vector<std::string> objects;
  for (const robot::SceneObject& object : demo.scene.objects)
    if (demo.poses.contains(object.name) && !object.held_by &&
        !isFixedObject(demo, object.name, still))
      objects.push_back(object.name);
  return objects;
}

double objectSize(const robot::SceneObject& object) {
  const robot::CollisionShape& shape = object.shape;
  switch (shape.kind) {
    case robot::CollisionShape::Kind::kBox:
      return shape.size.maxCoeff();
    case robot::CollisionShape::Kind::kSphere:
      return 2 * shape.size.x();
    case robot::CollisionShape::Kind::kCylinder:
      return std::max(2 * shape.size.x(), shape.size.y());
    case robot::CollisionShape::Kind::kMesh:
      return kHandSize_m;
  }
  return kHandSize_m;
}

}  // namespace stratagem::learning
