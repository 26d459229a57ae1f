#pragma once
/// @file Planning a whole strategy: split at its constrained cut nodes (section VIII: the
/// experiments are planned "linearised"), each segment planned from where the previous one
/// ended, an earlier segment re-planned (so its goal is re-sampled) when a later one fails;
/// and the planners by name.

#include <Eigen/Core>
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "stratagem/core/termination.h"
#include "stratagem/planning/planner.h"
#include "stratagem/planning/planning_problem.h"
#include "stratagem/planning/shortcut.h"
#include "stratagem/robot/robot_model.h"
#include "stratagem/robot/scene.h"
#include "stratagem/strategy/strategy_graph.h"

namespace stratagem::planning {

/// The scene after the releases and grasps at `node`, the robot at q: a released object stands
/// where its holder leaves it, a grasped one is held at its pose in the TCP frame at q.
robot::Scene afterGrasps(const robot::RobotModel& robot, robot::Scene scene,
                         const strategy::Node& node, const Eigen::VectorXd& q);

/// The planner names makePlanner knows, the default first.
const std::vector<std::string>& plannerNames();

/// The planner `name` for `problem` (which must outlive it). Throws UsageError for an unknown
/// name, listing the known ones.
std::unique_ptr<Planner> makePlanner(const std::string& name, const PlanningProblem& problem);

/// Where planStrategy is, for a progress display.
struct PlanProgress {
  int segment = 0;       ///< 0-based segment being planned
  int segments = 1;      ///< how many
  int attempt = 0;       ///< 0-based attempt at this segment
  double elapsed_s = 0;  ///< since planStrategy began
};

/// How planStrategy plans.
struct StrategyPlanOptions {
  std::string planner = "tdcsp-birrt";  ///< a name of plannerNames()
  PlannerParameters parameters;         ///< for every segment (the seed varies per attempt)
  /// Attempts at one segment before the one before it is re-planned.
  int attempts_per_segment = 3;
  /// Called before every segment attempt (may be empty).
  std::function<void(const PlanProgress&)> progress;
  /// When > 0: a joint acceleration limit, rad/s^2. A segment's solution that parameterizeTime
  /// cannot time within it (and the URDF velocity limits) is turned down, and the segment
  /// planned again with another seed and the same iteration cap, at most `timing_rejections`
  /// times per segment; after that one is kept as it is.
  double timing_acceleration = 0;
  int timing_rejections = 50;  ///< see timing_acceleration, >= 0
};

/// Plans `expanded` (no sub-strategies) for the robot in the scene from `start`, segment by
/// segment (decomposeAtCutNodes; each segment's windows shifted to its own start; each
/// segment's target, a cut node, also carries the constraints of the arcs that leave it in the
/// next segment, since they hold at its time). The plan's node_ticks cover every node of
/// `expanded`; its stats add up all attempts (segments = number of segments). Every attempt
/// gets twice an equal share of the remaining time budget; an attempt at a later segment is
/// also capped at 500 iterations, doubled with every attempt from the same start and with every
/// return to the segment after the one before it was re-planned (so dead ends are left soon).
/// Statuses as the planners'; a segment's kTemporallyInconsistent or kUnsupported ends the
/// search at once, and the message names the segment. Throws InputError / UsageError as
/// PlanningProblem does.
///
/// A strategy that grasps, releases or allows contacts (StrategyGraph::changesWorld) is also
/// cut at every node where that changes, and each segment is planned in its own world: the
/// scene as the grasps and releases before it left it (a grasped object keeps the pose in the
/// TCP frame it has at the grasp, a released one stands where it was let go) and the contacts
/// its arcs allow; the solved plan lists these worlds. InputError (at the attach, detach or
/// allowed_contacts) for names that resolve to no object, manipulator, group or link, for a
/// grasp of a held object or a release of one not held, for a grasp or release at a node some
/// path from start to target bypasses, and for an arc that allows contacts beside another arc.
Plan planStrategy(const robot::RobotModel& robot, const robot::Scene& scene,
                  const strategy::StrategyGraph& expanded, const Eigen::VectorXd& start,
                  const StrategyPlanOptions& options, const Termination& termination);

/// Fills path.objects: at every time of `path` (a timed form of a plan with these worlds), the
/// world pose of every object a world's segment grasps or releases, held ones with their TCP,
/// standing ones where they stand. A world holds from its segment's start node time on.
void addObjectPoses(const robot::RobotModel& robot, const std::vector<PlanWorld>& worlds,
                    TimedPath& path);

/// `solved` (a plan of planStrategy with worlds) shortened by shortcut() segment by segment,
/// each in its own world between its start and target ticks (a shortcut cannot cross a grasp,
/// a release or the end of an allowed contact), with `parameters` (those it was planned with).
/// Returned unchanged when a node after the first segment has a window with a positive lower
/// bound (shortening moves later nodes earlier, and could make them miss it).
/// Pre-condition: solved.solved() and !solved.worlds.empty() (UsageError otherwise).
Plan shortcutInWorlds(const robot::RobotModel& robot, const Plan& solved,
                      const PlannerParameters& parameters, Rng& rng,
                      const ShortcutOptions& options = {}, const Termination& termination = {});

}  // namespace stratagem::planning
