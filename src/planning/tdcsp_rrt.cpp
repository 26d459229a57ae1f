#include "stratagem/planning/tdcsp_rrt.h"

#include <algorithm>
#include <deque>
#include <optional>
#include <utility>

#include "stratagem/constraints/constrained_sample.h"
#include "stratagem/core/rng.h"
#include "stratagem/planning/path_check.h"
#include "stratagem/planning/search_tree.h"
#include "stratagem/robot/collision.h"
#include "stratagem/robot/kinematics.h"
#include "stratagem/temporal/consistency.h"

namespace stratagem::planning {
namespace {

using temporal::Restrictions;
using temporal::VarId;

/// Most wait ticks appended to reach a goal whose time has not yet come.
constexpr Tick kMaxGoalWait = 100000;
/// Draws of Constraints(q) per step before a step that can move nothing becomes a wait.
constexpr int kArcDraws = 4;
/// The probability that a goal configuration is drawn from the goal's regions with inverse
/// kinematics from a random forward node (else from a uniform configuration).
constexpr double kGoalNearTreeProbability = 0.5;
/// Attempts at a first goal configuration before each check of the termination condition.
constexpr int kGoalAttemptsPerIteration = 4;

/// One tree with its network and AC-3 scratch.
struct Side {
  Side(const PlanningProblem& problem, bool backward, const Eigen::VectorXd& weights)
      : backward(backward),
        network(backward ? problem.backwardNetwork() : problem.forwardNetwork()),
        tree(weights, problem.arcCount()),
        ac3(network),
        scratch(network.initialRestrictions()) {}
  bool backward;                        ///< on the inverted network, time counted back
  const temporal::Ac3Network& network;  ///< forward or inverted
  SearchTree tree;                      ///< its nodes
  temporal::Ac3Workspace ac3;           ///< propagation scratch
  Restrictions scratch;                 ///< a child's restrictions under construction
};

/// Which way a step of the side's tree runs in time: a backward tree's parents come later.
StepTime stepTime(const Side& side) { return side.backward ? StepTime::kFromQ : StepTime::kIntoQ; }

/// How one extension step ended.
enum class Step { kAdvanced, kReached, kWaited, kBlocked };

/// Whether restriction r lets the arc (from, to) of largest duration max_duration cover t.
bool canCover(const Restrictions& r, VarId from, VarId to, Tick max_duration, Tick t) {
  const auto to_intervals = r.intervals(to);
  if (to_intervals.empty() || to_intervals.back().hi < t) return false;
  for (const auto& interval : r.intervals(from)) {
    if (interval.lo <= t && t <= saturatingAdd(interval.hi, max_duration)) return true;
  }
  return false;
}

/// The TDCSP-RRT search of one solve.
class Search {
 public:
  Search(const PlanningProblem& problem, SearchVariant variant, const Termination& termination);
  Plan run();

