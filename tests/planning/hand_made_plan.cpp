#include "hand_made_plan.h"

#include "stratagem/planning/path_check.h"

namespace stratagem::test {

std::vector<Eigen::VectorXd> zigZag(const Eigen::VectorXd& start, int a, int b, double step,
                                    int leg_ticks, int legs) {
  std::vector<Eigen::VectorXd> path{start};
  for (int direction : {1, -1}) {
    for (int leg = 0; leg < legs; ++leg) {
      for (int t = 0; t < leg_ticks; ++t) {
        Eigen::VectorXd q = path.back();
        q[leg % 2 == 0 ? a : b] += direction * step;
        path.push_back(q);
      }
    }
  }
  return path;
}

std::vector<std::uint8_t> pathFlags(const planning::PlanningProblem& problem,
                                    const std::vector<Eigen::VectorXd>& path) {
  planning::FlagWorkspace workspace(problem);
  std::vector<std::uint8_t> flags(path.size() * problem.arcCount());
  for (std::size_t t = 0; t < path.size(); ++t) {
    planning::evaluateArcFlags(
        problem, path[t], t > 0 ? &path[t - 1] : nullptr,
        std::span<std::uint8_t>(flags).subspan(t * problem.arcCount(), problem.arcCount()),
        workspace);
  }
  return flags;
}

planning::Plan provenPlan(const planning::PlanningProblem& problem,
                          std::vector<Eigen::VectorXd> path) {
  planning::Plan plan;
  plan.tick_seconds = problem.parameters().tick_seconds;
  const planning::PathCheck check = planning::checkPath(problem, pathFlags(problem, path));
  if (!check.consistent()) return plan;
  plan.status = planning::PlanStatus::kSolved;
  plan.configurations = std::move(path);
  for (temporal::VarId v = 0; v < check.assignment.size(); ++v) {
    plan.node_ticks[problem.originalNode(v)] = check.assignment[v];
  }
  return plan;
}

}  // namespace stratagem::test
