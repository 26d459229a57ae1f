#pragma once
/// @file The cone region of Table I for directions: the axes of a frame, and the direction of a
/// velocity, force or torque.

#include "stratagem/constraints/region.h"
#include "stratagem/core/interval_union.h"

namespace stratagem::constraints {

/// The non-zero vectors v whose angle from +z lies in [a_min, a_max] (FORMATS.md "cone", for
/// direction quantities); only the direction counts, not the length. The zero vector, which
/// has no direction, is taken as pointing along +z. The error is one scalar, the angle by which
/// v lies outside (theta - a_max above, theta - a_min below: negative), and its derivative is
/// d theta / dv (1 x 3); on the z axis it is taken towards +x, at v = 0 it is zero. The volume
/// is the solid angle 2 pi (cos a_min - cos a_max); samples are unit vectors. The closest
/// point is the nearest direction of the cone at v's length (unit length for v = 0).
class DirectionConeRegion final : public Region {
 public:
  /// The directions within half angles [a_min, a_max] of +z (radians); throws UsageError
  /// unless 0 <= a_min <= a_max <= pi.
  explicit DirectionConeRegion(Interval<double> half_angle);

  /// [a_min, a_max], radians.
  const Interval<double>& halfAngle() const { return half_angle_; }
  /// Always true: directions are bounded.
  bool isBounded() const override { return true; }

 private:
  bool doContains(const ConstVectorRef& value) const override;
  void doError(const ConstVectorRef& value, VectorRef error, MatrixRef derivative) const override;
  void doClosestPoint(const ConstVectorRef& value, VectorRef closest) const override;
  double doDepth(const ConstVectorRef& value) const override;
  bool doSample(Rng& rng, const SamplingBounds* bounds, VectorRef value) const override;
  double doVolume(const SamplingBounds* bounds) const override;

  /// The half angle nearest to theta (the end of [a_min, a_max] it lies beyond).
  double nearestAngle(double theta) const;

  Interval<double> half_angle_;
};

}  // namespace stratagem::constraints
