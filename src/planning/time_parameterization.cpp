#include "stratagem/planning/time_parameterization.h"

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "stratagem/core/error.h"
#include "stratagem/strategy/temporal_mapping.h"
#include "stratagem/temporal/consistency.h"
#include "stratagem/temporal/dtp_solver.h"
#include "variable_ticks.h"

namespace stratagem::planning {
namespace {

using Path = std::vector<Eigen::VectorXd>;
constexpr double kInfinity = std::numeric_limits<double>::infinity();
/// Rounds of lowering the speed caps at waypoints whose acceleration is too high; a final
/// uniform slow-down settles what they leave.
constexpr int kRepairRounds = 50;

/// Per configuration index, the velocity bound (+inf: none) and the acceleration bound.
struct Limits {
  Eigen::VectorXd velocity;
  Eigen::VectorXd acceleration;
};

Limits limitsOf(const robot::RobotModel& robot, const TimeOptions& options) {
  const Eigen::Index dof = robot.dof();
  const auto& a = options.acceleration_limits;
  if (a.size() != 1 && a.size() != static_cast<std::size_t>(dof)) {
    throw UsageError("parameterizeTime: acceleration_limits needs 1 or " + std::to_string(dof) +
                     " values, not " + std::to_string(a.size()));
  }
  Limits limits{Eigen::VectorXd(dof), Eigen::VectorXd(dof)};
  for (Eigen::Index i = 0; i < dof; ++i) {
    const double v = robot.velocityLimits()[i];
    limits.velocity[i] = std::isfinite(v) && v > 0 ? options.velocity_scale * v : kInfinity;
    limits.acceleration[i] = a.size() == 1 ? a[0] : a[static_cast<std::size_t>(i)];
    if (!(limits.acceleration[i] > 0 && std::isfinite(limits.acceleration[i])))
      throw UsageError("parameterizeTime: acceleration limits must be finite and > 0");
  }
  return limits;
}

void checkOptions(const TimeOptions& options) {
  if (!(options.velocity_scale > 0 && options.velocity_scale <= 1))
    throw UsageError("parameterizeTime: velocity_scale must lie in (0, 1]");
  if (!(options.time_quantum > 0 && std::isfinite(options.time_quantum)))
    throw UsageError("parameterizeTime: time_quantum must be finite and > 0");
  if (options.search_node_cap == 0)
    throw UsageError("parameterizeTime: search_node_cap must be > 0");
}

/// The largest s such that s * |u_i| <= bound_i for every index (+inf when none binds).
double scalarBound(const Eigen::VectorXd& u, const Eigen::VectorXd& bound) {
  double s = kInfinity;
  for (Eigen::Index i = 0; i < u.size(); ++i) {
    if (u[i] != 0) s = std::min(s, bound[i] / std::abs(u[i]));
  }
  return s;
}

/// Per waypoint, the speed bound the velocity limits set (0 at both ends: rest to rest).
std::vector<double> speedCaps(const Path& points, const Limits& limits) {
  std::vector<double> caps(points.size(), 0.0);
  for (std::size_t k = 1; k + 1 < points.size(); ++k) {
    caps[k] = std::min(scalarBound((points[k] - points[k - 1]).normalized(), limits.velocity),
                       scalarBound((points[k + 1] - points[k]).normalized(), limits.velocity));
  }
  return caps;
}

/// Per piece, the path acceleration the acceleration limits allow along it.
std::vector<double> pathAccelerations(const Path& points, const Limits& limits) {
  std::vector<double> alphas;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    alphas.push_back(scalarBound((points[k + 1] - points[k]).normalized(), limits.acceleration));
  }
  return alphas;
}

/// Path speed at each waypoint: the forward and backward passes under the caps, with constant
/// path acceleration on each piece.
std::vector<double> speeds(const Path& points, const std::vector<double>& caps,
                           const std::vector<double>& alphas) {
  std::vector<double> sigma(points.size(), 0.0);
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const double ds = (points[k + 1] - points[k]).norm();
    sigma[k + 1] = std::min(caps[k + 1], std::sqrt(sigma[k] * sigma[k] + 2 * alphas[k] * ds));
  }
  for (std::size_t k = points.size() - 1; k-- > 0;) {
    const double ds = (points[k + 1] - points[k]).norm();
    sigma[k] = std::min(sigma[k], std::sqrt(sigma[k + 1] * sigma[k + 1] + 2 * alphas[k] * ds));
  }
  return sigma;
}

