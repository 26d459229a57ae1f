#include "stratagem/strategy/hierarchy.h"

#include <algorithm>
#include <iterator>
#include <map>
#include <set>

namespace stratagem::strategy {

namespace {

/// The expanded graph being built: the outer nodes, the inlined nodes to put after each outer
/// node, arcs and conditional arcs.
struct Builder {
  std::vector<Node> nodes;
  std::map<std::string, std::vector<Node>> inlined_after;
  std::vector<Arc> arcs;
  std::vector<ConditionalArc> conditional_arcs;
  std::set<std::string> prefixes;

  Node& node(const std::string& id) {
    return *std::find_if(nodes.begin(), nodes.end(), [&](const Node& n) { return n.id == id; });
  }

  /// `name`, or name_2, name_3, ... : a prefix not used yet and not starting an outer id.
  std::string uniquePrefix(const std::string& name) {
    std::string prefix = name;
    for (int k = 2; taken(prefix); ++k) prefix = name + "_" + std::to_string(k);
    prefixes.insert(prefix);
    return prefix;
  }

  bool taken(const std::string& prefix) const {
    return prefixes.count(prefix) > 0 ||
           std::any_of(nodes.begin(), nodes.end(), [&](const Node& n) {
             return n.id == prefix || n.id.starts_with(prefix + "/");
           });
  }

  std::vector<Node> assemble() {
    std::vector<Node> result;
    for (Node& outer : nodes) {
      result.push_back(std::move(outer));
      auto& after = inlined_after[result.back().id];
      std::move(after.begin(), after.end(), std::back_inserter(result));
    }
    return result;
  }
};

/// An arc from -> to holding only a duration, at `where`.
Arc durationArc(const std::string& from, const std::string& to, const TimeUnion& duration,
                const SourceLocation& where) {
  Arc arc;
  arc.from = from;
  arc.to = to;
  arc.duration = duration;
  arc.where = where;
  arc.duration_where = where;
  return arc;
}

bool saysNothing(const Arc& arc) {
  return arc.duration == TimeUnion(0.0, infinityOf<double>()) && arc.constraints.empty() &&
         !arc.moving && arc.allowed_contacts.empty();
}

template <class T>
void append(std::vector<T>& to, const std::vector<T>& more) {
  to.insert(to.end(), more.begin(), more.end());
}

/// Adds a sub-strategy end node's constraints, grasps and releases to the node it merges into.
void mergeEnd(Node& into, const Node& end) {
  append(into.constraints, end.constraints);
  append(into.attach, end.attach);
  append(into.detach, end.detach);
}

void requireStartAtZero(const Node& start) {
  if (start.window && !start.window->contains(0.0)) {
    throw InputError(start.window_where,
                     "the window of a sub-strategy's start node must contain 0, its start time",
                     "time", start.window->toString());
  }
}

/// Inlines the expanded sub-strategy `sub` of `arc` into the builder.
void inlineSub(const Arc& arc, const StrategyGraph& sub, Builder& builder) {
  const std::string prefix = builder.uniquePrefix(sub.name);
  const auto rename = [&](const std::string& id) {
    if (id == sub.start().id) return arc.from;
    if (id == sub.target().id) return arc.to;
    return prefix + "/" + id;
  };
  requireStartAtZero(sub.start());
  mergeEnd(builder.node(arc.from), sub.start());
  mergeEnd(builder.node(arc.to), sub.target());
  if (!saysNothing(arc)) {
    Arc own = arc;
    own.sub_strategy.reset();
    builder.arcs.push_back(std::move(own));
  }
  for (Arc inner : sub.arcs) {
    inner.from = rename(inner.from);
    inner.to = rename(inner.to);
    builder.arcs.push_back(std::move(inner));
  }
  for (std::size_t i = 1; i < sub.nodes.size(); ++i) {
    Node node = sub.nodes[i];
    node.id = rename(node.id);
    if (node.window) {
      builder.arcs.push_back(durationArc(arc.from, node.id, *node.window, node.window_where));
    }
    if (i + 1 == sub.nodes.size()) continue;  // the target merged into arc.to
    node.window.reset();
    node.window_where = {};
    builder.inlined_after[arc.from].push_back(std::move(node));
  }
  for (ConditionalArc conditional : sub.conditional_arcs) {
    conditional.from = rename(conditional.from);
    conditional.to = rename(conditional.to);
    builder.conditional_arcs.push_back(std::move(conditional));
  }
}

}  // namespace

StrategyGraph expandHierarchy(const StrategyGraph& graph) {
  Builder builder;
  builder.nodes = graph.nodes;
  builder.conditional_arcs = graph.conditional_arcs;
  for (const Arc& arc : graph.arcs) {
    if (arc.sub_strategy) {
      inlineSub(arc, expandHierarchy(*arc.sub_strategy->graph), builder);
    } else {
      builder.arcs.push_back(arc);
    }
  }
  StrategyGraph result;
  result.name = graph.name;
  result.source = graph.source;
  result.robot = graph.robot;
  result.scene = graph.scene;
  result.nodes = builder.assemble();
  result.arcs = std::move(builder.arcs);
  result.conditional_arcs = std::move(builder.conditional_arcs);
  return result;
}

}  // namespace stratagem::strategy
