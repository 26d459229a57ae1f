#include "stratagem/demos/learn_eval.h"

#include "stratagem/constraints/constrained_object.h"

#include <fmt/format.h>
#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <optional>
#include <utility>

#include "stratagem/core/error.h"
#include "stratagem/core/rng.h"
#include "stratagem/demos/placement.h"
#include "stratagem/demos/region_margin.h"
#include "stratagem/learning/alignment.h"
#include "stratagem/learning/smoothing.h"
#include "stratagem/planning/strategy_planner.h"
#include "stratagem/strategy/strategy_io.h"
#include "stratagem/validation/trajectory.h"
#include "stratagem/validation/validator.h"

namespace stratagem::demos {
namespace {

using Clock = std::chrono::steady_clock;
using learning::Demonstration;

double secondsSince(Clock::time_point began) {
  return std::chrono::duration<double>(Clock::now() - began).count();
}

/// The evaluation's state shared by its steps.
struct Context {
  const strategy::StrategyGraph& truth;
  const robot::RobotModel& robot;
  const learning::SegmenterModel& segmenter;
  const LearnEvalOptions& options;
  const LearnEvalCallback& progress;
  Clock::time_point began;

  void report(const std::string& stage, int train, int step, int steps) const {
    if (progress) progress({stage, train, step, steps, secondsSince(began), options.seed});
  }
};

std::vector<Demonstration> withoutKeyframes(std::vector<Demonstration> demos) {
  for (Demonstration& demo : demos) demo.keyframes.reset();
  return demos;
}

/// The aligned node times against the true keyframes, pooled over the demonstrations.
void scoreKeyframes(const std::vector<Demonstration>& train,
                    const std::vector<std::vector<double>>& aligned, double margin,
                    LearnEvalRow& row) {
  double total_error = 0;
  for (std::size_t d = 0; d < train.size(); ++d) {
    const std::vector<double>& truth = *train[d].keyframes;
    const learning::KeyframeAccuracy accuracy =
        learning::keyframeAccuracy(aligned[d], truth, margin);
    row.detected += static_cast<int>(aligned[d].size());
    row.true_keyframes += static_cast<int>(truth.size());
    row.keyframes.matched += accuracy.score.matched;
    total_error += accuracy.mean_timing_error_seconds * accuracy.score.matched;
  }
  const int matched = row.keyframes.matched;
  row.keyframes.precision = row.detected > 0 ? matched / static_cast<double>(row.detected) : 1.0;
  row.keyframes.recall =
      row.true_keyframes > 0 ? matched / static_cast<double>(row.true_keyframes) : 1.0;
  const double sum = row.keyframes.precision + row.keyframes.recall;
  row.keyframes.f1 = sum > 0 ? 2 * row.keyframes.precision * row.keyframes.recall / sum : 0.0;
  row.timing_error_s = matched > 0 ? total_error / matched : 0.0;
}

/// Whether `a` is a worse row than `b`: fewer satisfied plans, or as many and lower coverage.
bool isWorse(const LearnEvalRow& a, const LearnEvalRow& b) {
  if (a.satisfied != b.satisfied) return a.satisfied < b.satisfied;
  return a.coverage < b.coverage;
}

/// The mean IoU and the geometric mean volume ratio of the matched constraints, the mean
/// allowance of all.
void summarise(LearnEvalRow& row) {
  double iou = 0;
  double log_ratio = 0;
  int ratios = 0;
  double allowance = 0;
  for (const ConstraintMatch& match : row.matches) {
    allowance += match.allowance;
    if (match.learned.empty()) continue;
    ++row.matched;
    iou += match.overlap.iou;
    if (match.overlap.volume_ratio > 0 && std::isfinite(match.overlap.volume_ratio)) {
      log_ratio += std::log(match.overlap.volume_ratio);
      ++ratios;
    }
  }
  row.mean_iou = row.matched > 0 ? iou / row.matched : 0.0;
  row.volume_ratio = ratios > 0 ? std::exp(log_ratio / ratios) : 0.0;
  row.mean_allowance =
      row.matches.empty() ? 0.0 : allowance / static_cast<double>(row.matches.size());
}

/// constraintAllowance of `truth` by every candidate over [from, to] of `demo`; 0 when they
/// cannot be compared there (a frame the demonstration does not have).
double allowanceOf(const strategy::DomainConstraint& truth,
                   const std::vector<const strategy::DomainConstraint*>& candidates,
                   const Demonstration& demo, double from, double to,
                   const LearnEvalOptions& options) {
  learning::OverlapOptions overlap = options.overlap;
  overlap.samples = options.allowance_samples;
  try {
    return learning::constraintAllowance(truth, candidates, demo, from, to, overlap);
  } catch (const InputError&) {
    return 0.0;
  }
}

/// The learned constraint among `candidates` with the object and quantity of `truth` that
/// overlaps it most, compared in `demo` at `time`.
ConstraintMatch bestMatch(const strategy::DomainConstraint& truth,
                          const std::vector<const strategy::DomainConstraint*>& candidates,
                          const Demonstration& demo, double time,
                          const learning::OverlapOptions& options, std::string where) {
  ConstraintMatch match{std::move(where), strategy::toShortString(truth), {}, {}};
  for (const strategy::DomainConstraint* learned : candidates) {
    if (learned->object != truth.object || learned->quantity != truth.quantity) continue;
    learning::RegionOverlap overlap;
    try {
      overlap = learning::regionOverlap(*learned, truth, demo, time, options);
    } catch (const InputError&) {
      continue;  // a frame the demonstration does not have: not comparable
    }
    if (match.learned.empty() || overlap.iou > match.overlap.iou) {
      match.learned = strategy::toShortString(*learned);
      match.overlap = overlap;
    }
  }
  return match;
}

/// A true constraint's best match among `candidates` (frames resolved in the middle of
/// `segment`, seconds of `demo`) and, when the nodes are mapped, its allowance by all of them
/// over `segment`.
ConstraintMatch scoreConstraint(const strategy::DomainConstraint& truth,
                                const std::vector<const strategy::DomainConstraint*>& candidates,
                                const Demonstration& demo, const Interval<double>& segment,
                                bool mapped, const LearnEvalOptions& options, std::string where) {
  ConstraintMatch match = bestMatch(truth, candidates, demo, (segment.lo + segment.hi) / 2,
                                    options.overlap, std::move(where));
  if (mapped)
    match.allowance = allowanceOf(truth, candidates, demo, segment.lo, segment.hi, options);
  return match;
}

/// The constraints of the learned chain's arcs from node `first` to node `last`.
std::vector<const strategy::DomainConstraint*> arcConstraints(
    const strategy::StrategyGraph& learned, int first, int last) {
  std::vector<const strategy::DomainConstraint*> constraints;
  for (int k = first; k < last; ++k)
    for (const strategy::DomainConstraint& c :
         learned.arcs[static_cast<std::size_t>(k)].constraints)
      constraints.push_back(&c);
  return constraints;
}

std::vector<const strategy::DomainConstraint*> nodeConstraints(const strategy::Node& node) {
  std::vector<const strategy::DomainConstraint*> constraints;
  for (const strategy::DomainConstraint& c : node.constraints) constraints.push_back(&c);
  return constraints;
}

/// Every true constraint matched to the learned one of its arc (the learned arcs between the
/// mapped nodes) or node (the mapped node), frames resolved in `demo` at the true times, and
/// scored by the allowance of all of them (none without a node map).
void matchConstraints(const strategy::StrategyGraph& truth, const strategy::StrategyGraph& learned,
                      const Demonstration& demo, const LearnEvalOptions& options,
                      LearnEvalRow& row) {
  const std::vector<double>& times = *demo.keyframes;
  const bool mapped = !row.node_map.empty() && learned.arcs.size() + 1 == learned.nodes.size();
  const auto indexOf = [&](const std::string& id) { return truth.nodeIndex(id).value(); };
  const auto timeOf = [&](const std::string& id) {
    return times[std::min(indexOf(id), times.size() - 1)];
  };
  for (const strategy::Arc& arc : truth.arcs) {
    const auto candidates = mapped ? arcConstraints(learned, row.node_map[indexOf(arc.from)],
                                                    row.node_map[indexOf(arc.to)])
                                   : std::vector<const strategy::DomainConstraint*>{};
    for (const strategy::DomainConstraint& c : arc.constraints)
      row.matches.push_back(scoreConstraint(c, candidates, demo, {timeOf(arc.from), timeOf(arc.to)},
                                            mapped, options, strategy::nameOf(arc)));
  }
  for (std::size_t i = 0; i < truth.nodes.size(); ++i) {
    const strategy::Node& node = truth.nodes[i];
    const auto candidates =
        mapped ? nodeConstraints(learned.nodes[static_cast<std::size_t>(row.node_map[i])])
               : std::vector<const strategy::DomainConstraint*>{};
    for (const strategy::DomainConstraint& c : node.constraints)
      row.matches.push_back(scoreConstraint(c, candidates, demo, {timeOf(node.id), timeOf(node.id)},
                                            mapped, options, strategy::nameOf(node)));
  }
  summarise(row);
}

/// Adds the arcs' and nodes' coverage of one held-out demonstration to the sums `segments`
/// (empty at the first).
void addSegments(const learning::Coverage& coverage,
                 std::vector<learning::SegmentCoverage>& segments) {
  std::vector<learning::SegmentCoverage> these = coverage.arcs;
  these.insert(these.end(), coverage.nodes.begin(), coverage.nodes.end());
  if (segments.empty()) {
    segments = std::move(these);
    return;
  }
  for (std::size_t i = 0; i < segments.size(); ++i) {
    segments[i].samples += these[i].samples;
    segments[i].inside += these[i].inside;
  }
}

/// Coverage of the held-out demonstrations, each aligned alone to the learned node count.
void scoreCoverage(const Context& context, const std::vector<Demonstration>& held_out,
                   LearnEvalRow& row) {
  learning::AlignmentOptions alignment = context.options.alignment;
  alignment.nodes = row.nodes;
  for (std::size_t d = 0; d < held_out.size(); ++d) {
    context.report("scoring", row.train, static_cast<int>(d), static_cast<int>(held_out.size()));
    const std::vector<Demonstration> one = withoutKeyframes({held_out[d]});
    std::vector<std::vector<double>> keyframes;
    try {
      keyframes = context.options.true_keyframes
                      ? std::vector<std::vector<double>>{*held_out[d].keyframes}
                      : learning::alignDemonstrations(context.segmenter, one, alignment).keyframes;
    } catch (const InputError&) {
      keyframes.clear();  // too few peaks for the learned node count
    }
    if (keyframes.empty() || static_cast<int>(keyframes.front().size()) != row.nodes) {
      ++row.coverage_skipped;  // not comparable with the learned chain
      continue;
    }
    // The motion, not the sensor noise: filtered as learning filters its demonstrations.
    const learning::Coverage coverage = learning::demonstrationCoverage(
        row.learned,
        learning::smoothedDemonstration(one.front(),
                                        context.options.learning.smoothing_half_window_s),
        keyframes.front());
    row.coverage_samples += coverage.samples;
    row.coverage_inside += coverage.inside;
    addSegments(coverage, row.coverage_segments);
  }
  if (row.coverage_samples > 0)
    row.coverage = row.coverage_inside / static_cast<double>(row.coverage_samples);
}

/// The plan as a trajectory of the TRUE strategy: learned node i's time is true node i's.
validation::Trajectory asTrueTrajectory(const planning::Plan& plan,
                                        const strategy::StrategyGraph& learned,
                                        const strategy::StrategyGraph& truth,
                                        const std::vector<int>& node_map) {
  const planning::TimedPath path = planning::toTimedPath(plan);
  validation::Trajectory trajectory;
  trajectory.strategy = truth.name;
  for (std::size_t k = 0; k < path.times.size(); ++k)
    trajectory.points.push_back({path.times[k], path.configurations[k], {}});
  for (std::size_t i = 0; i < truth.nodes.size(); ++i)
    trajectory.node_times[truth.nodes[i].id] =
        path.node_times.at(learned.nodes[static_cast<std::size_t>(node_map[i])].id);
  return trajectory;
}

/// Plans the learned strategy in every new scene and checks the plans against the truth.
void scorePlanning(const Context& context, const std::vector<robot::Scene>& scenes,
                   LearnEvalRow& row) {
  const bool checkable = !row.node_map.empty();
  const strategy::StrategyGraph planned = plannedStrategy(row.learned, context.options.plan_margin);
  for (std::size_t s = 0; s < scenes.size(); ++s) {
    context.report("planning", row.train, static_cast<int>(s), static_cast<int>(scenes.size()));
    ++row.scenes;
    planning::StrategyPlanOptions plan_options;
    plan_options.planner = context.options.planner;
    plan_options.parameters = context.options.parameters;
    plan_options.parameters.seed = demoSeed(context.options.seed, static_cast<int>(s), 1);
    const Eigen::VectorXd start = robot::startConfiguration(context.robot, scenes[s]);
    planning::Plan plan;
    try {
      plan = planning::planStrategy(
          context.robot, scenes[s], planned, start, plan_options,
          Termination::timeBudget(context.options.budget_s).withCancelFlag(context.options.cancel));
    } catch (const InputError& e) {
      if (row.plan_note.empty()) row.plan_note = e.what();
      row.plan_outcomes.push_back(std::string("refused: ") + e.what());
      continue;
    }
    if (!plan.solved()) {
      row.plan_outcomes.emplace_back("not planned in the budget");
      continue;
    }
    ++row.planned;
    if (!checkable) {
      row.plan_outcomes.emplace_back("not checked (no node map)");
      continue;
    }
    const validation::ValidationReport report =
        validation::validate(context.truth, context.robot, scenes[s],
                             asTrueTrajectory(plan, row.learned, context.truth, row.node_map));
    if (report.valid()) {
      ++row.satisfied;
      row.plan_outcomes.emplace_back("satisfies the true strategy");
      continue;
    }
    const validation::Violation& v = *report.violation;
    const std::string violation =
        "true strategy: " + validation::toString(v.kind) + " " + v.where + " " + v.what;
    if (row.plan_note.empty()) row.plan_note = violation;
    row.plan_outcomes.push_back(
        fmt::format("{} by {:.3g} at t = {:.2f} s", violation, v.amount, v.time));
  }
  row.planned_lower95 = learning::clopperPearsonLower(row.planned, row.scenes);
  row.satisfied_lower95 = learning::clopperPearsonLower(row.satisfied, row.scenes);
}

LearnEvalRow evaluateRow(const Context& context, const std::vector<Demonstration>& demos, int train,
                         const std::vector<Demonstration>& held_out,
                         const std::vector<robot::Scene>& scenes) {
  LearnEvalRow row;
  row.train = train;
  row.true_nodes = static_cast<int>(context.truth.nodes.size());
  const std::vector<Demonstration> truths(demos.begin(), demos.begin() + train);
  const std::vector<Demonstration> withheld = withoutKeyframes(truths);
  context.report("learning", train, 0, 1);
  const Clock::time_point began = Clock::now();
  std::vector<std::vector<double>> keyframes;
  if (context.options.true_keyframes) {
    for (const Demonstration& demo : truths) keyframes.push_back(*demo.keyframes);
  } else {
    keyframes =
        learning::alignDemonstrations(context.segmenter, withheld, context.options.alignment)
            .keyframes;
  }
  learning::LearnedStrategy learned =
      learning::learnStrategy(withheld, keyframes, context.options.learning);
  row.learning_s = secondsSince(began);
  row.learned = std::move(learned.strategy);
  row.learned_yaml = strategy::strategyYaml(row.learned);
  row.nodes = static_cast<int>(row.learned.nodes.size());
  scoreKeyframes(truths, keyframes, context.options.keyframe_margin_s, row);
  row.node_map = nodeMap(row.learned.nodes.size(), mayShare(context.truth),
                         *truths.front().keyframes, keyframes.front());
  matchConstraints(context.truth, row.learned, truths.front(), context.options, row);
  scoreCoverage(context, held_out, row);
  scorePlanning(context, scenes, row);
  return row;
}

/// The plan scene placed anew, as demo-gen places its scenes: the truth's own fixed objects
/// within the generator's task area, the grasps turned within its grasp yaw.
std::vector<robot::Scene> newScenes(const strategy::StrategyGraph& truth,
                                    const robot::Scene& plan_scene, const robot::RobotModel& robot,
                                    const LearnEvalOptions& options) {
  Rng rng(demoSeed(options.seed, 0, 1000));
  const SceneVariation variation{options.scene_jitter_m, options.scene_yaw_deg,
                                 options.generator.task_area_m, options.generator.grasp_yaw_deg};
  std::vector<robot::Scene> scenes;
  for (int s = 0; s < options.new_scenes; ++s)
    scenes.push_back(variedScene(plan_scene, truth, variation, rng, &robot));
  return scenes;
}

/// `narrowed`'s constraints, with the direction bounds and, on an arc from the start node,
/// every constraint as learned.
void keepAsLearned(std::vector<strategy::DomainConstraint>& narrowed,
                   const std::vector<strategy::DomainConstraint>& learned, bool from_start) {
  for (std::size_t c = 0; c < learned.size(); ++c)
    if (from_start || constraints::axisOf(learned[c].quantity)) narrowed[c] = learned[c];
}

}  // namespace

strategy::StrategyGraph plannedStrategy(const strategy::StrategyGraph& learned, double margin) {
  strategy::StrategyGraph planned = withRegionMargin(learned, margin);
  for (std::size_t n = 0; n < learned.nodes.size(); ++n)
    keepAsLearned(planned.nodes[n].constraints, learned.nodes[n].constraints, false);
  for (std::size_t a = 0; a < learned.arcs.size(); ++a)
    keepAsLearned(planned.arcs[a].constraints, learned.arcs[a].constraints,
                  learned.arcs[a].from == learned.nodes.front().id);
  return planned;
}

std::vector<bool> mayShare(const strategy::StrategyGraph& truth) {
  std::vector<bool> share(truth.nodes.size(), false);
  for (std::size_t i = 1; i < truth.nodes.size(); ++i) {
    bool joined = false, zero = true;
    for (const strategy::Arc& arc : truth.arcs)
      if (arc.from == truth.nodes[i - 1].id && arc.to == truth.nodes[i].id) {
        joined = true;
        zero = zero && arc.duration.contains(0.0);
      }
    share[i] = joined && zero;
  }
  return share;
}

std::vector<int> nodeMap(std::size_t learned_nodes, const std::vector<bool>& share,
                         const std::vector<double>& true_times,
                         const std::vector<double>& aligned_times) {
  const std::size_t true_nodes = share.size();
  if (true_times.size() != true_nodes || aligned_times.size() != learned_nodes || true_nodes < 2 ||
      learned_nodes < 2)
    return {};
  std::vector<int> map(true_nodes);
  if (true_nodes == learned_nodes) {
    for (std::size_t i = 0; i < true_nodes; ++i) map[i] = static_cast<int>(i);
    return map;
  }
  const double inf = std::numeric_limits<double>::infinity();
  // best[i][j]: least cost of true nodes 0..i with node i on learned node j; from[i][j] its j'.
  std::vector<std::vector<double>> best(true_nodes, std::vector<double>(learned_nodes, inf));
  std::vector<std::vector<std::size_t>> from(true_nodes, std::vector<std::size_t>(learned_nodes));
  best[0][0] = std::abs(aligned_times[0] - true_times[0]);
  for (std::size_t i = 1; i < true_nodes; ++i)
    for (std::size_t j = 1; j < learned_nodes; ++j)
      for (std::size_t k = 0; k <= j; ++k) {
        if (k == j && !share[i]) continue;
        const double cost = best[i - 1][k] + std::abs(aligned_times[j] - true_times[i]);
        if (cost < best[i][j]) {
          best[i][j] = cost;
          from[i][j] = k;
        }
      }
  if (best[true_nodes - 1][learned_nodes - 1] == inf) return {};
  std::size_t j = learned_nodes - 1;
  for (std::size_t i = true_nodes; i-- > 0;) {
    map[i] = static_cast<int>(j);
    if (i > 0) j = from[i][j];
  }
  return map;
}

void checkLearnEvalOptions(const LearnEvalOptions& options) {
  if (options.train_counts.empty()) throw UsageError("learn-eval: train_counts must not be empty");
  for (const int n : options.train_counts)
    if (n < 1) throw UsageError("learn-eval: every train count must be >= 1");
  if (options.held_out < 0) throw UsageError("learn-eval: held_out must be >= 0");
  if (options.new_scenes < 0) throw UsageError("learn-eval: new_scenes must be >= 0");
  if (!(options.budget_s > 0)) throw UsageError("learn-eval: budget_s must be > 0");
  if (!(options.keyframe_margin_s > 0))
    throw UsageError("learn-eval: keyframe_margin_s must be > 0");
  if (!(options.plan_margin >= 0 && options.plan_margin < 0.5))
    throw UsageError("learn-eval: plan_margin must lie in [0, 0.5)");
  if (!(options.scene_jitter_m >= 0) || !(options.scene_yaw_deg >= 0))
    throw UsageError("learn-eval: scene_jitter_m and scene_yaw_deg must be >= 0");
  if (options.overlap.samples <= 0) throw UsageError("learn-eval: overlap samples must be > 0");
  if (options.allowance_samples <= 0) throw UsageError("learn-eval: allowance samples must be > 0");
  DemoGenOptions generator = options.generator;
  generator.count = 1;
  checkDemoGenOptions(generator);
  planning::checkParameters(options.parameters);
}

LearnEvalResult evaluateLearning(const strategy::StrategyGraph& truth,
                                 const robot::RobotModel& robot, const robot::Scene& demo_scene,
                                 const robot::Scene& plan_scene,
                                 const learning::SegmenterModel& segmenter,
                                 const LearnEvalOptions& options,
                                 const LearnEvalCallback& progress) {
  checkLearnEvalOptions(options);
  // Learned constraints only in frames that the plan scene has.
  LearnEvalOptions eval = options;
  eval.learning.target_frames = learning::targetFrames(plan_scene);
  const Context context{truth, robot, segmenter, eval, progress, Clock::now()};
  const int most = *std::max_element(options.train_counts.begin(), options.train_counts.end());
  DemoGenOptions generator = options.generator;
  generator.count = most + options.held_out;
  generator.seed = options.seed;
  generator.cancel = options.cancel;
  const std::vector<Demonstration> demos = generateDemonstrations(
      robot, demo_scene, truth, generator,
      [&](const DemoProgress& p) { context.report("generating", 0, p.demo, p.count); });
  LearnEvalResult result;
  result.generated = static_cast<int>(demos.size());
  result.generation_s = secondsSince(context.began);
  if (result.generated < most)
    throw InputError(
        {truth.source.string()},
        "only " + std::to_string(result.generated) + " of " + std::to_string(generator.count) +
            " demonstrations could be generated, fewer than the largest training count",
        "train", std::to_string(most));
  result.held_out = std::min(options.held_out, result.generated - most);
  const std::vector<Demonstration> held_out(demos.end() - result.held_out, demos.end());
  const std::vector<robot::Scene> scenes = newScenes(truth, plan_scene, robot, options);
  for (const int train : options.train_counts)
    result.rows.push_back(evaluateRow(context, demos, train, held_out, scenes));
  return result;
}

LearnEvalSeedsResult evaluateLearningSeeds(
    const strategy::StrategyGraph& truth, const robot::RobotModel& robot,
    const robot::Scene& demo_scene, const robot::Scene& plan_scene,
    const learning::SegmenterModel& segmenter, const LearnEvalOptions& options,
    const std::vector<std::uint64_t>& seeds, const LearnEvalCallback& progress,
    const std::vector<LearnEvalSeedRun>& done, const LearnEvalSeedCallback& finished) {
  if (seeds.empty()) throw UsageError("learn-eval: seeds must not be empty");
  for (const LearnEvalSeedRun& run : done) {
    if (run.result.rows.size() != options.train_counts.size())
      throw UsageError("learn-eval: a finished seed has rows for other training counts");
  }
  const auto cancelled = [&] { return options.cancel != nullptr && options.cancel->load(); };
  LearnEvalSeedsResult result;
  for (const std::uint64_t seed : seeds) {
    const auto earlier = std::find_if(
        done.begin(), done.end(), [&](const LearnEvalSeedRun& run) { return run.seed == seed; });
    if (earlier != done.end()) {
      result.runs.push_back(*earlier);
      continue;
    }
    if (cancelled()) break;
    LearnEvalOptions run = options;
    run.seed = seed;
    try {
      result.runs.push_back(
          {seed, evaluateLearning(truth, robot, demo_scene, plan_scene, segmenter, run, progress)});
    } catch (const InputError&) {
      if (!cancelled()) throw;  // else: demonstrations abandoned midway
    }
    if (cancelled()) {
      if (result.runs.size() > 0 && result.runs.back().seed == seed) result.runs.pop_back();
      break;
    }
    if (finished) finished(result.runs.back());
  }
  result.interrupted = cancelled();
  for (std::size_t k = 0; k < options.train_counts.size() && !result.runs.empty(); ++k) {
    const LearnEvalSeedRun* worst = &result.runs.front();
    for (const LearnEvalSeedRun& run : result.runs)
      if (isWorse(run.result.rows[k], worst->result.rows[k])) worst = &run;
    result.worst.push_back({worst->seed, worst->result.rows[k]});
  }
  return result;
}

}  // namespace stratagem::demos
