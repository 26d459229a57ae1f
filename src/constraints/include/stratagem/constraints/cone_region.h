#pragma once
/// @file The cone region of Table I for positions: a solid cone with its apex at the region
/// frame's origin around +z, optionally cut to a z range.

#include <Eigen/Core>

#include "stratagem/constraints/region.h"
#include "stratagem/core/interval_union.h"

namespace stratagem::constraints {

namespace detail {
struct MeridianProjection;
}  // namespace detail

/// The points v whose angle from +z lies in [a_min, a_max] (the apex, v = 0, included) and
/// with z_min <= v_z <= z_max (FORMATS.md "cone", for positions). The error is
/// v - closestPoint(v), the displacement to the nearest point of the (convex) meridian
/// section, lifted about z; on the axis the closest point is taken towards +x.
class ConeRegion final : public Region {
 public:
  /// The cone of half angles [a_min, a_max] (radians, 0 <= a_min <= a_max <= pi; within 1e-12
  /// of 90 degrees counts as exactly 90) cut to z in [z_min, z_max]. Throws UsageError on bad
  /// parameters (z as for CylinderRegion) and when the cut leaves nothing: a_max <= 90 degrees
  /// (the cone lies in z >= 0) with z_max < 0, or a_min >= 90 degrees with z_min > 0.
  explicit ConeRegion(Interval<double> half_angle,
                      Interval<double> z = {-infinityOf<double>(), infinityOf<double>()});

  /// [a_min, a_max], radians.
  const Interval<double>& halfAngle() const { return half_angle_; }
  /// [z_min, z_max].
  const Interval<double>& z() const { return z_; }
  /// Whether the cone is cut off: it opens upwards (a_max < 90 degrees) with z_max finite, or
  /// downwards (a_min > 90 degrees) with z_min finite.
  bool isBounded() const override;

 private:
  bool doContains(const ConstVectorRef& value) const override;
  void doError(const ConstVectorRef& value, VectorRef error, MatrixRef derivative) const override;
  void doClosestPoint(const ConstVectorRef& value, VectorRef closest) const override;
  double doDepth(const ConstVectorRef& value) const override;
  bool doSample(Rng& rng, const SamplingBounds* bounds, VectorRef value) const override;
  double doVolume(const SamplingBounds* bounds) const override;

  /// The radii [rho_lo, rho_hi] of the cone's cut at height z (empty when it misses it).
  Interval<double> sliceRadii(double z) const;
  /// The closest point of the meridian section to (rho, z) and its derivative.
  detail::MeridianProjection project(double rho, double z) const;

  Interval<double> half_angle_;
  Interval<double> z_;
  Eigen::Vector2d sin_cos_min_;  ///< (sin, cos) of a_min, snapped
  Eigen::Vector2d sin_cos_max_;  ///< (sin, cos) of a_max, snapped
};

}  // namespace stratagem::constraints
