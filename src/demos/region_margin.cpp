#include "stratagem/demos/region_margin.h"

#include <cmath>

#include "stratagem/core/error.h"

namespace stratagem::demos {
namespace {

/// [lo, hi] narrowed by fraction * width at each end that limits it (both ends finite).
void narrow(double& lo, double& hi, double fraction, bool keep_lo, bool keep_hi) {
  if (!std::isfinite(lo) || !std::isfinite(hi) || hi <= lo) return;
  const double cut = fraction * (hi - lo);
  if (!keep_lo) lo += cut;
  if (!keep_hi) hi -= cut;
}

void narrow(strategy::Region& region, double fraction) {
  for (std::size_t i = 0; i < region.min.size() && i < region.max.size(); ++i)
    narrow(region.min[i], region.max[i], fraction, false, false);
  narrow(region.radius.lo, region.radius.hi, fraction, region.radius.lo == 0, false);
  narrow(region.z.lo, region.z.hi, fraction, false, false);
  narrow(region.half_angle_deg.lo, region.half_angle_deg.hi, fraction,
         region.half_angle_deg.lo == 0, region.half_angle_deg.hi == 180);
}

void narrow(std::vector<strategy::DomainConstraint>& constraints, double fraction) {
  for (auto& constraint : constraints) narrow(constraint.region, fraction);
}

}  // namespace

strategy::StrategyGraph withRegionMargin(strategy::StrategyGraph strategy, double fraction) {
  if (!(fraction >= 0 && fraction < 0.5))
    throw UsageError("region margin: the fraction must lie in [0, 0.5)");
  for (auto& node : strategy.nodes) narrow(node.constraints, fraction);
  for (auto& arc : strategy.arcs) narrow(arc.constraints, fraction);
  return strategy;
}

}  // namespace stratagem::demos
