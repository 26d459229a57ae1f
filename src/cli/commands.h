#pragma once
/// @file The subcommands of the `stratagem` executable. Each returns the process exit code:
/// 0 success, 1 a negative answer (inconsistent, no plan), 2 bad input.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "stratagem/demos/demo_generator.h"
#include "stratagem/execution/simulated_world.h"
#include "stratagem/learning/alignment.h"
#include "stratagem/learning/strategy_learning.h"
#include "stratagem/planning/planning_problem.h"
#include "stratagem/validation/validator.h"

namespace CLI {
class App;
}

namespace stratagem::cli {

/// Exit codes shared by every subcommand.
enum ExitCode : int {
  kExitOk = 0,
  kExitNegative = 1,
  kExitBadInput = 2,
  kExitInterrupted = 130,  ///< stopped by SIGINT or SIGTERM (128 + SIGINT, as shells report)
};

/// Options of `stratagem consistent`.
struct ConsistentOptions {
  std::filesystem::path strategy;  ///< the strategy YAML
  bool json = false;               ///< print JSON on stdout instead of text
  double tick_s = 1e-6;            ///< time resolution of the decision, seconds
  double budget_s = 60.0;          ///< give up (exit 2, "undecided") after this many seconds
};

/// `stratagem consistent`: decides the temporal network of a strategy (expanded) alone.
int runConsistent(const ConsistentOptions& options);

/// Options of `stratagem dot`.
struct DotOptions {
  std::filesystem::path strategy;               ///< the strategy YAML
  std::optional<std::filesystem::path> output;  ///< .dot, .svg, .png or .pdf; stdout when unset
  bool expand = false;                          ///< draw the graph with sub-strategies inlined
};

/// `stratagem dot`: writes the strategy graph as Graphviz DOT, or renders it through `dot`.
int runDot(const DotOptions& options);

/// Options of `stratagem robot info`.
struct RobotInfoOptions {
  std::filesystem::path robot;                       ///< the robot setup YAML
  std::vector<std::filesystem::path> package_paths;  ///< where package:// URIs resolve
  bool json = false;                                 ///< print JSON instead of text
};

/// `stratagem robot info`: joints, limits, groups and sensors of a robot.
int runRobotInfo(const RobotInfoOptions& options);

/// Options of `stratagem robot check`.
struct RobotCheckOptions {
  std::filesystem::path robot;                       ///< the robot setup YAML
  std::filesystem::path scene;                       ///< the scene YAML
  std::vector<std::filesystem::path> package_paths;  ///< where package:// URIs resolve
  std::vector<std::string> config_deg;               ///< "GROUP=v1,v2,..." overrides, degrees
  bool json = false;                                 ///< print JSON instead of text
};

/// `stratagem robot check`: the collision report of one configuration in a scene.
int runRobotCheck(const RobotCheckOptions& options);

/// Options of `stratagem check`.
struct CheckOptions {
  std::filesystem::path strategy;                    ///< the strategy YAML
  std::filesystem::path trajectory;                  ///< the trajectory JSON
  std::optional<std::filesystem::path> robot;        ///< robot setup; the strategy's when unset
  std::optional<std::filesystem::path> scene;        ///< scene; the strategy's when unset
  std::vector<std::filesystem::path> package_paths;  ///< where package:// URIs resolve
  bool json = false;                                 ///< print JSON instead of text
  bool margins = false;  ///< also each constraint's smallest margin and when
  /// The validator's tolerances (--constraint-tolerance, --hold-tolerance, --object-tolerance):
  /// an executed motion is a little off where a plan is exact.
  validation::ValidationOptions tolerances;
};

/// `stratagem check`: validates a trajectory against a strategy (exit 1 at the first violation).
int runCheck(const CheckOptions& options);

/// Options of `stratagem plan`.
struct PlanOptions {
  std::filesystem::path strategy;                    ///< the strategy YAML
  std::optional<std::filesystem::path> robot;        ///< robot setup; the strategy's when unset
  std::optional<std::filesystem::path> scene;        ///< scene; the strategy's when unset
  std::vector<std::filesystem::path> package_paths;  ///< where package:// URIs resolve
  std::filesystem::path output;  ///< the trajectory JSON to write; empty: NAME.trajectory.json
  std::string planner = "tdcsp-birrt";     ///< a planner name
  planning::PlannerParameters parameters;  ///< seed, tick, step, projector, ...
  double budget_s = 20;                    ///< planning time budget, seconds
  bool shortcut = true;                    ///< shorten the path (keeps validity)
  bool retime = true;  ///< time it within velocity/acceleration limits (keeps node times valid)
  double acceleration = 4.0;  ///< joint acceleration limit for the timing, rad/s^2
};
/// `stratagem plan`: plans a strategy and writes the trajectory (exit 1 when no plan).
int runPlan(const PlanOptions& options);

/// Options of `stratagem bench`.
struct BenchCommandOptions {
  std::filesystem::path suite;  ///< the suite YAML; empty: the shipped data/experiments.yaml
  std::vector<std::string> experiments;       ///< ids to run; all when empty
  std::vector<std::string> planners;          ///< planners to run; all when empty
  int runs = 10;                              ///< seeds 1..runs per experiment and planner
  int baseline_runs = 0;                      ///< runs of the plain baseline rows (0: --runs)
  double budget_s = 20;                       ///< time budget of each run, seconds
  int threads = 0;                            ///< runs at once; 0: one per core
  planning::PlannerParameters parameters;     ///< for every run (the seed is the run's)
  std::optional<std::filesystem::path> json;  ///< write stratagem.bench/1 JSON here
  /// Resume the benchmark whose JSON goes here: skip the runs its run log holds.
  std::optional<std::filesystem::path> resume;
  bool markdown = false;  ///< print the table as Markdown
};

/// `stratagem bench`: runs the suite and prints Table II beside the paper's figures (exit 1
/// when the validator refused a solution, 130 when SIGINT or SIGTERM stopped it).
int runBench(const BenchCommandOptions& options);

/// The planner's tuning options (tick, step, projection, seed, ...), shared by the commands that
/// plan: declares them on `cmd`, writing into `parameters`.
void addPlannerParameters(CLI::App* cmd, planning::PlannerParameters& parameters);

/// `--grip weld|fingers` (how grasps hold their objects in MuJoCo), shared by `execute` and
/// `exec-bench`: declares it on `cmd`, writing into `sim`.
void addGripOption(CLI::App* cmd, execution::SimOptions& sim);

/// The choices of alignment and learning shared by `learn` and `learn-eval` (the node-count
/// rule, the refinement rounds, region growth): declares them on `cmd`.
void addLearningChoices(CLI::App* cmd, learning::LearningOptions& learning,
                        learning::AlignmentOptions& alignment);

/// How demo-gen varies its scenes (jitter, yaw, task area, grasp yaw), shared by `demo-gen` and
/// `learn-eval`: declares them on `cmd`.
void addPlacementChoices(CLI::App* cmd, demos::DemoGenOptions& generator);

/// A subcommand declared in its own file: the command and how to run it once it is parsed.
struct RegisteredCommand {
  CLI::App* command = nullptr;  ///< as CLI::App::add_subcommand returned it
  std::function<int()> run;     ///< runs the command with the parsed options (an exit code)
};

/// Declares a command on the application: adds the subcommand and its options (owned by the
/// returned `run`).
using CommandAdder = RegisteredCommand (*)(CLI::App& app);

/// Registers a command at static initialisation, so that a new command is one new file:
/// `const CommandRegistration kLearn{30, addLearn};`. `order` places it in `stratagem --help`
/// after the built-in commands, lower first.
struct CommandRegistration {
  CommandRegistration(int order, CommandAdder add);
};

/// The registered commands, by increasing order.
std::vector<std::pair<int, CommandAdder>> registeredCommands();

}  // namespace stratagem::cli
