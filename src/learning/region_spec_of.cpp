#include "region_spec_of.h"

#include "stratagem/core/error.h"
#include "stratagem/core/pose.h"

namespace stratagem::learning {
namespace {

constraints::RegionShape shapeOf(strategy::RegionType type) {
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

Eigen::VectorXd vectorOf(const std::vector<double>& values, double scale) {
  return Eigen::Map<const Eigen::VectorXd>(values.data(),
                                           static_cast<Eigen::Index>(values.size())) *
         scale;
}

}  // namespace

constraints::RegionSpec regionSpecOf(const strategy::Region& region) {
  constraints::RegionSpec spec;
  spec.shape = shapeOf(region.type);
  const double scale = region.box_in_degrees ? degToRad(1) : 1.0;
  spec.min = vectorOf(region.min, scale);
  spec.max = vectorOf(region.max, scale);
  spec.radius = region.radius;
  spec.z = region.z;
  spec.half_angle = {degToRad(region.half_angle_deg.lo), degToRad(region.half_angle_deg.hi)};
  return spec;
}

}  // namespace stratagem::learning
