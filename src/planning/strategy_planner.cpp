#include "stratagem/planning/strategy_planner.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <set>

#include "stratagem/core/error.h"
#include "stratagem/planning/ompl_projected_planner.h"
#include "stratagem/planning/tdcsp_rrt.h"
#include "stratagem/planning/time_parameterization.h"
#include "stratagem/robot/frames.h"
#include "stratagem/robot/kinematics.h"
#include "stratagem/strategy/decomposition.h"
#include "stratagem/strategy/temporal_mapping.h"
#include "stratagem/temporal/stn.h"

namespace stratagem::planning {
namespace {

/// The segment with every window shifted so that its start is at t = 0.
strategy::StrategyGraph shiftedSegment(strategy::StrategyGraph segment, double start_seconds) {
  for (auto& node : segment.nodes) {
    if (node.window) node.window = node.window->shift(-start_seconds);
  }
  return segment;
}

/// Whether the windows and durations of `graph` imply that t(to) - t(from) lies in `allowed`
/// (a sufficient test, on the network's convex relaxation).
bool impliesDuration(const strategy::StrategyGraph& graph, const std::string& from,
                     const std::string& to, const TimeUnion& allowed, double tick) {
  const strategy::TemporalMapping mapping = strategy::toTemporalNetwork(graph, tick);
  const auto a = mapping.variableOf(from);
  const auto b = mapping.variableOf(to);
  if (!a || !b) return false;
  const auto implied = temporal::relaxedDifferenceBounds(mapping.network, *a, *b);
  if (!implied) return false;  // inconsistent: the planner says so
  const TickUnion ticks = strategy::toTicks(allowed, tick);
  return std::any_of(
      ticks.intervals().begin(), ticks.intervals().end(),
      [&](const Interval<Tick>& i) { return i.lo <= implied->lo && implied->hi <= i.hi; });
}

/// `expanded` without the arcs that hold nothing but a duration the rest of the strategy
/// implies (an arc parallel to a chain that bounds it anyway, such as a sub-strategy arc's own
/// duration or a window inside a sub-strategy, which becomes an arc from its start). Leaving
/// them out changes no solution, and kept they would join the chain's ends and hide its cut
/// nodes from decomposeAtCutNodes.
strategy::StrategyGraph withoutImpliedDurations(strategy::StrategyGraph graph, double tick) {
  for (std::size_t k = graph.arcs.size(); k-- > 0;) {
    const strategy::Arc arc = graph.arcs[k];
    if (!arc.constraints.empty() || arc.moving || arc.sub_strategy) continue;
    strategy::StrategyGraph rest = graph;
    rest.arcs.erase(rest.arcs.begin() + static_cast<std::ptrdiff_t>(k));
    if (impliesDuration(rest, arc.from, arc.to, arc.duration, tick)) graph = std::move(rest);
  }
  return graph;
}

/// Whether two constraints are written the same (where they are written aside).
bool sameConstraint(const strategy::DomainConstraint& a, const strategy::DomainConstraint& b) {
  return a.object == b.object && a.quantity == b.quantity && a.region == b.region;
}

/// The segments with every cut node's constraints, at the end of the segment before it, joined
/// by those of the arcs that leave it in the segment after it: such an arc covers the cut
/// node's time, so the configuration a segment ends at must satisfy it too (else the next
/// segment starts where one of its arcs is already violated, and can only fail).
std::vector<strategy::StrategyGraph> withCutGoals(std::vector<strategy::StrategyGraph> segments) {
  for (std::size_t k = 0; k + 1 < segments.size(); ++k) {
    strategy::Node& cut = segments[k].nodes.back();
    for (const strategy::Arc& arc : segments[k + 1].arcs) {
      if (arc.from != cut.id) continue;
      for (const auto& c : arc.constraints) {
        const bool known = std::any_of(cut.constraints.begin(), cut.constraints.end(),
                                       [&](const auto& d) { return sameConstraint(c, d); });
        if (!known) cut.constraints.push_back(c);
      }
    }
  }
  return segments;
}

/// InputError for a grasp, release or allowed contact that does not resolve against robot and
/// scene, or that grasps a held object or releases one not held.
void checkWorldChanges(const robot::RobotModel& robot, const robot::Scene& scene,
                       const strategy::StrategyGraph& expanded) {
  strategy::GraspContext context;
  for (const auto& object : scene.objects) {
    context.holder_at_start[object.name] = object.held_by.value_or("");
  }
  for (const auto& m : robot.manipulators()) context.manipulators.push_back(m.name);
  strategy::checkGraspEvents(expanded, context);
  for (const strategy::Arc& arc : expanded.arcs) {
    for (const strategy::ContactPair& pair : arc.allowed_contacts) {
      for (const std::string* side : {&pair.first, &pair.second}) {
        if (!robot::namesContactSide(robot, scene, *side))
          throw InputError(pair.where, "no group, link or object of that name", "allowed_contacts",
                           *side);
      }
    }
  }
}

/// InputError unless every grasp and release is at the end of a segment and every arc that
/// allows contacts spans its segment: the planner plans each segment in one world.
void requireWorldChangesAtCuts(const std::vector<strategy::StrategyGraph>& segments) {
  for (const strategy::StrategyGraph& segment : segments) {
    for (std::size_t i = 1; i + 1 < segment.nodes.size(); ++i) {
      const strategy::Node& node = segment.nodes[i];
      if (node.attach.empty() && node.detach.empty()) continue;
      throw InputError(node.where,
                       "the planner needs every path from start to target to pass through a node "
                       "that grasps or releases (it plans the parts between them in turn)",
                       node.attach.empty() ? "detach" : "attach", node.id);
    }
    for (const strategy::Arc& arc : segment.arcs) {
      if (arc.allowed_contacts.empty()) continue;
      if (arc.from == segment.start().id && arc.to == segment.target().id) continue;
      throw InputError(
          arc.allowed_contacts.front().where,
          "the planner needs an arc that allows contacts to run between two nodes "
          "every path from start to target passes through, with no other arc beside it",
          "allowed_contacts", arc.from + " -> " + arc.to);
    }
  }
}

/// The contacts the arcs of a segment allow.
std::vector<robot::AllowedContact> segmentContacts(const strategy::StrategyGraph& segment) {
  std::vector<robot::AllowedContact> contacts;
  for (const strategy::Arc& arc : segment.arcs) {
    for (const strategy::ContactPair& pair : arc.allowed_contacts) {
      contacts.push_back({pair.first, pair.second, arc.contact_depth});
    }
  }
  return contacts;
}

robot::SceneObject& objectNamed(robot::Scene& scene, const std::string& name) {
  return *std::find_if(scene.objects.begin(), scene.objects.end(),
                       [&](const robot::SceneObject& o) { return o.name == name; });
}

/// Iterations of the first attempt at a later segment (see planStrategy).
constexpr std::uint64_t kFirstAttemptIterations = 500;

/// The termination of one attempt: twice an equal share of the time that remains, at most
/// `iterations` iterations (0: no cap) and what the outer cap leaves after `used`, and the
/// outer condition's cancel flag.
Termination attemptTermination(const Termination& outer, int segments_left,
                               std::uint64_t iterations, std::uint64_t used) {
  const double remaining = outer.budgetSeconds() - outer.elapsedSeconds();
  Termination attempt;
  if (std::isfinite(remaining)) {
    attempt =
        Termination::timeBudget(std::max(0.0, std::min(remaining, 2 * remaining / segments_left)));
  }
  attempt = attempt.withCancelFlag(outer.cancelFlag());
  const std::uint64_t left = outer.maxIterations() - std::min(used, outer.maxIterations());
  const std::uint64_t cap = iterations > 0 ? std::min(iterations, left) : left;
  return cap < std::numeric_limits<std::uint64_t>::max() ? attempt.withIterationCap(cap) : attempt;
}

/// Appends a segment's plan (its first configuration is the previous one's last).
void appendSegment(Plan& whole, const Plan& segment, Tick offset) {
  const std::size_t skip = whole.configurations.empty() ? 0 : 1;
  whole.configurations.insert(whole.configurations.end(), segment.configurations.begin() + skip,
                              segment.configurations.end());
  for (const auto& [id, tick] : segment.node_ticks) whole.node_ticks[id] = offset + tick;
}

/// Whether a failed segment is worth another attempt (else the search ends with its status).
bool retryable(PlanStatus status) {
  return status == PlanStatus::kTimeout || status == PlanStatus::kInvalidGoal ||
         status == PlanStatus::kInvalidStart;
}

/// Whether a segment's solution is kept: options.timing_acceleration is 0, the segment's
/// solutions were turned down `rejected` times already, or parameterizeTime times it within
/// the limits. Otherwise counts the rejection.
bool keepTiming(const PlanningProblem& problem, const Plan& solved,
                const StrategyPlanOptions& options, int& rejected) {
  if (!(options.timing_acceleration > 0) || rejected >= options.timing_rejections) return true;
  TimeOptions timing;
  timing.acceleration_limits = {options.timing_acceleration};
  const TimeParameterization timed = parameterizeTime(problem, solved, timing);
  if (timed.within_acceleration_limits) return true;
  ++rejected;
  return false;
}

}  // namespace

robot::Scene afterGrasps(const robot::RobotModel& robot, robot::Scene scene,
                         const strategy::Node& node, const Eigen::VectorXd& q) {
  if (node.attach.empty() && node.detach.empty()) return scene;
  robot::RobotData data(robot);
  robot::forwardKinematics(robot, data, q);
  const auto tcp = [&](const std::string& manipulator) {
    const robot::Manipulator& m = *robot.findManipulator(manipulator);
    return data.link_poses[m.tip] * m.tcp;
  };
  for (const strategy::Detachment& d : node.detach) {
    robot::SceneObject& object = objectNamed(scene, d.object);
    object.pose = tcp(*object.held_by) * object.grasp;
    object.held_by.reset();
    object.grasp = Eigen::Isometry3d::Identity();
  }
  for (const strategy::Attachment& a : node.attach) {
    robot::SceneObject& object = objectNamed(scene, a.object);
    object.grasp = tcp(a.to).inverse() * object.pose;
    object.held_by = a.to;
  }
  return scene;
}

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names{"tdcsp-birrt", "tdcsp-rrt", "birrt",
                                              "ompl-projected"};
  return names;
}

