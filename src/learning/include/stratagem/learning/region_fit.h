#pragma once
/// @file The smallest region of a type enclosing a constrained object's values on a trajectory
/// segment (section VI, equation (2) of the paper): inf over frames H of the volume of R_H with
/// every value in R_H. The frame is optimised with Rosenbrock's method (rosenbrock.h); for each
/// frame the region's own parameters are closed forms (extremes of the values in that frame).
///
/// Per type and quantity (FORMATS.md "Constrained regions"):
/// - box: the axis-aligned box of the values in the reference frame (closed form), and an
///   oriented box whose rotation is optimised (3 parameters, from the identity and from the
///   principal axes of the values); the axis-aligned one is kept unless the oriented one is
///   smaller than it by more than RegionFitOptions::axis_aligned_slack.
///   Joints: the per-joint box (radians or metres, `min`/`max`), volume the product of widths.
///   Orientation (values: URDF rpy in radians): the smallest arc of each angle modulo 2 pi,
///   written in degrees (`min_deg`/`max_deg`), in the reference frame (no optimised rotation).
/// - sphere: the smallest enclosing ball (Welzl, enclosing.h), radius [r_in, r_out] about it.
/// - cylinder: the axis direction is optimised (2 parameters, from the principal axes of the
///   values and the reference z axis) with, for each axis, the exact smallest enclosing circle
///   of the values projected across it as the centre; then axis and centre together
///   (4 parameters), which can only shrink the volume (an annulus, the paper's example, has a
///   better centre than its enclosing circle's). The cylinder about the reference z axis, centred
///   at the smallest circle enclosing the values across it, is taken within
///   RegionFitOptions::axis_aligned_slack of that optimum, and for positions the one about
///   the reference z axis itself within RegionFitOptions::centred_slack of the one taken.
///   Radius [r_in, r_out] from the distances
///   to the axis, z [z_min, z_max] along it. Volume pi (r_out^2 - r_in^2) (z_max - z_min).
/// - cone on a direction quantity (axis_*, velocity, force, torque): the values' directions
///   (zero vectors have none and are left out, see FittedRegion::ignored); the axis is
///   optimised (2 parameters, from the axis of the narrowest cap holding the directions — the
///   direction of their smallest enclosing ball's centre, exact for caps under 90 degrees —
///   the normalised mean and the principal axes of the directions, both ways); half_angle
///   [a_min, a_max] their angles from it. A cone [a, b] about an axis is the cone
///   [180 - b, 180 - a] about the opposite one: the fit writes the one with a + b <= 180, a
///   cap rather than a ring with a hole at its far end. The cone about the frame's z axis is
///   preferred within RegionFitOptions::axis_aligned_slack of the optimum. Volume the solid angle
///   2 pi (cos a_min - cos a_max), in steradians. With no direction at all the cone is the
///   whole sphere, [0, 180] degrees.
/// - cone on positions: a solid cone with its apex at the offset. The apex is optimised
///   (3 parameters, from below the values along the principal axes and the reference z axis,
///   both ways) with, for each apex, the axis of the narrowest cone from it (as for direction
///   cones); then apex and axis together (5 parameters). Half_angle and z [z_min, z_max]
///   (z_min >= 0) are closed forms. Only cones opening less than 90 degrees are bounded, so only
///   those are fitted. Volume pi/3 (tan^2 a_max - tan^2 a_min) (z_max^3 - z_min^3).
/// Every Rosenbrock run is restarted from where it converged while that still helps (the
/// volumes are not smooth in the frame, and a converged run may only have stalled).
///
/// Inner bounds (sphere and cylinder r_in, cone a_min) are informative only when the hole is a
/// fair part of the region: r_in is the smallest distance (a_min the smallest angle) when the
/// hole takes at least RegionFitOptions::min_inner_fraction of the volume of the region without
/// it, else 0. The frame optimisation minimises the volume with this rule and the padding
/// applied, i.e. the volume of the region as written.
///
/// Frames: positions are points, so the region's offset carries the optimised translation and
/// rotation (the region is centred at it: a sphere's centre, a box's and a cylinder's middle, a
/// cone's apex). Direction, velocity, force and torque values are vectors, whose change into the
/// region frame ignores the offset's translation (constraints/frame_change.h): their regions
/// have only a rotation (a sphere or cylinder about the origin, a box with its bounds as
/// found). Every closed form is computed in the offset as written (rpy in degrees, converted
/// back), so the values lie inside the region the constraints module makes of it.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <span>

