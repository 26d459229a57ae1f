#include "stratagem/constraints/cylinder_region.h"

#include <algorithm>
#include <cmath>

#include "geometry.h"
#include "stratagem/core/error.h"
#include "stratagem/core/pose.h"

namespace stratagem::constraints {

CylinderRegion::CylinderRegion(Interval<double> radius, Interval<double> z)
    : Region(3, 3), radius_(radius), z_(z) {
  if (!(0 <= radius_.lo && radius_.lo <= radius_.hi) || !std::isfinite(radius_.lo)) {
    throw UsageError("cylinder region: need 0 <= r_in <= r_out with r_in finite");
  }
  if (!(z_.lo <= z_.hi) || z_.lo == infinityOf<double>() || z_.hi == -infinityOf<double>()) {
    throw UsageError("cylinder region: need z_min <= z_max, z_min < +inf, z_max > -inf");
  }
}

bool CylinderRegion::isBounded() const {
  return std::isfinite(radius_.hi) && std::isfinite(z_.lo) && std::isfinite(z_.hi);
}

bool CylinderRegion::doContains(const ConstVectorRef& value) const {
  return detail::withinTolerance(std::hypot(value.x(), value.y()), radius_.lo, radius_.hi) &&
         detail::withinTolerance(value.z(), z_.lo, z_.hi);
}

void CylinderRegion::doError(const ConstVectorRef& value, VectorRef error,
                             MatrixRef derivative) const {
  if (doContains(value)) {
    error.setZero();
    derivative.setZero();
    return;
  }
  const Eigen::Vector3d v = value;
  const detail::Meridian m = detail::meridianOf(v);
  const detail::MeridianProjection p{
      {std::clamp(m.rho, radius_.lo, radius_.hi), std::clamp(m.z, z_.lo, z_.hi)},
      Eigen::Vector2d(detail::clampSlope(m.rho, radius_.lo, radius_.hi),
                      detail::clampSlope(m.z, z_.lo, z_.hi))
          .asDiagonal()};
  detail::liftError(v, m, p, error, derivative);
}

double CylinderRegion::doDepth(const ConstVectorRef& value) const {
  const double rho = std::hypot(value[0], value[1]);
  const double inner = radius_.lo > 0 ? rho - radius_.lo : infinityOf<double>();
  return std::min({radius_.hi - rho, inner, value[2] - z_.lo, z_.hi - value[2]});
}

void CylinderRegion::doClosestPoint(const ConstVectorRef& value, VectorRef closest) const {
  if (doContains(value)) {
    closest = value;
    return;
  }
  const detail::Meridian m = detail::meridianOf(value);
  closest = detail::liftPoint(
      m, {std::clamp(m.rho, radius_.lo, radius_.hi), std::clamp(m.z, z_.lo, z_.hi)});
}

bool CylinderRegion::doSample(Rng& rng, const SamplingBounds* bounds, VectorRef value) const {
  if (bounds) {
    const Eigen::Vector3d lo =
        bounds->lo().cwiseMax(Eigen::Vector3d(-radius_.hi, -radius_.hi, z_.lo));
    const Eigen::Vector3d hi =
        bounds->hi().cwiseMin(Eigen::Vector3d(radius_.hi, radius_.hi, z_.hi));
    return detail::sampleByRejection(
        rng, lo, hi, [this](const Eigen::Vector3d& p) { return doContains(p); }, value);
  }
  const double rho = std::sqrt(rng.uniform(radius_.lo * radius_.lo, radius_.hi * radius_.hi));
  const Eigen::Vector2d azimuth = detail::uniformAzimuth(rng);
  value = Eigen::Vector3d(rho * azimuth.x(), rho * azimuth.y(), rng.uniform(z_.lo, z_.hi));
  return true;
}

double CylinderRegion::doVolume(const SamplingBounds* bounds) const {
  if (!bounds) return kPi * (radius_.hi * radius_.hi - radius_.lo * radius_.lo) * (z_.hi - z_.lo);
  const double height = std::min(z_.hi, bounds->hi().z()) - std::max(z_.lo, bounds->lo().z());
  if (height <= 0) return 0;
  return height *
         detail::annulusRectangleArea(radius_, bounds->lo().head<2>(), bounds->hi().head<2>());
}

}  // namespace stratagem::constraints
