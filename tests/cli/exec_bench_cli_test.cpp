// `stratagem exec-bench` end to end, short: one run of the force grasp in a perturbed world,
// its table and JSON, with the weld and with the fingers grip; bad options exit 2, and so does
// the fingers grip for objects held from the start that no fingers enclose.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test.h"

namespace stratagem::test {
namespace {

TEST(ExecBenchCliTest, OneRunOfTheForceGraspPassesAndIsWritten) {
  const TempDir dir;
  const std::string json = (dir.path() / "exec.json").string();
  const RunResult run =
      runStratagem("exec-bench --experiments C --runs 1 --seed 3 --json '" + json + "'");
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("lower95"), std::string::npos) << run.out;
  EXPECT_NE(run.err.find("exec-bench: C run 1/1"), std::string::npos) << run.err;
  const auto result = nlohmann::json::parse(readFile(json));
  EXPECT_EQ(result.at("format"), "stratagem.exec-bench/1");
  ASSERT_EQ(result.at("experiments").size(), 1u);
  const auto& c = result.at("experiments").at(0);
  EXPECT_EQ(c.at("id"), "C");
  EXPECT_EQ(c.at("runs"), 1);
  EXPECT_EQ(c.at("passed"), 1) << c.dump();
  // the exact lower bound of 1 of 1 at 95%: 0.025
  EXPECT_NEAR(c.at("lower95").get<double>(), 0.025, 1e-9);
  EXPECT_GT(c.at("real_time_factor").get<double>(), 1.0);
  EXPECT_LT(c.at("max_tracking_error").get<double>(), 0.1);
  const auto& first = c.at("results").at(0);
  EXPECT_EQ(first.at("seed"), 3);
  EXPECT_TRUE(first.at("reached_end").get<bool>());
  EXPECT_TRUE(first.at("check_valid").is_null()) << "C is not checked against the plan's scene";
  EXPECT_TRUE(c.at("arc_margins").contains("arc above_object -> descend_done")) << c.dump();
}

TEST(ExecBenchCliTest, TheFingersGripLiftsTheBlockInOneRun) {
  const TempDir dir;
  const std::string json = (dir.path() / "exec.json").string();
  const RunResult run = runStratagem(
      "exec-bench --experiments C --runs 1 --seed 3 --grip fingers "
      "--json '" +
      json + "'");
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  const auto result = nlohmann::json::parse(readFile(json));
  EXPECT_EQ(result.at("grip"), "fingers");
  EXPECT_EQ(result.at("experiments").at(0).at("passed"), 1) << result.dump();
}

TEST(ExecBenchCliTest, TheFingersGripRefusesObjectsHeldFromTheStart) {
  // pour-in starts with the cup and the bottle in hands that wrap them with clearance
  const RunResult run = runStratagem("exec-bench --experiments A --runs 1 --grip fingers");
  EXPECT_EQ(run.exit_code, 2) << run.out << run.err;
  EXPECT_NE(run.err.find("does not grip"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("--grip weld"), std::string::npos) << run.err;
}

TEST(ExecBenchCliTest, BadOptionsExitTwo) {
  const RunResult unknown = runStratagem("exec-bench --experiments Z --runs 1");
  EXPECT_EQ(unknown.exit_code, 2) << unknown.err;
  EXPECT_NE(unknown.err.find("unknown experiment 'Z'"), std::string::npos) << unknown.err;
  const RunResult none = runStratagem("exec-bench --runs 0");
  EXPECT_EQ(none.exit_code, 2) << none.err;
  EXPECT_NE(none.err.find("--runs"), std::string::npos) << none.err;
  const RunResult tolerance = runStratagem("exec-bench --tolerance -1 --runs 1");
  EXPECT_EQ(tolerance.exit_code, 2) << tolerance.err;
  const RunResult grip = runStratagem("exec-bench --grip 2 --runs 1");
  EXPECT_EQ(grip.exit_code, 2) << grip.err;
  EXPECT_NE(grip.err.find("--grip"), std::string::npos) << grip.err;
}

}  // namespace
}  // namespace stratagem::test
