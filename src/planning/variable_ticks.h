#pragma once
/// @file (private to the planning module) The ticks of a plan's nodes per variable of the
/// split graph, shared by the post-processing steps.

#include <string>
#include <vector>

#include "stratagem/core/error.h"
#include "stratagem/planning/planner.h"
#include "stratagem/planning/planning_problem.h"

namespace stratagem::planning {

/// The tick of every variable of problem.mapping(): its original node's tick in
/// plan.node_ticks (a split node X and its X#out share X's tick). UsageError, prefixed with
/// `caller`, when a node has no tick.
inline std::vector<Tick> variableTicks(const PlanningProblem& problem, const Plan& plan,
                                       const std::string& caller) {
  std::vector<Tick> ticks;
  for (temporal::VarId v = 0; v < problem.mapping().network.variableCount(); ++v) {
    const auto it = plan.node_ticks.find(problem.originalNode(v));
    if (it == plan.node_ticks.end()) {
      throw UsageError(caller + ": the plan has no tick for node '" + problem.originalNode(v) +
                       "'");
    }
    ticks.push_back(it->second);
  }
  return ticks;
}

}  // namespace stratagem::planning
