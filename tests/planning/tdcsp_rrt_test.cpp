#include "stratagem/planning/tdcsp_rrt.h"

#include <gtest/gtest.h>

#include "planning_support.h"
#include "stratagem/planning/strategy_planner.h"

namespace stratagem::planning {
namespace {

using test::PlanningData;
using test::passesValidator;

Plan planWith(const PlanningData& data, const std::string& planner, std::uint64_t seed,
              double budget_s) {
  StrategyPlanOptions options;
  options.planner = planner;
  options.parameters.seed = seed;
  return planStrategy(data.robot, data.scene, data.expanded, data.start, options,
                      Termination::timeBudget(budget_s));
}

TEST(TdcspRrtTest, PlansThePourIn) {
  const PlanningData data("data/strategies/pour_in.yaml");
  const Plan plan = planWith(data, "tdcsp-birrt", 1, 30);
  ASSERT_TRUE(plan.solved()) << plan.message;
  std::cerr << "ticks " << plan.configurations.size() << " time " << plan.stats.time_s
            << " nodes " << plan.stats.tree_nodes << " it " << plan.stats.iterations << "\n";
  EXPECT_TRUE(passesValidator(toTimedPath(plan), data));
}

}  // namespace
}  // namespace stratagem::planning
