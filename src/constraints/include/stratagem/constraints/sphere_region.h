#pragma once
/// @file The sphere region of Table I: a spherical shell about the region frame's origin.

#include "stratagem/constraints/region.h"
#include "stratagem/core/interval_union.h"

namespace stratagem::constraints {

/// r_in <= |v| <= r_out (FORMATS.md "sphere"), for positions and for the vector itself of a
/// velocity, force or torque. The error is v - closestPoint(v), the radial displacement to the
/// shell; at the centre (with r_in > 0) the closest point is taken at r_in along +x and the
/// derivative is the identity.
class SphereRegion final : public Region {
 public:
  /// The shell of radii [r_in, r_out] (the value's units); throws UsageError unless
  /// 0 <= r_in <= r_out and r_in is finite (r_out may be +inf).
  explicit SphereRegion(Interval<double> radius);

  /// [r_in, r_out].
  const Interval<double>& radius() const { return radius_; }
  /// Whether r_out is finite.
  bool isBounded() const override;

 private:
  bool doContains(const ConstVectorRef& value) const override;
  void doError(const ConstVectorRef& value, VectorRef error, MatrixRef derivative) const override;
  void doClosestPoint(const ConstVectorRef& value, VectorRef closest) const override;
  double doDepth(const ConstVectorRef& value) const override;
  bool doSample(Rng& rng, const SamplingBounds* bounds, VectorRef value) const override;
  double doVolume(const SamplingBounds* bounds) const override;

  Interval<double> radius_;
};

}  // namespace stratagem::constraints
