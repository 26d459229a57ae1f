#include "stratagem/learning/constrained_values.h"

#include <algorithm>

#include "stratagem/core/error.h"
#include "stratagem/core/pose.h"

namespace stratagem::learning {
namespace {

[[noreturn]] void refuse(const Demonstration& demo, const std::string& problem,
                         std::string_view key, std::string_view value) {
  throw InputError(SourceLocation{demo.name, 0, 0}, problem, std::string(key), std::string(value));
}

Eigen::Isometry3d isometryOf(const PoseSample& sample) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = sample.orientation.toRotationMatrix();
  pose.translation() = sample.position;
  return pose;
}

bool isHandTcp(std::string_view name) {
  return name.size() > 1 && name.front() == 'H' &&
         std::all_of(name.begin() + 1, name.end(), [](char c) { return c >= '0' && c <= '9'; });
}

/// The world pose of a scene object at sample i (its channels, its holder's, or its fixed pose).
Eigen::Isometry3d objectPose(const Demonstration& demo, const robot::SceneObject& object,
                             std::size_t i) {
  if (const auto own = demo.poses.find(object.name); own != demo.poses.end()) {
    return isometryOf(own->second[i]);
  }
  if (object.held_by) {
    const auto holder = demo.poses.find(*object.held_by);
    if (holder == demo.poses.end()) {
      refuse(demo, "a held object's holder has no pose channels", "held_by", *object.held_by);
    }
    return isometryOf(holder->second[i]) * object.grasp;
  }
  return object.pose;
}

/// The quantity's value of a pose entity with world pose `pose`, in a frame with world pose
/// `frame`; velocity takes the entity's world velocity `velocity`.
Eigen::Vector3d poseValue(Quantity quantity, const Eigen::Isometry3d& pose,
                          const Eigen::Isometry3d& frame, const Eigen::Vector3d& velocity) {
  const Eigen::Matrix3d to_frame = frame.linear().transpose();
  switch (quantity) {
    case Quantity::kPosition:
      return to_frame * (pose.translation() - frame.translation());
    case Quantity::kOrientation:
      return rpyFromRotation(to_frame * pose.linear());
    case Quantity::kAxisX:
      return to_frame * pose.linear().col(0);
    case Quantity::kAxisY:
      return to_frame * pose.linear().col(1);
    case Quantity::kAxisZ:
      return to_frame * pose.linear().col(2);
    case Quantity::kVelocity:
      return to_frame * velocity;
    default:
      throw UsageError("poseValue: not a quantity of a pose");
  }
}

/// The entity's origin at time t: linear interpolation between the samples around it.
Eigen::Vector3d originAt(const Demonstration& demo, std::string_view entity, double t) {
  const std::vector<double>& times = demo.times;
  if (t <= times.front()) return framePose(demo, entity, 0).translation();
  if (t >= times.back()) return framePose(demo, entity, times.size() - 1).translation();
  const auto next = std::upper_bound(times.begin(), times.end(), t);
  const auto i = static_cast<std::size_t>(next - times.begin()) - 1;
  const double u = (t - times[i]) / (times[i + 1] - times[i]);
  const Eigen::Vector3d a = framePose(demo, entity, i).translation();
  const Eigen::Vector3d b = framePose(demo, entity, i + 1).translation();
  return a + u * (b - a);
}

/// The windowed world velocity of the entity's origin at sample i.
Eigen::Vector3d worldVelocity(const Demonstration& demo, std::string_view entity, std::size_t i,
                              double h) {
  const double t0 = std::max(demo.times[i] - h, demo.times.front());
  const double t1 = std::min(demo.times[i] + h, demo.times.back());
  return (originAt(demo, entity, t1) - originAt(demo, entity, t0)) / (t1 - t0);
}

std::vector<Eigen::VectorXd> poseValues(const Demonstration& demo, const CandidateObject& candidate,
                                        std::string_view frame, std::size_t first, std::size_t last,
                                        double h) {
  if (!hasFrame(demo, candidate.object) || candidate.object == "world") {
    refuse(demo, "no object, feature or hand TCP of this name in the demonstration", "object",
           candidate.object);
  }
  std::vector<Eigen::VectorXd> values;
  values.reserve(last - first + 1);
  for (std::size_t i = first; i <= last; ++i) {
    const Eigen::Vector3d velocity = candidate.quantity == Quantity::kVelocity
                                         ? worldVelocity(demo, candidate.object, i, h)
                                         : Eigen::Vector3d::Zero();
    values.emplace_back(poseValue(candidate.quantity, framePose(demo, candidate.object, i),
                                  framePose(demo, frame, i), velocity));
  }
  return values;
}

std::vector<Eigen::VectorXd> jointValues(const Demonstration& demo,
                                         const CandidateObject& candidate, std::string_view frame,
                                         std::size_t first, std::size_t last) {
  const auto hand = demo.joints.find(candidate.object);
  if (hand == demo.joints.end()) {
    refuse(demo, "joints are recorded for hands G<n>, not for this", "object", candidate.object);
  }
  if (frame != "world") refuse(demo, "joints have no reference frame", "frame", frame);
  return {hand->second.begin() + static_cast<std::ptrdiff_t>(first),
          hand->second.begin() + static_cast<std::ptrdiff_t>(last) + 1};
}

std::vector<Eigen::VectorXd> forceValues(const Demonstration& demo,
                                         const CandidateObject& candidate, std::string_view frame,
                                         std::size_t first, std::size_t last) {
  const auto sensor = demo.forces.find(candidate.object);
  if (sensor == demo.forces.end()) {
    refuse(demo, "forces are recorded for sensors F<n>, not for this", "object", candidate.object);
  }
  const std::string& sensor_frame = demo.sensor_frames.at(candidate.object);
  std::vector<Eigen::VectorXd> values;
  values.reserve(last - first + 1);
  for (std::size_t i = first; i <= last; ++i) {
    const Eigen::Matrix3d to_frame = framePose(demo, frame, i).linear().transpose();
    values.emplace_back(to_frame * framePose(demo, sensor_frame, i).linear() * sensor->second[i]);
  }
  return values;
}

}  // namespace

