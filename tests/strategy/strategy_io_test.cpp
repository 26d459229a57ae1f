#include "stratagem/strategy/strategy_io.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "temp_dir.h"
#include "test_support.h"

namespace stratagem::strategy {
namespace {

using test_support::exampleStrategy;
using test_support::idsOf;
using test_support::testStrategy;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

constexpr double kInf = std::numeric_limits<double>::infinity();

TEST(StrategyIoTest, LoadsPourIn) {
  const StrategyGraph g = loadStrategy(exampleStrategy("pour_in.yaml"));
  EXPECT_EQ(g.name, "pour_in");
  EXPECT_EQ(g.robot, exampleStrategy("../robots/bimanual_lwr.yaml").lexically_normal());
  EXPECT_EQ(g.scene, exampleStrategy("../scenes/kitchen.yaml").lexically_normal());
  EXPECT_THAT(idsOf(g),
              ElementsAre("start", "cup_placed", "above_cup", "tilted", "erected", "end"));
  ASSERT_EQ(g.arcs.size(), 5u);
  const Node& above = *g.findNode("above_cup");
  EXPECT_EQ(above.window, TimeUnion(0, 20));
  ASSERT_EQ(above.constraints.size(), 2u);
  const DomainConstraint& in_cylinder = above.constraints[0];
  EXPECT_EQ(in_cylinder.object, "Bottle.opening");
  EXPECT_EQ(in_cylinder.quantity, Quantity::kPosition);
  EXPECT_EQ(in_cylinder.region.type, RegionType::kCylinder);
  EXPECT_EQ(in_cylinder.region.frame, "Cup.opening");
  EXPECT_EQ(in_cylinder.region.radius, (Interval<double>{0, 0.03}));
  EXPECT_EQ(in_cylinder.region.z, (Interval<double>{0.02, 0.30}));
  EXPECT_GT(in_cylinder.where.line, 0);
  const Arc& tilt = g.arcs[2];
  EXPECT_EQ(tilt.from, "above_cup");
  EXPECT_EQ(tilt.to, "tilted");
  EXPECT_EQ(tilt.duration, TimeUnion(1, 8));
  EXPECT_EQ(tilt.moving, std::vector<std::string>{"H1"});
  EXPECT_EQ(tilt.constraints[1].region.half_angle_deg, (Interval<double>{0, 135}));
  EXPECT_FALSE(g.hasSubStrategies());
}

TEST(StrategyIoTest, LoadsPowerfulPouringWithItsSubStrategy) {
  const StrategyGraph g = loadStrategy(exampleStrategy("powerful_pouring.yaml"));
  EXPECT_EQ(g.name, "powerful_pouring");
  ASSERT_TRUE(g.arcs[2].sub_strategy);
  EXPECT_EQ(g.arcs[2].sub_strategy->path, "pouring.yaml");
  const StrategyGraph& pouring = *g.arcs[2].sub_strategy->graph;
  EXPECT_EQ(pouring.name, "pouring");
  EXPECT_THAT(idsOf(pouring), ElementsAre("start", "away", "tilted_away", "at_cup", "end"));
  EXPECT_EQ(g.arcs[2].duration, TimeUnion(1, 12));
  EXPECT_EQ(pouring.arcs[2].constraints[2].quantity, Quantity::kVelocity);
  EXPECT_EQ(loadStrategy(exampleStrategy("pouring.yaml")).arcs.size(), 4u);
}

TEST(StrategyIoTest, LoadsForceGrasp) {
  const StrategyGraph g = loadStrategy(exampleStrategy("force_grasp.yaml"));
  EXPECT_EQ(g.robot.filename(), "arm6_ft_hand.yaml");
  EXPECT_EQ(g.scene.filename(), "table_grasp.yaml");
  ASSERT_EQ(g.conditional_arcs.size(), 2u);
  const ConditionalArc& contact = g.conditional_arcs[0];
  EXPECT_EQ(contact.from, "descend_done");
  EXPECT_EQ(contact.to, "grasp");
  EXPECT_EQ(contact.priority, 1);
  ASSERT_EQ(contact.condition.size(), 1u);
  EXPECT_EQ(contact.condition[0].quantity, Quantity::kForce);
  EXPECT_EQ(contact.condition[0].region.min, (std::vector<double>{-kInf, -kInf, 5}));
  const Node& grasped = *g.findNode("grasped");
  EXPECT_EQ(grasped.constraints[0].object, "Tip1");
  EXPECT_EQ(grasped.constraints[0].region.min, (std::vector<double>{0.030, -0.04, 0}));
  ASSERT_EQ(grasped.attach.size(), 1u);
  EXPECT_EQ(grasped.attach[0].object, "Block");
  EXPECT_EQ(grasped.attach[0].to, "H1");
  EXPECT_GT(grasped.attach[0].where.line, 0);
  EXPECT_EQ(g.arcs[2].moving, std::vector<std::string>{});
  ASSERT_EQ(g.arcs[1].allowed_contacts.size(), 1u);
  EXPECT_EQ(g.arcs[1].allowed_contacts[0].first, "H1");
  EXPECT_EQ(g.arcs[1].allowed_contacts[0].second, "Block");
  EXPECT_DOUBLE_EQ(g.arcs[1].contact_depth, 0.006);
  EXPECT_TRUE(g.changesWorld());
  EXPECT_FALSE(loadStrategy(exampleStrategy("pour_in.yaml")).changesWorld());
}

TEST(StrategyIoTest, AcceptsDisjunctionsInfinitiesOffsetsAndDefaults) {
  const StrategyGraph g = loadStrategy(testStrategy("accepted_forms.yaml"));
  EXPECT_EQ(g.robot, "/abs/robot.yaml");
  EXPECT_TRUE(g.scene.empty());
  const Node& middle = g.nodes[1];
  EXPECT_EQ(middle.window, (TimeUnion{{0, 5}, {10, kInf}}));
  EXPECT_EQ(middle.window_where.line, 8);
  EXPECT_EQ(middle.constraints[0].region.min, (std::vector<double>{-10, -10, -180}));
  EXPECT_EQ(middle.constraints[1].region.max.size(), 5u);
  const Arc& first = g.arcs[0];
  EXPECT_EQ(first.duration, (TimeUnion{{0, 1}, {2, kInf}}));
  EXPECT_EQ(first.duration_where.line, 17);
  EXPECT_EQ(first.moving, std::vector<std::string>{});
  const Region& cone = first.constraints[0].region;
  EXPECT_EQ(cone.offset.xyz.z(), 0.1);
  EXPECT_EQ(cone.offset.rpy_deg.x(), 180);
  EXPECT_EQ(cone.z, (Interval<double>{-kInf, 0.3}));
  EXPECT_EQ(first.constraints[1].region.z, (Interval<double>{-kInf, kInf}));
  const Arc& second = g.arcs[1];
  EXPECT_EQ(second.duration, TimeUnion(0, kInf));
  EXPECT_FALSE(second.moving);
  EXPECT_EQ(second.duration_where.line, second.where.line);
}

TEST(StrategyIoTest, SharesASubStrategyIncludedTwice) {
  const StrategyGraph g = loadStrategy(testStrategy("repeated.yaml"));
  ASSERT_TRUE(g.arcs[0].sub_strategy && g.arcs[1].sub_strategy);
  EXPECT_EQ(g.arcs[0].sub_strategy->graph, g.arcs[1].sub_strategy->graph);
}

TEST(StrategyIoTest, ResolvesNestedIncludesAgainstTheIncludingFile) {
  const StrategyGraph g = loadStrategy(testStrategy("nested_outer.yaml"));
  const StrategyGraph& middle = *g.arcs[0].sub_strategy->graph;
  const StrategyGraph& inner = *middle.arcs[0].sub_strategy->graph;
  EXPECT_EQ(inner.name, "inner");
  EXPECT_THAT(inner.source.string(), HasSubstr("sub/nested_inner.yaml"));
  EXPECT_THAT(inner.nodes[1].where.file, HasSubstr("nested_inner.yaml"));
}

TEST(StrategyIoTest, RefusesAMissingFile) {
  try {
    loadStrategy(testStrategy("no_such_file.yaml"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("no_such_file.yaml: cannot read strategy file"));
  }
}

/// One malformed file and what its error must say.
struct BadFile {
  const char* file;     ///< under tests/data/strategies/bad/
  int line;             ///< 1-based
  int column;           ///< 1-based, 0: not checked
  const char* key;      ///< the key named
  const char* value;    ///< the value named
  const char* problem;  ///< a part of the problem text
};

void PrintTo(const BadFile& bad, std::ostream* out) { *out << bad.file; }

class BadStrategyFileTest : public ::testing::TestWithParam<BadFile> {};

TEST_P(BadStrategyFileTest, NamesFileLineKeyAndValue) {
  const BadFile& bad = GetParam();
  const auto path = testStrategy(std::string("bad/") + bad.file);
  try {
    loadStrategy(path);
    FAIL() << "no error for " << bad.file;
  } catch (const InputError& e) {
    SCOPED_TRACE(e.what());
    EXPECT_THAT(e.where().file, HasSubstr("bad/"));
    EXPECT_EQ(e.where().line, bad.line);
    if (bad.column > 0) {
      EXPECT_EQ(e.where().column, bad.column);
    }
    EXPECT_EQ(e.key(), bad.key);
    EXPECT_EQ(e.value(), bad.value);
    EXPECT_THAT(e.problem(), HasSubstr(bad.problem));
    EXPECT_THAT(e.what(), HasSubstr(e.where().toString() + ": "));
  }
}

const BadFile kBadFiles[] = {
    {"syntax_error.yaml", 8, 0, "", "", "YAML syntax error"},
    {"empty.yaml", 1, 1, "", "", "empty strategy file"},
    {"not_a_mapping.yaml", 1, 1, "", "[{strategy: bad}]", "must be a mapping"},
    {"unknown_top_key.yaml", 8, 1, "robots", "../robots/x.yaml", "unknown key"},
    {"unknown_node_key.yaml", 4, 5, "window", "[0, 1]", "unknown key"},
    {"unknown_arc_key.yaml", 8, 5, "durations", "[0, 1]", "unknown key"},
    {"unknown_conditional_arc_key.yaml", 11, 5, "prio", "1", "unknown key"},
    {"unknown_constraint_key.yaml", 9, 44, "frame", "world", "unknown key"},
    {"unknown_region_key.yaml", 13, 11, "radius_deg", "[0, 30]", "unknown key"},
    {"unknown_pose_key.yaml", 14, 38, "rpy", "[0, 0, 90]", "unknown key"},
    {"duplicate_key.yaml", 9, 5, "duration", "[0, 2]", "duplicate key"},
    {"duplicate_key_flow.yaml", 9, 65, "type", "box", "duplicate key"},
    {"string_for_number.yaml", 8, 19, "duration", "ten", "expected a number"},
    {"quoted_number.yaml", 8, 16, "duration", "0.5", "expected a number"},
    {"map_for_list.yaml", 2, 8, "nodes", "{id: start}", "expected a list of nodes"},
    {"interval_arity.yaml", 5, 11, "time", "[1, 2, 3]", "expected [lower, upper]"},
    {"undefined_node.yaml", 7, 9, "to", "finish", "undefined node"},
    {"duplicate_node_id.yaml", 5, 9, "id", "middle", "duplicate node id"},
    {"reserved_node_id.yaml", 4, 9, "id", "end#2", "may not contain"},
    {"one_node.yaml", 3, 3, "nodes", "[{id: start}]", "at least 2 nodes"},
    {"missing_required_key.yaml", 6, 5, "to", "", "missing required key"},
    {"missing_sub_file.yaml", 8, 15, "strategy", "does_not_exist.yaml", "file not found"},
    {"self_include.yaml", 8, 15, "strategy", "self_include.yaml",
     "includes itself: self_include.yaml -> self_include.yaml"},
    {"cycle_a.yaml", 8, 15, "strategy", "./../bad/cycle_a.yaml",
     "includes itself: cycle_a.yaml -> cycle_b.yaml -> cycle_a.yaml"},
    {"reversed_interval.yaml", 5, 11, "time", "[5, 1]", "reversed interval"},
    {"reversed_disjunct.yaml", 8, 24, "duration", "[3, 2]", "reversed interval"},
    {"negative_duration.yaml", 8, 15, "duration", "[-1, 2]", "negative duration"},
    {"r_in_exceeds_r_out.yaml", 10, 63, "radius", "[0.05, 0.03]", "r_in exceeds r_out"},
    {"negative_radius.yaml", 10, 41, "radius", "[-0.01, 0.03]", "negative radius"},
    {"half_angle_out_of_range.yaml", 9, 81, "half_angle_deg", "[0, 190]", "outside [0, 180]"},
    {"z_min_exceeds_z_max.yaml", 10, 57, "z", "[0.12, 0.02]", "z_min exceeds z_max"},
    {"box_min_exceeds_max.yaml", 10, 53, "max", "[1, 1, 0.2]", "min exceeds max"},
    {"box_wrong_length.yaml", 10, 35, "min", "[0, 0]", "expected 3 values"},
    {"unknown_region_type.yaml", 9, 57, "type", "pyramid", "unknown region type"},
    {"unknown_quantity.yaml", 9, 32, "quantity", "colour", "unknown quantity"},
    {"region_unfit_orientation.yaml", 9, 64, "type", "cone", "does not fit quantity 'orientation'"},
    {"region_unfit_joints.yaml", 9, 55, "type", "sphere", "does not fit quantity 'joints'"},
    {"degrees_not_angular.yaml", 10, 39, "min_deg", "[0, 0, 0]", "only for angular quantities"},
    {"key_of_other_type.yaml", 9, 84, "z", "[0, 1]", "not used by a sphere region"},
    {"cone_z_on_direction.yaml", 9, 93, "z", "[0, 1]", "applies to positions only"},
    {"empty_condition.yaml", 12, 16, "condition", "[]", "empty condition"},
    {"negative_priority.yaml", 11, 15, "priority", "-1", "negative priority"},
    {"fractional_priority.yaml", 11, 15, "priority", "1.5", "expected an integer"},
    {"arc_cycle.yaml", 12, 5, "to", "a", "arcs form a cycle a -> b -> c -> a"},
    {"unreachable_node.yaml", 4, 5, "id", "island", "not reachable by arcs from the start"},
    {"dead_end_node.yaml", 4, 5, "id", "dead_end", "does not reach the target node 'end'"},
    {"attach_missing_to.yaml", 5, 14, "to", "", "missing required key"},
    {"contact_pair_arity.yaml", 8, 37, "allowed_contacts", "[H1]", "expected a pair of names"},
    {"contact_depth_negative.yaml", 9, 20, "contact_depth", "-0.01", "must lie in [0, 1] m"},
    {"contact_depth_alone.yaml", 8, 20, "contact_depth", "0.01", "without allowed_contacts"},
    {"unordered_grasps.yaml", 8, 14, "detach", "Block", "not fixed by the arcs"},
};

INSTANTIATE_TEST_SUITE_P(AllClasses, BadStrategyFileTest, ::testing::ValuesIn(kBadFiles),
                         [](const auto& info) {
                           std::string name = info.param.file;
                           name = name.substr(0, name.find('.'));
                           std::erase(name, '_');
                           return name;
                         });

TEST(StrategyIoTest, ErrorsInASubStrategyNameTheSubStrategyFile) {
  try {
    loadStrategy(testStrategy("bad/cycle_a.yaml"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.where().file, HasSubstr("cycle_b.yaml"));
  }
}

/// The grasp context of a scene whose Block stands and whose robot has manipulator H1.
GraspContext standingBlock() { return {{{"Block", ""}, {"Cup", "H1"}}, {"H1"}}; }

/// The InputError checkGraspEvents throws, or fails.
InputError graspError(const StrategyGraph& graph, const GraspContext& context) {
  try {
    checkGraspEvents(graph, context);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no error";
  return InputError({}, "none");
}

TEST(StrategyIoTest, GraspsAndReleasesFollowWhatIsHeld) {
  const StrategyGraph graph = loadStrategy(testStrategy("grasp_release.yaml"));
  EXPECT_NO_THROW(checkGraspEvents(graph, standingBlock()));
  GraspContext held = standingBlock();
  held.holder_at_start["Block"] = "H1";
  const InputError again = graspError(graph, held);
  EXPECT_THAT(again.problem(), HasSubstr("already held"));
  EXPECT_EQ(again.key(), "attach");
  EXPECT_EQ(again.value(), "Block");
  EXPECT_EQ(again.where().line, 5);
  GraspContext no_block = standingBlock();
  no_block.holder_at_start.erase("Block");
  EXPECT_THAT(graspError(graph, no_block).problem(), HasSubstr("no object of that name"));
  const InputError no_hand = graspError(graph, {{{"Block", ""}}, {"H2"}});
  EXPECT_EQ(no_hand.value(), "H1");
  EXPECT_THAT(no_hand.problem(), HasSubstr("no manipulator"));
  // Cup is held from the start: releasing it is fine, grasping it again after that too
  StrategyGraph cup = graph;
  cup.nodes[1].attach.clear();
  cup.nodes[2].detach = {{"Cup", {}}};
  cup.nodes[3].attach = {{"Cup", "H1", {}}};
  EXPECT_NO_THROW(checkGraspEvents(cup, standingBlock()));
  cup.nodes[3].attach.clear();
  cup.nodes[3].detach = {{"Cup", {}}};
  EXPECT_THAT(graspError(cup, standingBlock()).problem(), HasSubstr("not held"));
}

// ---- hostile input (fuzzing, bounded work) ------------------------------------------------

/// A chain strategy `name` of `n` nodes n0 ... n{n-1}; arc i (from n{i}) includes `sub` when
/// `sub` is given and i < includes.
std::string chainText(const std::string& name, int n, const std::string& sub = {},
                      int includes = 0) {
  std::string text = "strategy: " + name + "\nnodes:\n";
  for (int i = 0; i < n; ++i) text += "  - id: n" + std::to_string(i) + "\n";
  text += "arcs:\n";
  for (int i = 0; i + 1 < n; ++i) {
    text += "  - {from: n" + std::to_string(i) + ", to: n" + std::to_string(i + 1) +
            (i < includes ? ", strategy: " + sub : ", duration: [0.1, 1]") + "}\n";
  }
  return text;
}

TEST(StrategyIoTest, RefusesACoordinateBeyondTheWorkspaceBound) {
  const auto file = test_support::sourcePath("tests/data/fuzz/strategy/far_offset.yaml");
  try {
    loadStrategy(file);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, file.string());
    EXPECT_EQ(e.where().line, 11);
    EXPECT_EQ(e.key(), "xyz");
    EXPECT_EQ(e.value(), "1e308");
    EXPECT_THAT(e.problem(), HasSubstr("workspace bound (at most 1000 m"));
  }
}

TEST(StrategyIoTest, LoadsTheLargestStrategyAllowed) {
  const test::TempDir dir;
  const StrategyGraph g =
      loadStrategy(dir.write("big.yaml", chainText("big", static_cast<int>(kMaxStrategyNodes))));
  EXPECT_EQ(g.nodes.size(), kMaxStrategyNodes);
  EXPECT_EQ(g.arcs.size(), kMaxStrategyNodes - 1);
}

TEST(StrategyIoTest, RefusesTenThousandNodesWithTheLimit) {
  const test::TempDir dir;
  const auto file = dir.write("huge.yaml", chainText("huge", 10'000));
  try {
    loadStrategy(file);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, file.string());
    EXPECT_EQ(e.where().line, 3);  // the first node, where the list of nodes starts
    EXPECT_EQ(e.key(), "nodes");
    EXPECT_THAT(e.problem(), HasSubstr("at most 2000 nodes"));
  }
}

TEST(StrategyIoTest, RefusesSubStrategiesNestedAThousandDeep) {
  const test::TempDir dir;
  for (int level = 0; level < 1000; ++level) {
    const std::string name = "level" + std::to_string(level);
    dir.write(name + ".yaml",
              chainText(name, 2, "level" + std::to_string(level + 1) + ".yaml", level < 999));
  }
  try {
    loadStrategy(dir.path() / "level0.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    SCOPED_TRACE(e.what());
    EXPECT_EQ(e.where().file, (dir.path() / "level64.yaml").string());
    EXPECT_EQ(e.where().line, 6);
    EXPECT_EQ(e.key(), "strategy");
    EXPECT_EQ(e.value(), "level65.yaml");
    EXPECT_THAT(e.problem(), HasSubstr("nested too deep: at most 64 levels"));
  }
}

TEST(StrategyIoTest, RefusesAnIncludeBombByItsInlinedSize) {
  // Each level includes the next twice: 2^30 copies of the innermost strategy once inlined.
  const test::TempDir dir;
  for (int level = 0; level < 30; ++level) {
    const std::string name = "bomb" + std::to_string(level);
    dir.write(name + ".yaml", chainText(name, 3, "bomb" + std::to_string(level + 1) + ".yaml", 2));
  }
  dir.write("bomb30.yaml", chainText("bomb30", 3));
  try {
    loadStrategy(dir.path() / "bomb0.yaml");
    FAIL() << "no error";
  } catch (const InputError& e) {
    SCOPED_TRACE(e.what());
    EXPECT_EQ(e.key(), "strategy");
    EXPECT_GT(e.where().line, 0);
    EXPECT_THAT(e.problem(), HasSubstr("at most 2000 nodes, its sub-strategies inlined"));
  }
}

TEST(StrategyIoTest, RefusesAnAliasBomb) {
  const test::TempDir dir;
  std::string text =
      test::readFile(test_support::sourcePath("tests/data/fuzz/scene/alias_bomb.yaml"));
  const auto file = dir.write("laughs.yaml", "strategy: laughs\n" + text);
  try {
    loadStrategy(file);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, file.string());
    EXPECT_GT(e.where().line, 0);
    EXPECT_THAT(e.problem(), HasSubstr("at most 1000000 YAML nodes, aliases (*name) expanded"));
  }
}

}  // namespace
}  // namespace stratagem::strategy
