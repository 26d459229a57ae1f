#include "stratagem/execution/executor.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <set>
#include <utility>

#include "stratagem/core/error.h"
#include "stratagem/core/termination.h"
#include "stratagem/planning/planning_problem.h"
#include "stratagem/planning/time_parameterization.h"
#include "stratagem/robot/kinematics.h"

namespace stratagem::execution {
namespace {

using strategy::StrategyGraph;

/// An approach counts as from above when its direction's z is below minus this.
constexpr double kDownwards = 0.9;

/// Simulated seconds allowed beyond the plan's end, on top of as much again (replans, waits).
constexpr double kOvertimeS = 10;

/// The objects that may move: held at the start, or grasped or released by a node.
std::vector<std::string> movingObjects(const robot::Scene& scene, const StrategyGraph& graph) {
  std::set<std::string> names;
  for (const robot::SceneObject& o : scene.objects)
    if (o.held_by) names.insert(o.name);
  for (const strategy::Node& n : graph.nodes) {
    for (const auto& a : n.attach) names.insert(a.object);
    for (const auto& d : n.detach) names.insert(d.object);
  }
  return {names.begin(), names.end()};
}

/// InputError unless the world has the plan scene's objects, no more and no fewer.
void requireSameObjects(const robot::Scene& plan_scene, const robot::Scene& world) {
  for (const robot::SceneObject& o : world.objects) {
    if (!plan_scene.findObject(o.name)) {
      throw InputError(o.where, "the world names an object the plan's scene lacks", "objects",
                       o.name);
    }
  }
  for (const robot::SceneObject& o : plan_scene.objects) {
    if (!world.findObject(o.name)) {
      throw InputError({world.file}, "the world lacks an object of the plan's scene", "objects",
                       o.name);
    }
  }
}

/// InputError for a condition on a sensor the robot lacks.
void requireConditionSensors(const robot::RobotModel& robot, const StrategyGraph& graph) {
  for (const strategy::ConditionalArc& arc : graph.conditional_arcs) {
    for (const strategy::DomainConstraint& c : arc.condition) {
      const bool sensed =
          c.quantity == strategy::Quantity::kForce || c.quantity == strategy::Quantity::kTorque;
      if (sensed && robot.findSensor(c.object) == nullptr) {
        throw InputError(c.where, "the condition names a sensor the robot lacks", "object",
                         c.object);
      }
    }
  }
}

/// The path's configuration at time tau (clamped to its ends), linear between points.
Eigen::VectorXd pathAt(const planning::TimedPath& path, double tau) {
  const auto& t = path.times;
  if (tau <= t.front()) return path.configurations.front();
  if (tau >= t.back()) return path.configurations.back();
  const std::size_t k =
      static_cast<std::size_t>(std::upper_bound(t.begin(), t.end(), tau) - t.begin());
  const double s = (tau - t[k - 1]) / (t[k] - t[k - 1]);
  return (1 - s) * path.configurations[k - 1] + s * path.configurations[k];
}

/// The rest of `graph` from node `from`: the nodes reachable from it (it first, as the start),
/// the arcs among them, its conditional arcs among them; windows shifted by -elapsed (and
/// clipped at 0); `from` loses its window (it is now).
StrategyGraph restFrom(const StrategyGraph& graph, const std::string& from, double elapsed) {
  std::set<std::string> reach{from};
  for (bool grew = true; grew;) {
    grew = false;
    for (const strategy::Arc& a : graph.arcs) {
      if (reach.count(a.from) && !reach.count(a.to)) grew = reach.insert(a.to).second || grew;
    }
  }
  StrategyGraph rest;
  rest.name = graph.name;
  rest.source = graph.source;
  for (const strategy::Node& n : graph.nodes) {
    if (!reach.count(n.id)) continue;
    strategy::Node node = n;
    if (n.id == from) {
      node.window.reset();
      node.attach.clear();  // done already
      node.detach.clear();
    } else if (node.window) {
      node.window = node.window->shift(-elapsed).intersect(
          TimeUnion(0.0, std::numeric_limits<double>::infinity()));
    }
    if (n.id == from) {
      rest.nodes.insert(rest.nodes.begin(), node);
    } else {
      rest.nodes.push_back(node);
    }
  }
  for (const strategy::Arc& a : graph.arcs)
    if (reach.count(a.from) && reach.count(a.to)) rest.arcs.push_back(a);
  for (const strategy::ConditionalArc& a : graph.conditional_arcs)
    if (reach.count(a.from) && reach.count(a.to)) rest.conditional_arcs.push_back(a);
  return rest;
}

/// An event of `kind` at `node` (about `object`); the time is set when it is recorded.
ExecutionEvent eventOf(std::string kind, std::string node, std::string object = "") {
  ExecutionEvent e;
  e.kind = std::move(kind);
  e.node = std::move(node);
  e.object = std::move(object);
  return e;
}

/// One arc's or node's constraints as the monitor keeps them.
struct Watched {
  std::string where;     ///< "arc A -> B" or "node N"
  std::string from, to;  ///< the arc's nodes (a node: both its id)
  std::vector<strategy::DomainConstraint> constraints;
  std::vector<std::size_t> entries;  ///< their indices in Execution::monitor
};

/// The run: the simulated world, the stretch being tracked, the graph walked.
class Run {
 public:
  Run(const robot::RobotModel& robot, const robot::Scene& plan_scene, const robot::Scene& world,
      const StrategyGraph& graph, const planning::TimedPath& plan, const ExecutionOptions& options)
      : robot_(robot),
        graph_(graph),
        options_(options),
        world_(world),
        known_(plan_scene),
        sim_(robot, world, movingObjects(plan_scene, graph), plan.configurations.front(),
             options.sim),
        moving_(movingObjects(plan_scene, graph)),
        data_(robot),
        workspace_(robot),
        reference_(robot.dof()) {
    execution_.joint_names = robot.jointNames();
    startStretch(plan, graph.nodes.front().id);
    watch();
  }

