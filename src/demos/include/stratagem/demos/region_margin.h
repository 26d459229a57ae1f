#pragma once
/// @file A person's margin: people keep a cup well upright, and a bottle's opening well over
/// the cup's, rather than at the edge of what is allowed. The planner's paths ride on region
/// boundaries (projection lands there), so demonstrations planned for the strategy itself tilt
/// a cup to exactly the allowed angle, and any region learned from them (which encloses them,
/// and their sensor noise) pokes out of the truth. Planning a copy of the strategy whose
/// "within a of an axis or a point" regions are narrower gives demonstrations that keep clear
/// of those bounds, as a person's would, and still satisfy the true strategy (each narrowed
/// region lies inside the true one).
///
/// Only caps, rings, radii, nodes' boxes, arcs' orientation boxes and boxes between two nodes'
/// same boxes, cylinder heights where an arc starts inside the same narrowed cylinder, and
/// durations are narrowed: an arc's region and the regions of its end
/// nodes must keep a common part, and narrowing an arc's other bounds breaks that (a descent whose
/// arc allows heights down to the node's target height, fingers closing from a joint bound). Caps
/// narrowed by one factor stay nested when they were.

#include "stratagem/strategy/strategy_graph.h"

namespace stratagem::demos {

/// `strategy` with, in its node and arc constraints, every cone whose half-angle is [0, a] with
/// 0 < a <= 90 degrees narrowed to [0, (1 - fraction) a], every cone [a, b] with a > 0 (a ring:
/// tilted between two angles) to [a + f (b - a), b - f (b - a)], and every cylinder and sphere
/// whose radius is [0, r] (r finite) narrowed to [0, (1 - fraction) r]; and every box of a node
/// (a place to reach, inside what its arcs allow) narrowed by f w on each side of every
/// component of finite width w > 0, every cylinder of a node likewise along its axis (z); and
/// every arc's durations likewise (a person takes neither the least nor the most time allowed).
/// An arc's cylinder is narrowed along its axis too where the arc starts inside the same
/// narrowed cylinder (object, quantity, frame and offset): its start node's own, or, when one
/// arc leads into that node, the one that arc holds; never past its end nodes' heights (a
/// bottle kept well below the top of the cylinder above a cup while it tilts, while a descent
/// from a free start keeps all its height). An arc's box is narrowed like a node's, never past
/// the same box of either end node, when it is an orientation box (rpy, degrees) or both end
/// nodes bound the same box (object, quantity, frame, offset).
/// Everything else is kept (arcs' boxes bound the way there: a descent to the node's height).
/// Throws UsageError for a fraction outside [0, 0.5).
strategy::StrategyGraph withRegionMargin(strategy::StrategyGraph strategy, double fraction);

}  // namespace stratagem::demos