/// Duration of each piece at the waypoint speeds (mean speed over the piece).
std::vector<double> pieceDurations(const Path& points, const std::vector<double>& sigma) {
  std::vector<double> dts;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    dts.push_back(2 * (points[k + 1] - points[k]).norm() / (sigma[k] + sigma[k + 1]));
  }
  return dts;
}

/// max_i |a_i| / limit_i of the finite-difference acceleration at waypoint k (at rest before
/// the first waypoint and after the last).
double accelerationRatio(const Path& points, const std::vector<double>& dts, const Limits& limits,
                         std::size_t k) {
  const std::size_t n = dts.size();
  Eigen::VectorXd before = Eigen::VectorXd::Zero(points[k].size());
  Eigen::VectorXd after = before;
  double span = 0;
  if (k > 0) {
    before = (points[k] - points[k - 1]) / dts[k - 1];
    span += dts[k - 1];
  }
  if (k < n) {
    after = (points[k + 1] - points[k]) / dts[k];
    span += dts[k];
  }
  return ((after - before).array().abs() / (0.5 * span) / limits.acceleration.array()).maxCoeff();
}

/// Lowers the cap of every inner waypoint whose acceleration is too high (to the speed that
/// would meet it were it all curvature, which grows with the speed squared); whether any was.
bool lowerCaps(const Path& points, const std::vector<double>& dts, const Limits& limits,
               const std::vector<double>& sigma, std::vector<double>& caps) {
  bool lowered = false;
  for (std::size_t k = 1; k + 1 < points.size(); ++k) {
    const double ratio = accelerationRatio(points, dts, limits, k);
    if (ratio > 1 + 1e-9) {
      caps[k] = sigma[k] / std::sqrt(ratio);
      lowered = true;
    }
  }
  return lowered;
}

/// The largest accelerationRatio over the waypoints (0 when the robot does not move).
double worstAcceleration(const Path& points, const std::vector<double>& dts, const Limits& limits) {
  double worst = 0;
  for (std::size_t k = 0; !dts.empty() && k < points.size(); ++k) {
    worst = std::max(worst, accelerationRatio(points, dts, limits, k));
  }
  return worst;
}

/// The rest-to-rest timing of the waypoints: the duration of each piece. Slowing every
/// speed by c divides the accelerations by c^2, which settles what the repair rounds leave.
std::vector<double> timePieces(const Path& points, const Limits& limits) {
  std::vector<double> caps = speedCaps(points, limits);
  const std::vector<double> alphas = pathAccelerations(points, limits);
  std::vector<double> dts;
  for (int round = 0; round < kRepairRounds; ++round) {
    const std::vector<double> sigma = speeds(points, caps, alphas);
    dts = pieceDurations(points, sigma);
    if (!lowerCaps(points, dts, limits, sigma, caps)) break;
  }
  const double worst = std::max(1.0, worstAcceleration(points, dts, limits));
  for (double& dt : dts) dt *= std::sqrt(worst);
  return dts;
}

/// Consecutive segments between events timed as one pass, at rest at its first and last
/// event only: one segment unless rest-to-rest timing left the event timing without a
/// solution (see passThrough).
struct Run {
  std::size_t first = 0;        ///< the index of its first event
  Path points;                  ///< its waypoints, its first and last events' configurations
  std::vector<std::size_t> at;  ///< per event of the run, in order, the index of its waypoint
  std::vector<double> dts;      ///< the duration of each piece (none when the robot stays)
  /// Per event of the run, its time after the first event's departure, quanta: whole, so the
  /// event timing can fix the inner events' times exactly.
  std::vector<Tick> offsets;
};

