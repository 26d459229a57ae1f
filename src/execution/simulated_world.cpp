#include "stratagem/execution/simulated_world.h"

#include <fmt/format.h>
#include <mujoco/mujoco.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <set>
#include <sstream>
#include <utility>

#include "stratagem/core/error.h"
#include "stratagem/core/pose.h"
#include "stratagem/core/xml_text.h"
#include "stratagem/robot/kinematics.h"

namespace stratagem::execution {
namespace {

using robot::CollisionShape;
using robot::JointType;
using robot::RobotModel;

/// Contact bits (see the file comment): the robot touches objects; objects touch everything;
/// a held object touches the world and the objects, not the robot.
constexpr int kRobotType = 1, kRobotAffinity = 2;
constexpr int kObjectType = 2, kObjectAffinity = 3;
constexpr int kHeldType = 4, kHeldAffinity = 2;

/// Least mass and inertia of a moving link (MuJoCo refuses massless moving bodies), kg, kg m^2.
constexpr double kLeastMass = 1e-3;
constexpr double kLeastInertia = 1e-6;
/// Least effective joint inertia, kg m^2 (kg for sliders): a lighter joint (a finger) gets the
/// difference as armature (a geared motor's reflected inertia), so that its servo is as stiff
/// as this inertia makes it and the simulation stays stable.
constexpr double kLeastJointInertia = 0.02;
/// A contact at most this far apart counts as touching, m.
constexpr double kTouch = 1e-3;
/// Standard gravity, m/s^2 (the MJCF's and the sensors' compensation).
constexpr double kGravity = 9.81;

std::string linkBody(const std::string& link) { return xmlEscaped("link:" + link); }
std::string jointName(const std::string& joint) { return xmlEscaped("joint:" + joint); }
std::string objectBody(const std::string& object) { return xmlEscaped("object:" + object); }
std::string weldName(const std::string& object, const std::string& holder) {
  return xmlEscaped("weld:" + object + ":" + holder);
}
std::string sensorSite(const std::string& sensor) { return xmlEscaped("sensor:" + sensor); }

std::string numbers(const Eigen::VectorXd& v) {
  std::string text;
  for (Eigen::Index i = 0; i < v.size(); ++i) text += fmt::format("{}{:.17g}", i ? " " : "", v[i]);
  return text;
}

/// pos="x y z" quat="w x y z" of a pose.
std::string poseAttributes(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.rotation());
  return fmt::format(R"(pos="{}" quat="{:.17g} {:.17g} {:.17g} {:.17g}")",
                     numbers(pose.translation()), q.w(), q.x(), q.y(), q.z());
}

/// The geom of a collision shape (meshes: their vertices, MuJoCo takes the convex hull).
std::string geomXml(const CollisionShape& shape, const std::string& asset, int type, int affinity,
                    const std::string& extra = "") {
  std::string geometry;
  switch (shape.kind) {
    case CollisionShape::Kind::kBox:
      geometry = fmt::format(R"(type="box" size="{}")", numbers(shape.size / 2));
      break;
    case CollisionShape::Kind::kSphere:
      geometry = fmt::format(R"(type="sphere" size="{:.17g}")", shape.size.x());
      break;
    case CollisionShape::Kind::kCylinder:
      geometry = fmt::format(R"(type="cylinder" size="{:.17g} {:.17g}")", shape.size.x(),
                             shape.size.y() / 2);
      break;
    case CollisionShape::Kind::kMesh:
      geometry = fmt::format(R"(type="mesh" mesh="{}")", asset);
      break;
  }
  return fmt::format(R"(<geom {} {} contype="{}" conaffinity="{}"{}/>)", geometry,
                     poseAttributes(shape.origin), type, affinity, extra);
}

/// Writes MJCF: the robot's bodies below `link`, its mesh assets into `assets`.
class RobotWriter {
 public:
  RobotWriter(const RobotModel& robot, const robot::RobotData& start, const SimOptions& options)
      : robot_(robot), start_(start), options_(options), children_(robot.links().size()) {
    for (std::size_t j = 0; j < robot.joints().size(); ++j) {
      children_[static_cast<std::size_t>(robot.joints()[j].parent)].push_back(
          static_cast<robot::JointId>(j));
    }
  }

  /// The robot's body tree.
  std::string bodies() {
    std::ostringstream out;
    writeLink(out, 0, Eigen::Isometry3d::Identity(), -1);
    return out.str();
  }
  /// Its mesh assets (after bodies()).
  const std::string& assets() const { return assets_; }
  /// Its actuators and joint equalities (mimic joints).
  std::string actuators() const;
  std::string mimics() const;

