#include "stratagem/strategy/strategy_io.h"

#include <algorithm>
#include <limits>
#include <map>
#include <set>

#include "stratagem/yaml_io/yaml_reader.h"

namespace stratagem::strategy {

namespace {

namespace fs = std::filesystem;
using yaml_io::Field;
using yaml_io::MapReader;
using yaml_io::readIntervals;
using yaml_io::readList;
using yaml_io::readNumbers;
using yaml_io::readPair;
using yaml_io::readPose;
using yaml_io::readString;
using yaml_io::requireOrdered;
using yaml_io::requireSequence;

class Loader;

// ---- regions and constraints ------------------------------------------------------------

/// The keys each region type uses beyond type, frame and offset.
std::vector<std::string_view> typeKeys(RegionType type) {
  switch (type) {
    case RegionType::kBox:
      return {"min", "max", "min_deg", "max_deg"};
    case RegionType::kSphere:
      return {"radius"};
    case RegionType::kCylinder:
      return {"radius", "z"};
    case RegionType::kCone:
      return {"half_angle_deg", "z"};
  }
  return {};
}

void readBox(const MapReader& map, Quantity quantity, Region& region) {
  const Field* min_deg = map.find("min_deg");
  const Field* max_deg = map.find("max_deg");
  region.box_in_degrees = min_deg || max_deg;
  if (region.box_in_degrees) {
    if (map.find("min") || map.find("max")) {
      (min_deg ? *min_deg : *max_deg).fail("a box takes min/max or min_deg/max_deg, not both");
    }
    if (!isAngular(quantity)) {
      (min_deg ? *min_deg : *max_deg)
          .fail("degrees are only for angular quantities (orientation, joints)");
    }
  }
  const std::string suffix = region.box_in_degrees ? "_deg" : "";
  const Field& min = map.required("min" + suffix);
  const Field& max = map.required("max" + suffix);
  region.min = readNumbers(min);
  region.max = readNumbers(max);
  const bool joints = quantity == Quantity::kJoints;
  for (const Field* f : {&min, &max}) {
    const std::size_t n = f->value.size();
    if (!joints && n != 3) f->fail("expected 3 values");
    if (joints && n == 0) f->fail("expected one value per joint");
  }
  if (region.min.size() != region.max.size()) max.fail("min and max differ in length");
  for (std::size_t i = 0; i < region.min.size(); ++i) {
    if (region.min[i] > region.max[i]) {
      max.fail("box min exceeds max in component " + std::to_string(i));
    }
  }
}

void readRadius(const MapReader& map, Region& region) {
  const Field& field = map.required("radius");
  region.radius = readPair(field);
  if (region.radius.lo < 0) field.fail("negative radius");
  requireOrdered(field, region.radius, "r_in exceeds r_out");
}

void readZ(const MapReader& map, Region& region) {
  if (const Field* field = map.find("z")) {
    region.z = readPair(*field);
    requireOrdered(*field, region.z, "z_min exceeds z_max");
  }
}

void readCone(const MapReader& map, Quantity quantity, Region& region) {
  const Field& field = map.required("half_angle_deg");
  region.half_angle_deg = readPair(field);
  if (region.half_angle_deg.lo < 0 || region.half_angle_deg.hi > 180) {
    field.fail("half angle outside [0, 180] degrees");
  }
  requireOrdered(field, region.half_angle_deg, "a_min exceeds a_max");
  if (const Field* z = map.find("z"); z && quantity != Quantity::kPosition) {
    z->fail("the z range of a cone applies to positions only");
  }
  readZ(map, region);
}

Region readRegion(const Field& field, Quantity quantity) {
  const MapReader map(field, {"type", "frame", "offset", "min", "max", "min_deg", "max_deg",
                              "radius", "z", "half_angle_deg"});
  const Field& type_field = map.required("type");
  const auto type = regionTypeFromString(readString(type_field));
  if (!type) type_field.fail("unknown region type (box, sphere, cylinder, cone)");
  if (!regionFitsQuantity(*type, quantity)) {
    type_field.fail("region type does not fit quantity '" + std::string(toString(quantity)) + "'");
  }
  const std::vector<std::string_view> used = typeKeys(*type);
  for (const Field& field : map.fields()) {
    if (field.key == "type" || field.key == "frame" || field.key == "offset") continue;
    if (std::find(used.begin(), used.end(), field.key) == used.end()) {
      field.fail("key not used by a " + std::string(toString(*type)) + " region");
    }
  }
  Region region;
  region.type = *type;
  if (const Field* frame = map.find("frame")) region.frame = readString(*frame);
  if (const Field* offset = map.find("offset")) region.offset = readPose(*offset);
  switch (*type) {
    case RegionType::kBox:
      readBox(map, quantity, region);
      break;
    case RegionType::kSphere:
      readRadius(map, region);
      break;
    case RegionType::kCylinder:
      readRadius(map, region);
      readZ(map, region);
      break;
    case RegionType::kCone:
      readCone(map, quantity, region);
      break;
  }
  return region;
}

DomainConstraint readConstraint(const Field& field) {
  const MapReader map(field, {"object", "quantity", "region"});
  DomainConstraint constraint;
  constraint.where = field.where();
  constraint.object = readString(map.required("object"));
  const Field& quantity_field = map.required("quantity");
  const auto quantity = quantityFromString(readString(quantity_field));
  if (!quantity) quantity_field.fail("unknown quantity");
  constraint.quantity = *quantity;
  constraint.region = readRegion(map.required("region"), *quantity);
  return constraint;
}

std::vector<DomainConstraint> readConstraints(const Field& field) {
  return readList(field, "a list of constraints", readConstraint);
}

// ---- nodes and arcs ---------------------------------------------------------------------

/// A name in an attach, detach or contact pair: a non-empty string.
std::string readName(const Field& field) {
  std::string name = readString(field);
  if (name.empty()) field.fail("empty name");
  return name;
}

Attachment readAttachment(const Field& field) {
  const MapReader map(field, {"object", "to"});
  return {readName(map.required("object")), readName(map.required("to")), field.where()};
}

Detachment readDetachment(const Field& field) { return {readName(field), field.where()}; }

ContactPair readContactPair(const Field& field) {
  requireSequence(field, "a pair of names [A, B]");
  if (field.value.size() != 2) field.fail("expected a pair of names [A, B]");
  ContactPair pair{readName(field.element(0)), readName(field.element(1)), field.where()};
  if (pair.first == pair.second) field.fail("a body cannot be in contact with itself");
  return pair;
}

/// A node whose id must not be in `ids` yet (it is added).
Node readNode(const Field& field, std::set<std::string>& ids) {
  const MapReader map(field, {"id", "time", "constraints", "attach", "detach"});
  Node node;
  node.where = field.where();
  const Field& id = map.required("id");
  node.id = readString(id);
  if (node.id.find_first_of("/#") != std::string::npos) {
    id.fail("a node id may not contain '/' or '#' (kept for generated ids)");
  }
  if (!ids.insert(node.id).second) id.fail("duplicate node id");
  if (const Field* time = map.find("time")) {
    node.window = readIntervals(*time);
    node.window_where = time->where();
  }
  if (const Field* constraints = map.find("constraints")) {
    node.constraints = readConstraints(*constraints);
  }
  if (const Field* attach = map.find("attach")) {
    node.attach = readList(*attach, "a list of {object, to}", readAttachment);
  }
  if (const Field* detach = map.find("detach")) {
    node.detach = readList(*detach, "a list of object names", readDetachment);
  }
  return node;
}

std::vector<Node> readNodes(const Field& field) {
  std::set<std::string> ids;
  auto nodes = readList(field, "a list of nodes", [&](const Field& f) { return readNode(f, ids); });
  if (nodes.size() < 2) field.fail("a strategy needs at least 2 nodes (start, target)");
  return nodes;
}

/// The id a `from`/`to` field names, which must be a node of the graph (`ids`: its node ids).
std::string readNodeRef(const Field& field, const std::set<std::string>& ids) {
  std::string id = readString(field);
  if (!ids.count(id)) field.fail("undefined node");
  return id;
}

/// How large a strategy is with its sub-strategies inlined (as expandHierarchy gives it).
struct ExpandedSize {
  std::size_t nodes = 0;  ///< nodes, each inlined sub-strategy's start and target merged
  std::size_t arcs = 0;   ///< arcs and conditional arcs
};

/// Loads strategy files once each, refusing include cycles, nesting beyond
/// kMaxSubStrategyDepth and expanded sizes beyond kMaxStrategyNodes and kMaxStrategyArcs.
class Loader {
 public:
  /// Loads `file` (named in messages as written); `include` is the `strategy:` field that
  /// names it (nullptr for the top file).
  std::shared_ptr<const StrategyGraph> load(const fs::path& file, const Field* include);
  /// Reads the top strategy from `text` as if it were the file `as_file`.
  StrategyGraph read(const std::string& text, const fs::path& as_file);
  /// Counts `nodes` and `arcs` more into the expanded size of the file being read; throws
  /// InputError at `field` when that passes a limit.
  void count(std::size_t nodes, std::size_t arcs, const Field& field);
  /// The expanded size of a graph this loader gave.
  ExpandedSize sizeOf(const StrategyGraph& graph) const { return sizes_.at(&graph); }

