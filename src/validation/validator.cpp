#include "stratagem/validation/validator.h"

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <limits>
#include <map>
#include <memory>
#include <sstream>
#include <utility>

#include "stratagem/constraints/domain_constraint.h"
#include "stratagem/core/error.h"
#include "stratagem/robot/collision.h"
#include "stratagem/robot/frames.h"
#include "stratagem/robot/kinematics.h"
#include "stratagem/validation/constraint_conversion.h"

namespace stratagem::validation {
namespace {

/// A constraint resolved for the check, with the names of the violation it gives.
struct CheckedConstraint {
  constraints::DomainConstraint constraint;  ///< resolved against robot and scene
  std::string what;                          ///< the constraint in short form
};

/// The constraints that hold over [from, to]: an arc, or a node (from == to).
struct Span {
  double from = 0;                         ///< seconds
  double to = 0;                           ///< seconds
  std::string where;                       ///< "arc A -> B" or "node N"
  std::vector<CheckedConstraint> checked;  ///< evaluated at every sample in the span
  std::vector<int> held;                   ///< configuration indices that hold still
  Eigen::VectorXd held_value;              ///< the configuration at `from` (`held` not empty)
};

bool isSensorQuantity(strategy::Quantity quantity) {
  return quantity == strategy::Quantity::kForce || quantity == strategy::Quantity::kTorque;
}

/// How far v lies outside `allowed` (0 inside).
double distanceOutside(const TimeUnion& allowed, double v) {
  double best = infinityOf<double>();
  for (const auto& interval : allowed.intervals())
    best = std::min(best, std::max({0.0, interval.lo - v, v - interval.hi}));
  return best;
}

double nodeTime(const Trajectory& trajectory, const std::string& id) {
  const auto it = trajectory.node_times.find(id);
  if (it == trajectory.node_times.end())
    throw InputError({}, "no time for node '" + id + "'", "node_times");
  return it->second;
}

Span makeSpan(double from, double to, std::string where,
              const std::vector<strategy::DomainConstraint>& constraints,
              const robot::RobotModel& robot, const robot::Scene& scene,
              std::vector<std::string>& skipped) {
  Span span{from, to, std::move(where), {}, {}, {}};
  for (const auto& c : constraints) {
    if (isSensorQuantity(c.quantity)) {
      skipped.push_back(span.where + ": " + strategy::toShortString(c));
      continue;
    }
    span.checked.push_back({constraints::DomainConstraint(robot, scene, toConstraintSpec(c)),
                            strategy::toShortString(c)});
  }
  return span;
}

/// The configuration indices that hold still on `arc`: none without `moving`, else every one
/// that no listed group moves. InputError at the arc (key "moving") for an unknown group.
std::vector<int> heldIndices(const strategy::Arc& arc, const robot::RobotModel& robot) {
  if (!arc.moving) return {};
  std::vector<bool> moves(robot.dof(), false);
  for (const std::string& group : *arc.moving) {
    const std::vector<int>* indices = robot.findGroup(group);
    if (indices == nullptr)
      throw InputError(arc.where,
                       strategy::nameOf(arc) +
                           " moves a group that is no manipulator or hand of robot '" +
                           robot.name() + "'",
                       "moving", group);
    for (const int i : *indices) moves[i] = true;
  }
  std::vector<int> held;
  for (int i = 0; i < robot.dof(); ++i)
    if (!moves[i]) held.push_back(i);
  return held;
}

std::vector<Span> makeSpans(const strategy::StrategyGraph& strategy, const robot::RobotModel& robot,
                            const robot::Scene& scene, const Trajectory& trajectory,
                            std::vector<std::string>& skipped) {
  std::vector<Span> spans;
  for (const auto& node : strategy.nodes) {
    const double t = nodeTime(trajectory, node.id);
    spans.push_back(
        makeSpan(t, t, strategy::nameOf(node), node.constraints, robot, scene, skipped));
  }
  for (const auto& arc : strategy.arcs) {
    Span span = makeSpan(nodeTime(trajectory, arc.from), nodeTime(trajectory, arc.to),
                         strategy::nameOf(arc), arc.constraints, robot, scene, skipped);
    span.held = heldIndices(arc, robot);
    if (!span.held.empty()) span.held_value = trajectory.at(span.from);
    spans.push_back(std::move(span));
  }
  return spans;
}

/// The world from time `from` on: the scene as the grasps and releases before left it, and the
/// strategy's nodes and arcs with their constraints resolved in it.
struct World {
  double from = 0;          ///< seconds
  robot::Scene scene;       ///< objects held and standing from `from` on
  std::vector<Span> spans;  ///< nodes then arcs, in the strategy's order
  std::string since;        ///< "" or the node whose grasps and releases began it
};

/// An arc that lets pairs touch, over its span.
struct ContactSpan {
  double from = 0;                              ///< seconds
  double to = 0;                                ///< seconds
  std::vector<robot::AllowedContact> contacts;  ///< its pairs with its depth
};

robot::SceneObject& sceneObject(robot::Scene& scene, const std::string& name) {
  return *std::find_if(scene.objects.begin(), scene.objects.end(),
                       [&](const robot::SceneObject& o) { return o.name == name; });
}

/// The world pose of manipulator `name`'s TCP at the link poses of `data`.
Eigen::Isometry3d tcpPose(const robot::RobotModel& robot, const robot::RobotData& data,
                          const std::string& name) {
  const robot::Manipulator& m = *robot.findManipulator(name);
  return data.link_poses[m.tip] * m.tcp;
}

/// `scene` after the releases and grasps of `node` with the robot at q.
robot::Scene sceneAfter(const robot::RobotModel& robot, robot::Scene scene,
                        const strategy::Node& node, const Eigen::VectorXd& q) {
  robot::RobotData data(robot);
  robot::forwardKinematics(robot, data, q);
  for (const auto& release : node.detach) {
    robot::SceneObject& object = sceneObject(scene, release.object);
    object.pose = tcpPose(robot, data, *object.held_by) * object.grasp;
    object.held_by.reset();
  }
  for (const auto& grasp : node.attach) {
    robot::SceneObject& object = sceneObject(scene, grasp.object);
    object.grasp = tcpPose(robot, data, grasp.to).inverse() * object.pose;
    object.held_by = grasp.to;
  }
  return scene;
}

/// The worlds in time order: the given scene from the start, and a new one at every node
/// time where some node grasps or releases (nodes at one time in the strategy's order).
std::vector<World> makeWorlds(const strategy::StrategyGraph& strategy,
                              const robot::RobotModel& robot, const robot::Scene& scene,
                              const Trajectory& trajectory, std::vector<std::string>& skipped) {
  std::vector<const strategy::Node*> events;
  for (const auto& node : strategy.nodes)
    if (!node.attach.empty() || !node.detach.empty()) events.push_back(&node);
  std::stable_sort(events.begin(), events.end(), [&](const auto* a, const auto* b) {
    return nodeTime(trajectory, a->id) < nodeTime(trajectory, b->id);
  });
  std::vector<World> worlds{{trajectory.points.front().t, scene, {}, ""}};
  for (const strategy::Node* node : events) {
    const double t = nodeTime(trajectory, node->id);
    worlds.push_back(
        {t, sceneAfter(robot, worlds.back().scene, *node, trajectory.at(t)), {}, node->id});
  }
  for (std::size_t k = 0; k < worlds.size(); ++k) {
    std::vector<std::string> ignored;
    worlds[k].spans =
        makeSpans(strategy, robot, worlds[k].scene, trajectory, k == 0 ? skipped : ignored);
  }
  return worlds;
}

std::vector<ContactSpan> makeContactSpans(const strategy::StrategyGraph& strategy,
                                          const Trajectory& trajectory) {
  std::vector<ContactSpan> spans;
  for (const auto& arc : strategy.arcs) {
    if (arc.allowed_contacts.empty()) continue;
    ContactSpan span{nodeTime(trajectory, arc.from), nodeTime(trajectory, arc.to), {}};
    for (const auto& pair : arc.allowed_contacts)
      span.contacts.push_back({pair.first, pair.second, arc.contact_depth});
    spans.push_back(std::move(span));
  }
  return spans;
}

/// InputError for grasps, releases or allowed contacts that name nothing of robot and scene,
/// or grasp a held object or release one not held.
void checkWorldNames(const strategy::StrategyGraph& strategy, const robot::RobotModel& robot,
                     const robot::Scene& scene) {
  strategy::GraspContext context;
  for (const auto& object : scene.objects)
    context.holder_at_start[object.name] = object.held_by.value_or("");
  for (const auto& m : robot.manipulators()) context.manipulators.push_back(m.name);
  strategy::checkGraspEvents(strategy, context);
  for (const auto& arc : strategy.arcs)
    for (const auto& pair : arc.allowed_contacts)
      for (const std::string* side : {&pair.first, &pair.second})
        if (!robot::namesContactSide(robot, scene, *side))
          throw InputError(pair.where, "no group, link or object of that name", "allowed_contacts",
                           *side);
}

/// Node times outside the trajectory, windows and durations, in the strategy's order.
std::optional<Violation> checkTimes(const strategy::StrategyGraph& strategy,
                                    const Trajectory& trajectory, double tolerance) {
  const TimeUnion defined(trajectory.points.front().t, trajectory.points.back().t);
  for (const auto& node : strategy.nodes) {
    const double t = nodeTime(trajectory, node.id);
    const double outside = distanceOutside(defined, t);
    if (outside > tolerance)
      return Violation{ViolationKind::kNodeTime, t, nameOf(node),
                       "time outside the trajectory " + defined.toString(), outside};
    const double late = node.window ? distanceOutside(*node.window, t) : 0.0;
    if (late > tolerance)
      return Violation{ViolationKind::kWindow, t, nameOf(node), "window " + node.window->toString(),
                       late};
  }
  for (const auto& arc : strategy.arcs) {
    const double t_to = nodeTime(trajectory, arc.to);
    const double d = t_to - nodeTime(trajectory, arc.from);
    const double outside = distanceOutside(arc.duration, d);
    if (outside > tolerance)
      return Violation{ViolationKind::kDuration, t_to, nameOf(arc),
                       "duration " + arc.duration.toString(), outside};
  }
  return std::nullopt;
}

/// Radius of a sphere about the shape's frame origin that holds the shape (meshes: a bound of
/// kMeshRadius metres per unit scale, as the model keeps no mesh extents).
double shapeRadius(const robot::CollisionShape& shape) {
  constexpr double kMeshRadius = 0.5;
  switch (shape.kind) {
    case robot::CollisionShape::Kind::kBox:
      return 0.5 * shape.size.norm();
    case robot::CollisionShape::Kind::kSphere:
      return shape.size.x();
    case robot::CollisionShape::Kind::kCylinder:
      return std::hypot(shape.size.x(), 0.5 * shape.size.y());
    case robot::CollisionShape::Kind::kMesh:
      return kMeshRadius * shape.mesh_scale.cwiseAbs().maxCoeff();
  }
  return 0;
}

/// Per link, how far from the link frame origin any of its shapes or held objects reaches.
std::vector<double> linkExtents(const robot::RobotModel& robot, const robot::Scene& scene) {
  std::vector<double> extent(robot.links().size(), 0.0);
  for (std::size_t l = 0; l < robot.links().size(); ++l) {
    for (const auto& shape : robot.links()[l].collisions) {
      extent[l] = std::max(extent[l], shape.origin.translation().norm() + shapeRadius(shape));
    }
  }
  for (const robot::SceneObject& object : scene.objects) {
    if (!object.held_by) continue;
    const robot::Manipulator* holder = robot.findManipulator(*object.held_by);
    if (holder == nullptr) continue;  // validateScene refuses it before any sample is checked
    const double reach =
        (holder->tcp * object.grasp).translation().norm() + shapeRadius(object.shape);
    extent[holder->tip] = std::max(extent[holder->tip], reach);
  }
  return extent;
}

}  // namespace

std::vector<double> motionReach(const robot::RobotModel& robot, const robot::Scene& scene) {
  // reach[l]: the farthest any geometry at or below link l lies from l's frame origin, by the
  // triangle inequality along the tree (links are ordered parents before children).
  std::vector<double> reach = linkExtents(robot, scene);
  for (std::size_t l = robot.links().size(); l-- > 1;) {
    const robot::Joint& joint = robot.joints()[robot.links()[l].parent_joint];
    reach[joint.parent] =
        std::max(reach[joint.parent], joint.origin.translation().norm() + reach[l]);
  }
  // A joint's axis passes through its child frame origin; a mimic joint moves `multiplier`
  // times as fast as the joint it follows.
  std::vector<double> per_index(robot.dof(), 0.0);
  for (const robot::Joint& joint : robot.joints()) {
    if (joint.type == robot::JointType::kFixed) continue;
    const double lever = joint.type == robot::JointType::kPrismatic ? 1.0 : reach[joint.child];
    const int index = joint.mimic ? robot.joints()[joint.mimic->joint].q_index : joint.q_index;
    const double rate = joint.mimic ? std::abs(joint.mimic->multiplier) : 1.0;
    per_index[index] += rate * lever;
  }
  return per_index;
}

namespace {

/// Steps of the segment from a to b so that no joint moves more than its step bound and no
/// point of the robot or of a held object more than max_cartesian_step_m (bounded through
/// `reach`, see motionReach).
int segmentSteps(const robot::RobotModel& robot, const std::vector<double>& reach,
                 const Eigen::VectorXd& a, const Eigen::VectorXd& b,
                 const ValidationOptions& options) {
  double steps = 1;
  double travel = 0;  // a bound on the Cartesian distance any point moves, metres
  for (int j = 0; j < robot.dof(); ++j) {
    const auto type = robot.joints()[robot.activeJoints()[j]].type;
    const double bound = type == robot::JointType::kPrismatic ? options.max_prismatic_step_m
                                                              : options.max_revolute_step_rad;
    steps = std::max(steps, std::ceil(std::abs(b[j] - a[j]) / bound));
    travel += reach[j] * std::abs(b[j] - a[j]);
  }
  return static_cast<int>(std::max(steps, std::ceil(travel / options.max_cartesian_step_m)));
}

/// Dense sample times over the trajectory with the node times added, sorted, without
/// duplicates closer than the tolerance.
std::vector<double> sampleTimes(const robot::RobotModel& robot, const std::vector<World>& worlds,
                                const Trajectory& trajectory, const ValidationOptions& options) {
  std::vector<double> reach(robot.dof(), 0.0);  // the largest over the worlds' held objects
  for (const World& world : worlds) {
    const std::vector<double> own = motionReach(robot, world.scene);
    for (int i = 0; i < robot.dof(); ++i) reach[i] = std::max(reach[i], own[i]);
  }
  std::vector<double> times;
  const auto& points = trajectory.points;
  for (std::size_t k = 0; k + 1 < points.size(); ++k) {
    const int n = segmentSteps(robot, reach, points[k].q, points[k + 1].q, options);
    for (int s = 0; s < n; ++s)
      times.push_back(points[k].t + (points[k + 1].t - points[k].t) * s / n);
  }
  times.push_back(points.back().t);
  for (const auto& span : worlds.front().spans)
    if (span.from == span.to) times.push_back(span.from);
  std::sort(times.begin(), times.end());
  const double tolerance = options.time_tolerance_s;
  times.erase(std::unique(times.begin(), times.end(),
                          [tolerance](double a, double b) { return b - a <= tolerance; }),
              times.end());
  return times;
}

/// The name of the active joint at configuration index i.
const std::string& jointName(const robot::RobotModel& robot, int i) {
  return robot.joints()[robot.activeJoints()[i]].name;
}

/// A length in millimetres for messages ("6 mm", "0.5 mm").
std::string millimetres(double metres) {
  std::ostringstream text;
  text << std::setprecision(3) << metres * 1000 << " mm";
  return text.str();
}

/// A collision model of one world with the contacts of some arcs allowed, and its buffers.
struct CollisionWorld {
  CollisionWorld(const robot::RobotModel& robot, const robot::Scene& scene,
                 const std::vector<robot::AllowedContact>& contacts)
      : model(robot, scene, contacts), data(model) {}
  robot::CollisionModel model;  ///< geometry and checked pairs
  robot::CollisionData data;    ///< per-query buffers
};

/// The check of one sample: limits, collisions, then per span containing it the held-still
/// joints and the constraints, in the world of the sample's time.
class SampleChecker {
 public:
  SampleChecker(const robot::RobotModel& robot, const std::vector<World>& worlds,
                const std::vector<ContactSpan>& contacts, const ValidationOptions& options)
      : robot_(robot),
        data_(robot),
        workspace_(robot),
        worlds_(worlds),
        contacts_(contacts),
        options_(options) {}