 private:
  void writeLink(std::ostringstream& out, robot::LinkId link, const Eigen::Isometry3d& origin,
                 robot::JointId joint) {
    const robot::Link& l = robot_.links()[static_cast<std::size_t>(link)];
    out << fmt::format(R"(<body name="{}" {}>)", linkBody(l.name), poseAttributes(origin));
    if (joint >= 0) writeJoint(out, joint);
    writeInertial(out, l, joint >= 0);
    for (std::size_t i = 0; i < l.collisions.size(); ++i) {
      out << geomXml(l.collisions[i], meshAsset(l, i), kRobotType, kRobotAffinity);
    }
    for (const robot::Sensor& s : robot_.sensors()) {
      if (s.link == link) out << fmt::format(R"(<site name="{}"/>)", sensorSite(s.name));
    }
    for (const robot::JointId child : children_[static_cast<std::size_t>(link)]) {
      const robot::Joint& j = robot_.joints()[static_cast<std::size_t>(child)];
      writeLink(out, j.child, j.origin, j.type == JointType::kFixed ? -1 : child);
    }
    out << "</body>";
  }

  void writeJoint(std::ostringstream& out, robot::JointId id) const {
    const robot::Joint& j = robot_.joints()[static_cast<std::size_t>(id)];
    const bool slide = j.type == JointType::kPrismatic;
    std::string range;
    if (std::isfinite(j.lower) && std::isfinite(j.upper)) {
      range = fmt::format(R"( limited="true" range="{:.17g} {:.17g}")", j.lower, j.upper);
    }
    const double inertia = effectiveInertia(id);
    const double armature = std::max(0.0, kLeastJointInertia - linkInertia(id));
    const double omega = 2 * kPi * options_.servo_hz;
    out << fmt::format(
        R"(<joint name="{}" type="{}" axis="{}" damping="{:.17g}" armature="{:.17g}"{}/>)",
        jointName(j.name), slide ? "slide" : "hinge", numbers(j.axis),
        j.mimic ? 0.0 : 2 * inertia * omega, armature, range);
  }

  void writeInertial(std::ostringstream& out, const robot::Link& link, bool moving) const {
    if (!link.inertial && !moving) return;
    const robot::Inertial inertial = link.inertial.value_or(robot::Inertial{});
    // the inertia turned into the link frame (MJCF's fullinertia takes no orientation)
    const Eigen::Matrix3d R = inertial.origin.rotation();
    const Eigen::Matrix3d I = R * inertial.inertia * R.transpose();
    const double mass = std::max(inertial.mass, kLeastMass);
    out << fmt::format(
        R"(<inertial pos="{}" mass="{:.17g}" fullinertia="{:.17g} {:.17g} {:.17g} {:.17g} {:.17g} {:.17g}"/>)",
        numbers(inertial.origin.translation()), mass, std::max(I(0, 0), kLeastInertia),
        std::max(I(1, 1), kLeastInertia), std::max(I(2, 2), kLeastInertia), I(0, 1), I(0, 2),
        I(1, 2));
  }

  /// The name of the mesh asset of a link's shape i (registered), or "" for a primitive.
  std::string meshAsset(const robot::Link& link, std::size_t i);

 public:
  /// The joint's inertia for its servo: that of the links below it, at least kLeastJointInertia.
  double effectiveInertia(robot::JointId id) const {
    return std::max(linkInertia(id), kLeastJointInertia);
  }

  /// The joint's inertia about its axis at the start configuration: every link below it, with
  /// its mass at its centre (kg m^2; kg for a slider).
  double linkInertia(robot::JointId id) const {
    const robot::Joint& j = robot_.joints()[static_cast<std::size_t>(id)];
    const Eigen::Isometry3d& frame = start_.link_poses[static_cast<std::size_t>(j.child)];
    const Eigen::Vector3d axis = frame.rotation() * j.axis;
    double inertia = 0;
    std::vector<robot::LinkId> below{j.child};
    while (!below.empty()) {
      const robot::LinkId link = below.back();
      below.pop_back();
      for (const robot::JointId c : children_[static_cast<std::size_t>(link)]) {
        below.push_back(robot_.joints()[static_cast<std::size_t>(c)].child);
      }
      const auto& inertial = robot_.links()[static_cast<std::size_t>(link)].inertial;
      if (!inertial) continue;
      const Eigen::Isometry3d com =
          start_.link_poses[static_cast<std::size_t>(link)] * inertial->origin;
      if (j.type == JointType::kPrismatic) {
        inertia += inertial->mass;
        continue;
      }
      const Eigen::Matrix3d R = com.rotation();
      const Eigen::Vector3d lever = (com.translation() - frame.translation()).cross(axis);
      inertia += axis.dot(R * inertial->inertia * R.transpose() * axis) +
                 inertial->mass * lever.squaredNorm();
    }
    return inertia;
  }