/// What timing the runs reads: the plan's path, its events and the strategy's durations.
struct RunContext {
  const Path& path;                          ///< the plan's configurations, per tick
  const std::vector<Tick>& events;           ///< the distinct node ticks, increasing
  const std::vector<std::size_t>& event_of;  ///< per variable, the index of its event
  const temporal::TemporalNetwork& network;  ///< the strategy's, in quanta
  const Limits& limits;                      ///< the velocity and acceleration limits
  double quantum;                            ///< seconds per quantum
};

/// The run of events first..last with its waypoints: the path's configurations between them
/// without repeated ones. A single straight piece gets its midpoint (a rest-to-rest timing
/// needs a waypoint to turn from speeding up to slowing down). One point when the robot does
/// not move.
Run runWaypoints(const RunContext& context, std::size_t first, std::size_t last) {
  auto at = [&](std::size_t e) { return static_cast<std::size_t>(context.events[e]); };
  Run run{first, {context.path[at(first)]}, {0}, {}, {}};
  for (std::size_t e = first + 1; e <= last; ++e) {
    for (std::size_t t = at(e - 1) + 1; t <= at(e); ++t) {
      if (context.path[t] != run.points.back()) run.points.push_back(context.path[t]);
    }
    run.at.push_back(run.points.size() - 1);
  }
  if (run.points.size() == 2) {
    run.points.insert(run.points.begin() + 1, 0.5 * (run.points[0] + run.points[1]));
    std::replace(run.at.begin(), run.at.end(), std::size_t{1}, std::size_t{2});
  }
  return run;
}

/// The duration of pieces from..to - 1.
double spanOf(const std::vector<double>& dts, std::size_t from, std::size_t to) {
  double span = 0;
  for (std::size_t k = from; k < to; ++k) span += dts[k];
  return span;
}

/// Sets the run's piece durations to `pass` slowed by `stretch` and, between each two of its
/// events, further to a whole number of quanta; its offsets to match.
void quantise(Run& run, const std::vector<double>& pass, double stretch, double quantum) {
  run.dts = pass;
  run.offsets = {0};
  for (std::size_t i = 1; i < run.at.size(); ++i) {
    const double span = spanOf(pass, run.at[i - 1], run.at[i]);
    const auto quanta = static_cast<Tick>(std::ceil(stretch * span / quantum));
    run.offsets.push_back(run.offsets.back() + quanta);
    for (std::size_t k = run.at[i - 1]; k < run.at[i]; ++k) {
      run.dts[k] = pass[k] * static_cast<double>(quanta) * quantum / span;
    }
  }
}

/// The least uniform slow-down (>= 1) of a run's pass `pass` that lets every duration between
/// two of its inner events (their times fixed by the run) reach its smallest allowed value.
double innerStretch(const RunContext& context, const Run& run, const std::vector<double>& pass) {
  auto inner = [&](std::size_t e) { return e > run.first && e + 1 < run.first + run.at.size(); };
  auto time = [&](std::size_t e) { return spanOf(pass, 0, run.at[e - run.first]); };
  double stretch = 1;
  for (const temporal::Duration& d : context.network.durations()) {
    const std::size_t from = context.event_of[d.from];
    const std::size_t to = context.event_of[d.to];
    if (!inner(from) || !inner(to) || d.allowed.empty()) continue;
    const double least = static_cast<double>(d.allowed.intervals().front().lo) * context.quantum;
    const double gap = time(to) - time(from);
    if (least > 0 && gap > 0) stretch = std::max(stretch, least / gap);
  }
  return stretch;
}

/// Times the run as one pass, rest at its ends, slowed by innerStretch and then as much more
/// as whole quanta between its events need: a stretch between two events slowed more than
/// the next changes the speed at the event between them, so its acceleration is checked
/// again. False when that does not settle within kRepairRounds.
bool timeRun(const RunContext& context, Run& run) {
  const std::vector<double> pass =
      run.points.size() > 1 ? timePieces(run.points, context.limits) : std::vector<double>{};
  double stretch = innerStretch(context, run, pass);
  for (int round = 0; round < kRepairRounds; ++round) {
    quantise(run, pass, stretch, context.quantum);
    const double worst = worstAcceleration(run.points, run.dts, context.limits);
    if (worst <= 1 + 1e-9) return true;
    stretch *= worst;
  }
  return false;
}

