#include "stratagem/robot/collision.h"

#include <fcl/broadphase/broadphase_dynamic_AABB_tree.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>

#include <algorithm>
#include <functional>
#include <limits>
#include <mutex>

#include "collision_geometry.h"
#include "stratagem/core/error.h"
#include "stratagem/robot/frames.h"

namespace stratagem::robot {

struct CollisionModel::Impl {
  /// One FCL geometry of a body, fixed in the frame of the link the body moves with.
  struct Placed {
    detail::GeometryPtr geometry;  ///< shared by every CollisionData
    Eigen::Isometry3d offset;      ///< geometry frame in the link (or world) frame
    LinkId link;                   ///< -1: fixed in the world
    BodyId body;                   ///< the body it belongs to
    detail::LocalBounds bounds;    ///< for tight world AABBs
  };

  std::vector<CollisionBody> bodies;
  std::vector<Placed> geometries;     ///< grouped by body, in body order
  std::vector<int> first_geometry;    ///< per body, its first geometry; one extra at the end
  std::vector<char> checked;          ///< bodies x bodies: whether the pair is checked
  std::vector<double> allowed_depth;  ///< bodies x bodies: allowed depth, negative: none
  int checked_pairs = 0;
  std::size_t link_count = 0;
  /// FCL's CollisionObject constructor rewrites the geometry's local AABB: serialise it.
  mutable std::mutex construction;

  bool isChecked(BodyId a, BodyId b) const { return checked[a * bodies.size() + b] != 0; }
  double allowedDepth(BodyId a, BodyId b) const { return allowed_depth[a * bodies.size() + b]; }
};

struct CollisionData::Impl {
  const CollisionModel::Impl* model = nullptr;
  std::vector<std::unique_ptr<detail::PlacedObject>> objects;  ///< per geometry
  std::vector<BodyId> body_of;  ///< per geometry (the objects' user data point here)
  std::vector<int> moving;      ///< geometries that move with a link
  fcl::DynamicAABBTreeCollisionManagerd moving_tree;
  fcl::DynamicAABBTreeCollisionManagerd fixed_tree;
  fcl::CollisionRequestd collision_request;
  fcl::CollisionResultd collision_result;
  fcl::CollisionRequestd depth_request;  ///< with contacts, for pairs allowed to touch
  fcl::DistanceRequestd distance_request;
  fcl::DistanceResultd distance_result;
};

namespace {

using Model = CollisionModel::Impl;
using Data = CollisionData::Impl;
constexpr double kInf = std::numeric_limits<double>::infinity();

// ---- building the model -----------------------------------------------------------------

void addBody(Model& model, CollisionBody body, const std::vector<CollisionShape>& shapes,
             const Eigen::Isometry3d& offset, detail::GeometryFactory& factory) {
  const auto id = static_cast<BodyId>(model.bodies.size());
  body.shape_count = static_cast<int>(shapes.size());
  for (const CollisionShape& shape : shapes) {
    detail::GeometryPtr geometry = factory.make(shape);
    const detail::LocalBounds bounds = detail::localBounds(shape, *geometry);
    model.geometries.push_back({std::move(geometry), offset * shape.origin, body.link, id, bounds});
  }
  model.bodies.push_back(std::move(body));
  model.first_geometry.push_back(static_cast<int>(model.geometries.size()));
}

void addLinks(Model& model, const RobotModel& robot, detail::GeometryFactory& factory) {
  for (LinkId id = 0; id < static_cast<LinkId>(robot.links().size()); ++id) {
    const Link& link = robot.links()[id];
    if (link.collisions.empty()) continue;
    CollisionBody body;
    body.name = link.name;
    body.link = id;
    addBody(model, std::move(body), link.collisions, Eigen::Isometry3d::Identity(), factory);
  }
}

int manipulatorIndex(const RobotModel& robot, const std::string& name) {
  const auto& all = robot.manipulators();
  const auto it =
      std::find_if(all.begin(), all.end(), [&](const Manipulator& m) { return m.name == name; });
  return static_cast<int>(it - all.begin());
}

void addObjects(Model& model, const RobotModel& robot, const Scene& scene,
                detail::GeometryFactory& factory) {
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const SceneObject& object = scene.objects[i];
    const FrameRef frame = objectFrame(robot, object);
    CollisionBody body;
    body.name = object.name;
    body.kind =
        object.held_by ? CollisionBody::Kind::kHeldObject : CollisionBody::Kind::kFixedObject;
    body.link = frame.link;
    body.object = static_cast<int>(i);
    if (object.held_by) body.holder = manipulatorIndex(robot, *object.held_by);
    addBody(model, std::move(body), {object.shape}, frame.offset, factory);
  }
}

/// The links a held object is not checked against: the subtree rooted at the link that carries
/// the manipulator's tip rigidly (found through fixed joints, not above the base).
std::vector<char> handLinks(const RobotModel& robot, const Manipulator& manipulator) {
  const auto& links = robot.links();
  const auto& joints = robot.joints();
  LinkId root = manipulator.tip;
  while (root != manipulator.base) {
    const JointId joint = links[root].parent_joint;
    if (joint < 0 || joints[joint].type != JointType::kFixed) break;
    root = joints[joint].parent;
  }
  std::vector<char> in_hand(links.size(), 0);
  in_hand[root] = 1;
  for (std::size_t id = root + 1; id < links.size(); ++id) {  // parents come before children
    const JointId joint = links[id].parent_joint;
    if (joint >= 0 && in_hand[joints[joint].parent]) in_hand[id] = 1;
  }
  return in_hand;
}

bool pairIsChecked(const CollisionBody& a, const CollisionBody& b, const RobotModel& robot,
                   const std::vector<std::vector<char>>& hands) {
  using Kind = CollisionBody::Kind;
  if (a.kind == Kind::kLink && b.kind == Kind::kLink) {
    return !robot.collisionDisabled(a.link, b.link);
  }
  if (a.kind == Kind::kFixedObject && b.kind == Kind::kFixedObject) return false;
  if (a.kind == Kind::kHeldObject && b.kind == Kind::kLink) return !hands[a.holder][b.link];
  if (b.kind == Kind::kHeldObject && a.kind == Kind::kLink) return !hands[b.holder][a.link];
  return true;
}

void choosePairs(Model& model, const RobotModel& robot) {
  std::vector<std::vector<char>> hands;
  for (const Manipulator& manipulator : robot.manipulators()) {
    hands.push_back(handLinks(robot, manipulator));
  }
  const std::size_t n = model.bodies.size();
  model.checked.assign(n * n, 0);
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      const bool checked = pairIsChecked(model.bodies[a], model.bodies[b], robot, hands);
      model.checked[a * n + b] = model.checked[b * n + a] = checked;
      model.checked_pairs += checked;
    }
  }
}

