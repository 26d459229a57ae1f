// The `stratagem` executable: argument parsing only; the work is in the *_command.cpp files.
// The built-in commands are declared here; later ones declare themselves in their own file
// (CommandRegistration) and are added after them.
#include <CLI/CLI.hpp>

#include <algorithm>
#include <iostream>

#include "cli_output.h"
#include "commands.h"
#include "option_checks.h"

namespace {

using namespace stratagem::cli;

CLI::App* addConsistent(CLI::App& app, ConsistentOptions& options) {
  auto* cmd = app.add_subcommand("consistent",
                                 "Decide whether a strategy's temporal network is consistent");
  cmd->footer(
      "Loads the strategy, inlines its sub-strategies and decides its temporal network alone\n"
      "(windows and durations; domain constraints are not looked at, robot and scene are not\n"
      "needed). Exit 0 and the earliest consistent time of every node when consistent; exit 1\n"
      "and a small set of constraints that cannot all hold when not; exit 2 on bad input.\n\n"
      "Example:\n  stratagem consistent data/strategies/pour_in.yaml --json");
  cmd->add_option("STRATEGY", options.strategy, "Strategy YAML file")->required();
  cmd->add_flag("--json", options.json,
                "Print {\"consistent\", \"assignment\", \"conflict\"} as JSON on stdout");
  cmd->add_option("--tick", options.tick_s, "Time resolution in seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--budget", options.budget_s, "Search time budget in seconds")
      ->check(budgetSeconds())
      ->capture_default_str();
  return cmd;
}

CLI::App* addDot(CLI::App& app, DotOptions& options) {
  auto* cmd = app.add_subcommand("dot", "Draw a strategy graph (Graphviz DOT, SVG, PNG, PDF)");
  cmd->footer(
      "Nodes are circles (start and target drawn bold), arcs carry their durations and\n"
      "constraints, conditional arcs are grey and dashed with their priority. With -o FILE.svg\n"
      "(or .png, .pdf) the graph is rendered by Graphviz's `dot`; with -o FILE.dot or no -o the\n"
      "DOT text is written.\n\n"
      "Examples:\n  stratagem dot data/strategies/pour_in.yaml -o pour_in.svg\n"
      "  stratagem dot data/strategies/powerful_pouring.yaml --expand | dot -Tpng > g.png");
  cmd->add_option("STRATEGY", options.strategy, "Strategy YAML file")->required();
  cmd->add_option("-o,--output", options.output, "Output file (.dot, .svg, .png, .pdf)");
  cmd->add_flag("--expand", options.expand, "Inline sub-strategies before drawing");
  return cmd;
}

/// The `robot` command and its `info` and `check` subcommands.
struct RobotCommands {
  CLI::App* info;
  CLI::App* check;
};

void addPackagePaths(CLI::App* cmd, std::vector<std::filesystem::path>& paths) {
  cmd->add_option("--package-path", paths,
                  "Folder where package://NAME/... resolves as FOLDER/NAME/... (repeatable)");
}

RobotCommands addRobot(CLI::App& app, RobotInfoOptions& info, RobotCheckOptions& check) {
  auto* robot = app.add_subcommand("robot", "Inspect a robot and check configurations");
  robot->require_subcommand(1);
  auto* info_cmd = robot->add_subcommand("info", "Joints, limits, groups and sensors of a robot");
  info_cmd->footer(
      "Loads a robot setup YAML and its URDF. Limits are printed in degrees (metres for\n"
      "prismatic joints); --json prints radians, as every JSON file of stratagem does.\n\n"
      "Example:\n  stratagem robot info data/robots/bimanual_lwr.yaml --json");
  info_cmd->add_option("ROBOT", info.robot, "Robot setup YAML")->required();
  info_cmd->add_flag("--json", info.json,
                     "Print {\"name\", \"dof\", \"joints\", \"groups\", ...} as JSON");
  addPackagePaths(info_cmd, info.package_paths);

  auto* check_cmd =
      robot->add_subcommand("check", "Collision report of a configuration in a scene");
  check_cmd->footer(
      "Places the robot at its start configuration (the scene's start_deg, then the robot's),\n"
      "with --config-deg overriding whole groups, and reports colliding pairs and the minimum\n"
      "clearance. Exit 0 when collision-free, 1 when in collision, 2 on bad input.\n\n"
      "Example:\n  stratagem robot check data/robots/bimanual_lwr.yaml --scene "
      "data/scenes/kitchen.yaml \\\n      --config-deg H1=0,30,0,-60,0,45,0");
  check_cmd->add_option("ROBOT", check.robot, "Robot setup YAML")->required();
  check_cmd->add_option("--scene", check.scene, "Scene YAML")->required();
  check_cmd->add_option("--config-deg", check.config_deg,
                        "GROUP=v1,v2,... joint values of a group in degrees (repeatable)");
  check_cmd->add_flag("--json", check.json, "Print the report as JSON");
  addPackagePaths(check_cmd, check.package_paths);
  return {info_cmd, check_cmd};
}

CLI::App* addCheck(CLI::App& app, CheckOptions& options) {
  auto* cmd = app.add_subcommand("check", "Validate a trajectory against a strategy");
  cmd->footer(
      "Interpolates the trajectory densely (at most 1 degree or 1 cm of joint motion per step)\n"
      "and checks joint limits, collisions, every arc's constraints over [t_i, t_j] of the\n"
      "trajectory's node_times, every node's constraints at t_i, durations and windows. An\n"
      "object grasped at a node moves with the TCP from that node's time on, one released\n"
      "stays where it was let go; an arc's allowed contacts may interpenetrate by at most its\n"
      "contact_depth within its span only; object poses the trajectory records must agree. Force\n"
      "and torque constraints cannot be checked offline and are listed as skipped. Exit 0 when\n"
      "valid; exit 1 and the first violation (time, constraint, by how much); exit 2 on bad\n"
      "input. Robot and scene default to the strategy's. With --margins, also how far inside its\n"
      "region each constraint stayed at its closest (metres, radians for orientations; negative\n"
      "outside), and when.\n\n"
      "Examples:\n  stratagem check data/strategies/pour_in.yaml pour_in.trajectory.json --json\n"
      "  stratagem check data/strategies/pour_in.yaml pour_in.trajectory.json --margins");
  cmd->add_option("STRATEGY", options.strategy, "Strategy YAML file")->required();
  cmd->add_option("TRAJECTORY", options.trajectory, "Trajectory JSON file")->required();
  cmd->add_option("--robot", options.robot, "Robot setup YAML (default: the strategy's)");
  cmd->add_option("--scene", options.scene, "Scene YAML (default: the strategy's)");
  cmd->add_flag("--json", options.json,
                "Print {\"valid\", \"violation\", \"samples\", \"skipped\"} as JSON");
  cmd->add_flag("--margins", options.margins,
                "Also each constraint's smallest margin and its time (JSON: \"margins\")");
  cmd->add_option("--constraint-tolerance", options.tolerances.constraint_tolerance,
                  "Error norm a constraint may reach and still hold (m and rad)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--hold-tolerance", options.tolerances.hold_tolerance_rad,
                  "How far a joint an arc holds still may drift, rad (m)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--limit-tolerance", options.tolerances.limit_tolerance,
                  "How far a joint may be beyond its position limit, rad (m)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--object-tolerance", options.tolerances.object_pose_tolerance,
                  "How far a recorded object pose may be off its grasp or release, m + rad")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--collision-tolerance", options.tolerances.collision_tolerance,
                  "How deep bodies may interpenetrate beyond an allowed contact, m")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--velocity-tolerance", options.tolerances.velocity_tolerance,
                  "Share by which a joint may exceed its URDF velocity limit (0.01: 1 %)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  addPackagePaths(cmd, options.package_paths);
  return cmd;
}

