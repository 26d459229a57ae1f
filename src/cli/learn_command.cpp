// `stratagem learn`: learns a strategy from demonstrations (paper section VI).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <memory>
#include <optional>
#include <vector>

#include "commands.h"
#include "stratagem/api/pipelines.h"
#include "stratagem/core/error.h"
#include "stratagem/core/file_output.h"
#include "stratagem/learning/alignment.h"
#include "stratagem/learning/demonstration.h"
#include "stratagem/learning/segmenter.h"
#include "stratagem/learning/strategy_learning.h"
#include "stratagem/robot/scene.h"
#include "stratagem/strategy/strategy_io.h"

namespace stratagem::cli {
namespace {

/// Options of `stratagem learn`.
struct LearnOptions {
  std::vector<std::filesystem::path> demos;     ///< the demonstrations' CSV files
  std::filesystem::path output;                 ///< the strategy YAML to write
  std::optional<std::filesystem::path> report;  ///< the learning report JSON to write
  api::LearnRequest request;  ///< segmenter (the shipped one when unset), keyframes, learning
};

void printSummary(const learning::LearnedStrategy& learned) {
  const auto& graph = learned.strategy;
  std::cout << fmt::format("{} nodes, {} arcs\n", graph.nodes.size(), graph.arcs.size());
  for (std::size_t k = 0; k < graph.arcs.size(); ++k) {
    const learning::ArcReport& arc = learned.report.arcs[k];
    std::cout << fmt::format("  {} -> {}: {} of {} candidates kept\n", arc.from, arc.to, arc.kept,
                             arc.candidates);
    for (const auto& c : arc.constraints) std::cout << "    " << c.summary << "\n";
  }
  for (const learning::ArcReport& node : learned.report.nodes) {
    std::cout << fmt::format("  node {}: {} of {} candidates kept\n", node.from, node.kept,
                             node.candidates);
    for (const auto& c : node.constraints) std::cout << "    " << c.summary << "\n";
  }
}

int runLearn(const LearnOptions& options) {
  const auto begin = std::chrono::steady_clock::now();
  std::vector<learning::Demonstration> demos;
  for (const std::filesystem::path& csv : options.demos) {
    demos.push_back(learning::loadDemonstration(csv));
  }
  std::cerr << fmt::format("learning from {} demonstrations ({})...\n", demos.size(),
                           options.request.true_keyframes ? "true keyframes" : "segmenter");
  const learning::LearnedStrategy learned = api::learnStrategy(demos, options.request);
  strategy::writeStrategy(options.output, learned.strategy);
  if (options.report)
    writeFileAtomically(*options.report, learning::learnReportJson(learned.report));
  printSummary(learned);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  std::cout << fmt::format("wrote {} in {:.2f} s\n", options.output.string(), seconds);
  return kExitOk;
}

RegisteredCommand addLearn(CLI::App& app) {
  auto options = std::make_shared<LearnOptions>();
  auto* cmd = app.add_subcommand("learn", "Learn a strategy from demonstrations");
  cmd->footer(
      "Finds the keyframes of the demonstrations (CSV + YAML beside it) with the segmenter\n"
      "model and aligns them to one chain of nodes start, n1, ..., end (or takes the YAMLs'\n"
      "true keyframes with --true-keyframes), learns each arc's and node's informative\n"
      "constraints (the smallest regions enclosing every demonstration's values, paper\n"
      "section VI) and its duration, and the grasps (an object that stands, then moves with\n"
      "a hand, is attached at the node between and detached where it stands again), writes\n"
      "the strategy YAML and, with --report, the stratagem.learn-report/1 JSON. --robot and "
      "--scene are written as the strategy's\n"
      "defaults, so that `stratagem plan` runs it. Exit 2 on bad input.\n\n"
      "Example:\n  stratagem learn demos/pour_*.csv -o pour.yaml --report pour.json \\\n"
      "    --robot data/robots/bimanual_lwr.yaml --scene data/scenes/kitchen.yaml");
  cmd->add_option("DEMO", options->demos, "Demonstration CSV files")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", options->output, "Strategy YAML to write")->required();
  cmd->add_option("--report", options->report, "Learning report JSON to write");
  cmd->add_option("--segmenter", options->request.segmenter,
                  "Keyframe model JSON (default: the shipped data/models/segmenter.json)")
      ->check(CLI::ExistingFile);
  cmd->add_flag("--true-keyframes", options->request.true_keyframes,
                "Use the demonstrations' true keyframes instead of the segmenter");
  addLearningChoices(cmd, options->request.learning, options->request.alignment);
  cmd->add_option("--robot", options->request.learning.robot, "Robot setup written as the default");
  cmd->add_option("--scene", options->request.learning.scene,
                  "Scene written as the default; constraints are then only in the frames of its "
                  "objects and features (the scene the strategy will be planned in)");
  cmd->add_option("--name", options->request.learning.strategy_name, "Strategy name")
      ->capture_default_str();
  cmd->add_option("--max-per-arc", options->request.learning.max_per_arc,
                  "Constraints kept per arc")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--max-per-node", options->request.learning.max_per_node,
                  "Constraints kept per node")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--max-workspace-ratio", options->request.learning.max_workspace_ratio,
                  "Largest volume / reference volume of an informative region")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--max-sweep-ratio", options->request.learning.max_sweep_ratio,
                  "Largest volume / whole-demonstration volume of an informative region")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  return {cmd, [options] { return runLearn(*options); }};
}

}  // namespace

const CommandRegistration kLearn{30, addLearn};

void addLearningChoices(CLI::App* cmd, learning::LearningOptions& learning,
                        learning::AlignmentOptions& alignment) {
  cmd->add_option_function<std::string>(
         "--node-count",
         [&alignment](const std::string& rule) {
           alignment.node_count = rule == "evidence" ? learning::NodeCountRule::kEvidence
                                                     : learning::NodeCountRule::kMajority;
         },
         "How the demonstrations agree on the node count: majority (the median of each one's "
         "own) | evidence (the best summed evidence)")
      ->check(CLI::IsMember({"majority", "evidence"}))
      ->default_str("majority");
  cmd->add_option("--phase-sigma", alignment.phase_sigma,
                  "Sigma of the alignment's pull to the demonstrations' common node phases, a "
                  "share of a demonstration's duration (0: evidence alone)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--refinements", alignment.max_refinements,
                  "Rounds of the alignment's segment-descriptor refinement (0: evidence alone)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--padding", learning.padding,
                  "Added to every region's outer bounds (m, m/s, N, rad)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_flag("!--no-growth", learning.grow,
                "Keep regions as fitted (no leave-one-out growth by the demonstrations' spread)");
  cmd->add_option("--prior-growth", learning.prior_growth,
                  "Growth of regions learned from one demonstration (m, m/s, N, rad)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--prior-growth-deg", learning.prior_growth_deg,
                  "... and of their cone angles, degrees")
      ->check(CLI::Range(0.0, 180.0))
      ->capture_default_str();
}

}  // namespace stratagem::cli
