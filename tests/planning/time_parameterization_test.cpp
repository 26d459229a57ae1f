#include "stratagem/planning/time_parameterization.h"

#include <gtest/gtest.h>

#include "hand_made_plan.h"
#include "planning_support.h"
#include "stratagem/core/error.h"
#include "stratagem/planning/shortcut.h"
#include "stratagem/robot/frames.h"
#include "stratagem/robot/kinematics.h"

namespace stratagem::planning {
namespace {

using test::PlanningData;

/// Per configuration index, the largest |velocity| / limit over the path's segments.
double worstVelocityRatio(const TimedPath& path, const Eigen::VectorXd& limits) {
  double worst = 0;
  for (std::size_t k = 0; k + 1 < path.times.size(); ++k) {
    const Eigen::VectorXd v =
        (path.configurations[k + 1] - path.configurations[k]) / (path.times[k + 1] - path.times[k]);
    worst = std::max(worst, (v.array().abs() / limits.array()).maxCoeff());
  }
  return worst;
}

/// The largest |acceleration| / limit by finite differences at the path's points (at rest
/// before the first and after the last): the change of velocity between the segments around a
/// point over half their summed duration.
double worstAccelerationRatio(const TimedPath& path, const Eigen::VectorXd& limits) {
  const std::size_t n = path.times.size();
  auto velocity = [&](std::size_t k) -> Eigen::VectorXd {  // of segment k - 1 -> k, 0 outside
    if (k == 0 || k == n) return Eigen::VectorXd::Zero(limits.size());
    return (path.configurations[k] - path.configurations[k - 1]) /
           (path.times[k] - path.times[k - 1]);
  };
  auto duration = [&](std::size_t k) {
    return k == 0 || k == n ? 0.0 : path.times[k] - path.times[k - 1];
  };
  double worst = 0;
  for (std::size_t k = 0; k < n; ++k) {
    const double span = 0.5 * (duration(k) + duration(k + 1));
    if (span == 0) continue;
    const Eigen::VectorXd a = (velocity(k + 1) - velocity(k)) / span;
    worst = std::max(worst, (a.array().abs() / limits.array()).maxCoeff());
  }
  return worst;
}

/// The index of the path's first point at time t (within 1e-9 s), or the number of points.
std::size_t pointAt(const TimedPath& path, double t) {
  const auto at = std::find_if(path.times.begin(), path.times.end(),
                               [&](double u) { return std::abs(u - t) < 1e-9; });
  return static_cast<std::size_t>(at - path.times.begin());
}

/// The staircase plan of shortcut_test.cpp on post_hold.yaml (400 ticks, `lifted` at tick 200),
/// and its shortcut (about 230 ticks: straight out in the 200 ticks the first arc must last,
/// straight back).
class TimeParamTest : public ::testing::Test {
 protected:
  TimeParamTest()
      : data_("tests/data/planning/post_hold.yaml"),
        problem_(data_.robot, data_.scene, data_.expanded, data_.start, {}) {
    const auto& h1 = *data_.robot.findGroup("H1");
    staircase_ = test::provenPlan(problem_, test::zigZag(data_.start, h1[1], h1[5], 0.005, 20, 10));
    Rng rng(1);
    shortened_ = shortcut(problem_, staircase_, rng);
  }

