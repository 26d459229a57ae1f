#include "stratagem/demos/human_timing.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "stratagem/core/error.h"

namespace stratagem::demos {
namespace {

/// Peak speed of the minimum-jerk profile over its mean speed: s'(1/2) = 15/8.
constexpr double kMinimumJerkPeak = 1.875;
/// The blending weights of the drawn timing, tried in turn (the last is the plan's).
constexpr double kBlendWeights[] = {1.0, 0.75, 0.5, 0.25, 0.0};

/// The distinct ticks where the path's nodes sit, with its first and last ticks, increasing.
std::vector<Tick> eventTicks(const planning::Plan& plan) {
  std::set<Tick> ticks{0, static_cast<Tick>(plan.configurations.size()) - 1};
  for (const auto& [node, tick] : plan.node_ticks) ticks.insert(tick);
  return {ticks.begin(), ticks.end()};
}

/// The speed of the minimum-jerk profile, ds/du = 30 u^2 (1 - u)^2.
double minimumJerkSpeed(double u) { return 30 * u * u * (1 - u) * (1 - u); }

/// The u in [0, 1] with minimumJerk(u) = s (bisection; the profile increases strictly).
double inverseMinimumJerk(double s) {
  double lo = 0, hi = 1;
  for (int i = 0; i < 60; ++i) {
    const double mid = (lo + hi) / 2;
    (minimumJerk(mid) < s ? lo : hi) = mid;
  }
  return (lo + hi) / 2;
}

/// The highest profile speed over [u_a, u_b] (it peaks at u = 1/2).
double peakSpeedOver(double u_a, double u_b) {
  if (u_a <= 0.5 && 0.5 <= u_b) return kMinimumJerkPeak;
  return std::max(minimumJerkSpeed(u_a), minimumJerkSpeed(u_b));
}

/// The shortest minimum-jerk duration T of ticks [from, to] of the path (length L) within the
/// velocity limits v: joint j moves at |dq_j| / |dq| (L / T) s'(u) on a piece dq, so T is the
/// largest |dq_j| / (|dq| v_j) L s'(u) over the pieces, joints j and the u the piece spans.
double fastestDuration(const std::vector<Eigen::VectorXd>& path, const std::vector<double>& length,
                       Tick from, Tick to, const Eigen::VectorXd& velocity_limits) {
  const double total = length[to] - length[from];
  double fastest = 0;
  double u_a = 0;
  for (Tick k = from; k < to; ++k) {
    const double norm = length[k + 1] - length[k];
    if (norm == 0) continue;
    const double u_b = inverseMinimumJerk((length[k + 1] - length[from]) / total);
    const Eigen::VectorXd step = path[k + 1] - path[k];
    const double per_length = (step.cwiseAbs().array() / velocity_limits.array()).maxCoeff() / norm;
    fastest = std::max(fastest, per_length * total * peakSpeedOver(u_a, u_b));
    u_a = u_b;
  }
  return fastest;
}

/// Durations of one timing of the events: segment i joins events i-1 and i (index 0 unused);
/// pause[i] is the still time at event i (the rests at the start and the end included).
struct EventTiming {
  std::vector<double> segment;
  std::vector<double> pause;

