#pragma once
/// @file TDCSP-RRT (section VII, figs. 4–8): an RRT whose every node carries the restrictions of
/// all time variables given the path so far (AC-3 with Remove-Inconsistent-Values), extended
/// only along the constraints that may be active at the node's next tick (Constraints(q),
/// fig. 6), sampling from the regions of the next time point (RandomConfiguration, fig. 5),
/// with a full consistency check of every candidate path (GoalTest). Unidirectional, or
/// bidirectional with the CONNECT heuristic and a backward tree on the inverted network (what
/// the paper's experiments use). The same search without projection and pruning is the plain
/// BiRRT baseline (the paper's "RRT" column).
///
/// How we read the paper where it leaves room:
/// - Time: one extension step is one tick; a step moves joint i by at most stepLimits()[i]
///   (so the path at ticks keeps the velocity limits). A step whose joints all must hold still
///   (the active arcs' `moving` groups leave nothing) is a wait.
/// - K = Constraints(q) (fig. 6) is drawn once per extension, as in fig. 4, and drawn again
///   only when one of its arcs can no longer cover the tick; a draw that lets nothing move is
///   repeated a few times before it becomes a wait.
/// - A new node's restrictions: the parent's, Remove-Inconsistent-Values for every arc whose
///   constraints fail at the node (or in the middle of the step into it) and for every arc
///   that holds a moved joint still, AC-3 to fixpoint, and the path's far end (target forward,
///   start backward) cut to at least the node's tick.
/// - RandomConfiguration (fig. 5): a time point that may still come is drawn uniformly; the
///   sample is drawn from the regions of its arcs.
/// - Goal configurations (bidirectional): drawn from the goal's regions, half of them with the
///   inverse kinematics started at a random forward node (so they tend to lie near the forward
///   tree, which a short last arc needs), and the forward tree is CONNECTed to each new one at
///   once.
/// - A velocity constraint holds along a whole step (checked at its ends and middle); a step
///   too fast for one is tried shorter, like a step whose projection moves too far.
/// - GoalTest waits at the goal (or at the trees' junction) as long as the restrictions say the
///   end cannot come yet, then runs the full check (checkPath); on a joined path the flags after
///   the junction are evaluated again in forward time.

#include <string_view>

#include "stratagem/planning/planner.h"
#include "stratagem/planning/planning_problem.h"

namespace stratagem::planning {

/// Which search a TdcspRrt runs.
struct SearchVariant {
  /// A backward tree from sampled goal configurations, joined by CONNECT (the forward tree
  /// also tests the goal itself); otherwise one forward tree with the goal test on every new
  /// node. TDCSP-RRT searches with one tree when the end carries no constraints: a backward
  /// tree from arbitrary configurations cannot meet what held-still groups keep.
  bool bidirectional = true;
  /// TDCSP-RRT. False: the plain baseline — no projection onto constraints, no temporal
  /// pruning, every joint some arc may move moves; each path the trees join is given the
  /// same full check, until one passes or the budget ends.
  bool constraint_aware = true;
};

/// The planner names of the variants: "tdcsp-birrt", "tdcsp-rrt", "birrt" (and "rrt" for the
/// unidirectional plain search).
std::string_view plannerName(SearchVariant variant);

/// TDCSP-RRT on one problem (which must outlive it). Deterministic: the parameters' seed fixes
/// the plan.
class TdcspRrt final : public Planner {
 public:
  /// A planner of `variant` for `problem`.
  TdcspRrt(const PlanningProblem& problem, SearchVariant variant);
  /// plannerName(variant).
  std::string_view name() const override { return plannerName(variant_); }
  /// Plans until solved or `termination` says stop. Statuses: kTemporallyInconsistent (the
  /// network alone has no assignment; the conflict is named), kInvalidStart (collision, or a
  /// constraint that must hold at t = 0 fails), kInvalidGoal (no goal configuration could be
  /// sampled within the budget), kTimeout, kSolved.
  Plan solve(const Termination& termination) override;

 private:
  const PlanningProblem& problem_;
  SearchVariant variant_;
};

}  // namespace stratagem::planning