 private:
  const RobotModel& robot_;
  const robot::RobotData& start_;
  const SimOptions& options_;
  std::vector<std::vector<robot::JointId>> children_;
  std::string assets_;
};

std::string RobotWriter::meshAsset(const robot::Link& link, std::size_t i) {
  const CollisionShape& shape = link.collisions[i];
  if (shape.kind != CollisionShape::Kind::kMesh) return "";
  const std::string name = xmlEscaped("mesh:" + link.name + ":" + std::to_string(i));
  assets_ += fmt::format(R"(<mesh name="{}" file="{}" scale="{}"/>)", name,
                         xmlEscaped(shape.mesh.string()), numbers(shape.mesh_scale));
  return name;
}

std::string RobotWriter::actuators() const {
  std::string out;
  const double omega = 2 * kPi * options_.servo_hz;
  for (const robot::JointId id : robot_.activeJoints()) {
    const robot::Joint& j = robot_.joints()[static_cast<std::size_t>(id)];
    const auto configured = robot_.simGains().find(j.name);
    const double kp = configured != robot_.simGains().end() ? configured->second
                                                            : effectiveInertia(id) * omega * omega;
    out += fmt::format(R"(<position name="{}" joint="{}" kp="{:.17g}"/>)", jointName(j.name),
                       jointName(j.name), kp);
  }
  return out;
}

std::string RobotWriter::mimics() const {
  std::string out;
  for (const robot::Joint& j : robot_.joints()) {
    if (!j.mimic) continue;
    out += fmt::format(R"(<joint joint1="{}" joint2="{}" polycoef="{:.17g} {:.17g} 0 0 0"/>)",
                       jointName(j.name),
                       jointName(robot_.joints()[static_cast<std::size_t>(j.mimic->joint)].name),
                       j.mimic->offset, j.mimic->multiplier);
  }
  return out;
}

bool contains(const std::vector<std::string>& names, const std::string& name) {
  return std::find(names.begin(), names.end(), name) != names.end();
}

}  // namespace

std::string gripName(Grip grip) { return grip == Grip::kFingers ? "fingers" : "weld"; }

Grip gripNamed(const std::string& name, const std::string& option) {
  if (name == "weld") return Grip::kWeld;
  if (name == "fingers") return Grip::kFingers;
  throw UsageError(option + ": expected weld or fingers, got '" + name + "'");
}

std::string gripContactXml(Grip grip) {
  if (grip == Grip::kWeld) return "";
  // MuJoCo XML reference (mujoco.readthedocs.io, XMLreference: option, geom): condim 4 adds
  // torsional friction to the sliding friction (a soft finger's contact patch resists turning
  // about its normal: what keeps a pinched block from pivoting about a fingertip); friction
  // "sliding torsional rolling" is MuJoCo's default 1 0.005 0.0001 (mu 1: a rubber pad on wood
  // or plastic; torsional 5 mm: the patch radius). Elliptic cones with impratio 10 make friction
  // as stiff as the normal force lets it be instead of creeping (MuJoCo's Modeling chapter, and
  // MuJoCo Menagerie's gripper scenes, e.g. robotiq_2f85, use cone="elliptic" impratio="10").
  // solref and solimp keep MuJoCo's defaults (0.02 1; 0.9 0.95 0.001), margin 0.
  return R"(<option cone="elliptic" impratio="10"/><default><geom condim="4" friction="1 0.005 0.0001"/></default>)";
}

void checkSimOptions(const SimOptions& o) {
  if (!(o.timestep_s > 0 && o.timestep_s <= 0.01))
    throw UsageError("simulation: the time step must lie in (0, 0.01] s");
  const double steps = 1 / (o.control_rate_hz * o.timestep_s);
  if (!(o.control_rate_hz > 0) || std::abs(steps - std::round(steps)) > 1e-9 || steps < 1)
    throw UsageError("simulation: the control period must be a whole number of time steps");
  if (!(o.servo_hz > 0 && o.servo_hz < o.control_rate_hz / 4))
    throw UsageError("simulation: the servo frequency must lie in (0, control rate / 4)");
  if (!(o.object_density > 0)) throw UsageError("simulation: the object density must be > 0");
  if (!(o.grip_torque >= 0 && std::isfinite(o.grip_torque)))
    throw UsageError("simulation: the grip torque must be a finite number >= 0 N m");
  if (!(o.force_noise.minCoeff() >= 0 && o.torque_noise.minCoeff() >= 0))
    throw UsageError("simulation: sensor noise must be >= 0");
}

