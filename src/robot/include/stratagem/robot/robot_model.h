#pragma once
/// @file The immutable model of a robot: its URDF kinematic tree (links, joints, limits, mimic
/// joints, collision shapes) and the semantic layer of its setup YAML (manipulators, hands,
/// sensors, start configuration, disabled collision pairs), as FORMATS.md says. Shared by all
/// threads; per-thread work buffers live in RobotData (kinematics.h).

#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "stratagem/core/error.h"

namespace stratagem::robot {

/// Index of a link in RobotModel::links().
using LinkId = int;
/// Index of a joint in RobotModel::joints().
using JointId = int;

/// URDF joint types we support (floating and planar joints are refused at load).
enum class JointType { kRevolute, kContinuous, kPrismatic, kFixed };

/// A joint of the kinematic tree.
struct Joint {
  std::string name;                    ///< URDF name
  JointType type = JointType::kFixed;  ///< motion type
  LinkId parent = -1;                  ///< parent link
  LinkId child = -1;                   ///< child link
  Eigen::Isometry3d origin =
      Eigen::Isometry3d::Identity();                ///< child frame in parent frame at q = 0
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  ///< unit axis in the child frame
  double lower = 0, upper = 0;  ///< position limits (rad or m); +-inf for continuous joints
  double velocity = 0;          ///< velocity limit (rad/s or m/s); +inf when the URDF has none
  /// Index of this joint's value in a configuration vector q, or -1 for fixed and mimic joints.
  int q_index = -1;
  /// For a mimic joint: value = multiplier * value(mimicked) + offset.
  struct Mimic {
    JointId joint = -1;       ///< the mimicked joint (itself active, never a mimic)
    double multiplier = 1.0;  ///< URDF multiplier
    double offset = 0.0;      ///< URDF offset
  };
  std::optional<Mimic> mimic;  ///< set for mimic joints
};

/// A primitive or mesh collision shape of a link.
struct CollisionShape {
  /// Shape kinds (URDF geometry types).
  enum class Kind { kBox, kSphere, kCylinder, kMesh };
  Kind kind = Kind::kBox;                                    ///< geometry type
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< shape frame in the link frame
  Eigen::Vector3d size = Eigen::Vector3d::Zero();        ///< box: full extents; sphere: (r, 0, 0);
                                                         ///< cylinder: (r, length, 0) along z
  std::filesystem::path mesh;                            ///< mesh file, resolved (kMesh only)
  Eigen::Vector3d mesh_scale = Eigen::Vector3d::Ones();  ///< mesh scale (kMesh only)
};

/// A link's mass properties (URDF <inertial>).
struct Inertial {
  double mass = 0;                                           ///< kg
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< centre of mass frame, link frame
  Eigen::Matrix3d inertia = Eigen::Matrix3d::Zero();  ///< about the centre, in that frame, kg m^2
};

/// A link of the kinematic tree.
struct Link {
  std::string name;                        ///< URDF name
  JointId parent_joint = -1;               ///< joint to the parent link (-1 for the root)
  std::vector<CollisionShape> collisions;  ///< collision geometry, in the link frame
  std::optional<Inertial> inertial;        ///< mass properties, when the URDF gives them
};

/// A manipulator: the chain from base to tip, ending in a tool centre point.
struct Manipulator {
  std::string name;                                       ///< e.g. "H1"
  LinkId base = -1;                                       ///< first link of the chain
  LinkId tip = -1;                                        ///< last link of the chain
  Eigen::Isometry3d tcp = Eigen::Isometry3d::Identity();  ///< TCP frame in the tip link frame
  /// Configuration indices that move the chain from base to tip, base first: its active
  /// joints, and for a mimic joint on the chain the joint it follows.
  std::vector<int> q_indices;
};

/// A hand (or any named joint group).
struct Hand {
  std::string name;            ///< e.g. "G1"
  std::vector<int> q_indices;  ///< configuration indices of its joints, in the listed order
};

/// A sensor frame.
struct Sensor {
  std::string name;  ///< e.g. "F1"
  std::string type;  ///< "force_torque"
  LinkId link = -1;  ///< the link whose frame is the sensor frame
};

/// The most links a URDF may have (the robots of data/ have 56 at most; collision set-up grows
/// with the square of the links of one rigid body).
inline constexpr std::size_t kMaxUrdfLinks = 1000;
/// The largest URDF file read, bytes (64 MiB).
inline constexpr std::uintmax_t kMaxUrdfBytes = 64u << 20;

/// Options for loading a robot. A mesh `package://NAME/REST` resolves, in this order, to
/// ROOT/REST for the setup's `packages` entry NAME, ROOT/REST for `packages[NAME]`, and
/// FOLDER/NAME/REST for the first FOLDER of `package_paths` where that file exists. Other
/// mesh paths resolve against the URDF's folder (`file://` is stripped). A mesh that does not
/// resolve to an existing file is an InputError.
struct LoadOptions {
  /// Extra folders where package://NAME/... resolves as FOLDER/NAME/... (after the setup's
  /// `packages`).
  std::vector<std::filesystem::path> package_paths;
  /// Package roots by package name (after the setup's `packages`, before package_paths).
  std::map<std::string, std::filesystem::path> packages = {};
};

/// The values of one group (manipulator or hand) as a file gives them: one per configuration
/// index of the group, in its order; degrees for revolute and continuous joints, metres for
/// prismatic joints.
struct GroupValues {
  std::string group;           ///< manipulator or hand name
  std::vector<double> values;  ///< degrees (revolute, continuous) or metres (prismatic)
  SourceLocation where;        ///< where the values stand, for errors
};

/// The immutable robot model.
class RobotModel {
 public:
  /// Loads a setup YAML (FORMATS.md "Robot setup") and the URDF it names. `start_deg` holds
  /// degrees for revolute and continuous joints and metres for prismatic ones; `name`
  /// defaults to the URDF's robot name. Throws InputError with file, line, key and value for
  /// any problem in either file (URDF problems are located in the URDF), among them: a URDF
  /// larger than kMaxUrdfBytes or of more than kMaxUrdfLinks links; an origin or a mesh scale
  /// that is not finite or lies beyond the workspace bound (kWorkspaceBoundMetres, 1000 m per
  /// axis); a box size, radius or length that is not positive or exceeds that bound; a joint
  /// axis, limit or mimic factor that is not finite; limits beyond +-1000 (rad or m); start
  /// values that are not finite.
  static RobotModel load(const std::filesystem::path& setup, const LoadOptions& options = {});
  /// Loads a bare URDF (no groups, start at zero clamped into the limits).
  static RobotModel loadUrdf(const std::filesystem::path& urdf, const LoadOptions& options = {});