 private:
  // Set-up.
  std::optional<Plan> checkTemporalNetwork();
  std::optional<Plan> addStartRoot();
  bool addGoalRoot();
  bool addRoot(Side& side, const Eigen::VectorXd& q);
  // Constraints(q) and the joint masks.
  void selectArcs(const Side& side, const Restrictions& r, Tick t);
  /// selectArcs, drawn again (a few times) while the set lets nothing move.
  void drawArcs(const Side& side, const Restrictions& r, Tick t);
  /// Whether arc m can cover tick t under the side's restrictions r (canCover on the side's
  /// variables).
  bool arcCanCover(const Side& side, const Restrictions& r, std::size_t m, Tick t) const;
  /// Whether every active arc can still cover tick t under r.
  bool activeArcsCover(const Side& side, const Restrictions& r, Tick t) const;
  void useArcs();
  const constraints::JointMask& maskOf(const std::vector<std::uint8_t>& pattern);
  // Sampling.
  void randomConfiguration(Side& side, Eigen::VectorXd& q);
  std::optional<std::pair<VarId, Tick>> nextTimePoint(const Side& side, std::size_t node);
  // Extension.
  Step step(Side& side, std::size_t from, const Eigen::VectorXd& target, std::size_t& added);
  /// q_new_ = q_from_ moved towards target by `fraction` of a full step (mask indices);
  /// returns whether a full step reaches the target.
  bool stepTowards(std::size_t from, const Side& side, const Eigen::VectorXd& target,
                   double fraction);
  /// Projects q_new_ onto the active set; whether it converged within the step limits.
  bool projectStep();
  /// Whether the step between q_from_ and q_new_ keeps the motion constraints of the active
  /// arcs.
  bool stepKeepsActiveMotion(const Side& side);
  bool addChild(Side& side, std::size_t parent, Tick tick, std::size_t& added);
  /// The path now reaches `tick`, so its far end cannot come earlier: cuts the end variable's
  /// restriction below it and propagates. Returns false when nothing is left.
  bool pathReaches(Side& side, Tick tick);
  Step extend(Side& side, std::size_t from, const Eigen::VectorXd& target, std::size_t& last);
  // Goal tests.
  bool satisfiesGoal(const Side& side, std::size_t node) const;
  std::optional<Plan> forwardGoalTest(std::size_t node);
  /// forwardGoalTest on every forward node from `first` on (those an extension added).
  std::optional<Plan> forwardGoalTests(std::size_t first);
  std::optional<Plan> joinedGoalTest(std::size_t forward_node, std::size_t backward_node);
  /// CONNECT of the forward tree to the newest goal root, then the goal tests.
  std::optional<Plan> connectToGoalRoot();
  std::optional<Plan> provePath(std::vector<Eigen::VectorXd> configurations,
                                const std::vector<std::uint8_t>& flags);
  // Loops.
  Plan runBidirectional();
  Plan runUnidirectional();
  Plan finish(Plan plan);
  Plan failure(PlanStatus status, std::string message);

