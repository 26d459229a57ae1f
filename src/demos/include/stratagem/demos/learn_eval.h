#pragma once
/// @file The evaluation of learning on demonstrations with a known truth (`stratagem
/// learn-eval`): demonstrations of a true strategy are generated, a strategy is learned from
/// the first n of them with their keyframes withheld (aligned by the segmenter, learned by
/// learnStrategy), and the learned strategy is scored against the truth.
///
/// Scores per training count n:
/// - keyframes: the aligned node times of the n training demonstrations against their true
///   keyframes (keyframeAccuracy within LearnEvalOptions::keyframe_margin_s), pooled over the
///   demonstrations: F1 from the summed matches, the mean timing error over every pair;
/// - node map: true node i is learned node i when the node counts agree; else the
///   non-decreasing assignment (start to start, end to end) minimising the summed distance
///   between the true nodes' true times and their learned nodes' aligned times in the first
///   training demonstration, two consecutive true nodes on one learned node only where every
///   true arc between them allows a duration of 0 (a settle where nothing moves is one pause to
///   a segmenter: force_grasp's descend_done -> grasp); none when no such assignment exists;
/// - regions: each true constraint is matched to the learned constraint with the same object
///   and quantity and the largest IoU (regionOverlap, frames resolved in the first training
///   demonstration at the middle of the arc's true segment or at the node's true time) among
///   those of the mapped node, or of the learned arcs between the true arc's mapped nodes. A
///   true constraint with no such learned one, or any without a node map, is unmatched;
/// - allowance: each true constraint's share allowed by ALL those learned constraints
///   (constraintAllowance of learning_metrics.h, which counts equivalent forms such as a true
///   orientation box against learned axis cones), over the arc's true segment (the node's
///   true time) of the first training demonstration; 0 without a node map or when not
///   comparable (a frame the demonstration does not have);
/// - coverage: each held-out demonstration aligned to the learned node count (its keyframes
///   withheld), demonstrationCoverage pooled over them, each filtered as learning filters its
///   demonstrations (smoothedDemonstration: the motion is measured, not the sensor noise);
/// - planning: in `new_scenes` placements of the plan scene (placedScene with the robot check,
///   the truth's own fixed objects within the generator's task area and the grasps turned
///   within its grasp yaw, as demo-gen places its scenes)
///   the learned strategy is planned (planStrategy from the scene's start configuration) and,
///   with a node map, the plan is validated against the TRUE strategy, each true node at its
///   mapped learned node's time (as `stratagem check` does); the planned and satisfied shares
///   with the lower ends of their exact 95% (Clopper–Pearson) intervals;
/// - the wall-clock time of alignment and learning.
///
/// evaluateLearningSeeds repeats the evaluation per seed (other demonstrations and scenes)
/// and keeps, per training count, the worst row: the fewest satisfied plans, then the lower
/// coverage.

#include <atomic>
#include <cstdint>
#include <filesystem>
#include <functional>
#include <string>
#include <vector>

#include "stratagem/demos/demo_generator.h"
#include "stratagem/learning/alignment.h"
#include "stratagem/learning/learning_metrics.h"
#include "stratagem/learning/segmenter.h"
#include "stratagem/learning/strategy_learning.h"
#include "stratagem/robot/robot_model.h"
#include "stratagem/robot/scene.h"
#include "stratagem/strategy/strategy_graph.h"

