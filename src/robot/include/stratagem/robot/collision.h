#pragma once
/// @file Collision checking and distance queries (FCL) of a robot in a scene, Model/Data split:
/// a CollisionModel (immutable, shared by threads: geometries, which body pairs are checked) and
/// one CollisionData per thread (FCL objects and broad-phase trees). FCL types stay inside.
///
/// Bodies are the links that have collision geometry (named as in the URDF) and the scene
/// objects (named as in the scene). Checked pairs:
/// - link / link: unless RobotModel::collisionDisabled (adjacent links, the setup's disabled
/// pairs);
/// - held object / link: unless the link belongs to the holder's hand, that is the subtree rooted
///   at the link that carries the holder's tip rigidly (walk up from the tip link through fixed
///   joints, not above the manipulator's base): the tip, the flange and palm it is fixed to, and
///   every finger beyond them;
/// - held object / held object and held object / fixed object: always;
/// - fixed object / fixed object: never (they do not move).
/// Broad phase: two FCL dynamic AABB trees, one of the moving bodies (links, held objects), one
/// of the fixed objects; a query refits the first (with tight boxes around each rotated shape),
/// self-checks it and checks it against the second. Each pair is tested in one fixed order, so a
/// result does not depend on the trees' history.

#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stratagem/robot/kinematics.h"
#include "stratagem/robot/robot_model.h"
#include "stratagem/robot/scene.h"

namespace stratagem::robot {

/// Index of a body in CollisionModel::bodies().
using BodyId = int;

/// A rigid body of the collision model.
struct CollisionBody {
  /// What the body is.
  enum class Kind { kLink, kFixedObject, kHeldObject };
  std::string name;         ///< link or object name
  Kind kind = Kind::kLink;  ///< link, fixed object or held object
  LinkId link = -1;         ///< the link it moves with (a held object: its holder's tip), or -1
  int object = -1;          ///< index in the scene's objects, or -1 for a link
  int holder = -1;          ///< a held object: index of its manipulator, else -1
  int shape_count = 0;      ///< number of collision shapes
};

/// Two sides that may touch or interpenetrate by at most `max_depth` (a strategy arc's
/// `allowed_contacts`). A side names a manipulator or hand (the links its joints move: every
/// link below one of them), a link, or a scene object.
struct AllowedContact {
  std::string first;        ///< one side
  std::string second;       ///< the other side
  double max_depth = 0.01;  ///< metres, >= 0
};

/// Whether `name` is something an AllowedContact may name: a manipulator, hand or link of the
/// robot, or an object of the scene.
bool namesContactSide(const RobotModel& robot, const Scene& scene, std::string_view name);

/// The immutable collision model of a robot in a scene.
class CollisionModel {
 public:
  /// Builds the model; runs validateScene(scene, robot) first (InputError at the scene line).
  /// Meshes are loaded (STL, DAE, ... via assimp; each file once) into OBBRSS bounding-volume
  /// hierarchies; an unreadable or empty mesh throws InputError naming the file. A checked pair
  /// between the two sides of an `allowed` contact counts as colliding only where it
  /// interpenetrates deeper than that contact's max_depth (FCL's contact depth); UsageError
  /// for a side namesContactSide refuses.
  CollisionModel(const RobotModel& robot, const Scene& scene,
                 const std::vector<AllowedContact>& allowed = {});
  /// The robot alone (self-collision only).
  explicit CollisionModel(const RobotModel& robot);
  ~CollisionModel();
  /// Movable, not copyable.
  CollisionModel(CollisionModel&&) noexcept;
  /// Movable, not copyable.
  CollisionModel& operator=(CollisionModel&&) noexcept;

  /// All bodies: links with geometry first (in link order), then scene objects (scene order).
  const std::vector<CollisionBody>& bodies() const;
  /// The body named `name`, or nullopt.
  std::optional<BodyId> findBody(std::string_view name) const;
  /// Whether the pair (a, b) is checked by inCollision / checkCollisions / minimumDistance.
  bool pairChecked(BodyId a, BodyId b) const;
  /// How deep the pair (a, b) may interpenetrate without colliding, metres; negative when no
  /// allowed contact covers it.
  double allowedDepth(BodyId a, BodyId b) const;
  /// Number of checked body pairs.
  int checkedPairCount() const;

