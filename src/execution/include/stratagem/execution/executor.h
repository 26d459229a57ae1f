#pragma once
/// @file The executor: a planned trajectory run in the simulated world at the control rate, the
/// strategy graph walked as it goes (DESIGN.md "Execution").
///
/// - Tracking: the controller follows q_ref(t), the plan's path at the plan's time since the
///   current stretch began (the start, or the last replanning). With feed-forward (the
///   default) q_ref is the monotone cubic through the plan's points (reference_trajectory.h),
///   and its velocity and acceleration are fed forward (SimulatedWorld::track); without, it is
///   the piecewise-linear path and the servo alone pulls to it.
/// - Nodes: at a node's planned time it is reached (event `node`); its attaches weld the object
///   to the holder where it is then, if the hand touches it (`attach`; else the event says it
///   is not held), its detaches free it (`detach`). With the fingers grip (SimOptions::grip)
///   no weld: the hand joints that closed over the arc into the node squeeze the object.
/// - Safety: a sensed force above `max_force` stops the execution as a failure.
/// - Guards: an arc into a node with conditional arcs ends as soon as the condition of that
///   node's highest-priority conditional arc holds on the sensed state (`guard`); when it has
///   not held at the arc's planned end the move goes on in the arc's direction, for at most
///   `guard_extension` of its joint travel (a guarded move: "down until the force exceeds").
/// - Conditional arcs: at such a node each arc's condition and its target node's constraints
///   are evaluated on the sensed state, and the valid arc of highest priority is taken
///   (`conditional_arc`); none valid: the execution fails there.
/// - Preplanning (option): each conditional arc's continuation planned ahead from the nominal
///   state, used instead of replanning when the state is near it (ExecutionOptions::preplan).
/// - Replanning: after a conditional arc to another node than the plan's next, after a guard,
///   or when the configuration leaves q_ref by more than the tolerance, the rest of the strategy
///   from the current node is planned again from the simulated configuration (`replan`), within
///   the replanning budget; the plan's scene is what the planner knows, never the world.
/// - Monitoring: every arc's and node's constraints are evaluated on the simulated state at
///   the monitor rate while they are active; each keeps its smallest margin and the seconds it
///   was violated.
/// - The end: once the last node is reached the final q_ref is held for `settle_s`; success
///   when the strategy's end node was reached and its constraints hold after that time (within
///   `end_tolerance`).

#include <atomic>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "stratagem/execution/simulated_world.h"
#include "stratagem/planning/planner.h"
#include "stratagem/planning/strategy_planner.h"
#include "stratagem/robot/robot_model.h"
#include "stratagem/robot/scene.h"
#include "stratagem/strategy/strategy_graph.h"

