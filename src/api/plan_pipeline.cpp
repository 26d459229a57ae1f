#include <algorithm>
#include <cmath>
#include <string>

#include "stratagem/api/pipelines.h"
#include "stratagem/core/error.h"
#include "stratagem/planning/shortcut.h"
#include "stratagem/planning/time_parameterization.h"
#include "stratagem/planning/trajectory_writer.h"

namespace stratagem::api {

void checkPlanRequest(const PlanRequest& request) {
  const auto& names = planning::plannerNames();
  if (std::find(names.begin(), names.end(), request.planner) == names.end()) {
    std::string known;
    for (const auto& n : names) known += (known.empty() ? "" : ", ") + n;
    throw UsageError("unknown planner '" + request.planner + "' (known: " + known + ")");
  }
  planning::checkParameters(request.parameters);
  if (!(request.budget_s > 0 && std::isfinite(request.budget_s))) {
    throw UsageError("the budget must be a positive number of seconds");
  }
  if (!(request.acceleration > 0 && std::isfinite(request.acceleration))) {
    throw UsageError("the acceleration limit must be a positive number");
  }
}

PlannedStrategy planStrategy(const Problem& problem, const PlanRequest& request) {
  checkPlanRequest(request);
  const Eigen::VectorXd start = robot::startConfiguration(problem.robot, problem.scene);
  planning::StrategyPlanOptions options;
  options.planner = request.planner;
  options.parameters = request.parameters;
  options.progress = request.progress;
  options.timing_acceleration = request.retime ? request.acceleration : 0;
  const Termination termination =
      Termination::timeBudget(request.budget_s).withCancelFlag(request.cancel);
  PlannedStrategy planned;
  planned.plan = planning::planStrategy(problem.robot, problem.scene, problem.expanded, start,
                                        options, termination);
  if (!planned.solved()) return planned;
  const planning::PlanningProblem whole(problem.robot, problem.scene, problem.expanded, start,
                                        request.parameters);
  planning::Plan final_plan = planned.plan;
  if (request.shortcut) {
    Rng rng(request.parameters.seed);
    const Termination shortening =
        Termination::timeBudget(request.budget_s).withCancelFlag(request.cancel);
    final_plan = planned.plan.worlds.empty()
                     ? planning::shortcut(whole, planned.plan, rng, {}, shortening)
                     : planning::shortcutInWorlds(problem.robot, planned.plan, request.parameters,
                                                  rng, {}, shortening);
  }
  planning::TimeOptions time_options;
  time_options.acceleration_limits = {request.acceleration};
  auto timed = request.retime ? planning::parameterizeTime(whole, final_plan, time_options)
                              : planning::TimeParameterization{planning::toTimedPath(final_plan),
                                                               false, "--no-retime"};
  if (request.retime && request.shortcut && !timed.within_acceleration_limits) {
    // Shortening can crowd more motion into an arc than its duration lets be timed.
    auto unshortened = planning::parameterizeTime(whole, planned.plan, time_options);
    if (unshortened.within_acceleration_limits) timed = std::move(unshortened);
  }
  if (!planned.plan.worlds.empty()) {
    planning::addObjectPoses(problem.robot, planned.plan.worlds, timed.path);
  }
  planned.path = std::move(timed.path);
  planned.within_acceleration_limits = timed.within_acceleration_limits;
  planned.timing_message = std::move(timed.message);
  return planned;
}

void writePlannedStrategy(const std::filesystem::path& file, const PlannedStrategy& planned,
                          const Problem& problem, const PlanRequest& request) {
  if (!planned.solved()) throw UsageError("writePlannedStrategy: the plan is not solved");
  planning::writeTrajectory(file, planned.path, problem.loaded.name, problem.robot,
                            {request.planner, request.parameters.seed, planned.plan.stats});
}

validation::ValidationReport checkTrajectory(const Problem& problem,
                                             const validation::Trajectory& trajectory,
                                             const validation::ValidationOptions& options) {
  return validation::validate(problem.expanded, problem.robot, problem.scene, trajectory, options);
}

validation::Trajectory trajectoryOf(const PlannedStrategy& planned, const Problem& problem) {
  if (!planned.solved()) throw UsageError("trajectoryOf: the plan is not solved");
  validation::Trajectory trajectory;
  trajectory.strategy = problem.loaded.name;
  trajectory.robot = problem.robot.name();
  trajectory.joint_names = problem.robot.jointNames();
  trajectory.node_times = planned.path.node_times;
  for (std::size_t k = 0; k < planned.path.times.size(); ++k) {
    validation::TrajectoryPoint& point = trajectory.points.emplace_back();
    point.t = planned.path.times[k];
    point.q = planned.path.configurations[k];
    if (k < planned.path.objects.size()) point.objects = planned.path.objects[k];
  }
  return trajectory;
}

}  // namespace stratagem::api
