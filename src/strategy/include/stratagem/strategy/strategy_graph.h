#pragma once
/// @file The strategy graph (sections IV-V of the paper, FORMATS.md "Strategy"): time points
/// (nodes) joined by arcs carrying durations and domain constraints, conditional arcs, and arcs
/// that are whole sub-strategies. Constraints are data here: nothing in this module evaluates
/// them (DESIGN.md).

#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "stratagem/core/error.h"
#include "stratagem/core/interval_union.h"
#include "stratagem/core/pose.h"
#include "stratagem/core/quantity.h"

namespace stratagem::strategy {

using stratagem::isDirection;
using stratagem::Quantity;
using stratagem::quantityFromString;
using stratagem::toString;

/// Whether the quantity's values are angles that a box may give in degrees (`min_deg`):
/// orientation and joints.
bool isAngular(Quantity quantity);

/// The shape of a constrained region (Table I of the paper, plus a joint-space box).
enum class RegionType { kBox, kSphere, kCylinder, kCone };

/// The file name of a region type ("box", "sphere", "cylinder", "cone").
std::string_view toString(RegionType type);
/// The region type of a file name, or nullopt for an unknown name.
std::optional<RegionType> regionTypeFromString(std::string_view name);
/// Whether a region type is meaningful for a quantity: orientation and joints take boxes only;
/// cones take directions and positions; boxes, spheres and cylinders take every other quantity.
bool regionFitsQuantity(RegionType type, Quantity quantity);

/// A constrained region, as written in the file. Only the fields of its `type` are meaningful;
/// the others keep their defaults. Cones and cylinders are aligned to the z axis of the frame.
struct Region {
  RegionType type = RegionType::kBox;  ///< the shape
  std::string frame = "world";  ///< reference frame: world, an object, feature or manipulator
  Pose offset;                  ///< pose of the region within `frame` (identity by default)
  /// Box: per-component lower bounds (3 values, or one per joint for `joints`; may be -inf).
  std::vector<double> min;
  /// Box: per-component upper bounds, same length as `min` (may be +inf).
  std::vector<double> max;
  /// Box: true when written as `min_deg`/`max_deg`. Then `min`/`max` hold DEGREES as written
  /// (converting is the constraints module's business); otherwise they are in the quantity's own
  /// units (metres, radians for joints and orientation, newtons, ...).
  bool box_in_degrees = false;
  /// Sphere, cylinder: [r_in, r_out], metres (or the quantity's unit), 0 <= r_in <= r_out.
  Interval<double> radius{0.0, infinityOf<double>()};
  /// Cylinder, cone (positions only): [z_min, z_max] in the region frame; (-inf, inf) by default.
  Interval<double> z{-infinityOf<double>(), infinityOf<double>()};
  /// Cone: [a_min, a_max], degrees from the +z axis, within [0, 180].
  Interval<double> half_angle_deg{0.0, 180.0};
  /// Whether both regions are written the same, field by field (exact comparison).
  bool operator==(const Region&) const = default;
};

/// A domain constraint (o, R) of the paper: `object`'s `quantity` must lie in `region`.
struct DomainConstraint {
  std::string object;  ///< a frame name: manipulator, object, object feature, hand or sensor
  Quantity quantity = Quantity::kPosition;  ///< what is measured on the object
  Region region;                            ///< where the measured value must lie
  SourceLocation where;                     ///< where the constraint is written
};

/// A grasp at a node (FORMATS.md "Grasp, release and allowed contacts"): from the node's time
/// on, `object` moves with manipulator `to`'s TCP at the relative pose it has at that time.
struct Attachment {
  std::string object;    ///< a scene object
  std::string to;        ///< a manipulator
  SourceLocation where;  ///< where the attachment is written
};

/// A release at a node: from the node's time on, `object` stays where it is (a fixed obstacle).
struct Detachment {
  std::string object;    ///< a scene object
  SourceLocation where;  ///< where the detachment is written
};

/// Two bodies an arc lets touch: each a group (its links), a link or a scene object.
struct ContactPair {
  std::string first;     ///< one side
  std::string second;    ///< the other side
  SourceLocation where;  ///< where the pair is written
};

/// A time point x_i of the strategy.
struct Node {
  std::string id;                   ///< unique name of the node
  std::optional<TimeUnion> window;  ///< absolute window(s) of t_i, seconds (start at t = 0)
  std::vector<DomainConstraint> constraints;  ///< conjunction that holds at t_i
  std::vector<Attachment> attach;             ///< objects grasped at t_i
  std::vector<Detachment> detach;             ///< objects released at t_i
  SourceLocation where;                       ///< where the node is written
  SourceLocation window_where;                ///< where its window is written (if it has one)
};

struct StrategyGraph;

/// The strategy an arc stands for (hierarchical reuse, fig. 1 of the paper).
struct SubStrategy {
  std::string path;                            ///< the `strategy:` value as written
  std::shared_ptr<const StrategyGraph> graph;  ///< the loaded sub-strategy (never null)
};

/// An arc (x_from, x_to): t_to - t_from lies in `duration`, and every constraint holds for every
/// t in [t_from, t_to]. An arc with a sub-strategy stands for that whole strategy, its start at
/// t_from and its target at t_to; its own duration and constraints then hold between those two.
struct Arc {
  std::string from;  ///< id of the earlier node
  std::string to;    ///< id of the later node
  /// Allowed values of t_to - t_from, seconds, a disjunction of intervals; [0, inf] by default.
  TimeUnion duration{0.0, infinityOf<double>()};
  /// The groups that may move on this arc (the rest hold still); nullopt means all.
  std::optional<std::vector<std::string>> moving;
  std::vector<DomainConstraint> constraints;  ///< conjunction over [t_from, t_to]
  std::optional<SubStrategy> sub_strategy;    ///< set when the arc is a whole strategy
  /// Pairs that may touch or interpenetrate over [t_from, t_to], by at most contact_depth.
  std::vector<ContactPair> allowed_contacts;
  double contact_depth = 0.01;    ///< metres, >= 0 (FORMATS.md's default, 1 cm)
  SourceLocation where;           ///< where the arc is written
  SourceLocation duration_where;  ///< where its duration is written (else `where`)
};

/// A conditional arc: taken only during execution, instantaneous; when execution stops at
/// `from`, the valid conditional arc of highest priority jumps to `to`.
struct ConditionalArc {
  std::string from;                         ///< id of the node execution stops at
  std::string to;                           ///< id of the node execution jumps to
  int priority = 0;                         ///< >= 0; the valid arc of highest priority is taken
  std::vector<DomainConstraint> condition;  ///< non-empty conjunction that makes the arc valid
  SourceLocation where;                     ///< where the conditional arc is written
};

/// A strategy graph. The first node is the start node x_s (t = 0), the last the target x_t.
/// A plain value: copy it to change it; share it as `const` (Model/Data split, DESIGN.md).
struct StrategyGraph {
  std::string name;              ///< the `strategy:` name
  std::filesystem::path source;  ///< the file it was loaded from (empty if built in code)
  std::filesystem::path robot;   ///< default robot setup, resolved against `source`; may be empty
  std::filesystem::path scene;   ///< default scene, resolved against `source`; may be empty
  std::vector<Node> nodes;       ///< start first, target last
  std::vector<Arc> arcs;         ///< unconditional arcs
  std::vector<ConditionalArc> conditional_arcs;  ///< execution-time branches

