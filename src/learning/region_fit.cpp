#include "stratagem/learning/region_fit.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>

#include "stratagem/core/error.h"
#include "stratagem/core/pose.h"
#include "stratagem/learning/enclosing.h"

namespace stratagem::learning {
namespace {

using strategy::Region;
using strategy::RegionType;
using Points = std::vector<Eigen::Vector3d>;

constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// The first step of every Rosenbrock run: radians for angles, a fraction of the values'
/// extent for lengths.
constexpr double kFirstStep = 0.1;
/// A converged Rosenbrock run is restarted at most this often ...
constexpr int kMaxRestarts = 20;
/// ... while a restart improves the value by more than this fraction.
constexpr double kRestartGain = 1e-6;
/// The largest angle padding, degrees: position cones start within 45 degrees of their axis.
constexpr double kMaxAnglePaddingDeg = 45;

/// A fit in progress: its options and the optimisation spent so far.
struct Fit {
  const RegionFitOptions& options;
  const Termination& termination;
  std::uint64_t evaluations = 0;
  StopReason stop = StopReason::kNone;

  /// An outer bound, padded.
  double outer(double bound) const { return bound + options.padding; }
  /// An inner bound (>= 0), padded.
  double inner(double bound) const { return std::max(bound - options.padding, 0.0); }
  /// An outer angle (radians, <= pi), padded.
  double outerAngle(double angle) const {
    return std::min(angle + degToRad(options.angle_padding_deg), kPi);
  }
  /// An inner angle (radians, >= 0), padded.
  double innerAngle(double angle) const {
    return std::max(angle - degToRad(options.angle_padding_deg), 0.0);
  }
  /// Whether an inner bound whose hole measures `hole` of a region measuring `whole` without it
  /// is informative enough to keep.
  bool keepsInner(double hole, double whole) const {
    return whole > 0 && hole >= options.min_inner_fraction * whole;
  }
  /// Whether the region in the frame's own axes, of volume `in_frame_axes`, is taken instead of
  /// the optimised one (RegionFitOptions::axis_aligned_slack).
  bool takesFrameAxes(double in_frame_axes, double optimum) const {
    return in_frame_axes <= options.axis_aligned_slack * optimum;
  }
  /// Rosenbrock from x0, every first step kFirstStep, restarted from where it converged (with
  /// fresh steps and directions) while that still improves the value; counts evaluations and
  /// stop reasons.
  RosenbrockResult minimize(const Objective& objective, const Eigen::VectorXd& x0) {
    const Eigen::VectorXd steps = Eigen::VectorXd::Constant(x0.size(), kFirstStep);
    RosenbrockResult best = run(objective, x0, steps);
    for (int restart = 0; restart < kMaxRestarts && best.stop == StopReason::kNone; ++restart) {
      RosenbrockResult next = run(objective, best.x, steps);  // never worse than best
      const bool improved = next.value < best.value - kRestartGain * std::abs(best.value);
      best = std::move(next);
      if (!improved) break;
    }
    return best;
  }
  /// One Rosenbrock run; counts evaluations and stop reasons.
  RosenbrockResult run(const Objective& objective, const Eigen::VectorXd& x0,
                       const Eigen::VectorXd& steps) {
    RosenbrockResult result =
        minimizeRosenbrock(objective, x0, steps, options.rosenbrock, termination);
    evaluations += result.evaluations;
    if (stop == StopReason::kNone) stop = result.stop;
    return result;
  }
  /// The fit's result.
  FittedRegion result(Region region, double volume, std::size_t ignored = 0) const {
    return {std::move(region), volume, evaluations, stop, ignored};
  }
};

// ---- frames ----------------------------------------------------------------------------------

/// The rotation by the rotation vector w (|w| radians about w / |w|).
Eigen::Matrix3d rotationOf(const Eigen::Vector3d& w) {
  const double angle = w.norm();
  if (angle == 0) return Eigen::Matrix3d::Identity();
  return Eigen::AngleAxisd(angle, w / angle).toRotationMatrix();
}

/// `start` tilted by x = (theta_1, theta_2, ...) about its own x and y: its z axis moves.
Eigen::Matrix3d tilted(const Eigen::Matrix3d& start, const Eigen::VectorXd& x) {
  return start * rotationOf(Eigen::Vector3d(x[0], x[1], 0));
}

/// A rotation whose z axis is the unit vector `axis`.
Eigen::Matrix3d frameAlong(const Eigen::Vector3d& axis) {
  return Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::UnitZ(), axis).toRotationMatrix();
}

/// A region frame as the file writes it, and the rotation and origin that pose stands for.
struct WrittenFrame {
  Pose pose;                 ///< xyz in the values' units, rpy in degrees
  Eigen::Matrix3d rotation;  ///< of pose, as read back
  Eigen::Vector3d origin;    ///< of pose
};

WrittenFrame written(const Eigen::Matrix3d& rotation, const Eigen::Vector3d& origin) {
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = rotation;
  transform.translation() = origin;
  const Pose pose = Pose::fromIsometry(transform);
  const Eigen::Isometry3d back = pose.toIsometry();
  return {pose, back.linear(), back.translation()};
}

// ---- statistics of the values ----------------------------------------------------------------

Eigen::Vector3d meanOf(const Points& points) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (const Eigen::Vector3d& p : points) sum += p;
  return sum / static_cast<double>(points.size());
}

