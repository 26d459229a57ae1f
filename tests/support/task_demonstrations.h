#pragma once
// Synthetic demonstrations of one task, for the segmenter and alignment tests: a cup carried
// by minimum-jerk moves through the same waypoints in every demonstration (moved a little per
// demonstration), at its own speed and with its own pauses, and a hand G1 that opens around
// one node. A demonstration may carry an extra mid-move stop (a pause that is no keyframe) or
// a weak keyframe (the cup does not stop there, it only slows down at a corner).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <string>
#include <vector>

#include "stratagem/core/rng.h"
#include "stratagem/learning/demonstration.h"

namespace stratagem::test {

/// The task: the cup's waypoints at the nodes and the base duration of each move.
struct SyntheticTask {
  std::vector<Eigen::Vector3d> waypoints;  ///< one per node, metres
  std::vector<double> yaws;                ///< one per node, radians
  std::vector<double> durations;           ///< one per move (nodes - 1), seconds
  int opening_node = 1;                    ///< the inner node around which G1 opens
};

/// How one demonstration performs the task.
struct DemoStyle {
  std::uint64_t seed = 1;         ///< noise, pauses and placement
  double speed = 1.0;             ///< move durations are divided by it
  double size = 1.0;              ///< the waypoints' offsets from the first are scaled by it
  double placement_m = 0.02;      ///< waypoints moved by up to this in x and y
  double pause_min_s = 0.15;      ///< pause at an inner node, least
  double pause_max_s = 0.35;      ///< pause at an inner node, most
  int extra_stop_in_move = -1;    ///< move index with a 0.3 s stop half-way (no keyframe)
  int weak_node = -1;             ///< inner node passed without stopping (speed dips by 60%)
  double noise_m = 3e-4;          ///< position noise, metres
  double sample_period_s = 0.01;  ///< 100 Hz
};

/// A random task with `nodes` nodes (>= 3): moves of 0.15-0.4 m and 0.8-1.6 s.
inline SyntheticTask randomTask(std::uint64_t seed, int nodes) {
  Rng rng(seed);
  SyntheticTask task;
  Eigen::Vector3d at(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(0.8, 1.0));
  double yaw = 0.0;
  for (int k = 0; k < nodes; ++k) {
    task.waypoints.push_back(at);
    task.yaws.push_back(yaw);
    if (k + 1 == nodes) break;
    const Eigen::Vector3d direction(rng.normal(), rng.normal(), 0.3 * rng.normal());
    at += rng.uniform(0.15, 0.4) * direction.normalized();
    yaw += rng.uniform(-0.7, 0.7);
    task.durations.push_back(rng.uniform(0.8, 1.6));
  }
  task.opening_node = nodes / 2;
  return task;
}

namespace detail {

/// Minimum-jerk progress at tau in [0, 1].
inline double minimumJerk(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
}

/// One timed piece of the cup's motion: from one pose to another along a polyline through
/// `via` (reached at progress 0.5), the speed at mid-piece reduced by `dip`.
struct Piece {
  double t0, t1;
  Eigen::Vector3d from, via, to;
  double yaw_from, yaw_via, yaw_to;
  double dip;
};

inline double warp(double tau, double dip) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau + dip * std::sin(2 * std::numbers::pi * tau) / (2 * std::numbers::pi);
}

inline learning::PoseSample poseAt(const std::vector<Piece>& pieces, double t) {
  const Piece* piece = &pieces.front();
  for (const Piece& p : pieces)
    if (p.t0 <= t) piece = &p;
  const double s = minimumJerk(warp((t - piece->t0) / (piece->t1 - piece->t0), piece->dip));
  const double u = s < 0.5 ? 2 * s : 2 * s - 1;
  const Eigen::Vector3d position = s < 0.5 ? piece->from + u * (piece->via - piece->from)
                                           : piece->via + u * (piece->to - piece->via);
  const double yaw = s < 0.5 ? piece->yaw_from + u * (piece->yaw_via - piece->yaw_from)
                             : piece->yaw_via + u * (piece->yaw_to - piece->yaw_via);
  return {position, Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))};
}

