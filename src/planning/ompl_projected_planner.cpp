#include "stratagem/planning/ompl_projected_planner.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdint>
#include <limits>
#include <memory>
#include <mutex>
#include <numbers>
#include <span>
#include <vector>

#include <ompl/base/ConstrainedSpaceInformation.h>
#include <ompl/base/Constraint.h>
#include <ompl/base/PlannerData.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/base/spaces/constraint/ProjectedStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/util/Console.h>

#include "stratagem/constraints/constrained_sample.h"
#include "stratagem/core/rng.h"
#include "stratagem/planning/path_check.h"
#include "stratagem/robot/collision.h"
#include "stratagem/robot/kinematics.h"
#include "stratagem/temporal/ac3.h"

namespace stratagem::planning {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

/// Goal configurations sampled before planning, at most.
constexpr std::size_t kGoalCount = 4;
/// constrainedSample calls made to find them, at most.
constexpr int kGoalAttempts = 200;
/// Fraction of the exact bound used for the manifold step (floating-point room).
constexpr double kDeltaMargin = 0.99;

/// Silences OMPL's console while at least one instance lives, in any thread (OMPL's log level
/// is process-wide: the last one to go restores it).
class QuietOmpl {
 public:
  QuietOmpl() {
    const std::lock_guard<std::mutex> lock(mutex());
    if (count()++ == 0) {
      previous() = ompl::msg::getLogLevel();
      ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
    }
  }
  ~QuietOmpl() {
    const std::lock_guard<std::mutex> lock(mutex());
    if (--count() == 0) ompl::msg::setLogLevel(previous());
  }
  QuietOmpl(const QuietOmpl&) = delete;
  QuietOmpl& operator=(const QuietOmpl&) = delete;

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  static int& count() {
    static int c = 0;
    return c;
  }
  static ompl::msg::LogLevel& previous() {
    static ompl::msg::LogLevel level = ompl::msg::LOG_INFO;
    return level;
  }
};

/// Whether arc k is a split node constraint: its duration is exactly [0, 0].
bool isNodeArc(const PlanningProblem& problem, std::size_t k) {
  const auto& intervals = problem.mapping().network.durations()[k].allowed.intervals();
  return intervals.size() == 1 && intervals.front().lo == 0 && intervals.front().hi == 0;
}

/// The configuration indices an arc may move.
std::vector<int> movableIndices(const ArcModel& arc) {
  std::vector<int> indices;
  for (std::size_t i = 0; i < arc.movable.size(); ++i) {
    if (arc.movable[i]) indices.push_back(static_cast<int>(i));
  }
  return indices;
}

/// Why the problem is not single-arc with projectable constraints (empty when it is); sets
/// `motion_arc` when it is.
std::string whyUnsupported(const PlanningProblem& problem, std::size_t& motion_arc) {
  std::vector<std::size_t> motion;
  for (std::size_t k = 0; k < problem.arcCount(); ++k) {
    if (!isNodeArc(problem, k)) motion.push_back(k);
  }
  if (motion.size() != 1) {
    return "ompl-projected plans single-arc problems; this one has " +
           std::to_string(motion.size()) + " arcs of non-zero duration";
  }
  const ArcModel& arc = problem.arc(motion.front());
  for (const auto& c : arc.constraints) {
    if (!c.isProjectable()) {
      return arc.describe + ": a " + std::string(toString(c.quantity())) +
             " constraint cannot be projected";
    }
  }
  const std::size_t dimension = movableIndices(arc).size();
  if (static_cast<std::size_t>(arc.set.errorDimension()) >= dimension) {
    return arc.describe + ": " + std::to_string(arc.set.errorDimension()) +
           " constraint error rows leave no manifold in its " + std::to_string(dimension) +
           " movable joints";
  }
  motion_arc = motion.front();
  return {};
}

/// The ambient space's coordinates (the arc's movable indices) within full configurations whose
/// other indices hold the start.
struct Embedding {
  std::vector<int> indices;  ///< configuration index of each ambient coordinate
  Eigen::VectorXd base;      ///< the start