/// The largest side of the points' bounding box (1 when they all coincide): the length unit of
/// the optimised parameters.
double extentOf(const Points& points) {
  Eigen::Vector3d lo = points.front();
  Eigen::Vector3d hi = points.front();
  for (const Eigen::Vector3d& p : points) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  const double side = (hi - lo).maxCoeff();
  return side > 0 ? side : 1.0;
}

/// The principal axes of the points' scatter about `about` (columns, by increasing spread), a
/// proper rotation.
Eigen::Matrix3d principalAxes(const Points& points, const Eigen::Vector3d& about) {
  Eigen::Matrix3d scatter = Eigen::Matrix3d::Zero();
  for (const Eigen::Vector3d& p : points) scatter += (p - about) * (p - about).transpose();
  Eigen::Matrix3d axes = Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d>(scatter).eigenvectors();
  if (axes.determinant() < 0) axes.col(0) = -axes.col(0);
  return axes;
}

/// The starting axes of a cylinder or cone: the principal axes and the reference z axis.
std::vector<Eigen::Vector3d> startingAxes(const Points& points, const Eigen::Vector3d& about) {
  const Eigen::Matrix3d axes = principalAxes(points, about);
  return {axes.col(2), axes.col(1), axes.col(0), Eigen::Vector3d::UnitZ()};
}

// ---- box -------------------------------------------------------------------------------------

/// A box's bounds in a frame (padded) and its volume.
struct BoxShape {
  Eigen::Vector3d lo;
  Eigen::Vector3d hi;
  double volume;
};

/// The smallest box of the points expressed as rotation^T (p - origin).
BoxShape boxIn(const Fit& fit, const Points& points, const Eigen::Matrix3d& rotation,
               const Eigen::Vector3d& origin) {
  Eigen::Vector3d lo = Eigen::Vector3d::Constant(kInfinity);
  Eigen::Vector3d hi = Eigen::Vector3d::Constant(-kInfinity);
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d u = rotation.transpose() * (p - origin);
    lo = lo.cwiseMin(u);
    hi = hi.cwiseMax(u);
  }
  lo.array() -= fit.options.padding;
  hi.array() += fit.options.padding;
  return {lo, hi, (hi - lo).prod()};
}

Region boxRegion(const Pose& offset, const BoxShape& shape) {
  Region region;
  region.type = RegionType::kBox;
  region.offset = offset;
  region.min = {shape.lo.x(), shape.lo.y(), shape.lo.z()};
  region.max = {shape.hi.x(), shape.hi.y(), shape.hi.z()};
  return region;
}

/// The written oriented box of rotation; a box of points is centred at its offset.
FittedRegion orientedBox(const Fit& fit, const Points& points, const Eigen::Matrix3d& rotation,
                         bool point_valued) {
  WrittenFrame frame = written(rotation, Eigen::Vector3d::Zero());
  if (point_valued) {
    const BoxShape around = boxIn(fit, points, frame.rotation, frame.origin);
    frame = written(rotation, frame.rotation * (around.lo + around.hi) / 2);
  }
  const BoxShape shape = boxIn(fit, points, frame.rotation, frame.origin);
  return fit.result(boxRegion(frame.pose, shape), shape.volume);
}