/// The pieces of a demonstration and its node times (the true keyframes).
inline std::vector<Piece> timedPieces(const SyntheticTask& task, const DemoStyle& style,
                                      const std::vector<Eigen::Vector3d>& waypoints, Rng& rng,
                                      std::vector<double>& keyframes) {
  std::vector<Piece> pieces;
  double t = rng.uniform(0.2, 0.4);
  keyframes = {0.0};
  const int moves = static_cast<int>(task.durations.size());
  for (int m = 0; m < moves; ++m) {
    const Eigen::Vector3d &a = waypoints[m], &b = waypoints[m + 1];
    const double ya = task.yaws[m], yb = task.yaws[m + 1];
    const double duration = task.durations[m] / style.speed;
    if (m + 1 < moves && m + 1 == style.weak_node) {  // one piece through the corner
      const double next = task.durations[m + 1] / style.speed;
      pieces.push_back(
          {t, t + duration + next, a, b, waypoints[m + 2], ya, yb, task.yaws[m + 2], 0.6});
      keyframes.push_back(t + (duration + next) / 2);
      t += duration + next + rng.uniform(style.pause_min_s, style.pause_max_s);
      if (m + 2 < moves) keyframes.push_back(t - (t - pieces.back().t1) / 2);
      ++m;
      continue;
    }
    if (m == style.extra_stop_in_move) {  // stops half-way, then goes on
      const Eigen::Vector3d half = (a + b) / 2;
      const double yh = (ya + yb) / 2;
      pieces.push_back({t, t + duration / 2, a, (a + half) / 2, half, ya, (ya + yh) / 2, yh, 0});
      t += duration / 2 + 0.3;
      pieces.push_back({t, t + duration / 2, half, (half + b) / 2, b, yh, (yh + yb) / 2, yb, 0});
    } else {
      pieces.push_back({t, t + duration, a, (a + b) / 2, b, ya, (ya + yb) / 2, yb, 0});
    }
    const double pause = rng.uniform(style.pause_min_s, style.pause_max_s);
    if (m + 1 < moves) keyframes.push_back(pieces.back().t1 + pause / 2);
    t = pieces.back().t1 + pause;
  }
  keyframes.push_back(pieces.back().t1 + rng.uniform(0.05, 0.25));  // a short rest at the end
  return pieces;
}

}  // namespace detail

/// The scene of the synthetic demonstrations: a free cylinder "Cup".
inline robot::Scene cupScene() {
  robot::SceneObject cup;
  cup.name = "Cup";
  cup.shape.kind = robot::CollisionShape::Kind::kCylinder;
  cup.shape.size = Eigen::Vector3d(0.04, 0.1, 0);
  robot::Scene scene;
  scene.objects.push_back(cup);
  return scene;
}

/// One demonstration of `task` performed in `style`, with its true keyframes; G1 (two joints)
/// opens from 0.2 to 0.9 rad in the 0.3 s around the keyframe of the task's opening node.
inline learning::Demonstration demonstrate(const SyntheticTask& task, const DemoStyle& style,
                                           const std::string& name) {
  Rng rng(style.seed);
  std::vector<Eigen::Vector3d> waypoints = task.waypoints;
  for (Eigen::Vector3d& w : waypoints)
    w = task.waypoints.front() + style.size * (w - task.waypoints.front()) +
        Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), 0) * style.placement_m;
  std::vector<double> keyframes;
  const std::vector<detail::Piece> pieces =
      detail::timedPieces(task, style, waypoints, rng, keyframes);
  const double opening = keyframes[task.opening_node];
  learning::Demonstration demo;
  demo.name = name;
  demo.scene = cupScene();
  for (int i = 0; i * style.sample_period_s <= keyframes.back() + 1e-9; ++i) {
    const double t = i * style.sample_period_s;
    learning::PoseSample pose = detail::poseAt(pieces, t);
    pose.position += style.noise_m * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
    demo.times.push_back(t);
    demo.poses["Cup"].push_back(pose);
    const double aperture = 0.2 + 0.7 * detail::minimumJerk((t - opening + 0.15) / 0.3);
    demo.joints["G1"].push_back(Eigen::Vector2d::Constant(aperture + 0.002 * rng.normal()));
  }
  keyframes.back() = demo.times.back();
  demo.keyframes = keyframes;
  return demo;
}

/// `count` demonstrations of random tasks (3 to 5 nodes, seeds from `first`), at speeds 0.7 to
/// 1.4: training data for a segmenter.
inline std::vector<learning::Demonstration> trainingDemonstrations(std::uint64_t first, int count) {
  std::vector<learning::Demonstration> demos;
  for (int i = 0; i < count; ++i) {
    const std::uint64_t seed = first + static_cast<std::uint64_t>(i);
    DemoStyle style;
    style.seed = seed * 7919;
    style.speed = 0.7 + 0.7 * static_cast<double>(i % 5) / 4;
    demos.push_back(
        demonstrate(randomTask(seed, 4 + i % 3), style, "train_" + std::to_string(seed)));
  }
  return demos;
}

}  // namespace stratagem::test
