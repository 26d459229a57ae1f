#include "stratagem/planning/time_parameterization.h"

#include <algorithm>
#include <cmath>
#include <limits>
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

/// The waypoints path[from..to] without repeated configurations; a single straight piece gets
/// its midpoint (a rest-to-rest timing needs a waypoint to turn from speeding up to slowing
/// down). One point when the robot does not move.
Path waypoints(const Path& path, Tick from, Tick to) {
  Path points{path[static_cast<std::size_t>(from)]};
  for (auto t = static_cast<std::size_t>(from) + 1; t <= static_cast<std::size_t>(to); ++t) {
    if (path[t] != points.back()) points.push_back(path[t]);
  }
  if (points.size() == 2) points.insert(points.begin() + 1, 0.5 * (points[0] + points[1]));
  return points;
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
  double worst = 1;
  for (std::size_t k = 0; k < points.size(); ++k) {
    worst = std::max(worst, accelerationRatio(points, dts, limits, k));
  }
  for (double& dt : dts) dt *= std::sqrt(worst);
  return dts;
}

/// One segment between consecutive events, timed rest to rest.
struct Segment {
  Path points;              ///< its waypoints, the events' configurations first and last
  std::vector<double> dts;  ///< the duration of each piece (none when the robot stays)
  /// The shortest duration, seconds.
  double duration() const {
    double d = 0;
    for (double dt : dts) d += dt;
    return d;
  }
};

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

/// The segments of the path between consecutive events, each timed rest to rest.
std::vector<Segment> timeSegments(const Path& path, const std::vector<Tick>& events,
                                  const Limits& limits) {
  std::vector<Segment> segments;
  for (std::size_t e = 0; e + 1 < events.size(); ++e) {
    Segment segment{waypoints(path, events[e], events[e + 1]), {}};
    if (segment.points.size() > 1) segment.dts = timePieces(segment.points, limits);
    segments.push_back(std::move(segment));
  }
  return segments;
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
/// first (windows, then durations).
temporal::DtpProblem eventProblem(const strategy::TemporalMapping& mapping,
                                  const std::vector<std::size_t>& event_of,
                                  const std::vector<Segment>& segments, double quantum) {
  temporal::DtpProblem dtp = temporal::toDtpProblem(mapping.network);
  const std::size_t nodes = dtp.variable_count;
  const std::size_t events = segments.size() + 1;
  dtp.variable_count = nodes + 2 * events;
  auto arrive = [nodes](std::size_t e) { return nodes + 2 * e; };
  auto depart = [nodes](std::size_t e) { return nodes + 2 * e + 1; };
  auto add = [&dtp](temporal::VarId from, temporal::VarId to, Tick bound) {
    dtp.constraints.push_back({{temporal::ConstraintId::Kind::kWindow, 0},
                               {{temporal::DifferenceBound{from, to, bound}}}});
  };
  add(arrive(0), temporal::kStartVar, 0);  // the path starts at t = 0
  add(temporal::kStartVar, arrive(0), 0);
  for (std::size_t e = 0; e < events; ++e) {
    add(depart(e), arrive(e), 0);  // arrive <= depart
    if (e + 1 < events) {          // depart_e + D_e <= arrive_(e+1), D_e rounded up to the quantum
      add(arrive(e + 1), depart(e),
          -static_cast<Tick>(std::ceil(segments[e].duration() / quantum)));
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

/// The timed path of an event assignment: at each event its arrival and departure; between
/// them each segment stretched to fill its time. The node times are the nodes' variables.
TimedPath emitPath(const PlanningProblem& problem, const Plan& solved,
                   const std::vector<Tick>& events, const std::vector<Segment>& segments,
                   const std::vector<Tick>& assignment, double quantum) {
  auto time = [&](std::size_t var) { return static_cast<double>(assignment[var]) * quantum; };
  const std::size_t nodes = problem.mapping().network.variableCount();
  TimedPath path;
  for (std::size_t e = 0; e < events.size(); ++e) {
    const Eigen::VectorXd& q = solved.configurations[static_cast<std::size_t>(events[e])];
    emit(path, time(nodes + 2 * e), q);
    emit(path, time(nodes + 2 * e + 1), q);
    if (e == segments.size() || segments[e].dts.empty()) continue;
    const Segment& segment = segments[e];
    const double start = time(nodes + 2 * e + 1);
    const double stretch = (time(nodes + 2 * e + 2) - start) / segment.duration();
    double t = 0;
    for (std::size_t k = 1; k + 1 < segment.points.size(); ++k) {
      t += segment.dts[k - 1];
      emit(path, start + stretch * t, segment.points[k]);
    }
  }
  for (temporal::VarId v = 0; v < nodes; ++v) path.node_times[problem.originalNode(v)] = time(v);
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
  const std::vector<Segment> segments = timeSegments(solved.configurations, events, limits);
  const strategy::TemporalMapping mapping =
      strategy::toTemporalNetwork(problem.graph(), options.time_quantum);
  const temporal::DtpProblem dtp =
      eventProblem(mapping, eventIndices(ticks, events), segments, options.time_quantum);
  const temporal::DtpResult result =
      temporal::solveDtp(dtp, Termination::iterationCap(options.search_node_cap));
  if (result.verdict == temporal::Verdict::kInconsistent) {
    return tickTiming(solved, "the velocity and acceleration limits leave no time assignment (" +
                                  describeConflict(mapping, dtp, result.conflict) + ")");
  }
  if (result.verdict != temporal::Verdict::kConsistent) {
    return tickTiming(solved, "the event timing stayed undecided within " +
                                  std::to_string(options.search_node_cap) + " search nodes");
  }
  TimedPath timed =
      emitPath(problem, solved, events, segments, result.assignment, options.time_quantum);
  if (const std::string broken = brokenVelocityConstraint(problem, timed); !broken.empty()) {
    return tickTiming(solved, "re-timing breaks a velocity constraint (" + broken + ")");
  }
  return {std::move(timed), true, {}};
}

}  // namespace stratagem::planning