std::string worldXml(const RobotModel& robot, const robot::Scene& scene,
                     const std::vector<std::string>& free_objects, const SimOptions& options) {
  checkSimOptions(options);
  robot::RobotData start(robot);
  robot::forwardKinematics(robot, start, robot::startConfiguration(robot, scene));
  RobotWriter writer(robot, start, options);
  std::ostringstream out;
  out << fmt::format(R"(<mujoco model="{}"><compiler angle="radian" inertiafromgeom="auto"/>)",
                     xmlEscaped(robot.name()));
  out << fmt::format(R"(<option timestep="{:.17g}" gravity="0 0 {:.17g}"/>)", options.timestep_s,
                     -kGravity);
  out << R"(<size njmax="4000" nconmax="1000"/>)" << gripContactXml(options.grip);
  const std::string bodies = writer.bodies();
  out << "<asset>" << writer.assets() << "</asset><worldbody>" << bodies;
  for (const robot::SceneObject& object : scene.objects) {
    const bool moves = object.held_by || contains(free_objects, object.name);
    if (!moves) {
      robot::CollisionShape shape = object.shape;
      shape.origin = object.pose;
      out << geomXml(shape, "", kObjectType, kObjectAffinity);
      continue;
    }
    out << fmt::format(R"(<body name="{}" {}><freejoint/>)", objectBody(object.name),
                       poseAttributes(object.pose));
    out << geomXml(object.shape, "", kObjectType, kObjectAffinity,
                   fmt::format(R"( density="{:.17g}")", options.object_density));
    out << "</body>";
  }
  out << "</worldbody><equality>" << writer.mimics();
  for (const robot::SceneObject& object : scene.objects) {
    if (!object.held_by && !contains(free_objects, object.name)) continue;
    for (const robot::Manipulator& m : robot.manipulators()) {
      // stiff (a time constant of two steps): a grasp does not give
      out << fmt::format(
          R"(<weld name="{}" body1="{}" body2="{}" active="false" solref="{:.17g} 1" solimp="0.99 0.999 0.001"/>)",
          weldName(object.name, m.name),
          linkBody(robot.links()[static_cast<std::size_t>(m.tip)].name), objectBody(object.name),
          2 * options.timestep_s);
    }
  }
  out << "</equality><actuator>" << writer.actuators() << "</actuator><sensor>";
  for (const robot::Sensor& s : robot.sensors()) {
    out << fmt::format(R"(<force site="{0}"/><torque site="{0}"/>)", sensorSite(s.name));
  }
  out << "</sensor></mujoco>";
  return out.str();
}

/// The MuJoCo model and data with the addresses of what we read and write.
struct SimulatedWorld::State {
  const RobotModel& robot;
  SimOptions options;
  std::string xml;
  mjModel* model = nullptr;
  mjData* data = nullptr;
  int substeps = 1;
  std::vector<int> joint_qpos;  ///< per active joint (RobotModel order), its qpos address
  std::vector<int> robot_dofs;  ///< every robot joint's dof address, mimic joints included
  std::map<std::string, int> object_bodies;
  std::set<int> robot_bodies;                                ///< the bodies of the robot's links
  std::map<std::pair<std::string, std::string>, int> welds;  ///< (object, holder) -> equality
  std::map<std::string, std::string> holders;                ///< object -> its holder now
  struct SensorAddress {
    int force = 0;           ///< sensordata address of the force
    int torque = 0;          ///< and of the torque
    int site = 0;            ///< its site
    int body = 0;            ///< the site's body (the subtree below the sensor)
    std::vector<int> below;  ///< the bodies of the subtree below the sensor, its own first
  };
  std::map<std::string, SensorAddress> sensors;
  /// (object body, holder tip body) of every held object, found once per control period
  std::vector<std::pair<int, int>> payloads;
  /// deepestRobotContacts' result, reused
  mutable std::vector<std::pair<int, const mjContact*>> touching;
  std::vector<mjtNum> jacobian;    ///< 3 x nv, row-major: a held object's centre's Jacobian
  std::vector<mjtNum> jacobian_r;  ///< 3 x nv, row-major: its rotational Jacobian
  /// A robot dof and where its reference comes from: configuration index `index` times
  /// `multiplier` (a mimic joint follows its leader's velocity and acceleration so scaled).
  struct DofReference {
    int dof = 0;
    int index = 0;
    double multiplier = 1;
  };
  std::vector<DofReference> dof_references;  ///< every robot dof, mimic joints included
  std::vector<mjtNum> qacc_reference;        ///< nv: the reference acceleration of every dof
  std::vector<mjtNum> inertia_torque;        ///< nv: M(q) qacc_reference
  /// A grasp's closing joints (the fingers grip): per configuration index the direction they
  /// closed in (+1, -1; 0: not squeezing) and their servo targets now.
  struct Closing {
    Eigen::VectorXd direction;
    Eigen::VectorXd target;
  };
  std::map<std::string, Closing> closings;  ///< per held object
  ReferenceState at_rest;                   ///< track(target)'s reference: target, at rest
  Rng rng;

  State(const RobotModel& r, const SimOptions& o) : robot(r), options(o), rng(o.seed) {}
  ~State() {
    if (data != nullptr) mj_deleteData(data);
    if (model != nullptr) mj_deleteModel(model);
  }

  int id(int type, const std::string& name) const {
    const int found = mj_name2id(model, type, name.c_str());
    if (found < 0) throw UsageError("simulation: no " + name + " in the model");
    return found;
  }

  void setObjectGeoms(const std::string& object, bool held) {
    const int body = object_bodies.at(object);
    for (int g = 0; g < model->ngeom; ++g) {
      if (model->geom_bodyid[g] != body) continue;
      model->geom_contype[g] = held ? kHeldType : kObjectType;
      model->geom_conaffinity[g] = held ? kHeldAffinity : kObjectAffinity;
    }
  }

  /// Pose of body b now.
  Eigen::Isometry3d bodyPose(int b) const {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.translation() =
        Eigen::Vector3d(data->xpos[3 * b], data->xpos[3 * b + 1], data->xpos[3 * b + 2]);
    pose.linear() = Eigen::Quaterniond(data->xquat[4 * b], data->xquat[4 * b + 1],
                                       data->xquat[4 * b + 2], data->xquat[4 * b + 3])
                        .toRotationMatrix();
    return pose;
  }

