// `stratagem learn-segmenter`: trains the keyframe model on labelled demonstrations.
#include <fmt/format.h>
#include <CLI/CLI.hpp>

#include <filesystem>
#include <iostream>
#include <memory>
#include <vector>

#include "commands.h"
#include "stratagem/core/error.h"
#include "stratagem/learning/demonstration.h"
#include "stratagem/learning/segmenter.h"

namespace stratagem::cli {
namespace {

/// Options of `stratagem learn-segmenter`.
struct LearnSegmenterOptions {
  std::vector<std::filesystem::path> demos;  ///< the demonstrations' CSV files
  std::filesystem::path output;              ///< the model JSON to write
  int holdout = 0;                           ///< the last K files are scored, not trained on
  double score_margin = 0.2;                 ///< a detection within it of a true keyframe counts
  learning::SegmenterTrainingOptions training;
  learning::KeyframeDetectionOptions detection;
};

/// Loads a training demonstration; InputError at its YAML when it has no true keyframes.
learning::Demonstration labelledDemonstration(const std::filesystem::path& csv) {
  learning::Demonstration demo = learning::loadDemonstration(csv);
  if (!demo.keyframes) {
    std::filesystem::path yaml = csv;
    yaml.replace_extension(".yaml");
    throw InputError({yaml.string()}, "a training demonstration needs its true keyframes",
                     "keyframes");
  }
  return demo;
}

std::string scoreText(const learning::KeyframeScore& s) {
  return fmt::format("F1 {:.3f} (precision {:.3f}, recall {:.3f}, {} matched)", s.f1, s.precision,
                     s.recall, s.matched);
}

int runLearnSegmenter(const LearnSegmenterOptions& options) {
  if (options.holdout < 0 || options.holdout >= static_cast<int>(options.demos.size()))
    throw InputError({}, "must leave at least one demonstration to train on", "--holdout",
                     std::to_string(options.holdout));
  std::vector<learning::Demonstration> train, held_out;
  const std::size_t trained = options.demos.size() - static_cast<std::size_t>(options.holdout);
  for (std::size_t i = 0; i < options.demos.size(); ++i)
    (i < trained ? train : held_out).push_back(labelledDemonstration(options.demos[i]));
  const learning::SegmenterModel model = learning::trainSegmenter(train, options.training);
  learning::saveSegmenter(model, options.output);
  std::cout << fmt::format("trained on {} demonstrations, wrote {}\n", train.size(),
                           options.output.string());
  std::cout << fmt::format(
      "training {} within {} s\n",
      scoreText(learning::scoreDetection(model, train, options.detection, options.score_margin)),
      options.score_margin);
  if (!held_out.empty())
    std::cout << fmt::format("held-out ({} demonstrations) {} within {} s\n", held_out.size(),
                             scoreText(learning::scoreDetection(model, held_out, options.detection,
                                                                options.score_margin)),
                             options.score_margin);
  return kExitOk;
}

void addFeatureOptions(CLI::App* cmd, learning::KeyframeFeatureOptions& f) {
  cmd->add_option("--half-window", f.half_window_seconds, "Half window of the rates, seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--context", f.context, "Context slices each side in the feature vector")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--context-step", f.context_step_seconds, "Time between slices, seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--pause-speed", f.pause_speed, "Speed below which an entity pauses, m/s")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--still-speed", f.still_speed, "Top speed of an entity that does not move, m/s")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--still-angular-speed", f.still_angular_speed,
                  "Top angular speed of an entity that does not rotate, rad/s")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--still-joint-speed", f.still_joint_speed,
                  "Top joint speed of a hand that does not move, rad/s")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--still-force-rate", f.still_force_rate,
                  "Top rate of a force magnitude that does not change, N/s")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
}

RegisteredCommand addLearnSegmenter(CLI::App& app) {
  auto options = std::make_shared<LearnSegmenterOptions>();
  auto* cmd = app.add_subcommand("learn-segmenter",
                                 "Train the keyframe model on demonstrations with true keyframes");
  cmd->footer(
      "Trains the logistic keyframe model (paper section VI) on the demonstrations (CSV + YAML\n"
      "beside it; every YAML needs `keyframes`), writes it as stratagem.segmenter/1 JSON and\n"
      "prints the keyframe F1 of detection on the training demonstrations and, with --holdout K,\n"
      "on the last K files, which are not trained on. Inner keyframes only are scored (the\n"
      "first and last times are always nodes). Exit 2 on bad input.\n\n"
      "Example:\n  stratagem learn-segmenter demos/*.csv -o segmenter.json --holdout 5");
  cmd->add_option("DEMO", options->demos, "Demonstration CSV files")
      ->required()
      ->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", options->output, "Model JSON to write")->required();
  cmd->add_option("--holdout", options->holdout, "Score, not train on, the last K files")
      ->capture_default_str();
  cmd->add_option("--margin", options->training.label_margin_seconds,
                  "A time within it of a true keyframe is a positive label, seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  cmd->add_option("--l2", options->training.l2, "L2 weight on the logistic weights")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--threshold", options->detection.threshold,
                  "Least node probability of a detected keyframe (scoring)")
      ->check(CLI::Range(0.0, 1.0))
      ->capture_default_str();
  cmd->add_option("--min-separation", options->detection.min_separation_seconds,
                  "Least time between detected keyframes, seconds (scoring)")
      ->check(CLI::NonNegativeNumber)
      ->capture_default_str();
  cmd->add_option("--score-margin", options->score_margin,
                  "A detection within it of a true keyframe is a match, seconds")
      ->check(CLI::PositiveNumber)
      ->capture_default_str();
  addFeatureOptions(cmd, options->training.features);
  return {cmd, [options] { return runLearnSegmenter(*options); }};
}

}  // namespace

const CommandRegistration kLearnSegmenter{20, addLearnSegmenter};

}  // namespace stratagem::cli