std::unique_ptr<Planner> makePlanner(const std::string& name, const PlanningProblem& problem) {
  if (name == "tdcsp-birrt") return std::make_unique<TdcspRrt>(problem, SearchVariant{true, true});
  if (name == "tdcsp-rrt") return std::make_unique<TdcspRrt>(problem, SearchVariant{false, true});
  if (name == "birrt") return std::make_unique<TdcspRrt>(problem, SearchVariant{true, false});
  if (name == "ompl-projected") return std::make_unique<OmplProjectedPlanner>(problem);
  std::string known;
  for (const auto& n : plannerNames()) known += (known.empty() ? "" : ", ") + n;
  throw UsageError("unknown planner '" + name + "' (known: " + known + ")");
}

Plan planStrategy(const robot::RobotModel& robot, const robot::Scene& scene,
                  const strategy::StrategyGraph& expanded, const Eigen::VectorXd& start,
                  const StrategyPlanOptions& options, const Termination& termination) {
  const double tick = options.parameters.tick_seconds;
  const bool changes_world = expanded.changesWorld();
  if (changes_world) checkWorldChanges(robot, scene, expanded);
  const auto segments =
      withCutGoals(strategy::decomposeAtCutNodes(withoutImpliedDurations(expanded, tick)));
  requireWorldChangesAtCuts(segments);
  const int count = static_cast<int>(segments.size());
  std::vector<robot::Scene> scenes(segments.size());
  std::vector<Plan> plans(segments.size());
  std::vector<int> attempts(segments.size(), 0);
  // A later segment fails mostly where the goal of the one before left it with no way on (a
  // dead end no budget cures), rarely because it needs long: its attempts from one start begin
  // with few iterations, doubled with every attempt and every return to it, so dead ends are
  // left soon and a segment that needs long still gets it (iterations, not seconds: the same
  // seed gives the same plan whatever the machine's load). The first segment, with nothing
  // before it to re-plan, is not capped.
  std::vector<int> returns(segments.size(), 0);
  std::vector<int> rejected(segments.size(), 0);  // solutions turned down for their timing
  PlanStats stats;
  Plan last;
  int i = 0;
  while (i < count) {
    if (options.progress) options.progress({i, count, attempts[i], termination.elapsedSeconds()});
    Tick start_tick = 0;
    for (int j = 0; j < i; ++j) start_tick += static_cast<Tick>(plans[j].configurations.size()) - 1;
    PlannerParameters parameters = options.parameters;
    parameters.seed = options.parameters.seed + 7919 * static_cast<std::uint64_t>(attempts[i]) +
                      104729 * static_cast<std::uint64_t>(rejected[i]);
    const Eigen::VectorXd& from = i == 0 ? start : plans[i - 1].configurations.back();
    scenes[i] = afterGrasps(robot, i == 0 ? scene : scenes[i - 1], segments[i].start(), from);
    const PlanningProblem problem(
        robot, scenes[i], shiftedSegment(segments[i], static_cast<double>(start_tick) * tick), from,
        parameters, segmentContacts(segments[i]));
    const int doublings = std::min(attempts[i] + returns[i], 40);
    const std::uint64_t iterations = i == 0 ? 0 : kFirstAttemptIterations << doublings;
    last = makePlanner(options.planner, problem)
               ->solve(attemptTermination(termination, count - i, iterations, stats.iterations));
    stats += last.stats;
    ++attempts[i];
    // The last chance of this search to be solved: no budget left, or no segment before it
    // to re-plan once its attempts are used up.
    const bool stop = termination.shouldStop(stats.iterations);
    const bool last_chance = stop || (i == 0 && attempts[i] >= options.attempts_per_segment);
    if (last.solved() && (last_chance || keepTiming(problem, last, options, rejected[i]))) {
      plans[i] = std::move(last);
      ++i;
      continue;
    }
    if (last.solved()) {  // turned down for its timing: the same cap found it, so no doubling
      --attempts[i];
      continue;
    }
    if (count > 1) last.message = "segment " + segments[i].name + ": " + last.message;
    if (!retryable(last.status) || stop) break;
    if (attempts[i] >= options.attempts_per_segment) {
      if (i == 0) break;
      attempts[i] = 0;
      ++returns[i];
      --i;  // re-plan the segment before: another goal for it may let this one through
    }
  }
  Plan whole;
  if (i < count) {
    whole = std::move(last);
  } else {
    whole.status = PlanStatus::kSolved;
    Tick offset = 0;
    for (const Plan& p : plans) {
      appendSegment(whole, p, offset);
      offset += static_cast<Tick>(p.configurations.size()) - 1;
    }
    for (int k = 0; changes_world && k < count; ++k) {
      whole.worlds.push_back({segments[k], scenes[k], segmentContacts(segments[k])});
    }
  }
  whole.tick_seconds = tick;
  stats.segments = count;
  stats.time_s = termination.elapsedSeconds();
  whole.stats = stats;
  return whole;
}

