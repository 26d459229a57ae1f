#include "stratagem/learning/smoothing.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stratagem/core/error.h"
#include "stratagem/core/rng.h"

namespace stratagem::learning {
namespace {

constexpr double kDt = 0.01;
constexpr int kSamples = 201;  // 2 s at 100 Hz

/// A cup moving at 0.1 m/s along x and turning at 0.5 rad/s about z, a hand G1 closing at
/// 0.2 rad/s and a force rising at 1 N/s, with `noise` times (1 mm, 0.01 rad, 0.01 rad, 0.1 N)
/// of Gaussian noise; every other orientation sample written as -q (the same rotation).
Demonstration movingCup(double noise, std::uint64_t seed = 3) {
  Rng rng(seed);
  Demonstration demo;
  demo.name = "moving_cup";
  for (int i = 0; i < kSamples; ++i) {
    const double t = i * kDt;
    demo.times.push_back(t);
    PoseSample pose;
    pose.position = Eigen::Vector3d(0.1 * t, 0, 0) +
                    noise * 1e-3 * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
    const Eigen::Vector3d tilt = noise * 0.01 * Eigen::Vector3d(rng.normal(), rng.normal(), 0);
    pose.orientation = Eigen::AngleAxisd(0.5 * t, Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(tilt.norm(), tilt.norm() > 0 ? tilt.normalized()
                                                                      : Eigen::Vector3d::UnitX());
    if (i % 2 == 1) pose.orientation.coeffs() *= -1;
    demo.poses["Cup"].push_back(pose);
    demo.joints["G1"].push_back(
        Eigen::VectorXd::Constant(2, 0.2 * t + noise * 0.01 * rng.normal()));
    demo.forces["F1"].push_back(Eigen::Vector3d(0, 0, t + noise * 0.1 * rng.normal()));
  }
  return demo;
}

TEST(SmoothingTest, KeepsMotionThatIsLinearOverTheWindow) {
  const Demonstration demo = movingCup(0);
  const Demonstration smoothed = smoothedDemonstration(demo, 0.05);
  ASSERT_EQ(smoothed.times, demo.times);
  for (int i = 5; i + 5 < kSamples; ++i) {
    EXPECT_NEAR((smoothed.poses.at("Cup")[i].position - demo.poses.at("Cup")[i].position).norm(), 0,
                1e-12);
    EXPECT_NEAR(smoothed.poses.at("Cup")[i].orientation.angularDistance(
                    demo.poses.at("Cup")[i].orientation),
                0, 1e-6);  // the mean of rotations about one axis: the middle one, to O(angle^2)
    EXPECT_NEAR((smoothed.joints.at("G1")[i] - demo.joints.at("G1")[i]).norm(), 0, 1e-12);
    EXPECT_NEAR((smoothed.forces.at("F1")[i] - demo.forces.at("F1")[i]).norm(), 0, 1e-12);
  }
  // at the ends the window is cut: the first sample averages itself and the 5 after it
  EXPECT_NEAR(smoothed.poses.at("Cup")[0].position.x(), 0.1 * 2.5 * kDt, 1e-12);
}

TEST(SmoothingTest, CutsNoiseByTheSquareRootOfTheSamplesAveraged) {
  const Demonstration clean = movingCup(0), noisy = movingCup(1);
  const Demonstration smoothed = smoothedDemonstration(noisy, 0.05);  // 11 samples
  double raw = 0, filtered = 0, raw_angle = 0, filtered_angle = 0;
  for (int i = 5; i + 5 < kSamples; ++i) {
    const auto& truth = clean.poses.at("Cup")[i];
    raw += (noisy.poses.at("Cup")[i].position - truth.position).squaredNorm();
    filtered += (smoothed.poses.at("Cup")[i].position - truth.position).squaredNorm();
    raw_angle +=
        std::pow(noisy.poses.at("Cup")[i].orientation.angularDistance(truth.orientation), 2);
    filtered_angle +=
        std::pow(smoothed.poses.at("Cup")[i].orientation.angularDistance(truth.orientation), 2);
  }
  EXPECT_LT(std::sqrt(filtered / raw), 1 / 2.5);  // sqrt(11) = 3.3 expected
  EXPECT_LT(std::sqrt(filtered_angle / raw_angle), 1 / 2.5);
}

TEST(SmoothingTest, ZeroHalfWindowKeepsTheDemonstrationAndANegativeOneIsRefused) {
  const Demonstration demo = movingCup(1);
  const Demonstration same = smoothedDemonstration(demo, 0);
  for (int i = 0; i < kSamples; ++i)
    EXPECT_EQ(same.poses.at("Cup")[i].position, demo.poses.at("Cup")[i].position);
  EXPECT_THROW(smoothedDemonstration(demo, -0.01), UsageError);
  EXPECT_THROW(smoothedDemonstration(demo, std::nan("")), UsageError);
}

}  // namespace
}  // namespace stratagem::learning
