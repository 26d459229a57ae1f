#include "stratagem/api/exec_bench.h"

#include <fmt/format.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <nlohmann/json.hpp>

#include "stratagem/api/data_directory.h"
#include "stratagem/api/execute.h"
#include "stratagem/api/pipelines.h"
#include "stratagem/core/error.h"
#include "stratagem/execution/execution_json.h"
#include "stratagem/learning/learning_metrics.h"
#include "stratagem/validation/trajectory.h"

namespace stratagem::api {
namespace {

const ExecExperiment& experimentOf(const std::string& id) {
  for (const ExecExperiment& e : execExperiments())
    if (e.id == id) return e;
  throw UsageError("exec-bench: unknown experiment '" + id + "' (A, B, C, C-blind, D1)");
}

/// The largest |q - q_ref| of any joint over the execution's samples.
double maxTrackingError(const execution::Execution& e) {
  double worst = 0;
  for (const execution::ExecutedSample& s : e.samples)
    worst = std::max(worst, (s.q - s.q_ref).cwiseAbs().maxCoeff());
  return worst;
}

/// Per arc and node, the smallest margin the monitor saw (over its constraints).
std::map<std::string, double> arcMargins(const execution::Execution& e) {
  std::map<std::string, double> margins;
  for (const execution::MonitoredConstraint& m : e.monitor) {
    if (m.samples == 0) continue;
    const auto [at, fresh] = margins.emplace(m.where, m.min_margin);
    if (!fresh) at->second = std::min(at->second, m.min_margin);
  }
  return margins;
}

/// The validator's tolerances for an executed motion.
validation::ValidationOptions executedTolerances(const ExecBenchOptions& options) {
  const double tolerance = options.tolerance;
  validation::ValidationOptions check;
  check.velocity_tolerance = options.velocity_tolerance;
  check.collision_tolerance = options.collision_tolerance;
  check.constraint_tolerance = tolerance;
  check.hold_tolerance_rad = tolerance;
  check.object_pose_tolerance = tolerance;
  check.limit_tolerance = tolerance;
  return check;
}

std::string describe(const validation::Violation& v) {
  return fmt::format("invalid at t = {:.3f} s: {}{} (by {:.6g})", v.time,
                     v.where.empty() ? "" : v.where + ": ", v.what, v.amount);
}

/// Executes `trajectory` in `world_seed`'s perturbed world (or the plan's scene) and fills the
/// execution's part of `run`.
execution::Execution executeRun(const Problem& problem, const validation::Trajectory& trajectory,
                                const ExecExperiment& experiment, std::uint64_t seed,
                                const ExecBenchOptions& options, ExecRun& run) {
  ExecuteRequest request;
  request.options = options.execution;
  request.options.conditional_arcs = options.execution.conditional_arcs && !experiment.blind;
  request.options.cancel = options.cancel;
  request.options.progress = {};
  if (experiment.perturbed) request.perturb_seed = seed;
  ExecutedStrategy executed = executeTrajectory(problem, trajectory, request);
  const execution::Execution& e = executed.execution;
  run.reached_end = e.node_times.count(problem.expanded.nodes.back().id) > 0;
  run.succeeded = e.outcome.success;
  run.message = e.outcome.message;
  run.max_tracking_error = maxTrackingError(e);
  run.simulated_s = e.samples.empty() ? 0.0 : e.samples.back().t;
  run.wall_s = e.wall_s;
  run.arc_margins = arcMargins(e);
  return std::move(executed.execution);
}

/// Checks the executed motion of a run planned in the problem's scene.
void checkRun(const Problem& problem, const execution::Execution& e,
              const ExecBenchOptions& options, ExecRun& run) {
  const std::string text = execution::executedTrajectoryJson(e, problem.loaded.name, problem.robot);
  const validation::Trajectory executed =
      validation::parseTrajectory(text, "<executed motion>", problem.robot);
  const validation::ValidationReport report =
      checkTrajectory(problem, executed, executedTolerances(options));
  run.check_valid = report.valid();
  if (!report.valid()) run.message = describe(*report.violation);
}

/// The plan of seed `seed` as a trajectory; nullopt when none was found.
std::optional<validation::Trajectory> planRun(const Problem& problem, std::uint64_t seed,
                                              const ExecBenchOptions& options) {
  PlanRequest request;
  request.parameters.seed = seed;
  request.budget_s = options.plan_budget_s;
  request.acceleration = options.plan_acceleration;
  request.cancel = options.cancel;
  const PlannedStrategy planned = planStrategy(problem, request);
  if (!planned.solved()) return std::nullopt;
  return trajectoryOf(planned, problem);
}

void summarize(ExecExperimentResult& result) {
  double simulated = 0, wall = 0;
  for (const ExecRun& run : result.runs) {
    result.planned += run.planned;
    result.reached_end += run.reached_end;
    result.checked_valid += run.check_valid.value_or(false);
    result.passed += run.passed;
    result.max_tracking_error = std::max(result.max_tracking_error, run.max_tracking_error);
    for (const auto& [where, margin] : run.arc_margins) {
      const auto [at, fresh] = result.arc_margins.emplace(where, margin);
      if (!fresh) at->second = std::min(at->second, margin);
    }
    simulated += run.simulated_s;
    wall += run.wall_s;
  }
  const int n = static_cast<int>(result.runs.size());
  result.lower95 = n > 0 ? learning::clopperPearsonLower(result.passed, n) : 0.0;
  result.real_time_factor = wall > 0 ? simulated / wall : 0.0;
}

bool cancelled(const ExecBenchOptions& options) {
  return options.cancel != nullptr && options.cancel->load();
}

ExecExperimentResult runExperiment(const ExecExperiment& experiment,
                                   const ExecBenchOptions& options,
                                   const ExecBenchProgress& progress) {
  const std::filesystem::path data = options.data.value_or(dataDirectory());
  const Problem problem = loadProblem(data / experiment.strategy, std::nullopt, std::nullopt, {});
  ExecExperimentResult result;
  result.experiment = experiment;
  std::optional<validation::Trajectory> shared;
  if (experiment.perturbed) shared = planRun(problem, options.first_seed, options);
  for (int k = 0; k < options.runs && !cancelled(options); ++k) {
    if (progress) progress(experiment.id, k, options.runs);
    ExecRun run;
    run.seed = options.first_seed + static_cast<std::uint64_t>(k);
    const std::optional<validation::Trajectory> own =
        experiment.perturbed ? std::nullopt : planRun(problem, run.seed, options);
    const std::optional<validation::Trajectory>& plan = experiment.perturbed ? shared : own;
    run.planned = plan.has_value();
    if (!run.planned) {
      run.message = "no plan";
    } else {
      const execution::Execution e = executeRun(problem, *plan, experiment, run.seed, options, run);
      if (!experiment.perturbed && run.reached_end) checkRun(problem, e, options, run);
      run.passed = run.succeeded && (experiment.perturbed || run.check_valid.value_or(false));
    }
    if (cancelled(options)) break;  // an interrupted run is not counted
    result.runs.push_back(std::move(run));
  }
  summarize(result);
  return result;
}

nlohmann::json marginsJson(const std::map<std::string, double>& margins) {
  nlohmann::json out = nlohmann::json::object();
  for (const auto& [where, margin] : margins)
    out[where] = std::isfinite(margin) ? nlohmann::json(margin) : nlohmann::json(nullptr);
  return out;
}

nlohmann::json runJson(const ExecRun& run) {
  nlohmann::json out = {{"seed", run.seed},
                        {"planned", run.planned},
                        {"reached_end", run.reached_end},
                        {"succeeded", run.succeeded},
                        {"passed", run.passed},
                        {"message", run.message},
                        {"max_tracking_error", run.max_tracking_error},
                        {"simulated_s", run.simulated_s},
                        {"wall_s", run.wall_s},
                        {"arc_margins", marginsJson(run.arc_margins)}};
  out["check_valid"] = run.check_valid ? nlohmann::json(*run.check_valid) : nlohmann::json();
  return out;
}

}  // namespace

const std::vector<ExecExperiment>& execExperiments() {
  static const std::vector<ExecExperiment> experiments = {
      {"A", "strategies/pour_in.yaml", false, false},
      {"B", "strategies/powerful_pouring.yaml", false, false},
      {"C", "strategies/force_grasp.yaml", true, false},
      {"C-blind", "strategies/force_grasp.yaml", true, true},
      {"D1", "strategies/d1_parallel.yaml", false, false},
  };
  return experiments;
}

void checkExecBenchOptions(const ExecBenchOptions& options) {
  if (options.experiments.empty()) throw UsageError("exec-bench: no experiment to run");
  for (const std::string& id : options.experiments) experimentOf(id);
  if (options.runs < 1) throw UsageError("exec-bench: --runs must be at least 1");
  if (!(options.plan_budget_s > 0 && std::isfinite(options.plan_budget_s)))
    throw UsageError("exec-bench: the planning budget must be a number of seconds > 0");
  if (!(options.plan_acceleration > 0 && std::isfinite(options.plan_acceleration)))
    throw UsageError("exec-bench: the acceleration limit must be a number > 0");
  if (!(options.tolerance >= 0 && std::isfinite(options.tolerance)))
    throw UsageError("exec-bench: the tolerance must be a number >= 0");
  if (!(options.velocity_tolerance >= 0 && std::isfinite(options.velocity_tolerance)))
    throw UsageError("exec-bench: the velocity tolerance must be a number >= 0");
  if (!(options.collision_tolerance >= 0 && std::isfinite(options.collision_tolerance)))
    throw UsageError("exec-bench: the collision tolerance must be a number >= 0");
  execution::checkExecutionOptions(options.execution);
}

std::vector<ExecExperimentResult> runExecBench(const ExecBenchOptions& options,
                                               const ExecBenchProgress& progress) {
  checkExecBenchOptions(options);
  std::vector<ExecExperimentResult> results;
  for (const std::string& id : options.experiments) {
    if (cancelled(options)) break;
    results.push_back(runExperiment(experimentOf(id), options, progress));
  }
  return results;
}

std::string execBenchJson(const std::vector<ExecExperimentResult>& results,
                          const ExecBenchOptions& options) {
  nlohmann::json experiments = nlohmann::json::array();
  for (const ExecExperimentResult& r : results) {
    nlohmann::json runs = nlohmann::json::array();
    for (const ExecRun& run : r.runs) runs.push_back(runJson(run));
    experiments.push_back({{"id", r.experiment.id},
                           {"strategy", r.experiment.strategy},
                           {"runs", static_cast<int>(r.runs.size())},
                           {"planned", r.planned},
                           {"reached_end", r.reached_end},
                           {"checked_valid", r.checked_valid},
                           {"passed", r.passed},
                           {"lower95", r.lower95},
                           {"max_tracking_error", r.max_tracking_error},
                           {"arc_margins", marginsJson(r.arc_margins)},
                           {"real_time_factor", r.real_time_factor},
                           {"results", runs}});
  }
  const nlohmann::json out = {{"format", "stratagem.exec-bench/1"},
                              {"first_seed", options.first_seed},
                              {"plan_budget_s", options.plan_budget_s},
                              {"plan_acceleration", options.plan_acceleration},
                              {"tolerance", options.tolerance},
                              {"velocity_tolerance", options.velocity_tolerance},
                              {"collision_tolerance", options.collision_tolerance},
                              {"feed_forward", options.execution.feed_forward},
                              {"preplan", options.execution.preplan},
                              {"grip", execution::gripName(options.execution.sim.grip)},
                              {"experiments", experiments}};
  return out.dump(1) + "\n";
}

}  // namespace stratagem::api