  const PlanningProblem& problem_;
  SearchVariant variant_;
  const Termination& termination_;
  const robot::RobotModel& robot_;
  Rng rng_;
  PlanStats stats_;
  Side forward_;
  Side backward_;
  FlagWorkspace flag_workspace_;
  robot::CollisionData collision_data_;
  constraints::ProjectionWorkspace projection_workspace_;
  constraints::JointMask movable_mask_;
  std::vector<std::vector<std::size_t>> incident_;  ///< per forward variable, its arcs
  // Scratch of the current step.
  std::vector<std::size_t> permutation_;
  std::vector<std::size_t> active_;
  constraints::ConstraintSet active_set_;
  std::vector<std::uint8_t> active_pattern_;
  /// Masks by movable pattern (a deque: references stay valid as it grows).
  std::deque<std::pair<std::vector<std::uint8_t>, constraints::JointMask>> masks_;
  const constraints::JointMask* active_mask_ = nullptr;
  bool active_projectable_ = false;
  bool arcs_drawn_ = false;  ///< whether the current extension has drawn its arcs
  Eigen::VectorXd q_from_;
  Eigen::VectorXd q_new_;
  Eigen::VectorXd target_;
  Eigen::VectorXd junction_;            ///< where the other tree connects to
  Eigen::VectorXd constrained_sample_;  ///< a sample from the next time point's regions
  std::vector<std::uint8_t> flags_;
  std::vector<std::uint8_t> violations_;
  std::vector<Interval<Tick>> end_ticks_;
};

/// The mask of the indices i with pattern[i] != 0.
constraints::JointMask maskOfPattern(const std::vector<std::uint8_t>& pattern) {
  std::vector<int> indices;
  for (std::size_t i = 0; i < pattern.size(); ++i) {
    if (pattern[i]) indices.push_back(static_cast<int>(i));
  }
  return constraints::JointMask::ofIndices(static_cast<int>(pattern.size()), indices);
}

Eigen::VectorXd distanceWeights(const PlanningProblem& problem) {
  return problem.stepLimits().cwiseInverse();
}

Search::Search(const PlanningProblem& problem, SearchVariant variant,
               const Termination& termination)
    : problem_(problem),
      variant_(variant),
      termination_(termination),
      robot_(problem.robot()),
      rng_(problem.parameters().seed),
      forward_(problem, false, distanceWeights(problem)),
      backward_(problem, true, distanceWeights(problem)),
      flag_workspace_(problem),
      collision_data_(problem.collision()),
      projection_workspace_(problem.robot()),
      movable_mask_(maskOfPattern(problem.movable())),
      incident_(problem.mapping().network.variableCount()),
      flags_(problem.arcCount()),
      violations_(problem.arcCount()) {
  end_ticks_.reserve(forward_.network.capacity());
  for (std::size_t k = 0; k < problem.arcCount(); ++k) {
    const ArcModel& arc = problem.arc(k);
    incident_[arc.from].push_back(k);
    incident_[arc.to].push_back(k);
    permutation_.push_back(k);
  }
  q_from_.resize(robot_.dof());
  q_new_.resize(robot_.dof());
  target_.resize(robot_.dof());
  junction_.resize(robot_.dof());
  constrained_sample_.resize(robot_.dof());
}

const constraints::JointMask& Search::maskOf(const std::vector<std::uint8_t>& pattern) {
  for (const auto& [known, mask] : masks_) {
    if (known == pattern) return mask;
  }
  masks_.emplace_back(pattern, maskOfPattern(pattern));
  return masks_.back().second;
}

Plan Search::failure(PlanStatus status, std::string message) {
  Plan plan;
  plan.status = status;
  plan.message = std::move(message);
  return finish(std::move(plan));
}

Plan Search::finish(Plan plan) {
  plan.tick_seconds = problem_.parameters().tick_seconds;
  stats_.forward_nodes = forward_.tree.size();
  stats_.backward_nodes = backward_.tree.size();
  stats_.tree_nodes = stats_.forward_nodes + stats_.backward_nodes;
  stats_.time_s = termination_.elapsedSeconds();
  plan.stats = stats_;
  return plan;
}

std::optional<Plan> Search::checkTemporalNetwork() {
  const auto& mapping = problem_.mapping();
  const auto result = temporal::checkConsistency(mapping.network, termination_);
  if (result.verdict != temporal::Verdict::kInconsistent) return std::nullopt;
  std::string message = "the windows and durations admit no assignment:";
  for (const auto& id : result.conflict) message += "\n  " + mapping.source(id).describe();
  return failure(PlanStatus::kTemporallyInconsistent, message);
}

bool Search::addRoot(Side& side, const Eigen::VectorXd& q) {
  evaluateArcFlags(problem_, q, nullptr, flags_, flag_workspace_);
  ++stats_.collision_checks;
  if (robot::inCollision(problem_.collision(), collision_data_, flag_workspace_.data)) return false;
  side.scratch = side.network.initialRestrictions();
  if (!temporal::propagate(side.network, side.scratch, side.ac3)) return false;
  for (std::size_t k = 0; k < flags_.size(); ++k) {
    violations_[k] = static_cast<std::uint8_t>(toViolation(flags_[k]));
  }
  if (variant_.constraint_aware &&
      !temporal::propagate(side.network, side.scratch, 0, violations_, side.ac3)) {
    return false;
  }
  side.tree.add(SearchTree::kNoParent, 0, q, side.scratch, flags_);
  return true;
}

std::optional<Plan> Search::addStartRoot() {
  const Eigen::VectorXd& start = problem_.start();
  evaluateArcFlags(problem_, start, nullptr, flags_, flag_workspace_);
  const auto report =
      robot::checkCollisions(problem_.collision(), collision_data_, flag_workspace_.data);
  if (report.inCollision()) {
    const auto& pair = report.colliding.front();
    return failure(PlanStatus::kInvalidStart, "the start configuration is in collision: " +
                                                  pair.name_a + " <-> " + pair.name_b);
  }
  if (addRoot(forward_, start)) return std::nullopt;
  std::string message = "the start violates constraints that must hold at t = 0:";
  for (std::size_t k = 0; k < flags_.size(); ++k) {
    if ((flags_[k] & kArcStateViolated) && problem_.arc(k).from == temporal::kStartVar) {
      message += "\n  " + problem_.arc(k).describe;
    }
  }
  return failure(PlanStatus::kInvalidStart, message);
}

bool Search::addGoalRoot() {
  ++stats_.goal_samples;
  Eigen::VectorXd q = problem_.start();
  if (variant_.constraint_aware && !problem_.goalSet().empty() &&
      rng_.bernoulli(kGoalNearTreeProbability)) {
    // Inverse kinematics from a forward node: a goal configuration likely near it, one the
    // forward tree can reach soon (what a short last arc needs).
    q = forward_.tree.q(rng_.index(forward_.tree.size()));
  } else {
    constraints::uniformConfiguration(robot_, movable_mask_, q, rng_);
  }
  if (!problem_.goalSet().empty()) {
    ++stats_.projections;
    const auto sample =
        constraints::constrainedSample(robot_, problem_.goalSet(), movable_mask_,
                                       problem_.projector(), {}, q, rng_, projection_workspace_);
    if (!sample.sampled()) {
      ++stats_.projection_failures;
      return false;
    }
  }
  return addRoot(backward_, q);
}

void Search::selectArcs(const Side& side, const Restrictions& r, Tick t) {
  active_.clear();
  for (std::size_t i = permutation_.size(); i > 1; --i) {
    std::swap(permutation_[i - 1], permutation_[rng_.index(i)]);
  }
  for (std::size_t m : permutation_) {
    const bool unordered = std::none_of(active_.begin(), active_.end(),
                                        [&](std::size_t e) { return problem_.ordered(m, e); });
    if (unordered && arcCanCover(side, r, m, t)) active_.push_back(m);
  }
  useArcs();
}

void Search::useArcs() {
  active_set_.clear();
  active_projectable_ = false;
  if (active_.empty()) {
    active_mask_ = &movable_mask_;
    return;
  }
  // What may move: what every active arc lets move (a [0, 0] arc spans no step, so it lets
  // move what some arc of positive duration may).
  active_pattern_ = problem_.movable();
  for (std::size_t m : active_) {
    const ArcModel& arc = problem_.arc(m);
    if (arc.max_duration > 0) {
      for (std::size_t i = 0; i < active_pattern_.size(); ++i) active_pattern_[i] &= arc.movable[i];
    }
    for (const auto& c : arc.constraints) active_set_.add(c);
    active_projectable_ = active_projectable_ || arc.projectable;
  }
  active_mask_ = &maskOf(active_pattern_);
}

std::optional<std::pair<VarId, Tick>> Search::nextTimePoint(const Side& side, std::size_t node) {
  // A time point chosen uniformly among those that may still come, at its earliest tick.
  const Restrictions& r = side.tree.restrictions(node);
  const Tick now = side.tree.tick(node);
  std::optional<std::pair<VarId, Tick>> chosen;
  std::size_t seen = 0;
  for (VarId v = 1; v < r.variableCount(); ++v) {
    const auto intervals = r.intervals(v);
    if (intervals.empty() || intervals.back().hi <= now) continue;
    if (rng_.index(++seen) != 0) continue;
    const auto later = std::find_if(intervals.begin(), intervals.end(),
                                    [now](const Interval<Tick>& i) { return i.hi > now; });
    chosen = {{v, std::max(later->lo, now + 1)}};
  }
  return chosen;
}

void Search::randomConfiguration(Side& side, Eigen::VectorXd& q) {
  q = problem_.start();
  constraints::uniformConfiguration(robot_, movable_mask_, q, rng_);
  if (!variant_.constraint_aware ||
      !rng_.bernoulli(problem_.parameters().constrained_sample_probability)) {
    return;
  }
  const std::size_t near = side.tree.nearest(q);
  const auto point = nextTimePoint(side, near);
  if (!point) return;
  const VarId forward_var = side.backward ? problem_.backwardVariable(point->first) : point->first;
  active_ = incident_[forward_var];
  useArcs();
  if (active_set_.empty()) return;
  // The joints that move on the way to or from the time point (what is held still around it
  // is relative to other times, not a property of the point).
  active_pattern_.assign(static_cast<std::size_t>(robot_.dof()), 0);
  for (std::size_t m : active_) {
    const ArcModel& arc = problem_.arc(m);
    if (arc.max_duration == 0) continue;
    for (std::size_t i = 0; i < active_pattern_.size(); ++i) active_pattern_[i] |= arc.movable[i];
  }
  const constraints::JointMask& mask = maskOf(active_pattern_);
  Eigen::VectorXd& sample = constrained_sample_;
  sample = side.tree.q(near);
  constraints::uniformConfiguration(robot_, mask, sample, rng_);
  ++stats_.projections;
  const auto result = constraints::constrainedSample(
      robot_, active_set_, mask, problem_.projector(), {}, sample, rng_, projection_workspace_);
  if (result.sampled()) {
    q = sample;
  } else {
    ++stats_.projection_failures;
  }
}

bool Search::stepTowards(std::size_t from, const Side& side, const Eigen::VectorXd& target,
                         double fraction) {
  q_from_ = side.tree.q(from);
  q_new_ = q_from_;
  const Eigen::VectorXd& limits = problem_.stepLimits();
  double ratio = 0;
  for (int i : active_mask_->indices())
    ratio = std::max(ratio, std::abs(target[i] - q_from_[i]) / limits[i]);
  const double scale = fraction * (ratio <= 1 ? 1.0 : 1.0 / ratio);
  for (int i : active_mask_->indices()) q_new_[i] += scale * (target[i] - q_from_[i]);
  return ratio <= 1;
}

bool Search::addChild(Side& side, std::size_t parent, Tick tick, std::size_t& added) {
  evaluateArcFlags(problem_, q_new_, &q_from_, flags_, flag_workspace_, stepTime(side));
  ++stats_.collision_checks;
  if (robot::inCollision(problem_.collision(), collision_data_, flag_workspace_.data)) return false;
  // Inside the step too: one step moves the geometry by up to a few centimetres.
  if (stepInteriorCollides(problem_, q_from_, q_new_, collision_data_, flag_workspace_,
                           stats_.collision_checks)) {
    return false;
  }
  side.scratch = side.tree.restrictions(parent);
  if (variant_.constraint_aware) {
    for (std::size_t k = 0; k < flags_.size(); ++k) {
      violations_[k] = static_cast<std::uint8_t>(toViolation(flags_[k]));
    }
    if (!temporal::propagate(side.network, side.scratch, tick, violations_, side.ac3) ||
        !pathReaches(side, tick)) {
      ++stats_.temporal_prunes;
      return false;
    }
  }
  added = side.tree.add(static_cast<std::int64_t>(parent), tick, q_new_, side.scratch, flags_);
  return true;
}

bool Search::pathReaches(Side& side, Tick tick) {
  // In both networks the variable at the far end of the path (the target forward, the start
  // backward) has the target's index.
  const VarId end = problem_.targetVariable();
  const auto intervals = side.scratch.intervals(end);
  if (intervals.empty() || intervals.back().hi < tick) return false;
  if (intervals.front().lo >= tick) return true;
  end_ticks_.clear();
  for (const auto& interval : intervals) {
    if (interval.hi >= tick) end_ticks_.push_back({std::max(interval.lo, tick), interval.hi});
  }
  side.scratch.set(end, std::span<const Interval<Tick>>(end_ticks_));
  return temporal::propagate(side.network, side.scratch, side.ac3);
}

bool Search::arcCanCover(const Side& side, const Restrictions& r, std::size_t m, Tick t) const {
  const ArcModel& arc = problem_.arc(m);
  const VarId from = side.backward ? problem_.backwardVariable(arc.to) : arc.from;
  const VarId to = side.backward ? problem_.backwardVariable(arc.from) : arc.to;
  return canCover(r, from, to, arc.max_duration, t);
}

void Search::drawArcs(const Side& side, const Restrictions& r, Tick t) {
  // Fig. 6 draws one random maximal set of arcs; prefer one that lets something move (held
  // still groups of parallel arcs can leave nothing), waiting only when a few draws fail.
  for (int draw = 0; draw < kArcDraws; ++draw) {
    selectArcs(side, r, t);
    if (!active_mask_->indices().empty()) break;
  }
  arcs_drawn_ = true;
}

bool Search::activeArcsCover(const Side& side, const Restrictions& r, Tick t) const {
  return std::all_of(active_.begin(), active_.end(),
                     [&](std::size_t m) { return arcCanCover(side, r, m, t); });
}

Step Search::step(Side& side, std::size_t from, const Eigen::VectorXd& target, std::size_t& added) {
  const Tick tick = side.tree.tick(from) + 1;
  if (variant_.constraint_aware) {
    // Fig. 4 keeps one set of constraints for a whole extension: drawn at its first step, and
    // again only when one of its arcs can no longer cover the tick.
    if (!arcs_drawn_ || !activeArcsCover(side, side.tree.restrictions(from), tick)) {
      drawArcs(side, side.tree.restrictions(from), tick);
    }
  } else {
    active_.clear();
    useArcs();
  }
  const bool wait = active_mask_->indices().empty();
  bool within_step = false;
  bool projected = false;
  // A projection may add to the step more than the step limits allow, and a step may be too
  // fast for a velocity constraint: try shorter steps.
  for (double fraction = 1; !projected && fraction > 0.1; fraction /= 2) {
    within_step = stepTowards(from, side, target, fraction) && fraction == 1;
    projected = wait || !variant_.constraint_aware ||
                ((!active_projectable_ || projectStep()) && stepKeepsActiveMotion(side));
  }
  if (!projected) return Step::kBlocked;
  if (!wait && side.tree.distance(q_new_, target) >= side.tree.distance(q_from_, target) - 1e-12) {
    return Step::kBlocked;  // no progress: the constraints pull back as far as the step goes
  }
  if (!addChild(side, from, tick, added)) return Step::kBlocked;
  if (wait) return Step::kWaited;
  const bool reached = within_step && (q_new_ - target).cwiseAbs().maxCoeff() < 1e-12;
  return reached ? Step::kReached : Step::kAdvanced;
}

bool Search::stepKeepsActiveMotion(const Side& side) {
  bool kinematics_ready = false;
  for (std::size_t m : active_) {
    const ArcModel& arc = problem_.arc(m);
    if (!arc.measures_motion) continue;
    if (!kinematics_ready) {
      robot::forwardKinematics(robot_, flag_workspace_.data, q_new_);
      kinematics_ready = true;
    }
    if (!stepKeepsMotion(problem_, m, q_new_, q_from_, stepTime(side), flag_workspace_,
                         arc.max_duration == 0)) {
      return false;
    }
  }
  return true;
}

bool Search::projectStep() {
  ++stats_.projections;
  if (!problem_.projector()
           .project(robot_, active_set_, *active_mask_, q_new_, rng_, projection_workspace_)
           .converged()) {
    ++stats_.projection_failures;
    return false;
  }
  const auto moved = (q_new_ - q_from_).cwiseAbs();
  return !(moved.array() > problem_.stepLimits().array() * (1 + 1e-9)).any();
}

Step Search::extend(Side& side, std::size_t from, const Eigen::VectorXd& target,
                    std::size_t& last) {
  last = from;
  target_ = target;
  arcs_drawn_ = false;
  for (int i = 0; i < problem_.parameters().max_extend_steps; ++i) {
    std::size_t added = 0;
    const Step s = step(side, last, target_, added);
    if (s == Step::kBlocked) return last == from ? Step::kBlocked : Step::kAdvanced;
    last = added;
    if (s != Step::kAdvanced) return s;
  }
  return Step::kAdvanced;
}

bool Search::satisfiesGoal(const Side& side, std::size_t node) const {
  const auto flags = side.tree.flags(node);
  const auto& goal_arcs = problem_.goalArcs();
  return std::none_of(goal_arcs.begin(), goal_arcs.end(),
                      [&](std::size_t k) { return flags[k] & kArcStateViolated; });
}

std::optional<Plan> Search::provePath(std::vector<Eigen::VectorXd> configurations,
                                      const std::vector<std::uint8_t>& flags) {
  ++stats_.goal_tests;
  const PathCheck check = checkPath(problem_, flags, termination_);
  if (!check.consistent()) return std::nullopt;
  Plan plan;
  plan.status = PlanStatus::kSolved;
  plan.configurations = std::move(configurations);
  for (VarId v = 0; v < check.assignment.size(); ++v) {
    plan.node_ticks.emplace(problem_.originalNode(v), check.assignment[v]);
  }
  return finish(std::move(plan));
}

std::optional<Plan> Search::forwardGoalTest(std::size_t node) {
  if (!satisfiesGoal(forward_, node)) return std::nullopt;
  const auto target_ticks = forward_.tree.restrictions(node).intervals(problem_.targetVariable());
  if (target_ticks.empty()) return std::nullopt;
  // The goal's time may not have come: wait there (each wait tick propagated like a step).
  const Tick tick = forward_.tree.tick(node);
  const Tick wait = std::max<Tick>(0, target_ticks.front().lo - tick);
  if (wait > kMaxGoalWait || target_ticks.back().hi < tick) return std::nullopt;
  std::size_t last = node;
  for (Tick w = 0; w < wait; ++w) {
    q_new_ = forward_.tree.q(last);
    q_from_ = q_new_;
    if (!addChild(forward_, last, forward_.tree.tick(last) + 1, last)) return std::nullopt;
  }
  if (!forward_.tree.restrictions(last).contains(problem_.targetVariable(),
                                                 forward_.tree.tick(last))) {
    return std::nullopt;
  }
  std::vector<Eigen::VectorXd> configurations;
  std::vector<std::uint8_t> flags;
  for (std::size_t n : forward_.tree.pathTo(last)) {
    configurations.emplace_back(forward_.tree.q(n));
    const auto f = forward_.tree.flags(n);
    flags.insert(flags.end(), f.begin(), f.end());
  }
  return provePath(std::move(configurations), flags);
}

std::optional<Plan> Search::joinedGoalTest(std::size_t forward_node, std::size_t backward_node) {
  std::vector<Eigen::VectorXd> configurations;
  std::vector<std::uint8_t> flags;
  for (std::size_t n : forward_.tree.pathTo(forward_node)) {
    configurations.emplace_back(forward_.tree.q(n));
    const auto f = forward_.tree.flags(n);
    flags.insert(flags.end(), f.begin(), f.end());
  }
  // After the junction the flags are evaluated again in forward time: a backward node's own
  // flags judged the step to its parent, which comes after it here.
  auto append = [&](const Eigen::Ref<const Eigen::VectorXd>& q) {
    const std::size_t row = flags.size();
    flags.resize(row + problem_.arcCount());
    configurations.emplace_back(q);
    evaluateArcFlags(problem_, configurations.back(), &configurations[configurations.size() - 2],
                     {flags.data() + row, problem_.arcCount()}, flag_workspace_);
  };
  // Wait at the junction as long as both trees' restrictions demand.
  const Tick joined = forward_.tree.tick(forward_node) + backward_.tree.tick(backward_node);
  const auto& rf = forward_.tree.restrictions(forward_node);
  const auto& rb = backward_.tree.restrictions(backward_node);
  const auto target_ticks = rf.intervals(problem_.targetVariable());
  const auto start_ticks = rb.intervals(problem_.backwardVariable(temporal::kStartVar));
  if (target_ticks.empty() || start_ticks.empty()) return std::nullopt;
  const Tick wait =
      std::max<Tick>({0, target_ticks.front().lo - joined, start_ticks.front().lo - joined});
  if (wait > kMaxGoalWait) return std::nullopt;
  for (Tick w = 0; w < wait; ++w) append(forward_.tree.q(forward_node));
  for (auto n = backward_.tree.parent(backward_node); n != SearchTree::kNoParent;
       n = backward_.tree.parent(static_cast<std::size_t>(n))) {
    append(backward_.tree.q(static_cast<std::size_t>(n)));
  }
  return provePath(std::move(configurations), flags);
}

std::optional<Plan> Search::forwardGoalTests(std::size_t first) {
  // The nodes where the goal's constraints begin to hold, and the extension's last node:
  // waiting for the goal's time from every node of a run inside the goal would only repeat.
  const std::size_t end = forward_.tree.size();
  for (std::size_t n = first; n < end; ++n) {
    const auto parent = forward_.tree.parent(n);
    const bool entered = parent == SearchTree::kNoParent ||
                         !satisfiesGoal(forward_, static_cast<std::size_t>(parent));
    if ((entered || n + 1 == end) && satisfiesGoal(forward_, n)) {
      if (auto plan = forwardGoalTest(n)) return plan;
    }
  }
  return std::nullopt;
}

std::optional<Plan> Search::connectToGoalRoot() {
  const std::size_t root = backward_.tree.size() - 1;
  junction_ = backward_.tree.q(root);
  const std::size_t forward_before = forward_.tree.size();
  std::size_t last = 0;
  if (extend(forward_, forward_.tree.nearest(junction_), junction_, last) == Step::kReached) {
    if (auto plan = joinedGoalTest(last, root)) return plan;
  }
  return forwardGoalTests(forward_before);
}

Plan Search::runBidirectional() {
  Side* a = &forward_;
  Side* b = &backward_;
  Eigen::VectorXd sample(robot_.dof());
  while (!termination_.shouldStop(stats_.iterations)) {
    ++stats_.iterations;
    const int attempts = backward_.tree.size() == 0 ? kGoalAttemptsPerIteration : 1;
    for (int i = 0; i < attempts; ++i) {
      const bool sample = backward_.tree.size() == 0 ||
                          rng_.bernoulli(problem_.parameters().goal_sample_probability);
      // A new goal configuration is tried at once (TDCSP-RRT): it may lie near the forward tree.
      if (sample && addGoalRoot() && variant_.constraint_aware) {
        if (auto plan = connectToGoalRoot()) return std::move(*plan);
      }
    }
    if (backward_.tree.size() == 0) continue;
    randomConfiguration(*a, sample);
    const std::size_t forward_before = forward_.tree.size();
    std::size_t a_last = 0;
    if (extend(*a, a->tree.nearest(sample), sample, a_last) != Step::kBlocked) {
      junction_ = a->tree.q(a_last);
      std::size_t b_last = 0;
      if (extend(*b, b->tree.nearest(junction_), junction_, b_last) == Step::kReached) {
        auto plan =
            a == &forward_ ? joinedGoalTest(a_last, b_last) : joinedGoalTest(b_last, a_last);
        if (plan) return std::move(*plan);
      }
    }
    // The forward tree may also reach the goal on its own (a backward tree from goal samples
    // cannot know what groups held still before the end keep).
    if (auto plan = forwardGoalTests(forward_before)) return std::move(*plan);
    std::swap(a, b);
  }
  if (backward_.tree.size() == 0) {
    return failure(
        PlanStatus::kInvalidGoal,
        "no collision-free configuration satisfying the target's constraints was found (" +
            std::to_string(stats_.goal_samples) + " attempts)");
  }
  return failure(PlanStatus::kTimeout, "no plan within the termination condition");
}

Plan Search::runUnidirectional() {
  Eigen::VectorXd sample(robot_.dof());
  if (auto plan = forwardGoalTest(0)) return std::move(*plan);
  while (!termination_.shouldStop(stats_.iterations)) {
    ++stats_.iterations;
    randomConfiguration(forward_, sample);
    const std::size_t first_new = forward_.tree.size();
    std::size_t last = 0;
    extend(forward_, forward_.tree.nearest(sample), sample, last);
    if (auto plan = forwardGoalTests(first_new)) return std::move(*plan);
  }
  return failure(PlanStatus::kTimeout, "no plan within the termination condition");
}

Plan Search::run() {
  if (auto inconsistent = checkTemporalNetwork()) return std::move(*inconsistent);
  if (auto invalid = addStartRoot()) return std::move(*invalid);
  // Without constraints at the end a backward tree would grow from arbitrary configurations:
  // it cannot meet what held-still groups keep from earlier nodes, so one tree searches.
  const bool informed_goal = !problem_.goalSet().empty() || !variant_.constraint_aware;
  return variant_.bidirectional && informed_goal ? runBidirectional() : runUnidirectional();
}

}  // namespace

std::string_view plannerName(SearchVariant variant) {
  if (variant.constraint_aware) return variant.bidirectional ? "tdcsp-birrt" : "tdcsp-rrt";
  return variant.bidirectional ? "birrt" : "rrt";
}

TdcspRrt::TdcspRrt(const PlanningProblem& problem, SearchVariant variant)
    : problem_(problem), variant_(variant) {}

Plan TdcspRrt::solve(const Termination& termination) {
  Search search(problem_, variant_, termination);
  return search.run();
}

}  // namespace stratagem::planning
