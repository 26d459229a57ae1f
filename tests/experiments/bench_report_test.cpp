// The benchmark's table and JSON, from outcomes made by hand (the runner has its own tests).
#include "stratagem/experiments/bench_report.h"

#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "temp_dir.h"

namespace stratagem::experiments {
namespace {

const std::string kPlanning = std::string(STRATAGEM_SOURCE_DIR) + "/tests/data/planning/";

struct Fixture {
  test::TempDir dir;
  Suite suite;
  BenchResult result;
  BenchOptions options;
};

/// One experiment (paper: 2.0 s, 90%; RRT > 20 s, 0%) with a row per planner: tdcsp-birrt
/// solved twice in 0.1 s and 0.3 s (checked in 2 and 4 ms), birrt timed out twice.
void fill(Fixture& f) {
  f.suite = loadSuite(f.dir.write("suite.yaml",
                                  "experiments:\n  - id: S\n    title: slide\n"
                                  "    strategy: " +
                                      kPlanning +
                                      "sequential.yaml\n"
                                      "    planners: [tdcsp-birrt, birrt]\n"
                                      "    paper: {tdcsp: {time_s: 2.0, success: 0.9},"
                                      " rrt: {time_above_s: 20, success: 0}}\n"));
  using planning::PlanStatus;
  f.result.runs = {{0, "tdcsp-birrt", 1, PlanStatus::kSolved, true, "", 0.1, 0.002, {}},
                   {0, "tdcsp-birrt", 2, PlanStatus::kSolved, true, "", 0.3, 0.004, {}},
                   {0, "birrt", 1, PlanStatus::kTimeout, false, "timeout", 20, 0, {}},
                   {0, "birrt", 2, PlanStatus::kTimeout, false, "timeout", 20, 0, {}}};
  f.result.rows = {summarizeRow(f.result.runs, 0, "tdcsp-birrt"),
                   summarizeRow(f.result.runs, 0, "birrt")};
  f.options.runs = 2;
}

TEST(BenchReportTest, TableShowsOursBesideThePapers) {
  Fixture f;
  fill(f);
  const std::string text = formatTable(f.suite, f.result, TableStyle::kText);
  EXPECT_NE(text.find("S slide"), std::string::npos) << text;
  EXPECT_NE(text.find("2/2 (100%)"), std::string::npos) << text;
  EXPECT_NE(text.find("90%"), std::string::npos) << text;
  EXPECT_NE(text.find("0.200"), std::string::npos) << text;  // median of 0.1 and 0.3
  EXPECT_NE(text.find("10x"), std::string::npos) << text;    // 2.0 s / 0.2 s
  EXPECT_NE(text.find("plan/check"), std::string::npos) << text;
  EXPECT_NE(text.find("67x"), std::string::npos) << text;  // 0.2 s / 0.003 s
  EXPECT_NE(text.find("0/2 (0%)"), std::string::npos) << text;
  EXPECT_NE(text.find(">20"), std::string::npos) << text;
  const std::string markdown = formatTable(f.suite, f.result, TableStyle::kMarkdown);
  EXPECT_EQ(markdown.rfind("| experiment", 0), 0u) << markdown;
  EXPECT_NE(markdown.find("| ---"), std::string::npos) << markdown;
}

TEST(BenchReportTest, JsonFollowsTheFormat) {
  Fixture f;
  fill(f);
  const auto json = nlohmann::json::parse(benchJson(f.suite, f.result, f.options, "test machine"));
  EXPECT_EQ(json.at("format"), "stratagem.bench/1");
  EXPECT_EQ(json.at("machine"), "test machine");
  EXPECT_EQ(json.at("runs"), 2);
  EXPECT_EQ(json.at("budget_s"), 20.0);
  const auto& rows = json.at("rows");
  ASSERT_EQ(rows.size(), 2u);
  EXPECT_EQ(rows[0].at("experiment"), "S");
  EXPECT_EQ(rows[0].at("planner"), "tdcsp-birrt");
  EXPECT_EQ(rows[0].at("successes"), 2);
  EXPECT_DOUBLE_EQ(rows[0].at("time_s").at("median"), 0.2);
  EXPECT_DOUBLE_EQ(rows[0].at("paper").at("time_s"), 2.0);
  EXPECT_DOUBLE_EQ(rows[0].at("check_s").at("median"), 0.003);
  EXPECT_FALSE(rows[1].contains("check_s"));
  EXPECT_DOUBLE_EQ(json.at("results")[0].at("check_s"), 0.002);
  EXPECT_DOUBLE_EQ(rows[0].at("paper").at("success"), 0.9);
  EXPECT_TRUE(rows[1].at("time_s").is_null());
  EXPECT_DOUBLE_EQ(rows[1].at("paper").at("time_above_s"), 20.0);
  EXPECT_EQ(json.at("results").size(), 4u);
  EXPECT_EQ(json.at("results")[2].at("status"), "timeout");
}

TEST(BenchReportTest, MachineIsDescribed) {
  EXPECT_NE(machineDescription().find("logical cores"), std::string::npos);
}

}  // namespace
}  // namespace stratagem::experiments
