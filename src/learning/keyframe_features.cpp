#include "stratagem/learning/keyframe_features.h"

#include <algorithm>
#include <cmath>
#include <cstddef>
#include <optional>

#include "stratagem/core/error.h"

namespace stratagem::learning {
namespace {

using Series = std::vector<double>;

enum BaseFeature { kMinSpeed, kLocalMin, kMinAngularSpeed, kApertureSpeed, kForceChange, kPause };

/// The sample interval [times[i], times[i + 1]] holding t (clamped) and t's fraction in it.
struct Bracket {
  std::size_t i = 0;
  double u = 0.0;
};

Bracket bracket(const std::vector<double>& times, double t) {
  if (t <= times.front()) return {0, 0.0};
  if (t >= times.back()) return {times.size() - 2, 1.0};
  const auto next = std::upper_bound(times.begin(), times.end(), t);
  const auto i = static_cast<std::size_t>(next - times.begin()) - 1;
  return {i, (t - times[i]) / (times[i + 1] - times[i])};
}

/// The rate of `series` at every time: the distance between its values at t - h and t + h
/// (clamped to the demonstration) over the time between them.
template <class Value, class Blend, class Distance>
Series windowRates(const std::vector<double>& times, const std::vector<Value>& series, double h,
                   Blend blend, Distance distance) {
  const auto at = [&](double t) {
    const Bracket b = bracket(times, t);
    return blend(series[b.i], series[b.i + 1], b.u);
  };
  Series rates(times.size());
  for (std::size_t i = 0; i < times.size(); ++i) {
    const double t0 = std::max(times[i] - h, times.front());
    const double t1 = std::min(times[i] + h, times.back());
    rates[i] = distance(at(t0), at(t1)) / (t1 - t0);
  }
  return rates;
}

PoseSample blendPoses(const PoseSample& a, const PoseSample& b, double u) {
  return {a.position + u * (b.position - a.position), a.orientation.slerp(u, b.orientation)};
}

template <class Value>
Value lerp(const Value& a, const Value& b, double u) {
  return a + u * (b - a);
}

/// `rates` divided by their largest value, or nothing when that is at most `still`.
std::optional<Series> normalised(Series rates, double still) {
  const double largest = *std::max_element(rates.begin(), rates.end());
  if (!(largest > still)) return std::nullopt;
  for (double& r : rates) r /= largest;
  return rates;
}

/// True when rates[i] is the smallest of the rates within [t_i - h, t_i + h].
bool isLocalMinimum(const std::vector<double>& times, const Series& rates, std::size_t i,
                    double h) {
  for (std::size_t j = i; j-- > 0 && times[i] - times[j] <= h;)
    if (rates[j] < rates[i]) return false;
  for (std::size_t j = i + 1; j < times.size() && times[j] - times[i] <= h; ++j)
    if (rates[j] < rates[i]) return false;
  return true;
}

/// The elementwise smallest of `all`, or zeros when it is empty.
Series smallest(const std::vector<Series>& all, std::size_t n) {
  if (all.empty()) return Series(n, 0.0);
  Series result = all.front();
  for (const Series& s : all)
    for (std::size_t i = 0; i < n; ++i) result[i] = std::min(result[i], s[i]);
  return result;
}

/// The elementwise largest of `all`, or zeros when it is empty.
Series largest(const std::vector<Series>& all, std::size_t n) {
  Series result(n, 0.0);
  for (const Series& s : all)
    for (std::size_t i = 0; i < n; ++i) result[i] = std::max(result[i], s[i]);
  return result;
}

void setColumn(Eigen::MatrixXd& base, BaseFeature column, const Series& values) {
  for (std::size_t i = 0; i < values.size(); ++i)
    base(static_cast<Eigen::Index>(i), column) = values[i];
}

/// The pose-based columns: speeds, local minima, angular speeds and pauses.
void poseFeatures(const Demonstration& demo, const KeyframeFeatureOptions& options,
                  Eigen::MatrixXd& base) {
  const std::vector<double>& times = demo.times;
  const double h = options.half_window_seconds;
  std::vector<Series> speeds, angular;
  Series local(times.size(), 0.0), pause(times.size(), 0.0);
  for (const auto& [entity, poses] : demo.poses) {
    const Series v = windowRates(times, poses, h, blendPoses, [](const auto& a, const auto& b) {
      return (a.position - b.position).norm();
    });
    const Series w = windowRates(times, poses, h, blendPoses, [](const auto& a, const auto& b) {
      return a.orientation.angularDistance(b.orientation);
    });
    if (auto n = normalised(w, options.still_angular_speed)) angular.push_back(*n);
    auto n = normalised(v, options.still_speed);
    if (!n) continue;
    speeds.push_back(*n);
    for (std::size_t i = 0; i < times.size(); ++i) {
      local[i] += isLocalMinimum(times, v, i, h) ? 1.0 : 0.0;
      pause[i] += v[i] < options.pause_speed ? 1.0 : 0.0;
    }
  }
  const double moving = std::max<double>(1.0, static_cast<double>(speeds.size()));
  for (std::size_t i = 0; i < times.size(); ++i) {
    local[i] /= moving;
    pause[i] /= moving;
  }
  setColumn(base, kMinSpeed, smallest(speeds, times.size()));
  setColumn(base, kLocalMin, local);
  setColumn(base, kMinAngularSpeed, smallest(angular, times.size()));
  setColumn(base, kPause, pause);
}

/// The joint and force columns: grasp aperture change and force magnitude change.
void handFeatures(const Demonstration& demo, const KeyframeFeatureOptions& options,
                  Eigen::MatrixXd& base) {
  const std::vector<double>& times = demo.times;
  const double h = options.half_window_seconds;
  std::vector<Series> apertures, forces;
  for (const auto& [hand, joints] : demo.joints) {
    const Series rates = windowRates(times, joints, h, lerp<Eigen::VectorXd>,
                                     [](const auto& a, const auto& b) { return (a - b).norm(); });
    if (auto n = normalised(rates, options.still_joint_speed)) apertures.push_back(*n);
  }
  for (const auto& [sensor, series] : demo.forces) {
    Series magnitudes;
    for (const Eigen::Vector3d& f : series) magnitudes.push_back(f.norm());
    const Series rates = windowRates(times, magnitudes, h, lerp<double>,
                                     [](double a, double b) { return std::abs(a - b); });
    if (auto n = normalised(rates, options.still_force_rate)) forces.push_back(*n);
  }
  setColumn(base, kApertureSpeed, largest(apertures, times.size()));
  setColumn(base, kForceChange, largest(forces, times.size()));
}

void checkOptions(const KeyframeFeatureOptions& options) {
  if (!(options.half_window_seconds > 0) || !(options.context_step_seconds > 0) ||
      options.context < 0)
    throw UsageError("keyframe features: half window and context step must be > 0, context >= 0");
}

void checkDemonstration(const Demonstration& demo) {
  const std::size_t n = demo.times.size();
  if (n < 2) throw UsageError("keyframe features: a demonstration needs at least two times");
  const auto fits = [n](const auto& series) {
    return std::all_of(series.begin(), series.end(),
                       [n](const auto& entry) { return entry.second.size() == n; });
  };
  if (!fits(demo.poses) || !fits(demo.joints) || !fits(demo.forces))
    throw UsageError("keyframe features: a series of '" + demo.name +
                     "' does not have one sample per time");
}

/// The base features of every context slice, interpolated from `base` at the shifted times.
Eigen::MatrixXd withContext(const std::vector<double>& times, const Eigen::MatrixXd& base,
                            const KeyframeFeatureOptions& options) {
  const Eigen::Index width = base.cols();
  Eigen::MatrixXd values(base.rows(), width * (2 * options.context + 1));
  for (Eigen::Index i = 0; i < base.rows(); ++i) {
    for (int j = -options.context; j <= options.context; ++j) {
      const Bracket b =
          bracket(times, times[static_cast<std::size_t>(i)] + j * options.context_step_seconds);
      const auto row = static_cast<Eigen::Index>(b.i);
      values.block(i, (j + options.context) * width, 1, width) =
          (1 - b.u) * base.row(row) + b.u * base.row(row + 1);
    }
  }
  return values;
}

}  // namespace

const std::vector<std::string>& keyframeBaseFeatureNames() {
  static const std::vector<std::string> names{"min_speed",      "local_min",    "min_angular_speed",
                                              "aperture_speed", "force_change", "pause"};
  return names;
}

std::vector<std::string> keyframeFeatureNames(const KeyframeFeatureOptions& options) {
  checkOptions(options);
  std::vector<std::string> names;
  for (int j = -options.context; j <= options.context; ++j)
    for (const std::string& base : keyframeBaseFeatureNames())
      names.push_back(base + "@" + std::to_string(j));
  return names;
}

KeyframeFeatures keyframeFeatures(const Demonstration& demo,
                                  const KeyframeFeatureOptions& options) {
  checkOptions(options);
  checkDemonstration(demo);
  Eigen::MatrixXd base(static_cast<Eigen::Index>(demo.times.size()),
                       static_cast<Eigen::Index>(keyframeBaseFeatureNames().size()));
  poseFeatures(demo, options, base);
  handFeatures(demo, options, base);
  return {keyframeFeatureNames(options), demo.times, withContext(demo.times, base, options)};
}

}  // namespace stratagem::learning