CLI::App* addPlan(CLI::App& app, PlanOptions& options) {
  auto* cmd = app.add_subcommand("plan", "Plan a strategy on a robot in a scene (TDCSP-RRT)");
  cmd->footer(
      "Splits the strategy at its constrained cut nodes and plans the parts in sequence with\n"
      "the chosen planner: tdcsp-birrt (bidirectional TDCSP-RRT with CONNECT, the default),\n"
      "tdcsp-rrt (unidirectional), birrt (plain BiRRT-Connect ignoring the constraints, each\n"
      "path given the full check: the paper's baseline) or ompl-projected (OMPL's projected\n"
      "RRTConnect; single-arc segments only). A strategy that grasps (attach), releases\n"
      "(detach) or lets pairs touch (allowed_contacts) is also split where that happens, each\n"
      "part planned with the objects held or standing as the grasps and releases before it\n"
      "left them; the trajectory then records those objects' poses at every point. The path\n"
      "is then shortened (constraints re-checked) and timed within the URDF velocity limits\n"
      "and --acceleration, keeping the node times consistent. Writes FORMATS.md's trajectory\n"
      "JSON; check it with `stratagem check`. Same seed, same plan. Exit 0 solved, 1 no plan\n"
      "(timeout, invalid start or goal, temporally inconsistent), 2 bad input.\n\n"
      "Examples:\n  stratagem plan data/strategies/pour_in.yaml --seed 3 -o "
      "pour_in.trajectory.json\n"
      "  stratagem plan data/strategies/pick_place.yaml -o pick_place.trajectory.json");
  cmd->add_option("STRATEGY", options.strategy, "Strategy YAML file")->required();
  cmd->add_option("-o,--output", options.output,
                  "Trajectory JSON to write (default: STRATEGY's name + .trajectory.json, here)");
  cmd->add_option("--robot", options.robot, "Robot setup YAML (default: the strategy's)");
  cmd->add_option("--scene", options.scene, "Scene YAML (default: the strategy's)");
  cmd->add_option("--planner", options.planner, "tdcsp-birrt | tdcsp-rrt | birrt | ompl-projected")
      ->capture_default_str();
  cmd->add_option("--seed", options.parameters.seed, "Random seed (same seed, same plan)")
      ->capture_default_str();
  cmd->add_option("--budget", options.budget_s, "Planning time budget, seconds")
      ->capture_default_str()
      ->check(budgetSeconds());
  addPlannerParameters(cmd, options.parameters);
  cmd->add_option("--acceleration", options.acceleration,
                  "Joint acceleration limit of the timing, rad/s^2")
      ->capture_default_str()
      ->check(positiveFinite("an acceleration in rad/s^2"));
  cmd->add_flag("!--no-shortcut", options.shortcut, "Keep the path as planned");
  cmd->add_flag("!--no-retime", options.retime, "Keep the planner's tick timing");
  addPackagePaths(cmd, options.package_paths);
  return cmd;
}

