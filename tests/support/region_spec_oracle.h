#pragma once
/// @file The constraints module's view of a region as a strategy file writes it, for tests that
/// check learned or fitted regions with the planner's and validator's own region code.

#include <Eigen/Core>

#include "stratagem/constraints/region_spec.h"
#include "stratagem/core/error.h"
#include "stratagem/core/pose.h"
#include "stratagem/strategy/strategy_graph.h"

namespace stratagem::test {

/// The constraints module's shape of a region type.
inline constraints::RegionShape shapeOf(strategy::RegionType type) {
  switch (type) {
    case strategy::RegionType::kBox:
      return constraints::RegionShape::kBox;
    case strategy::RegionType::kSphere:
      return constraints::RegionShape::kSphere;
    case strategy::RegionType::kCylinder:
      return constraints::RegionShape::kCylinder;
    case strategy::RegionType::kCone:
      return constraints::RegionShape::kCone;
  }
  throw UsageError("unknown region type");
}

/// The region spec of a region as written (degrees to radians), as a strategy loader makes it.
inline constraints::RegionSpec specOf(const strategy::Region& region) {
  constraints::RegionSpec spec;
  spec.shape = shapeOf(region.type);
  const double scale = region.box_in_degrees ? degToRad(1) : 1.0;
  const auto vector = [scale](const std::vector<double>& v) -> Eigen::VectorXd {
    return Eigen::Map<const Eigen::VectorXd>(v.data(), static_cast<Eigen::Index>(v.size())) * scale;
  };
  spec.min = vector(region.min);
  spec.max = vector(region.max);
  spec.radius = region.radius;
  spec.z = region.z;
  spec.half_angle = {degToRad(region.half_angle_deg.lo), degToRad(region.half_angle_deg.hi)};
  return spec;
}

}  // namespace stratagem::test
