#pragma once
/// @file The box region of Table I over values of any dimension: positions, velocities, forces
/// and torques (3 components) and joint values (one per joint).

#include <Eigen/Core>

#include "stratagem/constraints/region.h"

namespace stratagem::constraints {

/// min <= v <= max per component (FORMATS.md "box"); bounds may be infinite. The error is
/// v - clamp(v, min, max), its derivative diagonal (1 where a component is clamped).
class BoxRegion final : public Region {
 public:
  /// The box [min, max], in the value's units (radians for joints); throws UsageError unless
  /// min and max have the same non-zero size and min <= max, min < +inf, max > -inf, no NaN.
  BoxRegion(Eigen::VectorXd min, Eigen::VectorXd max);

  /// Lower bounds per component (may be -inf).
  const Eigen::VectorXd& min() const { return min_; }
  /// Upper bounds per component (may be +inf).
  const Eigen::VectorXd& max() const { return max_; }
  /// Whether every bound is finite.
  bool isBounded() const override { return min_.allFinite() && max_.allFinite(); }

 private:
  bool doContains(const ConstVectorRef& value) const override;
  void doError(const ConstVectorRef& value, VectorRef error, MatrixRef derivative) const override;
  void doClosestPoint(const ConstVectorRef& value, VectorRef closest) const override;
  double doDepth(const ConstVectorRef& value) const override;
  bool doSample(Rng& rng, const SamplingBounds* bounds, VectorRef value) const override;
  double doVolume(const SamplingBounds* bounds) const override;

  Eigen::VectorXd min_;
  Eigen::VectorXd max_;
};

}  // namespace stratagem::constraints
