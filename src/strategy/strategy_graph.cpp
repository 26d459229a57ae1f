#include "stratagem/strategy/strategy_graph.h"

#include <algorithm>
#include <array>
#include <map>
#include <set>
#include <sstream>
#include <utility>

#include "graph_algorithms.h"

namespace stratagem::strategy {

namespace {

constexpr std::array<std::pair<RegionType, std::string_view>, 4> kRegionNames{{
    {RegionType::kBox, "box"},
    {RegionType::kSphere, "sphere"},
    {RegionType::kCylinder, "cylinder"},
    {RegionType::kCone, "cone"},
}};

template <class Enum, std::size_t N>
std::string_view nameOf(const std::array<std::pair<Enum, std::string_view>, N>& names, Enum e) {
  for (const auto& [value, name] : names) {
    if (value == e) return name;
  }
  return "?";
}

template <class Enum, std::size_t N>
std::optional<Enum> valueOf(const std::array<std::pair<Enum, std::string_view>, N>& names,
                            std::string_view text) {
  for (const auto& [value, name] : names) {
    if (name == text) return value;
  }
  return std::nullopt;
}

std::string number(double v) {
  if (v >= infinityOf<double>()) return "inf";
  if (v <= -infinityOf<double>()) return "-inf";
  std::ostringstream out;
  out << v;
  return out.str();
}

/// "[a,b,c]" with an optional unit after each value.
std::string list(const std::vector<double>& values, std::string_view unit = {}) {
  std::string text = "[";
  for (std::size_t i = 0; i < values.size(); ++i) {
    if (i > 0) text += ",";
    text += number(values[i]);
    text += unit;
  }
  return text + "]";
}

std::string pair(const Interval<double>& i, std::string_view unit = {}) {
  return list({i.lo, i.hi}, unit);
}

bool unbounded(const Interval<double>& i) {
  return i.lo <= -infinityOf<double>() && i.hi >= infinityOf<double>();
}

std::string frameText(const Region& region) {
  std::string text = region.frame;
  if (!region.offset.isIdentity()) {
    const Pose& p = region.offset;
    text += "+(" + number(p.xyz.x()) + "," + number(p.xyz.y()) + "," + number(p.xyz.z()) + ";" +
            number(p.rpy_deg.x()) + "°," + number(p.rpy_deg.y()) + "°," + number(p.rpy_deg.z()) +
            "°)";
  }
  return text;
}

std::string regionText(const Region& region) {
  const std::string at = "@" + frameText(region);
  const std::string z = unbounded(region.z) ? "" : " z" + pair(region.z);
  switch (region.type) {
    case RegionType::kBox: {
      const std::string suffix = region.box_in_degrees ? "_deg" : "";
      return "box" + at + " min" + suffix + list(region.min) + " max" + suffix + list(region.max);
    }
    case RegionType::kSphere:
      return "sph" + at + " r" + pair(region.radius);
    case RegionType::kCylinder:
      return "cyl" + at + " r" + pair(region.radius) + z;
    case RegionType::kCone:
      return "cone" + at + " " + pair(region.half_angle_deg, "°") + z;
  }
  return "?";
}

[[noreturn]] void failAtNode(const Node& node, const std::string& problem) {
  throw InputError(node.where, problem, "id", node.id);
}

void checkNodes(const StrategyGraph& graph) {
  if (graph.nodes.size() < 2) {
    throw InputError({graph.source.string()}, "a strategy needs at least 2 nodes (start, target)",
                     "nodes", std::to_string(graph.nodes.size()));
  }
  std::set<std::string_view> ids;
  for (const Node& node : graph.nodes) {
    if (!ids.insert(node.id).second) failAtNode(node, "duplicate node id");
  }
}

void checkEnd(const StrategyGraph& graph, const SourceLocation& where, const std::string& key,
              const std::string& id) {
  if (!graph.findNode(id)) throw InputError(where, "undefined node", key, id);
}

void checkAcyclic(const StrategyGraph& graph, const detail::Adjacency& adjacency) {
  const auto cycle = detail::findCycle(adjacency);
  if (!cycle) return;
  std::string text;
  for (std::size_t node : *cycle) text += graph.nodes[node].id + " -> ";
  const std::string& first = graph.nodes[cycle->front()].id;
  const std::string& last = graph.nodes[cycle->back()].id;
  const auto closing = std::find_if(graph.arcs.begin(), graph.arcs.end(), [&](const Arc& arc) {
    return arc.from == last && arc.to == first;
  });
  throw InputError(closing->where, "arcs form a cycle " + text + first, "to", first);
}

void checkConnected(const StrategyGraph& graph, const detail::Adjacency& adjacency) {
  const auto from_start = detail::reachable(adjacency, 0, true);
  const auto to_target = detail::reachable(adjacency, graph.nodes.size() - 1, false);
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
    if (!from_start[i]) {
      failAtNode(graph.nodes[i],
                 "node not reachable by arcs from the start node '" + graph.start().id + "'");
    }
    if (!to_target[i]) {
      failAtNode(graph.nodes[i],
                 "node does not reach the target node '" + graph.target().id + "' by arcs");
    }
  }
}

}  // namespace

bool isAngular(Quantity quantity) {
  return quantity == Quantity::kOrientation || quantity == Quantity::kJoints;
}

std::string_view toString(RegionType type) { return nameOf(kRegionNames, type); }

std::optional<RegionType> regionTypeFromString(std::string_view name) {
  return valueOf(kRegionNames, name);
}

bool regionFitsQuantity(RegionType type, Quantity quantity) {
  if (isAngular(quantity)) return type == RegionType::kBox;
  if (type == RegionType::kCone) return isDirection(quantity) || quantity == Quantity::kPosition;
  return true;
}