  /// The robot's name.
  const std::string& name() const { return name_; }
  /// Number of active (non-fixed, non-mimic) joints = size of a configuration vector q, whose
  /// entries follow the order of joints().
  int dof() const { return static_cast<int>(active_joints_.size()); }
  /// Links, depth first from the root (index 0), children in the URDF's order of their joints.
  const std::vector<Link>& links() const { return links_; }
  /// Joints, in the order of their child links: joint j moves link j + 1.
  const std::vector<Joint>& joints() const { return joints_; }
  /// The active joint of each configuration index.
  const std::vector<JointId>& activeJoints() const { return active_joints_; }
  /// Link by name, or nullopt.
  std::optional<LinkId> findLink(std::string_view name) const;
  /// Joint by name, or nullopt.
  std::optional<JointId> findJoint(std::string_view name) const;
  /// Manipulators by name (in file order).
  const std::vector<Manipulator>& manipulators() const { return manipulators_; }
  /// Hands by name (in file order).
  const std::vector<Hand>& hands() const { return hands_; }
  /// Sensors (in file order).
  const std::vector<Sensor>& sensors() const { return sensors_; }
  /// A manipulator by name, or nullptr.
  const Manipulator* findManipulator(std::string_view name) const;
  /// A hand by name, or nullptr.
  const Hand* findHand(std::string_view name) const;
  /// A sensor by name, or nullptr.
  const Sensor* findSensor(std::string_view name) const;
  /// Lower position limits per configuration index.
  const Eigen::VectorXd& lowerLimits() const { return lower_; }
  /// Upper position limits per configuration index.
  const Eigen::VectorXd& upperLimits() const { return upper_; }
  /// Velocity limits per configuration index (+inf where the URDF gives none or 0).
  const Eigen::VectorXd& velocityLimits() const { return velocity_; }
  /// The start configuration of the setup (zero, clamped into the limits, where it says nothing).
  const Eigen::VectorXd& startConfiguration() const { return start_; }
  /// Names of the active joints, one per configuration index (trajectory `joint_names`).
  std::vector<std::string> jointNames() const;
  /// Configuration indices of a manipulator or hand by name, or nullptr.
  const std::vector<int>* findGroup(std::string_view name) const;
  /// `base` with the joints of each group set to its values (converted to radians where
  /// angular). Throws InputError at the group's `where` (key: the group, value: its values)
  /// for an unknown group, a wrong number of values, or a value outside the joint's limits
  /// (values within 1e-6 rad or m of a limit are clamped onto it). UsageError when
  /// base.size() != dof().
  Eigen::VectorXd configurationFromGroups(const std::vector<GroupValues>& groups,
                                          const Eigen::VectorXd& base) const;
  /// Link pairs never checked against each other, each as (smaller id, larger id), sorted:
  /// every link with its parent and with each ancestor up to the nearest one that has
  /// collision geometry, all links of one rigid body (joined by fixed joints), and the
  /// setup's disabled pairs.
  /// Position servo gains by joint name (the setup's optional `sim: {gains: {JOINT: kp}}`,
  /// N m/rad or N/m); joints it leaves out get gains from their inertia (execution module).
  const std::map<std::string, double>& simGains() const { return sim_gains_; }
  const std::vector<std::pair<LinkId, LinkId>>& disabledCollisionPairs() const {
    return disabled_pairs_;
  }
  /// Whether links a and b are never checked against each other.
  bool collisionDisabled(LinkId a, LinkId b) const;
  /// The URDF file the model was read from.
  const std::filesystem::path& urdfFile() const { return urdf_file_; }
  /// Every mesh `filename` of the URDF's visuals, exactly as written, with the file it resolves
  /// to (as collision meshes resolve, LoadOptions); one that resolves to no file is left out.
  const std::map<std::string, std::filesystem::path>& visualMeshFiles() const {
    return visual_mesh_files_;
  }

 private:
  friend class RobotModelBuilder;
  std::string name_;
  std::vector<Link> links_;
  std::vector<Joint> joints_;
  std::vector<JointId> active_joints_;
  std::vector<Manipulator> manipulators_;
  std::vector<Hand> hands_;
  std::vector<Sensor> sensors_;
  Eigen::VectorXd lower_, upper_, velocity_, start_;
  std::vector<std::pair<LinkId, LinkId>> disabled_pairs_;
  std::map<std::string, double> sim_gains_;
  std::filesystem::path urdf_file_;
  std::map<std::string, std::filesystem::path> visual_mesh_files_;
};

}  // namespace stratagem::robot