#include "stratagem/core/quantity.h"
#include "stratagem/core/termination.h"
#include "stratagem/learning/rosenbrock.h"
#include "stratagem/strategy/strategy_graph.h"

namespace stratagem::learning {

/// How fitRegion fits.
struct RegionFitOptions {
  /// Added to every outer bound and taken from every inner bound (never below zero), so that
  /// noisy samples at the boundary still fall inside: in the values' units (metres for
  /// positions, m/s, N, N m, the joints' radians or metres); e.g. 0.001; >= 0.
  double padding = 0.0;
  /// The same for angles, in degrees: cone half angles and orientation box bounds; in
  /// [0, 45) (position cones start with their values within 45 degrees of the axis).
  double angle_padding_deg = 0.0;
  /// An inner bound is kept only when the hole takes at least this fraction of the volume of
  /// the region without it; in [0, 1] (0 keeps every inner bound, 1 only exact shells).
  double min_inner_fraction = 0.1;
  /// Whether a direction cone about an optimised axis may be a ring (keep an inner bound); when
  /// false only the cone about the frame's own z axis may (a tilt from upright). A few values,
  /// as a few demonstrations give at a node, always lie on some circle: the thin ring through
  /// three directions says nothing of where else the direction may go.
  bool inner_off_axis = true;
  /// A region in the frame's own axes is taken instead of the optimised one when its volume is
  /// at most this many times the optimum's: the direction cone about the frame's z axis (or its
  /// opposite), the box with the frame's axes, the cylinder about its z axis. A region about a
  /// named axis (in the world: gravity, "upright"; a cup's axis) is what a person means and
  /// transfers, while the optimum leans towards where a few demonstrations happened to go.
  /// >= 1 (1: only when as small).
  double axis_aligned_slack = 2.0;
  /// A cylinder of positions about the frame's own z axis through its origin (centred on a
  /// cup's or a block's axis) is taken instead of the one centred where the values happened to
  /// lie when its volume is at most this many times that one's: a few demonstrations scatter
  /// about an object's axis, and their centre is off it by chance. >= 1.
  double centred_slack = 2.0;
  /// Seed of the random point order of the enclosing-ball solver (the fit does not depend on
  /// it beyond rounding; the same seed gives the same fit).
  std::uint64_t seed = 1;
  /// Stopping rules of each Rosenbrock run; its step tolerance applies to angles in radians
  /// and to lengths divided by the values' extent (the largest side of their bounding box).
  RosenbrockOptions rosenbrock{4000, 1e-7};
};

/// The region fitRegion found.
struct FittedRegion {
  /// In FORMATS.md terms, in the reference frame of the values: `frame` is left "world" for
  /// the caller to name that frame; `offset` is the optimised region frame.
  strategy::Region region;
  /// The volume of `region` as written (padding included): m^3 for positions, the cube of the
  /// unit of a vector quantity, steradians for a direction cone, rad^3 for orientations, the
  /// product of joint widths for joints.
  double volume = 0;
  std::uint64_t evaluations = 0;  ///< objective evaluations of the frame optimisation
  /// kNone when every Rosenbrock run converged; else why one stopped early (the region still
  /// encloses every value, it may just not be the smallest).
  StopReason stop = StopReason::kNone;
  std::size_t ignored = 0;  ///< zero vectors a direction cone left out (they have no direction)
};

/// The smallest region of `type` enclosing 3-component values of `quantity` (positions in
/// metres, unit axes, velocities, forces, torques, orientations as URDF rpy in radians, or the
/// joint values of a 3-joint group), given in one reference frame. `termination` is checked
/// by every Rosenbrock run (its iteration cap counts evaluations per run). Throws UsageError
/// for no values, non-finite values, a type that does not fit the quantity
/// (strategy::regionFitsQuantity) and options out of range.
FittedRegion fitRegion(strategy::RegionType type, Quantity quantity,
                       std::span<const Eigen::Vector3d> values,
                       const RegionFitOptions& options = {},
                       const Termination& termination = Termination());

/// fitRegion for values of any size: the joint box of `joints` values (all of one non-zero
/// size), or the 3-component fit above for every other quantity (values of size 3). Throws
/// UsageError as above and for values of the wrong size.
FittedRegion fitRegion(strategy::RegionType type, Quantity quantity,
                       std::span<const Eigen::VectorXd> values,
                       const RegionFitOptions& options = {},
                       const Termination& termination = Termination());

}  // namespace stratagem::learning
