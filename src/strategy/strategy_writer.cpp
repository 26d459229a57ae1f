#include <fstream>

#include "stratagem/core/file_output.h"
#include "stratagem/strategy/strategy_io.h"
#include "stratagem/yaml_io/yaml_writer.h"

namespace stratagem::strategy {

namespace {

namespace fs = std::filesystem;
using yaml_io::emitNumbers;
using yaml_io::emitPair;

/// Writes `key: ` (the value comes next).
void key(YAML::Emitter& out, const char* name) { out << YAML::Key << name << YAML::Value; }

/// [l, u] for one interval, [[l1, u1], ...] for several, as readIntervals reads them.
void emitIntervals(YAML::Emitter& out, const TimeUnion& set, const char* what) {
  if (set.empty()) throw UsageError(std::string("strategyYaml: an empty ") + what);
  if (set.intervals().size() == 1) return emitPair(out, set.intervals().front());
  out << YAML::Flow << YAML::BeginSeq;
  for (const Interval<double>& interval : set.intervals()) emitPair(out, interval);
  out << YAML::EndSeq;
}

/// Whether [lo, hi] is (-inf, inf), the default `z` range.
bool isUnbounded(const Interval<double>& i) {
  return i.lo == -infinityOf<double>() && i.hi == infinityOf<double>();
}

void emitBox(YAML::Emitter& out, const Region& region) {
  key(out, region.box_in_degrees ? "min_deg" : "min");
  emitNumbers(out, region.min);
  key(out, region.box_in_degrees ? "max_deg" : "max");
  emitNumbers(out, region.max);
}

/// The keys of the region's type (typeKeys in strategy_io.cpp).
void emitShape(YAML::Emitter& out, const Region& region) {
  switch (region.type) {
    case RegionType::kBox:
      emitBox(out, region);
      return;
    case RegionType::kSphere:
    case RegionType::kCylinder:
      key(out, "radius");
      emitPair(out, region.radius);
      break;
    case RegionType::kCone:
      key(out, "half_angle_deg");
      emitPair(out, region.half_angle_deg);
      break;
  }
  if (region.type != RegionType::kSphere && !isUnbounded(region.z)) {
    key(out, "z");
    emitPair(out, region.z);
  }
}

void emitRegion(YAML::Emitter& out, const Region& region) {
  out << YAML::Flow << YAML::BeginMap;
  key(out, "type");
  out << std::string(toString(region.type));
  if (region.frame != "world") {
    key(out, "frame");
    out << region.frame;
  }
  if (!region.offset.isIdentity()) {
    key(out, "offset");
    yaml_io::emitPose(out, region.offset);
  }
  emitShape(out, region);
  out << YAML::EndMap;
}

void emitConstraints(YAML::Emitter& out, const char* name,
                     const std::vector<DomainConstraint>& constraints) {
  key(out, name);
  out << YAML::BeginSeq;
  for (const DomainConstraint& c : constraints) {
    out << YAML::Flow << YAML::BeginMap;
    key(out, "object");
    out << c.object;
    key(out, "quantity");
    out << std::string(toString(c.quantity));
    key(out, "region");
    emitRegion(out, c.region);
    out << YAML::EndMap;
  }
  out << YAML::EndSeq;
}

void emitNode(YAML::Emitter& out, const Node& node) {
  out << YAML::BeginMap;
  key(out, "id");
  out << node.id;
  if (node.window) {
    key(out, "time");
    emitIntervals(out, *node.window, "node window");
  }
  if (!node.constraints.empty()) emitConstraints(out, "constraints", node.constraints);
  if (!node.attach.empty()) {
    key(out, "attach");
    out << YAML::BeginSeq;
    for (const Attachment& a : node.attach) {
      out << YAML::Flow << YAML::BeginMap << YAML::Key << "object" << YAML::Value << a.object
          << YAML::Key << "to" << YAML::Value << a.to << YAML::EndMap;
    }
    out << YAML::EndSeq;
  }
  if (!node.detach.empty()) {
    key(out, "detach");
    out << YAML::Flow << YAML::BeginSeq;
    for (const Detachment& d : node.detach) out << d.object;
    out << YAML::EndSeq;
  }
  out << YAML::EndMap;
}

/// The file a sub-strategy arc names, relative to `folder`.
std::string subStrategyPath(const SubStrategy& sub, const fs::path& folder) {
  if (sub.graph->source.empty()) return sub.path;
  return yaml_io::pathText(sub.graph->source, folder);
}

void emitArc(YAML::Emitter& out, const Arc& arc, const fs::path& folder) {
  out << YAML::BeginMap;
  key(out, "from");
  out << arc.from;
  key(out, "to");
  out << arc.to;
  if (arc.duration != TimeUnion(0.0, infinityOf<double>())) {
    key(out, "duration");
    emitIntervals(out, arc.duration, "arc duration");
  }
  if (arc.moving) {
    key(out, "moving");
    out << YAML::Flow << *arc.moving;
  }
  if (!arc.constraints.empty()) emitConstraints(out, "constraints", arc.constraints);
  if (arc.sub_strategy) {
    key(out, "strategy");
    out << subStrategyPath(*arc.sub_strategy, folder);
  }
  if (!arc.allowed_contacts.empty()) {
    key(out, "allowed_contacts");
    out << YAML::Flow << YAML::BeginSeq;
    for (const ContactPair& p : arc.allowed_contacts) {
      out << YAML::BeginSeq << p.first << p.second << YAML::EndSeq;
    }
    out << YAML::EndSeq;
    key(out, "contact_depth");
    yaml_io::emitNumber(out, arc.contact_depth);
  }
  out << YAML::EndMap;
}

void emitConditionalArc(YAML::Emitter& out, const ConditionalArc& arc) {
  out << YAML::BeginMap;
  key(out, "from");
  out << arc.from;
  key(out, "to");
  out << arc.to;
  key(out, "priority");
  out << arc.priority;
  emitConstraints(out, "condition", arc.condition);
  out << YAML::EndMap;
}

/// Writes `name:` and the list of `items`, each by `emit(out, item)`.
template <class Item, class Emit>
void emitList(YAML::Emitter& out, const char* name, const std::vector<Item>& items, Emit emit) {
  key(out, name);
  out << YAML::BeginSeq;
  for (const Item& item : items) emit(out, item);
  out << YAML::EndSeq;
}

}  // namespace

std::string strategyYaml(const StrategyGraph& graph, const std::filesystem::path& folder) {
  YAML::Emitter out;
  out << YAML::BeginMap;
  key(out, "strategy");
  out << graph.name;
  for (const auto& [name, path] : {std::pair{"robot", &graph.robot}, {"scene", &graph.scene}}) {
    if (path->empty()) continue;
    key(out, name);
    out << yaml_io::pathText(*path, folder);
  }
  emitList(out, "nodes", graph.nodes, emitNode);
  emitList(out, "arcs", graph.arcs,
           [&](YAML::Emitter& o, const Arc& arc) { emitArc(o, arc, folder); });
  if (!graph.conditional_arcs.empty()) {
    emitList(out, "conditional_arcs", graph.conditional_arcs, emitConditionalArc);
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

void writeStrategy(const std::filesystem::path& file, const StrategyGraph& graph) {
  const std::string text = strategyYaml(graph, file.parent_path());
  writeFileAtomically(file, text);
}

}  // namespace stratagem::strategy