/// Every link below one of the group's joints (the links they move), or nullopt when `name`
/// is no manipulator or hand.
std::optional<std::vector<char>> groupLinks(const RobotModel& robot, std::string_view name) {
  const std::vector<int>* indices = robot.findGroup(name);
  if (indices == nullptr) return std::nullopt;
  const auto& links = robot.links();
  const auto& joints = robot.joints();
  std::vector<char> moved(links.size(), 0);
  for (std::size_t id = 1; id < links.size(); ++id) {  // parents come before children
    const Joint& joint = joints[links[id].parent_joint];
    const JointId leader = joint.mimic ? joint.mimic->joint : links[id].parent_joint;
    const int q = joints[leader].q_index;
    const bool own = q >= 0 && std::find(indices->begin(), indices->end(), q) != indices->end();
    moved[id] = own || moved[joint.parent];
  }
  return moved;
}

/// The bodies a contact side names (see AllowedContact); UsageError for an unknown name.
std::vector<BodyId> sideBodies(const Model& model, const RobotModel& robot, std::string_view name) {
  std::vector<BodyId> ids;
  const std::optional<std::vector<char>> group = groupLinks(robot, name);
  for (BodyId id = 0; id < static_cast<BodyId>(model.bodies.size()); ++id) {
    const CollisionBody& body = model.bodies[id];
    const bool link = body.kind == CollisionBody::Kind::kLink;
    if (group ? link && (*group)[body.link] : body.name == name) ids.push_back(id);
  }
  if (!group && !robot.findLink(name) && ids.empty())
    throw UsageError("allowed contact: no group, link or object named '" + std::string(name) + "'");
  return ids;
}

