#include "stratagem/demos/region_margin.h"

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <utility>
#include <vector>

#include "stratagem/core/error.h"

namespace stratagem::demos {
namespace {

/// The widest cap (cone about an axis from 0) that is narrowed, degrees.
constexpr double kWidestNarrowedCapDeg = 90;

/// An interval narrowed by fraction * width on each side, when its width is finite and > 0.
void narrowInterval(double& lo, double& hi, double fraction) {
  const double width = hi - lo;
  if (!std::isfinite(width) || width <= 0) return;
  lo += fraction * width;
  hi -= fraction * width;
}

/// A node's box narrowed on every component, its cylinder along its axis.
void narrowNodeRegion(strategy::Region& region, double fraction) {
  if (region.type == strategy::RegionType::kBox) {
    for (std::size_t i = 0; i < region.min.size() && i < region.max.size(); ++i)
      narrowInterval(region.min[i], region.max[i], fraction);
  }
  if (region.type == strategy::RegionType::kCylinder)
    narrowInterval(region.z.lo, region.z.hi, fraction);
}

void narrow(std::vector<strategy::DomainConstraint>& constraints, double fraction, bool node) {
  for (auto& constraint : constraints) {
    strategy::Region& region = constraint.region;
    if (node) narrowNodeRegion(region, fraction);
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

/// Whether two constraints bound the same thing with a cylinder: object, quantity, frame, offset.
bool sameCylinder(const strategy::DomainConstraint& a, const strategy::DomainConstraint& b) {
  return a.region.type == strategy::RegionType::kCylinder &&
         b.region.type == strategy::RegionType::kCylinder && a.object == b.object &&
         a.quantity == b.quantity && a.region.frame == b.region.frame &&
         a.region.offset == b.region.offset;
}

const strategy::DomainConstraint* findCylinder(
    const std::vector<strategy::DomainConstraint>& constraints,
    const strategy::DomainConstraint& like) {
  for (const auto& c : constraints)
    if (sameCylinder(c, like)) return &c;
  return nullptr;
}

/// Whether two constraints bound the same thing with a box: object, quantity, frame, offset.
bool sameBox(const strategy::DomainConstraint& a, const strategy::DomainConstraint& b) {
  return a.region.type == strategy::RegionType::kBox &&
         b.region.type == strategy::RegionType::kBox && a.object == b.object &&
         a.quantity == b.quantity && a.region.frame == b.region.frame &&
         a.region.offset == b.region.offset && a.region.min.size() == b.region.min.size();
}

/// The same box as `c` in `node`'s constraints, or null.
const strategy::DomainConstraint* findBox(const strategy::Node* node,
                                          const strategy::DomainConstraint& c) {
  if (!node) return nullptr;
  for (const auto& e : node->constraints)
    if (sameBox(c, e)) return &e;
  return nullptr;
}

/// An arc's boxes narrowed like a node's, never past the same box of either end node (narrowed
/// too), so that the arc still holds where its nodes are: an orientation box always (a person
/// keeps a cup well within "5 degrees of level", not at 5 degrees the whole way), any other box
/// when both end nodes bound the same box (a corridor between two places on the table; a box
/// that only one end bounds may be a descent to that node's height, to be kept whole).
void narrowArcBoxes(strategy::Arc& arc, const strategy::StrategyGraph& strategy, double fraction) {
  const strategy::Node* from = strategy.findNode(arc.from);
  const strategy::Node* to = strategy.findNode(arc.to);
  for (auto& c : arc.constraints) {
    if (c.region.type != strategy::RegionType::kBox) continue;
    const strategy::DomainConstraint* ends[] = {findBox(from, c), findBox(to, c)};
    if (!c.region.box_in_degrees && !(ends[0] && ends[1])) continue;
    narrowNodeRegion(c.region, fraction);
    for (const strategy::DomainConstraint* end : ends) {
      if (!end) continue;
      for (std::size_t i = 0; i < c.region.min.size(); ++i) {
        c.region.min[i] = std::min(c.region.min[i], end->region.min[i]);
        c.region.max[i] = std::max(c.region.max[i], end->region.max[i]);
      }
    }
  }
}

/// Narrowed node cylinders known to hold where an arc leaves a node: the node's own, or, for a
/// node with one arc into it, that arc's narrowed ones.
using Arrivals = std::map<std::string, std::vector<strategy::DomainConstraint>>;

/// How many arcs and conditional arcs lead into a node.
std::size_t waysInto(const strategy::StrategyGraph& strategy, const std::string& id) {
  const auto into = [&](const auto& arc) { return arc.to == id; };
  return static_cast<std::size_t>(
      std::count_if(strategy.arcs.begin(), strategy.arcs.end(), into) +
      std::count_if(strategy.conditional_arcs.begin(), strategy.conditional_arcs.end(), into));
}

/// An arc's cylinder heights narrowed where the arc leaves a node that bounds the same
/// cylinder (so the arc starts inside it), never past either end node's narrowed heights.
void narrowArcHeights(strategy::Arc& arc, const strategy::StrategyGraph& strategy, double fraction,
                      Arrivals& arrivals) {
  const strategy::Node* to = strategy.findNode(arc.to);
  for (auto& c : arc.constraints) {
    if (c.region.type != strategy::RegionType::kCylinder) continue;
    const strategy::DomainConstraint* from = findCylinder(arrivals[arc.from], c);
    if (!from) continue;
    Interval<double>& z = c.region.z;
    narrowInterval(z.lo, z.hi, fraction);
    for (const strategy::DomainConstraint* end :
         {from, to ? findCylinder(to->constraints, c) : nullptr}) {
      if (end) z = {std::min(z.lo, end->region.z.lo), std::max(z.hi, end->region.z.hi)};
    }
  }
  if (!to || waysInto(strategy, arc.to) != 1) return;
  for (const auto& c : arc.constraints)
    if (c.region.type == strategy::RegionType::kCylinder && !findCylinder(to->constraints, c))
      arrivals[arc.to].push_back(c);
}

}  // namespace

strategy::StrategyGraph withRegionMargin(strategy::StrategyGraph strategy, double fraction) {
  if (!(fraction >= 0 && fraction < 0.5))
    throw UsageError("region margin: the fraction must lie in [0, 0.5)");
  Arrivals arrivals;
  for (auto& node : strategy.nodes) {
    narrow(node.constraints, fraction, true);
    arrivals[node.id] = node.constraints;
  }
  for (auto& arc : strategy.arcs) {
    narrow(arc.constraints, fraction, false);
    narrowArcHeights(arc, strategy, fraction, arrivals);
    narrowArcBoxes(arc, strategy, fraction);
    std::vector<Interval<double>> durations = arc.duration.intervals();
    for (Interval<double>& piece : durations) narrowInterval(piece.lo, piece.hi, fraction);
    arc.duration = TimeUnion::fromIntervals(std::move(durations));
  }
  return strategy;
}

}  // namespace stratagem::demos