  Execution run() {
    const auto began = std::chrono::steady_clock::now();
    if (options_.preplan && options_.conditional_arcs) preplanContinuations();
    reachNode(graph_.nodes.front().id);
    q_ref_ = stretch_.configurations.front();
    node_ref_ = q_ref_;
    readSensors();
    record();
    const double control = 1 / options_.sim.control_rate_hz;
    const double limit = 2 * stretch_.times.back() + kOvertimeS;
    const double sample_period = 1 / options_.sample_rate_hz;
    double next_sample = sample_period, next_monitor = 0, next_progress = 1;
    while (!finished_) {
      if (options_.cancel && options_.cancel->load()) {
        fail("cancelled");
        break;
      }
      if (sim_.time() > limit) {
        fail(fmt::format("not at the end after {:.1f} s", limit));
        break;
      }
      step(control);
      readSensors();
      if (!forcesWithinLimit()) break;
      const double t = sim_.time();
      if (t >= next_monitor) monitor(), next_monitor += 1 / options_.monitor_rate_hz;
      if (t >= next_sample - 1e-9) record(), next_sample += sample_period;
      if (options_.progress && t >= next_progress) options_.progress(t, limit), ++next_progress;
      if (!advance(t - stretch_start_)) break;
    }
    if (finished_) settle();
    execution_.wall_s =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    return std::move(execution_);
  }

 private:
  /// One control period. With feed-forward the servo and feed-forward take the reference of
  /// now (the forces of a step act from now; the step's end state is then where the reference
  /// is at its end); without, the target is the path at the period's end, as before. q_ref_ is
  /// the reference at the period's end, what the state reached is compared with.
  void step(double control) {
    const double now = sim_.time() - stretch_start_;
    reference(options_.feed_forward ? now : now + control, reference_);
    sim_.track(reference_);
    if (options_.feed_forward) {
      reference(now + control, reference_);
    }
    q_ref_ = reference_.q;
  }

  /// Tracks `path` from now on; its nodes after `from` are pending.
  void startStretch(const planning::TimedPath& path, const std::string& from) {
    stretch_ = path;
    if (options_.feed_forward) smooth_ = ReferenceTrajectory(path);
    stretch_start_ = sim_.time();
    pending_.clear();
    for (const auto& [id, time] : path.node_times)
      if (id != from) pending_.push_back({time, id});
    std::sort(pending_.begin(), pending_.end());
  }

