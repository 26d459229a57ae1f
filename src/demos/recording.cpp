#include "stratagem/demos/recording.h"

#include <cctype>
#include <cmath>
#include <numbers>
#include <string_view>

#include "stratagem/core/error.h"
#include "stratagem/robot/frames.h"
#include "stratagem/robot/kinematics.h"

namespace stratagem::demos {
namespace {

/// Whether `name` is `letter` followed by one or more digits.
bool isChannelName(std::string_view name, char letter) {
  if (name.size() < 2 || name.front() != letter) return false;
  for (const char c : name.substr(1))
    if (!std::isdigit(static_cast<unsigned char>(c))) return false;
  return true;
}

Eigen::Vector3d normalVector(Rng& rng, double sigma) {
  const double x = rng.normal(), y = rng.normal(), z = rng.normal();
  return sigma * Eigen::Vector3d(x, y, z);
}

/// The pose with noise: a normal position error and a small random rotation.
learning::PoseSample noisyPose(const Eigen::Isometry3d& pose, const NoiseOptions& noise, Rng& rng) {
  learning::PoseSample sample;
  sample.position = pose.translation() + normalVector(rng, noise.position_m);
  const Eigen::Vector3d rotation = normalVector(rng, noise.angle_deg * std::numbers::pi / 180.0);
  const double angle = rotation.norm();
  const Eigen::Quaterniond error =
      angle > 0 ? Eigen::Quaterniond(Eigen::AngleAxisd(angle, rotation / angle))
                : Eigen::Quaterniond::Identity();
  sample.orientation = (error * Eigen::Quaterniond(pose.linear())).normalized();
  return sample;
}

Eigen::VectorXd noisyJoints(const Eigen::VectorXd& q, const std::vector<int>& indices, double sigma,
                            Rng& rng) {
  Eigen::VectorXd values(static_cast<Eigen::Index>(indices.size()));
  for (std::size_t j = 0; j < indices.size(); ++j)
    values[static_cast<Eigen::Index>(j)] = q[indices[j]] + sigma * rng.normal();
  return values;
}

}  // namespace

void checkNoiseOptions(const NoiseOptions& o) {
  for (const auto& [value, what] : {std::pair{o.position_m, "position noise"},
                                    {o.angle_deg, "angle noise"},
                                    {o.joint_rad, "joint noise"},
                                    {o.force_n, "force noise"}}) {
    if (!(value >= 0) || !std::isfinite(value))
      throw UsageError(std::string(what) + " must be a finite value >= 0");
  }
}

namespace {

/// The scenes of the worlds, or the scene alone when there are none.
std::vector<const robot::Scene*> worldScenes(const robot::Scene& scene,
                                             const std::vector<planning::PlanWorld>& worlds) {
  if (worlds.empty()) return {&scene};
  std::vector<const robot::Scene*> scenes;
  for (const auto& world : worlds) scenes.push_back(&world.scene);
  return scenes;
}

}  // namespace

learning::Demonstration recordDemonstration(const robot::RobotModel& robot,
                                            const robot::Scene& scene, const HumanMotion& motion,
                                            const NoiseOptions& noise, const std::string& name,
                                            Rng& rng,
                                            const std::vector<planning::PlanWorld>& worlds) {
  if (motion.times.size() < 2 || motion.configurations.size() != motion.times.size())
    throw UsageError("recordDemonstration: a motion needs two samples or more, one per time");
  checkNoiseOptions(noise);
  learning::Demonstration demo;
  demo.name = name;
  demo.times = motion.times;
  demo.scene = scene;
  demo.keyframes = motion.keyframes();
  // per world (the scene alone when none), every object's frame, and when the world begins
  std::vector<std::vector<robot::FrameRef>> object_frames;
  std::vector<double> world_begins;
  for (const robot::Scene* world : worldScenes(scene, worlds)) {
    object_frames.emplace_back();
    for (const auto& object : world->objects)
      object_frames.back().push_back(robot::objectFrame(robot, object));
  }
  for (const auto& world : worlds)
    world_begins.push_back(motion.node_times.at(world.segment.start().id));
  std::vector<const robot::Manipulator*> tcps;
  for (const auto& m : robot.manipulators())
    if (isChannelName(m.name, 'H')) tcps.push_back(&m);
  std::vector<const robot::Hand*> hands;
  for (const auto& hand : robot.hands())
    if (isChannelName(hand.name, 'G')) hands.push_back(&hand);
  std::vector<std::string> sensors;
  for (const auto& sensor : robot.sensors())
    if (isChannelName(sensor.name, 'F')) sensors.push_back(sensor.name);
  for (const auto& sensor : sensors) demo.sensor_frames[sensor] = "world";

  robot::RobotData data(robot);
  std::size_t world = 0;
  for (std::size_t i = 0; i < motion.configurations.size(); ++i) {
    const Eigen::VectorXd& q = motion.configurations[i];
    while (world + 1 < world_begins.size() && world_begins[world + 1] <= motion.times[i]) ++world;
    robot::forwardKinematics(robot, data, q);
    for (const auto* m : tcps)
      demo.poses[m->name].push_back(noisyPose(robot::tcpPose(robot, data, *m), noise, rng));
    for (std::size_t o = 0; o < scene.objects.size(); ++o) {
      demo.poses[scene.objects[o].name].push_back(
          noisyPose(robot::framePose(data, object_frames[world][o]), noise, rng));
    }
    for (const auto* hand : hands)
      demo.joints[hand->name].push_back(noisyJoints(q, hand->q_indices, noise.joint_rad, rng));
    for (const auto& sensor : sensors)
      demo.forces[sensor].push_back(normalVector(rng, noise.force_n));
  }
  return demo;
}

}  // namespace stratagem::demos