  /// The start node; pre-condition: at least one node.
  const Node& start() const { return nodes.front(); }
  /// The target node; pre-condition: at least one node.
  const Node& target() const { return nodes.back(); }
  /// The node with that id, or nullptr.
  const Node* findNode(std::string_view id) const;
  /// The index in `nodes` of the node with that id, or nullopt.
  std::optional<std::size_t> nodeIndex(std::string_view id) const;
  /// Whether some arc is a sub-strategy (the graph is not yet expanded).
  bool hasSubStrategies() const;
  /// Whether some node grasps or releases an object, or some arc allows contacts: the world
  /// the robot moves in changes along the strategy.
  bool changesWorld() const;
};

/// Checks what every strategy graph must satisfy, and throws InputError at the offending
/// node or arc otherwise: at least 2 nodes, unique node ids, arcs and conditional arcs between
/// defined nodes, and arcs (conditional ones excluded) forming a DAG in which every node is
/// reachable from the start and reaches the target, and grasps and releases of one object at
/// nodes whose order the arcs fix. loadStrategy calls it; call it on graphs built in code.
void checkStructure(const StrategyGraph& graph);

/// What a strategy's grasps and releases are checked against: every scene object with the
/// manipulator holding it at the start (empty for a fixed one), and the manipulator names.
struct GraspContext {
  std::map<std::string, std::string> holder_at_start;  ///< object -> holder ("" when fixed)
  std::vector<std::string> manipulators;               ///< names a grasp may be to
};

/// Checks the grasps and releases of a strategy against the objects and manipulators of robot
/// and scene, and throws InputError at the offending attach or detach (key "attach" or
/// "detach", value the object or manipulator) for an unknown object or manipulator, and a
/// grasp of an object already held or a release of one not held, following each object's
/// events in the order the graph fixes. Pre-condition: the graph passes checkStructure.
void checkGraspEvents(const StrategyGraph& graph, const GraspContext& context);

/// How messages, margins and monitors name an arc: "arc FROM -> TO".
std::string nameOf(const Arc& arc);
/// How messages, margins and monitors name a node: "node ID".
std::string nameOf(const Node& node);

/// A short one-line form of a constraint for figures and messages, e.g.
/// "Bottle.opening position ∈ cyl@Cup.opening r[0,0.03] z[0.02,0.12]" or
/// "Bottle axis_z ∈ cone@world [0°,30°]" (UTF-8).
std::string toShortString(const DomainConstraint& constraint);

}  // namespace stratagem::strategy
