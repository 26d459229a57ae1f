#pragma once
/// @file The planner contract, in the manner of OMPL's: a planner is made for one
/// PlanningProblem and solve(termination) returns a Plan — a status, and when solved the path at
/// ticks, the proven time of every strategy node and statistics. Expected outcomes (no plan in
/// the budget, an invalid start, a temporally inconsistent strategy) are statuses, never
/// exceptions (DESIGN.md).

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <string>
#include <string_view>
#include <vector>

#include "stratagem/core/interval_union.h"
#include "stratagem/core/termination.h"
#include "stratagem/robot/collision.h"
#include "stratagem/robot/scene.h"
#include "stratagem/strategy/strategy_graph.h"

namespace stratagem::planning {

/// How a solve ended.
enum class PlanStatus {
  kSolved,                  ///< a path whose consistency was proven
  kTimeout,                 ///< the termination condition came first (budget, cap, cancel)
  kInvalidStart,            ///< the start collides, or violates a constraint that covers t = 0
  kInvalidGoal,             ///< no configuration satisfying the target's constraints was found
  kTemporallyInconsistent,  ///< the strategy's windows and durations admit no assignment
  kUnsupported,             ///< the planner cannot express this problem (e.g. several arcs)
};

/// The name of a status ("solved", "timeout", "invalid start", ...).
std::string_view toString(PlanStatus status);

/// What a solve did.
struct PlanStats {
  double time_s = 0;                      ///< wall time of the solve, seconds
  std::uint64_t iterations = 0;           ///< samples drawn (RRT iterations)
  std::size_t tree_nodes = 0;             ///< nodes of all trees at the end
  std::size_t forward_nodes = 0;          ///< nodes of the forward tree(s)
  std::size_t backward_nodes = 0;         ///< nodes of the backward tree(s), goal roots included
  std::uint64_t projections = 0;          ///< projections onto constraint sets
  std::uint64_t projection_failures = 0;  ///< of them, those that did not converge
  std::uint64_t collision_checks = 0;     ///< configurations checked for collision
  std::uint64_t temporal_prunes = 0;      ///< new nodes discarded because a restriction emptied
  std::uint64_t goal_tests = 0;           ///< full consistency checks of a candidate path
  std::uint64_t goal_samples = 0;         ///< goal configurations sampled (bidirectional)
  int segments = 1;                       ///< segments planned in sequence (cut nodes)
  /// Adds the counters of `other` (time and tree sizes included).
  PlanStats& operator+=(const PlanStats& other);
};

/// The world one segment of a plan moves in, for a strategy that grasps, releases or allows
/// contacts (StrategyGraph::changesWorld).
struct PlanWorld {
  /// The segment planned in it (windows absolute, as written); the world holds from its start
  /// node's time to its target node's.
  strategy::StrategyGraph segment;
  /// The scene as the grasps and releases up to the segment's start left it: a grasped object
  /// held at its pose in the TCP frame then, a released one standing where it was let go.
  robot::Scene scene;
  std::vector<robot::AllowedContact> contacts;  ///< what the segment's arcs let touch
};

/// The result of a solve.
struct Plan {
  PlanStatus status = PlanStatus::kTimeout;  ///< how it ended
  std::string message;                       ///< why, for a status other than kSolved
  double tick_seconds = 0.01;                ///< the length of one tick
  /// When solved: the configuration at every tick 0, 1, ..., T (T = configurations.size() - 1).
  std::vector<Eigen::VectorXd> configurations;
  /// When solved: the proven tick of every node of the (expanded, unsplit) strategy, by id.
  std::map<std::string, Tick> node_ticks;
  PlanStats stats;  ///< what the solve did
  /// When solved and the strategy changes its world: one per segment, in path order; empty
  /// otherwise (the whole path moves in the scene it was planned in).
  std::vector<PlanWorld> worlds;
  /// Whether a path was found.
  bool solved() const { return status == PlanStatus::kSolved; }
};

/// A plan in seconds: waypoints of a piecewise-linear joint-space path and the node times
/// proven for it (what a trajectory file holds).
struct TimedPath {
  std::vector<double> times;                    ///< seconds, strictly increasing, first 0
  std::vector<Eigen::VectorXd> configurations;  ///< one per time
  std::map<std::string, double> node_times;     ///< node id -> seconds
  /// Per time, the world poses of the objects the strategy grasps or releases (addObjectPoses);
  /// empty when it has none.
  std::vector<std::map<std::string, Eigen::Isometry3d>> objects;
};

/// The plan's path at its ticks (time k * tick_seconds), node ticks in seconds. Pre-condition:
/// solved.
TimedPath toTimedPath(const Plan& plan);

/// A planner for one problem (see PlanningProblem). Not thread-safe; make one per thread.
class Planner {
 public:
  virtual ~Planner() = default;
  /// The planner's name as the CLI spells it ("tdcsp-birrt", ...).
  virtual std::string_view name() const = 0;
  /// Plans until solved or `termination` says stop. Calling it again starts afresh (same
  /// seed, same plan).
  virtual Plan solve(const Termination& termination) = 0;

 protected:
  Planner() = default;
  Planner(const Planner&) = default;
  Planner& operator=(const Planner&) = default;
};

}  // namespace stratagem::planning
