#pragma once
/// @file The OMPL baseline (DESIGN.md, "baselines"): OMPL 1.5's RRTConnect on an
/// ompl::base::ProjectedStateSpace whose constraint is the stacked region error of the one motion
/// arc of a single-arc strategy. OMPL stays inside the implementation: this header names none of
/// its types.

#include <cstddef>
#include <string>
#include <string_view>

#include "stratagem/planning/planner.h"
#include "stratagem/planning/planning_problem.h"

namespace stratagem::planning {

/// RRTConnect (OMPL) on the projected constraint manifold of one arc, the baseline
/// "ompl-projected".
///
/// Applies to single-arc problems: ignoring the [0, 0] arcs that carry node constraints, exactly
/// one arc is left, its constraints can all be projected (no velocity constraint) and they leave a
/// manifold of dimension >= 1 (fewer error rows than movable joints). Otherwise solve() returns
/// kUnsupported saying why.
///
/// The ambient space is the arc's movable joints within their limits (the other joints stay at
/// the start); the constraint's function and Jacobian are the arc's stacked region error
/// (constraints::evaluateSet), its projection is the problem's projector (OMPL's own Newton
/// iteration stops at an error norm of 1e-4, ours when the constraints hold exactly, as the path
/// check needs). A state is valid when it is within the limits, satisfies the arc's constraints
/// and is collision-free. The goal is a set of configurations drawn before planning with
/// constraints::constrainedSample on the arc's constraints and the target's (problem.goalSet())
/// from the start. The manifold step delta is set so that consecutive states of a discrete
/// geodesic differ by at most a tick's step limit per joint. The path RRTConnect returns is
/// shortened by OMPL's PathSimplifier (reduceVertices, shortcutPath: its edges stay geodesics
/// checked by the motion validator), densified along those same geodesics, one tick per state,
/// every state checked again, held at the end until the target's earliest possible tick, and
/// given to checkPath. A path that fails any of this is dropped and RRTConnect starts afresh
/// (with a new sampler seed) while the budget lasts.
///
/// Determinism: all randomness flows from parameters().seed through our Rng. The ambient state
/// sampler — the one RRTConnect draws from through OMPL's ProjectedStateSampler, which has no
/// randomness of its own — is made by a custom allocator and seeded with a fresh draw each time
/// it is allocated; the rng_ members of RRTConnect and of the PathSimplifier are seeded too; goal
/// sampling and projection use split streams; OMPL's nearest-neighbour structure for non-metric
/// spaces (SqrtApprox) draws nothing. OMPL's process-wide seed is never touched.
class OmplProjectedPlanner final : public Planner {
 public:
  /// A planner for `problem` (which must outlive it); whether it applies is decided here.
  explicit OmplProjectedPlanner(const PlanningProblem& problem);

  /// "ompl-projected".
  std::string_view name() const override { return "ompl-projected"; }
  /// Plans until a path passes the full check or `termination` says stop; each RRTConnect
  /// iteration (each evaluation of OMPL's termination condition) counts one iteration. OMPL's
  /// console is silenced meanwhile. kInvalidStart when the start is outside the limits,
  /// collides or violates the arc's or the start node's constraints; kInvalidGoal when no goal
  /// configuration was found; kTemporallyInconsistent when AC-3 empties a restriction of the
  /// network. Stats: tree sizes from OMPL's PlannerData (summed over restarts), projections and
  /// collision checks of planning and densifying.
  Plan solve(const Termination& termination) override;
  /// Why the problem is not supported (empty when it is).
  const std::string& unsupportedReason() const { return unsupported_; }

 private:
  const PlanningProblem& problem_;
  std::size_t arc_ = 0;  ///< the motion arc, an arc of problem_.graph()
  std::string unsupported_;
};

}  // namespace stratagem::planning
