// The benchmark runner: real plans of small strategies, each re-checked by the validator;
// results that do not depend on the number of threads; the row statistics.
#include "stratagem/experiments/bench_runner.h"

#include <gtest/gtest.h>

#include <atomic>

#include "stratagem/core/error.h"
#include "stratagem/experiments/bench_report.h"
#include "temp_dir.h"

namespace stratagem::experiments {
namespace {

const std::string kPlanning = std::string(STRATAGEM_SOURCE_DIR) + "/tests/data/planning/";

/// Two experiments: the sequential test strategy with two planners, and the parallel one with
/// OMPL's planner (which cannot plan its multi-arc segment).
Suite smallSuite(const test::TempDir& dir) {
  return loadSuite(dir.write("suite.yaml",
                             "experiments:\n"
                             "  - id: S\n    strategy: " +
                                 kPlanning +
                                 "sequential.yaml\n"
                                 "    planners: [tdcsp-birrt, tdcsp-rrt]\n"
                                 "  - id: P\n    strategy: " +
                                 kPlanning +
                                 "parallel.yaml\n"
                                 "    planners: [ompl-projected]\n"));
}

TEST(BenchRunnerTest, PlansChecksAndSummarisesEveryRow) {
  const test::TempDir dir;
  const Suite suite = smallSuite(dir);
  BenchOptions options;
  options.runs = 2;
  int calls = 0;
  options.progress = [&calls](const BenchProgress& p) {
    ++calls;
    EXPECT_EQ(p.done, calls);
    EXPECT_EQ(p.total, 6);
  };
  const BenchResult result = runBench(suite, options);
  EXPECT_EQ(calls, 6);
  ASSERT_EQ(result.runs.size(), 6u);
  ASSERT_EQ(result.rows.size(), 3u);
  for (std::size_t r = 0; r < 2; ++r) {
    const RowSummary& row = result.rows[r];
    EXPECT_EQ(row.runs, 2);
    EXPECT_EQ(row.successes, 2) << row.planner << ": " << row.first_failure;
    EXPECT_EQ(row.invalid, 0);
    ASSERT_TRUE(row.time.has_value());
    ASSERT_TRUE(row.check_median_s.has_value());  // every solution is checked, and timed
    EXPECT_GT(*row.check_median_s, 0);
    EXPECT_LE(row.time->p10, row.time->median);
    EXPECT_LE(row.time->median, row.time->p90);
  }
  EXPECT_EQ(result.runs[0].seed, 1u);
  EXPECT_EQ(result.runs[1].seed, 2u);
  const RowSummary& ompl = result.rows[2];
  EXPECT_EQ(ompl.unsupported, 2);
  EXPECT_EQ(ompl.successes, 0);
  EXPECT_FALSE(ompl.time.has_value());
  EXPECT_NE(ompl.first_failure.find("seed 1"), std::string::npos) << ompl.first_failure;
}

TEST(BenchRunnerTest, ThreadsDoNotChangeAnyRunsResult) {
  const test::TempDir dir;
  const Suite suite = smallSuite(dir);
  BenchOptions options;
  options.runs = 3;
  const BenchResult one = runBench(suite, options);
  options.threads = 2;
  const BenchResult two = runBench(suite, options);
  ASSERT_EQ(one.runs.size(), two.runs.size());
  for (std::size_t i = 0; i < one.runs.size(); ++i) {
    const RunOutcome& a = one.runs[i];
    const RunOutcome& b = two.runs[i];
    EXPECT_EQ(a.planner, b.planner);
    EXPECT_EQ(a.seed, b.seed);
    EXPECT_EQ(a.status, b.status) << i;
    EXPECT_EQ(a.valid, b.valid) << i;
    EXPECT_EQ(a.stats.iterations, b.stats.iterations) << i;
    EXPECT_EQ(a.stats.tree_nodes, b.stats.tree_nodes) << i;
    EXPECT_EQ(a.stats.projections, b.stats.projections) << i;
    EXPECT_EQ(a.path_digest, b.path_digest) << i;  // the same path, bit for bit
    EXPECT_EQ(a.status == planning::PlanStatus::kSolved, a.path_digest != 0) << i;
  }
  const BenchResult again = runBench(suite, options);  // and again, two threads
  for (std::size_t i = 0; i < one.runs.size(); ++i) {
    EXPECT_EQ(again.runs[i].path_digest, one.runs[i].path_digest) << i;
  }
}

TEST(BenchRunnerTest, BaselineRowsMayHaveTheirOwnRunCount) {
  const test::TempDir dir;
  const Suite suite =
      loadSuite(dir.write("suite.yaml", "experiments:\n  - id: S\n    strategy: " + kPlanning +
                                            "sequential.yaml\n"
                                            "    planners: [tdcsp-rrt, birrt, ompl-projected]\n"));
  BenchOptions options;
  options.runs = 2;
  options.baseline_runs = 1;
  options.budget_s = 1;
  const BenchResult result = runBench(suite, options);
  ASSERT_EQ(result.rows.size(), 3u);
  EXPECT_EQ(result.rows[0].runs, 2);
  EXPECT_EQ(result.rows[1].planner, "birrt");
  EXPECT_EQ(result.rows[1].runs, 1);
  EXPECT_EQ(result.rows[2].planner, "ompl-projected");
  EXPECT_EQ(result.rows[2].runs, 1);
}

TEST(BenchRunnerTest, SummaryCountsFailuresOfEachKind) {
  std::vector<RunOutcome> runs(5);
  const planning::PlanStatus statuses[] = {
      planning::PlanStatus::kSolved, planning::PlanStatus::kSolved, planning::PlanStatus::kSolved,
      planning::PlanStatus::kTimeout, planning::PlanStatus::kUnsupported};
  const bool valid[] = {true, true, false, false, false};
  const double times[] = {1.0, 3.0, 0.5, 20.0, 0.0};
  for (std::size_t i = 0; i < runs.size(); ++i) {
    runs[i] = {0, "tdcsp-birrt", i + 1, statuses[i], valid[i], valid[i] ? "" : "why", times[i], 0,
               {}};
  }
  runs.push_back({1, "tdcsp-birrt", 1, planning::PlanStatus::kSolved, true, "", 9.0, 0, {}});
  const RowSummary row = summarizeRow(runs, 0, "tdcsp-birrt");
  EXPECT_EQ(row.runs, 5);
  EXPECT_EQ(row.successes, 2);
  EXPECT_EQ(row.invalid, 1);
  EXPECT_EQ(row.unsupported, 1);
  EXPECT_DOUBLE_EQ(row.successRate(), 0.4);
  ASSERT_TRUE(row.time.has_value());
  EXPECT_DOUBLE_EQ(row.time->median, 2.0);  // of the successful runs only
  EXPECT_EQ(row.first_failure, "seed 3: why");
}

TEST(BenchRunnerTest, QuantilesInterpolateBetweenOrderStatistics) {
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.5), 2.5);
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 0.1), 1.3);
  EXPECT_DOUBLE_EQ(quantile({4, 1, 3, 2}, 1.0), 4.0);
  EXPECT_DOUBLE_EQ(quantile({7}, 0.9), 7.0);
  EXPECT_THROW(quantile({}, 0.5), UsageError);
}