  EventTiming blended(const EventTiming& other, double weight) const {
    EventTiming mix = *this;
    for (std::size_t i = 0; i < segment.size(); ++i) {
      mix.segment[i] = weight * segment[i] + (1 - weight) * other.segment[i];
      mix.pause[i] = weight * pause[i] + (1 - weight) * other.pause[i];
    }
    return mix;
  }
};

/// Arrival, node time and departure of every event under a timing.
struct EventClock {
  std::vector<double> arrive, node, depart;
};

EventClock clockOf(const EventTiming& timing, double sample_period) {
  const std::size_t n = timing.segment.size();
  EventClock clock{std::vector<double>(n), std::vector<double>(n), std::vector<double>(n)};
  clock.depart[0] = timing.pause[0];
  for (std::size_t i = 1; i < n; ++i) {
    clock.arrive[i] = clock.depart[i - 1] + timing.segment[i];
    clock.node[i] = clock.arrive[i] + timing.pause[i] / 2;
    clock.depart[i] = clock.arrive[i] + timing.pause[i];
  }
  // the target sits at the end of the final rest, stretched onto the sample grid
  const double end = std::ceil(clock.depart[n - 1] / sample_period - 1e-6) * sample_period;
  clock.node[n - 1] = std::max(end, clock.arrive[n - 1]);
  clock.depart[n - 1] = clock.node[n - 1];
  return clock;
}

std::map<std::string, double> nodeTimes(const planning::Plan& plan, const std::vector<Tick>& events,
                                        const EventClock& clock) {
  std::map<std::string, double> times;
  for (const auto& [node, tick] : plan.node_ticks) {
    const auto event = std::lower_bound(events.begin(), events.end(), tick) - events.begin();
    times[node] = clock.node[event];
  }
  return times;
}

bool withinUnion(const TimeUnion& allowed, double value, double tolerance) {
  return std::any_of(allowed.intervals().begin(), allowed.intervals().end(),
                     [&](const Interval<double>& i) {
                       return i.lo - tolerance <= value && value <= i.hi + tolerance;
                     });
}

/// The configuration on the path at arc length `s` (between ticks from and to).
Eigen::VectorXd pointAt(const std::vector<Eigen::VectorXd>& path, const std::vector<double>& length,
                        Tick from, Tick to, double s) {
  const auto first = length.begin() + from, last = length.begin() + to;
  const auto above = std::upper_bound(first, last + 1, s);
  if (above == last + 1) return path[to];
  const auto k = (above - length.begin()) - 1;
  const double u = (s - length[k]) / (length[k + 1] - length[k]);
  return path[k] + u * (path[k + 1] - path[k]);
}

/// The plan's own timing (proven to keep the strategy): its ticks, linearly between them,
/// sampled every `period` seconds up to the last tick.
HumanMotion planTimedMotion(const planning::Plan& plan, const std::vector<Tick>& events,
                            double period) {
  HumanMotion motion;
  motion.human_share = 0;
  for (const auto& [node, tick] : plan.node_ticks)
    motion.node_times[node] = static_cast<double>(tick) * plan.tick_seconds;
  const auto last = static_cast<double>(events.back());
  for (const double t : sampleTimes(last * plan.tick_seconds, period)) {
    const double tick = std::min(t / plan.tick_seconds, last);
    const auto below = static_cast<std::size_t>(std::floor(tick));
    const std::size_t above = std::min(below + 1, plan.configurations.size() - 1);
    const double u = tick - static_cast<double>(below);
    motion.times.push_back(t);
    motion.configurations.push_back(plan.configurations[below] +
                                    u * (plan.configurations[above] - plan.configurations[below]));
  }
  return motion;
}

}  // namespace

std::vector<double> cumulativeLength(const std::vector<Eigen::VectorXd>& path) {
  std::vector<double> length(path.size(), 0.0);
  for (std::size_t k = 1; k < path.size(); ++k)
    length[k] = length[k - 1] + (path[k] - path[k - 1]).norm();
  return length;
}

std::vector<double> sampleTimes(double end, double period) {
  std::vector<double> times;
  for (long k = 0; static_cast<double>(k) * period < end - period / 2; ++k)
    times.push_back(static_cast<double>(k) * period);
  times.push_back(end);
  return times;
}

void checkTimingOptions(const TimingOptions& o) {
  auto require = [](bool ok, const char* what) {
    if (!ok) throw UsageError(std::string("timing option out of range: ") + what);
  };
  require(o.sample_rate_hz > 0 && std::isfinite(o.sample_rate_hz), "sample rate must be > 0");
  require(o.pause_min_s >= 0 && o.pause_max_s >= o.pause_min_s && std::isfinite(o.pause_max_s),
          "pauses need 0 <= min <= max");
  require(o.warp_min > 0 && o.warp_max >= o.warp_min && std::isfinite(o.warp_max),
          "time warp needs 0 < min <= max");
  require(o.peak_speed_fraction > 0 && o.peak_speed_fraction <= 1,
          "peak speed fraction must be in (0, 1]");
  require(o.min_segment_s > 0 && std::isfinite(o.min_segment_s),
          "minimum segment duration must be > 0");
}

std::vector<double> HumanMotion::keyframes() const {
  std::set<double> distinct;
  for (const auto& [node, t] : node_times) distinct.insert(t);
  return {distinct.begin(), distinct.end()};
}

double minimumJerk(double u) {
  const double x = std::clamp(u, 0.0, 1.0);
  return x * x * x * (10 + x * (-15 + 6 * x));
}

bool keepsTemporalConstraints(const strategy::StrategyGraph& strategy,
                              const std::map<std::string, double>& node_times, double tolerance_s) {
  auto timeOf = [&](const std::string& id) {
    const auto found = node_times.find(id);
    if (found == node_times.end()) throw UsageError("keepsTemporalConstraints: no time of " + id);
    return found->second;
  };
  for (const auto& node : strategy.nodes) {
    if (node.window && !withinUnion(*node.window, timeOf(node.id), tolerance_s)) return false;
  }
  for (const auto& arc : strategy.arcs) {
    if (!withinUnion(arc.duration, timeOf(arc.to) - timeOf(arc.from), tolerance_s)) return false;
  }
  return true;
}

HumanMotion humanLikeMotion(const robot::RobotModel& robot, const strategy::StrategyGraph& expanded,
                            const planning::Plan& plan, const TimingOptions& options, Rng& rng) {
  if (!plan.solved()) throw UsageError("humanLikeMotion: the plan is not solved");
  checkTimingOptions(options);
  const auto& path = plan.configurations;
  const std::vector<Tick> events = eventTicks(plan);
  const std::vector<double> length = cumulativeLength(path);
  const std::size_t n = events.size();

  EventTiming human{std::vector<double>(n, 0.0), std::vector<double>(n, 0.0)};
  EventTiming planned = human;
  std::vector<double> fastest(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) {
    human.pause[i] = rng.uniform(options.pause_min_s, options.pause_max_s);
    if (i == 0) continue;
    planned.segment[i] = static_cast<double>(events[i] - events[i - 1]) * plan.tick_seconds;
    const double warp = rng.uniform(options.warp_min, options.warp_max);
    const bool moves = length[events[i]] != length[events[i - 1]];
    if (moves)
      fastest[i] = fastestDuration(path, length, events[i - 1], events[i], robot.velocityLimits());
    const double natural =
        moves ? std::max(options.min_segment_s, fastest[i] / options.peak_speed_fraction) : 0.0;
    const double base = std::max(natural, planned.segment[i] / options.warp_min);
    human.segment[i] = std::max(fastest[i], base * warp);
  }

  const double period = 1.0 / options.sample_rate_hz;
  HumanMotion motion;
  EventClock clock;
  EventTiming timing;
  bool kept = false;
  for (const double weight : kBlendWeights) {
    timing = human.blended(planned, weight);
    for (std::size_t i = 1; i < n; ++i) timing.segment[i] = std::max(timing.segment[i], fastest[i]);
    clock = clockOf(timing, period);
    motion.node_times = nodeTimes(plan, events, clock);
    motion.human_share = weight;
    kept = keepsTemporalConstraints(expanded, motion.node_times);
    if (kept) break;
  }
  if (!kept) return planTimedMotion(plan, events, period);

  const double end = clock.node[n - 1];
  std::size_t event = 1;
  for (const double t : sampleTimes(end, period)) {
    while (event + 1 < n && t > clock.depart[event]) ++event;
    motion.times.push_back(t);
    if (t <= clock.depart[event - 1]) {
      motion.configurations.push_back(path[events[event - 1]]);
    } else if (t >= clock.arrive[event]) {
      motion.configurations.push_back(path[events[event]]);
    } else {
      const double u = (t - clock.depart[event - 1]) / timing.segment[event];
      const double s = length[events[event - 1]] +
                       minimumJerk(u) * (length[events[event]] - length[events[event - 1]]);
      motion.configurations.push_back(pointAt(path, length, events[event - 1], events[event], s));
    }
  }
  return motion;
}

}  // namespace stratagem::demos
