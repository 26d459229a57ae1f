// `stratagem plan`: plans a strategy on a robot in a scene and writes the trajectory.
#include <fmt/format.h>
#include <fmt/ranges.h>
#include <unistd.h>

#include <algorithm>
#include <iostream>

#include "cli_output.h"
#include "commands.h"
#include "option_checks.h"
#include "stratagem/api/pipelines.h"
#include "stratagem/core/error.h"
#include "stratagem/planning/strategy_planner.h"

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
    throw InputError({}, fmt::format("unknown planner (known: {})", fmt::join(names, ", ")),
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

/// The library's request for the command's options.
api::PlanRequest planRequest(const PlanOptions& options) {
  api::PlanRequest request;
  request.planner = options.planner;
  request.parameters = options.parameters;
  request.budget_s = options.budget_s;
  request.shortcut = options.shortcut;
  request.retime = options.retime;
  request.acceleration = options.acceleration;
  return request;
}

}  // namespace

int runPlan(const PlanOptions& options) {
  checkOptions(options);
  const api::Problem problem =
      api::loadProblem(options.strategy, options.robot, options.scene, options.package_paths);
  const api::PlanRequest request = planRequest(options);
  ProgressLine progress;
  api::PlanRequest shown = request;
  shown.progress = [&progress](const planning::PlanProgress& p) { progress.show(p); };
  const api::PlannedStrategy planned = api::planStrategy(problem, shown);
  progress.clear();
  if (!planned.solved()) {
    std::cout << fmt::format("no plan: {}: {}\n", planning::toString(planned.plan.status),
                             planned.plan.message);
    std::cout << "(" << summary(planned.plan.stats) << ")\n";
    return kExitNegative;
  }
  const std::filesystem::path output =
      options.output.empty() ? std::filesystem::path(problem.loaded.name + ".trajectory.json")
                             : options.output;
  api::writePlannedStrategy(output, planned, problem, request);
  std::cout << fmt::format("solved by {} ({})\n", options.planner, summary(planned.plan.stats));
  std::cout << fmt::format("trajectory: {} points, {:.3f} s{} -> {}\n", planned.path.times.size(),
                           planned.path.times.back(),
                           planned.within_acceleration_limits
                               ? ""
                               : fmt::format(" (tick timing kept: {})", planned.timing_message),
                           output.string());
  return kExitOk;
}

}  // namespace stratagem::cli