 private:
  std::map<fs::path, std::shared_ptr<const StrategyGraph>> cache_;  ///< by canonical path
  std::vector<fs::path> chain_;  ///< canonical paths of the files being loaded, outermost first
  std::vector<ExpandedSize> counting_;  ///< the expanded size so far of each file of chain_
  std::map<const StrategyGraph*, ExpandedSize> sizes_;  ///< of every graph loaded
};

void Loader::count(std::size_t nodes, std::size_t arcs, const Field& field) {
  ExpandedSize& size = counting_.back();
  size.nodes += nodes;
  size.arcs += arcs;
  if (size.nodes > kMaxStrategyNodes) {
    field.fail("too many nodes: a strategy may have at most " + std::to_string(kMaxStrategyNodes) +
               " nodes, its sub-strategies inlined");
  }
  if (size.arcs > kMaxStrategyArcs) {
    field.fail("too many arcs: a strategy may have at most " + std::to_string(kMaxStrategyArcs) +
               " arcs, its sub-strategies inlined");
  }
}

SubStrategy readSubStrategy(const Field& field, Loader& loader) {
  SubStrategy sub;
  sub.path = readString(field);
  sub.graph = loader.load(yaml_io::readPath(field), &field);
  const ExpandedSize size = loader.sizeOf(*sub.graph);
  loader.count(size.nodes - 2, size.arcs, field);  // its start and target are the arc's ends
  return sub;
}

Arc readArc(const Field& field, const std::set<std::string>& nodes, Loader& loader) {
  const MapReader map(field, {"from", "to", "duration", "moving", "constraints", "strategy",
                              "allowed_contacts", "contact_depth"});
  Arc arc;
  arc.where = field.where();
  arc.duration_where = arc.where;
  arc.from = readNodeRef(map.required("from"), nodes);
  arc.to = readNodeRef(map.required("to"), nodes);
  if (const Field* duration = map.find("duration")) {
    arc.duration = readIntervals(*duration);
    if (!arc.duration.empty() && arc.duration.lower() < 0) duration->fail("negative duration");
    arc.duration_where = duration->where();
  }
  if (const Field* moving = map.find("moving")) {
    arc.moving = readList(*moving, "a list of group names", readString);
  }
  if (const Field* constraints = map.find("constraints")) {
    arc.constraints = readConstraints(*constraints);
  }
  if (const Field* strategy = map.find("strategy")) {
    arc.sub_strategy = readSubStrategy(*strategy, loader);
  }
  if (const Field* contacts = map.find("allowed_contacts")) {
    arc.allowed_contacts = readList(*contacts, "a list of pairs [A, B]", readContactPair);
  }
  if (const Field* depth = map.find("contact_depth")) {
    arc.contact_depth = yaml_io::readNumber(*depth);
    if (!(arc.contact_depth >= 0 && arc.contact_depth <= 1)) {
      depth->fail("contact_depth must lie in [0, 1] m");
    }
    if (arc.allowed_contacts.empty()) depth->fail("contact_depth without allowed_contacts");
  }
  return arc;
}

ConditionalArc readConditionalArc(const Field& field, const std::set<std::string>& nodes) {
  const MapReader map(field, {"from", "to", "priority", "condition"});
  ConditionalArc arc;
  arc.where = field.where();
  arc.from = readNodeRef(map.required("from"), nodes);
  arc.to = readNodeRef(map.required("to"), nodes);
  const Field& priority = map.required("priority");
  const long long value = yaml_io::readInteger(priority, std::numeric_limits<long long>::min(),
                                               std::numeric_limits<long long>::max());
  if (value < 0) priority.fail("negative priority");
  if (value > 1'000'000) priority.fail("priority too large (at most 1000000)");
  arc.priority = static_cast<int>(value);
  const Field& condition = map.required("condition");
  arc.condition = readConstraints(condition);
  if (arc.condition.empty()) condition.fail("empty condition");
  return arc;
}

StrategyGraph readGraph(const fs::path& file, const yaml_io::Document& document, Loader& loader) {
  const Field top = Field::root(document);
  if (!document.root.IsMap()) top.fail("a strategy file must be a mapping");
  const MapReader map(top, {"strategy", "robot", "scene", "nodes", "arcs", "conditional_arcs"});
  StrategyGraph graph;
  graph.source = file;
  graph.name = readString(map.required("strategy"));
  if (const Field* robot = map.find("robot")) graph.robot = yaml_io::readPath(*robot);
  if (const Field* scene = map.find("scene")) graph.scene = yaml_io::readPath(*scene);
  const Field& nodes = map.required("nodes");
  graph.nodes = readNodes(nodes);
  loader.count(graph.nodes.size(), 0, nodes);
  std::set<std::string> ids;
  for (const Node& node : graph.nodes) ids.insert(node.id);
  graph.arcs = readList(map.required("arcs"), "a list of arcs", [&](const Field& f) {
    loader.count(0, 1, f);
    return readArc(f, ids, loader);
  });
  if (const Field* conditional = map.find("conditional_arcs")) {
    graph.conditional_arcs =
        readList(*conditional, "a list of conditional arcs", [&](const Field& f) {
          loader.count(0, 1, f);
          return readConditionalArc(f, ids);
        });
  }
  checkStructure(graph);
  return graph;
}

std::string chainText(const std::vector<fs::path>& chain, const fs::path& last) {
  std::string text;
  for (const fs::path& p : chain) text += p.filename().string() + " -> ";
  return text + last.filename().string();
}

std::shared_ptr<const StrategyGraph> Loader::load(const fs::path& file, const Field* include) {
  std::error_code error;
  const fs::path canonical = fs::canonical(file, error);
  if (error || !yaml_io::isRegularFile(canonical)) {
    if (include) include->fail("sub-strategy file not found");
    throw InputError({file.string()}, "cannot read strategy file");
  }
  if (std::find(chain_.begin(), chain_.end(), canonical) != chain_.end()) {
    include->fail("sub-strategy includes itself: " + chainText(chain_, canonical));
  }
  if (const auto cached = cache_.find(canonical); cached != cache_.end()) return cached->second;
  if (chain_.size() > kMaxSubStrategyDepth) {
    include->fail("sub-strategies nested too deep: at most " +
                  std::to_string(kMaxSubStrategyDepth) + " levels below the top strategy");
  }
  const yaml_io::Document document = yaml_io::parseFile(file, "strategy file");
  chain_.push_back(canonical);
  counting_.emplace_back();
  auto graph = std::make_shared<const StrategyGraph>(readGraph(file, document, *this));
  sizes_.emplace(graph.get(), counting_.back());
  counting_.pop_back();
  chain_.pop_back();
  cache_.emplace(canonical, graph);
  return graph;
}

StrategyGraph Loader::read(const std::string& text, const fs::path& as_file) {
  const yaml_io::Document document = yaml_io::parseText(text, as_file, "strategy");
  counting_.emplace_back();
  StrategyGraph graph = readGraph(as_file, document, *this);
  counting_.pop_back();
  return graph;
}

}  // namespace

StrategyGraph parseStrategy(const std::string& text, const std::filesystem::path& as_file) {
  Loader loader;
  return loader.read(text, as_file);
}

StrategyGraph loadStrategy(const std::filesystem::path& file) {
  Loader loader;
  return *loader.load(file, nullptr);
}

}  // namespace stratagem::strategy
