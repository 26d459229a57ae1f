// `stratagem view` and `stratagem report`: a plan, an execution or a benchmark as one web page.
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <iostream>
#include <memory>
#include <optional>

#include "cli_output.h"
#include "commands.h"
#include "stratagem/api/view.h"
#include "stratagem/core/error.h"

namespace stratagem::cli {
namespace {

/// Options of `stratagem view`.
struct ViewCommandOptions {
  std::filesystem::path strategy;
  std::filesystem::path motion;
  std::optional<std::filesystem::path> robot;
  std::optional<std::filesystem::path> scene;
  std::vector<std::filesystem::path> package_paths;
  std::filesystem::path output;
  api::ViewRequest request;
};

/// Options of `stratagem report`.
struct ReportOptions {
  std::filesystem::path bench;
  std::filesystem::path output;
  std::string title;
};

void printWritten(const std::filesystem::path& output, std::size_t bytes) {
  std::cout << fmt::format("wrote {} ({:.1f} MB): open it in a browser, e.g. xdg-open {}\n",
                           output.string(), bytes / 1e6, output.string());
}

int runView(const ViewCommandOptions& options) {
  const api::Problem problem =
      api::loadProblem(options.strategy, options.robot, options.scene, options.package_paths);
  const std::string html = api::viewPage(problem, options.motion, options.request);
  api::writePage(options.output, html);
  printWritten(options.output, html.size());
  return kExitOk;
}

int runReport(const ReportOptions& options) {
  const std::string html = api::reportPage(options.bench, options.title);
  api::writePage(options.output, html);
  printWritten(options.output, html.size());
  return kExitOk;
}

RegisteredCommand addView(CLI::App& app) {
  auto options = std::make_shared<ViewCommandOptions>();
  auto* cmd = app.add_subcommand("view", "Draw a plan or an execution as one web page");
  cmd->footer(
      "Writes one self-contained HTML file (no server, no network: open it from disk): the\n"
      "robot from its URDF with its meshes, the scene objects (held ones moving with their TCP,\n"
      "grasped and released ones at their nodes), a time slider with the node times marked,\n"
      "the regions of the arcs active at the slider's time drawn in their frames (green while\n"
      "the constraint holds, red while it is violated), the strategy graph with the active arcs\n"
      "and the current node highlighted (click an arc to jump to it), and each constraint's\n"
      "margin over time from the validator; for an execution also the sensed forces with the\n"
      "conditional arcs' thresholds and the events. MOTION is a trajectory (`plan`) or an\n"
      "execution (`execute`), told apart by its format. Exit 0, or 2 on bad input.\n\n"
      "Examples:\n  stratagem plan data/strategies/pour_in.yaml -o pour_in.json\n"
      "  stratagem view data/strategies/pour_in.yaml pour_in.json -o pour_in.html\n"
      "  stratagem execute data/strategies/force_grasp.yaml fg.json --perturb 3 -o fg.exec.json\n"
      "  stratagem view data/strategies/force_grasp.yaml fg.exec.json -o fg.html");
  cmd->add_option("STRATEGY", options->strategy, "Strategy YAML file")->required();
  cmd->add_option("MOTION", options->motion, "Trajectory JSON (plan) or execution JSON (execute)")
      ->required();
  cmd->add_option("-o,--output", options->output, "HTML page to write")->required();
  cmd->add_option("--robot", options->robot, "Robot setup YAML (default: the strategy's)");
  cmd->add_option("--scene", options->scene, "Scene YAML (default: the strategy's)");
  cmd->add_option("--title", options->request.title, "Page title (default: strategy and kind)");
  cmd->add_option("--rate", options->request.options.rate_hz,
                  "Display samples per second, besides the motion's own points (0-1000]")
      ->check(CLI::Range(1e-3, 1000.0))
      ->capture_default_str();
  cmd->add_option("--package-path", options->package_paths,
                  "Folder where package://NAME/... resolves as FOLDER/NAME/... (repeatable)");
  return {cmd, [options] { return runView(*options); }};
}

RegisteredCommand addReport(CLI::App& app) {
  auto options = std::make_shared<ReportOptions>();
  auto* cmd = app.add_subcommand("report", "Draw a benchmark's results as one web page");
  cmd->footer(
      "Writes one self-contained HTML file from `bench --json` results: per experiment the\n"
      "successful runs' planning times as box plots (log scale), one per planner, with the\n"
      "paper's median beside each, the success rates beside the paper's, and the table.\n\n"
      "Example:\n  stratagem bench --runs 20 --json bench.json\n"
      "  stratagem report bench.json -o bench.html");
  cmd->add_option("BENCH", options->bench, "Benchmark JSON (stratagem.bench/1)")->required();
  cmd->add_option("-o,--output", options->output, "HTML page to write")->required();
  cmd->add_option("--title", options->title, "Page title");
  return {cmd, [options] { return runReport(*options); }};
}

const CommandRegistration kView{50, addView};
const CommandRegistration kReport{55, addReport};

}  // namespace
}  // namespace stratagem::cli
