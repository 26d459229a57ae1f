// `stratagem bench`: the paper's experiments as a benchmark (Table II), ours beside the paper's.
#include <fmt/format.h>

#include <optional>

#include <algorithm>
#include <fstream>
#include <iostream>
#include <thread>

#include "cli_output.h"
#include "commands.h"
#include "stratagem/api/data_directory.h"
#include "stratagem/core/error.h"
#include "stratagem/core/file_output.h"
#include "stratagem/experiments/bench_report.h"
#include "stratagem/experiments/bench_runner.h"
#include "stratagem/experiments/suite.h"

namespace stratagem::cli {
namespace {

std::string clockText(double seconds) {
  const auto s = static_cast<long long>(seconds + 0.5);
  return s >= 3600 ? fmt::format("{}h{:02}m", s / 3600, s / 60 % 60)
                   : fmt::format("{}m{:02}s", s / 60, s % 60);
}

/// A progress bar with an ETA on a terminal (stderr); elsewhere a line at every tenth.
class ProgressBar {
 public:
  ProgressBar() : terminal_(isatty(STDERR_FILENO) != 0) {}
  void show(const experiments::BenchProgress& p) {
    const double eta = p.elapsed_s / p.done * (p.total - p.done);
    const std::string text =
        fmt::format("{}/{} runs, {} solved, {} elapsed, ETA {}", p.done, p.total, p.successes,
                    clockText(p.elapsed_s), clockText(eta));
    if (terminal_) {
      const int filled = 30 * p.done / p.total;
      std::cerr << fmt::format("\r[{}{}] {}   ", std::string(filled, '#'),
                               std::string(30 - filled, '.'), text)
                << std::flush;
    } else if (10 * p.done / p.total > 10 * (p.done - 1) / p.total) {
      std::cerr << text << "\n";
    }
  }
  void clear() {
    if (terminal_) std::cerr << "\r" << std::string(100, ' ') << "\r" << std::flush;
  }

 private:
  bool terminal_;
};

experiments::BenchOptions runnerOptions(const BenchCommandOptions& options) {
  if (options.runs < 1)
    throw InputError({}, "must be at least 1", "--runs", std::to_string(options.runs));
  if (!(options.budget_s > 0)) {
    throw InputError({}, "must be positive", "--budget", fmt::format("{}", options.budget_s));
  }
  if (options.baseline_runs < 0) {
    throw InputError({}, "must be 0 (as --runs) or more", "--baseline-runs",
                     std::to_string(options.baseline_runs));
  }
  if (options.threads < 0) {
    throw InputError({}, "must be 0 (one per core) or more", "--threads",
                     std::to_string(options.threads));
  }
  checkAsInput([&] { planning::checkParameters(options.parameters); }, "planner parameters");
  experiments::BenchOptions runner;
  runner.runs = options.runs;
  runner.baseline_runs = options.baseline_runs;
  runner.budget_s = options.budget_s;
  runner.threads = options.threads > 0
                       ? options.threads
                       : std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  runner.parameters = options.parameters;
  return runner;
}

}  // namespace

int runBench(const BenchCommandOptions& options) {
  experiments::BenchOptions runner = runnerOptions(options);
  const experiments::Suite suite = experiments::selectExperiments(
      experiments::loadSuite(options.suite.empty() ? api::dataDirectory() / "experiments.yaml"
                                                   : options.suite),
      options.experiments, options.planners);
  const std::optional<std::filesystem::path> json = options.resume ? options.resume : options.json;
  std::optional<AppendOnlyFile> log;
  if (json) {
    const std::filesystem::path file = experiments::runLogOf(*json);
    if (options.resume) runner.done = experiments::readRunLog(suite, file);
    log.emplace(file, options.resume.has_value());
    runner.finished = [&](const experiments::RunOutcome& run) {
      log->append(experiments::runLine(suite, run));
    };
  }
  const InterruptGuard guard;
  runner.cancel = guard.flag();
  std::size_t rows = 0;
  for (const auto& e : suite.experiments) rows += e.planners.size();
  std::cerr << fmt::format(
      "{} experiment(s), {} row(s), {} run(s) per row, budget {} s, {} thread(s)\n",
      suite.experiments.size(), rows, runner.runs, runner.budget_s, runner.threads);
  ProgressBar bar;
  runner.progress = [&bar](const experiments::BenchProgress& p) { bar.show(p); };
  const experiments::BenchResult result = experiments::runBench(suite, runner);
  bar.clear();
  if (result.interrupted) {
    std::cout << fmt::format("interrupted: the table holds the {} run(s) that finished{}\n\n",
                             result.runs.size(),
                             json ? "; resume with --resume " + json->string() : "");
  }

  const std::string machine = experiments::machineDescription();
  const std::string baseline =
      runner.baseline_runs > 0 ? fmt::format(" ({} for the baselines)", runner.baseline_runs) : "";
  std::cout << fmt::format("{} runs per row{}, budget {} s, {} thread(s), {} in all; {}\n\n",
                           runner.runs, baseline, runner.budget_s, runner.threads,
                           clockText(result.wall_s), machine);
  std::cout << experiments::formatTable(
      suite, result,
      options.markdown ? experiments::TableStyle::kMarkdown : experiments::TableStyle::kText);
  int refused = 0;
  for (const auto& row : result.rows) {
    refused += row.invalid;
    if (!row.first_failure.empty() && row.successes < row.runs) {
      std::cout << fmt::format("{} {}: first failure {}\n", suite.experiments[row.experiment].id,
                               row.planner, row.first_failure);
    }
  }
  if (json) {
    writeFileAtomically(*json, experiments::benchJson(suite, result, runner, machine));
    std::cout << "results: " << json->string() << "\n";
  }
  if (result.interrupted) return kExitInterrupted;
  return refused > 0 ? kExitNegative : kExitOk;
}

}  // namespace stratagem::cli
