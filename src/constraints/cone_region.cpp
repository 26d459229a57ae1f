#include "stratagem/constraints/cone_region.h"

#include <algorithm>
#include <cmath>

#include "geometry.h"
#include "stratagem/core/error.h"
#include "stratagem/core/pose.h"

namespace stratagem::constraints {
namespace {

constexpr double kInf = infinityOf<double>();
constexpr Interval<double> kEmpty{kInf, -kInf};

/// The values of t >= 0 for which the ray t * d (d = (rho, z) direction) lies in heights z.
Interval<double> rayRange(const Eigen::Vector2d& d, const Interval<double>& z) {
  const double c = d.y();
  if (c > 0) return {std::max(0.0, z.lo / c), z.hi / c};
  if (c < 0) return {std::max(0.0, z.hi / c), z.lo / c};
  return z.contains(0) ? Interval<double>{0, kInf} : kEmpty;
}

/// Keeps in best the closest point to p of the segment {o + t d : t in range} when it is
/// closer than best_distance (squared).
void keepCloserOnSegment(const Eigen::Vector2d& p, const Eigen::Vector2d& o,
                         const Eigen::Vector2d& d, const Interval<double>& range,
                         double& best_distance, detail::MeridianProjection& best) {
  if (range.empty()) return;
  const double t = std::clamp((p - o).dot(d), range.lo, range.hi);
  const Eigen::Vector2d q = o + t * d;
  const double distance = (p - q).squaredNorm();
  if (distance >= best_distance) return;
  best_distance = distance;
  best.point = q;
  // Inside the segment the projection slides along it; at an end it stays put.
  best.jacobian =
      range.lo < t && t < range.hi ? Eigen::Matrix2d(d * d.transpose()) : Eigen::Matrix2d::Zero();
}

/// A cut-off cone turned to open upwards: rho in [h tan_lo, h tan_hi] at heights h in
/// `height`, z = sign * h.
struct Upright {
  double tan_lo;
  double tan_hi;
  Interval<double> height;
  double sign;
};

/// The upright form of a bounded cone with (sin, cos) of its half angles and its z range.
Upright uprightForm(const Eigen::Vector2d& lo, const Eigen::Vector2d& hi,
                    const Interval<double>& z) {
  if (hi.y() > 0) return {lo.x() / lo.y(), hi.x() / hi.y(), {std::max(z.lo, 0.0), z.hi}, 1};
  return {hi.x() / -hi.y(), lo.x() / -lo.y(), {std::max(-z.hi, 0.0), -z.lo}, -1};
}

}  // namespace

ConeRegion::ConeRegion(Interval<double> half_angle, Interval<double> z)
    : Region(3, 3),
      half_angle_(half_angle),
      z_(z),
      sin_cos_min_(detail::sinCosSnapped(half_angle.lo)),
      sin_cos_max_(detail::sinCosSnapped(half_angle.hi)) {
  if (!(0 <= half_angle_.lo && half_angle_.lo <= half_angle_.hi && half_angle_.hi <= kPi)) {
    throw UsageError("cone region: need 0 <= a_min <= a_max <= pi");
  }
  if (!(z_.lo <= z_.hi) || z_.lo == kInf || z_.hi == -kInf) {
    throw UsageError("cone region: need z_min <= z_max, z_min < +inf, z_max > -inf");
  }
  // Up to 90 degrees the cone lies in z >= 0, from 90 degrees on in z <= 0.
  if ((sin_cos_max_.y() >= 0 && z_.hi < 0) || (sin_cos_min_.y() <= 0 && z_.lo > 0)) {
    throw UsageError("cone region: the z range misses the cone (empty region)");
  }
}

bool ConeRegion::isBounded() const {
  return (sin_cos_max_.y() > 0 && std::isfinite(z_.hi)) ||
         (sin_cos_min_.y() < 0 && std::isfinite(z_.lo));
}

Interval<double> ConeRegion::sliceRadii(double z) const {
  const double s_lo = sin_cos_min_.x(), c_lo = sin_cos_min_.y();
  const double s_hi = sin_cos_max_.x(), c_hi = sin_cos_max_.y();
  if (z > 0) {  // the angle grows from 0 towards 90 degrees with rho
    if (c_lo <= 0) return kEmpty;
    return {z * s_lo / c_lo, c_hi > 0 ? z * s_hi / c_hi : kInf};
  }
  if (z < 0) {  // the angle falls from 180 towards 90 degrees with rho
    if (c_hi >= 0) return kEmpty;
    return {z * s_hi / c_hi, c_lo < 0 ? z * s_lo / c_lo : kInf};
  }
  return c_lo >= 0 && c_hi <= 0 ? Interval<double>{0, kInf} : Interval<double>{0, 0};
}

detail::MeridianProjection ConeRegion::project(double rho, double z) const {
  // The meridian section is convex: its closest point lies on one of its edges, the two rays
  // of the half angles and the cuts at z_min and z_max.
  const Eigen::Vector2d p(rho, z);
  detail::MeridianProjection best{p, Eigen::Matrix2d::Zero()};
  double best_distance = kInf;
  for (const Eigen::Vector2d* d : {&sin_cos_min_, &sin_cos_max_}) {
    keepCloserOnSegment(p, Eigen::Vector2d::Zero(), *d, rayRange(*d, z_), best_distance, best);
  }
  for (const double cut : {z_.lo, z_.hi}) {
    if (std::isfinite(cut)) {
      keepCloserOnSegment(p, {0, cut}, Eigen::Vector2d::UnitX(), sliceRadii(cut), best_distance,
                          best);
    }
  }
  return best;
}

bool ConeRegion::doContains(const ConstVectorRef& value) const {
  if (!detail::withinTolerance(value.z(), z_.lo, z_.hi)) return false;
  const double rho = std::hypot(value.x(), value.y());
  if (rho == 0 && value.z() == 0) return true;  // the apex
  return detail::withinTolerance(std::atan2(rho, value.z()), half_angle_.lo, half_angle_.hi);
}

void ConeRegion::doError(const ConstVectorRef& value, VectorRef error, MatrixRef derivative) const {
  if (doContains(value)) {
    error.setZero();
    derivative.setZero();
    return;
  }
  const Eigen::Vector3d v = value;
  const detail::Meridian m = detail::meridianOf(v);
  detail::liftError(v, m, project(m.rho, m.z), error, derivative);
}

double ConeRegion::doDepth(const ConstVectorRef& value) const {
  // In the meridian plane: the distance to each bounding ray from the apex (the axis and its
  // opposite bound nothing), and to each bounding height.
  const detail::Meridian m = detail::meridianOf(value);
  const double length = std::hypot(m.rho, m.z);
  const double theta = std::atan2(m.rho, m.z);
  const auto toRay = [&](double angle) {
    const double apart = std::abs(theta - angle);
    return apart >= kPi / 2 ? length : length * std::sin(apart);
  };
  const double inner = half_angle_.lo > 0 ? toRay(half_angle_.lo) : infinityOf<double>();
  const double outer = half_angle_.hi < kPi ? toRay(half_angle_.hi) : infinityOf<double>();
  return std::min({inner, outer, m.z - z_.lo, z_.hi - m.z});
}

void ConeRegion::doClosestPoint(const ConstVectorRef& value, VectorRef closest) const {
  if (doContains(value)) {
    closest = value;
    return;
  }
  const detail::Meridian m = detail::meridianOf(value);
  closest = detail::liftPoint(m, project(m.rho, m.z).point);
}

bool ConeRegion::doSample(Rng& rng, const SamplingBounds* bounds, VectorRef value) const {
  if (bounds) {
    Interval<double> z{std::max(z_.lo, bounds->lo().z()), std::min(z_.hi, bounds->hi().z())};
    if (sin_cos_max_.y() > 0) z.lo = std::max(z.lo, 0.0);
    if (sin_cos_min_.y() < 0) z.hi = std::min(z.hi, 0.0);
    const double rho = std::max(sliceRadii(z.lo).hi, sliceRadii(z.hi).hi);
    const Eigen::Vector3d lo = bounds->lo().cwiseMax(Eigen::Vector3d(-rho, -rho, z.lo));
    const Eigen::Vector3d hi = bounds->hi().cwiseMin(Eigen::Vector3d(rho, rho, z.hi));
    return detail::sampleByRejection(
        rng, lo, hi, [this](const Eigen::Vector3d& p) { return doContains(p); }, value);
  }
  // Uniform: the cut at height h has area proportional to h^2, and rho^2 is uniform in it.
  const Upright u = uprightForm(sin_cos_min_, sin_cos_max_, z_);
  const double h = std::cbrt(rng.uniform(std::pow(u.height.lo, 3), std::pow(u.height.hi, 3)));
  const double rho = h * std::sqrt(rng.uniform(u.tan_lo * u.tan_lo, u.tan_hi * u.tan_hi));
  const Eigen::Vector2d azimuth = detail::uniformAzimuth(rng);
  value = Eigen::Vector3d(rho * azimuth.x(), rho * azimuth.y(), u.sign * h);
  return true;
}

double ConeRegion::doVolume(const SamplingBounds* bounds) const {
  if (!bounds) {
    const Upright u = uprightForm(sin_cos_min_, sin_cos_max_, z_);
    return kPi / 3 * (u.tan_hi * u.tan_hi - u.tan_lo * u.tan_lo) *
           (std::pow(u.height.hi, 3) - std::pow(u.height.lo, 3));
  }
  // Integrate the area of the annulus cut at height z by the bounds' xy rectangle.
  const Eigen::Vector2d lo = bounds->lo().head<2>();
  const Eigen::Vector2d hi = bounds->hi().head<2>();
  const Interval<double> z{std::max(z_.lo, bounds->lo().z()), std::min(z_.hi, bounds->hi().z())};
  if (z.lo >= z.hi) return 0;
  detail::BreakPoints breaks(z.lo, z.hi);
  breaks.add(0);
  for (const Eigen::Vector2d* d : {&sin_cos_min_, &sin_cos_max_}) {
    if (d->x() == 0 || d->y() == 0) continue;
    const double slope = d->x() / std::abs(d->y());  // rho per unit of |z| along the ray
    for (const double radius : detail::rectangleBreakRadii(lo, hi)) {
      breaks.add(radius / slope);
      breaks.add(-radius / slope);
    }
  }
  const auto slice = [&](double height) {
    return detail::annulusRectangleArea(sliceRadii(height), lo, hi);
  };
  return breaks.integrate(slice, (hi - lo).prod());
}

}  // namespace stratagem::constraints
