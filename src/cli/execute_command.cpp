// `stratagem execute`: a planned trajectory run in MuJoCo, the strategy graph walked as it goes.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cmath>
#include <iostream>
#include <memory>
#include <optional>

#include "cli_output.h"
#include "commands.h"
#include "stratagem/api/execute.h"
#include "stratagem/core/error.h"
#include "stratagem/validation/trajectory.h"

namespace stratagem::cli {
namespace {

/// Options of `stratagem execute`.
struct ExecuteOptions {
  std::filesystem::path strategy;
  std::filesystem::path trajectory;
  std::optional<std::filesystem::path> robot;
  std::optional<std::filesystem::path> scene;
  std::vector<std::filesystem::path> package_paths;
  std::filesystem::path output;
  std::optional<std::filesystem::path> executed_trajectory;
  api::ExecuteRequest request;
};

int runExecute(ExecuteOptions options) {
  checkAsInput([&] { execution::checkExecutionOptions(options.request.options); },
               "execute options");
  const api::Problem problem =
      api::loadProblem(options.strategy, options.robot, options.scene, options.package_paths);
  const validation::Trajectory trajectory =
      validation::loadTrajectory(options.trajectory, problem.robot);
  const InterruptGuard guard;
  options.request.options.cancel = guard.flag();
  options.request.options.progress = [](double t, double limit) {
    showProgressLine(fmt::format("executing: {:.0f} s simulated (at most {:.0f})", t, limit));
  };
  const api::ExecutedStrategy executed =
      api::executeTrajectory(problem, trajectory, options.request);
  clearProgressLine();
  api::writeExecution(options.output, executed, problem, options.request);
  if (options.executed_trajectory) {
    api::writeExecutedTrajectory(*options.executed_trajectory, executed, problem);
  }
  const execution::Execution& e = executed.execution;
  for (const execution::ExecutionEvent& event : e.events) {
    if (event.kind == "node" || event.kind == "attach" || event.kind == "detach") continue;
    std::cout << fmt::format(
        "  t = {:7.3f} s  {} {}{}\n", event.t, event.kind,
        event.kind == "conditional_arc" ? event.from + " -> " + event.to : event.node,
        event.message.empty() ? "" : ": " + event.message);
  }
  std::cout << fmt::format("{}: {} (wall {:.2f} s for {:.2f} s simulated) -> {}\n",
                           e.outcome.success ? "succeeded" : "failed", e.outcome.message, e.wall_s,
                           e.samples.empty() ? 0.0 : e.samples.back().t, options.output.string());
  if (guard.interrupted()) return kExitInterrupted;
  return e.outcome.success ? kExitOk : kExitNegative;
}

}  // namespace

void addGripOption(CLI::App* cmd, execution::SimOptions& sim) {
  cmd->add_option_function<std::string>(
         "--grip",
         [&sim](const std::string& name) { sim.grip = execution::gripNamed(name, "--grip"); },
         "How grasps hold their objects: weld (a weld equality switched on at an attach, off at "
         "a detach) | fingers (no weld: the fingers' contacts with friction hold it, elliptic "
         "cones, condim 4, mu 1; from the attach on, the hand joints that closed into it squeeze "
         "with 1 N m until the detach; an object held from the start must be gripped there)")
      ->check(CLI::IsMember({"weld", "fingers"}))
      ->default_str("weld");
}

namespace {

RegisteredCommand addExecute(CLI::App& app) {
  auto options = std::make_shared<ExecuteOptions>();
  auto* cmd = app.add_subcommand("execute", "Run a planned trajectory in MuJoCo");
  cmd->footer(
      "Builds the MuJoCo world from the robot (URDF inertials, joint limits, mimic joints as\n"
      "joint equalities, position servos with gravity compensation) and the scene (fixed\n"
      "objects static, grasped ones free bodies, held ones welded; with --grip fingers no weld:\n"
      "the fingers' friction holds them), tracks the trajectory at the control rate and walks\n"
      "the strategy graph: attaches and detaches at their nodes, an arc into a node with\n"
      "conditional arcs ends as soon as the highest-priority condition holds (a guard), the\n"
      "valid conditional arc of highest priority is taken, and the rest is planned again\n"
      "from the simulated state after a guard, a jump or lost tracking. Every\n"
      "arc's constraints are monitored. --world gives the world as it really is (a scene\n"
      "file: the same objects, elsewhere); --perturb SEED draws one (the grasped objects moved\n"
      "by up to --perturb-xy across and --perturb-z up or down). Writes\n"
      "stratagem.execution/1; --executed-trajectory writes the executed motion for `check`.\n"
      "Exit 0 success, 1 failed execution, 2 bad input, 130 interrupted.\n\n"
      "Example:\n  stratagem plan data/strategies/force_grasp.yaml -o fg.json\n"
      "  stratagem execute data/strategies/force_grasp.yaml fg.json --perturb 3 -o fg.exec.json");
  cmd->add_option("STRATEGY", options->strategy, "Strategy YAML file")->required();
  cmd->add_option("TRAJECTORY", options->trajectory, "Trajectory JSON (from `plan`)")->required();
  cmd->add_option("-o,--output", options->output, "Execution JSON to write")->required();
  cmd->add_option("--robot", options->robot, "Robot setup YAML (default: the strategy's)");
  cmd->add_option("--scene", options->scene, "Scene planned in (default: the strategy's)");
  cmd->add_option("--world", options->request.world, "The world as it really is (a scene YAML)");
  cmd->add_option("--perturb", options->request.perturb_seed,
                  "Draw the world from this seed (not with --world)")
      ->excludes("--world");
  cmd->add_option("--perturb-xy", options->request.perturb_xy_m, "Largest shift across, m")
      ->capture_default_str();
  cmd->add_option("--perturb-z", options->request.perturb_z_m, "Largest shift up or down, m")
      ->capture_default_str();
  cmd->add_option("--executed-trajectory", options->executed_trajectory,
                  "Also write the executed motion as a trajectory JSON (node times as executed)");
  execution::ExecutionOptions& e = options->request.options;
  cmd->add_option("--seed", e.sim.seed, "Seed of the sensor noise")->capture_default_str();
  cmd->add_option("--timestep", e.sim.timestep_s, "MuJoCo time step, s")->capture_default_str();
  cmd->add_option("--control-rate", e.sim.control_rate_hz, "Control rate, Hz")
      ->capture_default_str();
  cmd->add_option("--servo-hz", e.sim.servo_hz, "Natural frequency of the joint servos, Hz")
      ->capture_default_str();
  addGripOption(cmd, e.sim);
  cmd->add_option("--tracking-tolerance", e.tracking_tolerance,
                  "Farther from the plan than this (rad, m) triggers a replanning")
      ->capture_default_str();
  cmd->add_flag("!--no-feed-forward", e.feed_forward,
                "Track the piecewise-linear path with the position servo alone (no smooth "
                "reference, no velocity or inertia feed-forward: the earlier controller)");
  cmd->add_flag("!--no-replan", e.replan, "Never plan again (play the plan as it is)");
  cmd->add_flag("!--blind", e.conditional_arcs,
                "Ignore conditional arcs and guards: the nodes are reached at their planned times "
                "(the ablation of sensing)");
  cmd->add_flag("--preplan", e.preplan,
                "Plan each conditional arc's continuation ahead from the nominal state; use it "
                "when the state is within --preplan-tolerance of it");
  cmd->add_option("--preplan-tolerance", e.preplan_tolerance,
                  "Largest joint difference from the nominal state a preplanned continuation is "
                  "used at, rad (m)")
      ->capture_default_str();
  cmd->add_option("--replan-budget", e.replan_budget_s, "Budget of one replanning, s")
      ->capture_default_str();
  cmd->add_option("--max-force", e.max_force, "A sensed force above this stops it (failure), N")
      ->capture_default_str();
  cmd->add_option("--settle", e.settle_s, "Seconds the final target is held before the end check")
      ->capture_default_str();
  addPlannerParameters(cmd, e.parameters);
  cmd->add_option("--package-path", options->package_paths,
                  "Folder where package://NAME/... resolves as FOLDER/NAME/... (repeatable)");
  return {cmd, [options] { return runExecute(*options); }};
}

const CommandRegistration kExecute{45, addExecute};

}  // namespace
}  // namespace stratagem::cli
