#include "stratagem/planning/tdcsp_rrt.h"

#include <gtest/gtest.h>

#include "planning_support.h"
#include "stratagem/planning/shortcut.h"
#include "stratagem/planning/strategy_planner.h"
#include "stratagem/planning/time_parameterization.h"
#include "stratagem/validation/validator.h"

namespace stratagem::planning {
namespace {

using test::passesValidator;
using test::PlanningData;

/// Iterations enough for the tests' plans, whatever the machine's speed.
constexpr std::uint64_t kIterationCap = 1'000'000;

Plan planWith(const PlanningData& data, const std::string& planner, std::uint64_t seed,
              const Termination& termination) {
  StrategyPlanOptions options;
  options.planner = planner;
  options.parameters.seed = seed;
  return planStrategy(data.robot, data.scene, data.expanded, data.start, options, termination);
}

/// A plan within an iteration cap (the same plan however slow the build or busy the machine).
Plan planWith(const PlanningData& data, const std::string& planner, std::uint64_t seed) {
  return planWith(data, planner, seed, Termination::iterationCap(kIterationCap));
}

/// A plan within a time budget (for tests that expect a timeout).
Plan planWith(const PlanningData& data, const std::string& planner, std::uint64_t seed,
              double budget_s) {
  return planWith(data, planner, seed, Termination::timeBudget(budget_s));
}

/// Plans, then checks the raw path and the shortened, timed one with the validator.
void expectValidPlan(const std::string& strategy, const std::string& planner, std::uint64_t seed) {
  const PlanningData data(strategy);
  const Plan plan = planWith(data, planner, seed);
  ASSERT_TRUE(plan.solved()) << strategy << " " << planner << ": " << plan.message;
  EXPECT_EQ(plan.node_ticks.size(), data.expanded.nodes.size());
  EXPECT_TRUE(passesValidator(toTimedPath(plan), data)) << strategy << " " << planner;
  const PlanningProblem whole(data.robot, data.scene, data.expanded, data.start, {});
  Rng rng(seed);
  const Plan shorter = shortcut(whole, plan, rng);
  EXPECT_LE(shorter.configurations.size(), plan.configurations.size());
  const auto timed = parameterizeTime(whole, shorter);
  EXPECT_TRUE(passesValidator(timed.path, data)) << strategy << " " << planner << " (timed)";
}

TEST(TdcspRrtTest, PlansSequentialArcsBidirectionally) {
  expectValidPlan("tests/data/planning/sequential.yaml", "tdcsp-birrt", 1);
}

TEST(TdcspRrtTest, PlansSequentialArcsUnidirectionally) {
  expectValidPlan("tests/data/planning/sequential.yaml", "tdcsp-rrt", 2);
}

TEST(TdcspRrtTest, PlansParallelArcsWithAnUnknownSwitchTime) {
  // Two arms, each moving its object while the other holds still, in either order: the planner
  // finds when one stops and the other starts.
  const PlanningData data("tests/data/planning/parallel.yaml");
  const Plan plan = planWith(data, "tdcsp-rrt", 1);
  ASSERT_TRUE(plan.solved()) << plan.message;
  EXPECT_TRUE(passesValidator(toTimedPath(plan), data));
  const Tick b1 = plan.node_ticks.at("b1");
  const Tick c1 = plan.node_ticks.at("c1");
  EXPECT_NE(b1, c1);  // one arm finishes before the other
}

TEST(TdcspRrtTest, PlansADisjunctiveDuration) {
  const PlanningData data("tests/data/planning/disjunctive.yaml");
  const Plan plan = planWith(data, "tdcsp-birrt", 1);
  ASSERT_TRUE(plan.solved()) << plan.message;
  // The window on `mid` rules out the short disjunct: the first arc takes 2 s or more.
  EXPECT_GE(static_cast<double>(plan.node_ticks.at("mid")) * plan.tick_seconds, 2.0 - 1e-9);
  EXPECT_TRUE(passesValidator(toTimedPath(plan), data));
}

TEST(TdcspRrtTest, PlansASubStrategy) {
  expectValidPlan("tests/data/planning/sub_strategy.yaml", "tdcsp-rrt", 1);
}

TEST(TdcspRrtTest, PlansOnTheSixAxisArm) {
  expectValidPlan("tests/data/planning/arm6_sequential.yaml", "tdcsp-birrt", 1);
}

TEST(TdcspRrtTest, PlansTheTableSlide) {
  expectValidPlan("data/strategies/d2_1_slide.yaml", "tdcsp-birrt", 1);
}

TEST(TdcspRrtTest, SameSeedSamePlan) {
  const PlanningData data("tests/data/planning/sequential.yaml");
  const Plan a = planWith(data, "tdcsp-birrt", 7);
  const Plan b = planWith(data, "tdcsp-birrt", 7);
  ASSERT_TRUE(a.solved() && b.solved());
  ASSERT_EQ(a.configurations.size(), b.configurations.size());
  for (std::size_t k = 0; k < a.configurations.size(); ++k) {
    EXPECT_EQ(a.configurations[k], b.configurations[k]);
  }
  EXPECT_EQ(a.node_ticks, b.node_ticks);
}

TEST(TdcspRrtTest, SameSeedSamePlanWhereWaitsRepeatConfigurations) {
  // Waits give equally near tree nodes: the nearest-neighbour choice among them must not
  // depend on anything but the seed.
  const PlanningData data("tests/data/planning/parallel.yaml");
  const Plan a = planWith(data, "tdcsp-birrt", 3);
  const Plan b = planWith(data, "tdcsp-birrt", 3);
  ASSERT_TRUE(a.solved() && b.solved());
  EXPECT_EQ(a.stats.iterations, b.stats.iterations);
  EXPECT_EQ(a.configurations, b.configurations);
  EXPECT_EQ(a.node_ticks, b.node_ticks);
}

TEST(TdcspRrtTest, PlainBaselineResultsPassTheFullCheck) {
  const PlanningData data("tests/data/planning/sequential.yaml");
  const Plan plan = planWith(data, "birrt", 1, 5);
  // The baseline ignores the constraints while growing; whatever it returns was fully checked.
  if (plan.solved()) {
    EXPECT_TRUE(passesValidator(toTimedPath(plan), data));
  }
  EXPECT_TRUE(plan.solved() || plan.status == PlanStatus::kTimeout) << plan.message;
}

TEST(TdcspRrtTest, StartInCollisionIsInvalidStart) {
  PlanningData data("tests/data/planning/sequential.yaml");
  // Fold the left elbow far enough to drive the hand into the torso or table.
  data.start[(*data.robot.findGroup("H1"))[3]] =
      data.robot.lowerLimits()[(*data.robot.findGroup("H1"))[3]];
  data.start[(*data.robot.findGroup("H1"))[1]] =
      data.robot.upperLimits()[(*data.robot.findGroup("H1"))[1]];
  const PlanningProblem problem(data.robot, data.scene, data.expanded, data.start, {});
  const Plan plan = TdcspRrt(problem, {}).solve(Termination::timeBudget(2));
  EXPECT_NE(plan.status, PlanStatus::kSolved);
}

TEST(TdcspRrtTest, InconsistentWindowsAreReportedBeforeSearch) {
  PlanningData data("tests/data/planning/sequential.yaml");
  data.expanded.nodes.back().window = TimeUnion(0.0, 0.1);  // both arcs need 0.5 s at least
  const PlanningProblem problem(data.robot, data.scene, data.expanded, data.start, {});
  const Plan plan = TdcspRrt(problem, {}).solve(Termination::timeBudget(2));
  EXPECT_EQ(plan.status, PlanStatus::kTemporallyInconsistent);
  EXPECT_NE(plan.message.find("window"), std::string::npos) << plan.message;
}

TEST(TdcspRrtTest, MutatedPlansFailTheValidator) {
  const PlanningData data("tests/data/planning/sequential.yaml");
  const Plan plan = planWith(data, "tdcsp-birrt", 1);
  ASSERT_TRUE(plan.solved());
  const TimedPath path = toTimedPath(plan);
  // A node time shifted out of its arc's duration.
  TimedPath shifted = path;
  shifted.node_times.at("a") = 0.01;
  EXPECT_FALSE(passesValidator(shifted, data));
  // A point moved: the middle configuration's left shoulder swung by 1 rad.
  TimedPath moved = path;
  moved.configurations[moved.configurations.size() / 2][(*data.robot.findGroup("H1"))[0]] += 1.0;
  EXPECT_FALSE(passesValidator(moved, data));
}

}  // namespace
}  // namespace stratagem::planning
