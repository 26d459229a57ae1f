// The smooth reference: through every planned point at its time, no overshoot between points,
// holds kept exactly, velocity continuous, at rest beyond the ends; bad paths refused.
#include "stratagem/execution/reference_trajectory.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stratagem/core/error.h"

namespace stratagem::execution {
namespace {

/// Two joints: the first accelerates, holds, comes back; the second holds throughout but for a
/// late move.
planning::TimedPath samplePath() {
  planning::TimedPath path;
  const double times[] = {0, 0.1, 0.2, 0.3, 0.5, 0.9, 1.0, 1.2};
  const double first[] = {0, 0.01, 0.05, 0.12, 0.12, 0.12, 0.05, 0};
  const double second[] = {0.3, 0.3, 0.3, 0.3, 0.3, 0.3, 0.4, 0.45};
  for (int k = 0; k < 8; ++k) {
    path.times.push_back(times[k]);
    path.configurations.push_back(Eigen::Vector2d(first[k], second[k]));
  }
  return path;
}

TEST(ReferenceTrajectory, PassesThroughEveryPointAtItsTime) {
  const planning::TimedPath path = samplePath();
  const ReferenceTrajectory reference(path);
  ReferenceState at(2);
  for (std::size_t k = 0; k < path.times.size(); ++k) {
    reference.evaluate(path.times[k], at);
    EXPECT_NEAR((at.q - path.configurations[k]).norm(), 0, 1e-12) << "point " << k;
  }
}

TEST(ReferenceTrajectory, NeverOvershootsAndKeepsHoldsExactly) {
  const planning::TimedPath path = samplePath();
  const ReferenceTrajectory reference(path);
  ReferenceState at(2);
  for (double t = 0; t <= 1.2; t += 0.001) {
    reference.evaluate(t, at);
    EXPECT_GE(at.q[0], -1e-12) << t;
    EXPECT_LE(at.q[0], 0.12 + 1e-12) << t;
    if (t >= 0.3 && t <= 0.9) {
      EXPECT_DOUBLE_EQ(at.q[0], 0.12) << "the hold, at " << t;
    }
    if (t <= 0.9) {
      EXPECT_DOUBLE_EQ(at.q[1], 0.3) << "held still, at " << t;
    }
  }
}

TEST(ReferenceTrajectory, VelocityIsContinuousAndTheDerivativesAgree) {
  const ReferenceTrajectory reference(samplePath());
  ReferenceState a(2), b(2), c(2);
  const double h = 1e-6;
  for (double t = 0.003; t < 1.19; t += 0.0137) {
    reference.evaluate(t - h, a);
    reference.evaluate(t, b);
    reference.evaluate(t + h, c);
    EXPECT_NEAR(((c.q - a.q) / (2 * h) - b.qd).norm(), 0, 1e-5) << t;
    EXPECT_NEAR(((c.qd - a.qd) / (2 * h) - b.qdd).norm(), 0, 1e-3) << t;
  }
  // across a knot the velocity does not jump
  reference.evaluate(0.2 - 1e-9, a);
  reference.evaluate(0.2 + 1e-9, c);
  EXPECT_NEAR((a.qd - c.qd).norm(), 0, 1e-6);
}

TEST(ReferenceTrajectory, AtRestBeyondItsEnds) {
  const planning::TimedPath path = samplePath();
  const ReferenceTrajectory reference(path);
  ReferenceState at(2);
  reference.evaluate(-1, at);
  EXPECT_EQ(at.q, path.configurations.front());
  EXPECT_EQ(at.qd.norm(), 0);
  reference.evaluate(5, at);
  EXPECT_EQ(at.q, path.configurations.back());
  EXPECT_EQ(at.qdd.norm(), 0);
  reference.evaluate(1e-4, at);  // leaves its first point at rest
  EXPECT_LT(at.qd.norm(), 0.01);
}

TEST(ReferenceTrajectory, RefusesABadPath) {
  planning::TimedPath path = samplePath();
  std::swap(path.times[2], path.times[3]);
  EXPECT_THROW(ReferenceTrajectory{path}, UsageError);
  EXPECT_THROW(ReferenceTrajectory{planning::TimedPath{}}, UsageError);
}

}  // namespace
}  // namespace stratagem::execution
