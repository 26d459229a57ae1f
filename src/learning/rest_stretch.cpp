#include "rest_stretch.h"

#include <algorithm>
#include <cmath>

#include "stratagem/core/error.h"
#include "stratagem/learning/smoothing.h"

namespace stratagem::learning {
namespace {

/// A Gaussian's standard deviation from the median of |x| (one axis) or of |x| in 3 axes.
constexpr double kMedianPerSigma1d = 0.6745;
constexpr double kMedianPerSigma3d = 1.5382;

/// Least tolerance: a noise-free demonstration rests where its values repeat, up to rounding.
constexpr double kLeastTolerance = 1e-9;

double median(std::vector<double> values) {
  if (values.empty()) return 0;
  const auto middle = values.begin() + static_cast<std::ptrdiff_t>(values.size() / 2);
  std::nth_element(values.begin(), middle, values.end());
  return *middle;
}

std::size_t windowSamples(const std::vector<double>& times, double half_window_s) {
  std::vector<double> steps;
  for (std::size_t i = 1; i < times.size(); ++i) steps.push_back(times[i] - times[i - 1]);
  const double step = median(std::move(steps));
  return step > 0 ? static_cast<std::size_t>(std::lround(2 * half_window_s / step)) + 1 : 1;
}

}  // namespace

RestFinder::RestFinder(const Demonstration& demo, double half_window_s) {
  if (!(half_window_s > 0) || !std::isfinite(half_window_s))
    throw UsageError("RestFinder: the half-window must be finite and > 0");
  const Demonstration smoothed = smoothedDemonstration(demo, half_window_s);
  window_samples_ = windowSamples(demo.times, half_window_s);
  const double per_window = kRestNoiseMultiple / std::sqrt(static_cast<double>(window_samples_));
  const auto tolerance = [&](double sigma) {
    return std::max(per_window * sigma, kLeastTolerance);
  };
  for (const auto& [entity, raw] : demo.poses) {
    const std::vector<PoseSample>& mean = smoothed.poses.at(entity);
    ValueChannel position;
    OrientationChannel orientation;
    std::vector<double> distances, angles;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      position.values.push_back(mean[i].position);
      orientation.orientations.push_back(mean[i].orientation);
      distances.push_back((raw[i].position - mean[i].position).norm());
      angles.push_back(raw[i].orientation.angularDistance(mean[i].orientation));
    }
    position.tolerance = tolerance(median(std::move(distances)) / kMedianPerSigma3d);
    orientation.tolerance = tolerance(median(std::move(angles)) / kMedianPerSigma3d);
    values_.push_back(std::move(position));
    orientations_.push_back(std::move(orientation));
  }
  for (const auto& [hand, raw] : demo.joints) {
    const std::vector<Eigen::VectorXd>& mean = smoothed.joints.at(hand);
    double sigma = 0;
    for (Eigen::Index j = 0; !raw.empty() && j < raw.front().size(); ++j) {
      std::vector<double> residuals;
      for (std::size_t i = 0; i < raw.size(); ++i)
        residuals.push_back(std::abs(raw[i][j] - mean[i][j]));
      sigma = std::max(sigma, median(std::move(residuals)) / kMedianPerSigma1d);
    }
    values_.push_back({mean, tolerance(sigma)});
  }
}

std::size_t RestFinder::restsUntil(std::size_t first, std::size_t last) const {
  std::vector<Eigen::VectorXd> low, high;  // per value channel, the range seen from `first`
  for (const ValueChannel& c : values_) {
    low.push_back(c.values[first]);
    high.push_back(c.values[first]);
  }
  std::size_t until = first;
  for (; until < last; ++until) {
    const std::size_t next = until + 1;
    for (std::size_t k = 0; k < values_.size(); ++k) {
      low[k] = low[k].cwiseMin(values_[k].values[next]);
      high[k] = high[k].cwiseMax(values_[k].values[next]);
      if ((high[k] - low[k]).maxCoeff() > values_[k].tolerance) return until;
    }
    for (const OrientationChannel& c : orientations_)
      if (c.orientations[next].angularDistance(c.orientations[first]) > c.tolerance) return until;
  }
  return until;
}

std::size_t RestFinder::restingMiddle(SampleRange stretch, std::size_t fallback) const {
  const auto [first, last] = stretch;
  std::size_t best_first = fallback, best_length = 0;
  for (std::size_t s = first; s <= last && last - s + 1 > best_length; ++s) {
    const std::size_t length = restsUntil(s, last) - s + 1;
    if (length > best_length) {
      best_length = length;
      best_first = s;
    }
  }
  if (best_length < window_samples_) return fallback;
  return best_first + (best_length - 1) / 2;
}

}  // namespace stratagem::learning