FittedRegion fitBox(Fit& fit, const Points& points, bool point_valued) {
  const BoxShape aligned = boxIn(fit, points, Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero());
  Eigen::Matrix3d best = Eigen::Matrix3d::Identity();
  double best_volume = kInfinity;
  for (const Eigen::Matrix3d& start :
       {Eigen::Matrix3d(Eigen::Matrix3d::Identity()), principalAxes(points, meanOf(points))}) {
    const auto volume = [&](const Eigen::VectorXd& x) {
      return boxIn(fit, points, start * rotationOf(x), Eigen::Vector3d::Zero()).volume;
    };
    const RosenbrockResult run = fit.minimize(volume, Eigen::VectorXd::Zero(3));
    if (run.value < best_volume) {
      best_volume = run.value;
      best = start * rotationOf(run.x);
    }
  }
  if (fit.takesFrameAxes(aligned.volume, best_volume))
    return fit.result(boxRegion(Pose(), aligned), aligned.volume);
  return orientedBox(fit, points, best, point_valued);
}

// ---- sphere ----------------------------------------------------------------------------------

/// A radius range (padded, with the inner-bound rule) and the shell's volume.
struct ShellShape {
  Interval<double> radius;
  double volume;
};

ShellShape sphereIn(const Fit& fit, const Points& points, const Eigen::Vector3d& centre) {
  double lo = kInfinity;
  double hi = 0;
  for (const Eigen::Vector3d& p : points) {
    const double distance = (p - centre).norm();
    lo = std::min(lo, distance);
    hi = std::max(hi, distance);
  }
  const double r_out = fit.outer(hi);
  double r_in = fit.inner(lo);
  if (!fit.keepsInner(std::pow(r_in, 3), std::pow(r_out, 3))) r_in = 0;
  return {{r_in, r_out}, 4 * kPi / 3 * (std::pow(r_out, 3) - std::pow(r_in, 3))};
}

/// A sphere of points is centred at their smallest enclosing ball; one of vectors at the
/// origin (their frame change ignores translations).
FittedRegion fitSphere(const Fit& fit, const Points& points, bool point_valued) {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  if (point_valued) {
    Rng rng(fit.options.seed);
    centre = minimumEnclosingBall(points, rng).centre;
  }
  const WrittenFrame frame = written(Eigen::Matrix3d::Identity(), centre);
  const ShellShape shape = sphereIn(fit, points, frame.origin);
  Region region;
  region.type = RegionType::kSphere;
  region.offset = frame.pose;
  region.radius = shape.radius;
  return fit.result(region, shape.volume);
}

// ---- cylinder --------------------------------------------------------------------------------

/// A cylinder's radius and height ranges (padded, with the inner-bound rule) and its volume.
struct CylinderShape {
  Interval<double> radius;
  Interval<double> z;
  double volume;
};

/// The smallest cylinder about the z axis of the frame (rotation, origin).
CylinderShape cylinderIn(const Fit& fit, const Points& points, const Eigen::Matrix3d& rotation,
                         const Eigen::Vector3d& origin) {
  Interval<double> rho{kInfinity, 0};
  Interval<double> z{kInfinity, -kInfinity};
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d u = rotation.transpose() * (p - origin);
    const double distance = std::hypot(u.x(), u.y());
    rho = {std::min(rho.lo, distance), std::max(rho.hi, distance)};
    z = {std::min(z.lo, u.z()), std::max(z.hi, u.z())};
  }
  const double r_out = fit.outer(rho.hi);
  double r_in = fit.inner(rho.lo);
  if (!fit.keepsInner(r_in * r_in, r_out * r_out)) r_in = 0;
  z = {z.lo - fit.options.padding, z.hi + fit.options.padding};
  return {{r_in, r_out}, z, kPi * (r_out * r_out - r_in * r_in) * (z.hi - z.lo)};
}

/// The centre of a cylinder of points about an axis: the centre of the smallest circle
/// enclosing them across it (the exact optimum of r_out for that axis).
class AxisCentre {
 public:
  AxisCentre(const Points& points, std::uint64_t seed)
      : points_(points), mean_(meanOf(points)), across_(points.size()), seed_(seed) {}

  /// The centre (in the points' frame) for the axis rotation.col(2).
  Eigen::Vector3d operator()(const Eigen::Matrix3d& rotation) {
    for (std::size_t i = 0; i < points_.size(); ++i) {
      across_[i] = (rotation.transpose() * (points_[i] - mean_)).head<2>();
    }
    Rng rng(seed_);
    const Circle circle = minimumEnclosingCircleInPlace(across_, rng);
    return mean_ + rotation * Eigen::Vector3d(circle.centre.x(), circle.centre.y(), 0);
  }