void allowContacts(Model& model, const RobotModel& robot,
                   const std::vector<AllowedContact>& allowed) {
  const std::size_t n = model.bodies.size();
  model.allowed_depth.assign(n * n, -1.0);
  for (const AllowedContact& contact : allowed) {
    if (!(contact.max_depth >= 0)) throw UsageError("allowed contact: negative depth");
    for (const BodyId a : sideBodies(model, robot, contact.first)) {
      for (const BodyId b : sideBodies(model, robot, contact.second)) {
        double& depth = model.allowed_depth[a * n + b];
        depth = std::max(depth, contact.max_depth);
        model.allowed_depth[b * n + a] = depth;
      }
    }
  }
}

// ---- placing ----------------------------------------------------------------------------

void requireMatch(const CollisionModel& model, Data& data, const RobotData& robot_data) {
  if (data.model != &model.impl()) throw UsageError("CollisionData of another CollisionModel");
  if (robot_data.link_poses.size() != model.impl().link_count) {
    throw UsageError("RobotData of another robot than the CollisionModel's");
  }
}

void placeGeometry(Data& data, int geometry, const RobotData& robot_data) {
  const Model::Placed& placed = data.model->geometries[geometry];
  data.objects[geometry]->place(robot_data.link_poses[placed.link] * placed.offset, placed.bounds);
}

/// Places every moving geometry at the link poses and refits the moving tree.
void placeAll(Data& data, const RobotData& robot_data) {
  for (int geometry : data.moving) placeGeometry(data, geometry, robot_data);
  data.moving_tree.update();
}

// ---- narrow phase callbacks -------------------------------------------------------------

BodyId bodyOf(const fcl::CollisionObjectd* object) {
  return *static_cast<const BodyId*>(object->getUserData());
}

/// Puts the two objects in geometry order (their user data lie in one array in that order), so
/// a pair's narrow-phase result does not depend on how the broad phase met it.
void order(fcl::CollisionObjectd*& o1, fcl::CollisionObjectd*& o2) {
  if (std::less<const void*>()(o2->getUserData(), o1->getUserData())) std::swap(o1, o2);
}

/// What a broad-phase collision pass is after.
struct CollideQuery {
  Data* data;
  bool stop_at_first;              ///< stop at the first contact
  std::vector<char>* found_pairs;  ///< bodies x bodies, filled when not null
  bool found = false;              ///< some checked pair is in contact
};

/// The deepest interpenetration of two overlapping geometries (FCL's contacts), metres.
double contactDepth(Data& data, const fcl::CollisionObjectd* o1, const fcl::CollisionObjectd* o2) {
  data.collision_result.clear();
  fcl::collide(o1, o2, data.depth_request, data.collision_result);
  double depth = 0;
  for (std::size_t i = 0; i < data.collision_result.numContacts(); ++i) {
    depth = std::max(depth, data.collision_result.getContact(i).penetration_depth);
  }
  return depth;
}

bool collideCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* raw) {
  auto& query = *static_cast<CollideQuery*>(raw);
  Data& data = *query.data;
  const BodyId a = bodyOf(o1), b = bodyOf(o2);
  if (!data.model->isChecked(a, b)) return false;
  order(o1, o2);
  const std::size_t n = data.model->bodies.size();
  if (query.found_pairs && (*query.found_pairs)[a * n + b]) return false;
  data.collision_result.clear();
  if (fcl::collide(o1, o2, data.collision_request, data.collision_result) == 0) return false;
  if (const double allowed = data.model->allowedDepth(a, b); allowed >= 0) {
    if (contactDepth(data, o1, o2) <= allowed) return false;
  }
  query.found = true;
  if (query.found_pairs) (*query.found_pairs)[a * n + b] = (*query.found_pairs)[b * n + a] = 1;
  return query.stop_at_first;
}

void collideAll(Data& data, CollideQuery& query) {
  data.moving_tree.collide(&query, collideCallback);
  if (query.found && query.stop_at_first) return;
  data.moving_tree.collide(&data.fixed_tree, &query, collideCallback);
}

/// Distance between two placed geometries, clamped at 0 (FCL reports -1 or a penetration
/// estimate for some overlapping pairs).
double geometryDistance(Data& data, const fcl::CollisionObjectd* o1,
                        const fcl::CollisionObjectd* o2) {
  data.distance_result.clear();
  fcl::distance(o1, o2, data.distance_request, data.distance_result);
  return std::max(0.0, data.distance_result.min_distance);
}