  /// The first violation at (t, q); previous is the sample before, or null at the first one.
  std::optional<Violation> check(double t, const Eigen::VectorXd& q,
                                 const Eigen::VectorXd* previous, double dt) {
    // With check_to_end every constraint is evaluated (its margin recorded) whatever fails.
    const bool to_end = options_.record_margins && options_.check_to_end;
    std::optional<Violation> first;
    const auto stop = [&](std::optional<Violation> v) {
      if (!first) first = std::move(v);
      return first.has_value() && !to_end;
    };
    if (stop(checkLimits(t, q))) return first;
    robot::forwardKinematics(robot_, data_, q);
    const std::size_t world = worldAt(t);
    if (stop(first ? std::nullopt : checkCollision(t, world))) return first;
    const constraints::EvaluationContext context{previous, previous ? dt : 0.0, {}};
    const double tolerance = options_.time_tolerance_s;
    for (const auto& span : worlds_[world].spans) {
      if (t < span.from - tolerance || t > span.to + tolerance) continue;
      if (stop(checkHeld(t, span, q))) return first;
      for (const auto& c : span.checked)
        if (stop(checkConstraint(t, span, c, context))) return first;
    }
    return first;
  }

 private:
  /// The world of time t: the last one begun at or before it.
  std::size_t worldAt(double t) const {
    std::size_t k = 0;
    while (k + 1 < worlds_.size() && worlds_[k + 1].from <= t + options_.time_tolerance_s) ++k;
    return k;
  }