  /// The target at stretch time tau: the path, or beyond the planned end of a guarded arc
  /// whose guard has not held yet, on along the arc's direction (a guarded move goes on until
  /// its condition holds), for at most guard_extension of the arc's joint travel.
  /// Written into `out` with its velocity and acceleration: the smooth reference with
  /// feed-forward, else the piecewise-linear path at rest (no allocation on the path).
  void reference(double tau, ReferenceState& out) const {
    if (pending_.empty() || tau <= pending_.front().first ||
        !guardedNode(pending_.front().second)) {
      if (options_.feed_forward) return smooth_.evaluate(tau, out);
      out.q = pathAt(stretch_, tau);
      out.qd.setZero();
      out.qdd.setZero();
      return;
    }
    const double end = pending_.front().first;
    const double begin = arcBegin();
    const Eigen::VectorXd to = pathAt(stretch_, end);
    const Eigen::VectorXd travel = to - pathAt(stretch_, begin);
    out.qd.setZero();
    out.qdd.setZero();
    if (!(end > begin) || travel.norm() == 0) {
      out.q = to;
      return;
    }
    const double ramp = (tau - end) / options_.guard_extension_s;
    out.q = to + options_.guard_extension * std::min(1.0, ramp) * travel;
    if (options_.feed_forward && ramp < 1) {
      out.qd = (options_.guard_extension / options_.guard_extension_s) * travel;
    }
  }

  /// The stretch time the arc into the next pending node began: the last node reached.
  double arcBegin() const {
    const auto reached = stretch_.node_times.find(current_);
    return reached == stretch_.node_times.end() ? 0.0 : reached->second;
  }

  /// Whether a guarded arc's move beyond its planned end is spent (then its node is reached).
  bool extensionSpent(double tau, double end) const {
    const double dwell = 0.2;  // seconds at the extension's end for the force to build
    return tau >= end + options_.guard_extension_s + dwell;
  }

  /// Handles what happens at elapsed stretch time tau; false when the run must stop.
  bool advance(double tau) {
    if (pending_.empty()) return true;
    const auto [time, id] = pending_.front();
    const bool guarded = guardedNode(id);
    const bool guard = guarded && guardHolds(id);
    const bool due = guarded ? guard || extensionSpent(tau, time) : tau >= time;
    if (!due) return tau < time ? trackingHolds() : true;
    if (guard) event(eventOf("guard", id));
    const double begin = arcBegin();
    rememberHeldStill(current_, id);
    pending_.erase(pending_.begin());
    reachNode(id);
    if (!guarded) return true;
    // off the plan after a guard (early) or a guarded move (beyond it): plan the rest again
    const bool off_plan = guard || tau > time;
    if (off_plan) localizeByContact(id, begin, time);
    return takeConditionalArc(id, off_plan);
  }

  /// What the contact told: a guarded arc that ended at another place than planned met its
  /// object elsewhere. Every object whose frame a position constraint of a TCP at the node is
  /// written in is corrected, in the planner's knowledge, by how far the TCP ended from its
  /// planned place along the arc's approach direction: a box or cylinder approached from above
  /// (standing on its support) is that much taller or shorter, another object moves.
  void localizeByContact(const std::string& node_id, double arc_begin, double planned_time) {
    const strategy::Node& node = graph_.nodes[*graph_.nodeIndex(node_id)];
    const Eigen::VectorXd planned = pathAt(stretch_, planned_time);
    const Eigen::VectorXd before = pathAt(stretch_, arc_begin);
    const Eigen::VectorXd now = sim_.configuration();
    for (const strategy::DomainConstraint& c : node.constraints) {
      const robot::Manipulator* tcp = robot_.findManipulator(c.object);
      const std::string frame = c.region.frame.substr(0, c.region.frame.find('.'));
      robot::SceneObject* object = nullptr;
      for (auto& o : known_.objects)
        if (o.name == frame && !o.held_by) object = &o;
      if (c.quantity != strategy::Quantity::kPosition || tcp == nullptr || object == nullptr) {
        continue;
      }
      const auto at = [&](const Eigen::VectorXd& q) -> Eigen::Vector3d {
        robot::forwardKinematics(robot_, data_, q);
        const Eigen::Isometry3d pose = robot::tcpPose(robot_, data_, *tcp);
        return pose.translation();
      };
      const Eigen::Vector3d target = at(planned);
      const Eigen::Vector3d approach = (target - at(before)).normalized();
      if (!approach.allFinite()) continue;
      const double along = approach.dot(at(now) - target);
      const bool standing = object->shape.kind == robot::CollisionShape::Kind::kBox ||
                            object->shape.kind == robot::CollisionShape::Kind::kCylinder;
      if (standing && approach.z() < -kDownwards) {
        robot::changeHeight(*object, along * approach.z());  // met higher: taller
      } else {
        object->pose.translation() += approach * along;
      }
    }
  }