  PlanningData data_;
  PlanningProblem problem_;
  Plan staircase_;
  Plan shortened_;
};

TEST_F(TimeParamTest, KeepsVelocityAndAccelerationLimits) {
  ASSERT_TRUE(staircase_.solved());
  TimeOptions options;
  options.velocity_scale = 0.5;
  options.acceleration_limits.assign(static_cast<std::size_t>(data_.robot.dof()), 4.0);
  options.acceleration_limits[static_cast<std::size_t>((*data_.robot.findGroup("H1"))[5])] = 1.0;
  const Eigen::VectorXd accelerations =
      Eigen::Map<const Eigen::VectorXd>(options.acceleration_limits.data(), data_.robot.dof());
  for (const Plan* plan : {&staircase_, &shortened_}) {
    const TimeParameterization timed = parameterizeTime(problem_, *plan, options);
    ASSERT_TRUE(timed.within_acceleration_limits) << timed.message;
    EXPECT_LE(worstVelocityRatio(timed.path, 0.5 * data_.robot.velocityLimits()), 1 + 1e-9);
    EXPECT_LE(worstAccelerationRatio(timed.path, accelerations), 1 + 1e-9);
    EXPECT_GT(worstAccelerationRatio(timed.path, accelerations), 0.5);  // not needlessly slow
  }
}

TEST_F(TimeParamTest, PassesTheValidator) {
  for (const Plan* plan : {&staircase_, &shortened_}) {
    const TimeParameterization timed = parameterizeTime(problem_, *plan);
    ASSERT_TRUE(timed.within_acceleration_limits) << timed.message;
    EXPECT_EQ(timed.path.times.front(), 0.0);
    EXPECT_EQ(timed.path.configurations.front(), plan->configurations.front());
    EXPECT_EQ(timed.path.configurations.back(), plan->configurations.back());
    EXPECT_EQ(timed.path.node_times.at("end"), timed.path.times.back());
    EXPECT_TRUE(test::passesValidator(timed.path, data_));
  }
}

TEST_F(TimeParamTest, WaitsWhereADurationLowerBoundDemands) {
  // The motion to `lifted` takes about 0.7 s, well under the 2 s start -> lifted must last: the
  // robot arrives early and holds still until 2 s.
  const TimeParameterization timed = parameterizeTime(problem_, shortened_);
  ASSERT_TRUE(timed.within_acceleration_limits) << timed.message;
  const double lifted = timed.path.node_times.at("lifted");
  EXPECT_NEAR(lifted, 2.0, 1e-9);
  const auto& times = timed.path.times;
  const std::size_t k = pointAt(timed.path, lifted);  // the hold's end
  ASSERT_GT(k, 0U);
  ASSERT_LT(k, times.size());
  EXPECT_EQ(timed.path.configurations[k - 1], timed.path.configurations[k]);
  EXPECT_LT(times[k - 1], lifted - 0.5);
  RecordProperty("tick_timing_s", std::to_string(toTimedPath(shortened_).times.back()));
  RecordProperty("timed_s", std::to_string(times.back()));
  RecordProperty("staircase_tick_timing_s", std::to_string(toTimedPath(staircase_).times.back()));
  RecordProperty("staircase_timed_s",
                 std::to_string(parameterizeTime(problem_, staircase_).path.times.back()));
}

TEST_F(TimeParamTest, KeepsTheTickTimingWhenAnUpperBoundIsTooTight) {
  // At 0.004 rad/s^2 the way out takes over 10 s, the most start -> lifted may last.
  TimeOptions options;
  options.acceleration_limits = {0.004};
  const TimeParameterization timed = parameterizeTime(problem_, shortened_, options);
  EXPECT_FALSE(timed.within_acceleration_limits);
  EXPECT_NE(timed.message.find("start -> lifted"), std::string::npos) << timed.message;
  EXPECT_EQ(timed.path.times, toTimedPath(shortened_).times);
  EXPECT_EQ(timed.path.node_times, toTimedPath(shortened_).node_times);
  EXPECT_TRUE(test::passesValidator(timed.path, data_));
}

TEST(TimeParamVelocityTest, RetimesUnderAVelocityConstraintWhileItHolds) {
  const PlanningData data("tests/data/planning/post_velocity.yaml");
  const PlanningProblem problem(data.robot, data.scene, data.expanded, data.start, {});
  const auto& h1 = *data.robot.findGroup("H1");
  const Plan plan =
      test::provenPlan(problem, test::zigZag(data.start, h1[1], h1[5], 0.005, 20, 10));
  ASSERT_TRUE(plan.solved());
  // at 4 rad/s^2 the zig-zag never gets the Bottle to 1 m/s: re-timed, and still valid
  const TimeParameterization timed = parameterizeTime(problem, plan);
  EXPECT_TRUE(timed.within_acceleration_limits) << timed.message;
  EXPECT_NE(timed.path.times, toTimedPath(plan).times);
  EXPECT_TRUE(test::passesValidator(timed.path, data));
}

TEST(TimeParamVelocityTest, KeepsTheTickTimingWhenRetimingBreaksAVelocityConstraint) {
  const PlanningData data("tests/data/planning/post_velocity.yaml");
  const PlanningProblem problem(data.robot, data.scene, data.expanded, data.start, {});
  const auto& h1 = *data.robot.findGroup("H1");
  const Plan plan =
      test::provenPlan(problem, test::zigZag(data.start, h1[1], h1[5], 0.005, 20, 10));
  ASSERT_TRUE(plan.solved());
  TimeOptions fast;  // the joints at their velocity limits at once: the Bottle beyond 1 m/s
  fast.acceleration_limits = {1e5};
  const TimeParameterization timed = parameterizeTime(problem, plan, fast);
  EXPECT_FALSE(timed.within_acceleration_limits);
  EXPECT_NE(timed.message.find("breaks a velocity constraint"), std::string::npos) << timed.message;
  EXPECT_EQ(timed.path.times, toTimedPath(plan).times);
}

/// A straight line from `start`: `ticks` ticks moving indices a and b by +step each.
std::vector<Eigen::VectorXd> straightLine(const Eigen::VectorXd& start, int a, int b, double step,
                                          int ticks) {
  std::vector<Eigen::VectorXd> path{start};
  for (int t = 0; t < ticks; ++t) {
    Eigen::VectorXd q = path.back();
    q[a] += step;
    q[b] += step;
    path.push_back(q);
  }
  return path;
}

/// post_through.yaml with `lifted`'s box centred on where `path` puts the Bottle at `tick`.
test::PlanningData throughData(const std::vector<Eigen::VectorXd>& path, std::size_t tick) {
  PlanningData data("tests/data/planning/post_through.yaml");
  robot::RobotData kinematics(data.robot);
  robot::forwardKinematics(data.robot, kinematics, path.at(tick));
  const Eigen::Vector3d p =
      robot::framePose(data.robot, kinematics, data.scene, "Bottle").translation();
  strategy::Region& box = data.expanded.nodes.at(1).constraints.at(0).region;
  box.min = {p.x() - 0.003, p.y() - 0.003, p.z() - 0.003};
  box.max = {p.x() + 0.003, p.y() + 0.003, p.z() + 0.003};
  return data;
}

TEST(TimeParamThroughTest, PassesThroughAnEventWhereRestToRestIsTooSlow) {
  PlanningData plain("tests/data/planning/post_through.yaml");
  const auto& h1 = *plain.robot.findGroup("H1");
  const std::vector<Eigen::VectorXd> line = straightLine(plain.start, h1[1], h1[5], 0.005, 220);
  const PlanningData data = throughData(line, 200);
  const PlanningProblem problem(data.robot, data.scene, data.expanded, data.start, {});
  const Plan plan = test::provenPlan(problem, line);
  ASSERT_TRUE(plan.solved());
  const TimeParameterization timed = parameterizeTime(problem, plan);
  ASSERT_TRUE(timed.within_acceleration_limits) << timed.message;
  const Eigen::VectorXd accelerations = Eigen::VectorXd::Constant(data.robot.dof(), 4.0);
  EXPECT_LE(worstVelocityRatio(timed.path, data.robot.velocityLimits()), 1 + 1e-9);
  EXPECT_LE(worstAccelerationRatio(timed.path, accelerations), 1 + 1e-9);
  const double lifted = timed.path.node_times.at("lifted");
  const double end = timed.path.node_times.at("end");
  EXPECT_GE(end - lifted, 0.1 - 1e-9);
  EXPECT_LE(end - lifted, 0.25 + 1e-9);
  // The way on moves joint b so far that from rest it would take longer than 0.25 s...
  const Eigen::VectorXd& at_lifted =
      plan.configurations.at(static_cast<std::size_t>(plan.node_ticks.at("lifted")));
  const auto& q = timed.path.configurations;
  EXPECT_GT(2 * std::sqrt(std::abs(q.back()[h1[5]] - at_lifted[h1[5]]) / 4.0), 0.25);
  // ... so the robot does not stop at `lifted`: it is there at its time, moving.
  const std::size_t k = pointAt(timed.path, lifted);
  ASSERT_GT(k, 0U);
  ASSERT_LT(k + 1, q.size());
  EXPECT_EQ(q[k], at_lifted);
  EXPECT_NE(q[k - 1], q[k]);
  EXPECT_NE(q[k], q[k + 1]);
  EXPECT_TRUE(test::passesValidator(timed.path, data));
}

TEST_F(TimeParamTest, RefusesBadOptions) {
  TimeOptions options;
  options.acceleration_limits = {1.0, 2.0};
  EXPECT_THROW(parameterizeTime(problem_, shortened_, options), UsageError);
  options.acceleration_limits = {0.0};
  EXPECT_THROW(parameterizeTime(problem_, shortened_, options), UsageError);
  options.acceleration_limits = {4.0};
  options.velocity_scale = 0;
  EXPECT_THROW(parameterizeTime(problem_, shortened_, options), UsageError);
  EXPECT_THROW(parameterizeTime(problem_, Plan{}), UsageError);
}

}  // namespace
}  // namespace stratagem::planning
