#include "stratagem/constraints/sphere_region.h"

#include <algorithm>
#include <cmath>

#include "geometry.h"
#include "stratagem/core/error.h"
#include "stratagem/core/pose.h"

namespace stratagem::constraints {
namespace {

/// The closest point of the shell's meridian section (an annulus) to (rho, z).
detail::MeridianProjection project(const Interval<double>& radius, const detail::Meridian& m) {
  const Eigen::Vector2d p(m.rho, m.z);
  const double norm = p.norm();
  const double target = std::clamp(norm, radius.lo, radius.hi);
  const double scale = target / norm;
  if (norm == 0 || !std::isfinite(scale)) {  // the centre: every direction is closest
    return {{target, 0}, Eigen::Matrix2d::Zero()};
  }
  const Eigen::Vector2d u = p / norm;
  return {scale * p, scale * (Eigen::Matrix2d::Identity() - u * u.transpose())};
}

}  // namespace

SphereRegion::SphereRegion(Interval<double> radius) : Region(3, 3), radius_(radius) {
  if (!(0 <= radius_.lo && radius_.lo <= radius_.hi) || !std::isfinite(radius_.lo)) {
    throw UsageError("sphere region: need 0 <= r_in <= r_out with r_in finite");
  }
}

bool SphereRegion::isBounded() const { return std::isfinite(radius_.hi); }

bool SphereRegion::doContains(const ConstVectorRef& value) const {
  return detail::withinTolerance(value.norm(), radius_.lo, radius_.hi);
}

void SphereRegion::doError(const ConstVectorRef& value, VectorRef error,
                           MatrixRef derivative) const {
  if (doContains(value)) {
    error.setZero();
    derivative.setZero();
    return;
  }
  const Eigen::Vector3d v = value;
  const detail::Meridian m = detail::meridianOf(v);
  detail::liftError(v, m, project(radius_, m), error, derivative);
}

double SphereRegion::doDepth(const ConstVectorRef& value) const {
  const double r = value.norm();
  return std::min(radius_.hi - r, radius_.lo > 0 ? r - radius_.lo : infinityOf<double>());
}

void SphereRegion::doClosestPoint(const ConstVectorRef& value, VectorRef closest) const {
  if (doContains(value)) {
    closest = value;
    return;
  }
  const detail::Meridian m = detail::meridianOf(value);
  closest = detail::liftPoint(m, project(radius_, m).point);
}

bool SphereRegion::doSample(Rng& rng, const SamplingBounds* bounds, VectorRef value) const {
  if (bounds) {
    return detail::sampleByRejection(
        rng, bounds->lo(), bounds->hi(), [this](const Eigen::Vector3d& p) { return doContains(p); },
        value);
  }
  const double lo3 = std::pow(radius_.lo, 3);
  const double r = std::cbrt(rng.uniform(lo3, std::pow(radius_.hi, 3)));
  value = r * detail::uniformDirection(rng, -1, 1);
  return true;
}

double SphereRegion::doVolume(const SamplingBounds* bounds) const {
  if (!bounds) return 4 * kPi / 3 * (std::pow(radius_.hi, 3) - std::pow(radius_.lo, 3));
  // Integrate the area of the annulus cut at height z by the bounds' xy rectangle.
  const Eigen::Vector2d lo = bounds->lo().head<2>();
  const Eigen::Vector2d hi = bounds->hi().head<2>();
  const double z_lo = std::max(bounds->lo().z(), -radius_.hi);
  const double z_hi = std::min(bounds->hi().z(), radius_.hi);
  if (z_lo >= z_hi) return 0;
  detail::BreakPoints breaks(z_lo, z_hi);
  for (const double r : {radius_.lo, radius_.hi}) {
    breaks.add(-r);
    breaks.add(r);
    for (const double d : detail::rectangleBreakRadii(lo, hi)) {
      if (d < r) {
        breaks.add(-std::sqrt(r * r - d * d));
        breaks.add(std::sqrt(r * r - d * d));
      }
    }
  }
  const auto slice = [&](double z) {
    const double in = std::sqrt(std::max(0.0, radius_.lo * radius_.lo - z * z));
    const double out = std::sqrt(std::max(0.0, radius_.hi * radius_.hi - z * z));
    return detail::annulusRectangleArea({in, out}, lo, hi);
  };
  return breaks.integrate(slice, (hi - lo).prod());
}

}  // namespace stratagem::constraints