  bool trackingHolds() {
    const double off = (sim_.configuration() - q_ref_).cwiseAbs().maxCoeff();
    if (off <= options_.tracking_tolerance || !options_.replan) return true;
    return replanFrom(current_, fmt::format("tracking lost by {:.3f}", off));
  }

  /// The direction each hand joint closed in over the arc into the node reached now (+1, -1;
  /// 0 for the joints that moved less than 1 mrad and those of no hand): what squeezes a grasp
  /// made there with the fingers grip.
  Eigen::VectorXd closing() const {
    Eigen::VectorXd direction = Eigen::VectorXd::Zero(robot_.dof());
    if (node_ref_.size() != q_ref_.size()) return direction;
    for (const robot::Hand& hand : robot_.hands()) {
      for (const int i : hand.q_indices) {
        const double moved = q_ref_[i] - node_ref_[i];
        if (std::abs(moved) > 1e-3) direction[i] = moved > 0 ? 1 : -1;
      }
    }
    return direction;
  }

  void reachNode(const std::string& id) {
    const strategy::Node& node = graph_.nodes[*graph_.nodeIndex(id)];
    const double t = sim_.time();
    current_ = id;
    execution_.node_times[id] = t;
    execution_.outcome.reached = id;
    event(eventOf("node", id));
    const Eigen::VectorXd q = sim_.configuration();
    for (const auto& d : node.detach) {
      sim_.detach(d.object);
      event(eventOf("detach", id, d.object));
    }
    for (const auto& a : node.attach) {
      // a grasp holds only what the hand touches
      if (!sim_.touched(a.object)) {
        ExecutionEvent missed = eventOf("attach", id, a.object);
        missed.message = "not held: the hand does not touch it";
        event(std::move(missed));
        continue;
      }
      sim_.attach(a.object, a.to, closing());
      event(eventOf("attach", id, a.object));
    }
    node_ref_ = q_ref_;
    known_ = planning::afterGrasps(robot_, known_, node, q);
    monitorNode(id);
    if (id == graph_.nodes.back().id) finished_ = true;
  }

  /// Whether the arc into node `id` is guarded: the node has conditional arcs, and they are
  /// taken (not in a blind run).
  bool guardedNode(const std::string& id) const {
    return options_.conditional_arcs && hasConditionalArcs(id);
  }

  bool hasConditionalArcs(const std::string& id) const {
    return std::any_of(graph_.conditional_arcs.begin(), graph_.conditional_arcs.end(),
                       [&](const auto& a) { return a.from == id; });
  }

  /// The conditional arcs from `id`, highest priority first.
  std::vector<const strategy::ConditionalArc*> conditionalArcs(const std::string& id) const {
    std::vector<const strategy::ConditionalArc*> arcs;
    for (const auto& a : graph_.conditional_arcs)
      if (a.from == id) arcs.push_back(&a);
    std::stable_sort(arcs.begin(), arcs.end(),
                     [](const auto* a, const auto* b) { return a->priority > b->priority; });
    return arcs;
  }

  bool guardHolds(const std::string& id) { return holds(conditionalArcs(id).front()->condition); }

  /// Takes the valid conditional arc of highest priority from `id`; replans after a jump, or
  /// when `off_plan`. False when none is valid or the replanning fails.
  bool takeConditionalArc(const std::string& id, bool off_plan) {
    for (const strategy::ConditionalArc* arc : conditionalArcs(id)) {
      const strategy::Node& target = graph_.nodes[*graph_.nodeIndex(arc->to)];
      if (!holds(arc->condition) || !holds(target.constraints)) continue;
      ExecutionEvent taken = eventOf("conditional_arc", id);
      taken.from = id;
      taken.to = arc->to;
      taken.priority = arc->priority;
      event(std::move(taken));
      const bool planned_next = !pending_.empty() && pending_.front().second == arc->to;
      if (planned_next && !off_plan) {
        // the plan goes on there: skip its time to the target's
        stretch_start_ = sim_.time() - pending_.front().first;
        pending_.erase(pending_.begin());
        reachNode(arc->to);
        return true;
      }
      reachNode(arc->to);
      if (finished_) return true;
      if (options_.preplan && usePreplanned(id, arc->to)) return true;
      return replanFrom(arc->to,
                        off_plan ? "off the plan after the guarded arc" : "after the jump");
    }
    return fail(
        fmt::format("no conditional arc from {} is valid at t = {:.3f} s", id, sim_.time()));
  }

