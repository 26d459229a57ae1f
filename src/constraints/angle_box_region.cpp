#include "stratagem/constraints/angle_box_region.h"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include "geometry.h"
#include "stratagem/core/error.h"
#include "stratagem/core/pose.h"

namespace stratagem::constraints {
namespace {

constexpr double kTwoPi = 2 * kPi;

/// The width of an arc, at most a full turn.
double arcWidth(double min, double max) { return std::min(max - min, kTwoPi); }

}  // namespace

AngleBoxRegion::AngleBoxRegion(Eigen::VectorXd min, Eigen::VectorXd max)
    : Region(static_cast<int>(min.size()), static_cast<int>(min.size())),
      min_(std::move(min)),
      max_(std::move(max)) {
  if (min_.size() == 0 || min_.size() != max_.size()) {
    throw UsageError("angle box region: min and max must have the same non-zero size");
  }
  for (Eigen::Index i = 0; i < min_.size(); ++i) {
    if (!std::isfinite(min_[i]) || !std::isfinite(max_[i]) || min_[i] > max_[i]) {
      throw UsageError("angle box region: need finite min <= max in component " +
                       std::to_string(i));
    }
  }
}

double AngleBoxRegion::excess(Eigen::Index i, double value) const {
  const double width = max_[i] - min_[i];
  if (width >= kTwoPi) return 0;
  double offset = std::fmod(value - min_[i], kTwoPi);  // angle from min, in [0, 2 pi)
  if (offset < 0) offset += kTwoPi;
  const double past_max = offset - width;
  const double before_min = kTwoPi - offset;
  if (past_max <= kBoundaryTolerance || before_min <= kBoundaryTolerance) return 0;
  return past_max <= before_min ? past_max : -before_min;
}

bool AngleBoxRegion::doContains(const ConstVectorRef& value) const {
  for (Eigen::Index i = 0; i < value.size(); ++i) {
    if (excess(i, value[i]) != 0) return false;
  }
  return true;
}

void AngleBoxRegion::doError(const ConstVectorRef& value, VectorRef error,
                             MatrixRef derivative) const {
  derivative.setZero();
  for (Eigen::Index i = 0; i < value.size(); ++i) {
    error[i] = excess(i, value[i]);
    if (error[i] != 0) derivative(i, i) = 1;
  }
}

double AngleBoxRegion::doDepth(const ConstVectorRef& value) const {
  double depth = infinityOf<double>();
  for (Eigen::Index i = 0; i < value.size(); ++i) {
    const double width = max_[i] - min_[i];
    if (width >= kTwoPi) continue;
    double offset = std::fmod(value[i] - min_[i], kTwoPi);  // angle from min, in [0, 2 pi)
    if (offset < 0) offset += kTwoPi;
    depth = std::min({depth, offset, width - offset});
  }
  return depth;
}

void AngleBoxRegion::doClosestPoint(const ConstVectorRef& value, VectorRef closest) const {
  for (Eigen::Index i = 0; i < value.size(); ++i) closest[i] = value[i] - excess(i, value[i]);
}

bool AngleBoxRegion::doSample(Rng& rng, const SamplingBounds*, VectorRef value) const {
  for (Eigen::Index i = 0; i < value.size(); ++i) {
    value[i] = wrapAngle(rng.uniform(min_[i], min_[i] + arcWidth(min_[i], max_[i])));
  }
  return true;
}

double AngleBoxRegion::doVolume(const SamplingBounds*) const {
  double volume = 1;
  for (Eigen::Index i = 0; i < min_.size(); ++i) volume *= arcWidth(min_[i], max_[i]);
  return volume;
}

}  // namespace stratagem::constraints