/// The distinct node ticks, increasing.
std::vector<Tick> eventTicks(const std::vector<Tick>& node_ticks) {
  std::vector<Tick> events = node_ticks;
  std::sort(events.begin(), events.end());
  events.erase(std::unique(events.begin(), events.end()), events.end());
  return events;
}

/// Per variable, the index of its tick in `events`.
std::vector<std::size_t> eventIndices(const std::vector<Tick>& ticks,
                                      const std::vector<Tick>& events) {
  std::vector<std::size_t> indices;
  for (Tick t : ticks) {
    indices.push_back(static_cast<std::size_t>(std::lower_bound(events.begin(), events.end(), t) -
                                               events.begin()));
  }
  return indices;
}

/// The runs of the path: each from an event the robot rests at to the next one, through the
/// events `through` marks, timed as one pass. nullopt when a run's timing does not settle.
std::optional<std::vector<Run>> timeRuns(const RunContext& context,
                                         const std::vector<bool>& through) {
  std::vector<Run> runs;
  for (std::size_t first = 0; first + 1 < context.events.size();) {
    std::size_t last = first + 1;
    while (through[last]) ++last;
    runs.push_back(runWaypoints(context, first, last));
    if (!timeRun(context, runs.back())) return std::nullopt;
    first = last;
  }
  return runs;
}

/// Per event, whether the robot must come to rest there: the path's first and last, and
/// where a node grasps or releases an object or conditional arcs leave it (execution may
/// stop there to take one).
std::vector<bool> restEvents(const PlanningProblem& problem,
                             const std::vector<std::size_t>& event_of, std::size_t events) {
  std::vector<bool> rest(events, false);
  rest.front() = rest.back() = true;
  const strategy::StrategyGraph& strategy = problem.strategy();
  for (temporal::VarId v = 0; v < event_of.size(); ++v) {
    const std::string& id = problem.originalNode(v);
    const strategy::Node* node = strategy.findNode(id);
    const bool branches =
        std::any_of(strategy.conditional_arcs.begin(), strategy.conditional_arcs.end(),
                    [&](const strategy::ConditionalArc& c) { return c.from == id; });
    if (branches || (node && (!node->attach.empty() || !node->detach.empty()))) {
      rest[event_of[v]] = true;
    }
  }
  return rest;
}

/// Marks as passed through every event that a strategy constraint of the conflict spans, from
/// the earliest event of its variables to the latest, except those at rest; whether it
/// marked any. (The constraints of eventProblem come after the `own` strategy ones.)
bool passThrough(const temporal::DtpProblem& dtp, std::size_t own,
                 const std::vector<std::size_t>& conflict, const std::vector<std::size_t>& event_of,
                 const std::vector<bool>& rest, std::vector<bool>& through) {
  bool marked = false;
  for (std::size_t c : conflict) {
    if (c >= own) continue;
    std::size_t lo = through.size();
    std::size_t hi = 0;
    for (const temporal::Conjunct& conjunct : dtp.constraints[c].conjuncts) {
      for (const temporal::DifferenceBound& b : conjunct) {
        lo = std::min({lo, event_of[b.from], event_of[b.to]});
        hi = std::max({hi, event_of[b.from], event_of[b.to]});
      }
    }
    for (std::size_t e = lo; e <= hi && e < through.size(); ++e) {
      marked = marked || !(rest[e] || through[e]);
      through[e] = through[e] || !rest[e];
    }
  }
  return marked;
}

