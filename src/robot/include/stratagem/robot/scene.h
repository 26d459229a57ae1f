#pragma once
/// @file Scenes (FORMATS.md "Scene"): rigid objects that are either fixed obstacles or held by a
/// manipulator, their symbolic feature frames, and an optional start configuration override.
/// Loading is strict (every problem is an InputError with file, line, column, key and value);
/// what depends on the robot is checked by validateScene.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stratagem/core/error.h"
#include "stratagem/robot/robot_model.h"

namespace YAML {
class Emitter;
}  // namespace YAML

namespace stratagem::yaml_io {
struct Field;
}  // namespace stratagem::yaml_io

namespace stratagem::robot {

/// A rigid object of a scene.
struct SceneObject {
  std::string name;  ///< unique in the scene; no '.' (it separates features: "Cup.opening")
  /// Collision shape: kBox, kSphere or kCylinder (sizes as CollisionShape says, all positive),
  /// origin the identity (the shape is centred on the object frame; a cylinder along its z).
  CollisionShape shape;
  /// World pose of a fixed object (`pose`, default identity). Unused while the object is held.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  /// Symbolic frames in the object frame, by name (no '.').
  std::map<std::string, Eigen::Isometry3d> features;
  /// The manipulator holding the object; nullopt for a fixed obstacle.
  std::optional<std::string> held_by;
  /// Pose of the object in the holder's TCP frame (`grasp`, default identity).
  Eigen::Isometry3d grasp = Eigen::Isometry3d::Identity();
  SourceLocation where;          ///< where the object's entry stands (its name)
  SourceLocation held_by_where;  ///< where `held_by` stands (if given)
};

/// A scene: objects in file order and start overrides by group name.
struct Scene {
  std::string file;                  ///< display name of the file it came from, or empty
  std::vector<SceneObject> objects;  ///< in file order
  /// `start_deg` overrides, in file order (group names unique).
  std::vector<GroupValues> start_deg;

  /// The object named `name`, or nullptr.
  const SceneObject* findObject(std::string_view name) const;
};

/// Loads a scene file. Throws InputError (file:line:col, key, value) for YAML syntax errors, an
/// empty file, unknown or duplicate keys, wrong types, a missing or unknown shape, a box without
/// exactly 3 extents, sizes or radii that are not positive and finite, duplicate object or
/// feature names, names containing '.', an object named "world", `grasp` without `held_by`, and
/// start values that are not finite numbers. The robot-dependent checks are validateScene's.
Scene loadScene(const std::filesystem::path& file);

/// Reads a scene written inline in another file (a demonstration's `scene:`): `field` must be a
/// mapping in the scene format. Checks and errors as loadScene's; `file` of the result is the
/// display name of the file the field is in. Include stratagem/yaml_io/yaml_reader.h to call it.
Scene readScene(const yaml_io::Field& field);

/// Writes the scene as a mapping in the scene format at the emitter's position (objects in
/// order, poses as xyz and rpy_deg, identity poses and empty parts left out), so that readScene
/// gives it back up to rounding of the rotations. Pre-condition: every shape is a box, sphere or
/// cylinder (a mesh throws UsageError). Include yaml-cpp/yaml.h to call it.
void emitScene(YAML::Emitter& out, const Scene& scene);

/// Checks a scene against a robot; throws InputError at the scene line when an object's
/// `held_by` names no manipulator, an object's name is also a link, manipulator, hand or sensor
/// name of the robot (frame names must be unambiguous), or a `start_deg` entry names no
/// manipulator or hand, has the wrong length or lies outside the joint limits.
void validateScene(const Scene& scene, const RobotModel& robot);

/// The robot's start configuration with the scene's `start_deg` overrides applied (radians;
/// prismatic values in metres). Throws InputError as validateScene does.
Eigen::VectorXd startConfiguration(const RobotModel& robot, const Scene& scene);

/// Makes a box or cylinder `dz` taller (shorter when negative), its bottom kept: the pose moves
/// dz / 2 along its z axis, its features' heights scale with it. UsageError for another shape
/// or a height that would not stay positive.
void changeHeight(SceneObject& object, double dz);

}  // namespace stratagem::robot
