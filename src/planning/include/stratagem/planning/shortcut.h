#pragma once
/// @file Random shortcutting of a solved plan that keeps it valid. A shortcut replaces the
/// ticks i..j of the path by a straight joint-space line from q_i to q_j, cut into steps within
/// the step limits and projected onto the constraints of the arcs that cover the span. It only
/// joins ticks that lie between two consecutive event ticks (ticks where some node sits), so
/// the arcs covering the span are known and fixed. A shortcut is kept when every new point
/// projects, keeps the step limits and is collision-free, the new segment is shorter (fewer
/// ticks, or as many but a shorter joint-space length), the middle of every new step stays
/// within a tolerance of the constraints, and the whole new path passes the full
/// consistency check (checkPath); the node ticks are then the newly proven ones.

#include <cstdint>

#include "stratagem/core/rng.h"
#include "stratagem/core/termination.h"
#include "stratagem/planning/planner.h"
#include "stratagem/planning/planning_problem.h"

namespace stratagem::planning {

/// Options of shortcut().
struct ShortcutOptions {
  /// Shortcut attempts (each draws one span i..j); fewer when the termination says stop.
  std::uint64_t attempts = 100;
  /// The straight line is cut into steps of at most this fraction of the step limits, so that
  /// projecting its points (which moves them off the line) can still keep the limits. In (0, 1].
  double step_fraction = 0.9;
  /// Most the middle of a new step may miss the constraints of the covering arcs: the norm of
  /// their stacked error (metres and radians mixed), >= 0. Projected points sit on region
  /// boundaries, and a straight step between two of them can bulge out of a region by
  /// O(step^2), which an independent check sampling between the points would see.
  double midpoint_tolerance = 5e-5;
};

/// `solved` with its path shortened by random shortcuts (see the file comment), drawn from
/// `rng`. Joints that no arc covering a span may move are never changed there. The plan's
/// stats gain the projections, projection failures, collision checks and consistency checks
/// made. Each attempt is one iteration of `termination`; a consistency check is bounded by
/// parameters().goal_test_node_cap (an undecided check rejects the shortcut). Pre-condition:
/// solved.solved() for `problem` (UsageError otherwise, and for options out of range).
Plan shortcut(const PlanningProblem& problem, const Plan& solved, Rng& rng,
              const ShortcutOptions& options = {}, const Termination& termination = {});

}  // namespace stratagem::planning