  /// Whether a weld holds `object` now (SimulatedWorld::welded).
  bool welded(const std::string& object) const {
    for (const robot::Manipulator& m : robot.manipulators()) {
      if (model->eq_active[welds.at({object, m.name})]) return true;
    }
    return false;
  }

  /// Whether `object` is held now (SimulatedWorld::held).
  bool holds(const std::string& object) const {
    if (!holders.count(object)) return false;
    return welded(object) || (options.grip == Grip::kFingers && gripped(object));
  }

  /// The normal of contact `c` of `body`, into the body (MuJoCo's frame's first row points
  /// from geom1 to geom2).
  Eigen::Vector3d normalInto(const mjContact& c, int body) const {
    const double into = model->geom_bodyid[c.geom2] == body ? 1.0 : -1.0;
    return into * Eigen::Vector3d(c.frame[0], c.frame[1], c.frame[2]);
  }

  /// Whether robot links touch `object` from opposite sides now (SimulatedWorld::gripped).
  bool gripped(const std::string& object) const {
    const int body = object_bodies.at(object);
    const auto& contacts = deepestRobotContacts(body);
    for (std::size_t i = 0; i < contacts.size(); ++i) {
      const Eigen::Vector3d normal = normalInto(*contacts[i].second, body);
      for (std::size_t j = i + 1; j < contacts.size(); ++j)
        if (normal.dot(normalInto(*contacts[j].second, body)) < -0.5) return true;
    }
    return false;
  }

  /// The held objects' bodies and their holders' tip bodies: what the payload model carries
  /// (an object the fingers grip rides with the holder's tip as a welded one does).
  void findPayloads() {
    payloads.clear();
    for (const auto& [object, holder] : holders) {
      if (holds(object)) {
        payloads.emplace_back(object_bodies.at(object),
                              model->eq_obj1id[welds.at({object, holder})]);
      }
    }
  }

  /// The deepest contact of each robot link touching `body` now (within kTouch), as (link,
  /// contact), in `touching` (reused: the control loop asks this every period).
  const std::vector<std::pair<int, const mjContact*>>& deepestRobotContacts(int body) const {
    touching.clear();
    for (int k = 0; k < data->ncon; ++k) {
      const mjContact& c = data->contact[k];
      const int a = model->geom_bodyid[c.geom1], b = model->geom_bodyid[c.geom2];
      const int link = a == body ? b : b == body ? a : -1;
      if (c.dist > kTouch || !robot_bodies.count(link)) continue;
      const auto same = std::find_if(touching.begin(), touching.end(),
                                     [link](const auto& t) { return t.first == link; });
      if (same == touching.end())
        touching.emplace_back(link, &c);
      else if (c.dist < same->second->dist)
        same->second = &c;
    }
    return touching;
  }

  /// The servo targets of the closing joints of every grasp (the fingers grip): each target
  /// leads its joint by grip_torque / kp in the closing direction and never goes back, so a
  /// finger closes until it stalls on the object and then squeezes it with grip_torque, and
  /// does not give when the object pushes back (a BarrettHand's fingers are worm-driven: not
  /// backdrivable).
  void squeeze() {
    for (auto& [object, grasp] : closings) {
      for (Eigen::Index i = 0; i < grasp.direction.size(); ++i) {
        const double dir = grasp.direction[i];
        if (dir == 0) continue;
        const double lead = options.grip_torque / model->actuator_gainprm[mjNGAIN * i];
        const double q = data->qpos[joint_qpos[static_cast<std::size_t>(i)]];
        grasp.target[i] = dir * std::max(dir * grasp.target[i], dir * q + lead);
        data->ctrl[i] = grasp.target[i];
      }
    }
  }

  /// Adds to qfrc_applied the joint torques that carry every held object's weight.
  void compensatePayloads() {
    for (const auto& [body, tip] : payloads) {
      jacobian.resize(static_cast<std::size_t>(3 * model->nv));
      mj_jac(model, data, jacobian.data(), nullptr, data->xipos + 3 * body, tip);
      const double lift = model->body_mass[body] * kGravity;
      for (const int dof : robot_dofs) {
        data->qfrc_applied[dof] += jacobian[static_cast<std::size_t>(2 * model->nv + dof)] * lift;
      }
    }
  }

