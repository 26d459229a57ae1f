#include "stratagem/execution/reference_trajectory.h"

#include <algorithm>

#include "stratagem/core/error.h"

namespace stratagem::execution {
namespace {

/// Points closer in time than this to the one before are merged into it, s.
constexpr double kSameTime = 1e-9;

/// The Fritsch–Butland slope at an interior knot between secants `before` (over `h0` s) and
/// `after` (over `h1` s): their weighted harmonic mean, 0 at a local extremum or a hold.
double interiorSlope(double before, double after, double h0, double h1) {
  if (before * after <= 0) return 0;
  const double w1 = 2 * h1 + h0, w2 = h1 + 2 * h0;
  return (w1 + w2) / (w1 / before + w2 / after);
}

}  // namespace

ReferenceTrajectory::ReferenceTrajectory(const planning::TimedPath& path) {
  if (path.times.empty() || path.times.size() != path.configurations.size()) {
    throw UsageError("reference: a path of at least one point, one time per point, is needed");
  }
  std::vector<std::size_t> kept{0};
  for (std::size_t k = 1; k < path.times.size(); ++k) {
    if (path.times[k] < path.times[k - 1]) throw UsageError("reference: times must not decrease");
    if (path.times[k] - path.times[kept.back()] > kSameTime) kept.push_back(k);
  }
  const Eigen::Index dof = path.configurations.front().size();
  const Eigen::Index n = static_cast<Eigen::Index>(kept.size());
  values_.resize(dof, n);
  slopes_ = Eigen::MatrixXd::Zero(dof, n);  // at rest at both ends
  for (Eigen::Index k = 0; k < n; ++k) {
    times_.push_back(path.times[kept[static_cast<std::size_t>(k)]]);
    values_.col(k) = path.configurations[kept[static_cast<std::size_t>(k)]];
  }
  for (Eigen::Index k = 1; k + 1 < n; ++k) {
    const double h0 = times_[k] - times_[k - 1], h1 = times_[k + 1] - times_[k];
    for (Eigen::Index i = 0; i < dof; ++i) {
      const double before = (values_(i, k) - values_(i, k - 1)) / h0;
      const double after = (values_(i, k + 1) - values_(i, k)) / h1;
      slopes_(i, k) = interiorSlope(before, after, h0, h1);
    }
  }
}

std::size_t ReferenceTrajectory::segment(double t) const {
  if (cursor_ + 1 < times_.size() && times_[cursor_] <= t && t < times_[cursor_ + 1]) {
    return cursor_;
  }
  if (cursor_ + 2 < times_.size() && times_[cursor_ + 1] <= t && t < times_[cursor_ + 2]) {
    return ++cursor_;
  }
  const auto after = std::upper_bound(times_.begin(), times_.end(), t);
  cursor_ = static_cast<std::size_t>(after - times_.begin()) - 1;
  return cursor_;
}

void ReferenceTrajectory::evaluate(double t, ReferenceState& out) const {
  if (t <= times_.front() || t >= times_.back()) {
    out.q = t <= times_.front() ? values_.col(0) : values_.col(values_.cols() - 1);
    out.qd.setZero();
    out.qdd.setZero();
    return;
  }
  const std::size_t k = segment(t);
  const Eigen::Index a = static_cast<Eigen::Index>(k), b = a + 1;
  const double h = times_[k + 1] - times_[k];
  const double s = (t - times_[k]) / h, s2 = s * s, s3 = s2 * s;
  // cubic Hermite basis: values, first and second derivatives in s
  const double p00 = 2 * s3 - 3 * s2 + 1, p10 = s3 - 2 * s2 + s, p01 = -2 * s3 + 3 * s2,
               p11 = s3 - s2;
  const double d00 = 6 * s2 - 6 * s, d10 = 3 * s2 - 4 * s + 1, d11 = 3 * s2 - 2 * s;
  const double a00 = 12 * s - 6, a10 = 6 * s - 4, a11 = 6 * s - 2;
  out.q = p00 * values_.col(a) + p01 * values_.col(b) +
          h * (p10 * slopes_.col(a) + p11 * slopes_.col(b));
  out.qd =
      (d00 / h) * (values_.col(a) - values_.col(b)) + d10 * slopes_.col(a) + d11 * slopes_.col(b);
  out.qdd = (a00 / (h * h)) * (values_.col(a) - values_.col(b)) +
            (1 / h) * (a10 * slopes_.col(a) + a11 * slopes_.col(b));
}

}  // namespace stratagem::execution
