#pragma once
/// @file Time parameterisation of a solved plan within joint velocity and acceleration limits,
/// keeping the strategy's temporal constraints.
///
/// Events are the distinct ticks where some node sits, in order. The path between two
/// consecutive events is a segment. A run of segments is timed as one forward/backward pass on
/// the path speed over the piecewise-linear path (see the .cpp), at rest at the run's ends
/// only: at first every run is one segment, timed rest to rest. The event times then come from
/// a disjunctive temporal problem: per event an arrival and a departure time (the robot holds
/// still between them), every node's time between the arrival and departure of its event, and
/// the strategy's windows and durations; its earliest solution is taken. A run of one segment
/// takes at least its shortest duration D_i (depart_i + D_i <= arrive_(i+1)), and is stretched
/// uniformly to fill its time (slower keeps every limit). A longer run passes through its inner
/// events without a hold: each comes at its fixed offset from the run's start (arrival =
/// departure), as does the run's end. Its offsets are those of its pass, slowed uniformly where
/// a duration between two inner events needs it, and rounded up to whole quanta between events
/// (its accelerations checked again after that).
///
/// When the temporal problem has no solution, the events that the strategy constraints of its
/// (minimal) conflict span, from the earliest event of their nodes to the latest, are passed
/// through, and it is solved again; until no new event can be. Events stay at rest at the
/// path's ends, where a node grasps or releases an object, and where conditional arcs leave a
/// node. So an arc whose duration is too short for rest-to-rest timing at its ends (a fast
/// move) is timed with the robot moving into it and out of it.
///
/// Why this is safe: the geometric path is that of the plan, each node at its event's
/// configuration, so every arc covers the same piece of path as in the proven plan (a joint
/// the plan holds still stays still, whatever the timing). An arc whose interval contains a
/// hold covered the event tick in the plan, and the hold repeats that tick's configuration:
/// its domain constraints hold there, and no joint moves (held-still joints included).
/// Velocity constraints are the exception: re-timing changes the speeds they bound, so the
/// timed path is checked against them (each step's velocity over its span) and a plan whose
/// re-timing breaks one keeps the tick timing.

#include <cstdint>
#include <string>
#include <vector>

#include "stratagem/planning/planner.h"
#include "stratagem/planning/planning_problem.h"

namespace stratagem::planning {

/// Options of parameterizeTime().
struct TimeOptions {
  /// Fraction of each joint's URDF velocity limit the timed path may use, in (0, 1]. Joints
  /// without a finite positive limit are bounded by acceleration alone.
  double velocity_scale = 1.0;
  /// Joint acceleration limits, rad/s^2 (m/s^2 for prismatic joints): one value for every
  /// configuration index, or one per index. Each > 0.
  std::vector<double> acceleration_limits = {4.0};
  /// Resolution of the event times in the temporal problem, seconds (> 0): segment durations
  /// are rounded up to it and lower bounds of the strategy's windows and durations up, upper
  /// bounds down.
  double time_quantum = 1e-4;
  /// Most search nodes of the temporal problem (> 0).
  std::uint64_t search_node_cap = 100000;
};

/// The outcome of parameterizeTime().
struct TimeParameterization {
  TimedPath path;  ///< the timed path (the plan's tick timing when the limits cannot be kept)
  /// Whether `path` keeps the acceleration limits (velocity limits hold in either case, as far
  /// as the plan's step limits keep them).
  bool within_acceleration_limits = false;
  std::string message;  ///< why the tick timing was kept, empty otherwise
};

/// The plan's path timed within the velocity and acceleration limits of `options` (see the
/// file comment). Velocities and accelerations are those of the waypoints by finite
/// differences: (q_(k+1) - q_k) / (t_(k+1) - t_k) per segment, and the change of that between
/// two segments over half their summed duration (the robot at rest before the first point
/// and after the last). When the temporal problem has no solution even with every event it can
/// pass through passed through (an upper bound too tight for the limits) or stays undecided, or
/// the timed path breaks a velocity constraint, returns toTimedPath(solved) with
/// within_acceleration_limits false and the reason. Pre-condition: solved.solved() for
/// `problem` (UsageError otherwise, and for options out of range).
TimeParameterization parameterizeTime(const PlanningProblem& problem, const Plan& solved,
                                      const TimeOptions& options = {});

}  // namespace stratagem::planning