 private:
  const Points& points_;
  Eigen::Vector3d mean_;
  std::vector<Eigen::Vector2d> across_;
  std::uint64_t seed_;
};

/// The frame of a cylinder or cone: its z axis is their axis, its origin a point of that axis
/// (a cone's apex).
struct AxisFrame {
  Eigen::Matrix3d rotation;
  Eigen::Vector3d origin;
};

/// The best axis over the starting axes (2 parameters each), with the enclosing-circle centre
/// for points and the origin for vectors.
AxisFrame bestAxis(Fit& fit, const Points& points, bool point_valued) {
  AxisCentre centre(points, fit.options.seed);
  const auto originFor = [&](const Eigen::Matrix3d& rotation) -> Eigen::Vector3d {
    return point_valued ? centre(rotation) : Eigen::Vector3d::Zero();
  };
  const Eigen::Vector3d about = point_valued ? meanOf(points) : Eigen::Vector3d::Zero();
  AxisFrame best{Eigen::Matrix3d::Identity(), Eigen::Vector3d::Zero()};
  double best_volume = kInfinity;
  for (const Eigen::Vector3d& axis : startingAxes(points, about)) {
    const Eigen::Matrix3d start = frameAlong(axis);
    const auto volume = [&](const Eigen::VectorXd& x) {
      const Eigen::Matrix3d rotation = tilted(start, x);
      return cylinderIn(fit, points, rotation, originFor(rotation)).volume;
    };
    const RosenbrockResult run = fit.minimize(volume, Eigen::VectorXd::Zero(2));
    if (run.value < best_volume) {
      best_volume = run.value;
      best.rotation = tilted(start, run.x);
      best.origin = originFor(best.rotation);
    }
  }
  return best;
}

/// Axis and centre of a cylinder of points together (4 parameters) from `start`.
AxisFrame refinedAxis(Fit& fit, const Points& points, const AxisFrame& start) {
  const double scale = extentOf(points);
  const auto frameOf = [&](const Eigen::VectorXd& x) {
    return AxisFrame{tilted(start.rotation, x),
                     start.origin + scale * start.rotation * Eigen::Vector3d(x[2], x[3], 0)};
  };
  const auto volume = [&](const Eigen::VectorXd& x) {
    const AxisFrame frame = frameOf(x);
    return cylinderIn(fit, points, frame.rotation, frame.origin).volume;
  };
  return frameOf(fit.minimize(volume, Eigen::VectorXd::Zero(4)).x);
}

/// The written cylinder about `axis`; a cylinder of points is centred at its offset.
FittedRegion cylinderAbout(const Fit& fit, const Points& points, const AxisFrame& axis,
                           bool point_valued) {
  WrittenFrame frame = written(axis.rotation, axis.origin);
  if (point_valued) {
    const CylinderShape around = cylinderIn(fit, points, frame.rotation, frame.origin);
    const double middle = (around.z.lo + around.z.hi) / 2;
    frame = written(axis.rotation, frame.origin + middle * frame.rotation.col(2));
  }
  const CylinderShape shape = cylinderIn(fit, points, frame.rotation, frame.origin);
  Region region;
  region.type = RegionType::kCylinder;
  region.offset = frame.pose;
  region.radius = shape.radius;
  region.z = shape.z;
  return fit.result(region, shape.volume);
}

FittedRegion fitCylinder(Fit& fit, const Points& points, bool point_valued) {
  AxisFrame axis = bestAxis(fit, points, point_valued);
  if (point_valued) axis = refinedAxis(fit, points, axis);
  const Eigen::Matrix3d upright = Eigen::Matrix3d::Identity();
  const AxisFrame along_z{upright, point_valued ? AxisCentre(points, fit.options.seed)(upright)
                                                : Eigen::Vector3d::Zero()};
  if (fit.takesFrameAxes(cylinderIn(fit, points, along_z.rotation, along_z.origin).volume,
                         cylinderIn(fit, points, axis.rotation, axis.origin).volume))
    axis = along_z;
  const AxisFrame on_axis{upright, Eigen::Vector3d::Zero()};
  if (point_valued &&
      cylinderIn(fit, points, on_axis.rotation, on_axis.origin).volume <=
          fit.options.centred_slack * cylinderIn(fit, points, axis.rotation, axis.origin).volume)
    axis = on_axis;
  return cylinderAbout(fit, points, axis, point_valued);
}