  std::optional<Violation> checkLimits(double t, const Eigen::VectorXd& q) const {
    for (int j = 0; j < robot_.dof(); ++j) {
      const double over = std::max(robot_.lowerLimits()[j] - q[j], q[j] - robot_.upperLimits()[j]);
      if (over > options_.limit_tolerance)
        return Violation{ViolationKind::kJointLimit, t, "",
                         "joint limit of " + jointName(robot_, j), over};
    }
    return std::nullopt;
  }

  std::optional<Violation> checkHeld(double t, const Span& span, const Eigen::VectorXd& q) const {
    for (const int i : span.held) {
      const double deviation = std::abs(q[i] - span.held_value[i]);
      if (deviation > options_.hold_tolerance_rad)
        return Violation{ViolationKind::kHeldStill, t, span.where,
                         "joint " + jointName(robot_, i) + " held still", deviation};
    }
    return std::nullopt;
  }

  /// The collision model of `world` with the contacts of the arcs that cover t allowed.
  CollisionWorld& collisionAt(double t, std::size_t world) {
    const double tolerance = options_.time_tolerance_s;
    key_.first = world;
    key_.second.resize(contacts_.size());
    for (std::size_t k = 0; k < contacts_.size(); ++k) {
      key_.second[k] = t >= contacts_[k].from - tolerance && t <= contacts_[k].to + tolerance;
    }
    auto& slot = collision_[key_];
    if (!slot) {
      std::vector<robot::AllowedContact> allowed;
      for (std::size_t k = 0; k < contacts_.size(); ++k) {
        if (key_.second[k]) {
          allowed.insert(allowed.end(), contacts_[k].contacts.begin(), contacts_[k].contacts.end());
        }
      }
      slot = std::make_unique<CollisionWorld>(robot_, worlds_[world].scene, allowed);
    }
    return *slot;
  }