Plan shortcutInWorlds(const robot::RobotModel& robot, const Plan& solved,
                      const PlannerParameters& parameters, Rng& rng, const ShortcutOptions& options,
                      const Termination& termination) {
  if (!solved.solved() || solved.worlds.empty()) {
    throw UsageError("shortcutInWorlds: a solved plan with worlds is needed");
  }
  // Shortening a segment moves every later node earlier: a window with a positive lower bound
  // beyond the first segment might then be missed.
  for (std::size_t k = 1; k < solved.worlds.size(); ++k) {
    for (const strategy::Node& node : solved.worlds[k].segment.nodes) {
      if (node.window && node.window->lower() > 0) return solved;
    }
  }
  Plan whole = solved;
  whole.configurations.clear();
  for (const PlanWorld& world : solved.worlds) {
    const Tick from = solved.node_ticks.at(world.segment.start().id);
    const Tick to = solved.node_ticks.at(world.segment.target().id);
    Plan part;
    part.status = PlanStatus::kSolved;
    part.tick_seconds = solved.tick_seconds;
    part.configurations.assign(solved.configurations.begin() + from,
                               solved.configurations.begin() + to + 1);
    for (const auto& node : world.segment.nodes) {
      part.node_ticks[node.id] = solved.node_ticks.at(node.id) - from;
    }
    const Tick offset =
        whole.configurations.empty() ? 0 : static_cast<Tick>(whole.configurations.size()) - 1;
    const PlanningProblem problem(
        robot, world.scene,
        shiftedSegment(world.segment, static_cast<double>(offset) * solved.tick_seconds),
        part.configurations.front(), parameters, world.contacts);
    const Plan shorter = shortcut(problem, part, rng, options, termination);
    appendSegment(whole, shorter, offset);
    whole.stats += shorter.stats;
  }
  return whole;
}

void addObjectPoses(const robot::RobotModel& robot, const std::vector<PlanWorld>& worlds,
                    TimedPath& path) {
  std::set<std::string> moved;
  for (const PlanWorld& world : worlds) {
    for (const strategy::Node& node : world.segment.nodes) {
      for (const auto& a : node.attach) moved.insert(a.object);
      for (const auto& d : node.detach) moved.insert(d.object);
    }
  }
  path.objects.assign(path.times.size(), {});
  if (moved.empty()) return;
  robot::RobotData data(robot);
  std::size_t k = 0;  // the world at the current time
  for (std::size_t i = 0; i < path.times.size(); ++i) {
    while (k + 1 < worlds.size() &&
           path.node_times.at(worlds[k + 1].segment.start().id) <= path.times[i]) {
      ++k;
    }
    robot::forwardKinematics(robot, data, path.configurations[i]);
    for (const std::string& name : moved) {
      const robot::SceneObject& object = *worlds[k].scene.findObject(name);
      path.objects[i][name] = robot::framePose(data, robot::objectFrame(robot, object));
    }
  }
}

}  // namespace stratagem::planning