// ---- cones -----------------------------------------------------------------------------------

/// The polar angle of u from +z, radians in [0, pi], as the cone regions measure it.
double polarAngle(const Eigen::Vector3d& u) { return std::atan2(std::hypot(u.x(), u.y()), u.z()); }

/// A direction cone's half angles (radians, padded, with the inner-bound rule) and solid angle.
/// The cone [a, b] about the axis is the cone [pi - b, pi - a] about its opposite; `flipped`
/// says that the opposite axis is meant, taken (when `may_flip`) whenever a + b > pi, so that a
/// cap is a cap either way and the inner-bound rule judges the same set alike from both axes.
struct DirectionConeShape {
  Interval<double> half_angle;
  double volume;
  bool flipped;
};

DirectionConeShape directionConeIn(const Fit& fit, const Points& directions,
                                   const Eigen::Matrix3d& rotation, bool may_flip,
                                   bool may_have_hole = true) {
  Interval<double> angle{kInfinity, 0};
  for (const Eigen::Vector3d& d : directions) {
    const double a = polarAngle(rotation.transpose() * d);
    angle = {std::min(angle.lo, a), std::max(angle.hi, a)};
  }
  const bool flipped = may_flip && angle.lo + angle.hi > kPi;
  if (flipped) angle = {kPi - angle.hi, kPi - angle.lo};
  const double a_out = fit.outerAngle(angle.hi);
  double a_in = fit.innerAngle(angle.lo);
  if (!may_have_hole || !fit.keepsInner(1 - std::cos(a_in), 1 - std::cos(a_out))) a_in = 0;
  return {{a_in, a_out}, 2 * kPi * (std::cos(a_in) - std::cos(a_out)), flipped};
}

/// The rotation with its z axis reversed (half a turn about its x axis).
Eigen::Matrix3d reversed(const Eigen::Matrix3d& rotation) {
  return rotation * Eigen::Vector3d(1, -1, -1).asDiagonal();
}

/// The directions of the non-zero values, as unit vectors.
Points directionsOf(const Points& values) {
  Points directions;
  for (const Eigen::Vector3d& v : values) {
    if (v.norm() > 0) directions.push_back(v.normalized());
  }
  return directions;
}

/// The starting axes of a direction cone: the axis of the narrowest cap holding them (the
/// direction of the centre of their smallest enclosing ball, exact for caps under 90 degrees;
/// see ApexAxis), the normalised mean, and the principal axes of the directions, both ways
/// (where a centre or mean has no direction it is left out).
std::vector<Eigen::Vector3d> startingDirections(const Points& directions, std::uint64_t seed) {
  std::vector<Eigen::Vector3d> axes;
  Rng rng(seed);
  for (const Eigen::Vector3d& centre :
       {minimumEnclosingBall(directions, rng).centre, meanOf(directions)}) {
    if (centre.norm() > 0) axes.push_back(centre.normalized());
  }
  const Eigen::Matrix3d principal = principalAxes(directions, Eigen::Vector3d::Zero());
  for (int k = 2; k >= 0; --k) {
    axes.push_back(principal.col(k));
    axes.push_back(-principal.col(k));
  }
  return axes;
}

Region coneRegion(const Pose& offset, const Interval<double>& half_angle) {
  Region region;
  region.type = RegionType::kCone;
  region.offset = offset;
  region.half_angle_deg = {radToDeg(half_angle.lo), std::min(radToDeg(half_angle.hi), 180.0)};
  return region;
}

