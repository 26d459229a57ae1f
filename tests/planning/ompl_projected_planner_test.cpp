#include "stratagem/planning/ompl_projected_planner.h"

#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "planning_support.h"

namespace stratagem::planning {
namespace {

using test::PlanningData;

/// Bottle (H1) ~10 cm into a box, upright within 25 degrees (one motion arc).
constexpr const char* kSingleArc = "tests/data/planning/ompl_single_arc.yaml";
constexpr double kBudgetSeconds = 60;

PlannerParameters withSeed(std::uint64_t seed) {
  PlannerParameters parameters;
  parameters.seed = seed;
  return parameters;
}

/// The one arc of non-zero duration.
std::size_t motionArc(const PlanningProblem& problem) {
  for (std::size_t k = 0; k < problem.arcCount(); ++k) {
    if (problem.arc(k).max_duration > 0) return k;
  }
  return problem.arcCount();
}

TEST(OmplProjectedPlannerTest, StartSatisfiesTheArcConstraints) {
  const PlanningData data(kSingleArc);
  const PlanningProblem problem(data.robot, data.scene, data.expanded, data.start, {});
  ASSERT_EQ(problem.arcCount(), 2U);  // the motion arc and the split box node
  const std::size_t arc = motionArc(problem);
  ASSERT_LT(arc, problem.arcCount());
  FlagWorkspace workspace(problem);
  std::vector<std::uint8_t> flags(problem.arcCount());
  evaluateArcFlags(problem, data.start, nullptr, flags, workspace);
  EXPECT_EQ(flags[arc], 0);
  EXPECT_NE(flags[1 - arc], 0);  // the bottle is not in the box yet
}

TEST(OmplProjectedPlannerTest, PlansASingleArcProblemThatPassesTheValidator) {
  const PlanningData data(kSingleArc);
  const PlanningProblem problem(data.robot, data.scene, data.expanded, data.start, withSeed(1));
  OmplProjectedPlanner planner(problem);
  EXPECT_EQ(planner.name(), "ompl-projected");
  EXPECT_EQ(planner.unsupportedReason(), "");
  const Plan plan = planner.solve(Termination::timeBudget(kBudgetSeconds));
  ASSERT_TRUE(plan.solved()) << toString(plan.status) << ": " << plan.message;
  EXPECT_TRUE(test::passesValidator(toTimedPath(plan), data));
  const auto last = static_cast<Tick>(plan.configurations.size()) - 1;
  EXPECT_EQ(plan.node_ticks.at("start"), 0);
  EXPECT_EQ(plan.node_ticks.at("in_box"), last);
  EXPECT_EQ(plan.node_ticks.size(), 2U);  // in_box#out is reported as in_box
  EXPECT_GE(last, 50);                    // the arc lasts at least 0.5 s: held at the end if short
  EXPECT_GT(plan.stats.iterations, 0U);
  EXPECT_GE(plan.stats.goal_samples, 1U);
  EXPECT_GE(plan.stats.goal_tests, 1U);
  EXPECT_GT(plan.stats.projections, 0U);
  EXPECT_GT(plan.stats.collision_checks, 0U);
  EXPECT_EQ(plan.stats.tree_nodes, plan.stats.forward_nodes + plan.stats.backward_nodes);
  EXPECT_GE(plan.stats.forward_nodes, 1U);
  EXPECT_GE(plan.stats.backward_nodes, 1U);
}

TEST(OmplProjectedPlannerTest, EverySeedSolvesAndPassesTheValidator) {
  const PlanningData data(kSingleArc);
  for (std::uint64_t seed = 2; seed <= 10; ++seed) {
    const PlanningProblem problem(data.robot, data.scene, data.expanded, data.start,
                                  withSeed(seed));
    const Plan plan = OmplProjectedPlanner(problem).solve(Termination::timeBudget(kBudgetSeconds));
    ASSERT_TRUE(plan.solved()) << "seed " << seed << ": " << plan.message;
    EXPECT_TRUE(test::passesValidator(toTimedPath(plan), data)) << "seed " << seed;
  }
}

TEST(OmplProjectedPlannerTest, SameSeedGivesTheSamePath) {
  const PlanningData data(kSingleArc);
  const PlanningProblem problem(data.robot, data.scene, data.expanded, data.start, withSeed(7));
  OmplProjectedPlanner first(problem);
  OmplProjectedPlanner second(problem);
  const Plan a = first.solve(Termination::timeBudget(kBudgetSeconds));
  const Plan b = second.solve(Termination::timeBudget(kBudgetSeconds));
  const Plan again = first.solve(Termination::timeBudget(kBudgetSeconds));
  ASSERT_TRUE(a.solved()) << a.message;
  ASSERT_TRUE(b.solved()) << b.message;
  ASSERT_TRUE(again.solved()) << again.message;
  EXPECT_EQ(a.configurations, b.configurations);
  EXPECT_EQ(a.configurations, again.configurations);
  EXPECT_EQ(a.node_ticks, b.node_ticks);
  EXPECT_EQ(a.stats.iterations, b.stats.iterations);
  EXPECT_EQ(a.stats.tree_nodes, b.stats.tree_nodes);
  const PlanningProblem other(data.robot, data.scene, data.expanded, data.start, withSeed(8));
  const Plan c = OmplProjectedPlanner(other).solve(Termination::timeBudget(kBudgetSeconds));
  ASSERT_TRUE(c.solved()) << c.message;
  EXPECT_NE(a.configurations, c.configurations);  // the seed matters
}

TEST(OmplProjectedPlannerTest, MultiArcProblemIsUnsupported) {
  const PlanningData data("data/strategies/pour_in.yaml");
  const PlanningProblem problem(data.robot, data.scene, data.expanded, data.start, {});
  OmplProjectedPlanner planner(problem);
  const Plan plan = planner.solve(Termination::timeBudget(kBudgetSeconds));
  EXPECT_EQ(plan.status, PlanStatus::kUnsupported);
  EXPECT_NE(plan.message.find("single-arc"), std::string::npos) << plan.message;
  EXPECT_NE(plan.message.find("5 arcs"), std::string::npos) << plan.message;
  EXPECT_EQ(planner.unsupportedReason(), plan.message);
}

TEST(OmplProjectedPlannerTest, TiltedStartIsInvalid) {
  const PlanningData data(kSingleArc);
  Eigen::VectorXd start = data.start;
  start[(*data.robot.findGroup("H1"))[6]] += 1.2;  // the last wrist joint tilts the bottle
  const PlanningProblem problem(data.robot, data.scene, data.expanded, start, {});
  FlagWorkspace workspace(problem);
  std::vector<std::uint8_t> flags(problem.arcCount());
  evaluateArcFlags(problem, start, nullptr, flags, workspace);
  ASSERT_NE(flags[motionArc(problem)], 0) << "the test start must violate the cone";
  const Plan plan = OmplProjectedPlanner(problem).solve(Termination::timeBudget(kBudgetSeconds));
  EXPECT_EQ(plan.status, PlanStatus::kInvalidStart) << plan.message;
}

TEST(OmplProjectedPlannerTest, UnreachableBoxIsInvalidGoal) {
  const PlanningData data(kSingleArc);
  strategy::StrategyGraph far = data.expanded;
  strategy::Region& box = far.nodes.back().constraints.front().region;
  box.min = {2.9, 0.0, 1.0};  // 3 m in front of the robot
  box.max = {3.0, 0.1, 1.1};
  const PlanningProblem problem(data.robot, data.scene, far, data.start, {});
  const Plan plan = OmplProjectedPlanner(problem).solve(Termination::timeBudget(kBudgetSeconds));
  EXPECT_EQ(plan.status, PlanStatus::kInvalidGoal) << plan.message;
  EXPECT_EQ(plan.stats.goal_samples, 0U);
}

TEST(OmplProjectedPlannerTest, NoBudgetTimesOut) {
  const PlanningData data(kSingleArc);
  const PlanningProblem problem(data.robot, data.scene, data.expanded, data.start, {});
  const Plan plan = OmplProjectedPlanner(problem).solve(Termination::timeBudget(0));
  EXPECT_EQ(plan.status, PlanStatus::kTimeout) << plan.message;
  EXPECT_TRUE(plan.configurations.empty());
}

}  // namespace
}  // namespace stratagem::planning
