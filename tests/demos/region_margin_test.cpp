#include "stratagem/demos/region_margin.h"

#include <gtest/gtest.h>

#include <limits>

#include "stratagem/core/error.h"

namespace stratagem::demos {
namespace {

strategy::DomainConstraint constraintWith(strategy::Region region) {
  strategy::DomainConstraint c;
  c.object = "Cup";
  c.region = std::move(region);
  return c;
}

/// start -> end with node constraints (a box and a cap of 10 degrees) and arc constraints (a
/// ring of cone, a cylinder and a spherical shell).
strategy::StrategyGraph twoNodes() {
  const double inf = std::numeric_limits<double>::infinity();
  strategy::StrategyGraph graph;
  graph.nodes.resize(2);
  graph.nodes[0].id = "start";
  graph.nodes[1].id = "end";
  strategy::Region box;
  box.min = {0.0, -inf, 1.0};
  box.max = {1.0, 2.0, 1.0};
  strategy::Region upright;
  upright.type = strategy::RegionType::kCone;
  upright.half_angle_deg = {0, 10};
  graph.nodes[1].constraints = {constraintWith(box), constraintWith(upright)};
  strategy::Region tilted = upright;
  tilted.half_angle_deg = {60, 180};
  strategy::Region cylinder;
  cylinder.type = strategy::RegionType::kCylinder;
  cylinder.radius = {0, 0.03};
  cylinder.z = {0.02, 0.30};
  strategy::Region shell;
  shell.type = strategy::RegionType::kSphere;
  shell.radius = {0.1, 0.2};
  graph.arcs.resize(1);
  graph.arcs[0].from = "start";
  graph.arcs[0].to = "end";
  graph.arcs[0].constraints = {constraintWith(tilted), constraintWith(cylinder),
                               constraintWith(shell)};
  return graph;
}

TEST(RegionMarginTest, NarrowsCapsRingsRoundRegionsAboutTheirCentreAndNodeBoxes) {
  const strategy::StrategyGraph graph = twoNodes();
  strategy::StrategyGraph wide_cap = graph;
  wide_cap.arcs[0].constraints[0].region.half_angle_deg = {0, 135};
  const strategy::StrategyGraph narrowed = withRegionMargin(graph, 0.1);
  EXPECT_DOUBLE_EQ(narrowed.nodes[1].constraints[1].region.half_angle_deg.lo, 0);
  EXPECT_DOUBLE_EQ(narrowed.nodes[1].constraints[1].region.half_angle_deg.hi, 9);
  const auto& box = narrowed.nodes[1].constraints[0].region;  // a node's box: finite widths
  EXPECT_DOUBLE_EQ(box.min[0], 0.1);
  EXPECT_DOUBLE_EQ(box.max[0], 0.9);
  EXPECT_EQ(box.min[1], -std::numeric_limits<double>::infinity());
  EXPECT_DOUBLE_EQ(box.max[1], 2.0);
  EXPECT_DOUBLE_EQ(box.min[2], 1.0);
  EXPECT_DOUBLE_EQ(box.max[2], 1.0);
  const auto& arc = narrowed.arcs[0].constraints;
  EXPECT_DOUBLE_EQ(arc[0].region.half_angle_deg.lo, 72);  // a ring [60, 180]
  EXPECT_DOUBLE_EQ(arc[0].region.half_angle_deg.hi, 168);
  EXPECT_DOUBLE_EQ(arc[1].region.radius.lo, 0);  // a cylinder about an axis
  EXPECT_DOUBLE_EQ(arc[1].region.radius.hi, 0.027);
  EXPECT_EQ(arc[1].region.z, graph.arcs[0].constraints[1].region.z);
  EXPECT_EQ(arc[2].region, graph.arcs[0].constraints[2].region);  // a shell
  EXPECT_EQ(withRegionMargin(wide_cap, 0.1).arcs[0].constraints[0].region,
            wide_cap.arcs[0].constraints[0].region);
  strategy::StrategyGraph arc_box = graph;  // an arc's box bounds the way: kept
  arc_box.arcs[0].constraints.push_back(graph.nodes[1].constraints[0]);
  EXPECT_EQ(withRegionMargin(arc_box, 0.1).arcs[0].constraints.back().region,
            graph.nodes[1].constraints[0].region);
  strategy::StrategyGraph node_cylinder = graph;  // a node's cylinder: its height too
  node_cylinder.nodes[1].constraints.push_back(graph.arcs[0].constraints[1]);
  const strategy::Region held =
      withRegionMargin(node_cylinder, 0.1).nodes[1].constraints.back().region;
  EXPECT_DOUBLE_EQ(held.radius.hi, 0.027);
  EXPECT_DOUBLE_EQ(held.z.lo, 0.048);
  EXPECT_DOUBLE_EQ(held.z.hi, 0.272);
  strategy::StrategyGraph timed = graph;  // durations: each finite interval
  timed.arcs[0].duration = TimeUnion({{1, 2}, {4, std::numeric_limits<double>::infinity()}});
  EXPECT_EQ(withRegionMargin(timed, 0.1).arcs[0].duration,
            TimeUnion({{1.1, 1.9}, {4, std::numeric_limits<double>::infinity()}}));
}

TEST(RegionMarginTest, NarrowsAnArcsCylinderHeightWhereItStartsInsideTheSameCylinder) {
  // start -> above -> tilted -> down: the cylinder of the node `above` holds on the arcs out of
  // it and the next; the arc from the free start keeps its height, the arc into `down` reaches
  // down's lower heights.
  strategy::Region cylinder;
  cylinder.type = strategy::RegionType::kCylinder;
  cylinder.radius = {0, 0.03};
  cylinder.z = {0.02, 0.30};
  strategy::Region low = cylinder;
  low.z = {0.0, 0.01};
  strategy::StrategyGraph graph;
  for (const char* id : {"start", "above", "tilted", "down"}) {
    strategy::Node node;
    node.id = id;
    graph.nodes.push_back(node);
  }
  graph.nodes[1].constraints = {constraintWith(cylinder)};
  graph.nodes[3].constraints = {constraintWith(low)};
  for (std::size_t k = 0; k + 1 < graph.nodes.size(); ++k) {
    strategy::Arc arc;
    arc.from = graph.nodes[k].id;
    arc.to = graph.nodes[k + 1].id;
    arc.constraints = {constraintWith(cylinder)};
    graph.arcs.push_back(arc);
  }
  const strategy::StrategyGraph narrowed = withRegionMargin(graph, 0.1);
  const auto height = [&](std::size_t arc) { return narrowed.arcs[arc].constraints[0].region.z; };
  EXPECT_EQ(height(0), cylinder.z);
  EXPECT_DOUBLE_EQ(height(1).lo, 0.048);
  EXPECT_DOUBLE_EQ(height(1).hi, 0.272);
  EXPECT_DOUBLE_EQ(height(2).lo, 0.001);  // down's narrowed [0.001, 0.009]
  EXPECT_DOUBLE_EQ(height(2).hi, 0.272);
  strategy::StrategyGraph other_frame = graph;  // another cylinder: kept
  other_frame.arcs[1].constraints[0].region.frame = "Cup";
  EXPECT_EQ(withRegionMargin(other_frame, 0.1).arcs[1].constraints[0].region.z, cylinder.z);
}

TEST(RegionMarginTest, NarrowsAnArcsOrientationBoxAndABoxBetweenTwoNodesOfTheSameBox) {
  // start -> down -> end: the Cup level within 5 degrees on both arcs; the arc down -> end a
  // corridor z in [0.07, 0.09] between the nodes' boxes of the same height, the arc into down
  // a descent (down's box alone): kept.
  strategy::Region level;
  level.box_in_degrees = true;
  level.min = {-5, -5, 85};
  level.max = {5, 5, 95};
  strategy::Region corridor;
  corridor.min = {-0.25, -0.5, 0.07};
  corridor.max = {0.25, 0.5, 0.09};
  strategy::Region place = corridor;
  place.min = {0.0, 0.0, 0.07};
  place.max = {0.1, 0.1, 0.09};
  strategy::StrategyGraph graph;
  for (const char* id : {"start", "down", "end"}) {
    strategy::Node node;
    node.id = id;
    graph.nodes.push_back(node);
  }
  strategy::DomainConstraint orientation = constraintWith(level);
  orientation.quantity = Quantity::kOrientation;
  graph.nodes[1].constraints = {constraintWith(place)};
  graph.nodes[2].constraints = {constraintWith(place)};
  for (std::size_t k = 0; k + 1 < graph.nodes.size(); ++k) {
    strategy::Arc arc;
    arc.from = graph.nodes[k].id;
    arc.to = graph.nodes[k + 1].id;
    arc.constraints = {orientation, constraintWith(corridor)};
    graph.arcs.push_back(arc);
  }
  const strategy::StrategyGraph narrowed = withRegionMargin(graph, 0.1);
  const strategy::Region& turned = narrowed.arcs[0].constraints[0].region;
  EXPECT_DOUBLE_EQ(turned.min[0], -4);
  EXPECT_DOUBLE_EQ(turned.max[1], 4);
  EXPECT_DOUBLE_EQ(turned.min[2], 86);
  EXPECT_EQ(narrowed.arcs[0].constraints[1].region, corridor);  // the descent: whole
  const strategy::Region& way = narrowed.arcs[1].constraints[1].region;
  EXPECT_DOUBLE_EQ(way.min[0], -0.2);
  EXPECT_DOUBLE_EQ(way.max[1], 0.4);
  EXPECT_DOUBLE_EQ(way.min[2], 0.072);  // the nodes' narrowed height, no less
  EXPECT_DOUBLE_EQ(way.max[2], 0.088);
  strategy::StrategyGraph wide_place = graph;  // a node's box reaching past the narrowed arc
  wide_place.nodes[2].constraints[0].region.max[0] = 0.25;
  EXPECT_DOUBLE_EQ(withRegionMargin(wide_place, 0.1).arcs[1].constraints[1].region.max[0], 0.225);
}

TEST(RegionMarginTest, ZeroKeepsTheStrategyAndAFractionOfHalfOrMoreIsRefused) {
  const strategy::StrategyGraph graph = twoNodes();
  const strategy::StrategyGraph same = withRegionMargin(graph, 0);
  EXPECT_EQ(same.nodes[1].constraints[0].region, graph.nodes[1].constraints[0].region);
  EXPECT_EQ(same.arcs[0].constraints[1].region, graph.arcs[0].constraints[1].region);
  EXPECT_THROW(withRegionMargin(graph, 0.5), UsageError);
  EXPECT_THROW(withRegionMargin(graph, -0.1), UsageError);
}

}  // namespace
}  // namespace stratagem::demos