FittedRegion fitDirectionCone(Fit& fit, const Points& values) {
  const Points directions = directionsOf(values);
  const std::size_t ignored = values.size() - directions.size();
  if (directions.empty()) return fit.result(coneRegion(Pose(), {0, kPi}), 4 * kPi, ignored);
  Eigen::Matrix3d best = Eigen::Matrix3d::Identity();
  double best_volume = kInfinity;
  for (const Eigen::Vector3d& axis : startingDirections(directions, fit.options.seed)) {
    const Eigen::Matrix3d start = frameAlong(axis);
    const auto volume = [&](const Eigen::VectorXd& x) {
      return directionConeIn(fit, directions, tilted(start, x), true, fit.options.inner_off_axis)
          .volume;
    };
    const RosenbrockResult run = fit.minimize(volume, Eigen::VectorXd::Zero(2));
    if (run.value < best_volume) {
      best_volume = run.value;
      best = tilted(start, run.x);
    }
  }
  const bool on_axis = fit.takesFrameAxes(
      directionConeIn(fit, directions, Eigen::Matrix3d::Identity(), true).volume, best_volume);
  if (on_axis) best = Eigen::Matrix3d::Identity();
  const bool may_have_hole = on_axis || fit.options.inner_off_axis;
  if (directionConeIn(fit, directions, best, true, may_have_hole).flipped) best = reversed(best);
  const WrittenFrame frame = written(best, Eigen::Vector3d::Zero());
  const DirectionConeShape shape =
      directionConeIn(fit, directions, frame.rotation, false, may_have_hole);
  return fit.result(coneRegion(frame.pose, shape.half_angle), shape.volume, ignored);
}

/// A solid cone's half angles (radians), heights (padded, with the inner-bound rule) and
/// volume; the volume is infinite when the cone would open 90 degrees or more (unbounded).
struct SolidConeShape {
  Interval<double> half_angle;
  Interval<double> z;
  double volume;
};

/// The smallest cone with its apex at `apex` about the z axis of rotation.
SolidConeShape solidConeIn(const Fit& fit, const Points& points, const Eigen::Matrix3d& rotation,
                           const Eigen::Vector3d& apex) {
  Interval<double> angle{kInfinity, 0};
  Interval<double> z{kInfinity, -kInfinity};
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d w = rotation.transpose() * (p - apex);
    const double a = polarAngle(w);
    angle = {std::min(angle.lo, a), std::max(angle.hi, a)};
    z = {std::min(z.lo, w.z()), std::max(z.hi, w.z())};
  }
  const double a_out = fit.outerAngle(angle.hi);
  if (!(a_out < kPi / 2)) return {angle, z, kInfinity};
  double a_in = fit.innerAngle(angle.lo);
  const double tan_out = std::tan(a_out);
  if (!fit.keepsInner(std::pow(std::tan(a_in), 2), tan_out * tan_out)) a_in = 0;
  z = {fit.inner(z.lo), fit.outer(z.hi)};
  const double volume = kPi / 3 * (tan_out * tan_out - std::pow(std::tan(a_in), 2)) *
                        (std::pow(z.hi, 3) - std::pow(z.lo, 3));
  return {{a_in, a_out}, z, volume};
}

/// The starting apex of a cone along start.col(2), in start's coordinates about `mean` divided
/// by `scale`: on the axis through the mean, below the points so that they lie within 45
/// degrees of it (the narrowest cone from there opens less than 90 degrees).
Eigen::Vector3d apexBelow(const Points& points, const Eigen::Matrix3d& start,
                          const Eigen::Vector3d& mean, double scale) {
  Interval<double> z{kInfinity, -kInfinity};
  double rho = 0;
  for (const Eigen::Vector3d& p : points) {
    const Eigen::Vector3d u = start.transpose() * (p - mean);
    z = {std::min(z.lo, u.z()), std::max(z.hi, u.z())};
    rho = std::max(rho, std::hypot(u.x(), u.y()));
  }
  const double below = std::max({z.hi - z.lo, rho, 1e-3 * scale});
  return {0, 0, (z.lo - below) / scale};
}

/// The axis of the narrowest cone with its apex at `apex` holding the points, as a rotation
/// (its z axis): when that cone opens less than 90 degrees, the direction of the centre of the
/// smallest ball enclosing the unit vectors u_i from the apex to the points (the centre t a
/// minimises max |u_i - t a|^2 = t^2 - 2 t min_i a.u_i + 1, so a maximises the smallest cosine).
/// Points at the apex have no direction and are left out.
class ApexAxis {
 public:
  ApexAxis(const Points& points, std::uint64_t seed) : points_(points), seed_(seed) {
    directions_.reserve(points.size());
  }

  /// The rotation whose z axis is the narrowest cone's axis (any, when there is none).
  Eigen::Matrix3d operator()(const Eigen::Vector3d& apex) {
    directions_.clear();
    for (const Eigen::Vector3d& p : points_) {
      const double distance = (p - apex).norm();
      if (distance > 0) directions_.push_back((p - apex) / distance);
    }
    if (directions_.empty()) return Eigen::Matrix3d::Identity();
    Rng rng(seed_);
    const Eigen::Vector3d centre = minimumEnclosingBallInPlace(directions_, rng).centre;
    if (!(centre.norm() > 0)) return Eigen::Matrix3d::Identity();
    return frameAlong(centre.normalized());
  }