/// The closest checked pair found so far in a broad-phase distance pass.
struct DistanceQuery {
  Data* data;
  DistanceResult best{kInf, -1, -1};
};

bool distanceCallback(fcl::CollisionObjectd* o1, fcl::CollisionObjectd* o2, void* raw,
                      double& bound) {
  auto& query = *static_cast<DistanceQuery*>(raw);
  const BodyId a = bodyOf(o1), b = bodyOf(o2);
  if (!query.data->model->isChecked(a, b)) return false;
  order(o1, o2);
  const double d = geometryDistance(*query.data, o1, o2);
  if (d < query.best.distance) query.best = {d, std::min(a, b), std::max(a, b)};
  bound = query.best.distance;
  return query.best.distance <= 0;  // nothing is closer than contact
}

DistanceResult closestPair(Data& data) {
  DistanceQuery query{&data};
  data.moving_tree.distance(&query, distanceCallback);
  if (query.best.distance > 0) {
    data.moving_tree.distance(&data.fixed_tree, &query, distanceCallback);
  }
  return query.best;
}

BodyPair namedPair(const Model& model, BodyId a, BodyId b) {
  if (a < 0) return {};
  return {a, b, model.bodies[a].name, model.bodies[b].name};
}

BodyId requireBody(const CollisionModel& model, std::string_view name) {
  const std::optional<BodyId> id = model.findBody(name);
  if (!id) throw UsageError("no collision body named '" + std::string(name) + "'");
  return *id;
}

}  // namespace

// ---- CollisionModel ---------------------------------------------------------------------

bool namesContactSide(const RobotModel& robot, const Scene& scene, std::string_view name) {
  return robot.findGroup(name) || robot.findLink(name) || scene.findObject(name);
}

CollisionModel::CollisionModel(const RobotModel& robot, const Scene& scene,
                               const std::vector<AllowedContact>& allowed)
    : impl_(std::make_unique<Impl>()) {
  validateScene(scene, robot);
  impl_->link_count = robot.links().size();
  impl_->first_geometry.push_back(0);
  detail::GeometryFactory factory;
  addLinks(*impl_, robot, factory);
  addObjects(*impl_, robot, scene, factory);
  choosePairs(*impl_, robot);
  allowContacts(*impl_, robot, allowed);
}

CollisionModel::CollisionModel(const RobotModel& robot) : CollisionModel(robot, Scene{}) {}
CollisionModel::~CollisionModel() = default;
CollisionModel::CollisionModel(CollisionModel&&) noexcept = default;
CollisionModel& CollisionModel::operator=(CollisionModel&&) noexcept = default;

const std::vector<CollisionBody>& CollisionModel::bodies() const { return impl_->bodies; }

std::optional<BodyId> CollisionModel::findBody(std::string_view name) const {
  const auto& bodies = impl_->bodies;
  const auto it = std::find_if(bodies.begin(), bodies.end(),
                               [&](const CollisionBody& b) { return b.name == name; });
  if (it == bodies.end()) return std::nullopt;
  return static_cast<BodyId>(it - bodies.begin());
}

bool CollisionModel::pairChecked(BodyId a, BodyId b) const { return impl_->isChecked(a, b); }

double CollisionModel::allowedDepth(BodyId a, BodyId b) const { return impl_->allowedDepth(a, b); }

int CollisionModel::checkedPairCount() const { return impl_->checked_pairs; }

// ---- CollisionData ----------------------------------------------------------------------

CollisionData::CollisionData(const CollisionModel& model) : impl_(std::make_unique<Impl>()) {
  Impl& data = *impl_;
  const Model& m = model.impl();
  data.model = &m;
  data.collision_request.gjk_solver_type = fcl::GST_LIBCCD;
  data.depth_request = fcl::CollisionRequestd(16, true);
  data.depth_request.gjk_solver_type = fcl::GST_LIBCCD;
  data.distance_request.gjk_solver_type = fcl::GST_INDEP;
  data.distance_request.distance_tolerance = 1e-9;  // FCL's 1e-6 is off by up to ~5e-6 m
  data.body_of.resize(m.geometries.size());
  std::vector<fcl::CollisionObjectd*> moving, fixed;
  const std::lock_guard lock(m.construction);
  for (std::size_t g = 0; g < m.geometries.size(); ++g) {
    const Model::Placed& placed = m.geometries[g];
    data.objects.push_back(std::make_unique<detail::PlacedObject>(placed.geometry));
    data.objects[g]->place(placed.offset, placed.bounds);
    data.body_of[g] = placed.body;
    data.objects[g]->setUserData(&data.body_of[g]);
    if (placed.link >= 0) data.moving.push_back(static_cast<int>(g));
    (placed.link >= 0 ? moving : fixed).push_back(data.objects[g].get());
  }
  data.moving_tree.registerObjects(moving);
  data.fixed_tree.registerObjects(fixed);
  data.moving_tree.setup();
  data.fixed_tree.setup();
}

