#pragma once
/// @file An execution file (`stratagem.execution/1`, FORMATS.md "Execution") read back: what the
/// viewer draws, and the executed motion as a trajectory for the validator's margins.

#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <map>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "stratagem/robot/robot_model.h"
#include "stratagem/validation/trajectory.h"

namespace stratagem::viewer {

/// A force-torque reading of a sample, in the sensor frame.
struct RecordedWrench {
  Eigen::Vector3d force = Eigen::Vector3d::Zero();   ///< newtons
  Eigen::Vector3d torque = Eigen::Vector3d::Zero();  ///< newton metres
};

/// One recorded sample.
struct RecordedSample {
  validation::TrajectoryPoint point;              ///< t, the simulated q, objects' poses
  std::map<std::string, RecordedWrench> sensors;  ///< by sensor name
};

/// An execution as its file says it.
struct ExecutionRecord {
  std::string strategy;                  ///< the strategy's name
  std::vector<std::string> joint_names;  ///< order of q
  std::vector<RecordedSample> samples;   ///< strictly increasing t, at least one
  /// The events in time order, each an object with a finite `t` and a string `kind`.
  std::vector<nlohmann::json> events;
  std::map<std::string, double> node_times;  ///< the nodes reached, when
  /// Offsets of the objects the world had elsewhere than the plan's scene (world - plan).
  std::map<std::string, Eigen::Vector3d> perturbation;
  bool success = false;  ///< outcome.success
  std::string reached;   ///< outcome.reached
  std::string message;   ///< outcome.message
};

/// The largest execution file read, bytes (512 MiB: an hour at 100 samples per second).
inline constexpr std::uintmax_t kMaxExecutionBytes = 512u << 20;

/// Parses `stratagem.execution/1` text for `robot`. InputError at `file`, with the JSON path as
/// key, for malformed JSON, another format, joint names other than the robot's, samples whose
/// times do not strictly increase, a q of the wrong length, a number that is not finite, a pose
/// beyond the workspace bound, a sensor reading without 3 force and 3 torque components, an
/// event without a finite `t` and a string `kind` or out of time order, and a missing outcome.
ExecutionRecord parseExecution(const std::string& text, const std::string& file,
                               const robot::RobotModel& robot);

/// Reads and parses an execution file (parseExecution); InputError when it cannot be read or is
/// larger than kMaxExecutionBytes.
ExecutionRecord loadExecution(const std::filesystem::path& file, const robot::RobotModel& robot);

/// The executed motion as the validator reads it: the samples and the node times as executed.
validation::Trajectory executedTrajectory(const ExecutionRecord& record, const std::string& robot);

}  // namespace stratagem::viewer
