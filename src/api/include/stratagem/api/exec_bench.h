#pragma once
/// @file `exec-bench`: the execution experiments (README "Execution in simulation") run N times
/// each, in one process: plan, execute in MuJoCo, check the executed motion.
///
/// - A (pour-in), B (powerful pouring), D1 (two arms in parallel): run k plans its strategy with
///   seed first_seed + k, executes the plan in the plan's scene and checks the executed motion
///   with the executed-motion tolerances (constraints, held-still joints, object poses, joint
///   limits; velocity limits and collisions apart); it passes when the execution reached the end,
///   succeeded and the check is valid.
/// - C (force grasp) and C-blind (its ablation, conditional arcs off): the strategy planned
///   once (seed first_seed), run k executes it in the world perturbed by seed first_seed + k;
///   it passes when the execution succeeded (the block lifted and held after settling). Its
///   executed motion is not checked: the checker knows only the plan's scene, not the world.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "stratagem/execution/executor.h"

namespace stratagem::api {

/// One experiment of exec-bench.
struct ExecExperiment {
  std::string id;          ///< A, B, C, C-blind, D1
  std::string strategy;    ///< its strategy file, relative to the data directory
  bool perturbed = false;  ///< one plan, executed in perturbed worlds (C); else a plan per run
  bool blind = false;      ///< conditional arcs off (the ablation)
};

/// The experiments exec-bench knows, in table order.
const std::vector<ExecExperiment>& execExperiments();

/// How exec-bench runs.
struct ExecBenchOptions {
  std::vector<std::string> experiments = {"A", "B", "C", "C-blind", "D1"};  ///< ids to run
  int runs = 20;                 ///< runs per experiment (>= 1)
  std::uint64_t first_seed = 1;  ///< run k uses seed first_seed + k
  double plan_budget_s = 20;     ///< planning budget of one plan, seconds
  double plan_acceleration = 4;  ///< joint acceleration limit the plans are timed with, rad/s^2
  /// The executed-motion tolerance of the check: constraints, held-still joints, object poses
  /// and joint limits alike (rad, m); velocity limits keep the validator's own 1e-6.
  double tolerance = 0.01;
  /// The share by which an executed joint may exceed its URDF velocity limit (the validator's
  /// own 1e-6 by default: a motion that follows a plan timed at the limits exceeds it a little
  /// wherever the plan's speed changes, since a smooth curve through the plan's points at
  /// their times must go faster somewhere than the fastest of its segments' average).
  double velocity_tolerance = 1e-6;
  /// How deep an executed motion may interpenetrate beyond its allowed contacts, metres (the
  /// validator's own 0 by default: plans graze obstacles, executions then touch them by
  /// micrometres).
  double collision_tolerance = 0;
  execution::ExecutionOptions execution;  ///< the executor's (cancel and progress are set here)
  /// Where data/strategies is; api::dataDirectory() when unset.
  std::optional<std::filesystem::path> data;
  const std::atomic<bool>* cancel = nullptr;  ///< stops it between and inside runs once true
};

/// Throws UsageError naming the option when one is out of range or an id is unknown.
void checkExecBenchOptions(const ExecBenchOptions& options);

/// What one run gave.
struct ExecRun {
  std::uint64_t seed = 0;           ///< the plan's seed (A, B, D1) or the world's (C)
  bool planned = false;             ///< a plan was found
  bool reached_end = false;         ///< the execution reached the strategy's end node
  bool succeeded = false;           ///< the execution's outcome
  std::optional<bool> check_valid;  ///< the executed motion's check (A, B, D1)
  bool passed = false;              ///< what the experiment counts (see the file comment)
  std::string message;              ///< the first violation, the failure, or the outcome
  double max_tracking_error = 0;    ///< largest |q - q_ref| of any joint over the run, rad (m)
  double simulated_s = 0;           ///< seconds simulated
  double wall_s = 0;                ///< wall-clock seconds of the execution (planning excluded)
  std::map<std::string, double> arc_margins;  ///< per arc and node: the smallest monitored margin
};

/// One experiment's runs and their summary.
struct ExecExperimentResult {
  ExecExperiment experiment;      ///< which
  std::vector<ExecRun> runs;      ///< in seed order
  int planned = 0;                ///< runs with a plan
  int reached_end = 0;            ///< runs that reached the end node
  int checked_valid = 0;          ///< runs whose executed motion passed the check
  int passed = 0;                 ///< runs that passed
  double lower95 = 0;             ///< exact (Clopper–Pearson) 95% lower bound of passed / runs
  double max_tracking_error = 0;  ///< over the runs, rad (m)
  std::map<std::string, double> arc_margins;  ///< per arc and node: the smallest over the runs
  double real_time_factor = 0;                ///< simulated seconds per wall second, over the runs
};

/// Progress: experiment id, run index (0-based), runs.
using ExecBenchProgress = std::function<void(const std::string&, int, int)>;

/// Runs the experiments of `options` (checkExecBenchOptions first). Stops early, keeping the
/// finished runs, once options.cancel is true. InputError as the loaders give.
std::vector<ExecExperimentResult> runExecBench(const ExecBenchOptions& options,
                                               const ExecBenchProgress& progress = {});

/// The results as `stratagem.exec-bench/1` JSON text (README "Execution in simulation").
std::string execBenchJson(const std::vector<ExecExperimentResult>& results,
                          const ExecBenchOptions& options);

}  // namespace stratagem::api