  /// Internal state (opaque outside the implementation).
  struct Impl;
  /// Internal state (for the query functions).
  const Impl& impl() const { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// Per-thread buffers of collision queries on one CollisionModel: FCL objects placed at the
/// last configuration and the broad-phase trees. Not shareable between threads.
class CollisionData {
 public:
  /// Buffers for `model`, which must outlive them.
  explicit CollisionData(const CollisionModel& model);
  ~CollisionData();
  /// Movable, not copyable.
  CollisionData(CollisionData&&) noexcept;
  /// Movable, not copyable.
  CollisionData& operator=(CollisionData&&) noexcept;

  /// Internal state (opaque outside the implementation).
  struct Impl;
  /// Internal state (for the query functions).
  Impl& impl() { return *impl_; }

 private:
  std::unique_ptr<Impl> impl_;
};

/// Two bodies of a collision model, by id and name (a < b).
struct BodyPair {
  BodyId a = -1;       ///< first body (smaller id)
  BodyId b = -1;       ///< second body
  std::string name_a;  ///< name of a
  std::string name_b;  ///< name of b
};

/// Everything checkCollisions finds.
struct CollisionReport {
  std::vector<BodyPair> colliding;  ///< every checked pair in contact, sorted by (a, b)
  /// Smallest distance over all checked pairs, metres (0 when some pair is in contact; +inf
  /// when no pair is checked).
  double min_distance = 0;
  BodyPair closest;  ///< the pair of min_distance (ids -1 when no pair is checked)
  /// Whether any checked pair is in contact.
  bool inCollision() const { return !colliding.empty(); }
};

/// A distance and the pair it is between.
struct DistanceResult {
  double distance = 0;  ///< metres, >= 0 (0 in contact); +inf when no pair
  BodyId a = -1;        ///< first body of the closest pair (-1 when no pair)
  BodyId b = -1;        ///< second body
};

/// Whether any checked pair is in contact (beyond its allowed depth) at the link poses of
/// `robot_data` (forwardKinematics must have run). Stops at the first contact. Narrow phase: FCL
/// with libccd (its boolean GJK stops at the first separating direction: about twice as fast here
/// as FCL's own GJK). Allocation: none of ours. FCL allocates two small support objects per
/// narrow-phase test of a pair without a closed-form test (cylinder/cylinder, cylinder/box, mesh
/// pairs), fits a bounding volume to the primitive of a mesh/primitive pair, and now and then
/// rebuilds the broad-phase tree top-down (a vector of its leaves).
bool inCollision(const CollisionModel& model, CollisionData& data, const RobotData& robot_data);

/// All colliding checked pairs (beyond their allowed depth) and the minimum distance with its
/// pair (slower: no early stop).
CollisionReport checkCollisions(const CollisionModel& model, CollisionData& data,
                                const RobotData& robot_data);

/// The smallest distance over all checked pairs and the pair it is between. Distances are
/// separations, never negative: overlapping bodies are at 0 (the search stops at the first such
/// pair, so which overlapping pair is named is unspecified). Closed forms for sphere pairs, FCL's
/// own GJK run to a tolerance of 1e-9 otherwise (FCL's default 1e-6 leaves errors of ~5e-6 m).
/// Allocation-free for primitives except for FCL's occasional tree rebuild.
DistanceResult minimumDistance(const CollisionModel& model, CollisionData& data,
                               const RobotData& robot_data);

/// The distance between two bodies (checked pair or not), metres; 0 when they overlap.
/// Places only these two bodies (cheaper than minimumDistance).
double distance(const CollisionModel& model, CollisionData& data, const RobotData& robot_data,
                BodyId a, BodyId b);

/// How deep two bodies interpenetrate (checked pair or not), metres: the deepest of FCL's
/// contacts between their shapes; 0 when they do not overlap. Places only these two bodies.
double penetrationDepth(const CollisionModel& model, CollisionData& data,
                        const RobotData& robot_data, BodyId a, BodyId b);

/// The distance between two bodies by name; throws UsageError for a name that is no body.
double distance(const CollisionModel& model, CollisionData& data, const RobotData& robot_data,
                std::string_view a, std::string_view b);

}  // namespace stratagem::robot