  /// Adds to qfrc_applied the joint torques that accelerate every held object as the robot's
  /// reference acceleration moves its holder: J^T (m a, I alpha) of its centre, with
  /// (a, alpha) = J qacc_reference (the velocity product terms are left to the servo).
  void accelerateHeldPayloads() {
    const auto nv = static_cast<std::size_t>(model->nv);
    for (const auto& [body, tip] : payloads) {
      jacobian.resize(3 * nv);
      jacobian_r.resize(3 * nv);
      mj_jac(model, data, jacobian.data(), jacobian_r.data(), data->xipos + 3 * body, tip);
      Eigen::Vector3d a = Eigen::Vector3d::Zero(), alpha = Eigen::Vector3d::Zero();
      for (const DofReference& r : dof_references) {
        const double qdd = qacc_reference[static_cast<std::size_t>(r.dof)];
        for (std::size_t k = 0; k < 3; ++k) {
          a[static_cast<Eigen::Index>(k)] +=
              jacobian[k * nv + static_cast<std::size_t>(r.dof)] * qdd;
          alpha[static_cast<Eigen::Index>(k)] +=
              jacobian_r[k * nv + static_cast<std::size_t>(r.dof)] * qdd;
        }
      }
      Eigen::Matrix3d R;
      for (int r = 0; r < 3; ++r)
        for (int c = 0; c < 3; ++c) R(r, c) = data->ximat[9 * body + 3 * r + c];
      const Eigen::Vector3d principal(model->body_inertia + 3 * body);
      const Eigen::Vector3d force = model->body_mass[body] * a;
      const Eigen::Vector3d torque = R * principal.asDiagonal() * R.transpose() * alpha;
      for (const DofReference& r : dof_references) {
        const auto dof = static_cast<std::size_t>(r.dof);
        for (std::size_t k = 0; k < 3; ++k) {
          data->qfrc_applied[dof] +=
              jacobian[k * nv + dof] * force[static_cast<Eigen::Index>(k)] +
              jacobian_r[k * nv + dof] * torque[static_cast<Eigen::Index>(k)];
        }
      }
    }
  }

  /// The feed-forward of `reference` into qfrc_applied, on top of the compensation: the
  /// damping's share of the reference velocity and M(q) qdd of the reference acceleration.
  ///
  /// MuJoCo's Euler step integrates joint damping implicitly: it solves (M + h D) qacc = force,
  /// so the force that gives qdd is (M + h D) qdd; the h D qdd share is added here.
  void feedForward(const ReferenceState& reference) {
    const double h = model->opt.timestep;
    for (const DofReference& r : dof_references) {
      const double qd = r.multiplier * reference.qd[r.index];
      const double qdd = r.multiplier * reference.qdd[r.index];
      qacc_reference[static_cast<std::size_t>(r.dof)] = qdd;
      data->qfrc_applied[r.dof] += model->dof_damping[r.dof] * (qd + h * qdd);
    }
    mj_mulM(model, data, inertia_torque.data(), qacc_reference.data());
    for (const DofReference& r : dof_references) {
      data->qfrc_applied[r.dof] += inertia_torque[static_cast<std::size_t>(r.dof)];
    }
    accelerateHeldPayloads();
  }

  /// Makes `holder` the holder of `object`: with the weld grip, welds them at their relative
  /// pose now and keeps the object's geoms off the robot.
  void grip(const std::string& object, const std::string& holder) {
    holders[object] = holder;
    if (options.grip == Grip::kWeld) weld(object, holder);
  }

  void weld(const std::string& object, const std::string& holder) {
    const int eq = welds.at({object, holder});
    const int tip = model->eq_obj1id[eq];
    const Eigen::Isometry3d relative = bodyPose(tip).inverse() * bodyPose(object_bodies.at(object));
    mjtNum* e = model->eq_data + mjNEQDATA * eq;
    const Eigen::Quaterniond q(relative.rotation());
    e[0] = e[1] = e[2] = 0;  // anchor
    for (int k = 0; k < 3; ++k) e[3 + k] = relative.translation()[k];
    e[6] = q.w(), e[7] = q.x(), e[8] = q.y(), e[9] = q.z();
    e[10] = 1;  // torque scale
    model->eq_active[eq] = 1;
    setObjectGeoms(object, true);
  }
};