  std::optional<Violation> checkCollision(double t, std::size_t world) {
    CollisionWorld& collision = collisionAt(t, world);
    if (!robot::inCollision(collision.model, collision.data, data_)) return std::nullopt;
    const robot::CollisionReport report =
        robot::checkCollisions(collision.model, collision.data, data_);
    // the first pair deeper than the tolerance (with none, the first pair)
    const auto* deepest = &report.colliding.front();
    double depth =
        robot::penetrationDepth(collision.model, collision.data, data_, deepest->a, deepest->b);
    if (options_.collision_tolerance > 0) {
      double worst = -1;
      for (const auto& candidate : report.colliding) {
        const double d = robot::penetrationDepth(collision.model, collision.data, data_,
                                                 candidate.a, candidate.b) -
                         std::max(0.0, collision.model.allowedDepth(candidate.a, candidate.b));
        if (d > worst) worst = d, deepest = &candidate;
      }
      if (worst <= options_.collision_tolerance) return std::nullopt;
      depth =
          robot::penetrationDepth(collision.model, collision.data, data_, deepest->a, deepest->b);
    }
    const auto& pair = *deepest;
    const double allowed = collision.model.allowedDepth(pair.a, pair.b);
    return Violation{
        ViolationKind::kCollision, t, "",
        "collision " + pair.name_a + " <-> " + pair.name_b +
            (allowed >= 0 ? " (deeper than the " + millimetres(allowed) + " allowed)" : ""),
        depth};
  }