  /// Plans the rest of the strategy from `node` and the simulated configuration.
  bool replanFrom(const std::string& node, const std::string& why) {
    if (!options_.replan)
      return fail("the plan no longer fits (" + why + ") and replanning is off");
    if (++replans_ > options_.max_replans) {
      return fail(fmt::format("more than {} replannings", options_.max_replans));
    }
    const auto began = std::chrono::steady_clock::now();
    const StrategyGraph rest = restFrom(graph_, node, sim_.time());
    planning::StrategyPlanOptions plan;
    plan.planner = options_.planner;
    plan.parameters = options_.parameters;
    plan.parameters.seed = options_.parameters.seed + static_cast<std::uint64_t>(replans_);
    const planning::Plan solved = planning::planStrategy(
        robot_, known_, rest, replanningStart(), plan,
        Termination::timeBudget(options_.replan_budget_s).withCancelFlag(options_.cancel));
    const double seconds =
        std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
    ExecutionEvent replanned = eventOf("replan", node);
    replanned.planning_s = seconds;
    replanned.message = why;
    event(std::move(replanned));
    if (!solved.solved()) {
      return fail(fmt::format("replanning from {} failed: {}", node, solved.message));
    }
    startStretch(timed(rest, solved, known_, replanningStart()), node);
    return true;
  }

  /// A conditional arc's continuation planned ahead, and the nominal state it starts from.
  struct Preplanned {
    Eigen::VectorXd start;
    planning::TimedPath path;
  };

  /// Plans every conditional arc's continuation from the nominal state at its source node
  /// (ExecutionOptions::preplan). An arc whose continuation cannot be planned has none.
  void preplanContinuations() {
    for (const strategy::ConditionalArc& arc : graph_.conditional_arcs) {
      const auto at = stretch_.node_times.find(arc.from);
      if (at == stretch_.node_times.end() || preplanned_.count({arc.from, arc.to})) continue;
      const auto began = std::chrono::steady_clock::now();
      const robot::Scene scene = nominalKnowledge(at->second);
      const Eigen::VectorXd start = pathAt(stretch_, at->second);
      const StrategyGraph rest = restFrom(graph_, arc.to, at->second);
      planning::StrategyPlanOptions plan;
      plan.planner = options_.planner;
      plan.parameters = options_.parameters;
      plan.parameters.seed = options_.parameters.seed + 1000 + preplanned_.size();
      const planning::Plan solved = planning::planStrategy(
          robot_, scene, rest, start, plan,
          Termination::timeBudget(options_.replan_budget_s).withCancelFlag(options_.cancel));
      ExecutionEvent planned = eventOf("replan", arc.to);
      planned.planning_s =
          std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
      planned.message = "preplanned ahead from the nominal state at " + arc.from +
                        (solved.solved() ? "" : " (failed: " + solved.message + ")");
      event(std::move(planned));
      if (solved.solved()) {
        preplanned_[{arc.from, arc.to}] = {start, timed(rest, solved, scene, start)};
      }
    }
  }

  /// The plan's scene with the grasps and releases of the nodes the plan reaches before
  /// `time` (at their planned configurations).
  robot::Scene nominalKnowledge(double time) const {
    std::vector<std::pair<double, const strategy::Node*>> before;
    for (const strategy::Node& n : graph_.nodes) {
      const auto at = stretch_.node_times.find(n.id);
      if (at != stretch_.node_times.end() && at->second < time) before.push_back({at->second, &n});
    }
    std::stable_sort(before.begin(), before.end(),
                     [](const auto& a, const auto& b) { return a.first < b.first; });
    robot::Scene scene = known_;
    for (const auto& [t, node] : before)
      scene = planning::afterGrasps(robot_, scene, *node, pathAt(stretch_, t));
    return scene;
  }

