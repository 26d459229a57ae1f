#include "stratagem/planning/planning_problem.h"

#include <algorithm>
#include <cmath>
#include <numbers>

#include "stratagem/constraints/newton_projector.h"
#include "stratagem/constraints/rgd_projector.h"
#include "stratagem/core/error.h"
#include "stratagem/robot/kinematics.h"
#include "stratagem/strategy/node_splitting.h"

namespace stratagem::planning {
namespace {

constexpr double kDegree = std::numbers::pi / 180.0;

constraints::RegionShape toShape(strategy::RegionType type) {
  switch (type) {
    case strategy::RegionType::kBox:
      return constraints::RegionShape::kBox;
    case strategy::RegionType::kSphere:
      return constraints::RegionShape::kSphere;
    case strategy::RegionType::kCylinder:
      return constraints::RegionShape::kCylinder;
    case strategy::RegionType::kCone:
      return constraints::RegionShape::kCone;
  }
  throw UsageError("unknown region type");
}

/// The planner's own reading of a strategy constraint (validation keeps its own: DESIGN.md).
constraints::ConstraintSpec toSpec(const strategy::DomainConstraint& c) {
  const double box_scale = c.region.box_in_degrees ? kDegree : 1.0;
  constraints::ConstraintSpec spec;
  spec.object = c.object;
  spec.quantity = c.quantity;
  spec.region.shape = toShape(c.region.type);
  spec.region.min = Eigen::Map<const Eigen::VectorXd>(
                        c.region.min.data(), static_cast<Eigen::Index>(c.region.min.size())) *
                    box_scale;
  spec.region.max = Eigen::Map<const Eigen::VectorXd>(
                        c.region.max.data(), static_cast<Eigen::Index>(c.region.max.size())) *
                    box_scale;
  spec.region.radius = c.region.radius;
  spec.region.z = c.region.z;
  spec.region.half_angle = {c.region.half_angle_deg.lo * kDegree,
                            c.region.half_angle_deg.hi * kDegree};
  spec.frame = c.region.frame;
  spec.offset = c.region.offset.toIsometry();
  spec.where = c.where;
  return spec;
}

bool isSensorQuantity(Quantity q) { return q == Quantity::kForce || q == Quantity::kTorque; }

void requireIn(double value, double lo, double hi, const char* name) {
  if (!(value >= lo && value <= hi)) {
    throw UsageError(std::string("planner parameter ") + name + " = " + std::to_string(value) +
                     " must lie in [" + std::to_string(lo) + ", " + std::to_string(hi) + "]");
  }
}

/// The inverted network of a backward tree: variables 0 and `target` swapped, arcs reversed,
/// no windows.
temporal::TemporalNetwork invertedNetwork(const temporal::TemporalNetwork& forward,
                                          temporal::VarId target) {
  auto swap = [target](temporal::VarId v) { return v == 0 ? target : v == target ? 0 : v; };
  temporal::TemporalNetwork inverted(forward.name(target));
  for (temporal::VarId v = 1; v < forward.variableCount(); ++v) {
    inverted.addVariable(forward.name(swap(v)));
  }
  for (const temporal::Duration& d : forward.durations()) {
    inverted.addDuration(swap(d.to), swap(d.from), d.allowed);
  }
  return inverted;
}

}  // namespace

constraints::DomainConstraint resolveConstraint(const robot::RobotModel& robot,
                                                const robot::Scene& scene,
                                                const strategy::DomainConstraint& c) {
  try {
    return constraints::DomainConstraint(robot, scene, toSpec(c));
  } catch (const UsageError& e) {
    throw InputError(c.where, std::string("region cannot be used: ") + e.what(), "region",
                     strategy::toShortString(c));
  }
}

void checkParameters(const PlannerParameters& p) {
  requireIn(p.tick_seconds, 1e-6, 10.0, "tick_seconds");
  requireIn(p.velocity_scale, 1e-6, 1.0, "velocity_scale");
  requireIn(p.max_step, 1e-6, 1.0, "max_step");
  requireIn(p.constrained_sample_probability, 0.0, 1.0, "constrained_sample_probability");
  requireIn(p.goal_sample_probability, 0.0, 1.0, "goal_sample_probability");
  requireIn(p.max_extend_steps, 1, 1e7, "max_extend_steps");
  requireIn(p.collision_substeps, 0, 100, "collision_substeps");
  if (p.goal_test_node_cap == 0)
    throw UsageError("planner parameter goal_test_node_cap must be > 0");
  makeProjector(p.projector);
}

std::unique_ptr<constraints::Projector> makeProjector(const std::string& name) {
  if (name == "newton") return std::make_unique<constraints::NewtonProjector>();
  if (name == "rgd") return std::make_unique<constraints::RgdProjector>();
  throw UsageError("unknown projector '" + name + "' (expected newton or rgd)");
}

PlanningProblem::PlanningProblem(const robot::RobotModel& robot, const robot::Scene& scene,
                                 const strategy::StrategyGraph& strategy, Eigen::VectorXd start,
                                 const PlannerParameters& parameters,
                                 const std::vector<robot::AllowedContact>& contacts)
    : robot_(robot),
      scene_(scene),
      parameters_(parameters),
      strategy_(strategy),
      start_(std::move(start)),
      collision_(robot, scene, contacts) {
  if (strategy.hasSubStrategies()) {
    throw UsageError("PlanningProblem: expand the strategy's sub-strategies first");
  }
  if (start_.size() != robot.dof()) {
    throw UsageError("PlanningProblem: the start has " + std::to_string(start_.size()) +
                     " values, the robot " + std::to_string(robot.dof()) + " joints");
  }
  checkParameters(parameters_);
  projector_ = makeProjector(parameters_.projector);
  graph_ = strategy::splitNodeConstraints(strategy_);
  mapping_ = strategy::toTemporalNetwork(graph_, parameters_.tick_seconds);
  target_ = static_cast<temporal::VarId>(graph_.nodes.size() - 1);
  forward_ = std::make_unique<temporal::Ac3Network>(mapping_.network);
  backward_ = std::make_unique<temporal::Ac3Network>(invertedNetwork(mapping_.network, target_));
  for (const auto& id : mapping_.node_of_variable) {
    original_node_.emplace_back(strategy::originalNodeId(id));
  }
  compileArcs();
  compileOrdering();
  compileStepLimits();
}

temporal::VarId PlanningProblem::backwardVariable(temporal::VarId v) const {
  return v == 0 ? target_ : v == target_ ? 0 : v;
}

void PlanningProblem::compileArcs() {
  const auto dof = static_cast<std::size_t>(robot_.dof());
  movable_.assign(dof, 0);
  arcs_.resize(graph_.arcs.size());
  for (std::size_t k = 0; k < graph_.arcs.size(); ++k) {
    const strategy::Arc& source = graph_.arcs[k];
    ArcModel& arc = arcs_[k];
    const temporal::Duration& d = mapping_.network.durations()[k];
    arc.from = d.from;
    arc.to = d.to;
    arc.max_duration = d.allowed.empty() ? 0 : d.allowed.intervals().back().hi;
    arc.describe = mapping_.duration_sources[k].describe();
    for (const auto& c : source.constraints) {
      if (isSensorQuantity(c.quantity)) {
        unchecked_.push_back(strategy::nameOf(source) + ": " + strategy::toShortString(c));
        continue;
      }
      arc.constraints.push_back(resolveConstraint(robot_, scene_, c));
      arc.projectable = arc.projectable || arc.constraints.back().isProjectable();
      arc.measures_motion = arc.measures_motion || !arc.constraints.back().isProjectable();
    }
    arc.set = constraints::ConstraintSet(arc.constraints);
    arc.restricts_motion = source.moving.has_value();
    arc.movable.assign(dof, arc.restricts_motion ? 0 : 1);
    if (arc.restricts_motion) {
      try {
        const auto mask = constraints::JointMask::ofGroups(robot_, *source.moving);
        for (int i : mask.indices()) arc.movable[static_cast<std::size_t>(i)] = 1;
      } catch (const UsageError& e) {
        throw InputError(source.where, e.what(), "moving");
      }
    }
    // A [0, 0] arc (a split node) spans no step: it lets nothing move.
    if (arc.max_duration > 0) {
      for (std::size_t i = 0; i < dof; ++i) movable_[i] |= arc.movable[i];
    }
  }
  compileGoal();
}

void PlanningProblem::compileGoal() {
  // The variables forced to the target's tick: the target and, transitively, the `from` of
  // every [0, 0] arc into one of them (split node constraints).
  std::vector<std::uint8_t> at_end(graph_.nodes.size(), 0);
  at_end[target_] = 1;
  for (bool changed = true; changed;) {
    changed = false;
    for (std::size_t k = 0; k < arcs_.size(); ++k) {
      const auto& allowed = mapping_.network.durations()[k].allowed;
      const bool zero = allowed.intervals().size() == 1 && allowed.intervals().front().lo == 0 &&
                        allowed.intervals().front().hi == 0;
      if (zero && at_end[arcs_[k].to] && !at_end[arcs_[k].from]) {
        at_end[arcs_[k].from] = 1;
        changed = true;
      }
    }
  }
  for (std::size_t k = 0; k < arcs_.size(); ++k) {
    if (!at_end[arcs_[k].to]) continue;
    goal_arcs_.push_back(k);
    for (const auto& c : arcs_[k].constraints) goal_set_.add(c);
  }
}

void PlanningProblem::compileOrdering() {
  const std::size_t n = graph_.nodes.size();
  // reach[i * n + j]: node j is reachable from node i (i itself included).
  std::vector<std::uint8_t> reach(n * n, 0);
  for (std::size_t i = 0; i < n; ++i) reach[i * n + i] = 1;
  // Variables are in `nodes` order but arcs need not go forward in it: iterate to a fixpoint.
  for (bool changed = true; changed;) {
    changed = false;
    for (const ArcModel& arc : arcs_) {
      for (std::size_t i = 0; i < n; ++i) {
        if (!reach[i * n + arc.from]) continue;
        for (std::size_t j = 0; j < n; ++j) {
          if (reach[arc.to * n + j] && !reach[i * n + j]) {
            reach[i * n + j] = 1;
            changed = true;
          }
        }
      }
    }
  }
  const std::size_t m = arcs_.size();
  ordered_.assign(m * m, 0);
  for (std::size_t a = 0; a < m; ++a) {
    for (std::size_t b = 0; b < m; ++b) {
      ordered_[a * m + b] =
          (reach[arcs_[a].to * n + arcs_[b].from] || reach[arcs_[b].to * n + arcs_[a].from]) ? 1
                                                                                             : 0;
    }
  }
}

void PlanningProblem::compileStepLimits() {
  step_limits_.resize(robot_.dof());
  const Eigen::VectorXd& velocity = robot_.velocityLimits();
  for (Eigen::Index i = 0; i < robot_.dof(); ++i) {
    const double v = velocity[i];
    const bool limited = std::isfinite(v) && v > 0;
    step_limits_[i] = limited ? std::min(parameters_.max_step,
                                         parameters_.velocity_scale * v * parameters_.tick_seconds)
                              : parameters_.max_step;
  }
}

FlagWorkspace::FlagWorkspace(const PlanningProblem& problem)
    : data(problem.robot()),
      constraint(problem.robot()),
      value(std::max<Eigen::Index>(16, problem.robot().dof())),
      error(std::max<Eigen::Index>(16, problem.robot().dof())),
      midpoint(problem.robot().dof()),
      midpoint_data(problem.robot()),
      previous_data(problem.robot()),
      near(problem.robot().dof()) {}

namespace {

/// Which constraints of an arc an evaluation looks at.
enum class Part { kAll, kState, kMotion };

/// Whether every constraint of the arc (of `part`: all, those of the configuration alone, or
/// those of the motion) holds at the configuration of `data`: exactly (tolerance < 0), or
/// within an error norm of `tolerance`.
bool arcHolds(const PlanningProblem& problem, const ArcModel& arc, const robot::RobotData& data,
              const constraints::EvaluationContext& context, FlagWorkspace& workspace,
              double tolerance, Part part = Part::kAll) {
  for (const auto& c : arc.constraints) {
    if (part != Part::kAll && c.isProjectable() != (part == Part::kState)) continue;
    auto value = workspace.value.head(c.dimension());
    auto error = workspace.error.head(c.errorDimension());
    const bool holds =
        c.evaluate(problem.robot(), data, context, workspace.constraint, value, error);
    if (tolerance < 0 ? !holds : error.norm() > tolerance) return false;
  }
  return true;
}

}  // namespace

void evaluateArcFlags(const PlanningProblem& problem, const Eigen::VectorXd& q,
                      const Eigen::VectorXd* previous, std::span<std::uint8_t> flags,
                      FlagWorkspace& workspace, StepTime time) {
  const robot::RobotModel& robot = problem.robot();
  robot::forwardKinematics(robot, workspace.data, q);
  const constraints::EvaluationContext at_rest;
  bool midpoint_ready = false;
  for (std::size_t k = 0; k < problem.arcCount(); ++k) {
    const ArcModel& arc = problem.arc(k);
    // The motion constraints are checked along the step (stepKeepsMotion), the others at q.
    const Part at_q = previous != nullptr && arc.measures_motion ? Part::kState : Part::kAll;
    std::uint8_t f = arcHolds(problem, arc, workspace.data, at_rest, workspace, -1, at_q)
                         ? 0
                         : kArcStateViolated;
    // The middle of the step lies inside an arc of positive duration that covers q; a [0, 0]
    // arc (a node's constraints) holds at an instant, so only q itself is its business.
    const bool spans_steps = arc.max_duration > 0;
    if (f == 0 && previous != nullptr && arc.projectable && spans_steps) {
      if (!midpoint_ready) {
        workspace.midpoint = 0.5 * (q + *previous);
        robot::forwardKinematics(robot, workspace.midpoint_data, workspace.midpoint);
        midpoint_ready = true;
      }
      if (!arcHolds(problem, arc, workspace.midpoint_data, at_rest, workspace, kMidpointTolerance,
                    Part::kState)) {
        f = kArcStateViolated;
      }
    }
    if (f == 0 && previous != nullptr && arc.measures_motion &&
        !stepKeepsMotion(problem, k, q, *previous, time, workspace, !spans_steps)) {
      f = kArcStateViolated;
    }
    flags[k] = f;
  }
  if (previous != nullptr) setStepFlags(problem, *previous, q, flags);
}

bool stepKeepsMotion(const PlanningProblem& problem, std::size_t k, const Eigen::VectorXd& q,
                     const Eigen::VectorXd& previous, StepTime time, FlagWorkspace& workspace,
                     bool at_q_only) {
  // Relative length of the chord that stands for the velocity at a point of the step.
  constexpr double kChord = 1e-4;
  const robot::RobotModel& robot = problem.robot();
  const ArcModel& arc = problem.arc(k);
  const bool into_q = time == StepTime::kIntoQ;
  const Eigen::VectorXd& first = into_q ? previous : q;
  const Eigen::VectorXd& second = into_q ? q : previous;
  const constraints::EvaluationContext context{
      &workspace.near, kChord * problem.parameters().tick_seconds, {}};
  // At the first end, the middle and the second end of the step, each through the chord that
  // ends there (s: where on the step, from first to second).
  const auto holdsAt = [&](double s, const robot::RobotData& data) {
    workspace.near = first + (s - kChord) * (second - first);
    return arcHolds(problem, arc, data, context, workspace, -1, Part::kMotion);
  };
  if (!holdsAt(into_q ? 1.0 : 0.0, workspace.data)) return false;
  if (at_q_only) return true;
  robot::forwardKinematics(robot, workspace.previous_data, previous);
  workspace.midpoint = 0.5 * (first + second);
  robot::forwardKinematics(robot, workspace.midpoint_data, workspace.midpoint);
  return holdsAt(0.5, workspace.midpoint_data) &&
         holdsAt(into_q ? 0.0 : 1.0, workspace.previous_data);
}

bool stepInteriorCollides(const PlanningProblem& problem, const Eigen::VectorXd& from,
                          const Eigen::VectorXd& to, robot::CollisionData& collision,
                          FlagWorkspace& workspace, std::uint64_t& checks) {
  const int substeps = problem.parameters().collision_substeps;
  for (int k = 1; k <= substeps; ++k) {
    ++checks;
    const double s = static_cast<double>(k) / (substeps + 1);
    workspace.midpoint = from + s * (to - from);
    robot::forwardKinematics(problem.robot(), workspace.midpoint_data, workspace.midpoint);
    if (robot::inCollision(problem.collision(), collision, workspace.midpoint_data)) return true;
  }
  return false;
}

void setStepFlags(const PlanningProblem& problem, const Eigen::Ref<const Eigen::VectorXd>& previous,
                  const Eigen::Ref<const Eigen::VectorXd>& q, std::span<std::uint8_t> flags) {
  for (std::size_t k = 0; k < problem.arcCount(); ++k) {
    const ArcModel& arc = problem.arc(k);
    flags[k] &= static_cast<std::uint8_t>(~kArcStepViolated);
    if (!arc.restricts_motion) continue;
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      if (!arc.movable[static_cast<std::size_t>(i)] && q[i] != previous[i]) {
        flags[k] |= kArcStepViolated;
        break;
      }
    }
  }
}

temporal::ArcViolation toViolation(std::uint8_t flags) {
  if (flags & kArcStateViolated) return temporal::ArcViolation::kAtTick;
  if (flags & kArcStepViolated) return temporal::ArcViolation::kOverStep;
  return temporal::ArcViolation::kNone;
}

}  // namespace stratagem::planning