  std::optional<Violation> checkConstraint(double t, const Span& span, const CheckedConstraint& c,
                                           const constraints::EvaluationContext& context) {
    Eigen::VectorXd value(c.constraint.dimension());
    Eigen::VectorXd error(c.constraint.errorDimension());
    const bool holds = c.constraint.evaluate(robot_, data_, context, workspace_, value, error);
    if (options_.record_margins) recordMargin(t, span, c, value);
    if (holds || error.norm() <= options_.constraint_tolerance) return std::nullopt;
    return Violation{ViolationKind::kConstraint, t, span.where, c.what, error.norm()};
  }

  /// Adds the margin of `c` at t to its series (one per span and constraint, whatever the world).
  void recordMargin(double t, const Span& span, const CheckedConstraint& c,
                    const Eigen::VectorXd& value) {
    const auto key = std::make_pair(span.where, c.what);
    auto [it, added] = margin_index_.try_emplace(key, margins_.size());
    if (added) margins_.push_back({span.where, c.what, {}, {}});
    ConstraintMargin& series = margins_[it->second];
    series.times.push_back(t);
    series.values.push_back(c.constraint.region().margin(value));
  }

 public:
  /// The margins recorded (ValidationOptions::record_margins), in the order first met.
  std::vector<ConstraintMargin> takeMargins() { return std::move(margins_); }

