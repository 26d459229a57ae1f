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

TEST(PlanCliTest, BadOptionsExitTwo) {
  EXPECT_EQ(runStratagem("plan '" + kSequential + "' -o /tmp/x.json --planner simplex").exit_code,
            2);
  EXPECT_EQ(runStratagem("plan '" + kSequential + "' -o /tmp/x.json --projector lbfgs").exit_code,
            2);
  EXPECT_EQ(runStratagem("plan '" + kSequential + "' -o /tmp/x.json --budget -1").exit_code, 2);
  EXPECT_EQ(runStratagem("plan").exit_code, 2);  // no strategy
}

}  // namespace
}  // namespace stratagem::test
