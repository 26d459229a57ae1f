#include "stratagem/strategy/decomposition.h"

#include <algorithm>

#include "graph_algorithms.h"

namespace stratagem::strategy {

namespace {

/// Whether the world changes at node i: it grasps or releases, or an arc that allows contacts
/// begins or ends there.
bool changesWorldAt(const StrategyGraph& graph, std::size_t i) {
  const Node& node = graph.nodes[i];
  if (!node.attach.empty() || !node.detach.empty()) return true;
  return std::any_of(graph.arcs.begin(), graph.arcs.end(), [&](const Arc& arc) {
    return !arc.allowed_contacts.empty() && (arc.from == node.id || arc.to == node.id);
  });
}

/// The cut nodes of the graph, in path order.
std::vector<std::size_t> cutNodes(const StrategyGraph& graph, const detail::Adjacency& adjacency) {
  const std::size_t target = graph.nodes.size() - 1;
  std::vector<std::size_t> cuts;
  for (std::size_t i = 1; i < target; ++i) {
    if (graph.nodes[i].constraints.empty() && !changesWorldAt(graph, i)) continue;
    if (!detail::reachable(adjacency, 0, true, i)[target]) cuts.push_back(i);
  }
  // Cut nodes lie on every path, so each one's ancestors include the earlier ones'.
  const auto ancestors = [&](std::size_t node) {
    const auto before = detail::reachable(adjacency, node, false);
    return std::count(before.begin(), before.end(), true);
  };
  std::sort(cuts.begin(), cuts.end(),
            [&](std::size_t a, std::size_t b) { return ancestors(a) < ancestors(b); });
  return cuts;
}

bool holdsBoth(const StrategyGraph& segment, const std::string& from, const std::string& to) {
  return segment.findNode(from) && segment.findNode(to);
}

StrategyGraph segmentBetween(const StrategyGraph& graph, const detail::Adjacency& adjacency,
                             std::size_t first, std::size_t last) {
  StrategyGraph segment;
  segment.source = graph.source;
  segment.robot = graph.robot;
  segment.scene = graph.scene;
  const auto after_first = detail::reachable(adjacency, first, true);
  const auto before_last = detail::reachable(adjacency, last, false);
  segment.nodes.push_back(graph.nodes[first]);
  for (std::size_t i = 0; i < graph.nodes.size(); ++i) {
    if (i != first && i != last && after_first[i] && before_last[i]) {
      segment.nodes.push_back(graph.nodes[i]);
    }
  }
  segment.nodes.push_back(graph.nodes[last]);
  for (const Arc& arc : graph.arcs) {
    if (holdsBoth(segment, arc.from, arc.to)) segment.arcs.push_back(arc);
  }
  return segment;
}

}  // namespace

std::vector<StrategyGraph> decomposeAtCutNodes(const StrategyGraph& graph) {
  const detail::Adjacency adjacency = detail::adjacencyOf(graph);
  std::vector<std::size_t> bounds = cutNodes(graph, adjacency);
  if (bounds.empty()) return {graph};
  bounds.insert(bounds.begin(), 0);
  bounds.push_back(graph.nodes.size() - 1);
  std::vector<StrategyGraph> segments;
  for (std::size_t k = 0; k + 1 < bounds.size(); ++k) {
    segments.push_back(segmentBetween(graph, adjacency, bounds[k], bounds[k + 1]));
    segments.back().name = graph.name + "#" + std::to_string(k + 1);
  }
  for (const ConditionalArc& arc : graph.conditional_arcs) {
    const auto home = std::find_if(segments.begin(), segments.end(), [&](const StrategyGraph& s) {
      return holdsBoth(s, arc.from, arc.to);
    });
    if (home != segments.end()) home->conditional_arcs.push_back(arc);
  }
  return segments;
}

}  // namespace stratagem::strategy
