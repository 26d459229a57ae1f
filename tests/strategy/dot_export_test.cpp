#include "stratagem/strategy/dot_export.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "stratagem/strategy/strategy_io.h"
#include "test_support.h"

namespace stratagem::strategy {
namespace {

using test_support::exampleStrategy;
using ::testing::HasSubstr;
using ::testing::Not;
using ::testing::StartsWith;

/// The line of the DOT text that starts with `prefix` (after indentation), or "".
std::string lineStarting(const std::string& dot, const std::string& prefix) {
  std::istringstream in(dot);
  for (std::string line; std::getline(in, line);) {
    if (line.find("  " + prefix) == 0) return line;
  }
  return {};
}

TEST(DotExportTest, DrawsPourInInThePapersLook) {
  const std::string dot = toDot(loadStrategy(exampleStrategy("pour_in.yaml")));
  EXPECT_THAT(dot, StartsWith("digraph \"pour_in\" {\n  rankdir=LR;\n"));
  EXPECT_THAT(dot, HasSubstr("node [shape=circle"));
  const std::string start = lineStarting(dot, "\"start\" [");
  EXPECT_THAT(start, HasSubstr("shape=doublecircle"));
  EXPECT_THAT(start, HasSubstr("bold,filled"));
  EXPECT_THAT(start, HasSubstr("xlabel=\"x_s\""));
  EXPECT_THAT(lineStarting(dot, "\"erected\" ["), Not(HasSubstr("x_")));
  EXPECT_THAT(lineStarting(dot, "\"end\" ["), HasSubstr("xlabel=\"x_t\""));
  EXPECT_THAT(lineStarting(dot, "\"end\" ["), HasSubstr("doublecircle"));
  EXPECT_THAT(lineStarting(dot, "\"end\" ["), HasSubstr("[label=\"end\\nt ∈ [0, 60] s\""));
  const std::string above = lineStarting(dot, "\"above_cup\" [");
  EXPECT_THAT(above, Not(HasSubstr("doublecircle")));
  EXPECT_THAT(above, HasSubstr("[label=\"above_cup\\nt ∈ [0, 20] s\", xlabel=\"Bottle.opening "
                               "position ∈ cyl@Cup.opening r[0,0.03] z[0.02,0.3]\\nBottle axis_z "
                               "∈ cone@world [0°,30°]\""));
  EXPECT_THAT(
      lineStarting(dot, "\"cup_placed\" -> \"above_cup\""),
      HasSubstr("[label=\"[0.5, 10] s\\nmoving: H1\\nBottle axis_z ∈ cone@world [0°,30°]\"]"));
  EXPECT_THAT(dot, HasSubstr("}\n"));
}

TEST(DotExportTest, DrawsConditionalArcsGreyAndDashedWithTheirPriority) {
  const std::string dot = toDot(loadStrategy(exampleStrategy("force_grasp.yaml")));
  const std::string contact = lineStarting(dot, "\"descend_done\" -> \"grasp\" [label=\"F1");
  EXPECT_THAT(contact, HasSubstr("taillabel=\"1\""));
  EXPECT_THAT(contact, HasSubstr("style=dashed"));
  EXPECT_THAT(contact, HasSubstr("color=grey"));
  EXPECT_THAT(contact, HasSubstr("F1 force ∈ box@world min[-inf,-inf,5] max[inf,inf,inf]"));
  EXPECT_THAT(lineStarting(dot, "\"descend_done\" -> \"above_object\""),
              HasSubstr("taillabel=\"0\""));
  EXPECT_THAT(lineStarting(dot, "\"descend_done\" -> \"grasp\" [label=\"[0, 0.5] s"),
              HasSubstr("moving: none"));
  const std::string grasped = lineStarting(dot, "\"grasped\" [");
  EXPECT_THAT(grasped, HasSubstr("xlabel=\"Tip1 position ∈ box@Block.grip"));
  EXPECT_THAT(grasped, HasSubstr("\\ngrasp Block by H1\""));
  EXPECT_THAT(grasped, HasSubstr("penwidth=2.5"));
  EXPECT_THAT(lineStarting(dot, "\"above_object\" -> \"descend_done\""),
              HasSubstr("contact H1 ~ Block ≤ 6 mm"));
}

TEST(DotExportTest, LabelsSubStrategyArcsWithTheirName) {
  const std::string dot = toDot(loadStrategy(exampleStrategy("powerful_pouring.yaml")));
  const std::string sub = lineStarting(dot, "\"above_cup\" -> \"tilted\"");
  EXPECT_THAT(sub, HasSubstr("label=\"strategy pouring\\n[1, 12] s"));
  EXPECT_THAT(sub, HasSubstr("style=\"bold,dotted\""));
}

TEST(DotExportTest, EscapesQuotesAndBackslashes) {
  StrategyGraph g = test_support::graphOf(
      {test_support::node("a \"quoted\" id"), test_support::node("back\\slash")},
      {test_support::arc("a \"quoted\" id", "back\\slash")}, "name \"x\"");
  const std::string dot = toDot(g);
  EXPECT_THAT(dot, StartsWith("digraph \"name \\\"x\\\"\" {"));
  EXPECT_THAT(dot, HasSubstr("\"a \\\"quoted\\\" id\" -> \"back\\\\slash\""));
}

}  // namespace
}  // namespace stratagem::strategy