 private:
  const robot::RobotModel& robot_;
  robot::RobotData data_;
  constraints::ConstraintWorkspace workspace_;
  std::vector<ConstraintMargin> margins_;
  std::map<std::pair<std::string, std::string>, std::size_t> margin_index_;
  const std::vector<World>& worlds_;
  const std::vector<ContactSpan>& contacts_;
  ValidationOptions options_;
  /// By world and which contact spans are active.
  std::map<std::pair<std::size_t, std::vector<bool>>, std::unique_ptr<CollisionWorld>> collision_;
  std::pair<std::size_t, std::vector<bool>> key_;  ///< the key of the last sample (a buffer)
};

/// The first recorded object pose (TrajectoryPoint::objects) that differs from the one the
/// worlds derive from the trajectory: a released object that moves, a held one that moves in
/// its holder's grasp, or an object recorded that the scene lacks.
std::optional<Violation> checkObjectPoses(const robot::RobotModel& robot,
                                          const std::vector<World>& worlds,
                                          const Trajectory& trajectory,
                                          const ValidationOptions& options) {
  robot::RobotData data(robot);
  std::size_t k = 0;
  for (const TrajectoryPoint& point : trajectory.points) {
    if (point.objects.empty()) continue;
    while (k + 1 < worlds.size() && worlds[k + 1].from <= point.t + options.time_tolerance_s) ++k;
    robot::forwardKinematics(robot, data, point.q);
    for (const auto& [name, recorded] : point.objects) {
      const robot::SceneObject* object = worlds[k].scene.findObject(name);
      if (object == nullptr)
        return Violation{ViolationKind::kObjectPose, point.t, "", "object " + name + " recorded",
                         0.0};
      const Eigen::Isometry3d derived = robot::framePose(data, robot::objectFrame(robot, *object));
      const double moved =
          (derived.translation() - recorded.translation()).norm() +
          Eigen::AngleAxisd(derived.linear().transpose() * recorded.linear()).angle();
      if (moved <= options.object_pose_tolerance) continue;
      const std::string since = worlds[k].since.empty() ? "" : " since node " + worlds[k].since;
      const std::string what = object->held_by
                                   ? name + " moved in the grasp of " + *object->held_by + since
                                   : name + " moved while standing" + since;
      return Violation{ViolationKind::kObjectPose, point.t, "", what, moved};
    }
  }
  return std::nullopt;
}

/// The velocity limits of the trajectory's segments, checked in time order.
class VelocityChecker {
 public:
  VelocityChecker(const robot::RobotModel& robot, const Trajectory& trajectory,
                  const ValidationOptions& options)
      : robot_(robot), points_(trajectory.points), options_(options) {}