SimulatedWorld::SimulatedWorld(const RobotModel& robot, const robot::Scene& scene,
                               const std::vector<std::string>& free_objects,
                               const Eigen::VectorXd& start, const SimOptions& options)
    : state_(std::make_unique<State>(robot, options)) {
  State& s = *state_;
  s.xml = worldXml(robot, scene, free_objects, options);
  auto vfs = std::make_unique<mjVFS>();
  mj_defaultVFS(vfs.get());
  const char* file = "world.xml";
  if (mj_makeEmptyFileVFS(vfs.get(), file, static_cast<int>(s.xml.size())) != 0) {
    throw UsageError("simulation: MuJoCo's virtual file system is full");
  }
  std::memcpy(vfs->filedata[mj_findFileVFS(vfs.get(), file)], s.xml.data(), s.xml.size());
  char error[1024] = "";
  s.model = mj_loadXML(file, vfs.get(), error, sizeof error);
  mj_deleteVFS(vfs.get());
  if (s.model == nullptr) {
    throw InputError({scene.file}, std::string("MuJoCo refused the world written for ") +
                                       robot.name() + " in this scene: " + error);
  }
  s.data = mj_makeData(s.model);
  s.substeps = static_cast<int>(std::lround(1 / (options.control_rate_hz * options.timestep_s)));
  for (const robot::JointId j : robot.activeJoints()) {
    const int joint =
        s.id(mjOBJ_JOINT, "joint:" + robot.joints()[static_cast<std::size_t>(j)].name);
    s.joint_qpos.push_back(s.model->jnt_qposadr[joint]);
  }
  std::vector<int> index_of(robot.joints().size(), -1);
  for (std::size_t i = 0; i < robot.activeJoints().size(); ++i)
    index_of[static_cast<std::size_t>(robot.activeJoints()[i])] = static_cast<int>(i);
  for (const robot::Joint& j : robot.joints()) {
    if (j.type == JointType::kFixed) continue;
    const int dof = s.model->jnt_dofadr[s.id(mjOBJ_JOINT, "joint:" + j.name)];
    s.robot_dofs.push_back(dof);
    const auto self = static_cast<std::size_t>(&j - robot.joints().data());
    const int index = j.mimic ? index_of[static_cast<std::size_t>(j.mimic->joint)] : index_of[self];
    if (index >= 0) {
      s.dof_references.push_back({dof, index, j.mimic ? j.mimic->multiplier : 1.0});
    }
  }
  s.qacc_reference.assign(static_cast<std::size_t>(s.model->nv), 0);
  s.inertia_torque.assign(static_cast<std::size_t>(s.model->nv), 0);
  s.at_rest = ReferenceState(robot.dof());
  for (const robot::Link& link : robot.links())
    s.robot_bodies.insert(s.id(mjOBJ_BODY, "link:" + link.name));
  // the start: every joint (mimic ones from their leaders), the targets there
  robot::RobotData kinematics(robot);
  robot::forwardKinematics(robot, kinematics, start);
  for (const robot::Joint& j : robot.joints()) {
    if (j.type == JointType::kFixed) continue;
    const int joint = s.id(mjOBJ_JOINT, "joint:" + j.name);
    s.data->qpos[s.model->jnt_qposadr[joint]] = kinematics.joint_values[&j - robot.joints().data()];
  }
  for (int a = 0; a < s.model->nu; ++a) s.data->ctrl[a] = start[a];
  for (const robot::SceneObject& object : scene.objects) {
    if (!object.held_by && !contains(free_objects, object.name)) continue;
    s.object_bodies[object.name] = s.id(mjOBJ_BODY, "object:" + object.name);
    for (const robot::Manipulator& m : robot.manipulators()) {
      s.welds[{object.name, m.name}] = s.id(mjOBJ_EQUALITY, "weld:" + object.name + ":" + m.name);
    }
    if (!object.held_by) continue;
    const robot::Manipulator& holder = *robot.findManipulator(*object.held_by);
    const Eigen::Isometry3d pose = robot::tcpPose(robot, kinematics, holder) * object.grasp;
    const int adr = s.model->jnt_qposadr[s.model->body_jntadr[s.object_bodies[object.name]]];
    const Eigen::Quaterniond q(pose.rotation());
    for (int k = 0; k < 3; ++k) s.data->qpos[adr + k] = pose.translation()[k];
    s.data->qpos[adr + 3] = q.w(), s.data->qpos[adr + 4] = q.x();
    s.data->qpos[adr + 5] = q.y(), s.data->qpos[adr + 6] = q.z();
  }
  mj_forward(s.model, s.data);
  for (const robot::SceneObject& object : scene.objects) {
    if (!object.held_by) continue;
    s.grip(object.name, *object.held_by);
    if (!s.holds(object.name)) {  // (its closing is unknown: only a plan's arc closes a hand)
      throw InputError(
          {scene.file},
          fmt::format(
              "--grip fingers: {} does not grip {} at the start (no two links of {} touch it from "
              "opposite sides at its grasp); only a weld can hold it there (--grip weld)",
              *object.held_by, object.name, robot.name()));
    }
  }
  for (const robot::Sensor& sensor : robot.sensors()) {
    const int site = s.id(mjOBJ_SITE, "sensor:" + sensor.name);
    int force = -1, torque = -1;
    for (int k = 0; k < s.model->nsensor; ++k) {
      if (s.model->sensor_objid[k] != site) continue;
      (s.model->sensor_type[k] == mjSENS_FORCE ? force : torque) = s.model->sensor_adr[k];
    }
    State::SensorAddress address{force, torque, site, s.model->site_bodyid[site], {}};
    for (int b = 0; b < s.model->nbody; ++b) {
      for (int up = b; up > 0; up = s.model->body_parentid[up]) {
        if (up == address.body) {
          address.below.push_back(b);
          break;
        }
      }
    }
    s.sensors[sensor.name] = address;
  }
}

SimulatedWorld::~SimulatedWorld() = default;

double SimulatedWorld::time() const { return state_->data->time; }

void SimulatedWorld::track(const Eigen::VectorXd& target) {
  State& s = *state_;
  if (target.size() != s.robot.dof()) throw UsageError("track: a target of the wrong size");
  s.at_rest.q = target;
  track(s.at_rest);
}

