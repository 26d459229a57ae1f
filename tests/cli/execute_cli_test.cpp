// `stratagem execute` end to end: the force grasp planned, then run in MuJoCo in a world where
// the block stands higher than planned; the executed motion checked; bad input exits 2.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test.h"

namespace stratagem::test {
namespace {

const std::string kData = std::string(STRATAGEM_SOURCE_DIR) + "/data/";
const std::string kGrasp = kData + "strategies/force_grasp.yaml";

TEST(ExecuteCliTest, RunsThePlanWritesTheExecutionAndItsTrajectory) {
  const TempDir dir;
  const std::string plan = (dir.path() / "fg.json").string();
  ASSERT_EQ(runStratagem("plan '" + kGrasp + "' --seed 1 -o '" + plan + "'").exit_code, 0);
  const std::string exec = (dir.path() / "fg.execution.json").string();
  const std::string executed = (dir.path() / "fg.executed.json").string();
  const RunResult run = runStratagem("execute '" + kGrasp + "' '" + plan + "' --perturb 3 -o '" +
                                     exec + "' --executed-trajectory '" + executed + "'");
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("conditional_arc descend_done -> grasp"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("succeeded"), std::string::npos) << run.out;
  const auto json = nlohmann::json::parse(readFile(exec));
  EXPECT_EQ(json.at("format"), "stratagem.execution/1");
  EXPECT_EQ(json.at("simulator").at("name"), "mujoco");
  EXPECT_TRUE(json.at("outcome").at("success").get<bool>());
  EXPECT_FALSE(json.at("samples").empty());
  EXPECT_TRUE(json.at("samples").at(0).contains("sensors"));
  const auto trajectory = nlohmann::json::parse(readFile(executed));
  EXPECT_EQ(trajectory.at("format"), "stratagem.trajectory/1");
  EXPECT_TRUE(trajectory.at("node_times").contains("grasped"));
}

TEST(ExecuteCliTest, BadInputExitsTwo) {
  const TempDir dir;
  const std::string plan = (dir.path() / "fg.json").string();
  ASSERT_EQ(runStratagem("plan '" + kGrasp + "' --seed 1 -o '" + plan + "'").exit_code, 0);
  const auto world = dir.write("world.yaml", readFile(kData + "scenes/table_grasp.yaml") +
                                                 "  Ghost:\n    pose: {xyz: [0, 1, 1]}\n"
                                                 "    shape: {box: [0.05, 0.05, 0.05]}\n");
  const RunResult ghost = runStratagem("execute '" + kGrasp + "' '" + plan + "' --world '" +
                                       world.string() + "' -o x.json");
  EXPECT_EQ(ghost.exit_code, 2) << ghost.out;
  EXPECT_NE(ghost.err.find("Ghost"), std::string::npos) << ghost.err;
  const RunResult rate =
      runStratagem("execute '" + kGrasp + "' '" + plan + "' --control-rate 333 -o x.json");
  EXPECT_EQ(rate.exit_code, 2) << rate.err;
  const RunResult grip =
      runStratagem("execute '" + kGrasp + "' '" + plan + "' --grip glue -o x.json");
  EXPECT_EQ(grip.exit_code, 2) << grip.err;
  EXPECT_NE(grip.err.find("--grip"), std::string::npos) << grip.err;
  EXPECT_NE(grip.err.find("glue"), std::string::npos) << grip.err;
}

}  // namespace
}  // namespace stratagem::test