/// The commands that registered themselves (a function-local static: it exists before the
/// first registration runs, whatever the order of static initialisation).
std::vector<std::pair<int, CommandAdder>>& registry() {
  static std::vector<std::pair<int, CommandAdder>> commands;
  return commands;
}

}  // namespace

void stratagem::cli::addPlannerParameters(CLI::App* cmd,
                                          stratagem::planning::PlannerParameters& p) {
  cmd->add_option("--tick", p.tick_seconds, "Planner time step, seconds")->capture_default_str();
  cmd->add_option("--velocity-scale", p.velocity_scale,
                  "Fraction of the URDF velocity limits one tick may use, (0, 1]")
      ->capture_default_str();
  cmd->add_option("--max-step", p.max_step,
                  "Most a joint without velocity limit moves per tick, rad (m)")
      ->capture_default_str();
  cmd->add_option("--constrained-sample", p.constrained_sample_probability,
                  "Probability of sampling from the next time point's regions (fig. 5)")
      ->capture_default_str();
  cmd->add_option("--goal-sample", p.goal_sample_probability,
                  "Probability per iteration of a new goal root (bidirectional)")
      ->capture_default_str();
  cmd->add_option("--extend-steps", p.max_extend_steps, "Most steps of one extension")
      ->capture_default_str();
  cmd->add_option("--collision-substeps", p.collision_substeps,
                  "Collision checks inside each step, besides its end")
      ->capture_default_str();
  cmd->add_option("--projector", p.projector, "newton (damped Gauss-Newton) | rgd (the paper's)")
      ->capture_default_str();
}

stratagem::cli::CommandRegistration::CommandRegistration(int order, CommandAdder add) {
  registry().emplace_back(order, add);
}

