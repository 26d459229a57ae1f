// `stratagem demo-gen`: synthetic human-like demonstrations of a strategy, with their truth.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <iostream>
#include <memory>

#include "cli_output.h"
#include "commands.h"
#include "stratagem/api/pipelines.h"
#include "stratagem/core/error.h"
#include "stratagem/demos/demo_generator.h"
#include "stratagem/learning/demonstration.h"

namespace stratagem::cli {
namespace {

/// Options of `stratagem demo-gen`.
struct DemoGenCommandOptions {
  std::filesystem::path strategy;
  std::optional<std::filesystem::path> robot;
  std::optional<std::filesystem::path> scene;
  std::vector<std::filesystem::path> package_paths;
  std::filesystem::path output;
  std::optional<std::string> name;
  demos::DemoGenOptions generator;
  bool resume = false;  ///< keep the demonstrations whose files are there, make the others
};

/// The one-line progress display on a terminal (stderr); a line per demonstration otherwise.
void showProgress(const demos::DemoProgress& p) {
  const std::string text = fmt::format("demonstration {}/{} (attempt {}) {:.1f} s", p.demo + 1,
                                       p.count, p.attempt + 1, p.elapsed_s);
  showProgressLine(text);
}

/// Bad option values are bad input (exit 2), not misuse.
void checkOptions(const DemoGenCommandOptions& options) {
  if (options.generator.count < 1)
    throw InputError({}, "must be at least 1", "--n", std::to_string(options.generator.count));
  checkAsInput([&] { demos::checkDemoGenOptions(options.generator); }, "demo-gen options");
}

int runDemoGen(DemoGenCommandOptions options) {
  checkOptions(options);
  const api::Problem problem =
      api::loadProblem(options.strategy, options.robot, options.scene, options.package_paths);
  options.generator.name = options.name.value_or(problem.loaded.name);
  if (options.generator.name.empty()) options.generator.name = "demo";
  const InterruptGuard guard;
  options.generator.cancel = guard.flag();
  const auto began = std::chrono::steady_clock::now();
  const api::DemoBatch made = api::makeDemonstrations(problem, options.generator, options.output,
                                                      options.resume, showProgress);
  clearProgressLine();
  const int written = static_cast<int>(made.written.size());
  const std::string kept =
      made.kept > 0 ? fmt::format(" ({} kept from an earlier run)", made.kept) : "";
  if (made.interrupted) {
    std::cout << fmt::format(
        "interrupted: {} demonstration(s) written{}; the others are made with --resume\n", written,
        kept);
    return kExitInterrupted;
  }
  if (written + made.kept == 0) {
    std::cout << fmt::format("no demonstration of {} could be planned ({} attempts each)\n",
                             problem.loaded.name, options.generator.attempts);
    return kExitNegative;
  }
  const std::string average =
      written > 0 ? fmt::format(": {:.1f} s of motion on average, {} samples, {} keyframes each",
                                made.motion_seconds / written, made.samples, made.keyframes)
                  : "";
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - began).count();
  std::cout << fmt::format(
      "{} demonstration(s) of {} in {:.1f} s -> {}/{}_*.csv (+ .yaml){}{}{}\n", written,
      problem.loaded.name, seconds, options.output.string(), options.generator.name, average, kept,
      made.missing > 0 ? fmt::format("; {} could not be planned", made.missing) : "");
  return kExitOk;
}

}  // namespace

void addPlacementChoices(CLI::App* cmd, demos::DemoGenOptions& generator) {
  cmd->add_option("--jitter", generator.placement_jitter_m,
                  "Most a fixed object moves in x and y, m")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--yaw", generator.placement_yaw_deg,
                  "Most a fixed object turns about z, degrees")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--task-area", generator.task_area_m,
                  "Half width of the square the strategy's own fixed objects are placed in, m")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--grasp-yaw", generator.grasp_yaw_deg,
                  "Most a held object's grasp turns about the object's own z axis, degrees")
      ->check(CLI::Range(0.0, 180.0))
      ->capture_default_str();
}