/// The first step of `path` where a velocity constraint of an arc fails within the arc's
/// span (the velocity of a step: the difference of its two points over their time apart),
/// described; empty when every one holds.
std::string brokenVelocityConstraint(const PlanningProblem& problem, const TimedPath& path) {
  const robot::RobotModel& robot = problem.robot();
  robot::RobotData data(robot);
  constraints::ConstraintWorkspace workspace(robot);
  for (std::size_t k = 0; k < problem.arcCount(); ++k) {
    const ArcModel& arc = problem.arc(k);
    if (!arc.measures_motion) continue;
    const double from = path.node_times.at(problem.originalNode(arc.from));
    const double to = path.node_times.at(problem.originalNode(arc.to));
    for (std::size_t i = 1; i < path.times.size(); ++i) {
      const double dt = path.times[i] - path.times[i - 1];
      if (path.times[i - 1] < from - 1e-9 || path.times[i] > to + 1e-9 || !(dt > 0)) continue;
      robot::forwardKinematics(robot, data, path.configurations[i]);
      const constraints::EvaluationContext context{&path.configurations[i - 1], dt, {}};
      for (const auto& c : arc.constraints) {
        if (c.quantity() != Quantity::kVelocity) continue;
        Eigen::VectorXd value(c.dimension()), error(c.errorDimension());
        if (!c.evaluate(robot, data, context, workspace, value, error)) {
          return arc.describe + " at t = " + std::to_string(path.times[i]) + " s";
        }
      }
    }
  }
  return {};
}

/// The event timing problem (file comment). Variables: the nodes' (mapping order), then per
/// event e its arrival n + 2e and departure n + 2e + 1. The network's own constraints come
/// first (windows, then durations). In a run of one segment the robot may take longer than
/// its shortest timing; in a longer run each event comes at its offset, without a hold.
temporal::DtpProblem eventProblem(const strategy::TemporalMapping& mapping,
                                  const std::vector<std::size_t>& event_of,
                                  const std::vector<Run>& runs, std::size_t events) {
  temporal::DtpProblem dtp = temporal::toDtpProblem(mapping.network);
  const std::size_t nodes = dtp.variable_count;
  dtp.variable_count = nodes + 2 * events;
  auto arrive = [nodes](std::size_t e) { return nodes + 2 * e; };
  auto depart = [nodes](std::size_t e) { return nodes + 2 * e + 1; };
  auto add = [&dtp](temporal::VarId from, temporal::VarId to, Tick bound) {
    dtp.constraints.push_back({{temporal::ConstraintId::Kind::kWindow, 0},
                               {{temporal::DifferenceBound{from, to, bound}}}});
  };
  add(arrive(0), temporal::kStartVar, 0);  // the path starts at t = 0
  add(temporal::kStartVar, arrive(0), 0);
  for (std::size_t e = 0; e < events; ++e) add(depart(e), arrive(e), 0);  // arrive <= depart
  for (const Run& run : runs) {
    const temporal::VarId start = depart(run.first);
    for (std::size_t i = 1; i < run.at.size(); ++i) {
      const std::size_t e = run.first + i;
      add(arrive(e), start, -run.offsets[i]);  // arrive_e >= start + offset
      if (run.at.size() > 2) add(start, arrive(e), run.offsets[i]);
      if (i + 1 < run.at.size()) add(arrive(e), depart(e), 0);
    }
  }
  for (temporal::VarId v = 0; v < nodes; ++v) {
    add(v, arrive(event_of[v]), 0);
    add(depart(event_of[v]), v, 0);
  }
  return dtp;
}

/// The strategy constraints among a conflict of eventProblem, described.
std::string describeConflict(const strategy::TemporalMapping& mapping,
                             const temporal::DtpProblem& dtp,
                             const std::vector<std::size_t>& conflict) {
  const std::size_t own = mapping.network.windows().size() + mapping.network.durations().size();
  std::string text;
  for (std::size_t c : conflict) {
    if (c >= own) continue;
    text += (text.empty() ? "" : "; ") + mapping.source(dtp.constraints[c].id).describe();
  }
  return text;
}

/// Appends (t, q) unless t does not come after the last time (then q is the last point).
void emit(TimedPath& path, double t, const Eigen::VectorXd& q) {
  if (!path.times.empty() && t <= path.times.back()) return;
  path.times.push_back(t);
  path.configurations.push_back(q);
}

/// Emits the waypoints of `run` strictly between its events i and i + 1, their pass times
/// mapped linearly onto from..to.
void emitBetween(TimedPath& path, const Run& run, std::size_t i, double from, double to) {
  const double span = spanOf(run.dts, run.at[i], run.at[i + 1]);
  double t = 0;
  for (std::size_t k = run.at[i]; k + 1 < run.at[i + 1]; ++k) {
    t += run.dts[k];
    emit(path, from + (to - from) * t / span, run.points[k + 1]);
  }
}

