#include "stratagem/strategy/hierarchy.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "stratagem/strategy/strategy_io.h"
#include "test_support.h"

namespace stratagem::strategy {
namespace {

using test_support::arcsOf;
using test_support::exampleStrategy;
using test_support::idsOf;
using test_support::testStrategy;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

const Arc& arcBetween(const StrategyGraph& g, const std::string& from, const std::string& to,
                      std::size_t nth = 0) {
  for (const Arc& a : g.arcs) {
    if (a.from == from && a.to == to && nth-- == 0) return a;
  }
  throw std::runtime_error("no arc " + from + " -> " + to);
}

TEST(HierarchyTest, ExpandsPowerfulPouring) {
  const StrategyGraph g = expandHierarchy(loadStrategy(exampleStrategy("powerful_pouring.yaml")));
  EXPECT_FALSE(g.hasSubStrategies());
  EXPECT_EQ(g.name, "powerful_pouring");
  EXPECT_THAT(idsOf(g),
              ElementsAre("start", "cup_placed", "above_cup", "pouring/away", "pouring/tilted_away",
                          "pouring/at_cup", "tilted", "erected", "end"));
  EXPECT_THAT(arcsOf(g),
              ElementsAre("start->cup_placed", "cup_placed->above_cup", "above_cup->tilted",
                          "above_cup->pouring/away", "pouring/away->pouring/tilted_away",
                          "pouring/tilted_away->pouring/at_cup", "pouring/at_cup->tilted",
                          "above_cup->pouring/tilted_away", "tilted->erected", "erected->end"));
  // The arc's own duration now holds between the sub-strategy's start and target.
  EXPECT_EQ(arcBetween(g, "above_cup", "tilted").duration, TimeUnion(1, 12));
  // The inner window [0, 10] counts from the sub-strategy's start.
  const Arc& window = arcBetween(g, "above_cup", "pouring/tilted_away");
  EXPECT_EQ(window.duration, TimeUnion(0, 10));
  EXPECT_TRUE(window.constraints.empty());
  EXPECT_THAT(window.duration_where.file, HasSubstr("pouring.yaml"));
  EXPECT_FALSE(g.findNode("pouring/tilted_away")->window);
  EXPECT_THAT(g.findNode("pouring/at_cup")->where.file, HasSubstr("pouring.yaml"));
  EXPECT_NO_THROW(checkStructure(g));
}

TEST(HierarchyTest, ExpandsTwoLevelsAndMergesStartAndTarget) {
  const StrategyGraph g = expandHierarchy(loadStrategy(testStrategy("nested_outer.yaml")));
  EXPECT_THAT(idsOf(g), ElementsAre("start", "middle/inner/i1", "middle/m1", "a", "end"));
  EXPECT_THAT(arcsOf(g),
              ElementsAre("start->a", "start->middle/inner/i1", "middle/inner/i1->middle/m1",
                          "start->middle/m1", "middle/m1->a", "start->middle/m1", "a->end"));
  // The outer arc's own duration and constraint.
  EXPECT_EQ(g.arcs[0].duration, TimeUnion(0, 30));
  EXPECT_EQ(g.arcs[0].constraints.at(0).object, "Cup");
  EXPECT_FALSE(g.arcs[0].sub_strategy);
  // inner's target window [2, 4] counts from inner's start (= middle's start = outer start).
  EXPECT_EQ(g.arcs[3].duration, TimeUnion(2, 4));
  EXPECT_EQ(g.arcs[5].duration, TimeUnion(1, 5));
  // middle's start constraints merge into start, its target's into a; start keeps its window.
  const Node& start = g.nodes[0];
  ASSERT_EQ(start.constraints.size(), 1u);
  EXPECT_EQ(start.constraints[0].region.type, RegionType::kSphere);
  EXPECT_EQ(start.window, TimeUnion(0, 0));
  ASSERT_EQ(g.findNode("a")->constraints.size(), 1u);
  EXPECT_EQ(g.findNode("a")->constraints[0].quantity, Quantity::kAxisZ);
  // inner's conditional arc comes along, renamed.
  ASSERT_EQ(g.conditional_arcs.size(), 1u);
  EXPECT_EQ(g.conditional_arcs[0].from, "middle/inner/i1");
  EXPECT_EQ(g.conditional_arcs[0].to, "middle/m1");
  EXPECT_EQ(g.conditional_arcs[0].priority, 2);
  EXPECT_NO_THROW(checkStructure(g));
}

TEST(HierarchyTest, NumbersARepeatedPrefix) {
  const StrategyGraph g = expandHierarchy(loadStrategy(testStrategy("repeated.yaml")));
  EXPECT_THAT(idsOf(g), ElementsAre("start", "step/x", "mid", "step_2/x", "end"));
  EXPECT_THAT(arcsOf(g),
              ElementsAre("start->step/x", "step/x->mid", "mid->step_2/x", "step_2/x->end"));
}

TEST(HierarchyTest, LeavesAGraphWithoutSubStrategiesAsItIs) {
  const StrategyGraph plain = loadStrategy(exampleStrategy("pour_in.yaml"));
  const StrategyGraph g = expandHierarchy(plain);
  EXPECT_EQ(idsOf(g), idsOf(plain));
  EXPECT_EQ(arcsOf(g), arcsOf(plain));
}

TEST(HierarchyTest, ASubStrategysGraspsReleasesAndContactsComeAlong) {
  auto sub = std::make_shared<StrategyGraph>(test_support::graphOf(
      {test_support::node("s"), test_support::node("m"), test_support::node("t")},
      {test_support::arc("s", "m"), test_support::arc("m", "t")}, "pick"));
  sub->nodes[0].attach = {{"Cup", "H2", {}}};
  sub->nodes[2].detach = {{"Cup", {}}};
  sub->arcs[0].allowed_contacts = {{"G2", "Cup", {}}};
  StrategyGraph outer = test_support::graphOf({test_support::node("a"), test_support::node("b")},
                                              {test_support::arc("a", "b")});
  outer.arcs[0].sub_strategy = SubStrategy{"pick.yaml", sub};
  const StrategyGraph g = expandHierarchy(outer);
  ASSERT_EQ(g.nodes.front().attach.size(), 1u);  // the sub-strategy's start merged into a
  EXPECT_EQ(g.nodes.front().attach[0].to, "H2");
  ASSERT_EQ(g.nodes.back().detach.size(), 1u);  // its target into b
  const auto with_contacts = std::find_if(
      g.arcs.begin(), g.arcs.end(), [](const Arc& arc) { return !arc.allowed_contacts.empty(); });
  ASSERT_NE(with_contacts, g.arcs.end());
  EXPECT_EQ(with_contacts->from, "a");
  EXPECT_TRUE(g.changesWorld());
}

TEST(HierarchyTest, RefusesASubStrategyStartWindowWithoutZero) {
  auto sub = std::make_shared<StrategyGraph>(test_support::graphOf(
      {test_support::node("s"), test_support::node("t")}, {test_support::arc("s", "t")}, "sub"));
  sub->nodes[0].window = TimeUnion(1, 2);
  sub->nodes[0].window_where = {"sub.yaml", 4, 11};
  StrategyGraph outer = test_support::graphOf({test_support::node("a"), test_support::node("b")},
                                              {test_support::arc("a", "b")});
  outer.arcs[0].sub_strategy = SubStrategy{"sub.yaml", sub};
  try {
    expandHierarchy(outer);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("sub.yaml:4:11: the window of a sub-strategy's start node"));
  }
}

}  // namespace
}  // namespace stratagem::strategy
