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
  std::filesystem::path segmenter = STRATAGEM_DATA_DIR "/models/segmenter.json";  ///< model
  bool true_keyframes = false;         ///< use the demonstrations' own keyframes, not the segmenter
  learning::LearningOptions learning;  ///< padding, thresholds, robot and scene defaults
  learning::AlignmentOptions alignment;  ///< how the segmenter's keyframes are aligned
};

/// The true keyframes of a demonstration as a chain: its first and last times added when the
/// YAML leaves them out. InputError at the YAML when it has none.
std::vector<double> trueChain(const learning::Demonstration& demo,
                              const std::filesystem::path& csv) {
  if (!demo.keyframes) {
    std::filesystem::path yaml = csv;
    yaml.replace_extension(".yaml");
    throw InputError({yaml.string()}, "--true-keyframes needs the demonstration's keyframes",
                     "keyframes");
  }
  constexpr double kSame = 1e-6;
  std::vector<double> chain = *demo.keyframes;
  if (chain.empty() || chain.front() - demo.times.front() > kSame) {
    chain.insert(chain.begin(), demo.times.front());
  }
  chain.front() = demo.times.front();
  if (demo.times.back() - chain.back() > kSame) chain.push_back(demo.times.back());
  chain.back() = demo.times.back();
  return chain;
}

std::vector<std::vector<double>> keyframesOf(const std::vector<learning::Demonstration>& demos,
                                             const LearnOptions& options) {
  if (options.true_keyframes) {
    std::vector<std::vector<double>> keyframes;
    for (std::size_t d = 0; d < demos.size(); ++d) {
      keyframes.push_back(trueChain(demos[d], options.demos[d]));
    }
    return keyframes;
  }
  const learning::SegmenterModel model = learning::loadSegmenter(options.segmenter);
  return learning::alignDemonstrations(model, demos, options.alignment).keyframes;
}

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

int runLearn(LearnOptions options) {
  const auto begin = std::chrono::steady_clock::now();
  std::vector<learning::Demonstration> demos;
  for (const std::filesystem::path& csv : options.demos) {
    demos.push_back(learning::loadDemonstration(csv));
  }
  std::cerr << fmt::format("learning from {} demonstrations ({})...\n", demos.size(),
                           options.true_keyframes ? "true keyframes" : "segmenter");
  const std::vector<std::vector<double>> keyframes = keyframesOf(demos, options);
  // Defaults written relative to the strategy's folder by the writer: make them absolute first.
  if (!options.learning.robot.empty()) {
    options.learning.robot = std::filesystem::absolute(options.learning.robot);
  }
  if (!options.learning.scene.empty()) {
    options.learning.scene = std::filesystem::absolute(options.learning.scene);
    // Frames only on what the scene it will be planned in has.
    options.learning.target_frames =
        learning::targetFrames(robot::loadScene(options.learning.scene));
  }
  const learning::LearnedStrategy learned =
      learning::learnStrategy(demos, keyframes, options.learning);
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
      "section VI) and its duration, writes the strategy YAML and, with --report, the\n"
      "stratagem.learn-report/1 JSON. --robot and --scene are written as the strategy's\n"
      "defaults, so that `stratagem plan` runs it. Exit 2 on bad input.\n\n"
      "Example:\n  stratagem learn demos/pour_*.csv -o pour.yaml --report pour.json \\\n"
      "    --robot data/robots/bimanual_lwr.yaml --scene data/scenes/kitchen.yaml");
  cmd->add_option("DEMO", options->demos, "Demonstration CSV files")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", options->output, "Strategy YAML to write")->required();
  cmd->add_option("--report", options->report, "Learning report JSON to write");
  cmd->add_option("--segmenter", options->segmenter, "Keyframe model JSON")
      ->check(CLI::ExistingFile)
      ->capture_default_str();
  cmd->add_flag("--true-keyframes", options->true_keyframes,
                "Use the demonstrations' true keyframes instead of the segmenter");
  addLearningChoices(cmd, options->learning, options->alignment);
  cmd->add_option("--robot", options->learning.robot, "Robot setup written as the default");
  cmd->add_option("--scene", options->learning.scene,
                  "Scene written as the default; constraints are then only in the frames of its "
                  "objects and features (the scene the strategy will be planned in)");
  cmd->add_option("--name", options->learning.strategy_name, "Strategy name")
      ->capture_default_str();
  cmd->add_option("--max-per-arc", options->learning.max_per_arc, "Constraints kept per arc")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--max-per-node", options->learning.max_per_node, "Constraints kept per node")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--padding", options->learning.padding,
                  "Added to every region's outer bounds (m, m/s, N, rad)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--max-workspace-ratio", options->learning.max_workspace_ratio,
                  "Largest volume / reference volume of an informative region")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--max-sweep-ratio", options->learning.max_sweep_ratio,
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
