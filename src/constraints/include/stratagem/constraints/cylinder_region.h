#pragma once
/// @file The cylinder region of Table I: a cylindrical shell about the region frame's z axis.

#include "stratagem/constraints/region.h"
#include "stratagem/core/interval_union.h"

namespace stratagem::constraints {

/// r_in <= |(v_x, v_y)| <= r_out and z_min <= v_z <= z_max (FORMATS.md "cylinder"), for
/// positions and for the vector itself of a velocity, force or torque. The error is
/// v - closestPoint(v); on the axis (with r_in > 0) the closest point is taken towards +x and
/// the derivative across the axis is the identity.
class CylinderRegion final : public Region {
 public:
  /// The shell of radii [r_in, r_out] between heights [z_min, z_max]; throws UsageError unless
  /// 0 <= r_in <= r_out with r_in finite, and z_min <= z_max, z_min < +inf, z_max > -inf.
  CylinderRegion(Interval<double> radius, Interval<double> z);

  /// [r_in, r_out].
  const Interval<double>& radius() const { return radius_; }
  /// [z_min, z_max].
  const Interval<double>& z() const { return z_; }
  /// Whether r_out, z_min and z_max are finite.
  bool isBounded() const override;

 private:
  bool doContains(const ConstVectorRef& value) const override;
  void doError(const ConstVectorRef& value, VectorRef error, MatrixRef derivative) const override;
  void doClosestPoint(const ConstVectorRef& value, VectorRef closest) const override;
  double doDepth(const ConstVectorRef& value) const override;
  bool doSample(Rng& rng, const SamplingBounds* bounds, VectorRef value) const override;
  double doVolume(const SamplingBounds* bounds) const override;

  Interval<double> radius_;
  Interval<double> z_;
};

}  // namespace stratagem::constraints