namespace stratagem::demos {

/// How evaluateLearning evaluates.
struct LearnEvalOptions {
  std::vector<int> train_counts{1, 3, 5, 10};      ///< demonstrations learned from, each >= 1
  int held_out = 5;                                ///< demonstrations kept back for coverage, >= 0
  int new_scenes = 20;                             ///< plan scenes tried, >= 0
  std::uint64_t seed = 1;                          ///< of the demonstrations and the new scenes
  double budget_s = 20;                            ///< planning budget of one new scene, s (> 0)
  double keyframe_margin_s = 0.2;                  ///< a node time matches within this, s (> 0)
  double scene_jitter_m = 0.05;                    ///< placedScene jitter of the new scenes, >= 0
  double scene_yaw_deg = kDefaultPlacementYawDeg;  ///< and its yaw, >= 0
  /// The demonstrations (count and seed are set from the options above).
  DemoGenOptions generator;
  learning::LearningOptions learning;    ///< how the strategy is learned
  learning::AlignmentOptions alignment;  ///< how the segmenter's keyframes are aligned
  learning::OverlapOptions overlap;      ///< Monte Carlo IoU samples and seed
  /// Monte Carlo samples of each allowance (> 0); its seed and extent are `overlap`'s.
  int allowance_samples = 2000;
  /// Learn from the true keyframes instead of the segmenter's alignment, for the training and
  /// the held-out demonstrations alike: the figures then measure constraint learning alone.
  bool true_keyframes = false;
  /// The learned strategy is planned with this region margin (withRegionMargin, in [0, 0.5)):
  /// plans keep clear of the learned bounds, which are estimates, as a person's keep clear of
  /// the true ones. 0 plans the learned strategy as learned.
  double plan_margin = 0;
  std::string planner = "tdcsp-birrt";     ///< planner of the new scenes
  planning::PlannerParameters parameters;  ///< its parameters (the seed varies per scene)
  /// Stops the evaluation once true (demonstrations and plans are abandoned; may be null; must
  /// outlive the call). The result of an evaluation stopped so is incomplete.
  const std::atomic<bool>* cancel = nullptr;
};

/// The learned strategy as learn-eval plans it with `margin` (LearnEvalOptions::plan_margin):
/// narrowed by withRegionMargin in its positions, orientation boxes, joints and durations. Kept
/// as learned: the constraints of the arcs from the start node (the start, where the robot
/// stands, holds them only as learned: a cup held 8.5 degrees from upright is outside a
/// narrowed 8-degree cap), and every axis cone (a node's tilt ring near its arc's cap would no
/// longer meet the narrowed cap). Throws UsageError for a margin outside [0, 0.5).
strategy::StrategyGraph plannedStrategy(const strategy::StrategyGraph& learned, double margin);

/// Per true node i > 0 (in node order), whether it may share the learned node of true node
/// i - 1: there is a true arc from node i - 1 to node i and every such arc allows a duration of
/// 0 (a settle where nothing moves is one pause to a segmenter). Entry 0 is false.
std::vector<bool> mayShare(const strategy::StrategyGraph& truth);

/// The node map of the file comment: per true node (share.size() of them), the index of its
/// learned node among `learned_nodes`, given the true nodes' true times and the learned nodes'
/// aligned times in one demonstration. Identity when the counts agree; else the
/// non-decreasing assignment, start to start and end to end, two consecutive true nodes on one
/// learned node only where `share` allows, of least summed |aligned - true| time (dynamic
/// programming). Empty when the times do not fit the counts, a count is below 2, or no such
/// assignment exists.
std::vector<int> nodeMap(std::size_t learned_nodes, const std::vector<bool>& share,
                         const std::vector<double>& true_times,
                         const std::vector<double>& aligned_times);

/// Throws UsageError naming the option when one is out of range.
void checkLearnEvalOptions(const LearnEvalOptions& options);

/// A true constraint and the learned one matched to it.
struct ConstraintMatch {
  std::string where;    ///< "arc FROM -> TO" or "node ID" of the true strategy
  std::string truth;    ///< the true constraint, short form
  std::string learned;  ///< the matched learned constraint, short form; empty when unmatched
  learning::RegionOverlap overlap;  ///< when matched
  /// The share of the true region the learned constraints of the mapped arcs (node) allow,
  /// in [0, 1]; 0 without a node map or when not comparable (file comment).
  double allowance = 0;
};

/// The scores of one training count.
struct LearnEvalRow {
  int train = 0;       ///< demonstrations learned from
  int nodes = 0;       ///< nodes of the learned chain
  int true_nodes = 0;  ///< nodes of the true strategy
  /// Per true node, the index of the learned node it is matched to (empty: none could be).
  std::vector<int> node_map;
  int detected = 0;                      ///< aligned node times of the training demonstrations
  int true_keyframes = 0;                ///< their true keyframes
  learning::KeyframeScore keyframes;     ///< pooled over the training demonstrations
  double timing_error_s = 0;             ///< mean |aligned - true| of the matched node times
  std::vector<ConstraintMatch> matches;  ///< one per true constraint, in the strategy's order
  int matched = 0;                       ///< true constraints with a learned match
  double mean_iou = 0;                   ///< over the matched ones (0 when none)
  double mean_allowance = 0;             ///< over every true constraint (0 when none)
  double volume_ratio = 0;   ///< geometric mean of learned / true volume over the matched ones
  int coverage_samples = 0;  ///< held-out samples tested
  int coverage_inside = 0;   ///< of those, inside the learned constraints
  double coverage = 1.0;     ///< inside / samples (1 when nothing was tested)
  int coverage_skipped = 0;  ///< held-out demonstrations too short for the learned nodes
  /// Per learned arc, then per node with constraints: the held-out samples tested and inside,
  /// summed over the held-out demonstrations (where coverage is lost).
  std::vector<learning::SegmentCoverage> coverage_segments;
  int scenes = 0;         ///< new scenes tried
  int planned = 0;        ///< of those, scenes where the learned strategy was planned
  int satisfied = 0;      ///< of those, plans that satisfy the true strategy
  double learning_s = 0;  ///< alignment and learning, wall-clock seconds
  /// Lower end of the exact 95% (Clopper–Pearson) interval of planned / scenes; 0 without
  /// scenes.
  double planned_lower95 = 0;
  /// Lower end of the exact 95% interval of satisfied / scenes; 0 without scenes.
  double satisfied_lower95 = 0;
  /// Why the first new scene failed, when it did by bad input or the true strategy (else
  /// empty; a plan not found in the budget leaves no note).
  std::string plan_note;
  /// Per new scene, in order: "satisfies the true strategy", "not planned in the budget",
  /// "refused: WHY", "not checked (no node map)" or "true strategy: KIND WHERE WHAT by AMOUNT
  /// at t = T s" (the first violation of the plan).
  std::vector<std::string> plan_outcomes;
  strategy::StrategyGraph learned;  ///< the learned strategy
  std::string learned_yaml;         ///< the learned strategy as `learn` writes it
};

/// What evaluateLearning found.
struct LearnEvalResult {
  int generated = 0;               ///< demonstrations generated (some may have failed)
  int held_out = 0;                ///< of those, kept back for coverage
  double generation_s = 0;         ///< wall-clock time of generating them
  std::vector<LearnEvalRow> rows;  ///< per training count, in the options' order
};

/// Where evaluateLearning is, for a progress display.
struct LearnEvalProgress {
  std::string stage;       ///< "generating", "learning", "scoring", "planning"
  int train = 0;           ///< the training count being evaluated (0 while generating)
  int step = 0;            ///< 0-based step within the stage (demonstration, scene)
  int steps = 0;           ///< steps of the stage
  double elapsed_s = 0;    ///< since evaluateLearning began
  std::uint64_t seed = 0;  ///< the evaluation's seed (LearnEvalOptions::seed)
};

/// Called at every step (may be empty).
using LearnEvalCallback = std::function<void(const LearnEvalProgress&)>;

/// Evaluates learning of `truth` (expanded) as the file comment says: demonstrations in
/// `demo_scene`, new scenes made from `plan_scene`, the segmenter `segmenter` aligning them.
/// The demonstrations generated are max(train_counts) + held_out; training takes the first n
/// of those that could be planned, coverage the last held_out (fewer when not enough were
/// generated). Throws UsageError for options out of range, InputError as the generator, the
/// learner and the validator do, and when fewer demonstrations than the largest training count
/// could be generated.
LearnEvalResult evaluateLearning(const strategy::StrategyGraph& truth,
                                 const robot::RobotModel& robot, const robot::Scene& demo_scene,
                                 const robot::Scene& plan_scene,
                                 const learning::SegmenterModel& segmenter,
                                 const LearnEvalOptions& options,
                                 const LearnEvalCallback& progress = {});

/// One seed's evaluation.
struct LearnEvalSeedRun {
  std::uint64_t seed = 0;  ///< LearnEvalOptions::seed of the run
  LearnEvalResult result;  ///< what evaluateLearning found with it
};

/// A training count's worst row over the seeds and the seed it came from.
struct LearnEvalWorstRow {
  std::uint64_t seed = 0;  ///< the run it comes from
  LearnEvalRow row;        ///< fewest satisfied plans; of those, the lowest coverage
};

/// What evaluateLearningSeeds found.
struct LearnEvalSeedsResult {
  std::vector<LearnEvalSeedRun> runs;    ///< per seed finished, in the order given
  std::vector<LearnEvalWorstRow> worst;  ///< per training count, in the options' order
  bool interrupted = false;  ///< options.cancel stopped it: `runs` holds the seeds finished
};

/// Called with each seed's evaluation as it finishes (may be empty).
using LearnEvalSeedCallback = std::function<void(const LearnEvalSeedRun&)>;

/// evaluateLearning once per seed of `seeds` (options.seed replaced; its progress reports
/// that seed) and, per training count, the worst row over the seeds: the fewest satisfied
/// plans, ties by the lower coverage, then the earlier seed. The seeds of `done` (an earlier,
/// interrupted run's) are taken as they are, not evaluated again; `finished` is called with
/// every seed evaluated now. Once options.cancel is true no seed is begun, the one running is
/// dropped and the result says `interrupted`. Throws UsageError when `seeds` is empty or `done`
/// has rows for other training counts, and as evaluateLearning does.
LearnEvalSeedsResult evaluateLearningSeeds(
    const strategy::StrategyGraph& truth, const robot::RobotModel& robot,
    const robot::Scene& demo_scene, const robot::Scene& plan_scene,
    const learning::SegmenterModel& segmenter, const LearnEvalOptions& options,
    const std::vector<std::uint64_t>& seeds, const LearnEvalCallback& progress = {},
    const std::vector<LearnEvalSeedRun>& done = {}, const LearnEvalSeedCallback& finished = {});

}  // namespace stratagem::demos
