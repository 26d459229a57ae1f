#include "stratagem/planning/strategy_planner.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "planning_support.h"

namespace stratagem::planning {
namespace {

using test::passesValidator;
using test::PlanningData;

TEST(StrategyPlannerTest, ASegmentEndsWhereTheArcsAfterItsCutNodeHold) {
  // sequential.yaml with the second arc keeping the Bottle more upright than the first: the
  // first segment must end (at node a) where the second arc holds, or the second segment would
  // start violating it and only re-planning the first could help.
  PlanningData data("tests/data/planning/sequential.yaml");
  ASSERT_EQ(data.expanded.arcs[1].from, "a");
  data.expanded.arcs[1].constraints.at(0).region.half_angle_deg = {0, 2};
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    StrategyPlanOptions options;
    options.parameters.seed = seed;
    int retries = 0;
    options.progress = [&](const PlanProgress& progress) { retries += progress.attempt > 0; };
    const Plan plan = planStrategy(data.robot, data.scene, data.expanded, data.start, options,
                                   Termination::timeBudget(20));
    ASSERT_TRUE(plan.solved()) << "seed " << seed << ": " << plan.message;
    EXPECT_EQ(plan.stats.segments, 2);
    EXPECT_EQ(retries, 0) << "seed " << seed;
    EXPECT_TRUE(passesValidator(toTimedPath(plan), data)) << "seed " << seed;
  }
}

TEST(StrategyPlannerTest, LeavesOutDurationsTheRestImpliesAndKeepsTheOthers) {
  // powerful_pouring.yaml: the sub-strategy's own duration and its window on tilted_away are
  // implied by its chain of arcs, so its constrained nodes cut it into one segment per arc.
  const PlanningData data("data/strategies/powerful_pouring.yaml");
  const auto segmentsOf = [&](const strategy::StrategyGraph& graph) {
    // No time to plan: only the number of segments is of interest.
    return planStrategy(data.robot, data.scene, graph, data.start, {},
                        Termination::timeBudget(1e-3))
        .stats.segments;
  };
  EXPECT_EQ(segmentsOf(data.expanded), 8);
  // A duration the chain does not imply (at most 11 s where the chain may take 12) stays, and
  // the sub-strategy is planned as one segment.
  strategy::StrategyGraph tighter = data.expanded;
  const auto whole = std::find_if(tighter.arcs.begin(), tighter.arcs.end(), [](const auto& arc) {
    return arc.from == "above_cup" && arc.to == "tilted" && arc.constraints.empty();
  });
  ASSERT_NE(whole, tighter.arcs.end());
  whole->duration = TimeUnion(1, 11);
  EXPECT_EQ(segmentsOf(tighter), 5);
}

}  // namespace
}  // namespace stratagem::planning