  /// Tracks the continuation preplanned for the arc `from` -> `to` when the simulated state is
  /// within the tolerance of its nominal start; false (nothing done) otherwise.
  bool usePreplanned(const std::string& from, const std::string& to) {
    const auto found = preplanned_.find({from, to});
    if (found == preplanned_.end()) return false;
    const double off = (sim_.configuration() - found->second.start).cwiseAbs().maxCoeff();
    if (off > options_.preplan_tolerance) return false;
    ExecutionEvent used = eventOf("replan", to);
    used.message = fmt::format("preplanned continuation (the state {:.4f} from the nominal)", off);
    event(std::move(used));
    startStretch(found->second.path, to);
    return true;
  }

  /// The replanned path timed as `plan` times a plan (within the velocity limits and
  /// options_.replan_acceleration, the node times consistent): the planner's tick timing
  /// starts and stops at full speed, which no feed-forward should follow. The tick timing
  /// when the timing cannot keep the limits.
  planning::TimedPath timed(const StrategyGraph& rest, const planning::Plan& solved,
                            const robot::Scene& scene, const Eigen::VectorXd& start) const {
    const planning::PlanningProblem problem(robot_, scene, rest, start, options_.parameters);
    planning::TimeOptions timing;
    timing.acceleration_limits = {options_.replan_acceleration};
    return planning::parameterizeTime(problem, solved, timing).path;
  }

  /// The configuration indices the arc from `from` to `to` holds still (outside its `moving`
  /// groups; none when it has no `moving`).
  void rememberHeldStill(const std::string& from, const std::string& to) {
    held_still_.clear();
    for (const strategy::Arc& arc : graph_.arcs) {
      if (arc.from != from || arc.to != to || !arc.moving) continue;
      std::vector<bool> moved(static_cast<std::size_t>(robot_.dof()), false);
      for (const std::string& group : *arc.moving)
        if (const auto* indices = robot_.findGroup(group))
          for (const int i : *indices) moved[static_cast<std::size_t>(i)] = true;
      for (int i = 0; i < robot_.dof(); ++i)
        if (!moved[static_cast<std::size_t>(i)]) held_still_.push_back(i);
    }
  }

  /// Where a replanning starts: the simulated configuration, but the joints the last arc held
  /// still where they were commanded to be (contact and servo error leave them a little off,
  /// and the plan's exact values, a spread held at 0, must still hold).
  Eigen::VectorXd replanningStart() const {
    Eigen::VectorXd q = sim_.configuration();
    for (const int i : held_still_) q[i] = q_ref_[i];
    return q;
  }

  /// Whether every constraint holds on the simulated state now.
  bool holds(const std::vector<strategy::DomainConstraint>& constraints) {
    if (constraints.empty()) return true;
    const robot::Scene scene = sensedScene();
    return std::all_of(constraints.begin(), constraints.end(),
                       [&](const auto& c) { return margin(c, scene) >= 0; });
  }

  /// A constraint's margin on the simulated state now, in `scene` (sensedScene(), which also
  /// left data_ at the simulated configuration).
  double margin(const strategy::DomainConstraint& c, const robot::Scene& scene) {
    const constraints::DomainConstraint resolved = planning::resolveConstraint(robot_, scene, c);
    Eigen::VectorXd value(resolved.dimension()), error(resolved.errorDimension());
    const constraints::EvaluationContext context{nullptr, 0, readings_};
    resolved.evaluate(robot_, data_, context, workspace_, value, error);
    return resolved.region().margin(value);
  }

  /// The world as simulated now: moving objects where they are, held ones at their grasp.
  robot::Scene sensedScene() {
    robot::Scene scene = world_;
    robot::forwardKinematics(robot_, data_, sim_.configuration());
    for (robot::SceneObject& o : scene.objects) {
      if (std::find(moving_.begin(), moving_.end(), o.name) == moving_.end()) continue;
      o.pose = sim_.objectPose(o.name);
      o.held_by.reset();
      const robot::SceneObject* planned = known_.findObject(o.name);
      if (sim_.held(o.name) && planned && planned->held_by) {
        const robot::Manipulator& m = *robot_.findManipulator(*planned->held_by);
        o.held_by = planned->held_by;
        o.grasp = (data_.link_poses[m.tip] * m.tcp).inverse() * o.pose;
      }
    }
    return scene;
  }

