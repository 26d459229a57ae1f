#pragma once
/// @file Internal to the robot module: write access to a RobotModel for the loaders, and the
/// URDF half of loading.

#include <filesystem>
#include <map>
#include <string>
#include <vector>

#include "stratagem/robot/robot_model.h"

namespace stratagem::robot {

/// Write access to the private fields of a RobotModel (its only friend).
class RobotModelBuilder {
 public:
  /// Gives access to `model`, which must outlive the builder.
  explicit RobotModelBuilder(RobotModel& model) : model_(model) {}

  /// The robot's name.
  std::string& name() { return model_.name_; }
  /// Links, parents before children.
  std::vector<Link>& links() { return model_.links_; }
  /// Joints, parents before children.
  std::vector<Joint>& joints() { return model_.joints_; }
  /// The active joint of each configuration index.
  std::vector<JointId>& activeJoints() { return model_.active_joints_; }
  /// Manipulators.
  std::vector<Manipulator>& manipulators() { return model_.manipulators_; }
  /// Hands.
  std::vector<Hand>& hands() { return model_.hands_; }
  /// Sensors.
  std::vector<Sensor>& sensors() { return model_.sensors_; }
  /// The start configuration.
  Eigen::VectorXd& start() { return model_.start_; }
  /// Disabled collision pairs (kept sorted and unique by finish()).
  std::vector<std::pair<LinkId, LinkId>>& disabledPairs() { return model_.disabled_pairs_; }
  /// Position servo gains by joint name (the setup's `sim` section).
  std::map<std::string, double>& simGains() { return model_.sim_gains_; }
  /// The URDF file read.
  std::filesystem::path& urdfFile() { return model_.urdf_file_; }
  /// The URDF's visual mesh file names, as written, and the files they resolve to.
  std::map<std::string, std::filesystem::path>& visualMeshFiles() {
    return model_.visual_mesh_files_;
  }
  /// Fills the limit vectors from the joints and sorts the disabled pairs.
  void finish();

 private:
  RobotModel& model_;
};

/// The kinematic tree of a URDF file (links, joints, limits, mimic joints, collision shapes,
/// adjacent-link pairs, start at zero clamped into the limits), named as the URDF names it.
/// Meshes resolve as LoadOptions says, `packages` (the setup's) first. Throws InputError
/// located in the URDF file.
RobotModel readUrdfModel(const std::filesystem::path& urdf,
                         const std::map<std::string, std::filesystem::path>& packages,
                         const LoadOptions& options);

/// A robot from its setup YAML and the URDF it names (setup_io.cpp).
RobotModel readSetup(const std::filesystem::path& setup, const LoadOptions& options);

}  // namespace stratagem::robot
