// `stratagem plan` end to end: plan, write the trajectory, check it with `stratagem check`.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test.h"

namespace stratagem::test {
namespace {

const std::string kSource = std::string(STRATAGEM_SOURCE_DIR) + "/";
const std::string kSequential = kSource + "tests/data/planning/sequential.yaml";

TEST(PlanCliTest, WritesATrajectoryThatPassesCheck) {
  const TempDir dir;
  const std::string out = (dir.path() / "seq.trajectory.json").string();
  const RunResult plan = runStratagem("plan '" + kSequential + "' --seed 3 -o '" + out + "'");
  ASSERT_EQ(plan.exit_code, 0) << plan.out << plan.err;
  EXPECT_NE(plan.out.find("solved by tdcsp-birrt"), std::string::npos) << plan.out;
  const auto json = nlohmann::json::parse(readFile(out));
  EXPECT_EQ(json.at("format"), "stratagem.trajectory/1");
  EXPECT_EQ(json.at("planner").at("seed"), 3);
  EXPECT_TRUE(json.at("node_times").contains("a"));
  const RunResult check = runStratagem("check '" + kSequential + "' '" + out + "'");
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
}

TEST(PlanCliTest, SameSeedSameTrajectory) {
  const TempDir dir;
  const std::string a = (dir.path() / "a.json").string();
  const std::string b = (dir.path() / "b.json").string();
  ASSERT_EQ(runStratagem("plan '" + kSequential + "' --seed 5 -o '" + a + "'").exit_code, 0);
  ASSERT_EQ(runStratagem("plan '" + kSequential + "' --seed 5 -o '" + b + "'").exit_code, 0);
  auto ja = nlohmann::json::parse(readFile(a));
  auto jb = nlohmann::json::parse(readFile(b));
  ja.erase("planner");  // holds the wall time
  jb.erase("planner");
  EXPECT_EQ(ja, jb);
}

TEST(PlanCliTest, InconsistentStrategyExitsOneAndNamesTheConflict) {
  const TempDir dir;
  const auto strategy = dir.write(
      "late.yaml",
      "strategy: late\nrobot: " + kSource + "data/robots/bimanual_lwr.yaml\nscene: " + kSource +
          "data/scenes/kitchen.yaml\nnodes:\n  - id: start\n  - id: end\n"
          "    time: [0, 1]\narcs:\n  - from: start\n    to: end\n    duration: [2, 3]\n");
  const RunResult plan = runStratagem("plan '" + strategy.string() + "' -o '" +
                                      (dir.path() / "x.json").string() + "'");
  EXPECT_EQ(plan.exit_code, 1) << plan.out << plan.err;
  EXPECT_NE(plan.out.find("temporally inconsistent"), std::string::npos) << plan.out;
  EXPECT_NE(plan.out.find("late.yaml"), std::string::npos) << plan.out;
}

TEST(PlanCliTest, GraspsAndLiftsTheBlockAndRecordsWhereItIs) {
  const TempDir dir;
  const std::string strategy = kSource + "data/strategies/force_grasp.yaml";
  const std::string out = (dir.path() / "grasp.json").string();
  const RunResult plan = runStratagem("plan '" + strategy + "' -o '" + out + "'");
  ASSERT_EQ(plan.exit_code, 0) << plan.out << plan.err;
  const auto json = nlohmann::json::parse(readFile(out));
  const auto& points = json.at("points");
  const double lifted = points.back().at("objects").at("Block").at("xyz")[2].get<double>() -
                        points.front().at("objects").at("Block").at("xyz")[2].get<double>();
  EXPECT_GE(lifted, 0.10);
  const RunResult check = runStratagem("check '" + strategy + "' '" + out + "'");
  EXPECT_EQ(check.exit_code, 0) << check.out << check.err;
}

TEST(PlanCliTest, AGraspOfAnUnknownObjectExitsTwoAndSaysWhere) {
  const TempDir dir;
  const auto strategy = dir.write(
      "grasp.yaml", "strategy: grasp\nrobot: " + kSource + "data/robots/arm6_ft_hand.yaml\n" +
                        "scene: " + kSource + "data/scenes/table_grasp.yaml\nnodes:\n" +
                        "  - id: start\n  - id: end\n    attach: [{object: Brick, to: H1}]\n" +
                        "arcs:\n  - {from: start, to: end}\n");
  const RunResult plan = runStratagem("plan '" + strategy.string() + "' -o '" +
                                      (dir.path() / "x.json").string() + "'");
  EXPECT_EQ(plan.exit_code, 2) << plan.out << plan.err;
  EXPECT_NE(plan.err.find("grasp.yaml:7:14"), std::string::npos) << plan.err;
  EXPECT_NE(plan.err.find("Brick"), std::string::npos) << plan.err;
}

TEST(PlanCliTest, BadOptionsExitTwo) {
  EXPECT_EQ(runStratagem("plan '" + kSequential + "' -o /tmp/x.json --planner simplex").exit_code,
            2);
  EXPECT_EQ(runStratagem("plan '" + kSequential + "' -o /tmp/x.json --projector lbfgs").exit_code,
            2);
  EXPECT_EQ(runStratagem("plan '" + kSequential + "' -o /tmp/x.json --budget -1").exit_code, 2);
  EXPECT_EQ(runStratagem("plan").exit_code, 2);  // no strategy
}

TEST(PlanCliTest, ABudgetOutsideItsRangeIsRefusedInWords) {
  for (const char* budget : {"-1", "0", "1e308", "nan", "inf", "2e6", "soon"}) {
    const RunResult plan =
        runStratagem("plan '" + kSequential + "' -o /tmp/x.json --budget " + budget);
    EXPECT_EQ(plan.exit_code, 2) << budget;
    const std::string said = plan.out + plan.err;
    EXPECT_NE(said.find("greater than 0 and at most 1000000 (about 11 days)"), std::string::npos)
        << budget << ": " << said;
    EXPECT_EQ(said.find("179769"), std::string::npos) << said;  // no 309-digit range
  }
}

}  // namespace
}  // namespace stratagem::test
