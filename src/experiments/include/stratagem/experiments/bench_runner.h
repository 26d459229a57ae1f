#pragma once
/// @file Runs a suite: every experiment N times per planner with seeds 1..N, each solution
/// re-checked by the independent validator (a solution that fails the check is a failure),
/// one run per thread. A run's result depends on its experiment, planner and seed only (and on
/// the time budget), never on the number of threads or on the other runs.

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stratagem/experiments/suite.h"
#include "stratagem/planning/planner.h"
#include "stratagem/planning/planning_problem.h"

namespace stratagem::experiments {

/// What one planner run gave.
struct RunOutcome {
  std::size_t experiment = 0;  ///< index into the suite's experiments
  std::string planner;         ///< planner name
  std::uint64_t seed = 0;      ///< the run's seed
  planning::PlanStatus status = planning::PlanStatus::kTimeout;  ///< the planner's verdict
  bool valid = false;   ///< solved, and the validator found nothing wrong
  std::string failure;  ///< why it is not a success: status message or violation
  double time_s = 0;    ///< wall time of planning the strategy, seconds
  /// Wall time the independent validator took to check the planner's raw path (solved runs;
  /// 0 otherwise), seconds: the cost of merely proving the answer.
  double check_s = 0;
  planning::PlanStats stats;  ///< what the planner did
  /// A digest of the solved path (every configuration's bits and every node tick; 0 when not
  /// solved): equal digests, the same plan.
  std::uint64_t path_digest = 0;
  /// A success: solved and valid.
  bool success() const { return status == planning::PlanStatus::kSolved && valid; }
};

/// Quantiles of the planning times of a row's successful runs.
struct TimeSummary {
  double median = 0;  ///< seconds
  double p10 = 0;     ///< seconds
  double p90 = 0;     ///< seconds
};

/// One row of the table: an experiment and a planner over all seeds.
struct RowSummary {
  std::size_t experiment = 0;       ///< index into the suite's experiments
  std::string planner;              ///< planner name
  int runs = 0;                     ///< runs made
  int successes = 0;                ///< solved and valid
  int invalid = 0;                  ///< solved, but the validator found a violation
  int unsupported = 0;              ///< the planner cannot plan this experiment
  std::optional<TimeSummary> time;  ///< of the successful runs; none without a success
  /// Median check_s of the successful runs (none without a success or a check time).
  std::optional<double> check_median_s;
  std::string first_failure;  ///< seed and reason of the first failed run, if any
  /// successes / runs (0 for no runs).
  double successRate() const { return runs > 0 ? static_cast<double>(successes) / runs : 0.0; }
};

/// Where a benchmark is, for a progress display.
struct BenchProgress {
  int done = 0;          ///< runs finished
  int total = 0;         ///< runs in all
  int successes = 0;     ///< of the finished runs
  double elapsed_s = 0;  ///< wall time since the benchmark began
};

/// Whether `planner` is a peer's baseline (the plain BiRRT or OMPL's projected RRTConnect),
/// not one of ours: its rows may have their own run count, as their runs mostly end at the
/// budget.
bool isBaselinePlanner(std::string_view planner);

/// How a suite is run.
struct BenchOptions {
  int runs = 10;  ///< seeds 1..runs per experiment and planner (>= 1)
  /// Seeds 1..baseline_runs for the baselines' rows instead (isBaselinePlanner; 0: runs).
  int baseline_runs = 0;
  double budget_s = 20;                    ///< time budget of each run, seconds (> 0)
  int threads = 1;                         ///< runs made at once, one per thread (>= 1)
  planning::PlannerParameters parameters;  ///< for every run; the seed is the run's
  /// Called after every finished run, from the thread that made it, one call at a time.
  std::function<void(const BenchProgress&)> progress;
  /// Called with every run as it finishes (before `progress`), one call at a time: where a
  /// caller saves it, so that an interrupted benchmark can be resumed.
  std::function<void(const RunOutcome&)> finished;
  /// Runs already made (a resumed benchmark): their experiment, planner and seed are not run
  /// again, and they count as made. Runs of seeds or rows the options do not ask for are left out.
  std::vector<RunOutcome> done;
  /// When set, no run starts after it becomes true, and the running ones stop at once and are
  /// abandoned (not counted, not passed to `finished`); must outlive the call.
  const std::atomic<bool>* cancel = nullptr;
};

/// All runs and the table made of them.
struct BenchResult {
  std::vector<RunOutcome> runs;  ///< experiment by experiment, planner by planner, seed by seed
  std::vector<RowSummary> rows;  ///< one per experiment and planner, in suite order
  double wall_s = 0;             ///< wall time of the whole benchmark
  bool interrupted = false;      ///< the cancel flag stopped it: some runs are missing
};

/// Runs every experiment of `suite` with each of its planners for seeds 1..options.runs (the
/// runs of options.done taken as made). Throws UsageError for options out of range and
/// InputError when an experiment's files do not load. `runs` holds the runs made (all of them
/// unless interrupted), in job order.
BenchResult runBench(const Suite& suite, const BenchOptions& options);

/// The row of `experiment` and `planner` made of `runs` (others in the list are ignored).
RowSummary summarizeRow(const std::vector<RunOutcome>& runs, std::size_t experiment,
                        const std::string& planner);

/// The p-quantile (p in [0, 1]) of `values` by linear interpolation between order statistics;
/// UsageError when empty.
double quantile(std::vector<double> values, double p);

}  // namespace stratagem::experiments
