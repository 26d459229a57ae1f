#pragma once
// Plans built by hand for the post-processing tests (no planner): a path at ticks, proven by
// the full consistency check.
#include <Eigen/Core>
#include <vector>

#include "stratagem/planning/planner.h"
#include "stratagem/planning/planning_problem.h"

namespace stratagem::test {

/// A path from `start` out and back along a staircase: `legs` legs of `leg_ticks` ticks each
/// moving configuration index a, then b, then a, ... by +step per tick, then as many legs
/// moving them by -step, back to `start`. One tick moves one index by |step|.
std::vector<Eigen::VectorXd> zigZag(const Eigen::VectorXd& start, int a, int b, double step,
                                    int leg_ticks, int legs);

/// The flags of a path at ticks (tick-major, evaluateArcFlags at every tick).
std::vector<std::uint8_t> pathFlags(const planning::PlanningProblem& problem,
                                    const std::vector<Eigen::VectorXd>& path);

/// `path` as a plan: solved with the node ticks checkPath proves, or kTimeout when it does
/// not prove consistent.
planning::Plan provenPlan(const planning::PlanningProblem& problem,
                          std::vector<Eigen::VectorXd> path);

}  // namespace stratagem::test