  /// q = base with the ambient coordinates x written in.
  void toFull(const Eigen::Ref<const Eigen::VectorXd>& x, Eigen::VectorXd& q) const {
    q = base;
    for (std::size_t c = 0; c < indices.size(); ++c)
      q[indices[c]] = x[static_cast<Eigen::Index>(c)];
  }
  /// The ambient coordinates of q.
  void toAmbient(const Eigen::VectorXd& q, Eigen::Ref<Eigen::VectorXd> x) const {
    for (std::size_t c = 0; c < indices.size(); ++c)
      x[static_cast<Eigen::Index>(c)] = q[indices[c]];
  }
};

/// The ambient coordinates of a state of a constrained space.
const Eigen::Map<Eigen::VectorXd>& coordinates(const ob::State* state) {
  return *state->as<ob::ConstrainedStateSpace::StateType>();
}

/// Whether every joint of q is within its limits.
bool withinLimits(const robot::RobotModel& robot, const Eigen::VectorXd& q) {
  return (q.array() >= robot.lowerLimits().array()).all() &&
         (q.array() <= robot.upperLimits().array()).all();
}

/// A joint limit as a bound of the sampled box: `otherwise` for a joint without one (as
/// constraints::uniformConfiguration does).
double samplingBound(double limit, double otherwise) {
  return std::isfinite(limit) ? limit : otherwise;
}

/// Validity of full configurations for the arc: limits, constraints, collision.
class ConfigurationChecker {
 public:
  /// Buffers for the problem's robot; checks are counted into stats.
  ConfigurationChecker(const PlanningProblem& problem, PlanStats& stats)
      : problem_(problem),
        stats_(stats),
        workspace_(problem.robot()),
        collision_(problem.collision()) {}

  /// Whether q is within the limits, satisfies every constraint of `set` and is collision-free.
  bool valid(const Eigen::VectorXd& q, const constraints::ConstraintSet& set) {
    const robot::RobotModel& robot = problem_.robot();
    if (!withinLimits(robot, q)) return false;
    robot::forwardKinematics(robot, workspace_.data(), q);
    if (!constraints::allHold(robot, workspace_.data(), set, {}, workspace_)) return false;
    ++stats_.collision_checks;
    return !robot::inCollision(problem_.collision(), collision_, workspace_.data());
  }

 private:
  const PlanningProblem& problem_;
  PlanStats& stats_;
  constraints::SetWorkspace workspace_;
  robot::CollisionData collision_;
};

/// The arc's constraints as an OMPL constraint on the ambient coordinates: function and Jacobian
/// of the stacked region error, projection by the problem's projector (exact satisfaction).
class ArcConstraint final : public ob::Constraint {
 public:
  /// The constraint of `arc`; projections are counted into stats.
  ArcConstraint(const PlanningProblem& problem, const ArcModel& arc, const Embedding& embedding,
                Rng rng, PlanStats& stats)
      : ob::Constraint(static_cast<unsigned>(embedding.indices.size()),
                       static_cast<unsigned>(arc.set.errorDimension())),
        problem_(problem),
        arc_(arc),
        embedding_(embedding),
        mask_(constraints::JointMask::ofIndices(problem.robot().dof(), embedding.indices)),
        rng_(rng),
        stats_(stats),
        workspace_(problem.robot()) {}

  using ob::Constraint::function;
  using ob::Constraint::jacobian;
  using ob::Constraint::project;

