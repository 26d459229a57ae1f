#pragma once
/// @file A joint-space trajectory with the node times proven for it (FORMATS.md "Trajectory")
/// and its strict JSON loading.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstdint>
#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "stratagem/robot/robot_model.h"

namespace stratagem::validation {

/// One waypoint of a trajectory.
struct TrajectoryPoint {
  double t = 0;       ///< seconds from the start
  Eigen::VectorXd q;  ///< configuration, radians (metres for prismatic joints)
  /// World poses of the objects the strategy grasps or releases, as the planner recorded them
  /// (optional key `objects`: {"Block": {"xyz": [3], "quat_wxyz": [4]}}); empty when none.
  std::map<std::string, Eigen::Isometry3d> objects;
};

/// A piecewise-linear joint-space path in time, with the time of every strategy node.
struct Trajectory {
  std::string strategy;                      ///< name of the strategy it was planned for
  std::string robot;                         ///< name of the robot
  std::vector<std::string> joint_names;      ///< order of the entries of q
  std::vector<TrajectoryPoint> points;       ///< strictly increasing t, at least one
  std::map<std::string, double> node_times;  ///< node id -> t_i, seconds

  /// The linearly interpolated configuration at t, clamped to the first and last points.
  /// Pre-condition: at least one point.
  Eigen::VectorXd at(double t) const;
};

/// The largest trajectory file read, bytes (256 MiB: hours of a planned path).
inline constexpr std::uintmax_t kMaxTrajectoryBytes = 256u << 20;

/// Parses a trajectory from JSON text for `robot`. Throws InputError at `file` with the JSON path
/// as key ("points[3].t") for malformed JSON (a number too large for a double included), a wrong
/// or missing format, joint names that differ from robot.jointNames(), times that do not strictly
/// increase, q of the wrong length, times, q values and node times that are not finite numbers,
/// and object poses without 3 finite xyz within the workspace bound (kWorkspaceBoundMetres,
/// 1000 m) or 4 finite quat_wxyz of positive norm.
Trajectory parseTrajectory(const std::string& text, const std::string& file,
                           const robot::RobotModel& robot);

/// Reads and parses a trajectory file (parseTrajectory); InputError when it cannot be read or is
/// larger than kMaxTrajectoryBytes.
Trajectory loadTrajectory(const std::filesystem::path& file, const robot::RobotModel& robot);

}  // namespace stratagem::validation
