#pragma once
/// @file A person's margin: people keep a cup well upright rather than at the edge of what is
/// allowed, so a demonstration stays inside the strategy's regions with room to spare. The
/// planner's paths ride on region boundaries (projection lands there); planning a narrowed copy
/// of the strategy instead gives demonstrations whose values keep clear of the true bounds, as a
/// person's would, and which still satisfy the true strategy (each narrowed region lies inside
/// the true one).

#include "stratagem/strategy/strategy_graph.h"

namespace stratagem::demos {

/// `strategy` with every region of its node and arc constraints narrowed by `fraction` (in
/// [0, 0.5)) of its width at each bound that limits it: a finite interval [lo, hi] of a
/// component (box min/max, radius, z, cone half-angle) becomes [lo + f w, hi - f w], w = hi - lo,
/// except that a radius or half-angle lower bound of 0 and a half-angle upper bound of 180
/// (which limit nothing) stay, and an interval with an infinite end stays. Conditional arcs,
/// windows and durations are kept. Throws UsageError for a fraction outside [0, 0.5).
strategy::StrategyGraph withRegionMargin(strategy::StrategyGraph strategy, double fraction);

}  // namespace stratagem::demos
