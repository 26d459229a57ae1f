#include "stratagem/demos/region_margin.h"

#include <cmath>

#include "stratagem/core/error.h"

namespace stratagem::demos {
namespace {

/// The widest cap (cone about an axis from 0) that is narrowed, degrees.
constexpr double kWidestNarrowedCapDeg = 90;

/// A node's box narrowed by fraction * width on each side of every finite component.
void narrowBox(strategy::Region& region, double fraction) {
  for (std::size_t i = 0; i < region.min.size() && i < region.max.size(); ++i) {
    const double width = region.max[i] - region.min[i];
    if (!std::isfinite(width) || width <= 0) continue;
    region.min[i] += fraction * width;
    region.max[i] -= fraction * width;
  }
}

void narrow(std::vector<strategy::DomainConstraint>& constraints, double fraction, bool node) {
  for (auto& constraint : constraints) {
    strategy::Region& region = constraint.region;
    if (node && region.type == strategy::RegionType::kBox) narrowBox(region, fraction);
    Interval<double>& angle = region.half_angle_deg;
    if (region.type == strategy::RegionType::kCone && angle.lo == 0 && angle.hi > 0 &&
        angle.hi <= kWidestNarrowedCapDeg)
      angle.hi *= 1 - fraction;
    if (region.type == strategy::RegionType::kCone && angle.lo > 0 && angle.hi > angle.lo) {
      const double cut = fraction * (angle.hi - angle.lo);  // a ring: a tilt between two angles
      angle = {angle.lo + cut, angle.hi - cut};
    }
    const bool round = region.type == strategy::RegionType::kCylinder ||
                       region.type == strategy::RegionType::kSphere;
    if (round && region.radius.lo == 0 && std::isfinite(region.radius.hi))
      region.radius.hi *= 1 - fraction;
  }
}

}  // namespace

strategy::StrategyGraph withRegionMargin(strategy::StrategyGraph strategy, double fraction) {
  if (!(fraction >= 0 && fraction < 0.5))
    throw UsageError("region margin: the fraction must lie in [0, 0.5)");
  for (auto& node : strategy.nodes) narrow(node.constraints, fraction, true);
  for (auto& arc : strategy.arcs) narrow(arc.constraints, fraction, false);
  return strategy;
}

}  // namespace stratagem::demos