  /// The stacked region error at x.
  void function(const Eigen::Ref<const Eigen::VectorXd>& x,
                Eigen::Ref<Eigen::VectorXd> out) const override {
    embedding_.toFull(x, q_);
    constraints::evaluateSet(problem_.robot(), arc_.set, q_, workspace_.set, false);
    out = workspace_.set.error();
  }
  /// Its Jacobian with respect to the ambient coordinates.
  void jacobian(const Eigen::Ref<const Eigen::VectorXd>& x,
                Eigen::Ref<Eigen::MatrixXd> out) const override {
    embedding_.toFull(x, q_);
    constraints::evaluateSet(problem_.robot(), arc_.set, q_, workspace_.set, true);
    const auto full = workspace_.set.jacobian();
    for (std::size_t c = 0; c < embedding_.indices.size(); ++c) {
      out.col(static_cast<Eigen::Index>(c)) = full.col(embedding_.indices[c]);
    }
  }
  /// Projects x with the problem's projector; true when every constraint holds.
  bool project(Eigen::Ref<Eigen::VectorXd> x) const override {
    embedding_.toFull(x, q_);
    ++stats_.projections;
    const auto result =
        problem_.projector().project(problem_.robot(), arc_.set, mask_, q_, rng_, workspace_);
    embedding_.toAmbient(q_, x);
    if (!result.converged()) ++stats_.projection_failures;
    return result.converged();
  }

 private:
  const PlanningProblem& problem_;
  const ArcModel& arc_;
  const Embedding& embedding_;
  constraints::JointMask mask_;
  mutable Rng rng_;  // OMPL's interface is const; these are per-planner scratch
  PlanStats& stats_;
  mutable constraints::ProjectionWorkspace workspace_;
  mutable Eigen::VectorXd q_;
};

/// OMPL's state validity: the full configuration of a state passes the ConfigurationChecker.
class ArcValidityChecker final : public ob::StateValidityChecker {
 public:
  /// Checks states of `si` against `set`.
  ArcValidityChecker(ob::SpaceInformation* si, ConfigurationChecker& checker,
                     const Embedding& embedding, const constraints::ConstraintSet& set)
      : ob::StateValidityChecker(si), checker_(checker), embedding_(embedding), set_(set) {}

  /// Whether the state is within the limits, on the arc's constraints and collision-free.
  bool isValid(const ob::State* state) const override {
    embedding_.toFull(coordinates(state), q_);
    return checker_.valid(q_, set_);
  }

 private:
  ConfigurationChecker& checker_;
  const Embedding& embedding_;
  const constraints::ConstraintSet& set_;
  mutable Eigen::VectorXd q_;
};

/// The ambient sampler with its own seed (OMPL's samplers draw their seeds from the process-wide
/// generator otherwise).
class SeededSampler final : public ob::RealVectorStateSampler {
 public:
  /// A uniform sampler of `space` started from `seed`.
  SeededSampler(const ob::StateSpace* space, std::uint32_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(seed);
  }
};

/// RRTConnect with its own generator seeded.
class SeededRrtConnect final : public og::RRTConnect {
 public:
  /// RRTConnect on `si` with rng_ started from `seed`.
  SeededRrtConnect(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::RRTConnect(si) {
    rng_.setLocalSeed(seed);
  }
};

/// OMPL's path simplifier with its own generator seeded.
class SeededSimplifier final : public og::PathSimplifier {
 public:
  /// A simplifier on `si` with rng_ started from `seed`.
  SeededSimplifier(const ob::SpaceInformationPtr& si, std::uint32_t seed) : og::PathSimplifier(si) {
    rng_.setLocalSeed(seed);
  }
};

/// A 32-bit seed for OMPL's generators.
std::uint32_t drawSeed(Rng& rng) { return static_cast<std::uint32_t>(rng.next() >> 32); }

/// Appends q unless it equals the last configuration.
void appendDistinct(std::vector<Eigen::VectorXd>& path, const Eigen::VectorXd& q) {
  if (path.empty() || path.back() != q) path.push_back(q);
}

/// One solve: the OMPL set-up, goal sampling, planning rounds and the check of each path.
class Session {
 public:
  /// A session for the supported arc `arc` filling `plan`.
  Session(const PlanningProblem& problem, std::size_t arc, const Termination& termination,
          Plan& plan);
  /// Plans; fills the plan's path and node ticks when solved and returns the status.
  PlanStatus run();

