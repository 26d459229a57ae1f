#include "stratagem/learning/region_growth.h"

#include <algorithm>
#include <cmath>

#include "region_spec_of.h"
#include "stratagem/constraints/frame_change.h"
#include "stratagem/core/error.h"
#include "stratagem/core/pose.h"

namespace stratagem::learning {
namespace {

using strategy::RegionType;

double inf() { return infinityOf<double>(); }

/// The value in the region's offset (constraints module's frame change).
Eigen::VectorXd inOffset(const strategy::DomainConstraint& c, const Eigen::VectorXd& value) {
  if (c.quantity == Quantity::kJoints) return value;
  const Eigen::Isometry3d identity = Eigen::Isometry3d::Identity();
  const Eigen::Isometry3d offset = c.region.offset.toIsometry();
  const Eigen::Vector3d v = value.head<3>();
  return c.quantity == Quantity::kPosition ? constraints::pointInRegion(identity, offset, v).value
                                           : constraints::vectorInRegion(identity, offset, v).value;
}

/// The coordinates of x against a range [lo, hi]: -x (past lo when above -lo), then x.
void pushCoordinates(std::vector<double>& out, double x) {
  out.push_back(-x);
  out.push_back(x);
}

void pushLimits(std::vector<double>& out, const Interval<double>& range) {
  out.push_back(-range.lo);
  out.push_back(range.hi);
}

void widen(Interval<double>& range, double below, double above, double floor, double ceiling) {
  range.lo = std::max(floor, range.lo - below);
  range.hi = std::min(ceiling, range.hi + above);
}

/// An rpy value (radians) in degrees, each angle unwrapped to within 180 degrees of the box's
/// centre, so that a box across +-180 degrees measures its values on its own side.
Eigen::Vector3d anglesAbout(const strategy::Region& box, const Eigen::VectorXd& rpy) {
  Eigen::Vector3d out;
  for (int k = 0; k < 3; ++k) {
    const double centre = 0.5 * (box.min[k] + box.max[k]);
    out[k] = centre + std::remainder(radToDeg(rpy[k]) - centre, 360.0);
  }
  return out;
}

/// The least of `values` (not empty) that `share` of them do not exceed.
double quantile(std::vector<double> values, double share) {
  const auto rank =
      static_cast<std::size_t>(std::ceil(share * static_cast<double>(values.size()) - 1e-9));
  const auto at = values.begin() + static_cast<std::ptrdiff_t>(std::max<std::size_t>(rank, 1) - 1);
  std::nth_element(values.begin(), at, values.end());
  return *at;
}

/// An angle box grown past a whole turn: that angle free, [-180, 180]; the pitch within
/// [-90, 90].
void keepAnglesWhole(strategy::Region& box) {
  for (std::size_t k = 0; k < box.min.size(); ++k)
    if (box.max[k] - box.min[k] >= 360) box.min[k] = -180, box.max[k] = 180;
  if (box.min.size() == 3)
    box.min[1] = std::max(box.min[1], -90.0), box.max[1] = std::min(box.max[1], 90.0);
}

}  // namespace

std::size_t growingBounds(const strategy::DomainConstraint& constraint) {
  const strategy::Region& r = constraint.region;
  switch (r.type) {
    case RegionType::kBox:
      return 2 * r.min.size();
    case RegionType::kSphere:
      return 2;
    case RegionType::kCylinder:
      return 4;
    case RegionType::kCone:
      return isDirection(constraint.quantity) ? 2 : 0;
  }
  return 0;
}

std::vector<double> boundCoordinates(const strategy::DomainConstraint& constraint,
                                     const Eigen::VectorXd& value) {
  const strategy::Region& r = constraint.region;
  const std::size_t dimension =
      constraint.quantity == Quantity::kJoints ? r.min.size() : std::size_t{3};
  if (static_cast<std::size_t>(value.size()) != dimension)
    throw UsageError("boundCoordinates: a value of the wrong size");
  std::vector<double> out;
  if (growingBounds(constraint) == 0) return out;
  const Eigen::VectorXd x =
      r.box_in_degrees ? Eigen::VectorXd(anglesAbout(r, value)) : inOffset(constraint, value);
  switch (r.type) {
    case RegionType::kBox:
      for (Eigen::Index k = 0; k < x.size(); ++k) pushCoordinates(out, x[k]);
      break;
    case RegionType::kSphere:
      pushCoordinates(out, x.norm());
      break;
    case RegionType::kCylinder:
      pushCoordinates(out, x.head<2>().norm());
      pushCoordinates(out, x.z());
      break;
    case RegionType::kCone: {
      const double norm = x.norm();
      // No direction (a zero vector): inside, at the lower angle.
      pushCoordinates(out, norm > 0 ? radToDeg(std::acos(std::clamp(x.z() / norm, -1.0, 1.0)))
                                    : r.half_angle_deg.lo);
      break;
    }
  }
  return out;
}

std::vector<double> boundLimits(const strategy::DomainConstraint& constraint) {
  const strategy::Region& r = constraint.region;
  std::vector<double> out;
  if (growingBounds(constraint) == 0) return out;
  switch (r.type) {
    case RegionType::kBox:
      for (std::size_t k = 0; k < r.min.size(); ++k) pushLimits(out, {r.min[k], r.max[k]});
      break;
    case RegionType::kSphere:
      pushLimits(out, r.radius);
      break;
    case RegionType::kCylinder:
      pushLimits(out, r.radius);
      pushLimits(out, r.z);
      break;
    case RegionType::kCone:
      pushLimits(out, r.half_angle_deg);
      break;
  }
  return out;
}

std::vector<double> leaveOneOutGrowth(const strategy::DomainConstraint& constraint,
                                      const std::vector<std::vector<Eigen::VectorXd>>& demos,
                                      double share) {
  if (demos.size() < 2 || !(share > 0 && share <= 1) ||
      std::any_of(demos.begin(), demos.end(), [](const auto& d) { return d.empty(); }))
    throw UsageError(
        "leaveOneOutGrowth: two or more demonstrations with values, and a share in (0, 1]");
  const std::size_t bounds = growingBounds(constraint);
  std::vector<std::vector<std::vector<double>>> coordinates(demos.size());
  std::vector<std::vector<double>> extremes(demos.size(), std::vector<double>(bounds, -inf()));
  for (std::size_t d = 0; d < demos.size(); ++d) {
    for (const Eigen::VectorXd& value : demos[d]) {
      coordinates[d].push_back(boundCoordinates(constraint, value));
      for (std::size_t b = 0; b < bounds; ++b)
        extremes[d][b] = std::max(extremes[d][b], coordinates[d].back()[b]);
    }
  }
  std::vector<double> growth(bounds, 0.0);
  std::vector<double> excess;
  for (std::size_t d = 0; d < demos.size(); ++d) {
    for (std::size_t b = 0; b < bounds; ++b) {
      double others = -inf();
      for (std::size_t j = 0; j < demos.size(); ++j)
        if (j != d) others = std::max(others, extremes[j][b]);
      excess.clear();
      for (const std::vector<double>& c : coordinates[d])
        excess.push_back(std::max(0.0, c[b] - others));
      growth[b] += quantile(excess, share) / static_cast<double>(demos.size());
    }
  }
  return growth;
}

strategy::Region inflated(strategy::Region region, Quantity quantity,
                          const std::vector<double>& growth) {
  const strategy::DomainConstraint probe{{}, quantity, region, {}};
  if (growth.size() != growingBounds(probe) ||
      std::any_of(growth.begin(), growth.end(),
                  [](double g) { return !(g >= 0) || !std::isfinite(g); }))
    throw UsageError("inflated: one finite growth >= 0 per growing bound is needed");
  switch (region.type) {
    case RegionType::kBox:
      for (std::size_t k = 0; k < growth.size() / 2; ++k) {
        region.min[k] -= growth[2 * k];
        region.max[k] += growth[2 * k + 1];
      }
      if (region.box_in_degrees) keepAnglesWhole(region);
      break;
    case RegionType::kSphere:
      widen(region.radius, growth[0], growth[1], 0.0, inf());
      break;
    case RegionType::kCylinder:
      widen(region.radius, growth[0], growth[1], 0.0, inf());
      widen(region.z, growth[2], growth[3], -inf(), inf());
      break;
    case RegionType::kCone:
      if (!growth.empty()) widen(region.half_angle_deg, growth[0], growth[1], 0.0, 180.0);
      break;
  }
  return region;
}

double regionVolume(const strategy::DomainConstraint& constraint) {
  const int dimension =
      constraint.quantity == Quantity::kJoints ? static_cast<int>(constraint.region.min.size()) : 3;
  const auto region =
      constraints::makeRegion(regionSpecOf(constraint.region), constraint.quantity, dimension);
  return region->isBounded() ? region->volume() : inf();
}

}  // namespace stratagem::learning
