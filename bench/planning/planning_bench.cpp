/// @file The planner's kernels on the pour-in (data/strategies/pour_in.yaml, bimanual robot in
/// the kitchen): the full consistency check of a planned path (GoalTest), the flags of one
/// step (constraints of every arc at a configuration, step midpoint included), and whole
/// plans of the pour-in and the D2.1-like slide with a fixed seed.

#include <benchmark/benchmark.h>

#include <filesystem>
#include <string>
#include <vector>

#include "stratagem/planning/path_check.h"
#include "stratagem/planning/strategy_planner.h"
#include "stratagem/robot/robot_model.h"
#include "stratagem/robot/scene.h"
#include "stratagem/strategy/hierarchy.h"
#include "stratagem/strategy/strategy_io.h"

namespace stratagem::planning {
namespace {

/// A strategy (relative to the source tree) with its robot, scene and start.
struct Loaded {
  strategy::StrategyGraph loaded;
  strategy::StrategyGraph expanded;
  robot::RobotModel robot;
  robot::Scene scene;
  Eigen::VectorXd start;

  explicit Loaded(const std::string& file)
      : loaded(strategy::loadStrategy(std::filesystem::path(STRATAGEM_SOURCE_DIR) / file)),
        expanded(strategy::expandHierarchy(loaded)),
        robot(robot::RobotModel::load(loaded.robot)),
        scene(robot::loadScene(loaded.scene)),
        start(robot::startConfiguration(robot, scene)) {}
};

/// A loaded strategy and one plan of it (seed 1).
struct Planned : Loaded {
  Plan plan;
  explicit Planned(const std::string& file)
      : Loaded(file),
        plan(planStrategy(robot, scene, expanded, start, {}, Termination::timeBudget(60))) {}
};

const Planned& pourIn() {
  static const Planned planned("data/strategies/pour_in.yaml");
  return planned;
}

/// The flags of every tick of the pour-in plan, for the whole (unsegmented) problem.
std::vector<std::uint8_t> pathFlags(const PlanningProblem& problem, const Plan& plan) {
  FlagWorkspace workspace(problem);
  std::vector<std::uint8_t> flags(plan.configurations.size() * problem.arcCount());
  for (std::size_t t = 0; t < plan.configurations.size(); ++t) {
    evaluateArcFlags(problem, plan.configurations[t],
                     t == 0 ? nullptr : &plan.configurations[t - 1],
                     {flags.data() + t * problem.arcCount(), problem.arcCount()}, workspace);
  }
  return flags;
}

void BM_FullPathCheckPourIn(benchmark::State& state) {
  const Planned& p = pourIn();
  if (!p.plan.solved()) {
    state.SkipWithError("the pour-in did not plan");
    return;
  }
  const PlanningProblem problem(p.robot, p.scene, p.expanded, p.start, {});
  const auto flags = pathFlags(problem, p.plan);
  for (auto _ : state) {
    const PathCheck check = checkPath(problem, flags);
    if (!check.consistent()) state.SkipWithError("the planned path failed its check");
    benchmark::DoNotOptimize(check.assignment.data());
  }
  state.counters["ticks"] = static_cast<double>(p.plan.configurations.size());
  state.counters["arcs"] = static_cast<double>(problem.arcCount());
}
BENCHMARK(BM_FullPathCheckPourIn)->Unit(benchmark::kMicrosecond);

void BM_StepFlagsPourIn(benchmark::State& state) {
  const Planned& p = pourIn();
  const PlanningProblem problem(p.robot, p.scene, p.expanded, p.start, {});
  FlagWorkspace workspace(problem);
  std::vector<std::uint8_t> flags(problem.arcCount());
  const auto& path = p.plan.configurations;
  std::size_t t = 1;
  for (auto _ : state) {
    evaluateArcFlags(problem, path[t], &path[t - 1], flags, workspace);
    benchmark::DoNotOptimize(flags.data());
    t = t + 1 < path.size() ? t + 1 : 1;
  }
}
BENCHMARK(BM_StepFlagsPourIn)->Unit(benchmark::kMicrosecond);

/// Plans `file` once per iteration, seeds 1, 2, ...; reports the success rate.
void planOnce(benchmark::State& state, const std::string& file, const std::string& planner) {
  const Loaded l(file);
  StrategyPlanOptions options;
  options.planner = planner;
  std::uint64_t solved = 0;
  std::uint64_t runs = 0;
  for (auto _ : state) {
    options.parameters.seed = ++runs;
    solved +=
        planStrategy(l.robot, l.scene, l.expanded, l.start, options, Termination::timeBudget(10))
            .solved();
  }
  state.counters["success"] = static_cast<double>(solved) / static_cast<double>(runs);
}

void BM_PlanPourIn(benchmark::State& state) {
  planOnce(state, "data/strategies/pour_in.yaml", "tdcsp-birrt");
}
BENCHMARK(BM_PlanPourIn)->Unit(benchmark::kMillisecond)->Iterations(10);

void BM_PlanSlide(benchmark::State& state) {
  planOnce(state, "data/strategies/d2_1_slide.yaml", "tdcsp-birrt");
}
BENCHMARK(BM_PlanSlide)->Unit(benchmark::kMillisecond)->Iterations(10);

}  // namespace
}  // namespace stratagem::planning