  /// Whether every sensed force is within max_force (a robot's safety stop otherwise).
  bool forcesWithinLimit() {
    for (std::size_t k = 0; k < readings_.size(); ++k) {
      const double force = readings_[k].force.norm();
      if (force > options_.max_force) {
        return fail(fmt::format("{} sensed {:.1f} N at t = {:.3f} s, over the {} N limit",
                                robot_.sensors()[k].name, force, sim_.time(), options_.max_force));
      }
    }
    return true;
  }

  void readSensors() {
    readings_.clear();
    for (const robot::Sensor& s : robot_.sensors()) readings_.push_back(sim_.sensor(s.name));
  }

  /// The arcs and nodes with constraints, and their monitor entries.
  void watch() {
    for (const strategy::Arc& a : graph_.arcs) {
      addWatched(strategy::nameOf(a), a.from, a.to, a.constraints);
    }
    for (const strategy::Node& n : graph_.nodes)
      addWatched(strategy::nameOf(n), n.id, n.id, n.constraints);
  }

  void addWatched(const std::string& where, const std::string& from, const std::string& to,
                  const std::vector<strategy::DomainConstraint>& constraints) {
    if (constraints.empty()) return;
    Watched w{where, from, to, constraints, {}};
    for (std::size_t k = 0; k < constraints.size(); ++k) {
      w.entries.push_back(execution_.monitor.size());
      execution_.monitor.push_back({where, static_cast<int>(k),
                                    strategy::toShortString(constraints[k]),
                                    std::numeric_limits<double>::infinity(), 0, 0});
    }
    watched_.push_back(std::move(w));
  }

  /// The active arcs' constraints: their from-node reached, their to-node not since.
  void monitor() {
    const double period = 1 / options_.monitor_rate_hz;
    const auto& reached = execution_.node_times;
    for (const Watched& w : watched_) {
      if (w.from == w.to || !reached.count(w.from)) continue;
      const auto to = reached.find(w.to);
      if (to != reached.end() && to->second >= reached.at(w.from)) continue;
      evaluate(w, period);
    }
  }

  void monitorNode(const std::string& id) {
    for (const Watched& w : watched_)
      if (w.from == id && w.to == id) evaluate(w, 0);
  }

  void evaluate(const Watched& w, double period) {
    const robot::Scene scene = sensedScene();
    for (std::size_t k = 0; k < w.constraints.size(); ++k) {
      MonitoredConstraint& entry = execution_.monitor[w.entries[k]];
      const double m = margin(w.constraints[k], scene);
      entry.min_margin = std::min(entry.min_margin, m);
      if (m < 0) entry.violated_s += period;
      ++entry.samples;
    }
  }

  void record() {
    ExecutedSample s{sim_.time(), sim_.configuration(), q_ref_, {}, {}};
    for (const std::string& o : moving_) s.objects[o] = sim_.objectPose(o);
    for (std::size_t k = 0; k < robot_.sensors().size(); ++k) {
      s.sensors[robot_.sensors()[k].name] = readings_[k];
    }
    execution_.samples.push_back(std::move(s));
  }

  /// Holds the last target for settle_s, then checks the end node's constraints.
  void settle() {
    const double until = sim_.time() + options_.settle_s;
    const double period = 1 / options_.sample_rate_hz;
    double next_sample = sim_.time() + period;
    while (sim_.time() < until) {
      sim_.track(q_ref_);
      readSensors();
      if (sim_.time() >= next_sample - 1e-9) record(), next_sample += period;
    }
    const strategy::Node& end = graph_.nodes.back();
    double worst = std::numeric_limits<double>::infinity();
    const robot::Scene scene = sensedScene();
    for (const auto& c : end.constraints) worst = std::min(worst, margin(c, scene));
    ExecutionOutcome& outcome = execution_.outcome;
    outcome.success = worst >= -options_.end_tolerance;
    outcome.message = fmt::format(
        "reached {} at t = {:.3f} s; {:.1f} s later its constraints {} (smallest margin {:.4f}, "
        "tolerance {})",
        end.id, execution_.node_times[end.id], options_.settle_s, outcome.success ? "hold" : "fail",
        worst, options_.end_tolerance);
  }