 private:
  bool startValid();
  bool sampleGoals();
  void setUpOmpl();
  ob::ProblemDefinitionPtr problemDefinition() const;
  bool planRound(og::RRTConnect& planner, og::PathSimplifier& simplifier);
  void countTrees(const og::RRTConnect& planner);
  bool densify(const og::PathGeometric& path, std::vector<Eigen::VectorXd>& ticks) const;
  bool acceptPath(std::vector<Eigen::VectorXd> ticks);
  bool stepsWithinLimits(const std::vector<Eigen::VectorXd>& ticks) const;
  bool holdUntilTarget(std::vector<Eigen::VectorXd>& ticks) const;
  std::vector<std::uint8_t> flagsOf(const std::vector<Eigen::VectorXd>& ticks) const;
  Eigen::VectorXd fullOf(const ob::State* state) const;
  bool stopped() const { return termination_.shouldStop(plan_.stats.iterations); }

  const PlanningProblem& problem_;
  const ArcModel& arc_;
  const Termination& termination_;
  Plan& plan_;
  Rng rng_;
  Rng sampler_seeds_;
  Embedding embedding_;
  ConfigurationChecker checker_;
  temporal::Restrictions restrictions_;
  std::vector<Eigen::VectorXd> goals_;
  std::shared_ptr<ob::ProjectedStateSpace> space_;
  ob::SpaceInformationPtr si_;
};

Session::Session(const PlanningProblem& problem, std::size_t arc, const Termination& termination,
                 Plan& plan)
    : problem_(problem),
      arc_(problem.arc(arc)),
      termination_(termination),
      plan_(plan),
      rng_(problem.parameters().seed),
      sampler_seeds_(rng_.split()),
      embedding_{movableIndices(arc_), problem.start()},
      checker_(problem, plan.stats),
      restrictions_(problem.forwardNetwork().initialRestrictions()) {}

PlanStatus Session::run() {
  temporal::Ac3Workspace ac3(problem_.forwardNetwork());
  if (!temporal::propagate(problem_.forwardNetwork(), restrictions_, ac3)) {
    plan_.message = "AC-3 empties a restriction of the temporal network";
    return PlanStatus::kTemporallyInconsistent;
  }
  if (!startValid()) return PlanStatus::kInvalidStart;
  if (!sampleGoals()) {
    if (!stopped()) return PlanStatus::kInvalidGoal;
    plan_.message = "the budget ended before a goal configuration was found";
    return PlanStatus::kTimeout;
  }
  setUpOmpl();
  SeededRrtConnect planner(si_, drawSeed(rng_));
  planner.setProblemDefinition(problemDefinition());
  SeededSimplifier simplifier(si_, drawSeed(rng_));
  while (!stopped()) {
    if (planRound(planner, simplifier)) return PlanStatus::kSolved;
  }
  plan_.message = "no path passed the check within the budget";
  return PlanStatus::kTimeout;
}

bool Session::startValid() {
  const Eigen::VectorXd& start = problem_.start();
  if (!checker_.valid(start, arc_.set)) {
    plan_.message = "the start is outside the joint limits, collides or violates " + arc_.describe;
    return false;
  }
  FlagWorkspace workspace(problem_);
  std::vector<std::uint8_t> flags(problem_.arcCount());
  evaluateArcFlags(problem_, start, nullptr, flags, workspace);
  for (std::size_t k = 0; k < problem_.arcCount(); ++k) {
    if (isNodeArc(problem_, k) && problem_.arc(k).to != problem_.targetVariable() && flags[k]) {
      plan_.message = "the start violates " + problem_.arc(k).describe;
      return false;
    }
  }
  return true;
}

bool Session::sampleGoals() {
  constraints::ConstraintSet set = arc_.set;
  for (const auto* c : problem_.goalSet().constraints()) set.add(*c);
  const auto mask = constraints::JointMask::ofIndices(problem_.robot().dof(), embedding_.indices);
  constraints::ProjectionWorkspace workspace(problem_.robot());
  Rng rng = rng_.split();
  for (int attempt = 0; attempt < kGoalAttempts && goals_.size() < kGoalCount && !stopped();
       ++attempt) {
    Eigen::VectorXd q = problem_.start();
    const auto sample = constraints::constrainedSample(problem_.robot(), set, mask,
                                                       problem_.projector(), {}, q, rng, workspace);
    if (!sample.sampled() || !checker_.valid(q, set)) continue;
    goals_.push_back(q);
    ++plan_.stats.goal_samples;
  }
  if (goals_.empty()) {
    plan_.message = "no collision-free configuration satisfying the target's and " + arc_.describe +
                    "'s constraints was found";
  }
  return !goals_.empty();
}

void Session::setUpOmpl() {
  const robot::RobotModel& robot = problem_.robot();
  const auto dimension = static_cast<unsigned>(embedding_.indices.size());
  auto ambient = std::make_shared<ob::RealVectorStateSpace>(dimension);
  ob::RealVectorBounds bounds(dimension);
  double min_step = std::numeric_limits<double>::infinity();
  for (unsigned c = 0; c < dimension; ++c) {
    const int i = embedding_.indices[c];
    bounds.setLow(c, samplingBound(robot.lowerLimits()[i], -std::numbers::pi));
    bounds.setHigh(c, samplingBound(robot.upperLimits()[i], std::numbers::pi));
    min_step = std::min(min_step, problem_.stepLimits()[i]);
  }
  ambient->setBounds(bounds);
  ambient->setStateSamplerAllocator([seeds = &sampler_seeds_](const ob::StateSpace* space) {
    return std::make_shared<SeededSampler>(space, drawSeed(*seeds));
  });
  auto constraint =
      std::make_shared<ArcConstraint>(problem_, arc_, embedding_, rng_.split(), plan_.stats);
  space_ = std::make_shared<ob::ProjectedStateSpace>(ambient, constraint);
  // A geodesic step moves at most lambda * delta in the ambient metric, so per joint too.
  space_->setDelta(kDeltaMargin * min_step / space_->getLambda());
  si_ = std::make_shared<ob::ConstrainedSpaceInformation>(space_);
  si_->setStateValidityChecker(
      std::make_shared<ArcValidityChecker>(si_.get(), checker_, embedding_, arc_.set));
  si_->setup();
}

ob::ProblemDefinitionPtr Session::problemDefinition() const {
  auto definition = std::make_shared<ob::ProblemDefinition>(si_);
  ob::ScopedState<> state(space_);
  embedding_.toAmbient(problem_.start(), *state->as<ob::ConstrainedStateSpace::StateType>());
  definition->addStartState(state);
  auto goal = std::make_shared<ob::GoalStates>(si_);
  for (const Eigen::VectorXd& q : goals_) {
    embedding_.toAmbient(q, *state->as<ob::ConstrainedStateSpace::StateType>());
    goal->addState(state);
  }
  definition->setGoal(goal);
  return definition;
}

bool Session::planRound(og::RRTConnect& planner, og::PathSimplifier& simplifier) {
  planner.clear();  // a fresh start: the sampler is allocated again, with a new seed
  planner.getProblemDefinition()->clearSolutionPaths();
  const ob::PlannerTerminationCondition ptc([this] {
    if (stopped()) return true;
    ++plan_.stats.iterations;
    return false;
  });
  const ob::PlannerStatus status = planner.solve(ptc);
  countTrees(planner);
  if (status != ob::PlannerStatus::EXACT_SOLUTION) return false;
  auto& path = *planner.getProblemDefinition()->getSolutionPath()->as<og::PathGeometric>();
  simplifier.reduceVertices(path, 0, 0, 1.0);
  simplifier.shortcutPath(path, 0, 0, 1.0);
  std::vector<Eigen::VectorXd> ticks;
  return densify(path, ticks) && acceptPath(std::move(ticks));
}

void Session::countTrees(const og::RRTConnect& planner) {
  ob::PlannerData data(si_);
  planner.getPlannerData(data);
  for (unsigned v = 0; v < data.numVertices(); ++v) {
    ++(data.getVertex(v).getTag() == 1 ? plan_.stats.forward_nodes : plan_.stats.backward_nodes);
  }
  plan_.stats.tree_nodes += data.numVertices();
}

Eigen::VectorXd Session::fullOf(const ob::State* state) const {
  Eigen::VectorXd q;
  embedding_.toFull(coordinates(state), q);
  return q;
}

bool Session::densify(const og::PathGeometric& path, std::vector<Eigen::VectorXd>& ticks) const {
  ticks.assign(1, fullOf(path.getState(0)));
  std::vector<ob::State*> geodesic;
  for (std::size_t i = 1; i < path.getStateCount(); ++i) {
    const bool reached =
        space_->discreteGeodesic(path.getState(i - 1), path.getState(i), true, &geodesic);
    for (ob::State* state : geodesic) {
      if (reached) appendDistinct(ticks, fullOf(state));
      space_->freeState(state);
    }
    if (!reached) return false;
    appendDistinct(ticks, fullOf(path.getState(i)));
  }
  return true;
}

bool Session::stepsWithinLimits(const std::vector<Eigen::VectorXd>& ticks) const {
  for (std::size_t t = 1; t < ticks.size(); ++t) {
    const Eigen::ArrayXd step = (ticks[t] - ticks[t - 1]).array().abs();
    if ((step > problem_.stepLimits().array()).any()) return false;
  }
  return true;
}

bool Session::holdUntilTarget(std::vector<Eigen::VectorXd>& ticks) const {
  const auto last = static_cast<Tick>(ticks.size()) - 1;
  for (const auto& interval : restrictions_.intervals(problem_.targetVariable())) {
    if (last > interval.hi) continue;
    const Eigen::VectorXd held = ticks.back();
    ticks.resize(static_cast<std::size_t>(std::max(last, interval.lo)) + 1, held);
    return true;
  }
  return false;  // the path is longer than the target may be late
}

std::vector<std::uint8_t> Session::flagsOf(const std::vector<Eigen::VectorXd>& ticks) const {
  const std::size_t arcs = problem_.arcCount();
  std::vector<std::uint8_t> flags(ticks.size() * arcs);
  FlagWorkspace workspace(problem_);
  for (std::size_t t = 0; t < ticks.size(); ++t) {
    evaluateArcFlags(problem_, ticks[t], t == 0 ? nullptr : &ticks[t - 1],
                     std::span(flags).subspan(t * arcs, arcs), workspace);
  }
  return flags;
}

bool Session::acceptPath(std::vector<Eigen::VectorXd> ticks) {
  if (!stepsWithinLimits(ticks)) return false;
  for (std::size_t t = 1; t < ticks.size(); ++t) {
    if (!checker_.valid(ticks[t], arc_.set)) return false;
  }
  if (!holdUntilTarget(ticks)) return false;
  ++plan_.stats.goal_tests;
  const PathCheck check = checkPath(problem_, flagsOf(ticks), termination_);
  if (!check.consistent()) return false;
  for (temporal::VarId v = 0; v < check.assignment.size(); ++v) {
    plan_.node_ticks[problem_.originalNode(v)] = check.assignment[v];
  }
  plan_.configurations = std::move(ticks);
  return true;
}

}  // namespace

OmplProjectedPlanner::OmplProjectedPlanner(const PlanningProblem& problem)
    : problem_(problem), unsupported_(whyUnsupported(problem, arc_)) {}

Plan OmplProjectedPlanner::solve(const Termination& termination) {
  const auto began = std::chrono::steady_clock::now();
  Plan plan;
  plan.tick_seconds = problem_.parameters().tick_seconds;
  if (!unsupported_.empty()) {
    plan.status = PlanStatus::kUnsupported;
    plan.message = unsupported_;
  } else {
    const QuietOmpl quiet;
    Session session(problem_, arc_, termination, plan);
    plan.status = session.run();
  }
  plan.stats.time_s =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  return plan;
}

}  // namespace stratagem::planning