/// The timed path of an event assignment: at each event its arrival and departure; between
/// two events the run's waypoints, stretched to fill their time. The node times are the
/// nodes' variables.
TimedPath emitPath(const PlanningProblem& problem, const Plan& solved,
                   const std::vector<Tick>& events, const std::vector<Run>& runs,
                   const std::vector<Tick>& assignment, double quantum) {
  const std::size_t nodes = problem.mapping().network.variableCount();
  auto arrival = [&](std::size_t e) {
    return static_cast<double>(assignment[nodes + 2 * e]) * quantum;
  };
  auto departure = [&](std::size_t e) {
    return static_cast<double>(assignment[nodes + 2 * e + 1]) * quantum;
  };
  TimedPath path;
  auto emitEvent = [&](std::size_t e) {
    const Eigen::VectorXd& q = solved.configurations[static_cast<std::size_t>(events[e])];
    emit(path, arrival(e), q);
    emit(path, departure(e), q);
  };
  for (const Run& run : runs) {
    for (std::size_t i = 0; i + 1 < run.at.size(); ++i) {
      emitEvent(run.first + i);
      emitBetween(path, run, i, departure(run.first + i), arrival(run.first + i + 1));
    }
  }
  emitEvent(events.size() - 1);
  for (temporal::VarId v = 0; v < nodes; ++v) {
    path.node_times[problem.originalNode(v)] = static_cast<double>(assignment[v]) * quantum;
  }
  return path;
}

/// The tick timing of the plan, with the reason it is kept.
TimeParameterization tickTiming(const Plan& solved, std::string why) {
  return {toTimedPath(solved), false, "kept the plan's tick timing: " + std::move(why)};
}

}  // namespace

TimeParameterization parameterizeTime(const PlanningProblem& problem, const Plan& solved,
                                      const TimeOptions& options) {
  if (!solved.solved() || solved.configurations.empty()) {
    throw UsageError("parameterizeTime: the plan is not solved");
  }
  checkOptions(options);
  const Limits limits = limitsOf(problem.robot(), options);
  const std::vector<Tick> ticks = variableTicks(problem, solved, "parameterizeTime");
  const std::vector<Tick> events = eventTicks(ticks);
  const std::vector<std::size_t> event_of = eventIndices(ticks, events);
  const strategy::TemporalMapping mapping =
      strategy::toTemporalNetwork(problem.graph(), options.time_quantum);
  const RunContext context{solved.configurations, events, event_of,
                           mapping.network,       limits, options.time_quantum};
  const std::vector<bool> rest = restEvents(problem, event_of, events.size());
  std::vector<bool> through(events.size(), false);
  for (;;) {
    const std::optional<std::vector<Run>> runs = timeRuns(context, through);
    if (!runs) {
      return tickTiming(solved,
                        "whole quanta between the events of a run leave an acceleration "
                        "above its limit");
    }
    const temporal::DtpProblem dtp = eventProblem(mapping, event_of, *runs, events.size());
    const temporal::DtpResult result =
        temporal::solveDtp(dtp, Termination::iterationCap(options.search_node_cap));
    if (result.verdict == temporal::Verdict::kInconsistent) {
      const std::size_t own = mapping.network.windows().size() + mapping.network.durations().size();
      if (passThrough(dtp, own, result.conflict, event_of, rest, through)) continue;
      return tickTiming(solved, "the velocity and acceleration limits leave no time assignment (" +
                                    describeConflict(mapping, dtp, result.conflict) + ")");
    }
    if (result.verdict != temporal::Verdict::kConsistent) {
      return tickTiming(solved, "the event timing stayed undecided within " +
                                    std::to_string(options.search_node_cap) + " search nodes");
    }
    TimedPath timed =
        emitPath(problem, solved, events, *runs, result.assignment, options.time_quantum);
    if (const std::string broken = brokenVelocityConstraint(problem, timed); !broken.empty()) {
      return tickTiming(solved, "re-timing breaks a velocity constraint (" + broken + ")");
    }
    return {std::move(timed), true, {}};
  }
}

}  // namespace stratagem::planning
