#include "stratagem/planning/planner.h"

#include <algorithm>

namespace stratagem::planning {

std::string_view toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::kSolved:
      return "solved";
    case PlanStatus::kTimeout:
      return "timeout";
    case PlanStatus::kInvalidStart:
      return "invalid start";
    case PlanStatus::kInvalidGoal:
      return "invalid goal";
    case PlanStatus::kTemporallyInconsistent:
      return "temporally inconsistent";
    case PlanStatus::kUnsupported:
      return "unsupported";
  }
  return "unknown";
}

PlanStats& PlanStats::operator+=(const PlanStats& other) {
  time_s += other.time_s;
  iterations += other.iterations;
  tree_nodes += other.tree_nodes;
  forward_nodes += other.forward_nodes;
  backward_nodes += other.backward_nodes;
  projections += other.projections;
  projection_failures += other.projection_failures;
  collision_checks += other.collision_checks;
  temporal_prunes += other.temporal_prunes;
  goal_tests += other.goal_tests;
  goal_samples += other.goal_samples;
  return *this;
}

TimedPath toTimedPath(const Plan& plan) {
  TimedPath path;
  path.configurations = plan.configurations;
  path.times.reserve(plan.configurations.size());
  for (std::size_t k = 0; k < plan.configurations.size(); ++k) {
    path.times.push_back(static_cast<double>(k) * plan.tick_seconds);
  }
  for (const auto& [id, tick] : plan.node_ticks) {
    path.node_times[id] = static_cast<double>(tick) * plan.tick_seconds;
  }
  return path;
}

}  // namespace stratagem::planning