const Node* StrategyGraph::findNode(std::string_view id) const {
  const auto index = nodeIndex(id);
  return index ? &nodes[*index] : nullptr;
}

std::optional<std::size_t> StrategyGraph::nodeIndex(std::string_view id) const {
  const auto it =
      std::find_if(nodes.begin(), nodes.end(), [&](const Node& node) { return node.id == id; });
  if (it == nodes.end()) return std::nullopt;
  return static_cast<std::size_t>(it - nodes.begin());
}

bool StrategyGraph::hasSubStrategies() const {
  return std::any_of(arcs.begin(), arcs.end(),
                     [](const Arc& arc) { return arc.sub_strategy.has_value(); });
}

bool StrategyGraph::changesWorld() const {
  return std::any_of(nodes.begin(), nodes.end(),
                     [](const Node& n) { return !n.attach.empty() || !n.detach.empty(); }) ||
         std::any_of(arcs.begin(), arcs.end(),
                     [](const Arc& a) { return !a.allowed_contacts.empty(); });
}

namespace {

/// One grasp or release of an object, at a node.
struct GraspEvent {
  std::size_t node = 0;                ///< index of the node
  const Attachment* attach = nullptr;  ///< the grasp, or null for a release
  const Detachment* detach = nullptr;  ///< the release, or null for a grasp
  const SourceLocation& where() const { return attach ? attach->where : detach->where; }
  const char* key() const { return attach ? "attach" : "detach"; }
};

/// Every object's grasps and releases, in node order.
std::map<std::string, std::vector<GraspEvent>> graspEvents(const StrategyGraph& graph) {
  std::map<std::string, std::vector<GraspEvent>> events;
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
    for (const Attachment& a : graph.nodes[i].attach) events[a.object].push_back({i, &a, nullptr});
    for (const Detachment& d : graph.nodes[i].detach) events[d.object].push_back({i, nullptr, &d});
  }
  return events;
}

/// InputError at the first grasp or release of an object whose order against another one of
/// that object the graph does not fix (neither node reaches the other).
void checkGraspOrder(const StrategyGraph& graph, const detail::Adjacency& adjacency) {
  for (const auto& [object, events] : graspEvents(graph)) {
    for (std::size_t a = 0; a < events.size(); ++a) {
      const auto after = detail::reachable(adjacency, events[a].node, true);
      for (std::size_t b = a + 1; b < events.size(); ++b) {
        if (after[events[b].node] ||
            detail::reachable(adjacency, events[b].node, true)[events[a].node])
          continue;
        throw InputError(events[b].where(),
                         "the order of this grasp or release of " + object +
                             " against the one at node " + graph.nodes[events[a].node].id +
                             " is not fixed by the arcs",
                         events[b].key(), object);
      }
    }
  }
}

/// InputError for a grasp or release of an object the scene lacks, or to a manipulator the
/// robot lacks.
void checkGraspNames(const StrategyGraph& graph, const GraspContext& context) {
  for (const Node& node : graph.nodes) {
    for (const Attachment& a : node.attach) {
      if (context.holder_at_start.count(a.object) == 0)
        throw InputError(a.where, "no object of that name in the scene", "attach", a.object);
      const auto& m = context.manipulators;
      if (std::find(m.begin(), m.end(), a.to) == m.end())
        throw InputError(a.where, "no manipulator of that name in the robot", "attach", a.to);
    }
    for (const Detachment& d : node.detach) {
      if (context.holder_at_start.count(d.object) == 0)
        throw InputError(d.where, "no object of that name in the scene", "detach", d.object);
    }
  }
}

}  // namespace

void checkGraspEvents(const StrategyGraph& graph, const GraspContext& context) {
  checkGraspNames(graph, context);
  const detail::Adjacency adjacency = detail::adjacencyOf(graph);
  for (auto& [object, events] : graspEvents(graph)) {
    // checkStructure fixed the order of one object's events: sort them by it
    std::stable_sort(events.begin(), events.end(), [&](const GraspEvent& x, const GraspEvent& y) {
      return x.node != y.node && detail::reachable(adjacency, x.node, true)[y.node];
    });
    bool held = !context.holder_at_start.at(object).empty();
    for (const GraspEvent& e : events) {
      if (e.attach && held)
        throw InputError(e.where(), "grasps " + object + ", which is already held", "attach",
                         object);
      if (e.detach && !held)
        throw InputError(e.where(), "releases " + object + ", which is not held", "detach", object);
      held = e.attach != nullptr;
    }
  }
}

void checkStructure(const StrategyGraph& graph) {
  checkNodes(graph);
  for (const Arc& arc : graph.arcs) {
    checkEnd(graph, arc.where, "from", arc.from);
    checkEnd(graph, arc.where, "to", arc.to);
  }
  for (const ConditionalArc& arc : graph.conditional_arcs) {
    checkEnd(graph, arc.where, "from", arc.from);
    checkEnd(graph, arc.where, "to", arc.to);
  }
  const detail::Adjacency adjacency = detail::adjacencyOf(graph);
  checkAcyclic(graph, adjacency);
  checkConnected(graph, adjacency);
  checkGraspOrder(graph, adjacency);
}

std::string nameOf(const Arc& arc) { return "arc " + arc.from + " -> " + arc.to; }

std::string nameOf(const Node& node) { return "node " + node.id; }

std::string toShortString(const DomainConstraint& constraint) {
  return constraint.object + " " + std::string(toString(constraint.quantity)) + " ∈ " +
         regionText(constraint.region);
}

}  // namespace stratagem::strategy