std::vector<std::string> poseEntities(const Demonstration& demo) {
  std::vector<std::string> entities;
  for (const robot::SceneObject& object : demo.scene.objects) {
    entities.push_back(object.name);
    for (const auto& [feature, offset] : object.features) {
      entities.push_back(object.name + "." + feature);
    }
  }
  for (const auto& [entity, series] : demo.poses) {
    if (isHandTcp(entity) && !demo.scene.findObject(entity)) entities.push_back(entity);
  }
  return entities;
}

bool hasFrame(const Demonstration& demo, std::string_view frame) {
  if (frame == "world") return true;
  const std::vector<std::string> entities = poseEntities(demo);
  return std::find(entities.begin(), entities.end(), frame) != entities.end();
}

std::string rigidBodyOf(const Demonstration& demo, std::string_view entity) {
  const std::string_view object_name = entity.substr(0, entity.find('.'));
  const robot::SceneObject* object = demo.scene.findObject(object_name);
  if (!object) return std::string(entity);
  return object->held_by ? *object->held_by : object->name;
}

Eigen::Isometry3d framePose(const Demonstration& demo, std::string_view entity, std::size_t i) {
  if (i >= demo.times.size()) throw UsageError("framePose: sample out of range");
  if (entity == "world") return Eigen::Isometry3d::Identity();
  const std::size_t dot = entity.find('.');
  const robot::SceneObject* object = demo.scene.findObject(entity.substr(0, dot));
  if (object) {
    const Eigen::Isometry3d pose = objectPose(demo, *object, i);
    if (dot == std::string_view::npos) return pose;
    const auto feature = object->features.find(std::string(entity.substr(dot + 1)));
    if (feature != object->features.end()) return pose * feature->second;
  } else if (isHandTcp(entity)) {
    if (const auto hand = demo.poses.find(std::string(entity)); hand != demo.poses.end()) {
      return isometryOf(hand->second[i]);
    }
  }
  refuse(demo, "no world, object, feature or hand TCP of this name in the demonstration", "frame",
         entity);
}

std::vector<Eigen::VectorXd> constrainedValues(const Demonstration& demo,
                                               const CandidateObject& candidate,
                                               std::string_view frame, std::size_t first,
                                               std::size_t last,
                                               const ConstrainedValueOptions& options) {
  if (first > last || last >= demo.times.size()) {
    throw UsageError("constrainedValues: samples out of range");
  }
  if (!(options.half_window_seconds > 0)) {
    throw UsageError("constrainedValues: half_window_seconds must be > 0");
  }
  if (!hasFrame(demo, frame)) {
    refuse(demo, "no world, object, feature or hand TCP of this name in the demonstration", "frame",
           frame);
  }
  switch (candidate.quantity) {
    case Quantity::kJoints:
      return jointValues(demo, candidate, frame, first, last);
    case Quantity::kForce:
      return forceValues(demo, candidate, frame, first, last);
    case Quantity::kTorque:
      refuse(demo, "demonstrations record no torques", "quantity", "torque");
    default:
      return poseValues(demo, candidate, frame, first, last, options.half_window_seconds);
  }
}

}  // namespace stratagem::learning
