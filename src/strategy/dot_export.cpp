#include "stratagem/strategy/dot_export.h"

#include <cmath>

namespace stratagem::strategy {

namespace {

/// A DOT double-quoted string of the lines, joined by centred line breaks.
std::string quoted(const std::vector<std::string>& lines) {
  std::string text = "\"";
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i > 0) text += "\\n";
    for (char c : lines[i]) {
      if (c == '"' || c == '\\') text += '\\';
      text += (c == '\n') ? ' ' : c;
    }
  }
  return text + "\"";
}

std::string quoted(const std::string& line) { return quoted(std::vector<std::string>{line}); }

void addConstraints(std::vector<std::string>& lines,
                    const std::vector<DomainConstraint>& constraints) {
  for (const DomainConstraint& c : constraints) lines.push_back(toShortString(c));
}

/// A node: a circle holding its id and window, its constraints beside it (as in the paper's
/// figures, where a constrained circle would grow too large).
std::string nodeLine(const StrategyGraph& graph, const Node& node) {
  const bool start = &node == &graph.start();
  const bool target = &node == &graph.target();
  std::vector<std::string> inside{node.id};
  if (node.window) inside.push_back("t ∈ " + node.window->toString() + " s");
  std::vector<std::string> beside;
  if (start || target) beside.push_back(start ? "x_s" : "x_t");
  addConstraints(beside, node.constraints);
  for (const Attachment& a : node.attach) beside.push_back("grasp " + a.object + " by " + a.to);
  for (const Detachment& d : node.detach) beside.push_back("release " + d.object);
  std::string attributes = "label=" + quoted(inside);
  if (!beside.empty()) attributes += ", xlabel=" + quoted(beside);
  if (!node.attach.empty() || !node.detach.empty())
    attributes += ", penwidth=2.5, color=\"#2e7d32\"";
  if (start || target) {
    attributes += std::string(", shape=doublecircle, style=\"bold,filled\", fillcolor=") +
                  (start ? "\"#cfe2ff\"" : "\"#ffe0b2\"");
  }
  return "  " + quoted(node.id) + " [" + attributes + "];\n";
}

std::string arcLine(const Arc& arc) {
  std::vector<std::string> lines;
  if (arc.sub_strategy) lines.push_back("strategy " + arc.sub_strategy->graph->name);
  lines.push_back(arc.duration.toString() + " s");
  if (arc.moving) {
    std::string moving = "moving:";
    for (const std::string& group : *arc.moving) moving += " " + group;
    lines.push_back(arc.moving->empty() ? "moving: none" : moving);
  }
  addConstraints(lines, arc.constraints);
  for (const ContactPair& p : arc.allowed_contacts) {
    lines.push_back("contact " + p.first + " ~ " + p.second + " ≤ " +
                    std::to_string(static_cast<int>(std::lround(arc.contact_depth * 1000))) +
                    " mm");
  }
  const std::string style = arc.sub_strategy ? ", style=\"bold,dotted\"" : "";
  return "  " + quoted(arc.from) + " -> " + quoted(arc.to) + " [label=" + quoted(lines) + style +
         "];\n";
}

std::string conditionalLine(const ConditionalArc& arc) {
  std::vector<std::string> lines;
  addConstraints(lines, arc.condition);
  return "  " + quoted(arc.from) + " -> " + quoted(arc.to) + " [label=" + quoted(lines) +
         ", taillabel=" + quoted(std::to_string(arc.priority)) +
         ", style=dashed, color=grey55, fontcolor=grey40, constraint=false];\n";
}

}  // namespace

std::string toDot(const StrategyGraph& graph) {
  std::string dot = "digraph " + quoted(graph.name) + " {\n";
  dot += "  rankdir=LR;\n";
  dot += "  node [shape=circle, fontname=\"Helvetica\", fontsize=10];\n";
  dot += "  edge [fontname=\"Helvetica\", fontsize=9];\n";
  for (const Node& node : graph.nodes) dot += nodeLine(graph, node);
  for (const Arc& arc : graph.arcs) dot += arcLine(arc);
  for (const ConditionalArc& arc : graph.conditional_arcs) dot += conditionalLine(arc);
  return dot + "}\n";
}

}  // namespace stratagem::strategy
