#pragma once
/// @file Rosenbrock's method of rotating coordinates (H. H. Rosenbrock, "An automatic method for
/// finding the greatest or least value of a function", The Computer Journal 3(3), 1960): a
/// derivative-free local minimiser. Each direction of an orthonormal set is probed in turn; a
/// success (a strictly lower value) moves there and expands that direction's step, a failure
/// reverses and contracts it. A stage ends once every direction has had a success and a
/// failure; the directions are then rotated so that the first points along the stage's total
/// progress (Gram-Schmidt on the accumulated moves, ordered by their length), and the search
/// goes on. Section VI of the paper optimises the frame of a constrained region with it.

#include <Eigen/Core>
#include <cstdint>
#include <functional>

#include "stratagem/core/termination.h"

namespace stratagem::learning {

/// The function to minimise: R^n -> R. It may return +infinity for infeasible points (they
/// count as failures); it must not return NaN.
using Objective = std::function<double(const Eigen::VectorXd&)>;

/// Parameters and stopping rules of minimizeRosenbrock.
struct RosenbrockOptions {
  /// Stop after this many evaluations of the objective (the first, at x0, included); >= 1.
  std::uint64_t max_evaluations = 10000;
  /// Converged once every step length is below this (in the units of x; scale the parameters
  /// so that one tolerance suits them all); > 0.
  double step_tolerance = 1e-9;
  /// A successful step is multiplied by this (Rosenbrock's alpha = 3); > 1.
  double expansion = 3.0;
  /// A failed step is multiplied by minus this (Rosenbrock's beta = 0.5); in (0, 1).
  double contraction = 0.5;
};

/// What minimizeRosenbrock found.
struct RosenbrockResult {
  Eigen::VectorXd x;              ///< the best point evaluated
  double value = 0;               ///< the objective at x
  std::uint64_t evaluations = 0;  ///< objective evaluations spent
  int stages = 0;                 ///< stages completed (rotations of the directions)
  /// kNone when the steps converged; kIterationCap at max_evaluations (or the termination's
  /// own cap, counted in evaluations); else the termination's reason.
  StopReason stop = StopReason::kNone;
};

/// Minimises `objective` from x0 with Rosenbrock's method, starting with the coordinate axes
/// as directions and `initial_steps` (same size as x0, every entry non-zero) as their step
/// lengths. Stops when the steps converge, after options.max_evaluations evaluations, or when
/// `termination` says so (checked with the number of evaluations). Throws UsageError for an
/// empty x0, steps of another size or with a zero, and options out of range.
RosenbrockResult minimizeRosenbrock(const Objective& objective, const Eigen::VectorXd& x0,
                                    const Eigen::VectorXd& initial_steps,
                                    const RosenbrockOptions& options = {},
                                    const Termination& termination = Termination());

}  // namespace stratagem::learning
