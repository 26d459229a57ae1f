#pragma once
/// @file One planning problem, compiled once and shared by the planners: a robot in a scene, a
/// strategy (segment) with node constraints split onto [0, 0] arcs, its temporal network in
/// ticks forward and inverted (for a backward tree), every arc's resolved domain constraints and
/// moving joints, the graph's ordering of arcs, and the per-tick step limits of the joints.
///
/// Model/Data split: a PlanningProblem is immutable; planners keep their own workspaces.

#include <Eigen/Core>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <vector>

#include "stratagem/constraints/constraint_set.h"
#include "stratagem/constraints/domain_constraint.h"
#include "stratagem/constraints/projection.h"
#include "stratagem/robot/collision.h"
#include "stratagem/robot/robot_model.h"
#include "stratagem/robot/scene.h"
#include "stratagem/strategy/strategy_graph.h"
#include "stratagem/strategy/temporal_mapping.h"
#include "stratagem/temporal/ac3.h"

namespace stratagem::planning {

/// The named parameters of the planners (settable from the CLI, `stratagem plan --help`).
struct PlannerParameters {
  double tick_seconds = 0.01;  ///< one tick of planner time, seconds (DESIGN.md: 10 ms)
  /// Fraction of each joint's URDF velocity limit one tick may use: a step of one tick moves
  /// joint i by at most velocity_scale * v_i * tick_seconds (so the path at ticks keeps the
  /// velocity limits). In (0, 1].
  double velocity_scale = 1.0;
  /// Most a joint without a velocity limit moves in one tick, radians (metres if prismatic).
  double max_step = 0.02;
  /// Fig. 5: the probability that a random configuration is drawn from the regions of the
  /// constraints expected at the next time point instead of uniformly.
  double constrained_sample_probability = 0.5;
  /// Bidirectional: the probability, per iteration, of sampling another goal configuration
  /// (a new root of the backward tree).
  double goal_sample_probability = 0.05;
  /// Most steps of one extension towards a sample (CONNECT goes on until reached or blocked).
  int max_extend_steps = 400;
  /// The projector onto constraint sets: "newton" (damped Gauss–Newton, the default) or
  /// "rgd" (Randomized Gradient Descent, as in the paper).
  std::string projector = "newton";
  /// Collision checks inside every step, evenly spaced (the end of the step is always checked).
  int collision_substeps = 3;
  /// Most DTP search nodes of one full consistency check of a candidate path.
  std::uint64_t goal_test_node_cap = 20000;
  std::uint64_t seed = 1;  ///< all randomness flows from it: same seed, same plan
};

/// A strategy constraint resolved against robot and scene, as the planner reads it; InputError
/// at the constraint for an unknown object or frame, or a region that cannot be instantiated.
constraints::DomainConstraint resolveConstraint(const robot::RobotModel& robot,
                                                const robot::Scene& scene,
                                                const strategy::DomainConstraint& constraint);

/// Throws UsageError naming the parameter when one is out of range or unknown (projector).
void checkParameters(const PlannerParameters& parameters);

/// The projector a parameter names ("newton" or "rgd"); UsageError for any other name.
std::unique_ptr<constraints::Projector> makeProjector(const std::string& name);

/// An arc of the split strategy as the planners see it.
struct ArcModel {
  temporal::VarId from = 0;  ///< the variable of its earlier node
  temporal::VarId to = 0;    ///< the variable of its later node
  Tick max_duration = 0;     ///< the largest tick its duration allows (kTickInfinity if none)
  std::string describe;      ///< "arc A -> B (file:line)" for messages
  /// Its resolved domain constraints (force and torque ones left out: not checkable offline).
  std::vector<constraints::DomainConstraint> constraints;
  constraints::ConstraintSet set;  ///< the same constraints as a set (points into `constraints`)
  /// Whether some constraint of the arc can be projected onto (not only checked).
  bool projectable = false;
  /// Whether some constraint of the arc measures the motion (velocity): it depends on the step
  /// into a configuration, not only on the configuration.
  bool measures_motion = false;
  /// Whether the arc has a `moving` list: the joints outside it hold still over the arc.
  bool restricts_motion = false;
  /// The configuration indices that may move on the arc (all when !restricts_motion).
  std::vector<std::uint8_t> movable;
};

/// Per-tick flags of one arc at one configuration of a path (see evaluateArcFlags).
enum ArcFlag : std::uint8_t {
  kArcStateViolated = 1,  ///< some domain constraint of the arc fails at the configuration
  kArcStepViolated = 2,   ///< a joint the arc holds still moved on the step into it
};

/// The compiled problem. Holds references to robot and scene: they must outlive it.
class PlanningProblem {
 public:
  /// Compiles `strategy` (expanded: no sub-strategies; UsageError otherwise) for the robot in
  /// the scene from `start` (size dof). Throws InputError for a constraint that does not
  /// resolve against robot and scene (its file, line, key) and UsageError for bad parameters.
  /// The start's validity is not judged here (the planners return kInvalidStart). `contacts`
  /// may touch everywhere on the problem's path (a segment whose every arc allows them).
  PlanningProblem(const robot::RobotModel& robot, const robot::Scene& scene,
                  const strategy::StrategyGraph& strategy, Eigen::VectorXd start,
                  const PlannerParameters& parameters,
                  const std::vector<robot::AllowedContact>& contacts = {});
  PlanningProblem(const PlanningProblem&) = delete;
  PlanningProblem& operator=(const PlanningProblem&) = delete;

