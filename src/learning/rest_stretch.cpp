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
    Channel position, orientation;
    std::vector<double> distances, angles;
    for (std::size_t i = 0; i < raw.size(); ++i) {
      position.values.push_back(mean[i].position);
      orientation.orientations.push_back(mean[i].orientation);
      distances.push_back((raw[i].position - mean[i].position).norm());
      angles.push_back(raw[i].orientation.angularDistance(mean[i].orientation));
    }
    position.tolerance = tolerance(median(std::move(distances)) / kMedianPerSigma3d);
    orientation.tolerance = tolerance(median(std::move(angles)) / kMedianPerSigma3d);
    channels_.push_back(std::move(position));
    channels_.push_back(std::move(orientation));
  }
  for (const auto& [hand, raw] : demo.joints) {
    const std::vector<Eigen::VectorXd>& mean = smoothed.joints.at(hand);
    Channel joints{mean, {}, 0};
    double sigma = 0;
    for (Eigen::Index j = 0; raw.size() > 0 && j < raw.front().size(); ++j) {
      std::vector<double> residuals;
      for (std::size_t i = 0; i < raw.size(); ++i)
        residuals.push_back(std::abs(raw[i][j] - mean[i][j]));
      sigma = std::max(sigma, median(std::move(residuals)) / kMedianPerSigma1d);
    }
    joints.tolerance = tolerance(sigma);
    channels_.push_back(std::move(joints));
  }
}

std::size_t RestFinder::restingMiddle(SampleRange stretch, std::size_t fallback) const {
  const auto [first, last] = stretch;
  std::size_t best_first = fallback, best_length = 0;
  for (std::size_t s = first; s <= last && last - s + 1 > best_length; ++s) {
    std::size_t e = s;
    // Per value channel, the least and largest value seen from s on.
    std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> bounds;
    for (const Channel& c : channels_)
      if (!c.values.empty()) bounds.emplace_back(c.values[s], c.values[s]);
    while (e + 1 <= last) {
      bool still = true;
      std::size_t b = 0;
      for (const Channel& c : channels_) {
        if (c.values.empty()) {
          still = still && c.orientations[e + 1].angularDistance(c.orientations[s]) <= c.tolerance;
          continue;
        }
        auto& [low, high] = bounds[b++];
        low = low.cwiseMin(c.values[e + 1]);
        high = high.cwiseMax(c.values[e + 1]);
        still = still && (high - low).maxCoeff() <= c.tolerance;
      }
      if (!still) break;
      ++e;
    }
    if (e - s + 1 > best_length) {
      best_length = e - s + 1;
      best_first = s;
    }
  }
  if (best_length < window_samples_) return fallback;
  return best_first + (best_length - 1) / 2;
}

}  // namespace stratagem::learning
