// `stratagem learn-eval`: learning scored against a known truth (demos/learn_eval.h).
#include <fmt/format.h>

#include <CLI/CLI.hpp>
#include <cstdint>
#include <iostream>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "cli_output.h"
#include "commands.h"
#include "stratagem/api/data_directory.h"
#include "stratagem/api/problem.h"
#include "stratagem/core/error.h"
#include "stratagem/core/file_output.h"
#include "stratagem/demos/learn_eval.h"
#include "stratagem/demos/learn_eval_report.h"
#include "stratagem/learning/segmenter.h"
#include "stratagem/robot/scene.h"

namespace stratagem::cli {
namespace {

/// Options of `stratagem learn-eval`.
struct LearnEvalCommandOptions {
  std::filesystem::path strategy;
  std::optional<std::filesystem::path> robot;
  std::optional<std::filesystem::path> scene;
  std::optional<std::filesystem::path> plan_scene;
  std::vector<std::filesystem::path> package_paths;
  std::optional<std::filesystem::path> segmenter;  ///< the shipped one when unset
  std::optional<std::filesystem::path> json;
  /// --resume: the JSON of an interrupted --seeds run, whose seed log holds the seeds finished.
  std::optional<std::filesystem::path> resume;
  demos::LearnEvalOptions eval;
  std::vector<std::uint64_t> seeds;  ///< --seeds: one evaluation per seed (empty: --seed's)
  bool seed_given = false;           ///< whether --seed was given
};

void showProgress(const demos::LearnEvalProgress& p) {
  const std::string who = p.train > 0 ? fmt::format(" (n = {})", p.train) : "";
  const std::string text = fmt::format("seed {}: {}{} {}/{} {:.1f} s", p.seed, p.stage, who,
                                       p.step + 1, p.steps, p.elapsed_s);
  showProgressLine(text);
}

/// Bad option values are bad input (exit 2), not misuse.
void checkOptions(const LearnEvalCommandOptions& options) {
  checkAsInput(
      [&] {
        demos::checkLearnEvalOptions(options.eval);
        if (options.seed_given && !options.seeds.empty())
          throw UsageError("learn-eval: give --seed or --seeds, not both");
        if (options.json && options.resume)
          throw UsageError("learn-eval: give --json or --resume, not both");
        if (options.resume && options.seeds.empty())
          throw UsageError("learn-eval: --resume continues a --seeds run: give its --seeds");
      },
      "learn-eval options");
}

std::string share(int part, int whole) {
  return whole > 0 ? fmt::format("{}/{}", part, whole) : "-";
}

/// "k/n (>=lower)": the share and the lower end of its 95% interval; "-" without trials.
std::string boundedShare(int part, int whole, double lower) {
  return whole > 0 ? fmt::format("{}/{} (>={:.2f})", part, whole, lower) : "-";
}

/// The table of `rows`, each preceded by its seed when `seeds` is given (one per row).
void printRows(const std::vector<const demos::LearnEvalRow*>& rows,
               const std::vector<std::uint64_t>& seeds = {}) {
  const std::string seed_head = seeds.empty() ? "" : fmt::format("{:>6} ", "seed");
  std::cout << seed_head
            << fmt::format("{:>5} {:>7} {:>6} {:>9} {:>9} {:>6} {:>9} {:>9} {:>9} {:>15} {:>9}\n",
                           "demos", "nodes", "F1", "timing_s", "IoU", "allow", "matched",
                           "vol_ratio", "coverage", "plan_ok", "learn_s");
  for (std::size_t k = 0; k < rows.size(); ++k) {
    const demos::LearnEvalRow& row = *rows[k];
    if (!seeds.empty()) std::cout << fmt::format("{:>6} ", seeds[k]);
    std::cout << fmt::format(
        "{:>5} {:>7} {:>6.3f} {:>9.3f} {:>9.3f} {:>6.3f} {:>9} {:>9.3g} {:>9.3f} {:>15} "
        "{:>9.2f}\n",
        row.train, fmt::format("{}/{}", row.nodes, row.true_nodes), row.keyframes.f1,
        row.timing_error_s, row.mean_iou, row.mean_allowance,
        share(row.matched, static_cast<int>(row.matches.size())), row.volume_ratio, row.coverage,
        boundedShare(row.satisfied, row.scenes, row.satisfied_lower95), row.learning_s);
  }
}

/// The heading, the table and each scene's outcome of one evaluation.
void printTable(const demos::LearnEvalResult& result, const std::string& heading) {
  std::cout << fmt::format("learn-eval {}: {} demonstrations generated in {:.1f} s, {} held out\n",
                           heading, result.generated, result.generation_s, result.held_out);
  std::vector<const demos::LearnEvalRow*> rows;
  for (const demos::LearnEvalRow& row : result.rows) rows.push_back(&row);
  printRows(rows);
  for (const demos::LearnEvalRow& row : result.rows) {
    for (std::size_t s = 0; s < row.plan_outcomes.size(); ++s)
      std::cout << fmt::format("n = {}, scene {}: {}\n", row.train, s + 1, row.plan_outcomes[s]);
  }
}

/// Each seed's table, then the worst row per training count over the seeds.
void printSeedTables(const demos::LearnEvalSeedsResult& result, const std::string& name) {
  for (const demos::LearnEvalSeedRun& run : result.runs) {
    printTable(run.result, fmt::format("{}, seed {}", name, run.seed));
    std::cout << "\n";
  }
  std::vector<const demos::LearnEvalRow*> rows;
  std::vector<std::uint64_t> seeds;
  for (const demos::LearnEvalWorstRow& worst : result.worst) {
    rows.push_back(&worst.row);
    seeds.push_back(worst.seed);
  }
  std::cout << fmt::format("learn-eval {}: worst over {} seeds (fewest plan_ok, then coverage)\n",
                           name, result.runs.size());
  printRows(rows, seeds);
}

robot::Scene planSceneOf(const LearnEvalCommandOptions& options, const api::Problem& files) {
  if (!options.plan_scene && files.loaded.scene.empty())
    throw InputError({options.strategy.string()}, "the strategy names no scene to plan in",
                     "--plan-scene");
  robot::Scene scene = robot::loadScene(options.plan_scene.value_or(files.loaded.scene));
  robot::validateScene(scene, files.robot);
  return scene;
}

/// What an interrupted run says: what finished and how to go on.
int interrupted(const demos::LearnEvalSeedsResult& result,
                const std::optional<std::filesystem::path>& json) {
  std::cout << fmt::format(
      "interrupted: {} seed(s) finished{}\n", result.runs.size(),
      json ? fmt::format("; the others are evaluated with --resume {}", json->string()) : "");
  return kExitInterrupted;
}

int runLearnEval(LearnEvalCommandOptions options) {
  checkOptions(options);
  const api::Problem files =
      api::loadProblem(options.strategy, options.robot, options.scene, options.package_paths);
  const robot::Scene plan_scene = planSceneOf(options, files);
  const learning::SegmenterModel segmenter =
      learning::loadSegmenter(options.segmenter.value_or(api::defaultSegmenter()));
  const std::string& name = files.loaded.name;
  const InterruptGuard guard;
  options.eval.cancel = guard.flag();
  if (options.seeds.empty()) {
    const demos::LearnEvalResult result =
        demos::evaluateLearning(files.expanded, files.robot, files.scene, plan_scene, segmenter,
                                options.eval, showProgress);
    clearProgressLine();
    if (guard.interrupted()) return interrupted({}, {});
    printTable(result, name);
    if (options.json) {
      writeFileAtomically(*options.json, demos::learnEvalJson(result, options.eval.seed, name));
    }
    return kExitOk;
  }
  const std::optional<std::filesystem::path> json = options.resume ? options.resume : options.json;
  std::vector<demos::LearnEvalSeedRun> done;
  if (options.resume) done = demos::readSeedLog(demos::seedLogOf(*options.resume), name);
  std::optional<AppendOnlyFile> log;
  if (json) log.emplace(demos::seedLogOf(*json), options.resume.has_value());
  const demos::LearnEvalSeedsResult result = demos::evaluateLearningSeeds(
      files.expanded, files.robot, files.scene, plan_scene, segmenter, options.eval, options.seeds,
      showProgress, done, [&](const demos::LearnEvalSeedRun& run) {
        if (log) log->append(demos::seedLogLine(run, name));
      });
  clearProgressLine();
  if (result.interrupted) return interrupted(result, json);
  printSeedTables(result, name);
  if (json) writeFileAtomically(*json, demos::learnEvalSeedsJson(result, name));
  return kExitOk;
}

RegisteredCommand addLearnEval(CLI::App& app) {
  auto options = std::make_shared<LearnEvalCommandOptions>();
  auto* cmd = app.add_subcommand(
      "learn-eval", "Learn a known strategy from its generated demonstrations and score it");
  cmd->footer(
      "Generates max(--train) + --held-out demonstrations of TRUE_STRATEGY in --scene (as\n"
      "demo-gen does, with --jitter, --yaw, --task-area and --grasp-yaw; the new scenes are\n"
      "placed with the last two as well), then for each training count n: aligns the first n with "
      "the segmenter\n"
      "(their keyframes withheld), learns a strategy, and scores it: keyframe F1 within\n"
      "--margin and the mean timing error of the matched node times; per true constraint the\n"
      "Monte Carlo IoU and volume ratio of the learned constraint of the same object and\n"
      "quantity on the same arc (node), arcs matched by order when the node counts agree\n"
      "(matched = true constraints with a learned match; when the node counts differ, true nodes\n"
      "map in order to the learned nodes nearest in time); per true constraint the share of its\n"
      "region that ALL the learned constraints of its arc (node) allow, equivalent forms such as\n"
      "axis cones for an orientation box included (allow: the mean, --allow-samples samples\n"
      "each); the share of the held-out demonstrations' samples inside the learned constraints\n"
      "(coverage); the share of --scenes placements of --plan-scene in which the learned\n"
      "strategy plans and the plan satisfies the TRUE strategy (plan_ok, as `check`, with the\n"
      "lower end of its exact 95% Clopper-Pearson interval); the alignment and learning time.\n"
      "--seeds A,B,... repeats it all per seed and adds the worst row per training count (fewest\n"
      "plan_ok, then lowest coverage); it excludes --seed. Ctrl-C (SIGINT, SIGTERM) stops it,\n"
      "keeping the seeds finished in the seed log; --resume FILE evaluates the rest.\n"
      "Exit 0 when evaluated, 2 on bad input, 130 when interrupted.\n\n"
      "Example:\n"
      "  stratagem learn-eval data/strategies/pour_in.yaml --scene data/scenes/kitchen_demo.yaml "
      "--plan-scene data/scenes/kitchen.yaml --train 1,3,5,10 --seeds 1,2,3 --json eval.json\n"
      "  stratagem learn-eval data/strategies/pour_standing.yaml --scene "
      "data/scenes/kitchen_standing_demo.yaml --grasp-yaw 180 --train 5 --seeds 7,8,9,10");
  cmd->add_option("TRUE_STRATEGY", options->strategy, "The true strategy YAML")->required();
  cmd->add_option("--robot", options->robot, "Robot setup YAML (default: the strategy's)");
  cmd->add_option("--scene", options->scene,
                  "Scene of the demonstrations (default: the strategy's)");
  cmd->add_option("--plan-scene", options->plan_scene,
                  "Scene the new scenes are placed from (default: the strategy's)");
  auto& e = options->eval;
  cmd->add_option("--train", e.train_counts, "Training counts, e.g. 1,3,5,10")
      ->delimiter(',')
      ->capture_default_str();
  cmd->add_option("--held-out", e.held_out, "Demonstrations kept back for coverage")
      ->capture_default_str();
  cmd->add_option("--scenes", e.new_scenes, "New scenes to plan the learned strategy in")
      ->capture_default_str();
  CLI::Option* seed = cmd->add_option("--seed", e.seed, "Random seed (demonstrations, scenes)")
                          ->capture_default_str();
  cmd->add_option("--seeds", options->seeds,
                  "Seeds to evaluate one after another, e.g. 1,2,3 (then the worst row per "
                  "training count); not with --seed")
      ->delimiter(',');
  cmd->add_option("--budget", e.budget_s, "Planning budget per new scene, seconds")
      ->capture_default_str();
  cmd->add_option("--plan-margin", e.plan_margin,
                  "Plan the learned strategy with this region margin, as demo-gen's "
                  "--region-margin (plans keep clear of the learned bounds); 0: as learned")
      ->capture_default_str()
      ->check(CLI::Range(0.0, 0.499));
  cmd->add_option("--demo-budget", e.generator.budget_s,
                  "Planning budget per demonstration attempt, seconds")
      ->capture_default_str();
  cmd->add_option("--margin", e.keyframe_margin_s, "Keyframe match margin, seconds")
      ->capture_default_str();
  cmd->add_option("--iou-samples", e.overlap.samples, "Monte Carlo samples per IoU")
      ->capture_default_str();
  cmd->add_option("--allow-samples", e.allowance_samples,
                  "Monte Carlo samples per allowance (allow column)")
      ->capture_default_str();
  cmd->add_option("--planner", e.planner, "Planner of the new scenes")->capture_default_str();
  cmd->add_option("--segmenter", options->segmenter,
                  "Segmenter model JSON (default: the shipped data/models/segmenter.json)");
  cmd->add_flag("--true-keyframes", e.true_keyframes,
                "Learn from the true keyframes (bypass the segmenter: constraint learning alone)");
  addLearningChoices(cmd, e.learning, e.alignment);
  addPlacementChoices(cmd,
                      e.generator);  // the demonstrations' (task area, grasp yaw: new scenes' too)
  cmd->add_option("--json", options->json,
                  "Write stratagem.learn-eval/1 JSON here (with --seeds, each finished seed is "
                  "also appended to JSON.seeds.jsonl as it ends)");
  cmd->add_option("--resume", options->resume,
                  "Resume the interrupted --seeds run whose --json was this file: the seeds its "
                  "seed log holds are kept, the others evaluated (same --seeds and options)");
  addPlannerParameters(cmd, e.parameters);
  cmd->add_option("--package-path", options->package_paths,
                  "Folder where package://NAME/... resolves as FOLDER/NAME/... (repeatable)");
  return {cmd, [options, seed] {
            options->seed_given = seed->count() > 0;
            return runLearnEval(*options);
          }};
}

const CommandRegistration kLearnEval{40, addLearnEval};

}  // namespace
}  // namespace stratagem::cli
