#include "stratagem/learning/smoothing.h"

#include <cmath>

#include "stratagem/core/error.h"

namespace stratagem::learning {
namespace {

/// The sample ranges [first, last] within the half-window of each sample (times increasing).
struct Windows {
  std::vector<std::size_t> first, last;
};

Windows windows(const std::vector<double>& times, double half_window_s) {
  half_window_s += 1e-9;  // a sample exactly half a window away, rounding aside, is in it
  Windows w;
  std::size_t lo = 0, hi = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    while (times[i] - times[lo] > half_window_s) ++lo;
    while (hi + 1 < times.size() && times[hi + 1] - times[i] <= half_window_s) ++hi;
    w.first.push_back(lo);
    w.last.push_back(hi);
  }
  return w;
}

/// The moving mean of a series of vectors (Eigen fixed or dynamic).
template <typename Vector>
std::vector<Vector> movingMean(const std::vector<Vector>& series, const Windows& w) {
  std::vector<Vector> out;
  out.reserve(series.size());
  for (std::size_t i = 0; i < series.size(); ++i) {
    Vector sum = series[w.first[i]];
    for (std::size_t j = w.first[i] + 1; j <= w.last[i]; ++j) sum += series[j];
    out.push_back(sum / static_cast<double>(w.last[i] - w.first[i] + 1));
  }
  return out;
}

std::vector<PoseSample> movingMean(const std::vector<PoseSample>& series, const Windows& w) {
  std::vector<PoseSample> out(series.size());
  for (std::size_t i = 0; i < series.size(); ++i) {
    Eigen::Vector3d position = Eigen::Vector3d::Zero();
    Eigen::Vector4d q = Eigen::Vector4d::Zero();
    const Eigen::Vector4d& middle = series[i].orientation.coeffs();
    for (std::size_t j = w.first[i]; j <= w.last[i]; ++j) {
      position += series[j].position;
      const Eigen::Vector4d& c = series[j].orientation.coeffs();
      q += c.dot(middle) < 0 ? Eigen::Vector4d(-c) : c;
    }
    out[i].position = position / static_cast<double>(w.last[i] - w.first[i] + 1);
    out[i].orientation = Eigen::Quaterniond(q.normalized());
  }
  return out;
}

}  // namespace

Demonstration smoothedDemonstration(const Demonstration& demo, double half_window_s) {
  if (!(half_window_s >= 0) || !std::isfinite(half_window_s))
    throw UsageError("smoothedDemonstration: the half-window must be finite and >= 0");
  if (half_window_s == 0) return demo;
  const Windows w = windows(demo.times, half_window_s);
  Demonstration smoothed = demo;
  for (auto& [entity, poses] : smoothed.poses) poses = movingMean(poses, w);
  for (auto& [hand, joints] : smoothed.joints) joints = movingMean(joints, w);
  for (auto& [sensor, forces] : smoothed.forces) forces = movingMean(forces, w);
  return smoothed;
}

}  // namespace stratagem::learning