 private:
  const Points& points_;
  std::uint64_t seed_;
  Points directions_;
};

/// The best apex over apexes below the points along the starting axes, both ways (3
/// parameters each), each with its narrowest cone's axis.
AxisFrame bestApex(Fit& fit, const Points& points) {
  const Eigen::Vector3d mean = meanOf(points);
  const double scale = extentOf(points);
  ApexAxis axisAt(points, fit.options.seed);
  const auto frameOf = [&](const Eigen::VectorXd& x) {
    const Eigen::Vector3d apex = mean + scale * x;
    return AxisFrame{axisAt(apex), apex};
  };
  const auto volume = [&](const Eigen::VectorXd& x) {
    const AxisFrame frame = frameOf(x);
    return solidConeIn(fit, points, frame.rotation, frame.origin).volume;
  };
  AxisFrame best{Eigen::Matrix3d::Identity(), mean};
  double best_volume = kInfinity;
  for (const Eigen::Vector3d& axis : startingAxes(points, mean)) {
    for (const double way : {1.0, -1.0}) {
      const Eigen::Matrix3d start = frameAlong(way * axis);
      const RosenbrockResult run =
          fit.minimize(volume, start * apexBelow(points, start, mean, scale));
      if (run.value < best_volume) {
        best_volume = run.value;
        best = frameOf(run.x);
      }
    }
  }
  return best;
}

/// Axis and apex of a cone together (5 parameters) from `start`.
AxisFrame refinedCone(Fit& fit, const Points& points, const AxisFrame& start) {
  const double scale = extentOf(points);
  const auto frameOf = [&](const Eigen::VectorXd& x) {
    return AxisFrame{tilted(start.rotation, x), start.origin + scale * x.tail<3>()};
  };
  const auto volume = [&](const Eigen::VectorXd& x) {
    const AxisFrame frame = frameOf(x);
    return solidConeIn(fit, points, frame.rotation, frame.origin).volume;
  };
  return frameOf(fit.minimize(volume, Eigen::VectorXd::Zero(5)).x);
}

FittedRegion fitPositionCone(Fit& fit, const Points& points) {
  const AxisFrame cone = refinedCone(fit, points, bestApex(fit, points));
  const WrittenFrame frame = written(cone.rotation, cone.origin);
  const SolidConeShape shape = solidConeIn(fit, points, frame.rotation, frame.origin);
  Region region = coneRegion(frame.pose, shape.half_angle);
  region.z = shape.z;
  return fit.result(region, shape.volume);
}

// ---- angle and joint boxes -------------------------------------------------------------------

/// The smallest arc [lo, hi] (radians, lo in (-pi, pi], hi < lo + 2 pi) holding every angle
/// modulo 2 pi: the circle without its largest gap between neighbouring angles.
Interval<double> smallestArc(std::vector<double> angles) {
  for (double& a : angles) a = wrapAngle(a);
  std::sort(angles.begin(), angles.end());
  Interval<double> arc{angles.front(), angles.back()};
  double gap = angles.front() + 2 * kPi - angles.back();
  for (std::size_t i = 1; i < angles.size(); ++i) {
    if (angles[i] - angles[i - 1] > gap) {
      gap = angles[i] - angles[i - 1];
      arc = {angles[i], angles[i - 1] + 2 * kPi};
    }
  }
  return arc;
}

/// An orientation box: the smallest arc of each rpy angle, in degrees; an arc of 360 degrees
/// or more (after padding) is written [-180, 180], a free angle.
FittedRegion fitOrientationBox(const Fit& fit, const Points& values) {
  Region region;
  region.type = RegionType::kBox;
  region.box_in_degrees = true;
  double volume = 1;
  std::vector<double> angles(values.size());
  for (int k = 0; k < 3; ++k) {
    for (std::size_t i = 0; i < values.size(); ++i) angles[i] = values[i][k];
    const Interval<double> arc = smallestArc(angles);
    const double pad = degToRad(fit.options.angle_padding_deg);
    Interval<double> padded{arc.lo - pad, arc.hi + pad};
    if (padded.hi - padded.lo >= 2 * kPi) padded = {-kPi, kPi};
    region.min.push_back(radToDeg(padded.lo));
    region.max.push_back(radToDeg(padded.hi));
    volume *= padded.hi - padded.lo;
  }
  return fit.result(region, volume);
}