  /// Records the failure; false (the run stops).
  bool fail(const std::string& message) {
    ExecutionEvent failure = eventOf("failure", current_);
    failure.message = message;
    event(std::move(failure));
    execution_.outcome.success = false;
    execution_.outcome.message = message;
    return false;
  }

  void event(ExecutionEvent e) {
    e.t = sim_.time();
    execution_.events.push_back(std::move(e));
  }

  const robot::RobotModel& robot_;
  const StrategyGraph& graph_;
  const ExecutionOptions& options_;
  const robot::Scene& world_;
  robot::Scene known_;  ///< the plan's scene with the grasps and releases made so far
  SimulatedWorld sim_;
  std::vector<std::string> moving_;
  robot::RobotData data_;
  constraints::ConstraintWorkspace workspace_;
  std::vector<Wrench> readings_;
  planning::TimedPath stretch_;
  ReferenceTrajectory smooth_;  ///< through stretch_ (with feed-forward)
  ReferenceState reference_;    ///< the reference of this control period
  double stretch_start_ = 0;
  std::vector<std::pair<double, std::string>> pending_;  ///< (stretch time, node), earliest first
  std::string current_;
  Eigen::VectorXd q_ref_;
  Eigen::VectorXd node_ref_;  ///< q_ref_ when the last node was reached (its arc's start)
  std::vector<Watched> watched_;
  std::vector<int> held_still_;  ///< configuration indices the last arc held still
  /// (source, target) of a conditional arc -> its continuation planned ahead
  std::map<std::pair<std::string, std::string>, Preplanned> preplanned_;
  Execution execution_;
  int replans_ = 0;
  bool finished_ = false;
};

}  // namespace

void checkExecutionOptions(const ExecutionOptions& o) {
  checkSimOptions(o.sim);
  if (!(o.monitor_rate_hz > 0 && o.monitor_rate_hz <= o.sim.control_rate_hz))
    throw UsageError("execute: the monitor rate must lie in (0, control rate]");
  if (!(o.sample_rate_hz > 0 && o.sample_rate_hz <= o.sim.control_rate_hz))
    throw UsageError("execute: the sample rate must lie in (0, control rate]");
  if (!(o.tracking_tolerance > 0)) throw UsageError("execute: the tracking tolerance must be > 0");
  if (!(o.replan_budget_s > 0)) throw UsageError("execute: the replanning budget must be > 0");
  if (o.max_replans < 0) throw UsageError("execute: max_replans must be >= 0");
  if (!(o.settle_s >= 0)) throw UsageError("execute: settle_s must be >= 0");
  if (!(o.end_tolerance >= 0)) throw UsageError("execute: the end tolerance must be >= 0");
  if (!(o.guard_extension >= 0)) throw UsageError("execute: the guard extension must be >= 0");
  if (!(o.guard_extension_s > 0)) throw UsageError("execute: guard_extension_s must be > 0");
  if (!(o.max_force > 0)) throw UsageError("execute: the force limit must be > 0");
  if (!(o.preplan_tolerance > 0 && std::isfinite(o.preplan_tolerance)))
    throw UsageError("execute: the preplan tolerance must be a number > 0");
  if (!(o.replan_acceleration > 0 && std::isfinite(o.replan_acceleration)))
    throw UsageError("execute: the replanning's acceleration limit must be a number > 0");
  planning::checkParameters(o.parameters);
}

Execution execute(const robot::RobotModel& robot, const robot::Scene& plan_scene,
                  const robot::Scene& world, const StrategyGraph& expanded,
                  const planning::TimedPath& plan, const ExecutionOptions& options) {
  checkExecutionOptions(options);
  if (expanded.hasSubStrategies()) throw UsageError("execute needs an expanded strategy");
  if (plan.times.empty() || plan.configurations.front().size() != robot.dof()) {
    throw UsageError("execute: a path of the robot's configuration size is needed");
  }
  requireSameObjects(plan_scene, world);
  requireConditionSensors(robot, expanded);
  robot::validateScene(world, robot);
  for (const strategy::Node& n : expanded.nodes) {
    if (!plan.node_times.count(n.id)) {
      throw InputError({}, "the trajectory has no time for node " + n.id, "node_times", n.id);
    }
  }
  return Run(robot, plan_scene, world, expanded, plan, options).run();
}

}  // namespace stratagem::execution
