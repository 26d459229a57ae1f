#pragma once
/// @file Human-like timing of a planned path: the planner's geometric path kept, each segment
/// between two consecutive node times re-timed by a minimum-jerk profile along it (speed zero
/// at the nodes, smooth in between, so the speed minima mark the keyframes), segment durations
/// drawn around a natural duration (time warping), a brief pause at each inner node and a rest
/// at both ends, sampled at a fixed rate.

#include <Eigen/Core>
#include <map>
#include <string>
#include <vector>

#include "stratagem/core/rng.h"
#include "stratagem/planning/planner.h"
#include "stratagem/robot/robot_model.h"
#include "stratagem/strategy/strategy_graph.h"

namespace stratagem::demos {

/// How a planned path is re-timed.
struct TimingOptions {
  double sample_rate_hz = 100;  ///< samples per second, > 0 (motion capture rate)
  double pause_min_s = 0.1;     ///< shortest pause at an inner node and rest at either end, >= 0
  double pause_max_s = 0.5;     ///< longest pause, >= pause_min_s
  /// Time warping: each segment's duration is its natural duration times a factor drawn
  /// uniformly in [warp_min, warp_max] (0 < warp_min <= warp_max).
  double warp_min = 0.8;
  double warp_max = 1.25;  ///< see warp_min
  /// The natural duration of a segment makes its fastest joint peak at this fraction of its
  /// URDF velocity limit, in (0, 1] (people move well below a robot's limits).
  double peak_speed_fraction = 0.4;
  /// The natural duration of a segment that moves is at least this long, seconds (> 0).
  double min_segment_s = 0.6;
};

/// Arc length of a joint-space path from its first point to each point (0 first).
std::vector<double> cumulativeLength(const std::vector<Eigen::VectorXd>& path);

/// Sample times 0, period, 2 period, ... and `end` last (end >= 0, period > 0): a regular
/// sample closer to the end than half a period is left out, so that no two times are equal
/// or a hair apart (and written as one).
std::vector<double> sampleTimes(double end, double period);

/// Throws UsageError naming the option when one is out of range.
void checkTimingOptions(const TimingOptions& options);

/// A re-timed path, before any sensor noise.
struct HumanMotion {
  std::vector<double> times;                    ///< sample times, seconds, from 0, increasing
  std::vector<Eigen::VectorXd> configurations;  ///< the configuration at each sample time
  std::map<std::string, double> node_times;     ///< node id -> its time, seconds
  /// How much of the drawn human timing was kept: 1 when all of it; less when the strategy's
  /// windows and durations required blending towards the plan's own timing (0: the plan's
  /// segment durations, or the plan's tick timing itself when no blend kept them).
  double human_share = 1;
  /// The distinct node times in increasing order: the true keyframes.
  std::vector<double> keyframes() const;
};

/// The minimum-jerk time scaling s(u) = 10u^3 - 15u^4 + 6u^5 of u in [0, 1] (clamped).
double minimumJerk(double u);

/// `plan` (solved, for `expanded` on `robot`) re-timed as the file comment says. Events are
/// the distinct node ticks (and the path's first and last ticks); segment i joins events i-1
/// and i along the path's ticks (a piecewise-linear joint-space path, length L_i in the
/// Euclidean joint-space norm). Its fastest duration F_i is the shortest in which the
/// minimum-jerk profile keeps every joint within its URDF velocity limit (on each piece of the
/// path, with the profile's peak speed over that piece); its natural duration is
/// max(min_segment_s, F_i / peak_speed_fraction), and 0 for a segment that does not move; but
/// at least the plan's duration of the segment over warp_min (the plan keeps the lower bounds
/// of the strategy's durations, and so does a timing whose every segment lasts as long as the
/// plan's or longer). Its duration T_i is the natural one times a drawn warp, never below F_i.
/// Pauses at inner events and rests after the start and before the end are drawn in [pause_min_s,
/// pause_max_s]; an inner node's time is the middle of its pause, the start node's 0, the target's
/// the end of the final rest, which is stretched onto the sample grid. When those node times break
/// a window or duration of `expanded`, every drawn duration, pause and rest is blended towards the
/// plan's timing (the plan's segment durations, no pauses) with weights 0.75, 0.5, 0.25 and 0 until
/// they keep them, no segment shorter than F_i. When none does, the motion is the plan's own
/// timing (proven to keep them): its ticks, linearly in between, human_share 0 and no pauses.
/// Otherwise, between a pause's end and the next arrival the
/// configuration follows the path at arc length L_i s((t - departure) / T_i); it holds still
/// otherwise. Throws UsageError when the plan is not solved or options are out of range.
HumanMotion humanLikeMotion(const robot::RobotModel& robot, const strategy::StrategyGraph& expanded,
                            const planning::Plan& plan, const TimingOptions& options, Rng& rng);

/// Whether the node times keep every window and duration of `strategy`, with `tolerance_s`
/// of slack. Pre-condition: every node has a time (UsageError otherwise).
bool keepsTemporalConstraints(const strategy::StrategyGraph& strategy,
                              const std::map<std::string, double>& node_times,
                              double tolerance_s = 1e-9);

}  // namespace stratagem::demos
