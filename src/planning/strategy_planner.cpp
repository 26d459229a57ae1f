#include "stratagem/planning/strategy_planner.h"

#include <algorithm>
#include <cmath>

#include "stratagem/core/error.h"
#include "stratagem/planning/ompl_projected_planner.h"
#include "stratagem/planning/tdcsp_rrt.h"
#include "stratagem/strategy/decomposition.h"

namespace stratagem::planning {
namespace {

/// The segment with every window shifted so that its start is at t = 0.
strategy::StrategyGraph shiftedSegment(strategy::StrategyGraph segment, double start_seconds) {
  for (auto& node : segment.nodes) {
    if (node.window) node.window = node.window->shift(-start_seconds);
  }
  return segment;
}

/// A time budget for one attempt: twice an equal share of what remains.
Termination attemptTermination(const Termination& outer, int segments_left) {
  const double remaining = outer.budgetSeconds() - outer.elapsedSeconds();
  if (!std::isfinite(remaining)) return Termination();
  return Termination::timeBudget(std::max(0.0, std::min(remaining, 2 * remaining / segments_left)));
}

/// Appends a segment's plan (its first configuration is the previous one's last).
void appendSegment(Plan& whole, const Plan& segment, Tick offset) {
  const std::size_t skip = whole.configurations.empty() ? 0 : 1;
  whole.configurations.insert(whole.configurations.end(), segment.configurations.begin() + skip,
                              segment.configurations.end());
  for (const auto& [id, tick] : segment.node_ticks) whole.node_ticks[id] = offset + tick;
}

/// Whether a failed segment is worth another attempt (else the search ends with its status).
bool retryable(PlanStatus status) {
  return status == PlanStatus::kTimeout || status == PlanStatus::kInvalidGoal ||
         status == PlanStatus::kInvalidStart;
}

}  // namespace

const std::vector<std::string>& plannerNames() {
  static const std::vector<std::string> names{"tdcsp-birrt", "tdcsp-rrt", "birrt",
                                              "ompl-projected"};
  return names;
}

std::unique_ptr<Planner> makePlanner(const std::string& name, const PlanningProblem& problem) {
  if (name == "tdcsp-birrt") return std::make_unique<TdcspRrt>(problem, SearchVariant{true, true});
  if (name == "tdcsp-rrt") return std::make_unique<TdcspRrt>(problem, SearchVariant{false, true});
  if (name == "birrt") return std::make_unique<TdcspRrt>(problem, SearchVariant{true, false});
  if (name == "ompl-projected") return std::make_unique<OmplProjectedPlanner>(problem);
  std::string known;
  for (const auto& n : plannerNames()) known += (known.empty() ? "" : ", ") + n;
  throw UsageError("unknown planner '" + name + "' (known: " + known + ")");
}

Plan planStrategy(const robot::RobotModel& robot, const robot::Scene& scene,
                  const strategy::StrategyGraph& expanded, const Eigen::VectorXd& start,
                  const StrategyPlanOptions& options, const Termination& termination) {
  const auto segments = strategy::decomposeAtCutNodes(expanded);
  const int count = static_cast<int>(segments.size());
  const double tick = options.parameters.tick_seconds;
  std::vector<Plan> plans(segments.size());
  std::vector<int> attempts(segments.size(), 0);
  PlanStats stats;
  Plan last;
  int i = 0;
  while (i < count) {
    if (options.progress) options.progress({i, count, attempts[i], termination.elapsedSeconds()});
    Tick start_tick = 0;
    for (int j = 0; j < i; ++j) start_tick += static_cast<Tick>(plans[j].configurations.size()) - 1;
    PlannerParameters parameters = options.parameters;
    parameters.seed = options.parameters.seed + 7919 * static_cast<std::uint64_t>(attempts[i]);
    const Eigen::VectorXd& from = i == 0 ? start : plans[i - 1].configurations.back();
    const PlanningProblem problem(
        robot, scene, shiftedSegment(segments[i], static_cast<double>(start_tick) * tick), from,
        parameters);
    last = makePlanner(options.planner, problem)->solve(attemptTermination(termination, count - i));
    stats += last.stats;
    ++attempts[i];
    if (last.solved()) {
      plans[i] = std::move(last);
      ++i;
      continue;
    }
    if (count > 1) last.message = "segment " + segments[i].name + ": " + last.message;
    if (!retryable(last.status) || termination.shouldStop(stats.iterations)) break;
    if (attempts[i] >= options.attempts_per_segment) {
      if (i == 0) break;
      attempts[i] = 0;
      --i;  // re-plan the segment before: another goal for it may let this one through
    }
  }
  Plan whole;
  if (i < count) {
    whole = std::move(last);
  } else {
    whole.status = PlanStatus::kSolved;
    Tick offset = 0;
    for (const Plan& p : plans) {
      appendSegment(whole, p, offset);
      offset += static_cast<Tick>(p.configurations.size()) - 1;
    }
  }
  whole.tick_seconds = tick;
  stats.segments = count;
  stats.time_s = termination.elapsedSeconds();
  whole.stats = stats;
  return whole;
}

}  // namespace stratagem::planning