namespace {

RegisteredCommand addDemoGen(CLI::App& app) {
  auto options = std::make_shared<DemoGenCommandOptions>();
  auto* cmd = app.add_subcommand(
      "demo-gen", "Generate synthetic human-like demonstrations of a strategy, with keyframes");
  cmd->footer(
      "Per demonstration: the scene's fixed objects (not the table they stand on) are moved by\n"
      "up to --jitter in x and y and --yaw about the vertical, those the strategy's constraints\n"
      "name (a cup to pour into, as object or frame) anywhere within --task-area; each held\n"
      "object's grasp is turned about the object's own z axis within --grasp-yaw (a bottle\n"
      "grasped at another turn); the strategy is planned there\n"
      "--plans times (--planner, seeds derived from --seed and the index; another placement\n"
      "when none plans), the shortest joint-space path kept, with its cones [0, a] (a <= 90°),\n"
      "rings [a, b], cylinders' and spheres' radii [0, r], nodes' boxes and cylinder heights,\n"
      "the heights of arc cylinders that start inside one, and durations narrowed by\n"
      "--region-margin of their width, as a person keeps a cup well upright (the motion still\n"
      "satisfies the strategy itself); the path shortened and re-timed like a person's\n"
      "motion: minimum-jerk along the path between consecutive nodes (speed zero at the\n"
      "nodes), durations time-warped, a pause at each inner node,\n"
      "sampled at --rate (the plan's own timing when no such timing keeps the strategy's\n"
      "durations within the velocity limits).\n"
      "Recorded with noise: world poses of the TCPs H<n> and of every scene object, hand joints\n"
      "G<n>, sensor forces F<n> (noise only: no contact model). Writes DIR/NAME_01.csv + .yaml\n"
      "... (FORMATS.md: scene inline, true `keyframes`: the node times). Same seed, same files\n"
      "(when every plan is found well within --budget). Each demonstration is written as it\n"
      "is made; Ctrl-C (SIGINT) or SIGTERM abandons the one being made and keeps those\n"
      "written, and --resume then makes only the missing ones (the same files as one\n"
      "uninterrupted run). Exit 0 when some demonstration was made, 1 when none could be\n"
      "planned, 2 on bad input, 130 when interrupted.\n\n"
      "Examples:\n"
      "  stratagem demo-gen data/strategies/pour_in.yaml --scene data/scenes/kitchen_demo.yaml "
      "--n 10 --seed 1 -o demos/\n"
      "  stratagem demo-gen data/strategies/d2_1_slide.yaml --n 3 --jitter 0 -o slide/");
  cmd->add_option("STRATEGY", options->strategy, "Strategy YAML file")->required();
  cmd->add_option("-o,--output", options->output, "Folder to write the demonstrations to")
      ->required();
  cmd->add_option("--robot", options->robot, "Robot setup YAML (default: the strategy's)");
  cmd->add_option("--scene", options->scene, "Scene YAML (default: the strategy's)");
  auto& g = options->generator;
  cmd->add_option("--n", g.count, "Number of demonstrations")->capture_default_str();
  cmd->add_option("--seed", g.seed, "Random seed (same seed, same demonstrations)")
      ->capture_default_str();
  cmd->add_option("--name", options->name,
                  "File stem NAME of NAME_01... (default: the strategy's)");
  addPlacementChoices(cmd, g);
  cmd->add_option("--rate", g.timing.sample_rate_hz, "Samples per second")->capture_default_str();
  cmd->add_option("--pause-min", g.timing.pause_min_s, "Shortest pause at a node, s")
      ->capture_default_str();
  cmd->add_option("--pause-max", g.timing.pause_max_s, "Longest pause at a node, s")
      ->capture_default_str();
  cmd->add_option("--warp-min", g.timing.warp_min, "Smallest time-warp factor of a segment")
      ->capture_default_str();
  cmd->add_option("--warp-max", g.timing.warp_max, "Largest time-warp factor of a segment")
      ->capture_default_str();
  cmd->add_option("--speed", g.timing.peak_speed_fraction,
                  "Peak joint speed of a natural segment, fraction of the URDF limits")
      ->capture_default_str();
  cmd->add_option("--position-noise", g.noise.position_m, "Position noise (std. dev.), m")
      ->capture_default_str();
  cmd->add_option("--angle-noise", g.noise.angle_deg, "Rotation noise (std. dev.), degrees")
      ->capture_default_str();
  cmd->add_option("--joint-noise", g.noise.joint_rad, "Hand joint noise (std. dev.), rad")
      ->capture_default_str();
  cmd->add_option("--force-noise", g.noise.force_n, "Force noise (std. dev.), N")
      ->capture_default_str();
  cmd->add_option("--planner", g.planner, "tdcsp-birrt | tdcsp-rrt | birrt | ompl-projected")
      ->capture_default_str();
  cmd->add_option("--budget", g.budget_s, "Planning time budget of one attempt, seconds")
      ->capture_default_str();
  cmd->add_option("--attempts", g.attempts, "Placements and plans tried per demonstration")
      ->capture_default_str();
  cmd->add_option("--plans", g.plans,
                  "Plans per demonstration; the shortest joint-space path is kept")
      ->capture_default_str();
  cmd->add_option("--shortcut", g.shortcut_attempts,
                  "Shortcut attempts on the planned path (0: keep it as planned)")
      ->capture_default_str();
  cmd->add_option("--region-margin", g.region_margin,
                  "Fraction of each cap's angle (cone [0, a], a <= 90°) the demonstrations keep "
                  "clear of, [0, 0.5)")
      ->capture_default_str();
  addPlannerParameters(cmd, g.parameters);
  cmd->add_flag("--resume", options->resume,
                "Keep the demonstrations already in the folder, make the missing ones");
  cmd->add_option("--package-path", options->package_paths,
                  "Folder where package://NAME/... resolves as FOLDER/NAME/... (repeatable)");
  return {cmd, [options] { return runDemoGen(*options); }};
}

const CommandRegistration kDemoGen{20, addDemoGen};

}  // namespace
}  // namespace stratagem::cli
