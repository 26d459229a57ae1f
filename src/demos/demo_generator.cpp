#include "stratagem/demos/demo_generator.h"

#include <fmt/format.h>

#include <algorithm>
#include <chrono>

#include "stratagem/core/error.h"
#include "stratagem/core/termination.h"
#include "stratagem/demos/region_margin.h"
#include "stratagem/planning/shortcut.h"
#include "stratagem/planning/strategy_planner.h"

namespace stratagem::demos {
namespace {

std::uint64_t splitMix64(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ull;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ull;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBull;
  return x ^ (x >> 31);
}

/// NAME_01 ... with as many digits as the count needs (at least two).
/// The solved plan for one attempt, shortened when asked; nullopt when it did not plan.
std::optional<planning::Plan> planAttempt(const robot::RobotModel& robot, const robot::Scene& scene,
                                          const strategy::StrategyGraph& expanded,
                                          const DemoGenOptions& options, std::uint64_t seed,
                                          Rng& rng) {
  const Eigen::VectorXd start = robot::startConfiguration(robot, scene);
  planning::StrategyPlanOptions plan_options;
  plan_options.planner = options.planner;
  plan_options.parameters = options.parameters;
  plan_options.parameters.seed = seed;
  Termination termination =
      Termination::timeBudget(options.budget_s).withCancelFlag(options.cancel);
  if (options.max_iterations > 0)
    termination = termination.withIterationCap(options.max_iterations);
  planning::Plan plan =
      planning::planStrategy(robot, scene, expanded, start, plan_options, termination);
  if (!plan.solved() || plan.configurations.size() < 2) return std::nullopt;
  if (options.shortcut_attempts > 0) {
    planning::ShortcutOptions shortcut;
    shortcut.attempts = static_cast<std::uint64_t>(options.shortcut_attempts);
    if (!plan.worlds.empty()) {
      return planning::shortcutInWorlds(robot, plan, plan_options.parameters, rng, shortcut);
    }
    const planning::PlanningProblem whole(robot, scene, expanded, start, plan_options.parameters);
    plan = planning::shortcut(whole, plan, rng, shortcut);
  }
  return plan;
}

/// The joint-space length of a plan's path.
double pathLength(const planning::Plan& plan) {
  return cumulativeLength(plan.configurations).back();
}

/// A plan and the planner seed that made it.
struct SeededPlan {
  planning::Plan plan;
  std::uint64_t seed = 0;
};

/// The shortest of options.plans plans in the placed scene (the first with the attempt's
/// planner seed, the others with seeds drawn from `rng`); nullopt when none planned.
std::optional<SeededPlan> shortestPlan(const robot::RobotModel& robot, const robot::Scene& scene,
                                       const strategy::StrategyGraph& narrowed,
                                       const DemoGenOptions& options, std::uint64_t planner_seed,
                                       Rng& rng) {
  std::optional<SeededPlan> best;
  for (int k = 0; k < options.plans; ++k) {
    const std::uint64_t seed = k == 0 ? planner_seed : rng.next();
    auto plan = planAttempt(robot, scene, narrowed, options, seed, rng);
    if (plan && (!best || pathLength(*plan) < pathLength(best->plan)))
      best = SeededPlan{std::move(*plan), seed};
  }
  return best;
}

}  // namespace

std::string demoName(const std::string& name, int index, int count) {
  const int digits = std::max(2, static_cast<int>(std::to_string(count).size()));
  return fmt::format("{}_{:0{}}", name, index + 1, digits);
}

void checkDemoGenOptions(const DemoGenOptions& options) {
  if (options.count < 1) throw UsageError("demo-gen: the count must be at least 1");
  if (options.name.empty()) throw UsageError("demo-gen: the name must not be empty");
  if (!(options.placement_jitter_m >= 0) || !(options.placement_yaw_deg >= 0))
    throw UsageError("demo-gen: placement jitter and yaw must be >= 0");
  if (!(options.task_area_m >= 0)) throw UsageError("demo-gen: the task area must be >= 0");
  if (!(options.grasp_yaw_deg >= 0 && options.grasp_yaw_deg <= 180))
    throw UsageError("demo-gen: the grasp yaw must lie in [0, 180] degrees");
  if (!(options.budget_s > 0)) throw UsageError("demo-gen: the budget must be positive");
  if (options.attempts < 1) throw UsageError("demo-gen: attempts must be at least 1");
  if (options.plans < 1) throw UsageError("demo-gen: plans must be at least 1");
  if (options.shortcut_attempts < 0)
    throw UsageError("demo-gen: shortcut attempts must be 0 (none) or more");
  if (!(options.region_margin >= 0 && options.region_margin < 0.5))
    throw UsageError("demo-gen: the region margin must lie in [0, 0.5)");
  const auto& names = planning::plannerNames();
  if (std::find(names.begin(), names.end(), options.planner) == names.end())
    throw UsageError("demo-gen: unknown planner " + options.planner);
  checkTimingOptions(options.timing);
  checkNoiseOptions(options.noise);
  planning::checkParameters(options.parameters);
}

std::uint64_t demoSeed(std::uint64_t seed, int index, int attempt) {
  const auto i = static_cast<std::uint64_t>(index), a = static_cast<std::uint64_t>(attempt);
  return splitMix64(splitMix64(splitMix64(seed) ^ i) ^ a);
}

std::optional<GeneratedDemonstration> generateDemonstration(const robot::RobotModel& robot,
                                                            const robot::Scene& scene,
                                                            const strategy::StrategyGraph& expanded,
                                                            const DemoGenOptions& options,
                                                            int index,
                                                            const DemoProgressCallback& progress) {
  checkDemoGenOptions(options);
  const strategy::StrategyGraph narrowed = withRegionMargin(expanded, options.region_margin);
  const SceneVariation variation{options.placement_jitter_m, options.placement_yaw_deg,
                                 options.task_area_m, options.grasp_yaw_deg};
  const auto began = std::chrono::steady_clock::now();
  for (int attempt = 0; attempt < options.attempts; ++attempt) {
    if (progress) {
      const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - began;
      progress({index, options.count, attempt, elapsed.count()});
    }
    Rng rng(demoSeed(options.seed, index, attempt));
    const std::uint64_t planner_seed = rng.next();
    robot::Scene placed = variedScene(scene, expanded, variation, rng, &robot);
    const auto best = shortestPlan(robot, placed, narrowed, options, planner_seed, rng);
    if (options.cancel && options.cancel->load()) return std::nullopt;
    if (!best) continue;
    GeneratedDemonstration made;
    made.motion = humanLikeMotion(robot, narrowed, best->plan, options.timing, rng);
    made.demo =
        recordDemonstration(robot, placed, made.motion, options.noise,
                            demoName(options.name, index, options.count), rng, best->plan.worlds);
    made.scene = std::move(placed);
    made.planner_seed = best->seed;
    made.attempts = attempt + 1;
    return made;
  }
  return std::nullopt;
}

std::vector<learning::Demonstration> generateDemonstrations(const robot::RobotModel& robot,
                                                            const robot::Scene& scene,
                                                            const strategy::StrategyGraph& expanded,
                                                            const DemoGenOptions& options,
                                                            const DemoProgressCallback& progress) {
  checkDemoGenOptions(options);
  const auto began = std::chrono::steady_clock::now();
  std::vector<learning::Demonstration> demos;
  for (int index = 0; index < options.count; ++index) {
    auto made = generateDemonstration(robot, scene, expanded, options, index, [&](DemoProgress p) {
      if (!progress) return;
      const std::chrono::duration<double> elapsed = std::chrono::steady_clock::now() - began;
      p.elapsed_s = elapsed.count();
      progress(p);
    });
    if (made) demos.push_back(std::move(made->demo));
  }
  return demos;
}

}  // namespace stratagem::demos