  /// The first violation among the segments not checked yet that start at or before t.
  std::optional<Violation> checkUpTo(double t) {
    for (; next_ + 1 < points_.size() && points_[next_].t <= t + options_.time_tolerance_s; ++next_)
      if (auto v = checkSegment(points_[next_], points_[next_ + 1])) return v;
    return std::nullopt;
  }

 private:
  std::optional<Violation> checkSegment(const TrajectoryPoint& a, const TrajectoryPoint& b) const {
    const double dt = b.t - a.t;
    for (int i = 0; i < robot_.dof(); ++i) {
      const double limit = robot_.velocityLimits()[i];
      if (!std::isfinite(limit) || limit <= 0) continue;
      const double speed = std::abs(b.q[i] - a.q[i]) / dt;
      if (speed > limit * (1 + options_.velocity_tolerance))
        return Violation{ViolationKind::kVelocityLimit, a.t, "",
                         "velocity limit of " + jointName(robot_, i), speed - limit};
    }
    return std::nullopt;
  }

  const robot::RobotModel& robot_;
  const std::vector<TrajectoryPoint>& points_;
  ValidationOptions options_;
  std::size_t next_ = 0;  ///< the first segment not checked yet
};

}  // namespace

std::string toString(ViolationKind kind) {
  switch (kind) {
    case ViolationKind::kNodeTime:
      return "node_time";
    case ViolationKind::kWindow:
      return "window";
    case ViolationKind::kDuration:
      return "duration";
    case ViolationKind::kJointLimit:
      return "joint_limit";
    case ViolationKind::kCollision:
      return "collision";
    case ViolationKind::kConstraint:
      return "constraint";
    case ViolationKind::kHeldStill:
      return "held_still";
    case ViolationKind::kVelocityLimit:
      return "velocity_limit";
    case ViolationKind::kObjectPose:
      return "object_pose";
  }
  return "unknown";
}

double ConstraintMargin::minimum() const {
  return values.empty() ? std::numeric_limits<double>::infinity()
                        : *std::min_element(values.begin(), values.end());
}

double ConstraintMargin::timeOfMinimum() const {
  if (values.empty()) return 0;
  return times[static_cast<std::size_t>(std::min_element(values.begin(), values.end()) -
                                        values.begin())];
}

ValidationReport validate(const strategy::StrategyGraph& strategy, const robot::RobotModel& robot,
                          const robot::Scene& scene, const Trajectory& trajectory,
                          const ValidationOptions& options) {
  if (strategy.hasSubStrategies()) throw UsageError("validate needs an expanded strategy");
  if (trajectory.points.empty()) throw UsageError("validate needs a trajectory with points");
  ValidationReport report;
  if (strategy.changesWorld()) checkWorldNames(strategy, robot, scene);
  const std::vector<World> worlds = makeWorlds(strategy, robot, scene, trajectory, report.skipped);
  const std::vector<ContactSpan> contacts = makeContactSpans(strategy, trajectory);
  report.violation = checkTimes(strategy, trajectory, options.time_tolerance_s);
  if (!report.violation) report.violation = checkObjectPoses(robot, worlds, trajectory, options);
  const bool to_end = options.record_margins && options.check_to_end;
  if (report.violation && !to_end) return report;
  SampleChecker checker(robot, worlds, contacts, options);
  VelocityChecker velocities(robot, trajectory, options);
  Eigen::VectorXd previous;
  double previous_t = 0;
  for (const double t : sampleTimes(robot, worlds, trajectory, options)) {
    const Eigen::VectorXd q = trajectory.at(t);
    std::optional<Violation> violation =
        checker.check(t, q, report.samples > 0 ? &previous : nullptr, t - previous_t);
    ++report.samples;
    if (!violation) violation = velocities.checkUpTo(t);
    if (!report.violation) report.violation = violation;
    if (report.violation && !to_end) break;
    previous = q;
    previous_t = t;
  }
  report.margins = checker.takeMargins();
  return report;
}

}  // namespace stratagem::validation
