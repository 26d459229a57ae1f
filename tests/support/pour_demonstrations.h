#pragma once
// Pour-like demonstrations built in code (tests of strategy learning and `stratagem learn`):
// H2 places a Cup upright at a place that differs per demonstration, H1 brings a Bottle upright
// above the cup opening, tilts it by 100 degrees about its opening, erects it and brings it back;
// minimum-jerk motions, 0.5 mm position noise, true keyframes.

#include <Eigen/Geometry>
#include <cmath>
#include <random>
#include <stdexcept>
#include <string>
#include <vector>

#include "stratagem/core/pose.h"
#include "stratagem/learning/demonstration.h"

namespace stratagem::test {

using learning::Demonstration;
using learning::PoseSample;

constexpr double kDt = 0.02;
constexpr double kOpening = 0.125;  // bottle opening above the bottle's centre

/// Minimum-jerk progress s(u), u in [0, 1].
inline double minimumJerk(double u) { return u * u * u * (10 - 15 * u + 6 * u * u); }

/// A cylinder object with an `opening` feature at its top, held by `holder` unless empty.
inline robot::SceneObject sceneObject(const std::string& name, double length,
                                      const std::string& holder) {
  robot::SceneObject object;
  object.name = name;
  object.shape.kind = robot::CollisionShape::Kind::kCylinder;
  object.shape.size = Eigen::Vector3d(0.04, length, 0);
  object.features["opening"] =
      Pose{Eigen::Vector3d(0, 0, length / 2), Eigen::Vector3d::Zero()}.toIsometry();
  if (!holder.empty()) object.held_by = holder;
  return object;
}

/// A pose at p, turned by `tilt` radians about x.
inline Eigen::Isometry3d at(const Eigen::Vector3d& p, double tilt = 0) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = Eigen::AngleAxisd(tilt, Eigen::Vector3d::UnitX()).toRotationMatrix();
  pose.translation() = p;
  return pose;
}

/// A pour-like demonstration with the cup placed at `cup`, the bottle starting at `bottle`, the
/// given segment durations; its node times in `keyframes` (also its true keyframes). Grasps are
/// identities.
inline Demonstration pourDemo(const std::string& name, const Eigen::Vector3d& cup,
                              const Eigen::Vector3d& bottle, const std::vector<double>& durations,
                              std::uint32_t seed, std::vector<double>& keyframes) {
  Demonstration demo;
  demo.name = name;
  robot::SceneObject table = sceneObject("Table", 0.04, "");
  table.pose = at(Eigen::Vector3d(0.6, 0, 0.73));
  demo.scene.objects = {table, sceneObject("Cup", 0.1, "H2"), sceneObject("Bottle", 0.25, "H1")};
  const Eigen::Vector3d cup_start(0.4, -0.4, 0.9);
  const Eigen::Vector3d above = cup + Eigen::Vector3d(0, 0, 0.05 + 0.15);  // opening's place
  const auto tilted = [&](double angle) {
    // The opening stays put: the bottle's centre is the opening minus its turned z offset.
    const Eigen::Matrix3d turn = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitX()).matrix();
    return at(above - turn * Eigen::Vector3d(0, 0, kOpening), angle);
  };
  const double tilt = degToRad(100);
  // Keyframe poses: start, cup placed, above cup, tilted, erected, end.
  const std::vector<Eigen::Isometry3d> h2 = {at(cup_start), at(cup), at(cup),
                                             at(cup),       at(cup), at(cup)};
  const std::vector<Eigen::Isometry3d> h1 = {at(bottle),   at(bottle), tilted(0),
                                             tilted(tilt), tilted(0),  at(bottle)};
  std::mt19937 rng(seed);
  std::normal_distribution<double> noise(0.0, 0.0005);
  keyframes = {0.0};
  double t = 0;
  for (std::size_t k = 0; k + 1 < h1.size(); ++k) {
    const int steps = static_cast<int>(std::lround(durations[k] / kDt));
    for (int s = (k == 0 ? 0 : 1); s <= steps; ++s) {
      const double u = minimumJerk(static_cast<double>(s) / steps);
      const double time = t + s * kDt;
      demo.times.push_back(time);
      const auto blend = [&](const std::vector<Eigen::Isometry3d>& poses) {
        const Eigen::Quaterniond a(poses[k].linear()), b(poses[k + 1].linear());
        const Eigen::Vector3d p =
            poses[k].translation() + u * (poses[k + 1].translation() - poses[k].translation());
        const Eigen::Vector3d jitter(noise(rng), noise(rng), noise(rng));
        return PoseSample{p + jitter, a.slerp(u, b)};
      };
      if (k == 2 || k == 3) {
        // Tilting about the opening: interpolate the angle, not the centre.
        const double angle = (k == 2 ? u : 1 - u) * tilt;
        const Eigen::Isometry3d pose = tilted(angle);
        demo.poses["H1"].push_back(
            {pose.translation() + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)),
             Eigen::Quaterniond(pose.linear())});
      } else {
        demo.poses["H1"].push_back(blend(h1));
      }
      demo.poses["H2"].push_back(blend(h2));
      // The fixed table is recorded too, with sensor noise.
      demo.poses["Table"].push_back(
          {table.pose.translation() + Eigen::Vector3d(noise(rng), noise(rng), noise(rng)),
           Eigen::Quaterniond::Identity()});
    }
    t += steps * kDt;
    keyframes.push_back(t);
  }
  demo.keyframes = keyframes;
  return demo;
}

/// Demonstrations and their node times.
struct Demos {
  std::vector<Demonstration> demos;
  std::vector<std::vector<double>> keyframes;
};

/// n (1 to 6) pour-like demonstrations, the cup placed at other places, other speeds.
inline Demos pourDemos(int n) {
  const std::vector<Eigen::Vector3d> cups = {{0.55, -0.1, 0.95},  {0.62, 0.05, 0.98},
                                             {0.5, 0.12, 0.93},   {0.58, -0.02, 1.0},
                                             {0.52, -0.05, 0.97}, {0.6, 0.1, 0.94}};
  const std::vector<Eigen::Vector3d> bottles = {{0.3, 0.35, 1.0},   {0.35, 0.4, 1.05},
                                                {0.28, 0.3, 0.98},  {0.32, 0.38, 1.02},
                                                {0.34, 0.32, 0.99}, {0.29, 0.42, 1.03}};
  if (n < 1 || n > static_cast<int>(cups.size()))
    throw std::invalid_argument("pourDemos: n must lie in [1, 6]");
  Demos out;
  for (int d = 0; d < n; ++d) {
    const double pace = 1.0 + 0.15 * d;
    std::vector<double> keyframes;
    out.demos.push_back(pourDemo("pour_" + std::to_string(d + 1), cups[d], bottles[d],
                                 {2 * pace, 2.5 * pace, 2 * pace, 2 * pace, 2.5 * pace},
                                 static_cast<std::uint32_t>(d + 1), keyframes));
    out.keyframes.push_back(keyframes);
  }
  return out;
}

}  // namespace stratagem::test