std::vector<std::pair<int, stratagem::cli::CommandAdder>> stratagem::cli::registeredCommands() {
  auto commands = registry();
  std::stable_sort(commands.begin(), commands.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  return commands;
}

namespace {

CLI::App* addBench(CLI::App& app, BenchCommandOptions& options) {
  auto* cmd = app.add_subcommand(
      "bench", "Run the paper's experiments (Table II) and compare with its figures");
  cmd->footer(
      "Plans every experiment of the suite --runs times per planner, with seeds 1..N, and\n"
      "re-checks every solution with the independent validator (a solution `check` refuses\n"
      "is a failure). Prints per experiment and planner the success rate within --budget, the\n"
      "median, p10 and p90 planning time of the successful runs, and the paper's figures\n"
      "beside them (TDCSP-RRT for tdcsp-birrt/tdcsp-rrt, RRT for birrt; the paper's budget was\n"
      "20 s on a Core 2 Duo 2.4 GHz). Runs are spread over --threads (one run per thread):\n"
      "a run's result does not depend on it. With --json FILE every run is appended to\n"
      "FILE.runs.jsonl as it ends; Ctrl-C (SIGINT) or SIGTERM stops the benchmark: no run\n"
      "starts after it, the running ones are abandoned, and the table and FILE hold what\n"
      "finished. --resume FILE then runs only what is missing (give the same options) and\n"
      "ends with the table of the whole. Exit 0, or 1 when the validator refused a solution,\n"
      "2 on bad input, 130 when interrupted.\n\n"
      "Examples:\n  stratagem bench --experiments A,D2.1 --runs 20\n"
      "  stratagem bench --runs 100 --json bench.json --markdown\n"
      "  stratagem bench --runs 100 --resume bench.json --markdown");
  cmd->add_option("--suite", options.suite,
                  "Suite YAML: experiments, planners, paper figures (default: the shipped "
                  "data/experiments.yaml)");
  cmd->add_option("--experiments", options.experiments, "Experiment ids to run (default: all)")
      ->delimiter(',');
  cmd->add_option("--planners", options.planners,
                  "Planners to run (default: each experiment's own list)")
      ->delimiter(',');
  cmd->add_option("--runs", options.runs, "Runs (seeds 1..N) per experiment and planner")
      ->capture_default_str();
  cmd->add_option(
         "--baseline-runs", options.baseline_runs,
         "Runs of the baselines' rows (birrt, ompl-projected), which often last the whole budget "
         "(0: --runs)")
      ->capture_default_str();
  cmd->add_option("--budget", options.budget_s, "Time budget of each run, seconds")
      ->capture_default_str();
  cmd->add_option("--threads", options.threads, "Runs at once, one per thread (0: one per core)")
      ->capture_default_str();
  auto* json = cmd->add_option(
      "--json", options.json,
      "Write the results as stratagem.bench/1 JSON (and each run to FILE.runs.jsonl)");
  cmd->add_option("--resume", options.resume,
                  "Resume the benchmark of this JSON file: run what FILE.runs.jsonl lacks")
      ->excludes(json);
  cmd->add_flag("--markdown", options.markdown, "Print the table as Markdown");
  addPlannerParameters(cmd, options.parameters);
  return cmd;
}

}  // namespace

int main(int argc, char** argv) {
  CLI::App app{
      "stratagem: manipulation strategies as temporal networks with domain constraints (TDCSP)\n"
      "and their planning (TDCSP-RRT). Exit codes: 0 success, 1 negative answer, 2 bad input.",
      "stratagem"};
  app.set_version_flag("--version", std::string("stratagem ") + STRATAGEM_VERSION);
  app.require_subcommand(1);
  app.footer("Run `stratagem COMMAND --help` for a command's options and an example.");

  ConsistentOptions consistent;
  DotOptions dot;
  const CLI::App* consistent_cmd = addConsistent(app, consistent);
  const CLI::App* dot_cmd = addDot(app, dot);
  RobotInfoOptions robot_info;
  RobotCheckOptions robot_check;
  const RobotCommands robot_cmds = addRobot(app, robot_info, robot_check);
  CheckOptions check;
  const CLI::App* check_cmd = addCheck(app, check);
  PlanOptions plan;
  const CLI::App* plan_cmd = addPlan(app, plan);
  BenchCommandOptions bench;
  const CLI::App* bench_cmd = addBench(app, bench);
  std::vector<RegisteredCommand> registered;
  for (const auto& [order, add] : registeredCommands()) registered.push_back(add(app));

  try {
    app.parse(argc, argv);
  } catch (const CLI::ParseError& e) {
    const int code = app.exit(e);  // prints help, version or the parse error
    return code == 0 ? kExitOk : kExitBadInput;
  }
  if (consistent_cmd->parsed()) return guarded([&] { return runConsistent(consistent); });
  if (dot_cmd->parsed()) return guarded([&] { return runDot(dot); });
  if (robot_cmds.info->parsed()) return guarded([&] { return runRobotInfo(robot_info); });
  if (robot_cmds.check->parsed()) return guarded([&] { return runRobotCheck(robot_check); });
  if (check_cmd->parsed()) return guarded([&] { return runCheck(check); });
  if (plan_cmd->parsed()) return guarded([&] { return runPlan(plan); });
  if (bench_cmd->parsed()) return guarded([&] { return runBench(bench); });
  for (const RegisteredCommand& command : registered) {
    if (command.command->parsed()) return guarded(command.run);
  }
  return kExitBadInput;
}
