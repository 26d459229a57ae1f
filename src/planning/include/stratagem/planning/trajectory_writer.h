#pragma once
/// @file Writing a planned path as a trajectory file (FORMATS.md "Trajectory",
/// `stratagem.trajectory/1`). The reader is validation's own (a separate code path).

#include <filesystem>
#include <string>

#include "stratagem/planning/planner.h"
#include "stratagem/robot/robot_model.h"

namespace stratagem::planning {

/// What the trajectory file says of the planner that made it.
struct PlannerRecord {
  std::string name;        ///< the planner's name
  std::uint64_t seed = 0;  ///< its seed
  PlanStats stats;         ///< what it did
};

/// The trajectory as JSON text: joint names of `robot`, q in radians, node times in seconds.
std::string trajectoryJson(const TimedPath& path, const std::string& strategy,
                           const robot::RobotModel& robot, const PlannerRecord& planner);

/// Writes trajectoryJson to `file`; InputError when it cannot be written.
void writeTrajectory(const std::filesystem::path& file, const TimedPath& path,
                     const std::string& strategy, const robot::RobotModel& robot,
                     const PlannerRecord& planner);

}  // namespace stratagem::planning