namespace stratagem::execution {

/// How a plan is executed.
struct ExecutionOptions {
  SimOptions sim;                   ///< the simulated world
  double monitor_rate_hz = 100;     ///< constraint margins sampled this often
  double sample_rate_hz = 100;      ///< samples recorded this often (the control rate at most)
  double tracking_tolerance = 0.1;  ///< rad (m): farther from q_ref than this triggers a replan
  /// Track the smooth reference with velocity and inertia feed-forward; false: the
  /// piecewise-linear path with the position servo alone (the earlier controller: executions
  /// lag by up to about 0.1 rad at 1 rad/s).
  bool feed_forward = true;
  bool replan = true;  ///< plan again after jumps, guards and tracking loss
  /// Take conditional arcs and guard the arcs into their nodes; false plays the plan blindly
  /// (nodes reached at their planned times: the ablation of the conditional arcs).
  bool conditional_arcs = true;
  double replan_budget_s = 2;  ///< budget of one replanning
  /// Plan each conditional arc's continuation ahead, before the execution starts: the rest of
  /// the strategy from the arc's target, starting at the plan's configuration at the arc's
  /// source node (the nominal state there), in the plan's scene with the grasps and releases
  /// the plan makes before that node (event `replan` at t = 0, why "preplanned ..."). When the
  /// arc is taken and the simulated configuration is within `preplan_tolerance` of that
  /// nominal state, the continuation is tracked instead of planning again (event `replan`,
  /// planning_s 0, why "preplanned continuation ..."); else the rest is planned again as
  /// without it.
  bool preplan = false;
  /// rad (m): the largest joint difference from the nominal state a preplanned continuation
  /// is used at.
  double preplan_tolerance = 0.005;
  /// Joint acceleration limit a replanned path is timed with, rad/s^2 (as `plan`'s default).
  double replan_acceleration = 4.0;
  int max_replans = 5;  ///< more than this many: the execution fails
  double settle_s = 1;  ///< the final target held after the last node
  /// How far the end node's constraints may be missed after settling and still count as held
  /// (margin >= -end_tolerance; metres, radians): plans end on region boundaries, and tracking
  /// leaves millimetres.
  double end_tolerance = 0.005;
  /// A sensed force above this stops the execution as a failure, N (a robot's safety stop:
  /// what crushing an object, or hitting one, reads).
  double max_force = 50;
  /// A guarded arc whose guard has not held at its planned end moves on in its direction, for
  /// at most this share of its joint travel (then, after 0.2 s, its node is reached anyway).
  double guard_extension = 0.1;
  /// ... over this many seconds (slowly: a guarded move meets its object gently).
  double guard_extension_s = 1.0;
  std::string planner = "tdcsp-birrt";        ///< the replanning planner
  planning::PlannerParameters parameters;     ///< its parameters
  const std::atomic<bool>* cancel = nullptr;  ///< stops the execution once true (may be null)
  /// Called about every simulated second with (simulated time, planned end).
  std::function<void(double, double)> progress;
};

/// Throws UsageError naming the option when one is out of range.
void checkExecutionOptions(const ExecutionOptions& options);

/// One recorded state.
struct ExecutedSample {
  double t = 0;                                      ///< seconds
  Eigen::VectorXd q;                                 ///< simulated configuration
  Eigen::VectorXd q_ref;                             ///< what the controller tracked
  std::map<std::string, Eigen::Isometry3d> objects;  ///< moving objects' world poses
  std::map<std::string, Wrench> sensors;             ///< sensor readings, sensor frames
};

/// Something that happened (FORMATS.md execution `events`).
struct ExecutionEvent {
  double t = 0;           ///< seconds
  std::string kind;       ///< node, conditional_arc, guard, replan, attach, detach, failure
  std::string node;       ///< the node (node, guard, attach, detach; replan: from_node)
  std::string from, to;   ///< a conditional arc's ends
  int priority = 0;       ///< a conditional arc's priority
  double planning_s = 0;  ///< a replanning's time
  std::string object;     ///< attach and detach: the object
  std::string message;    ///< failure: what failed
};

/// The monitoring of one constraint of an arc or node.
struct MonitoredConstraint {
  std::string where;      ///< "arc A -> B" or "node N" (validator's naming)
  int constraint = 0;     ///< its index in the arc's (node's) constraints
  std::string what;       ///< short form
  double min_margin = 0;  ///< smallest margin seen (constraints::Region::margin)
  double violated_s = 0;  ///< seconds it was outside its region
  int samples = 0;        ///< evaluations
};

/// How it ended.
struct ExecutionOutcome {
  bool success = false;  ///< the end node reached and its constraints held after settling
  std::string reached;   ///< the last node reached
  std::string message;   ///< what succeeded or failed, when and by how much
};

/// The execution of a plan.
struct Execution {
  std::vector<std::string> joint_names;      ///< order of q
  std::vector<ExecutedSample> samples;       ///< at the sample rate
  std::vector<ExecutionEvent> events;        ///< in time order
  std::vector<MonitoredConstraint> monitor;  ///< per arc and node constraint, strategy order
  std::map<std::string, double> node_times;  ///< the nodes reached, when (executed)
  ExecutionOutcome outcome;                  ///< how it ended
  double wall_s = 0;                         ///< wall-clock seconds it took
};

/// Executes `plan` (planned for `expanded` in `plan_scene`) in `world`, which may differ from
/// the plan's scene (the same objects, elsewhere). InputError for a world without an object the
/// strategy names, and for a condition on a sensor the robot lacks; UsageError for bad options
/// or a path not of the robot's configuration size.
Execution execute(const robot::RobotModel& robot, const robot::Scene& plan_scene,
                  const robot::Scene& world, const strategy::StrategyGraph& expanded,
                  const planning::TimedPath& plan, const ExecutionOptions& options);

}  // namespace stratagem::execution
