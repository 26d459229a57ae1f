#include "stratagem/constraints/box_region.h"

#include <algorithm>
#include <string>
#include <utility>

#include "geometry.h"
#include "stratagem/core/error.h"

namespace stratagem::constraints {
namespace {

/// Component i of the box, cut by the sampling bounds when there are any.
Interval<double> cutRange(const Eigen::VectorXd& min, const Eigen::VectorXd& max,
                          const SamplingBounds* bounds, Eigen::Index i) {
  if (!bounds) return {min[i], max[i]};
  return {std::max(min[i], bounds->lo()[i]), std::min(max[i], bounds->hi()[i])};
}

}  // namespace

BoxRegion::BoxRegion(Eigen::VectorXd min, Eigen::VectorXd max)
    : Region(static_cast<int>(min.size()), static_cast<int>(min.size())),
      min_(std::move(min)),
      max_(std::move(max)) {
  if (min_.size() == 0 || min_.size() != max_.size()) {
    throw UsageError("box region: min and max must have the same non-zero size");
  }
  for (Eigen::Index i = 0; i < min_.size(); ++i) {
    if (!(min_[i] <= max_[i]) || min_[i] == infinityOf<double>() ||
        max_[i] == -infinityOf<double>()) {
      throw UsageError("box region: need min <= max, min < +inf, max > -inf in component " +
                       std::to_string(i));
    }
  }
}

bool BoxRegion::doContains(const ConstVectorRef& value) const {
  for (Eigen::Index i = 0; i < value.size(); ++i) {
    if (!detail::withinTolerance(value[i], min_[i], max_[i])) return false;
  }
  return true;
}

void BoxRegion::doError(const ConstVectorRef& value, VectorRef error, MatrixRef derivative) const {
  derivative.setZero();
  if (doContains(value)) {
    error.setZero();
    return;
  }
  for (Eigen::Index i = 0; i < value.size(); ++i) {
    error[i] = value[i] - std::clamp(value[i], min_[i], max_[i]);
    derivative(i, i) = 1 - detail::clampSlope(value[i], min_[i], max_[i]);
  }
}

double BoxRegion::doDepth(const ConstVectorRef& value) const {
  double depth = infinityOf<double>();
  for (Eigen::Index i = 0; i < value.size(); ++i) {
    depth = std::min({depth, value[i] - min_[i], max_[i] - value[i]});
  }
  return depth;
}

void BoxRegion::doClosestPoint(const ConstVectorRef& value, VectorRef closest) const {
  if (doContains(value)) {
    closest = value;
  } else {
    closest = value.cwiseMax(min_).cwiseMin(max_);
  }
}

bool BoxRegion::doSample(Rng& rng, const SamplingBounds* bounds, VectorRef value) const {
  for (Eigen::Index i = 0; i < value.size(); ++i) {
    const Interval<double> range = cutRange(min_, max_, bounds, i);
    if (range.empty()) return false;
    value[i] = rng.uniform(range.lo, range.hi);
  }
  return true;
}

double BoxRegion::doVolume(const SamplingBounds* bounds) const {
  double volume = 1;
  for (Eigen::Index i = 0; i < min_.size(); ++i) {
    const Interval<double> range = cutRange(min_, max_, bounds, i);
    if (range.lo >= range.hi) return 0;  // also avoids 0 * inf
    volume *= range.hi - range.lo;
  }
  return volume;
}

}  // namespace stratagem::constraints