FittedRegion fitJointBox(const Fit& fit, std::span<const Eigen::VectorXd> values) {
  Eigen::VectorXd lo = values.front();
  Eigen::VectorXd hi = values.front();
  for (const Eigen::VectorXd& v : values) {
    lo = lo.cwiseMin(v);
    hi = hi.cwiseMax(v);
  }
  lo.array() -= fit.options.padding;
  hi.array() += fit.options.padding;
  Region region;
  region.type = RegionType::kBox;
  region.min.assign(lo.data(), lo.data() + lo.size());
  region.max.assign(hi.data(), hi.data() + hi.size());
  return fit.result(region, (hi - lo).prod());
}

// ---- requests --------------------------------------------------------------------------------

void checkRequest(RegionType type, Quantity quantity, std::size_t count,
                  const RegionFitOptions& options) {
  const std::string what = "fitRegion (" + std::string(strategy::toString(type)) + " for " +
                           std::string(toString(quantity)) + "): ";
  if (count == 0) throw UsageError(what + "no values");
  if (!strategy::regionFitsQuantity(type, quantity)) throw UsageError(what + "type does not fit");
  if (!(options.padding >= 0 && std::isfinite(options.padding))) {
    throw UsageError(what + "padding must be finite and >= 0");
  }
  if (!(options.angle_padding_deg >= 0 && options.angle_padding_deg < kMaxAnglePaddingDeg)) {
    throw UsageError(what + "angle padding must lie in [0, 45) degrees");
  }
  if (!(options.axis_aligned_slack >= 1))
    throw UsageError(what + "axis_aligned_slack must be >= 1");
  if (!(options.centred_slack >= 1)) throw UsageError(what + "centred_slack must be >= 1");
  if (!(options.min_inner_fraction >= 0 && options.min_inner_fraction <= 1)) {
    throw UsageError(what + "min_inner_fraction must lie in [0, 1]");
  }
}

template <class Values>
void checkFinite(const Values& values) {
  for (const auto& v : values) {
    if (!v.allFinite()) throw UsageError("fitRegion: a value is not finite");
  }
}

FittedRegion fitJoints(std::span<const Eigen::VectorXd> values, const RegionFitOptions& options,
                       const Termination& termination) {
  const Eigen::Index size = values.front().size();
  for (const Eigen::VectorXd& v : values) {
    if (v.size() != size || size == 0) throw UsageError("fitRegion: joint values of one size");
  }
  checkFinite(values);
  return fitJointBox(Fit{options, termination}, values);
}

}  // namespace

FittedRegion fitRegion(RegionType type, Quantity quantity, std::span<const Eigen::Vector3d> values,
                       const RegionFitOptions& options, const Termination& termination) {
  checkRequest(type, quantity, values.size(), options);
  checkFinite(values);
  if (quantity == Quantity::kJoints) {
    const std::vector<Eigen::VectorXd> joints(values.begin(), values.end());
    return fitJoints(joints, options, termination);
  }
  const Points points(values.begin(), values.end());
  Fit fit{options, termination};
  if (quantity == Quantity::kOrientation) return fitOrientationBox(fit, points);
  const bool point_valued = quantity == Quantity::kPosition;
  switch (type) {
    case RegionType::kBox:
      return fitBox(fit, points, point_valued);
    case RegionType::kSphere:
      return fitSphere(fit, points, point_valued);
    case RegionType::kCylinder:
      return fitCylinder(fit, points, point_valued);
    case RegionType::kCone:
      return point_valued ? fitPositionCone(fit, points) : fitDirectionCone(fit, points);
  }
  throw UsageError("fitRegion: unknown region type");
}

FittedRegion fitRegion(RegionType type, Quantity quantity, std::span<const Eigen::VectorXd> values,
                       const RegionFitOptions& options, const Termination& termination) {
  checkRequest(type, quantity, values.size(), options);
  if (quantity == Quantity::kJoints) return fitJoints(values, options, termination);
  Points points;
  for (const Eigen::VectorXd& v : values) {
    if (v.size() != 3) throw UsageError("fitRegion: values of 3 components");
    points.emplace_back(v);
  }
  return fitRegion(type, quantity, points, options, termination);
}

}  // namespace stratagem::learning
