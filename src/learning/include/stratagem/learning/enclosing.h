#pragma once
/// @file Exact smallest enclosing circles (2-D) and balls (3-D): Welzl's randomised algorithm
/// (E. Welzl, "Smallest enclosing disks (balls and ellipsoids)", 1991) in its incremental form,
/// expected linear time over a random order of the points drawn from a seeded Rng. The ball
/// whose boundary passes through a support set of up to D + 1 points is solved exactly in
/// their affine hull; affinely dependent support sets (which exact arithmetic never produces
/// but rounding may) take the least-squares centre. The returned radius is the largest
/// distance from the centre to any point, so every point lies inside up to rounding.

#include <Eigen/Core>
#include <span>

#include "stratagem/core/rng.h"

namespace stratagem::learning {

/// A ball in D dimensions: centre and radius (same units as the points).
template <int D>
struct EnclosingBall {
  Eigen::Matrix<double, D, 1> centre = Eigen::Matrix<double, D, 1>::Zero();  ///< the centre
  double radius = 0;                                                         ///< >= 0
};

/// A circle in the plane.
using Circle = EnclosingBall<2>;
/// A ball in space.
using Ball = EnclosingBall<3>;

/// The smallest circle enclosing `points` (non-empty and finite; throws UsageError otherwise). The
/// result does not depend on rng beyond rounding.
Circle minimumEnclosingCircle(std::span<const Eigen::Vector2d> points, Rng& rng);
/// The smallest ball enclosing `points` (non-empty and finite; throws UsageError otherwise). The
/// result does not depend on rng beyond rounding.
Ball minimumEnclosingBall(std::span<const Eigen::Vector3d> points, Rng& rng);

/// As minimumEnclosingCircle, without allocating: shuffles `points` in place.
Circle minimumEnclosingCircleInPlace(std::span<Eigen::Vector2d> points, Rng& rng);
/// As minimumEnclosingBall, without allocating: shuffles `points` in place.
Ball minimumEnclosingBallInPlace(std::span<Eigen::Vector3d> points, Rng& rng);

}  // namespace stratagem::learning
