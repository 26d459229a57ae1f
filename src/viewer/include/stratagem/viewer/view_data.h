#pragma once
/// @file The data a viewer page embeds (viewer/web/DATA.md, `stratagem.view/1`): the robot with
/// its URDF and meshes, the scene objects, the motion at display samples, the drawable regions
/// with their frames and whether they hold, the margins, the strategy graph and, for an
/// execution, its events and sensed forces.

#include <nlohmann/json.hpp>
#include <string>

#include "stratagem/robot/robot_model.h"
#include "stratagem/robot/scene.h"
#include "stratagem/strategy/strategy_graph.h"
#include "stratagem/validation/trajectory.h"
#include "stratagem/validation/validator.h"
#include "stratagem/viewer/execution_record.h"

namespace stratagem::viewer {

/// How a motion is sampled for display.
struct ViewOptions {
  /// Display samples per second, besides the node times and the motion's own points (when they
  /// are fewer than these); > 0 and at most 1000.
  double rate_hz = 30;
  /// A margin this far below 0 still holds (the validator's constraint tolerance).
  double hold_tolerance = 1e-4;
};

/// Throws UsageError naming what is out of range in `options`.
void checkViewOptions(const ViewOptions& options);

/// What a page shows, besides the motion.
struct ViewContext {
  const robot::RobotModel& robot;        ///< the robot (its URDF and meshes are embedded)
  const robot::Scene& scene;             ///< the scene the motion runs in
  const strategy::StrategyGraph& graph;  ///< the expanded strategy
  std::string title;                     ///< the page title
  std::string graph_svg;                 ///< the graph as `dot -Tsvg` draws it
};

/// The `stratagem.view/1` document of a planned motion, `margins` being the validator's report
/// on it with ValidationOptions::record_margins. UsageError for options out of range.
nlohmann::json planView(const ViewContext& context, const validation::Trajectory& trajectory,
                        const validation::ValidationReport& margins, const ViewOptions& options);

/// The `stratagem.view/1` document of an execution (kind "execution": events, forces in the
/// frame of each sensor's force conditions, outcome), `margins` being the validator's report on
/// executedTrajectory(record).
nlohmann::json executionView(const ViewContext& context, const ExecutionRecord& record,
                             const validation::ValidationReport& margins,
                             const ViewOptions& options);

}  // namespace stratagem::viewer
