#include "stratagem/experiments/bench_runner.h"

#include <fmt/format.h>

#include <algorithm>
#include <atomic>
#include <chrono>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <thread>
#include <tuple>

#include "stratagem/core/error.h"
#include "stratagem/core/termination.h"
#include "stratagem/planning/strategy_planner.h"
#include "stratagem/planning/trajectory_writer.h"
#include "stratagem/robot/robot_model.h"
#include "stratagem/robot/scene.h"
#include "stratagem/strategy/hierarchy.h"
#include "stratagem/strategy/strategy_io.h"
#include "stratagem/validation/trajectory.h"
#include "stratagem/validation/validator.h"

namespace stratagem::experiments {
namespace {

using Clock = std::chrono::steady_clock;

double secondsSince(Clock::time_point start) {
  return std::chrono::duration<double>(Clock::now() - start).count();
}

/// An experiment's strategy, robot and scene, loaded by one thread for itself.
struct LoadedExperiment {
  strategy::StrategyGraph expanded;
  robot::RobotModel robot;
  robot::Scene scene;
  Eigen::VectorXd start;
};

std::unique_ptr<LoadedExperiment> loadExperiment(const Experiment& experiment) {
  const strategy::StrategyGraph loaded = strategy::loadStrategy(experiment.strategy);
  if (loaded.robot.empty() || loaded.scene.empty()) {
    throw InputError({experiment.strategy.string()},
                     "a benchmarked strategy must name its robot and scene", "robot");
  }
  auto robot = robot::RobotModel::load(loaded.robot, {});
  auto scene = robot::loadScene(loaded.scene);
  Eigen::VectorXd start = robot::startConfiguration(robot, scene);
  return std::make_unique<LoadedExperiment>(LoadedExperiment{
      strategy::expandHierarchy(loaded), std::move(robot), std::move(scene), std::move(start)});
}

/// One entry of the work list.
struct Job {
  std::size_t experiment;
  std::string planner;
  std::uint64_t seed;
};

std::vector<Job> jobsOf(const Suite& suite, const BenchOptions& options) {
  std::vector<Job> jobs;
  for (std::size_t e = 0; e < suite.experiments.size(); ++e) {
    for (const std::string& planner : suite.experiments[e].planners) {
      const int runs = isBaselinePlanner(planner) && options.baseline_runs > 0
                           ? options.baseline_runs
                           : options.runs;
      for (int seed = 1; seed <= runs; ++seed) {
        jobs.push_back({e, planner, static_cast<std::uint64_t>(seed)});
      }
    }
  }
  return jobs;
}

/// The validator's verdict on a solved plan (empty when valid, else the first violation) and the
/// seconds the check itself took (the trajectory file's text aside).
std::pair<std::string, double> violationOf(const LoadedExperiment& loaded,
                                           const planning::Plan& plan, const Job& job) {
  const std::string json =
      planning::trajectoryJson(planning::toTimedPath(plan), loaded.expanded.name, loaded.robot,
                               {job.planner, job.seed, plan.stats});
  const validation::Trajectory trajectory =
      validation::parseTrajectory(json, "(planned trajectory)", loaded.robot);
  const Clock::time_point began = Clock::now();
  const validation::ValidationReport report =
      validation::validate(loaded.expanded, loaded.robot, loaded.scene, trajectory);
  const double check_s = secondsSince(began);
  if (report.valid()) return {"", check_s};
  const validation::Violation& v = *report.violation;
  return {fmt::format("check: {} at {:.3f} s{}{}", validation::toString(v.kind), v.time,
                      v.where.empty() ? "" : ", " + v.where, v.what.empty() ? "" : ": " + v.what),
          check_s};
}

/// FNV-1a over the bytes of every configuration and every node's tick, in order.
std::uint64_t pathDigest(const planning::Plan& plan) {
  std::uint64_t hash = 1469598103934665603ull;
  const auto mix = [&hash](const void* data, std::size_t size) {
    const auto* bytes = static_cast<const unsigned char*>(data);
    for (std::size_t i = 0; i < size; ++i) hash = (hash ^ bytes[i]) * 1099511628211ull;
  };
  for (const Eigen::VectorXd& q : plan.configurations) {
    mix(q.data(), sizeof(double) * static_cast<std::size_t>(q.size()));
  }
  for (const auto& [id, tick] : plan.node_ticks) {
    mix(id.data(), id.size());
    mix(&tick, sizeof tick);
  }
  return hash;
}

/// The index of options.done's run of `job`, or nullopt.
std::optional<std::size_t> doneRun(const BenchOptions& options, const Job& job) {
  for (std::size_t k = 0; k < options.done.size(); ++k) {
    const RunOutcome& run = options.done[k];
    if (run.experiment == job.experiment && run.planner == job.planner && run.seed == job.seed)
      return k;
  }
  return std::nullopt;
}

RunOutcome runOne(const LoadedExperiment& loaded, const Job& job, const BenchOptions& options) {
  planning::StrategyPlanOptions plan_options;
  plan_options.planner = job.planner;
  plan_options.parameters = options.parameters;
  plan_options.parameters.seed = job.seed;
  const Clock::time_point began = Clock::now();
  const planning::Plan plan = planning::planStrategy(
      loaded.robot, loaded.scene, loaded.expanded, loaded.start, plan_options,
      Termination::timeBudget(options.budget_s).withCancelFlag(options.cancel));
  RunOutcome outcome{job.experiment, job.planner,         job.seed, plan.status, false,
                     plan.message,   secondsSince(began), 0,        plan.stats};
  if (plan.solved()) {
    std::tie(outcome.failure, outcome.check_s) = violationOf(loaded, plan, job);
    outcome.valid = outcome.failure.empty();
    outcome.path_digest = pathDigest(plan);
  } else if (outcome.failure.empty()) {
    outcome.failure = planning::toString(plan.status);
  }
  return outcome;
}

void checkOptions(const BenchOptions& options) {
  if (options.runs < 1) throw UsageError("runBench: runs must be >= 1");
  if (!(options.budget_s > 0)) throw UsageError("runBench: budget_s must be > 0");
  if (options.threads < 1) throw UsageError("runBench: threads must be >= 1");
  if (options.baseline_runs < 0) throw UsageError("runBench: baseline_runs must be >= 0");
  planning::checkParameters(options.parameters);
}

}  // namespace

bool isBaselinePlanner(std::string_view planner) {
  return planner == "birrt" || planner == "ompl-projected";
}

BenchResult runBench(const Suite& suite, const BenchOptions& options) {
  checkOptions(options);
  const std::vector<Job> jobs = jobsOf(suite, options);
  const Clock::time_point began = Clock::now();
  BenchResult result;
  std::vector<std::optional<RunOutcome>> runs(jobs.size());
  std::vector<std::size_t> todo;
  BenchProgress progress{0, static_cast<int>(jobs.size()), 0, 0};
  for (std::size_t j = 0; j < jobs.size(); ++j) {
    if (const auto k = doneRun(options, jobs[j])) {
      runs[j] = options.done[*k];
      ++progress.done;
      progress.successes += runs[j]->success() ? 1 : 0;
    } else {
      todo.push_back(j);
    }
  }
  const auto cancelled = [&] { return options.cancel && options.cancel->load(); };
  std::atomic<std::size_t> next{0};
  std::mutex report_mutex;
  std::exception_ptr error;

  const auto worker = [&] {
    std::map<std::size_t, std::unique_ptr<LoadedExperiment>> loaded;  // this thread's own copies
    try {
      for (std::size_t t = next++; t < todo.size() && !cancelled(); t = next++) {
        const std::size_t j = todo[t];
        auto& mine = loaded[jobs[j].experiment];
        if (!mine) mine = loadExperiment(suite.experiments[jobs[j].experiment]);
        RunOutcome outcome = runOne(*mine, jobs[j], options);
        if (cancelled()) break;  // stopped midway: abandoned
        const std::lock_guard<std::mutex> lock(report_mutex);
        runs[j] = std::move(outcome);
        if (options.finished) options.finished(*runs[j]);
        ++progress.done;
        progress.successes += runs[j]->success() ? 1 : 0;
        progress.elapsed_s = secondsSince(began);
        if (options.progress) options.progress(progress);
      }
    } catch (...) {
      const std::lock_guard<std::mutex> lock(report_mutex);
      if (!error) error = std::current_exception();
      next = todo.size();  // the others stop after their current run
    }
  };
  std::vector<std::thread> threads;
  const int count = std::min<int>(options.threads, static_cast<int>(todo.size()));
  for (int t = 0; t < count; ++t) threads.emplace_back(worker);
  for (std::thread& thread : threads) thread.join();
  if (error) std::rethrow_exception(error);
  for (auto& run : runs) {
    if (run) result.runs.push_back(std::move(*run));
  }
  result.interrupted = result.runs.size() < jobs.size();

  for (std::size_t e = 0; e < suite.experiments.size(); ++e) {
    for (const std::string& planner : suite.experiments[e].planners) {
      result.rows.push_back(summarizeRow(result.runs, e, planner));
    }
  }
  result.wall_s = secondsSince(began);
  return result;
}

RowSummary summarizeRow(const std::vector<RunOutcome>& runs, std::size_t experiment,
                        const std::string& planner) {
  RowSummary row;
  row.experiment = experiment;
  row.planner = planner;
  std::vector<double> times, checks;
  for (const RunOutcome& run : runs) {
    if (run.experiment != experiment || run.planner != planner) continue;
    ++row.runs;
    if (run.success()) {
      ++row.successes;
      times.push_back(run.time_s);
      if (run.check_s > 0) checks.push_back(run.check_s);
      continue;
    }
    if (run.status == planning::PlanStatus::kSolved) ++row.invalid;
    if (run.status == planning::PlanStatus::kUnsupported) ++row.unsupported;
    if (row.first_failure.empty()) {
      row.first_failure = fmt::format("seed {}: {}", run.seed, run.failure);
    }
  }
  if (!times.empty()) {
    row.time = TimeSummary{quantile(times, 0.5), quantile(times, 0.1), quantile(times, 0.9)};
  }
  if (!checks.empty()) row.check_median_s = quantile(checks, 0.5);
  return row;
}

double quantile(std::vector<double> values, double p) {
  if (values.empty()) throw UsageError("quantile of no values");
  std::sort(values.begin(), values.end());
  const double position = std::clamp(p, 0.0, 1.0) * static_cast<double>(values.size() - 1);
  const auto below = static_cast<std::size_t>(std::floor(position));
  const std::size_t above = std::min(below + 1, values.size() - 1);
  const double fraction = position - static_cast<double>(below);
  return values[below] + fraction * (values[above] - values[below]);
}

}  // namespace stratagem::experiments
