#pragma once
/// @file The full consistency check of a candidate path (GoalTest, section VII): given, per tick
/// of the path, the ArcFlag bits of every arc, find an assignment of all node times in which
/// every arc's interval [t_from, t_to] avoids the ticks where its constraints fail (and the
/// steps where a joint it holds still moves), the durations and windows hold and the target
/// sits at the path's last tick. A disjunctive temporal problem: per constrained arc, one
/// disjunct "u <= t_from and t_to <= v" per maximal valid run [u, v] of the path.

#include <cstdint>
#include <span>
#include <vector>

#include "stratagem/core/termination.h"
#include "stratagem/planning/planning_problem.h"
#include "stratagem/temporal/verdict.h"

namespace stratagem::planning {

/// The outcome of checkPath.
struct PathCheck {
  temporal::Verdict verdict = temporal::Verdict::kUnknown;  ///< consistent, inconsistent, unknown
  /// When consistent: the tick of every variable of problem.mapping() (the earliest assignment
  /// of the disjuncts found).
  std::vector<Tick> assignment;
  std::uint64_t search_nodes = 0;  ///< DTP search nodes used
  /// Whether a consistent assignment was found.
  bool consistent() const { return verdict == temporal::Verdict::kConsistent; }
};

/// The maximal runs [u, v] of ticks 0..T (T = flag_rows - 1) over which arc k may extend: no
/// tick in [u, v] has kArcStateViolated and no step into a tick of (u, v] has
/// kArcStepViolated. `flags` holds arcCount() bytes per tick, tick-major.
std::vector<Interval<Tick>> validRuns(std::span<const std::uint8_t> flags, std::size_t arc_count,
                                      std::size_t arc);

/// Checks a path of flags.size() / arcCount() ticks (tick-major flags, see validRuns).
/// `termination` bounds the DTP search (each conjunct tried is one iteration); with a cap of
/// parameters().goal_test_node_cap nodes the verdict may be kUnknown.
PathCheck checkPath(const PlanningProblem& problem, std::span<const std::uint8_t> flags,
                    const Termination& termination = {});

}  // namespace stratagem::planning
