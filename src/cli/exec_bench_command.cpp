// `stratagem exec-bench`: the execution experiments run N times each (api/exec_bench.h).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <optional>
#include <string>

#include "cli_output.h"
#include "commands.h"
#include "option_checks.h"
#include "stratagem/api/exec_bench.h"
#include "stratagem/core/error.h"
#include "stratagem/core/file_output.h"

namespace stratagem::cli {
namespace {

/// Options of `stratagem exec-bench`.
struct ExecBenchCommandOptions {
  api::ExecBenchOptions bench;
  std::optional<std::filesystem::path> json;
};

/// "k/n": a count of the runs, "-" when it does not apply.
std::string countOf(int part, int whole, bool applies = true) {
  return applies ? fmt::format("{}/{}", part, whole) : "-";
}

/// The smallest of the per-arc margins, and where ("-" without any).
std::string smallestMargin(const std::map<std::string, double>& margins) {
  if (margins.empty()) return "-";
  const auto worst =
      std::min_element(margins.begin(), margins.end(),
                       [](const auto& a, const auto& b) { return a.second < b.second; });
  return fmt::format("{:.4f} ({})", worst->second, worst->first);
}

void printTable(const std::vector<api::ExecExperimentResult>& results,
                const api::ExecBenchOptions& options) {
  std::cout << fmt::format("{:<8} {:>5} {:>8} {:>8} {:>7} {:>8} {:>7} {:>10} {:>6}  {}\n", "exp",
                           "runs", "planned", "reached", "check", "passed", "lower95", "track_err",
                           "rtf", "smallest margin (where)");
  for (const api::ExecExperimentResult& r : results) {
    const int n = static_cast<int>(r.runs.size());
    std::cout << fmt::format(
        "{:<8} {:>5} {:>8} {:>8} {:>7} {:>8} {:>7.2f} {:>10.4f} {:>6.1f}  {}\n", r.experiment.id, n,
        countOf(r.planned, n), countOf(r.reached_end, n),
        countOf(r.checked_valid, n, !r.experiment.perturbed), countOf(r.passed, n), r.lower95,
        r.max_tracking_error, r.real_time_factor, smallestMargin(r.arc_margins));
  }
  std::cout << fmt::format(
      "check: the executed motion at tolerance {} (constraints, held-still joints, object poses, "
      "joint limits), velocity limits exceeded by at most {:g} of the limit, interpenetration "
      "up to {:g} m; C: the block "
      "lifted and held (no check: the world differs from the plan's scene); lower95: exact 95% "
      "Clopper-Pearson lower bound of passed/runs; track_err: largest |q - q_ref|, rad (m)\n",
      options.tolerance, options.velocity_tolerance, options.collision_tolerance);
  for (const api::ExecExperimentResult& r : results) {
    std::cout << fmt::format("{} smallest margin per arc:", r.experiment.id);
    for (const auto& [where, margin] : r.arc_margins)
      std::cout << fmt::format("  {} {:.4f};", where, margin);
    std::cout << "\n";
    for (const api::ExecRun& run : r.runs)
      if (!run.passed)
        std::cout << fmt::format("  {} seed {}: {}\n", r.experiment.id, run.seed, run.message);
  }
}

int runExecBench(ExecBenchCommandOptions options) {
  checkAsInput([&] { api::checkExecBenchOptions(options.bench); }, "exec-bench options");
  const InterruptGuard guard;
  options.bench.cancel = guard.flag();
  const auto results = api::runExecBench(options.bench, [](const std::string& id, int k, int n) {
    showProgressLine(fmt::format("exec-bench: {} run {}/{}", id, k + 1, n));
  });
  clearProgressLine();
  printTable(results, options.bench);
  if (options.json) writeFileAtomically(*options.json, api::execBenchJson(results, options.bench));
  return guard.interrupted() ? kExitInterrupted : kExitOk;
}

RegisteredCommand addExecBench(CLI::App& app) {
  auto options = std::make_shared<ExecBenchCommandOptions>();
  auto* cmd = app.add_subcommand("exec-bench", "Run the execution experiments in MuJoCo N times");
  cmd->footer(
      "Per experiment, --runs runs. A (pour-in), B (powerful pouring), D1 (two arms in\n"
      "parallel): run k plans the strategy with seed --seed + k, executes it in the plan's\n"
      "scene and checks the executed motion at --tolerance (constraints, held-still joints,\n"
      "object poses and joint limits); it passes when the end is reached, the execution\n"
      "succeeds and the check is valid. C (force grasp) and C-blind (conditional arcs off): one\n"
      "plan (seed --seed) executed in the worlds perturbed by seeds --seed + k; it passes when\n"
      "the block is lifted and held. Prints per experiment the runs, plans, ends reached, checks\n"
      "passed, passes with the exact 95% Clopper-Pearson lower bound, the largest tracking error\n"
      "(rad, m), the real-time factor and the smallest monitored margin per arc; --json writes\n"
      "stratagem.exec-bench/1. Exit 0 when run, 2 on bad input, 130 when interrupted.\n\n"
      "Example:\n  stratagem exec-bench --experiments A,C --runs 20 --json exec.json");
  api::ExecBenchOptions& b = options->bench;
  cmd->add_option("--experiments", b.experiments, "Experiments: A, B, C, C-blind, D1")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--runs", b.runs, "Runs per experiment")->capture_default_str();
  cmd->add_option("--seed", b.first_seed, "Seed of the first run (run k: seed + k)")
      ->capture_default_str();
  cmd->add_option("--budget", b.plan_budget_s, "Planning budget per plan, seconds")
      ->check(budgetSeconds())
      ->capture_default_str();
  cmd->add_option("--acceleration", b.plan_acceleration,
                  "Joint acceleration limit the plans are timed with, rad/s^2 (as plan's)")
      ->capture_default_str();
  cmd->add_option("--tolerance", b.tolerance, "Tolerance of the executed motion's check (rad, m)")
      ->capture_default_str();
  cmd->add_option("--velocity-tolerance", b.velocity_tolerance,
                  "Share by which an executed joint may exceed its velocity limit (0.01: 1 %)")
      ->capture_default_str();
  cmd->add_option("--collision-tolerance", b.collision_tolerance,
                  "How deep an executed motion may interpenetrate beyond its allowed contacts, m")
      ->capture_default_str();
  cmd->add_flag("!--no-feed-forward", b.execution.feed_forward,
                "Track the piecewise-linear plan with the position servo alone (the earlier "
                "controller)");
  addGripOption(cmd, b.execution.sim);
  cmd->add_flag("--preplan", b.execution.preplan,
                "Plan each conditional arc's continuation ahead (as execute --preplan)");
  cmd->add_option("--json", options->json, "Write the results as JSON");
  return {cmd, [options] { return runExecBench(*options); }};
}

const CommandRegistration kExecBench{47, addExecBench};

}  // namespace
}  // namespace stratagem::cli