  const robot::RobotModel& robot() const { return robot_; }            ///< the robot
  const robot::Scene& scene() const { return scene_; }                 ///< the scene
  const PlannerParameters& parameters() const { return parameters_; }  ///< the parameters
  /// The strategy as given (expanded, unsplit): node ids of results refer to it.
  const strategy::StrategyGraph& strategy() const { return strategy_; }
  /// The strategy with node constraints split onto [0, 0] arcs: what the planner plans.
  const strategy::StrategyGraph& graph() const { return graph_; }
  /// The split graph's temporal network in ticks (variable per node of graph(); arc k of
  /// graph() is duration k).
  const strategy::TemporalMapping& mapping() const { return mapping_; }
  /// AC-3 on mapping().network (forward time, the start at t = 0).
  const temporal::Ac3Network& forwardNetwork() const { return *forward_; }
  /// AC-3 on the inverted network of a backward tree: time counted back from the end (the
  /// target at t' = 0), arc k reversed (its `from` is the arc's `to`), windows left out (they
  /// are absolute and the end time is unknown: a sound relaxation, the full check has them).
  /// Its variables are the forward ones with 0 and the target swapped (backwardVariable).
  const temporal::Ac3Network& backwardNetwork() const { return *backward_; }
  /// The variable of the inverted network that stands for forward variable v (and back: the
  /// swap of 0 and the target is its own inverse).
  temporal::VarId backwardVariable(temporal::VarId v) const;
  /// Number of arcs (of graph()).
  std::size_t arcCount() const { return arcs_.size(); }
  /// Arc k of graph().
  const ArcModel& arc(std::size_t k) const { return arcs_[k]; }
  /// Whether one of arcs a, b must end before the other starts: b.from is reachable from
  /// a.to or a.from from b.to (fig. 6's IsConnected).
  bool ordered(std::size_t a, std::size_t b) const { return ordered_[a * arcs_.size() + b] != 0; }
  /// The variable of the target node of graph().
  temporal::VarId targetVariable() const { return target_; }
  /// The configuration at t = 0.
  const Eigen::VectorXd& start() const { return start_; }
  /// Collision geometry of robot, held objects and scene, with the allowed contacts.
  const robot::CollisionModel& collision() const { return collision_; }
  /// Per configuration index, the most it may move in one tick.
  const Eigen::VectorXd& stepLimits() const { return step_limits_; }
  /// The configuration indices some arc of positive duration may move (all, unless every such
  /// arc restricts motion).
  const std::vector<std::uint8_t>& movable() const { return movable_; }
  /// The arcs that cover the path's last tick whatever the assignment: those into the target
  /// or into a node joined to it by [0, 0] arcs (a split target).
  const std::vector<std::size_t>& goalArcs() const { return goal_arcs_; }
  /// The constraints every goal configuration satisfies: those of goalArcs().
  const constraints::ConstraintSet& goalSet() const { return goal_set_; }
  /// The projector the parameters name.
  const constraints::Projector& projector() const { return *projector_; }
  /// Strategy constraints the planner cannot check (force, torque), in short form.
  const std::vector<std::string>& unchecked() const { return unchecked_; }
  /// The node id of the unsplit strategy for a variable of the split graph.
  const std::string& originalNode(temporal::VarId v) const { return original_node_[v]; }

 private:
  void compileArcs();
  void compileGoal();
  void compileOrdering();
  void compileStepLimits();

