#pragma once
/// @file The independent check of a trajectory against an expanded strategy: node times,
/// windows, durations; at dense samples joint limits, collisions, the joints an arc's `moving`
/// groups leave held still, and every arc's and node's domain constraints; between consecutive
/// trajectory points the joints' velocity limits.
///
/// Sampling: between consecutive points the path is linear in joint space, cut into steps in
/// which no revolute joint moves more than max_revolute_step_rad, no prismatic joint more than
/// max_prismatic_step_m, and no point of the robot's collision geometry or of a held object
/// more than max_cartesian_step_m (a configuration-independent bound, see motionReach). The
/// node times are added as samples.

#include <optional>
#include <string>
#include <vector>

#include "stratagem/robot/robot_model.h"
#include "stratagem/robot/scene.h"
#include "stratagem/strategy/strategy_graph.h"
#include "stratagem/validation/trajectory.h"

namespace stratagem::validation {

/// Tolerances and step sizes of the check.
struct ValidationOptions {
  double max_revolute_step_rad = 0.017453292519943295;  ///< 1 degree per sample step
  double max_prismatic_step_m = 0.01;                   ///< 1 cm per sample step
  double max_cartesian_step_m = 0.01;  ///< no geometry point moves more per sample step
  double time_tolerance_s = 1e-9;      ///< slack on windows and durations
  /// A constraint counts as violated at a sample only when its error norm (as
  /// DomainConstraint::evaluate gives it: metres and radians mixed) exceeds this. Planners
  /// project onto region boundaries, and linear joint-space interpolation between two points
  /// on a boundary can leave a region by ~1e-5 (the constrained value moves on a curve between
  /// them), so an exact check would reject valid plans.
  double constraint_tolerance = 1e-4;
  /// How far a joint outside an arc's `moving` groups may deviate from its value at the arc's
  /// t_from: radians (metres for prismatic joints).
  double hold_tolerance_rad = 1e-6;
  /// Relative slack on velocity limits: |dq_i| / dt may reach (1 + this) times the limit.
  double velocity_tolerance = 1e-6;
  /// Most a recorded object pose may differ from the derived one: metres of position plus
  /// radians of rotation.
  double object_pose_tolerance = 1e-6;
  /// How far a joint may be beyond its position limit, rad (m): 0 for plans; an executed motion
  /// presses a joint held at its limit a little past it.
  double limit_tolerance = 0;
  /// How deep two bodies may interpenetrate beyond what an allowed contact lets them, metres: 0
  /// for plans (which may touch); an executed motion tracks a plan that grazes an obstacle a
  /// few micrometres off it.
  double collision_tolerance = 0;
  /// Record every constraint's margin at every sample (ValidationReport::margins).
  bool record_margins = false;
  /// With record_margins, sample on past the first violation, so the margins cover the whole
  /// trajectory (the report keeps the first violation).
  bool check_to_end = false;
};

/// What a violation is about.
enum class ViolationKind {
  kNodeTime,       ///< a node time outside the trajectory's time span
  kWindow,         ///< a node time outside the node's window
  kDuration,       ///< t_to - t_from of an arc outside its duration
  kJointLimit,     ///< a joint outside its position limits
  kCollision,      ///< a contact of the robot, a held object or the scene
  kConstraint,     ///< a node's or arc's domain constraint
  kHeldStill,      ///< a joint outside an arc's `moving` groups moved on the arc
  kVelocityLimit,  ///< a joint faster than its URDF velocity limit between two points
  kObjectPose,     ///< a recorded object pose that its grasps and releases do not give
};

/// The name of a violation kind ("window", "joint_limit", "held_still", "velocity_limit", ...).
std::string toString(ViolationKind kind);

/// The first thing found wrong.
struct Violation {
  ViolationKind kind = ViolationKind::kConstraint;  ///< what is violated
  /// Seconds, where it is violated; for a velocity limit, the start of the segment.
  double time = 0;
  std::string where;  ///< "arc A -> B", "node N" or "" (limits and collisions)
  /// The constraint in short form, "joint limit of J", "collision A <-> B", "joint J held
  /// still", "velocity limit of J".
  std::string what;
  /// Seconds beyond a window or duration, the error norm of a constraint, rad (m) beyond a
  /// joint limit or away from the held value, rad/s (m/s) over a velocity limit, metres of
  /// interpenetration for a collision, metres plus radians an object pose is off by.
  double amount = 0;
};

/// How far inside its region one constraint of an arc or node stayed, sample by sample:
/// constraints::Region::margin, positive inside (the distance to the boundary), negative outside
/// (minus the error norm); metres, or radians for orientations.
struct ConstraintMargin {
  std::string where;           ///< "arc A -> B" or "node N", as a violation names it
  std::string what;            ///< the constraint in short form, as a violation names it
  std::vector<double> times;   ///< the samples in its span, seconds
  std::vector<double> values;  ///< its margin at each
  /// The smallest margin (+infinity without samples).
  double minimum() const;
  /// The time of the smallest margin (0 without samples).
  double timeOfMinimum() const;
};

/// The result of a check.
struct ValidationReport {
  std::optional<Violation> violation;  ///< the first violation, none when valid
  int samples = 0;                     ///< configurations checked
  std::vector<std::string> skipped;    ///< constraints that cannot be checked offline
  /// With ValidationOptions::record_margins, each constraint's margins over the samples checked
  /// (up to the violation, if any).
  std::vector<ConstraintMargin> margins;
  /// Whether nothing is violated.
  bool valid() const { return !violation.has_value(); }
};

/// Per configuration index i, a lever r_i (metres per radian, or 1 for prismatic joints) such
/// that changing q by dq moves no point of the robot's collision geometry or of a held object
/// by more than sum_i r_i |dq_i|, whatever the configuration (triangle inequality along the
/// tree; a mesh counts as a ball of 0.5 m per unit scale, the model keeping no mesh extents).
std::vector<double> motionReach(const robot::RobotModel& robot, const robot::Scene& scene);

/// Checks `trajectory` against `strategy` (expanded: UsageError when it has sub-strategies).
///
/// Grasps and releases: from the time of a node that grasps, the object moves with the TCP at
/// the pose relative to it that the trajectory gives at that time; from the time of a node that
/// releases, it stands where it was let go. Collisions, constraints in its frames and the
/// sampling's step bound follow. An arc's allowed contacts let their pairs interpenetrate by at
/// most its contact_depth at the samples within its span, nowhere else. Recorded object poses
/// (TrajectoryPoint::objects) must agree with the derived ones within object_pose_tolerance.
/// InputError as the planner for grasps, releases and contacts that name nothing, grasp a held
/// object or release one not held.
/// Throws InputError for a node without a time in node_times (key "node_times"), for a group in
/// an arc's `moving` that is neither a manipulator nor a hand of `robot` (at the arc, key
/// "moving", value the group) and for a constraint that does not resolve against robot and
/// scene. Force and torque constraints are listed in `skipped`, not evaluated.
///
/// Order: node times (inside the trajectory), windows and durations first, in the strategy's
/// order; then the recorded object poses in time order; then the samples in time order, each for
/// joint limits, collision, then for every span containing it (nodes, then arcs, in the strategy's
/// order) the held-still joints and the constraints; after each sample, the velocity limits of the
/// trajectory segments that start at or before it (so a segment starting at t is checked after the
/// sample at t and before any later one). Stops at the first violation. A collision's amount is how
/// deep the pair interpenetrates (FCL's contact depth; 0 for a touch).
///
/// Held still: on an arc with `moving`, every configuration index that no listed group moves
/// (RobotModel::findGroup; mimic joints follow their leaders and are not checked themselves)
/// must stay within hold_tolerance_rad of its value at t_from. Velocity: per segment k -> k + 1 and
/// configuration index i with a finite positive velocity limit v_i, |q_i(k + 1) - q_i(k)| /
/// (t_(k + 1) - t_k) <= v_i (1 + velocity_tolerance).
ValidationReport validate(const strategy::StrategyGraph& strategy, const robot::RobotModel& robot,
                          const robot::Scene& scene, const Trajectory& trajectory,
                          const ValidationOptions& options = {});

}  // namespace stratagem::validation
