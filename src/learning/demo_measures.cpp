#include "demo_measures.h"

#include <algorithm>

namespace stratagem::learning {

std::size_t nearestSample(const std::vector<double>& times, double t) {
  const auto next = std::lower_bound(times.begin(), times.end(), t);
  if (next == times.begin()) return 0;
  if (next == times.end()) return times.size() - 1;
  const auto i = static_cast<std::size_t>(next - times.begin());
  return t - times[i - 1] <= times[i] - t ? i - 1 : i;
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
