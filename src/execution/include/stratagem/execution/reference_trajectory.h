#pragma once
/// @file The smooth reference an executor tracks: a timed path interpolated per configuration
/// index by a monotone cubic (piecewise cubic Hermite, Fritsch–Butland slopes), with its
/// velocity and acceleration for the controller's feed-forward.
///
/// Why this interpolant: it passes through every planned point at its planned time (the node
/// times are kept), never overshoots the planned values between two points (a joint held still
/// on the plan stays exactly still, a constraint the points keep is not left by a bulge), is
/// continuous in velocity, and is local (a point only shapes the two segments beside it). The
/// path is at rest before its first point and after its last.

#include <Eigen/Core>
#include <cstddef>
#include <vector>

#include "stratagem/planning/planner.h"

namespace stratagem::execution {

/// Position, velocity and acceleration of a reference at one time (rad, rad/s, rad/s^2; m for
/// sliders), one entry per configuration index.
struct ReferenceState {
  Eigen::VectorXd q;    ///< position
  Eigen::VectorXd qd;   ///< velocity
  Eigen::VectorXd qdd;  ///< acceleration
  /// Sized for `dof` configuration indices, zero.
  explicit ReferenceState(Eigen::Index dof = 0)
      : q(Eigen::VectorXd::Zero(dof)),
        qd(Eigen::VectorXd::Zero(dof)),
        qdd(Eigen::VectorXd::Zero(dof)) {}
};

/// The monotone cubic through a timed path (see the file comment). Points closer in time than
/// 1e-9 s to the one before are merged into it.
class ReferenceTrajectory {
 public:
  /// An empty reference (evaluate() must not be called).
  ReferenceTrajectory() = default;
  /// The reference through `path` (at least one point, times non-decreasing; UsageError
  /// otherwise).
  explicit ReferenceTrajectory(const planning::TimedPath& path);

  /// Writes the reference at time `t` (seconds on the path's clock) into `out`, which must be
  /// sized for the path's configuration (no allocation). Before the first point and after the
  /// last: that point, at rest.
  void evaluate(double t, ReferenceState& out) const;

  /// The configuration size.
  Eigen::Index dof() const { return values_.rows(); }

 private:
  /// The segment k with times_[k] <= t < times_[k + 1] (t inside the span).
  std::size_t segment(double t) const;

  std::vector<double> times_;       ///< the knots
  Eigen::MatrixXd values_;          ///< dof x knots: the planned points
  Eigen::MatrixXd slopes_;          ///< dof x knots: the velocity at each knot
  mutable std::size_t cursor_ = 0;  ///< the last segment found (times mostly increase)
};

}  // namespace stratagem::execution
