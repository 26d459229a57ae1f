#pragma once
/// @file Poses and rotations in the URDF convention (fixed-axis roll about X, then pitch about
/// Y, then yaw about Z: R = Rz(yaw) * Ry(pitch) * Rx(roll)), angle helpers.

#include <Eigen/Geometry>

namespace stratagem {

/// pi, as a double.
inline constexpr double kPi = 3.14159265358979323846;

/// Degrees to radians.
constexpr double degToRad(double degrees) { return degrees * kPi / 180.0; }
/// Radians to degrees.
constexpr double radToDeg(double radians) { return radians * 180.0 / kPi; }

/// The angle wrapped into (-pi, pi], in radians.
double wrapAngle(double radians);

/// The angle between two non-zero vectors, in radians, in [0, pi] (robust near 0 and pi).
double angleBetween(const Eigen::Vector3d& a, const Eigen::Vector3d& b);

/// The rotation of URDF roll-pitch-yaw angles (radians).
Eigen::Matrix3d rotationFromRpy(const Eigen::Vector3d& rpy);

/// URDF roll-pitch-yaw angles (radians) of a rotation; roll and yaw in (-pi, pi], pitch in
/// [-pi/2, pi/2]. At gimbal lock (pitch = +-pi/2) roll is returned as 0.
Eigen::Vector3d rpyFromRotation(const Eigen::Matrix3d& rotation);

/// The quaternion of URDF roll-pitch-yaw angles (radians).
Eigen::Quaterniond quaternionFromRpy(const Eigen::Vector3d& rpy);

/// The workspace bound, metres: the largest magnitude a file may give a coordinate, a size or a
/// length (poses, shapes, URDF origins and geometry, recorded and planned positions). No
/// manipulation workspace is a kilometre across; far beyond it (1e200 m) the bounding volumes of
/// collision checking overflow and FCL's broad phase crashes, and region fitting never ends.
inline constexpr double kWorkspaceBoundMetres = 1e3;

/// The largest magnitude of an angle of a file's `rpy_deg`, degrees (one full turn).
inline constexpr double kMaxRpyDegrees = 360;

/// A pose as the files write it: position in metres, URDF rpy in degrees (FORMATS.md).
struct Pose {
  Eigen::Vector3d xyz = Eigen::Vector3d::Zero();      ///< translation, metres
  Eigen::Vector3d rpy_deg = Eigen::Vector3d::Zero();  ///< roll, pitch, yaw, degrees

  /// The rigid transform of this pose.
  Eigen::Isometry3d toIsometry() const;
  /// The file form of a rigid transform (rpy as rpyFromRotation gives it).
  static Pose fromIsometry(const Eigen::Isometry3d& transform);
  /// Whether this is the identity pose.
  bool isIdentity() const { return xyz.isZero() && rpy_deg.isZero(); }
  /// Whether both poses are written the same (exact comparison).
  bool operator==(const Pose&) const = default;
};

}  // namespace stratagem
