#include "stratagem/constraints/direction_cone_region.h"

#include <algorithm>
#include <cmath>

#include "geometry.h"
#include "stratagem/core/error.h"
#include "stratagem/core/pose.h"

namespace stratagem::constraints {
namespace {

/// The angle of v from +z, in [0, pi] (0 for v = 0).
double polarAngle(const detail::Meridian& m) { return std::atan2(m.rho, m.z); }

}  // namespace

DirectionConeRegion::DirectionConeRegion(Interval<double> half_angle)
    : Region(3, 1), half_angle_(half_angle) {
  if (!(0 <= half_angle_.lo && half_angle_.lo <= half_angle_.hi && half_angle_.hi <= kPi)) {
    throw UsageError("direction cone region: need 0 <= a_min <= a_max <= pi");
  }
}

double DirectionConeRegion::nearestAngle(double theta) const {
  return std::clamp(theta, half_angle_.lo, half_angle_.hi);
}

bool DirectionConeRegion::doContains(const ConstVectorRef& value) const {
  const double theta = std::atan2(std::hypot(value.x(), value.y()), value.z());
  return detail::withinTolerance(theta, half_angle_.lo, half_angle_.hi);
}

void DirectionConeRegion::doError(const ConstVectorRef& value, VectorRef error,
                                  MatrixRef derivative) const {
  derivative.setZero();
  if (doContains(value)) {
    error.setZero();
    return;
  }
  const detail::Meridian m = detail::meridianOf(value);
  const double theta = polarAngle(m);
  error[0] = theta - nearestAngle(theta);
  // theta = atan2(rho, z): d theta = (z d rho - rho dz) / |v|^2, d rho along the radial.
  const double norm2 = m.rho * m.rho + m.z * m.z;
  const Eigen::RowVector3d slope =
      Eigen::RowVector3d(m.z * m.radial.x(), m.z * m.radial.y(), -m.rho) / norm2;
  if (slope.allFinite()) derivative = slope;
}

double DirectionConeRegion::doDepth(const ConstVectorRef& value) const {
  const double theta = polarAngle(detail::meridianOf(value));
  const double inner = half_angle_.lo > 0 ? theta - half_angle_.lo : infinityOf<double>();
  const double outer = half_angle_.hi < kPi ? half_angle_.hi - theta : infinityOf<double>();
  return std::min(inner, outer);
}

void DirectionConeRegion::doClosestPoint(const ConstVectorRef& value, VectorRef closest) const {
  if (doContains(value)) {
    closest = value;
    return;
  }
  const detail::Meridian m = detail::meridianOf(value);
  const double angle = nearestAngle(polarAngle(m));
  const double norm = std::hypot(m.rho, m.z);
  const double length = norm > 0 ? norm : 1;  // the zero vector: a unit vector
  closest = Eigen::Vector3d(length * std::sin(angle) * m.radial.x(),
                            length * std::sin(angle) * m.radial.y(), length * std::cos(angle));
}

bool DirectionConeRegion::doSample(Rng& rng, const SamplingBounds*, VectorRef value) const {
  value = detail::uniformDirection(rng, std::cos(half_angle_.hi), std::cos(half_angle_.lo));
  return true;
}

double DirectionConeRegion::doVolume(const SamplingBounds*) const {
  return 2 * kPi * (std::cos(half_angle_.lo) - std::cos(half_angle_.hi));
}

}  // namespace stratagem::constraints
