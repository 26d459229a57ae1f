#include "stratagem/learning/rosenbrock.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <limits>

#include <Eigen/QR>

#include "stratagem/core/error.h"
#include "stratagem/core/rng.h"

namespace stratagem::learning {
namespace {

Eigen::VectorXd vec(std::initializer_list<double> values) {
  Eigen::VectorXd v(static_cast<Eigen::Index>(values.size()));
  Eigen::Index i = 0;
  for (const double x : values) v[i++] = x;
  return v;
}

double banana(const Eigen::VectorXd& x) {
  return 100 * std::pow(x[1] - x[0] * x[0], 2) + std::pow(1 - x[0], 2);
}

TEST(RosenbrockTest, FindsTheMinimumOfTheBananaFunction) {
  const RosenbrockResult result = minimizeRosenbrock(banana, vec({-1.2, 1.0}), vec({0.1, 0.1}));
  EXPECT_EQ(result.stop, StopReason::kNone);
  EXPECT_NEAR(result.x[0], 1.0, 1e-5);
  EXPECT_NEAR(result.x[1], 1.0, 1e-5);
  EXPECT_LT(result.value, 1e-10);
  EXPECT_GT(result.stages, 5);  // the valley is followed by rotating the directions
  EXPECT_LT(result.evaluations, RosenbrockOptions().max_evaluations);
}

TEST(RosenbrockTest, FindsTheCentreOfARotatedIllConditionedQuadratic) {
  // f = (x - c)^T A (x - c) with eigenvalues 1 ... 1000 along rotated axes.
  Rng rng(3);
  Eigen::Matrix4d random;
  for (double& entry : random.reshaped()) entry = rng.normal();
  const Eigen::Matrix4d q = random.householderQr().householderQ() * Eigen::Matrix4d::Identity();
  const Eigen::Matrix4d a = q * Eigen::Vector4d(1, 10, 100, 1000).asDiagonal() * q.transpose();
  const Eigen::Vector4d c(0.3, -2.0, 5.0, 1.5);
  const auto f = [&](const Eigen::VectorXd& x) {
    const Eigen::Vector4d d = Eigen::Vector4d(x) - c;
    return d.dot(a * d);
  };
  const RosenbrockResult result =
      minimizeRosenbrock(f, Eigen::VectorXd::Zero(4), Eigen::VectorXd::Constant(4, 0.5));
  EXPECT_EQ(result.stop, StopReason::kNone);
  EXPECT_LT((result.x - Eigen::VectorXd(c)).norm(), 1e-6);
  EXPECT_LT(result.value, 1e-12);
}

TEST(RosenbrockTest, MinimisesInOneDimension) {
  const auto f = [](const Eigen::VectorXd& x) { return std::pow(x[0] - 3, 2) + 1; };
  const RosenbrockResult result = minimizeRosenbrock(f, vec({-10}), vec({1}));
  EXPECT_EQ(result.stop, StopReason::kNone);
  EXPECT_NEAR(result.x[0], 3.0, 1e-8);
  EXPECT_NEAR(result.value, 1.0, 1e-15);
}

TEST(RosenbrockTest, ConvergesOnAPlateau) {
  // Equal values are failures, so the steps shrink and the run ends where it started.
  const auto flat = [](const Eigen::VectorXd&) { return 2.0; };
  const RosenbrockResult result = minimizeRosenbrock(flat, vec({1, 2}), vec({0.1, 0.1}));
  EXPECT_EQ(result.stop, StopReason::kNone);
  EXPECT_EQ(result.x, vec({1, 2}));
  EXPECT_LT(result.evaluations, 200u);
}

TEST(RosenbrockTest, NeverLeavesTheFeasibleSet) {
  // +inf outside the unit disc; the minimum of the quadratic lies outside it, at (2, 0).
  const auto f = [](const Eigen::VectorXd& x) {
    if (x.norm() > 1) return std::numeric_limits<double>::infinity();
    return std::pow(x[0] - 2, 2) + x[1] * x[1];
  };
  const RosenbrockResult result = minimizeRosenbrock(f, vec({0, 0.5}), vec({0.2, 0.2}));
  EXPECT_LE(result.x.norm(), 1.0);
  EXPECT_NEAR(result.x[0], 1.0, 1e-4);
}

TEST(RosenbrockTest, StopsAtTheEvaluationCap) {
  RosenbrockOptions options;
  options.max_evaluations = 25;
  const RosenbrockResult result =
      minimizeRosenbrock(banana, vec({-1.2, 1.0}), vec({0.1, 0.1}), options);
  EXPECT_EQ(result.stop, StopReason::kIterationCap);
  EXPECT_EQ(result.evaluations, 25u);
  EXPECT_LE(result.value, banana(vec({-1.2, 1.0})));
}

TEST(RosenbrockTest, StopsWhenCancelled) {
  const std::atomic<bool> cancel{true};
  const RosenbrockResult result = minimizeRosenbrock(banana, vec({-1.2, 1.0}), vec({0.1, 0.1}), {},
                                                     Termination().withCancelFlag(&cancel));
  EXPECT_EQ(result.stop, StopReason::kCancelled);
  EXPECT_EQ(result.evaluations, 1u);
  EXPECT_EQ(result.x, vec({-1.2, 1.0}));
}

TEST(RosenbrockTest, IsDeterministic) {
  const RosenbrockResult a = minimizeRosenbrock(banana, vec({-1.2, 1.0}), vec({0.1, 0.1}));
  const RosenbrockResult b = minimizeRosenbrock(banana, vec({-1.2, 1.0}), vec({0.1, 0.1}));
  EXPECT_EQ(a.x, b.x);
  EXPECT_EQ(a.evaluations, b.evaluations);
}

TEST(RosenbrockTest, RefusesBadArguments) {
  const auto f = [](const Eigen::VectorXd&) { return 0.0; };
  EXPECT_THROW(minimizeRosenbrock(f, Eigen::VectorXd(), Eigen::VectorXd()), UsageError);
  EXPECT_THROW(minimizeRosenbrock(f, vec({0, 0}), vec({1})), UsageError);
  EXPECT_THROW(minimizeRosenbrock(f, vec({0, 0}), vec({1, 0})), UsageError);
  RosenbrockOptions options;
  options.contraction = 1.5;
  EXPECT_THROW(minimizeRosenbrock(f, vec({0}), vec({1}), options), UsageError);
}

}  // namespace
}  // namespace stratagem::learning