void SimulatedWorld::track(const ReferenceState& reference) {
  State& s = *state_;
  const Eigen::Index dof = s.robot.dof();
  if (reference.q.size() != dof || reference.qd.size() != dof || reference.qdd.size() != dof) {
    throw UsageError("track: a reference of the wrong size");
  }
  for (int a = 0; a < s.model->nu; ++a) s.data->ctrl[a] = reference.q[a];
  s.findPayloads();
  s.squeeze();
  for (int k = 0; k < s.substeps; ++k) {
    // gravity and Coriolis compensated, the held objects' weight too (the payload model), as a
    // robot's controller does; then the reference's feed-forward
    for (const int dof_address : s.robot_dofs) {
      s.data->qfrc_applied[dof_address] = s.data->qfrc_bias[dof_address];
    }
    s.compensatePayloads();
    s.feedForward(reference);
    mj_step(s.model, s.data);
  }
  // mj_step leaves the poses of the configuration it stepped from; the readers (object poses
  // recorded beside the configuration, the sensor frame) want those of the new one
  mj_kinematics(s.model, s.data);
}

Eigen::VectorXd SimulatedWorld::configuration() const {
  const State& s = *state_;
  Eigen::VectorXd q(s.robot.dof());
  for (int i = 0; i < q.size(); ++i) q[i] = s.data->qpos[s.joint_qpos[static_cast<std::size_t>(i)]];
  return q;
}

Eigen::Isometry3d SimulatedWorld::objectPose(const std::string& object) const {
  const auto body = state_->object_bodies.find(object);
  if (body == state_->object_bodies.end()) {
    throw UsageError("objectPose: " + object + " is not a moving object of the world");
  }
  return state_->bodyPose(body->second);
}

Wrench SimulatedWorld::sensor(const std::string& name) {
  State& s = *state_;
  const auto found = s.sensors.find(name);
  if (found == s.sensors.end()) throw UsageError("sensor: no sensor " + name);
  const State::SensorAddress& a = found->second;
  // The site's rotation, and the weight and inertia of everything below the sensor.
  Eigen::Matrix3d R;
  for (int r = 0; r < 3; ++r)
    for (int c = 0; c < 3; ++c) R(r, c) = s.data->site_xmat[9 * a.site + 3 * r + c];
  // sum of m (a - g) over the links below, each at its centre (MuJoCo's accelerations carry
  // the gravity offset): what they need to follow their motion against gravity
  Eigen::Vector3d needed = Eigen::Vector3d::Zero();
  mjtNum acceleration[6];
  for (const int body : a.below) {
    mj_objectAcceleration(s.model, s.data, mjOBJ_BODY, body, acceleration, 0);
    needed += s.model->body_mass[body] *
              Eigen::Vector3d(acceleration[3], acceleration[4], acceleration[5]);
  }
  const Eigen::Vector3d carried = R.transpose() * needed;
  Wrench w;
  // MuJoCo gives the parent's force on the site's body; what the links below do not need to
  // carry their weight and follow their motion is the contact's, on the child side.
  w.force = carried - Eigen::Vector3d(s.data->sensordata + a.force);
  w.torque = -Eigen::Vector3d(s.data->sensordata + a.torque);
  for (int k = 0; k < 3; ++k) {
    w.force[k] = std::clamp(w.force[k] + s.options.force_noise[k] * s.rng.normal(),
                            -s.options.force_saturation, s.options.force_saturation);
    w.torque[k] = std::clamp(w.torque[k] + s.options.torque_noise[k] * s.rng.normal(),
                             -s.options.torque_saturation, s.options.torque_saturation);
  }
  return w;
}

void SimulatedWorld::attach(const std::string& object, const std::string& holder,
                            const Eigen::VectorXd& closing) {
  State& s = *state_;
  if (!s.welds.count({object, holder})) {
    throw UsageError("attach: " + object + " cannot be held by " + holder);
  }
  if (closing.size() != 0 && closing.size() != s.robot.dof()) {
    throw UsageError("attach: a closing of the wrong size");
  }
  if (s.holders.count(object)) detach(object);
  s.grip(object, holder);
  if (s.options.grip == Grip::kFingers && closing.size() != 0) {
    Eigen::VectorXd target(closing.size());
    for (Eigen::Index i = 0; i < target.size(); ++i) target[i] = s.data->ctrl[i];
    s.closings[object] = {closing, target};
  }
}

void SimulatedWorld::detach(const std::string& object) {
  State& s = *state_;
  const auto holder = s.holders.find(object);
  if (holder == s.holders.end()) return;
  s.model->eq_active[s.welds.at({object, holder->second})] = 0;
  s.holders.erase(holder);
  s.closings.erase(object);
  s.setObjectGeoms(object, false);
}

bool SimulatedWorld::touched(const std::string& object) const {
  if (!state_->object_bodies.count(object)) return false;
  return !state_->deepestRobotContacts(state_->object_bodies.at(object)).empty();
}

bool SimulatedWorld::gripped(const std::string& object) const {
  if (!state_->object_bodies.count(object)) return false;
  return state_->gripped(object);
}

bool SimulatedWorld::welded(const std::string& object) const {
  return state_->object_bodies.count(object) > 0 && state_->welded(object);
}

bool SimulatedWorld::held(const std::string& object) const {
  return state_->object_bodies.count(object) > 0 && state_->holds(object);
}

const std::string& SimulatedWorld::xml() const { return state_->xml; }

}  // namespace stratagem::execution