CollisionData::~CollisionData() = default;
CollisionData::CollisionData(CollisionData&&) noexcept = default;
CollisionData& CollisionData::operator=(CollisionData&&) noexcept = default;

// ---- queries ----------------------------------------------------------------------------

bool inCollision(const CollisionModel& model, CollisionData& data, const RobotData& robot_data) {
  Data& d = data.impl();
  requireMatch(model, d, robot_data);
  placeAll(d, robot_data);
  CollideQuery query{&d, true, nullptr};
  collideAll(d, query);
  return query.found;
}

CollisionReport checkCollisions(const CollisionModel& model, CollisionData& data,
                                const RobotData& robot_data) {
  Data& d = data.impl();
  requireMatch(model, d, robot_data);
  placeAll(d, robot_data);
  const Model& m = model.impl();
  const std::size_t n = m.bodies.size();
  std::vector<char> found(n * n, 0);
  CollideQuery query{&d, false, &found};
  collideAll(d, query);
  CollisionReport report;
  for (std::size_t a = 0; a < n; ++a) {
    for (std::size_t b = a + 1; b < n; ++b) {
      if (found[a * n + b]) report.colliding.push_back(namedPair(m, a, b));
    }
  }
  const DistanceResult closest = closestPair(d);
  report.min_distance = closest.distance;
  report.closest = namedPair(m, closest.a, closest.b);
  return report;
}

DistanceResult minimumDistance(const CollisionModel& model, CollisionData& data,
                               const RobotData& robot_data) {
  Data& d = data.impl();
  requireMatch(model, d, robot_data);
  placeAll(d, robot_data);
  return closestPair(d);
}

/// The largest of `measure` over the geometry pairs of bodies a and b, both placed first.
template <class Measure>
double overGeometryPairs(const CollisionModel& model, Data& d, const RobotData& robot_data,
                         BodyId a, BodyId b, double initial, Measure measure) {
  requireMatch(model, d, robot_data);
  const Model& m = model.impl();
  const auto bodies = static_cast<BodyId>(m.bodies.size());
  if (a < 0 || b < 0 || a >= bodies || b >= bodies) throw UsageError("no such collision body");
  if (b < a) std::swap(a, b);  // geometries in the order the broad-phase queries use
  for (BodyId body : {a, b}) {
    for (int g = m.first_geometry[body]; g < m.first_geometry[body + 1]; ++g) {
      if (m.geometries[g].link >= 0) placeGeometry(d, g, robot_data);
    }
  }
  double best = initial;
  for (int ga = m.first_geometry[a]; ga < m.first_geometry[a + 1]; ++ga) {
    for (int gb = m.first_geometry[b]; gb < m.first_geometry[b + 1]; ++gb) {
      best = measure(best, d.objects[ga].get(), d.objects[gb].get());
    }
  }
  return best;
}

double distance(const CollisionModel& model, CollisionData& data, const RobotData& robot_data,
                BodyId a, BodyId b) {
  Data& d = data.impl();
  return overGeometryPairs(model, d, robot_data, a, b, kInf, [&](double best, auto* o1, auto* o2) {
    return std::min(best, geometryDistance(d, o1, o2));
  });
}

double penetrationDepth(const CollisionModel& model, CollisionData& data,
                        const RobotData& robot_data, BodyId a, BodyId b) {
  Data& d = data.impl();
  return overGeometryPairs(model, d, robot_data, a, b, 0.0, [&](double best, auto* o1, auto* o2) {
    return std::max(best, contactDepth(d, o1, o2));
  });
}

double distance(const CollisionModel& model, CollisionData& data, const RobotData& robot_data,
                std::string_view a, std::string_view b) {
  return distance(model, data, robot_data, requireBody(model, a), requireBody(model, b));
}

}  // namespace stratagem::robot
