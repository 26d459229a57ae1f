#pragma once
/// @file The simulated world: MuJoCo's model written from our own RobotModel and Scene (not
/// MuJoCo's URDF import): one body per link with the URDF's inertial, joints with their limits,
/// mimic joints as joint equalities, per-joint position actuators with gravity compensation,
/// the scene's fixed objects as static geoms, the objects that may move as free bodies, grasps
/// as weld equalities switched on and off, and every force-torque sensor as a site with MuJoCo
/// force and torque sensors. MuJoCo appears in this module only (DESIGN.md).
///
/// Contacts: the robot's geoms touch the objects but not each other (the planner keeps the
/// robot clear of itself); a welded object touches the world and other objects but not the
/// robot (the weld holds it). With the fingers grip (SimOptions::grip) no weld is switched on:
/// a grasped object keeps touching the hand's links, and the contacts' friction holds it.
/// Force-torque sensors report, in the sensor frame, the force on the links below the sensor that
/// is not their own: what the sensor carries less their weight and their inertia (m a of their
/// centre of mass, by finite differences over control steps), so at rest or in free motion they
/// read zero (plus noise), and a hand pressed down on a block reads the block's reaction, upwards;
/// an object welded to the hand weighs on it. Torques are the child side's on the parent side,
/// uncompensated.

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "stratagem/constraints/domain_constraint.h"
#include "stratagem/core/rng.h"
#include "stratagem/execution/reference_trajectory.h"
#include "stratagem/robot/robot_model.h"
#include "stratagem/robot/scene.h"

namespace stratagem::execution {

/// How a grasp holds its object in the simulation.
enum class Grip {
  /// A weld equality at the grasp pose, switched on at an attach and off at a detach.
  kWeld,
  /// The fingers' contacts with friction alone: no weld is switched at an attach or a detach;
  /// the fingers close as planned, squeeze from the attach on (SimulatedWorld::attach) and
  /// open as planned after the detach. Every geom then has the contact parameters of
  /// gripContactXml(); an object held from the start must be gripped there already.
  kFingers,
};

/// "weld" or "fingers".
std::string gripName(Grip grip);

/// The grip named `name` ("weld" or "fingers"); UsageError naming `option` and the value else.
Grip gripNamed(const std::string& name, const std::string& option);

/// How the world is simulated.
struct SimOptions {
  double timestep_s = 0.002;     ///< MuJoCo's time step
  double control_rate_hz = 500;  ///< the controller's rate (a whole number of steps)
  /// Natural frequency of every joint's position loop, Hz: kp = I (2 pi f)^2 from the joint's
  /// effective inertia I at the start configuration (RobotModel link inertials), critically
  /// damped; a robot setup's `sim: {gains: {JOINT: kp}}` overrides kp.
  double servo_hz = 8;
  /// Density of the free objects, kg/m^3 (their mass is density x shape volume).
  double object_density = 700;
  /// Force sensor noise (standard deviation, N, per axis of the sensor frame) and torque noise
  /// (N m): a Robotiq FT 300's, as dm_robotics models it.
  Eigen::Vector3d force_noise{1.2, 1.2, 0.5};
  Eigen::Vector3d torque_noise{0.02, 0.02, 0.01};
  double force_saturation = 300;  ///< N, per axis
  double torque_saturation = 30;  ///< N m, per axis
  std::uint64_t seed = 1;         ///< of the sensor noise
  Grip grip = Grip::kWeld;        ///< how grasps hold their objects
  /// The fingers grip's squeeze, N m: after an attach the grasp's closing joints close on with
  /// this torque until they stall on the object, and then hold (SimulatedWorld::attach). 1 N m
  /// is about 10 N at the tip of a BarrettHand-sized finger (0.1 m from its inner joint).
  double grip_torque = 1;
};

/// Throws UsageError naming the option when one is out of range.
void checkSimOptions(const SimOptions& options);

/// The MJCF text of the robot in the scene. `free_objects` names the objects that may move (the
/// strategy grasps or releases them; held ones always are); the others are static.
std::string worldXml(const robot::RobotModel& robot, const robot::Scene& scene,
                     const std::vector<std::string>& free_objects, const SimOptions& options);

/// A force and torque reading, in the sensor's frame (the constraints module's type).
using Wrench = constraints::Wrench;

/// The MJCF contact settings of the fingers grip (the geom defaults and solver options; "" for
/// the weld, which keeps MuJoCo's defaults). See the definition for the values and sources.
std::string gripContactXml(Grip grip);

/// The simulation of one robot in one world. Not copyable.
class SimulatedWorld {
 public:
  /// Builds the world (worldXml) with the robot at `start` and the held objects at their
  /// grasps (welded; with the fingers grip they must be gripped there: InputError naming the
  /// object and its holder when they are not); throws InputError for a model MuJoCo refuses
  /// (its message).
  SimulatedWorld(const robot::RobotModel& robot, const robot::Scene& scene,
                 const std::vector<std::string>& free_objects, const Eigen::VectorXd& start,
                 const SimOptions& options);
  ~SimulatedWorld();
  SimulatedWorld(const SimulatedWorld&) = delete;
  SimulatedWorld& operator=(const SimulatedWorld&) = delete;

  /// Seconds simulated.
  double time() const;
  /// Tracks `target` (a configuration) for one control period, at rest: the servo pulls to
  /// it and damps the joints' velocity.
  void track(const Eigen::VectorXd& target);
  /// Tracks a moving reference for one control period with feed-forward: the servo pulls to
  /// `reference.q`, its damping acts on the velocity error (reference.qd - qd), and the model's
  /// inertia torque for the reference's acceleration, M(q) qdd (MuJoCo's mass matrix, armature
  /// and the held objects' mass and inertia included), is added to the gravity, Coriolis and
  /// payload compensation. The gains stay as soft as they are: contact meets only the servo.
  void track(const ReferenceState& reference);
  /// The robot's configuration now (the active joints, in RobotModel order).
  Eigen::VectorXd configuration() const;
  /// The world pose of an object now.
  Eigen::Isometry3d objectPose(const std::string& object) const;
  /// The reading of a force-torque sensor now (noise and saturation included).
  Wrench sensor(const std::string& name);
  /// Makes `holder` the holder of `object`: welds it to the manipulator's tip at their
  /// relative pose now (the weld grip). With the fingers grip nothing is switched: the contacts
  /// hold it, and the joints of `closing` (per configuration index the direction the hand
  /// closed in to make the grasp, +1 or -1; 0 and an empty vector: none) squeeze it: their
  /// servo targets lead them by grip_torque / kp in that direction and never go back until the
  /// detach (a finger closes until it stalls on the object, and is not backdrivable).
  void attach(const std::string& object, const std::string& holder,
              const Eigen::VectorXd& closing = {});
  /// Frees `object` (the weld off; with the fingers grip the squeeze ends: the fingers follow
  /// the plan's targets again, and open).
  void detach(const std::string& object);
  /// Whether some link of the robot touches `object` now (a contact within 1 mm).
  bool touched(const std::string& object) const;
  /// Whether some links of the robot touch `object` from opposite sides now (contacts within
  /// 1 mm whose normals are more than 120 degrees apart): what a grip needs.
  bool gripped(const std::string& object) const;
  /// Whether a weld holds `object` now.
  bool welded(const std::string& object) const;
  /// Whether `object` is held now: welded to its holder (the weld grip), or attached and
  /// gripped (the fingers grip).
  bool held(const std::string& object) const;
  /// The MJCF text it was built from.
  const std::string& xml() const;

 private:
  struct State;
  std::unique_ptr<State> state_;
};

}  // namespace stratagem::execution
