#pragma once
/// @file A box over angles that wrap around: the orientation box of Table I over roll, pitch and
/// yaw in the region frame (FORMATS.md "orientation"), usable for any vector of angles.

#include <Eigen/Core>

#include "stratagem/constraints/region.h"

namespace stratagem::constraints {

/// Angles (radians) each within [min_i, max_i] modulo 2 pi: a yaw box [170, 190] degrees holds
/// -175 degrees. A component whose width max_i - min_i reaches 2 pi is free. The error of a
/// component is the signed angle from the nearer end of its arc (positive past max_i), so
/// e = v - closestPoint(v) where the closest point is the end's representative nearest v, and
/// the derivative is diagonal (1 where a component is outside). Components are independent:
/// the box is taken over rpy coordinates as given (rpyFromRotation's pitch lies in
/// [-pi/2, pi/2]; its second representation (r + pi, pi - p, y + pi) is not considered).
class AngleBoxRegion final : public Region {
 public:
  /// The box [min, max] in radians; throws UsageError unless min and max have the same
  /// non-zero size, are finite and min <= max.
  AngleBoxRegion(Eigen::VectorXd min, Eigen::VectorXd max);

  /// Lower ends, radians.
  const Eigen::VectorXd& min() const { return min_; }
  /// Upper ends, radians.
  const Eigen::VectorXd& max() const { return max_; }
  /// Always true: angles are bounded.
  bool isBounded() const override { return true; }

 private:
  bool doContains(const ConstVectorRef& value) const override;
  void doError(const ConstVectorRef& value, VectorRef error, MatrixRef derivative) const override;
  void doClosestPoint(const ConstVectorRef& value, VectorRef closest) const override;
  double doDepth(const ConstVectorRef& value) const override;
  bool doSample(Rng& rng, const SamplingBounds* bounds, VectorRef value) const override;
  double doVolume(const SamplingBounds* bounds) const override;

  /// The signed angle of component i of value outside its arc, 0 inside (tolerance applied).
  double excess(Eigen::Index i, double value) const;

  Eigen::VectorXd min_;
  Eigen::VectorXd max_;
};

}  // namespace stratagem::constraints
