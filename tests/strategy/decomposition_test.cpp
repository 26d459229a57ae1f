#include "stratagem/strategy/decomposition.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "stratagem/strategy/hierarchy.h"
#include "stratagem/strategy/strategy_io.h"
#include "test_support.h"

namespace stratagem::strategy {
namespace {

using test_support::arc;
using test_support::arcsOf;
using test_support::graphOf;
using test_support::idsOf;
using test_support::node;
using ::testing::ElementsAre;

TEST(DecompositionTest, SplitsAtConstrainedNodesOnEveryPath) {
  // a is constrained but bypassed through b; d is on every path but unconstrained; c is a cut.
  StrategyGraph g = graphOf(
      {node("s"), node("a", "A"), node("b"), node("c", "C"), node("d"), node("t", "T")},
      {arc("s", "a"), arc("s", "b"), arc("a", "c"), arc("b", "c"), arc("c", "d"), arc("d", "t")},
      "dag");
  g.nodes[4].window = TimeUnion(5, 8);
  g.conditional_arcs.push_back({"a", "b", 1, {test_support::sphereOn("F1")}, {}});
  g.conditional_arcs.push_back({"b", "d", 1, {test_support::sphereOn("F1")}, {}});
  const std::vector<StrategyGraph> parts = decomposeAtCutNodes(g);
  ASSERT_EQ(parts.size(), 2u);
  EXPECT_EQ(parts[0].name, "dag#1");
  EXPECT_THAT(idsOf(parts[0]), ElementsAre("s", "a", "b", "c"));
  EXPECT_THAT(arcsOf(parts[0]), ElementsAre("s->a", "s->b", "a->c", "b->c"));
  EXPECT_EQ(parts[1].name, "dag#2");
  EXPECT_THAT(idsOf(parts[1]), ElementsAre("c", "d", "t"));
  EXPECT_THAT(arcsOf(parts[1]), ElementsAre("c->d", "d->t"));
  // The cut node keeps its constraints on both sides; windows stay absolute.
  EXPECT_EQ(parts[0].target().constraints.size(), 1u);
  EXPECT_EQ(parts[1].start().constraints.size(), 1u);
  EXPECT_EQ(parts[1].findNode("d")->window, TimeUnion(5, 8));
  // Conditional arcs inside a segment stay; the one crossing segments is left out.
  ASSERT_EQ(parts[0].conditional_arcs.size(), 1u);
  EXPECT_EQ(parts[0].conditional_arcs[0].to, "b");
  EXPECT_TRUE(parts[1].conditional_arcs.empty());
  for (const StrategyGraph& part : parts) EXPECT_NO_THROW(checkStructure(part));
}

TEST(DecompositionTest, OrdersCutNodesAlongThePathWhateverTheListOrder) {
  const StrategyGraph g = graphOf({node("s"), node("y", "Y"), node("x", "X"), node("t")},
                                  {arc("s", "x"), arc("x", "y"), arc("y", "t")});
  const std::vector<StrategyGraph> parts = decomposeAtCutNodes(g);
  ASSERT_EQ(parts.size(), 3u);
  EXPECT_THAT(idsOf(parts[0]), ElementsAre("s", "x"));
  EXPECT_THAT(idsOf(parts[1]), ElementsAre("x", "y"));
  EXPECT_THAT(idsOf(parts[2]), ElementsAre("y", "t"));
}

TEST(DecompositionTest, AGraphWithoutCutNodesIsOneSegment) {
  const StrategyGraph g = graphOf({node("s"), node("a", "A"), node("b"), node("t")},
                                  {arc("s", "a"), arc("s", "b"), arc("a", "t"), arc("b", "t")});
  const std::vector<StrategyGraph> parts = decomposeAtCutNodes(g);
  ASSERT_EQ(parts.size(), 1u);
  EXPECT_EQ(parts[0].name, "g");
  EXPECT_EQ(idsOf(parts[0]), idsOf(g));
}

TEST(DecompositionTest, LinearisesTheExamples) {
  const auto pour_in =
      decomposeAtCutNodes(loadStrategy(test_support::exampleStrategy("pour_in.yaml")));
  ASSERT_EQ(pour_in.size(), 5u);
  EXPECT_THAT(idsOf(pour_in[1]), ElementsAre("cup_placed", "above_cup"));
  const auto powerful = decomposeAtCutNodes(
      expandHierarchy(loadStrategy(test_support::exampleStrategy("powerful_pouring.yaml"))));
  // The arc's own duration and the inner window bypass the inner nodes: no cut there.
  ASSERT_EQ(powerful.size(), 5u);
  EXPECT_THAT(idsOf(powerful[2]), ElementsAre("above_cup", "pouring/away", "pouring/tilted_away",
                                              "pouring/at_cup", "tilted"));
  const auto grasp =
      decomposeAtCutNodes(loadStrategy(test_support::exampleStrategy("force_grasp.yaml")));
  // descend_done has node constraints: a cut there too, each conditional arc kept in the
  // segment that holds both its ends; grasp begins an arc that allows contacts: a cut as well.
  ASSERT_EQ(grasp.size(), 5u);
  EXPECT_THAT(idsOf(grasp[1]), ElementsAre("above_object", "descend_done"));
  ASSERT_EQ(grasp[1].conditional_arcs.size(), 1u);
  EXPECT_EQ(grasp[1].conditional_arcs[0].to, "above_object");
  EXPECT_THAT(idsOf(grasp[2]), ElementsAre("descend_done", "grasp"));
  ASSERT_EQ(grasp[2].conditional_arcs.size(), 1u);
  EXPECT_EQ(grasp[2].conditional_arcs[0].to, "grasp");
  EXPECT_THAT(idsOf(grasp[3]), ElementsAre("grasp", "grasped"));
}

}  // namespace
}  // namespace stratagem::strategy