TEST(BenchRunnerTest, RefusesOptionsOutOfRange) {
  const test::TempDir dir;
  const Suite suite = smallSuite(dir);
  BenchOptions options;
  options.runs = 0;
  EXPECT_THROW(runBench(suite, options), UsageError);
  options = {};
  options.threads = 0;
  EXPECT_THROW(runBench(suite, options), UsageError);
  options = {};
  options.budget_s = -1;
  EXPECT_THROW(runBench(suite, options), UsageError);
}

/// What a run's outcome says, its time and counters aside.
std::string verdict(const RunOutcome& run) {
  return std::to_string(run.experiment) + " " + run.planner + " " + std::to_string(run.seed) + " " +
         std::string(planning::toString(run.status)) + (run.valid ? " valid " : " invalid ") +
         std::to_string(run.path_digest);
}

TEST(BenchRunnerTest, AnInterruptedBenchmarkResumesToTheSameRuns) {
  const test::TempDir dir;
  const Suite suite = smallSuite(dir);
  BenchOptions options;
  options.runs = 3;
  const BenchResult whole = runBench(suite, options);
  ASSERT_FALSE(whole.interrupted);
  // interrupted once 4 runs have finished: no run starts after it
  std::atomic<bool> stop{false};
  BenchOptions first = options;
  std::vector<RunOutcome> logged;
  first.cancel = &stop;
  first.finished = [&](const RunOutcome& run) {
    logged.push_back(run);
    if (logged.size() == 4) stop = true;
  };
  const BenchResult cut = runBench(suite, first);
  EXPECT_TRUE(cut.interrupted);
  ASSERT_EQ(cut.runs.size(), 4u);
  ASSERT_EQ(logged.size(), 4u);
  // resumed from what was logged through the run log's text
  std::string text;
  for (const RunOutcome& run : logged) text += runLine(suite, run);
  const auto log = dir.write("bench.json.runs.jsonl", text + "{\"experiment\": \"S\", \"pla");
  BenchOptions second = options;
  second.done = readRunLog(suite, log);
  ASSERT_EQ(second.done.size(), 4u);  // the line the interruption cut short left out
  int ran = 0;
  second.finished = [&](const RunOutcome&) { ++ran; };
  const BenchResult resumed = runBench(suite, second);
  EXPECT_FALSE(resumed.interrupted);
  EXPECT_EQ(ran, 5);
  ASSERT_EQ(resumed.runs.size(), whole.runs.size());
  for (std::size_t k = 0; k < whole.runs.size(); ++k) {
    EXPECT_EQ(verdict(resumed.runs[k]), verdict(whole.runs[k]));
  }
  for (std::size_t r = 0; r < whole.rows.size(); ++r) {
    EXPECT_EQ(resumed.rows[r].successes, whole.rows[r].successes);
    EXPECT_EQ(resumed.rows[r].runs, whole.rows[r].runs);
  }
}

TEST(BenchRunnerTest, ARunLogWithABrokenLineInsideIsAnInputError) {
  const test::TempDir dir;
  const Suite suite = smallSuite(dir);
  const auto log = dir.write("bad.runs.jsonl", "not json\n{\"experiment\": \"S\"}\n");
  try {
    readRunLog(suite, log);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 1);
  }
}

}  // namespace
}  // namespace stratagem::experiments
