// `stratagem plan`: plans a strategy on a robot in a scene and writes the trajectory.
#include <fmt/format.h>
#include <unistd.h>

#include <algorithm>
#include <iostream>

#include "cli_output.h"
#include "commands.h"
#include "option_checks.h"
#include "stratagem/core/error.h"
#include "stratagem/planning/shortcut.h"
#include "stratagem/planning/strategy_planner.h"
#include "stratagem/planning/time_parameterization.h"
#include "stratagem/planning/trajectory_writer.h"
#include "stratagem/robot/robot_model.h"
#include "stratagem/robot/scene.h"
#include "stratagem/strategy/hierarchy.h"
#include "stratagem/strategy/strategy_io.h"

namespace stratagem::cli {
namespace {

/// The one-line progress display on a terminal (stderr), nothing otherwise.
class ProgressLine {
 public:
  ProgressLine() : shown_(isatty(STDERR_FILENO) != 0) {}
  void show(const planning::PlanProgress& p) {
    if (!shown_) return;
    std::cerr << fmt::format("\rplanning segment {}/{} (attempt {}) {:.1f} s   ", p.segment + 1,
                             p.segments, p.attempt + 1, p.elapsed_s)
              << std::flush;
  }
  void clear() {
    if (shown_) std::cerr << "\r" << std::string(60, ' ') << "\r" << std::flush;
  }

 private:
  bool shown_;
};

std::string summary(const planning::PlanStats& s) {
  return fmt::format(
      "{:.3f} s, {} iterations, {} tree nodes, {} segment(s), {} projections, {} "
      "collision checks",
      s.time_s, s.iterations, s.tree_nodes, s.segments, s.projections, s.collision_checks);
}

/// Bad option values are bad input (exit 2), not misuse.
void checkOptions(const PlanOptions& options) {
  const auto& names = planning::plannerNames();
  if (std::find(names.begin(), names.end(), options.planner) == names.end()) {
    throw InputError({}, "unknown planner (known: tdcsp-birrt, tdcsp-rrt, birrt, ompl-projected)",
                     "--planner", options.planner);
  }
  checkAsInput([&] { planning::checkParameters(options.parameters); }, "planner parameters");
  if (!(options.budget_s > 0 && options.budget_s <= kMaxBudgetSeconds)) {
    throw InputError({},
                     "expected a number of seconds greater than 0 and at most 1000000 (about 11 "
                     "days)",
                     "--budget", fmt::format("{}", options.budget_s));
  }
}

}  // namespace

int runPlan(const PlanOptions& options) {
  checkOptions(options);
  const StrategyFiles files =
      loadStrategyFiles(options.strategy, options.robot, options.scene, options.package_paths);
  const auto& [loaded, expanded, robot, scene] = files;
  const Eigen::VectorXd start = robot::startConfiguration(robot, scene);

  planning::StrategyPlanOptions plan_options;
  plan_options.planner = options.planner;
  plan_options.parameters = options.parameters;
  ProgressLine progress;
  plan_options.progress = [&progress](const planning::PlanProgress& p) { progress.show(p); };
  const planning::Plan plan = planning::planStrategy(robot, scene, expanded, start, plan_options,
                                                     Termination::timeBudget(options.budget_s));
  progress.clear();
  if (!plan.solved()) {
    std::cout << fmt::format("no plan: {}: {}\n", planning::toString(plan.status), plan.message);
    std::cout << "(" << summary(plan.stats) << ")\n";
    return kExitNegative;
  }
  const planning::PlanningProblem whole(robot, scene, expanded, start, options.parameters);
  planning::Plan final_plan = plan;
  if (options.shortcut) {
    Rng rng(options.parameters.seed);
    const Termination termination = Termination::timeBudget(options.budget_s);
    final_plan = plan.worlds.empty() ? planning::shortcut(whole, plan, rng, {}, termination)
                                     : planning::shortcutInWorlds(robot, plan, options.parameters,
                                                                  rng, {}, termination);
  }
  planning::TimeOptions time_options;
  time_options.acceleration_limits = {options.acceleration};
  auto timed = options.retime ? planning::parameterizeTime(whole, final_plan, time_options)
                              : planning::TimeParameterization{planning::toTimedPath(final_plan),
                                                               false, "--no-retime"};
  if (!plan.worlds.empty()) planning::addObjectPoses(robot, plan.worlds, timed.path);
  const std::filesystem::path output = options.output.empty()
                                           ? std::filesystem::path(loaded.name + ".trajectory.json")
                                           : options.output;
  planning::writeTrajectory(output, timed.path, loaded.name, robot,
                            {options.planner, options.parameters.seed, plan.stats});
  std::cout << fmt::format("solved by {} ({})\n", options.planner, summary(plan.stats));
  std::cout << fmt::format(
      "trajectory: {} points, {:.3f} s{} -> {}\n", timed.path.times.size(), timed.path.times.back(),
      timed.within_acceleration_limits ? "" : fmt::format(" (tick timing kept: {})", timed.message),
      output.string());
  return kExitOk;
}

}  // namespace stratagem::cli
