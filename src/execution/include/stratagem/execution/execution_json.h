#pragma once
/// @file An execution as `stratagem.execution/1` (FORMATS.md "Execution") and its executed motion
/// as `stratagem.trajectory/1`, with the node times as executed, for `check`.

#include <cstdint>
#include <optional>
#include <string>

#include "stratagem/execution/executor.h"

namespace stratagem::execution {

/// What the JSON says about the world the execution ran in.
struct WorldRecord {
  std::optional<std::uint64_t> seed;  ///< the perturbation's seed, when one was drawn
  robot::Scene plan_scene;            ///< the scene the plan was made in
  robot::Scene world;                 ///< the world it ran in
};

/// The `stratagem.execution/1` text.
std::string executionJson(const Execution& execution, const std::string& strategy,
                          const robot::RobotModel& robot, const ExecutionOptions& options,
                          const WorldRecord& world);

/// The executed motion (the samples, the node times as executed, the moving objects' poses) as
/// `stratagem.trajectory/1` text: what `check` reads.
std::string executedTrajectoryJson(const Execution& execution, const std::string& strategy,
                                   const robot::RobotModel& robot);

}  // namespace stratagem::execution