  const robot::RobotModel& robot_;
  const robot::Scene& scene_;
  PlannerParameters parameters_;
  strategy::StrategyGraph strategy_;
  strategy::StrategyGraph graph_;
  strategy::TemporalMapping mapping_;
  std::unique_ptr<temporal::Ac3Network> forward_;
  std::unique_ptr<temporal::Ac3Network> backward_;
  std::vector<ArcModel> arcs_;
  std::vector<std::uint8_t> ordered_;
  temporal::VarId target_ = 0;
  Eigen::VectorXd start_;
  robot::CollisionModel collision_;
  Eigen::VectorXd step_limits_;
  std::vector<std::uint8_t> movable_;
  std::vector<std::size_t> goal_arcs_;
  constraints::ConstraintSet goal_set_;
  std::unique_ptr<constraints::Projector> projector_;
  std::vector<std::string> unchecked_;
  std::vector<std::string> original_node_;
};

/// Per-thread buffers of evaluateArcFlags.
struct FlagWorkspace {
  /// Buffers sized for the problem's robot.
  explicit FlagWorkspace(const PlanningProblem& problem);
  robot::RobotData data;                        ///< kinematics at the configuration
  constraints::ConstraintWorkspace constraint;  ///< constraint evaluation scratch
  Eigen::VectorXd value;                        ///< one constraint's value
  Eigen::VectorXd error;                        ///< one constraint's error
  Eigen::VectorXd midpoint;                     ///< the middle of the step into q
  robot::RobotData midpoint_data;               ///< kinematics there
  robot::RobotData previous_data;               ///< kinematics at the step's other end
  Eigen::VectorXd near;                         ///< a point just before one on the step
};

/// Most the middle of a step may miss an arc's constraints (error norm, metres and radians):
/// projected configurations sit on region boundaries and the straight joint-space step
/// between two of them can bulge out by O(step^2); an independent check sampling between
/// path points (tolerance 1e-4) must not see it.
inline constexpr double kMidpointTolerance = 5e-5;

/// Which way a step runs in time: from `previous` to q (a forward tree, a path), or from q to
/// `previous` (a backward tree, whose parents come later).
enum class StepTime { kIntoQ, kFromQ };

/// Writes into flags[k] (size arcCount()) the ArcFlag bits of every arc at configuration q,
/// joined to `previous` by one tick (nullptr at a root: no step, velocity zero). For an arc of
/// positive duration a state counts as violated also when the middle of the step misses the
/// arc's constraints by more than kMidpointTolerance, or when a motion constraint fails
/// somewhere on the step (see stepKeepsMotion); a [0, 0] arc (a node's constraints) is judged
/// at q alone. Runs forward kinematics at q into workspace.data. Allocation-free.
void evaluateArcFlags(const PlanningProblem& problem, const Eigen::VectorXd& q,
                      const Eigen::VectorXd* previous, std::span<std::uint8_t> flags,
                      FlagWorkspace& workspace, StepTime time = StepTime::kIntoQ);

/// Whether the motion constraints (velocity) of arc k hold on the straight step between q and
/// `previous` run in `time` over one tick: the velocity of the step's interpolation is checked
/// at its start, middle and end (the velocity over any part of the step lies between those of
/// its ends as far as it varies linearly, so a denser check of the path agrees), or at q alone
/// (`at_q_only`: a node's constraints, which hold at an instant). Pre-condition: workspace.data
/// holds the kinematics at q. Uses the other buffers. Allocation-free.
bool stepKeepsMotion(const PlanningProblem& problem, std::size_t k, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& previous, StepTime time, FlagWorkspace& workspace,
                     bool at_q_only = false);

/// Whether a point strictly inside the step from -> to collides: parameters().collision_substeps
/// evenly spaced points are checked (the ends are the caller's). Uses workspace.midpoint and
/// workspace.midpoint_data; adds the checks made to `checks`. Allocation-free.
bool stepInteriorCollides(const PlanningProblem& problem, const Eigen::VectorXd& from,
                          const Eigen::VectorXd& to, robot::CollisionData& collision,
                          FlagWorkspace& workspace, std::uint64_t& checks);

/// Sets (or clears) the kArcStepViolated bit of every arc: set when the arc holds still a
/// joint that differs between `previous` and `q`. Allocation-free.
void setStepFlags(const PlanningProblem& problem, const Eigen::Ref<const Eigen::VectorXd>& previous,
                  const Eigen::Ref<const Eigen::VectorXd>& q, std::span<std::uint8_t> flags);

/// The ArcViolation AC-3 needs for an arc's flags (a state violation implies the step one).
temporal::ArcViolation toViolation(std::uint8_t flags);

}  // namespace stratagem::planning
