#pragma once
// Pour-like demonstrations into a cup that stands on the table (tests of transfer by object
// frames), built in code, not by demo-gen: the Cup is a fixed scene object, not held and without
// pose channels, placed elsewhere in each demonstration (up to 30 cm apart); H1 holds a Bottle
// grasped with another turn about the bottle's own axis each time, brings it upright above the
// cup opening, tilts it by 100 degrees about its opening, erects it and brings it back.
// Minimum-jerk motions, 0.5 mm position noise, 50 Hz, true keyframes.

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "pour_demonstrations.h"

namespace stratagem::test {

/// A standing-cup pour: the cup at `cup` (its centre; 10 cm tall), the bottle starting at
/// `bottle` and grasped turned by `grasp_turn` radians about its own z axis; segment durations
/// `durations` (4). Its node times are its true keyframes.
inline Demonstration standingPourDemo(const std::string& name, const Eigen::Vector3d& cup,
                                      const Eigen::Vector3d& bottle, double grasp_turn,
                                      const std::vector<double>& durations, std::uint32_t seed) {
  Demonstration demo;
  demo.name = name;
  robot::SceneObject table = sceneObject("Table", 0.04, "");
  table.pose = at(Eigen::Vector3d(0.6, 0, 0.73));
  robot::SceneObject standing = sceneObject("Cup", 0.1, "");
  standing.pose = at(cup);
  robot::SceneObject held = sceneObject("Bottle", 0.25, "H1");
  held.grasp = Eigen::Isometry3d(Eigen::AngleAxisd(grasp_turn, Eigen::Vector3d::UnitZ()));
  demo.scene.objects = {table, standing, held};
  const Eigen::Vector3d above = cup + Eigen::Vector3d(0, 0, 0.05 + 0.20);  // opening's place
  const auto tilted = [&](double angle) {
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()).matrix();
    return at(above - turn * Eigen::Vector3d(0, 0, kOpening), angle);
  };
  const double tilt = degToRad(100);
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.0005);
  // The hand's motion is the same whatever the grasp; the bottle sits turned in it. The
  // bottle's pose (turned about its own axis): start, above the cup, tilted, erected, back.
  const Eigen::Isometry3d turned(Eigen::AngleAxisd(grasp_turn, Eigen::Vector3d::UnitZ()));
  const auto bottleAt = [&](std::size_t k, double u) -> Eigen::Isometry3d {
    if (k == 1) return tilted(u * tilt) * turned;
    if (k == 2) return tilted((1 - u) * tilt) * turned;
    const Eigen::Vector3d from = k == 0 ? bottle : tilted(0).translation();
    const Eigen::Vector3d to = k == 0 ? tilted(0).translation() : bottle;
    return at(from + u * (to - from)) * turned;
  };
  std::vector<double> keyframes{0.0};
  double t = 0;
  for (std::size_t k = 0; k < durations.size(); ++k) {
    const int steps = static_cast<int>(std::lround(durations[k] / kDt));
    for (int s = (k == 0 ? 0 : 1); s <= steps; ++s) {
      demo.times.push_back(t + s * kDt);
      const Eigen::Isometry3d tcp =
          bottleAt(k, minimumJerk(static_cast<double>(s) / steps)) * held.grasp.inverse();
      demo.poses["H1"].push_back(
          {tcp.translation() + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)),
           Eigen::Quaterniond(tcp.linear())});
    }
    t += steps * kDt;
    keyframes.push_back(t);
  }
  demo.keyframes = keyframes;
  return demo;
}

/// n (1 to 6) standing-cup pours of set 0 or 1 (other cup places, bottle starts and grasp
/// turns), at other paces.
inline std::vector<Demonstration> standingPourDemos(int n, int set = 0) {
  const std::vector<Eigen::Vector3d> cups[] = {{{0.45, -0.10, 0.80},
                                                {0.62, 0.12, 0.80},
                                                {0.50, 0.16, 0.80},
                                                {0.66, -0.08, 0.80},
                                                {0.55, 0.02, 0.80},
                                                {0.42, 0.08, 0.80}},
                                               {{0.58, -0.14, 0.80},
                                                {0.47, 0.00, 0.80},
                                                {0.64, 0.05, 0.80},
                                                {0.52, -0.04, 0.80},
                                                {0.44, 0.14, 0.80},
                                                {0.60, 0.18, 0.80}}};
  const std::vector<double> turns[] = {{0.0, 1.2, -1.9, 2.8, 0.6, -1.0},
                                       {-2.5, 0.3, 1.7, -0.7, 2.2, -1.4}};
  if (n < 1 || n > 6 || set < 0 || set > 1)
    throw std::invalid_argument("standingPourDemos: n in [1, 6], set 0 or 1");
  std::vector<Demonstration> demos;
  for (int d = 0; d < n; ++d) {
    const double pace = 1.0 + 0.12 * d + 0.05 * set;
    const Eigen::Vector3d bottle(0.32 + 0.02 * d, 0.38 - 0.015 * d, 1.0 + 0.01 * set);
    demos.push_back(standingPourDemo(
        "standing_" + std::to_string(set) + "_" + std::to_string(d + 1),
        cups[set][static_cast<std::size_t>(d)], bottle, turns[set][static_cast<std::size_t>(d)],
        {2.5 * pace, 2 * pace, 2 * pace, 2.5 * pace},
        static_cast<std::uint32_t>(10 * set + d + 1)));
  }
  return demos;
}

}  // namespace stratagem::test
