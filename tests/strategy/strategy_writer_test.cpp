#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <fstream>

#include "stratagem/strategy/strategy_io.h"
#include "temp_dir.h"
#include "test_support.h"

namespace stratagem::strategy {
namespace {

namespace fs = std::filesystem;
using test_support::arc;
using test_support::exampleStrategy;
using test_support::graphOf;
using test_support::node;
using test_support::sourcePath;
using test_support::testStrategy;
using ::testing::HasSubstr;
using ::testing::Not;

constexpr double kInf = std::numeric_limits<double>::infinity();

void expectSameRegion(const Region& a, const Region& b) {
  EXPECT_EQ(a.type, b.type);
  EXPECT_EQ(a.frame, b.frame);
  EXPECT_EQ(a.offset.xyz, b.offset.xyz);
  EXPECT_EQ(a.offset.rpy_deg, b.offset.rpy_deg);
  EXPECT_EQ(a.min, b.min);
  EXPECT_EQ(a.max, b.max);
  EXPECT_EQ(a.box_in_degrees, b.box_in_degrees);
  EXPECT_EQ(a.radius, b.radius);
  EXPECT_EQ(a.z, b.z);
  EXPECT_EQ(a.half_angle_deg, b.half_angle_deg);
}

void expectSameConstraints(const std::vector<DomainConstraint>& a,
                           const std::vector<DomainConstraint>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (std::size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE(toShortString(a[i]));
    EXPECT_EQ(a[i].object, b[i].object);
    EXPECT_EQ(a[i].quantity, b[i].quantity);
    expectSameRegion(a[i].region, b[i].region);
  }
}

void expectSameGraph(const StrategyGraph& a, const StrategyGraph& b);

void expectSameArc(const Arc& a, const Arc& b) {
  SCOPED_TRACE(a.from + "->" + a.to);
  EXPECT_EQ(a.from, b.from);
  EXPECT_EQ(a.to, b.to);
  EXPECT_EQ(a.duration, b.duration);
  EXPECT_EQ(a.moving, b.moving);
  expectSameConstraints(a.constraints, b.constraints);
  ASSERT_EQ(a.allowed_contacts.size(), b.allowed_contacts.size());
  for (std::size_t i = 0; i < a.allowed_contacts.size(); ++i) {
    EXPECT_EQ(a.allowed_contacts[i].first, b.allowed_contacts[i].first);
    EXPECT_EQ(a.allowed_contacts[i].second, b.allowed_contacts[i].second);
  }
  EXPECT_EQ(a.contact_depth, b.contact_depth);
  ASSERT_EQ(a.sub_strategy.has_value(), b.sub_strategy.has_value());
  if (!a.sub_strategy) return;
  EXPECT_EQ(a.sub_strategy->graph->source, b.sub_strategy->graph->source);
  expectSameGraph(*a.sub_strategy->graph, *b.sub_strategy->graph);
}

/// Whether two graphs are the same strategy: every field but source file and locations.
void expectSameGraph(const StrategyGraph& a, const StrategyGraph& b) {
  SCOPED_TRACE("strategy " + a.name);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.robot, b.robot);
  EXPECT_EQ(a.scene, b.scene);
  ASSERT_EQ(a.nodes.size(), b.nodes.size());
  for (std::size_t i = 0; i < a.nodes.size(); ++i) {
    SCOPED_TRACE("node " + a.nodes[i].id);
    EXPECT_EQ(a.nodes[i].id, b.nodes[i].id);
    EXPECT_EQ(a.nodes[i].window, b.nodes[i].window);
    expectSameConstraints(a.nodes[i].constraints, b.nodes[i].constraints);
    ASSERT_EQ(a.nodes[i].attach.size(), b.nodes[i].attach.size());
    for (std::size_t k = 0; k < a.nodes[i].attach.size(); ++k) {
      EXPECT_EQ(a.nodes[i].attach[k].object, b.nodes[i].attach[k].object);
      EXPECT_EQ(a.nodes[i].attach[k].to, b.nodes[i].attach[k].to);
    }
    ASSERT_EQ(a.nodes[i].detach.size(), b.nodes[i].detach.size());
    for (std::size_t k = 0; k < a.nodes[i].detach.size(); ++k) {
      EXPECT_EQ(a.nodes[i].detach[k].object, b.nodes[i].detach[k].object);
    }
  }
  ASSERT_EQ(a.arcs.size(), b.arcs.size());
  for (std::size_t i = 0; i < a.arcs.size(); ++i) expectSameArc(a.arcs[i], b.arcs[i]);
  ASSERT_EQ(a.conditional_arcs.size(), b.conditional_arcs.size());
  for (std::size_t i = 0; i < a.conditional_arcs.size(); ++i) {
    const ConditionalArc& x = a.conditional_arcs[i];
    const ConditionalArc& y = b.conditional_arcs[i];
    SCOPED_TRACE("conditional arc " + x.from + "->" + x.to);
    EXPECT_EQ(x.from, y.from);
    EXPECT_EQ(x.to, y.to);
    EXPECT_EQ(x.priority, y.priority);
    expectSameConstraints(x.condition, y.condition);
  }
}

/// Every strategy file of data/strategies/ and tests/data/ (bad inputs left out): the files
/// with a top-level `strategy:` key.
std::vector<fs::path> strategyFiles() {
  std::vector<fs::path> files;
  for (const char* root : {"data/strategies", "tests/data"}) {
    for (const auto& entry : fs::recursive_directory_iterator(sourcePath(root))) {
      const fs::path& file = entry.path();
      const std::string relative = file.lexically_relative(sourcePath(root)).string();
      if (file.extension() != ".yaml" || relative.find("bad/") != std::string::npos ||
          relative.starts_with("fuzz/")) {
        continue;  // refused files (fuzz/: the regression inputs of fuzzing)
      }
      const std::string text = "\n" + test::readFile(file);
      if (text.find("\nstrategy:") != std::string::npos) files.push_back(file);
    }
  }
  return files;
}

TEST(StrategyWriterTest, EveryStrategyFileRoundTrips) {
  const test::TempDir dir;
  const std::vector<fs::path> files = strategyFiles();
  EXPECT_GE(files.size(), 18u);
  for (const fs::path& file : files) {
    SCOPED_TRACE(file.string());
    const StrategyGraph original = loadStrategy(file);
    const fs::path copy = dir.path() / file.lexically_relative(sourcePath("")).parent_path() /
                          ("copy_" + file.filename().string());
    fs::create_directories(copy.parent_path());
    writeStrategy(copy, original);
    const StrategyGraph reread = loadStrategy(copy);
    expectSameGraph(original, reread);
    EXPECT_EQ(strategyYaml(reread, copy.parent_path()), test::readFile(copy));
  }
}

TEST(StrategyWriterTest, WritesTheFileFormat) {
  const StrategyGraph pour_in = loadStrategy(exampleStrategy("pour_in.yaml"));
  const std::string text = strategyYaml(pour_in, exampleStrategy(""));
  EXPECT_THAT(text, HasSubstr("strategy: pour_in\nrobot: ../robots/bimanual_lwr.yaml\n"
                              "scene: ../scenes/kitchen.yaml\nnodes:\n  - id: start\n"));
  EXPECT_THAT(text, HasSubstr("{object: Bottle.opening, quantity: position, region: {type: "
                              "cylinder, frame: Cup.opening, radius: [0, 0.03], z: [0.02, 0.3]}}"));
  EXPECT_THAT(text, HasSubstr("half_angle_deg: [0, 135]"));
  EXPECT_THAT(text, HasSubstr("moving: [H1]"));
  EXPECT_THAT(text, Not(HasSubstr("frame: world")));
  const std::string grasp = strategyYaml(loadStrategy(exampleStrategy("force_grasp.yaml")));
  EXPECT_THAT(
      grasp, HasSubstr("robot: " +
                       exampleStrategy("../robots/arm6_ft_hand.yaml").lexically_normal().string()));
  EXPECT_THAT(grasp, HasSubstr("min: [-.inf, -.inf, 5], max: [.inf, .inf, .inf]"));
  EXPECT_THAT(grasp, HasSubstr("min_deg: [0, 0, 0, 0], max_deg: [0, 140, 140, 140]"));
  EXPECT_THAT(grasp, HasSubstr("    attach:\n      - {object: Block, to: H1}\n"));
  EXPECT_THAT(grasp, HasSubstr("    allowed_contacts: [[H1, Block]]\n    contact_depth: 0.006\n"));
  EXPECT_THAT(grasp, HasSubstr("moving: []"));
  EXPECT_THAT(grasp, HasSubstr("conditional_arcs:\n  - from: descend_done\n    to: grasp\n"
                               "    priority: 1\n    condition:\n"));
}

TEST(StrategyWriterTest, WritesDisjunctionsOffsetsAndDefaults) {
  const std::string text = strategyYaml(loadStrategy(testStrategy("accepted_forms.yaml")));
  EXPECT_THAT(text, HasSubstr("time: [[0, 5], [10, .inf]]"));
  EXPECT_THAT(text, HasSubstr("duration: [[0, 1], [2, .inf]]"));
  EXPECT_THAT(text, HasSubstr("offset: {xyz: [0, 0, 0.1], rpy_deg: [180, 0, 0]}, "
                              "half_angle_deg: [0, 45], z: [-.inf, 0.3]}"));
  EXPECT_THAT(text, HasSubstr("  - from: middle\n    to: end\n"));  // [0, inf] left out
  EXPECT_THAT(text, HasSubstr("robot: /abs/robot.yaml"));
}

TEST(StrategyWriterTest, SubStrategiesAreReferencedFromTheNewFolder) {
  const test::TempDir dir;
  const StrategyGraph original = loadStrategy(exampleStrategy("powerful_pouring.yaml"));
  const fs::path file = dir.path() / "powerful.yaml";
  writeStrategy(file, original);
  const std::string text = test::readFile(file);
  const std::string sub = fs::path(exampleStrategy("pouring.yaml"))
                              .lexically_normal()
                              .lexically_relative(dir.path())
                              .string();
  EXPECT_THAT(text, HasSubstr("    strategy: " + sub + "\n"));
  const StrategyGraph reread = loadStrategy(file);
  ASSERT_TRUE(reread.arcs[2].sub_strategy);
  EXPECT_EQ(reread.arcs[2].sub_strategy->path, sub);
  expectSameGraph(original, reread);
  EXPECT_THAT(strategyYaml(original, exampleStrategy("")), HasSubstr("strategy: pouring.yaml"));
}

TEST(StrategyWriterTest, GraphsBuiltInCodeRoundTrip) {
  const test::TempDir dir;
  StrategyGraph g = graphOf({node("start"), node("mid", "Cup"), node("end")},
                            {arc("start", "mid", 0.1, 2.5), arc("mid", "end")}, "coded");
  g.nodes[1].window = TimeUnion{{0, 1.5}, {3, kInf}};
  Region& region = g.nodes[1].constraints[0].region;
  region.frame = "Table.top";
  region.offset = Pose{{0.1, -0.2, 1.0 / 3.0}, {0, 0, 45}};
  g.arcs[1].moving = std::vector<std::string>{"H1", "G1"};
  DomainConstraint cone;
  cone.object = "Bottle";
  cone.quantity = Quantity::kAxisZ;
  cone.region.type = RegionType::kCone;
  cone.region.half_angle_deg = {0, 30};
  g.arcs[1].constraints.push_back(cone);
  g.conditional_arcs.push_back({"mid", "end", 3, {cone}, {}});
  checkStructure(g);
  writeStrategy(dir.path() / "coded.yaml", g);
  expectSameGraph(g, loadStrategy(dir.path() / "coded.yaml"));
}

TEST(StrategyWriterTest, RefusesWhatHasNoFileForm) {
  StrategyGraph g = graphOf({node("start"), node("end")}, {arc("start", "end")});
  g.arcs[0].duration = TimeUnion();
  EXPECT_THROW(strategyYaml(g), UsageError);
  g.arcs[0].duration = TimeUnion(0, 1);
  g.nodes[1].window = TimeUnion();
  EXPECT_THROW(strategyYaml(g), UsageError);
  g.nodes[1].window.reset();
  const test::TempDir dir;
  EXPECT_THROW(writeStrategy(dir.path() / "missing/folder/g.yaml", g), InputError);
  EXPECT_THROW(writeStrategy(dir.path(), g), InputError);
}

}  // namespace
}  // namespace stratagem::strategy
