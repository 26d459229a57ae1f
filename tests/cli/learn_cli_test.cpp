// `stratagem learn` end to end: the strategy and report files, the summary, bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <fstream>
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>

#include "cli_test.h"
#include "pour_demonstrations.h"
#include "standing_pour_demonstrations.h"
#include "stratagem/learning/constrained_values.h"
#include "stratagem/learning/demonstration.h"
#include "stratagem/learning/learning_metrics.h"
#include "stratagem/learning/smoothing.h"
#include "stratagem/learning/strategy_learning.h"
#include "stratagem/strategy/strategy_io.h"

namespace stratagem::test {
namespace {

const std::string kData = std::string(STRATAGEM_SOURCE_DIR) + "/data/";

/// Writes `count` pour-like demonstrations (true keyframes in their YAML) and returns their CSV
/// paths, quoted and joined by spaces.
std::string writeDemos(const TempDir& dir, int count) {
  std::string args;
  for (const learning::Demonstration& demo : pourDemos(count).demos)
    args += " '" + learning::writeDemonstration(dir.path(), demo).string() + "'";
  return args;
}

/// Writes the demonstrations with their keyframes withheld and returns their CSV paths, quoted
/// and joined by spaces.
std::string writeWithoutKeyframes(const TempDir& dir, std::vector<learning::Demonstration> demos) {
  std::string args;
  for (learning::Demonstration& demo : demos) {
    demo.keyframes.reset();
    args += " '" + learning::writeDemonstration(dir.path(), demo).string() + "'";
  }
  return args;
}

std::string readText(const std::filesystem::path& file) {
  std::ifstream in(file);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

TEST(LearnCliTest, WritesAStrategyThatPlanAcceptsAndTheReport) {
  TempDir dir;
  const auto strategy = dir.path() / "pour.yaml";
  const auto report = dir.path() / "pour.json";
  const RunResult run =
      runStratagem("learn" + writeDemos(dir, 3) + " --true-keyframes -o '" + strategy.string() +
                   "' --report '" + report.string() + "' --robot '" + kData +
                   "robots/bimanual_lwr.yaml' --scene '" + kData + "scenes/kitchen.yaml'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("learning from 3 demonstrations"), std::string::npos) << run.err;
  EXPECT_NE(run.out.find("6 nodes, 5 arcs"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("n2 -> n3: "), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("Bottle.opening position"), std::string::npos) << run.out;
  const nlohmann::json json = nlohmann::json::parse(readText(report));
  EXPECT_EQ(json["format"], "stratagem.learn-report/1");
  EXPECT_EQ(json["demos"].size(), 3u);
  EXPECT_EQ(json["arcs"].size(), 5u);
  EXPECT_NE(readText(strategy).find("Cup.opening"), std::string::npos);
  // `plan` reads it with its robot and scene defaults: it plans or finds no plan, never bad input.
  const RunResult plan = runStratagem("plan '" + strategy.string() + "' --budget 1 -o '" +
                                      (dir.path() / "pour.trajectory.json").string() + "'");
  EXPECT_NE(plan.exit_code, 2) << plan.err;
  EXPECT_EQ(plan.err.find("error"), std::string::npos) << plan.err;
}

TEST(LearnCliTest, FindsTheKeyframesWithASegmenterModel) {
  TempDir dir;
  const std::string demos = writeDemos(dir, 3);
  const auto model = dir.path() / "segmenter.json";
  ASSERT_EQ(runStratagem("learn-segmenter" + demos + " -o '" + model.string() + "'").exit_code, 0);
  const auto report = dir.path() / "pour.json";
  const RunResult run =
      runStratagem("learn" + demos + " --segmenter '" + model.string() + "' -o '" +
                   (dir.path() / "pour.yaml").string() + "' --report '" + report.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.err.find("(segmenter)"), std::string::npos) << run.err;
  const nlohmann::json json = nlohmann::json::parse(readText(report));
  ASSERT_EQ(json["demos"].size(), 3u);
  const std::size_t nodes = json["demos"][0]["keyframes"].size();
  EXPECT_GE(nodes, 2u);
  for (const auto& demo : json["demos"]) EXPECT_EQ(demo["keyframes"].size(), nodes);
  EXPECT_EQ(json["arcs"].size(), nodes - 1);
  // The alignment's refinement on, and a negative round count refused.
  const std::string rest = " --segmenter '" + model.string() + "' -o '" +
                           (dir.path() / "refined.yaml").string() + "' --refinements ";
  EXPECT_EQ(runStratagem("learn" + demos + rest + "5").exit_code, 0);
  const RunResult negative = runStratagem("learn" + demos + rest + "-1");
  EXPECT_EQ(negative.exit_code, 2);
  EXPECT_NE(negative.err.find("--refinements"), std::string::npos) << negative.err;
}

TEST(LearnCliTest, TheShippedSegmenterFindsTheNodesOfDemonstrationsMadeElsewhere) {
  // Pour-like demonstrations built in code (task-space minimum-jerk moves without pauses, 50 Hz,
  // the cup placed elsewhere each time), not by demo-gen, their keyframes withheld: the shipped
  // model and the alignment find the true chain, and learning finds its constraints.
  TempDir dir;
  const Demos demos = pourDemos(4);
  const std::string args = writeWithoutKeyframes(dir, demos.demos);
  const auto strategy = dir.path() / "pour.yaml";
  const auto report = dir.path() / "pour.json";
  const RunResult run = runStratagem("learn" + args + " -o '" + strategy.string() + "' --report '" +
                                     report.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json json = nlohmann::json::parse(readText(report));
  for (std::size_t d = 0; d < demos.demos.size(); ++d) {
    const auto found = json["demos"][d]["keyframes"].get<std::vector<double>>();
    const std::vector<double>& truth = demos.keyframes[d];
    ASSERT_EQ(found.size(), truth.size()) << d;
    for (std::size_t k = 0; k < truth.size(); ++k) EXPECT_NEAR(found[k], truth[k], 0.3) << d;
  }
  const strategy::StrategyGraph learned = strategy::loadStrategy(strategy);
  const auto has = [&](std::size_t arc, const std::string& object, const std::string& frame) {
    const auto& constraints = learned.arcs.at(arc).constraints;
    return std::any_of(constraints.begin(), constraints.end(), [&](const auto& c) {
      return c.object == object && c.region.frame == frame;
    });
  };
  EXPECT_TRUE(has(0, "Cup", "world"));  // upright
  EXPECT_TRUE(has(2, "Bottle.opening", "Cup.opening"));
  EXPECT_TRUE(has(3, "Bottle.opening", "Cup.opening"));
}

/// The share of the samples of arc `arc` (by the true keyframes) of `demos`, smoothed as
/// learning smooths its own, on which `c` holds.
double heldShare(const strategy::DomainConstraint& c,
                 const std::vector<learning::Demonstration>& demos, std::size_t arc) {
  int inside = 0, samples = 0;
  for (const learning::Demonstration& raw : demos) {
    const learning::Demonstration demo =
        learning::smoothedDemonstration(raw, learning::LearningOptions{}.smoothing_half_window_s);
    const auto at = [&](double t) {
      return static_cast<std::size_t>(
          std::lower_bound(demo.times.begin(), demo.times.end(), t - 1e-9) - demo.times.begin());
    };
    const std::vector<double>& keys = *demo.keyframes;
    const auto values = learning::constrainedValues(demo, {c.object, c.quantity}, c.region.frame,
                                                    at(keys[arc]), at(keys[arc + 1]));
    const std::vector<char> holds = learning::holdsOn(c, values);
    inside += static_cast<int>(std::count(holds.begin(), holds.end(), char{1}));
    samples += static_cast<int>(holds.size());
  }
  return samples > 0 ? static_cast<double>(inside) / samples : 0.0;
}

TEST(LearnCliTest, AStandingCupMovedBetweenDemonstrationsGivesItsOwnFrame) {
  // The cup stands still on the table in each demonstration (no pose channels, not held), 30 cm
  // apart across them; the bottle is grasped at another turn about its axis each time; keyframes
  // withheld (the shipped segmenter). The opening's relation to the cup is learned in the cup's
  // frame, holds on fresh demonstrations with the cup at other places, and the report says why
  // the world-frame alternative lost. The bottle's orientation is one axis: upright.
  TempDir dir;
  const std::string args = writeWithoutKeyframes(dir, standingPourDemos(5));
  const auto strategy = dir.path() / "standing.yaml";
  const auto report = dir.path() / "standing.json";
  const RunResult run = runStratagem("learn" + args + " -o '" + strategy.string() + "' --report '" +
                                     report.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const strategy::StrategyGraph learned = strategy::loadStrategy(strategy);
  ASSERT_EQ(learned.arcs.size(), 4u) << readText(strategy);
  const std::vector<learning::Demonstration> fresh = standingPourDemos(5, 1);
  const nlohmann::json json = nlohmann::json::parse(readText(report));
  EXPECT_NE(json["frame_rule"].get<std::string>().find("object"), std::string::npos);
  for (const std::size_t arc : {1u, 2u}) {
    const auto& constraints = learned.arcs[arc].constraints;
    const auto opening = std::find_if(constraints.begin(), constraints.end(), [](const auto& c) {
      return c.object == "Bottle.opening" && c.quantity == Quantity::kPosition;
    });
    ASSERT_NE(opening, constraints.end()) << readText(strategy);
    EXPECT_EQ(opening->region.frame, "Cup.opening") << arc;
    EXPECT_GE(heldShare(*opening, fresh, arc), 0.95) << arc;
    bool explained = false;
    for (const auto& kept : json["arcs"][arc]["constraints"]) {
      const std::string summary = kept["constraint"];
      if (summary.rfind("Bottle.opening position", 0) != 0) continue;
      ASSERT_TRUE(kept.contains("world_alternative")) << kept.dump();
      const std::string why = kept["world_alternative"]["refused"];
      explained = why.find("V/W") != std::string::npos || why.find("V/V_all") != std::string::npos;
    }
    EXPECT_TRUE(explained) << json["arcs"][arc].dump(2);
  }
  bool upright = false;
  for (const auto& arc : learned.arcs)
    for (const auto& c : arc.constraints) {
      EXPECT_FALSE(c.object == "Bottle" &&
                   (c.quantity == Quantity::kAxisX || c.quantity == Quantity::kAxisY))
          << strategy::toShortString(c);
      upright |=
          c.object == "Bottle" && c.quantity == Quantity::kAxisZ && c.region.frame == "world";
    }
  EXPECT_TRUE(upright) << readText(strategy);
}

TEST(LearnCliTest, RefusesDemonstrationsWithoutKeyframesForTrueKeyframes) {
  TempDir dir;
  learning::Demonstration demo = pourDemos(1).demos.front();
  demo.keyframes.reset();
  const auto csv = learning::writeDemonstration(dir.path(), demo);
  const RunResult run = runStratagem("learn '" + csv.string() + "' --true-keyframes -o '" +
                                     (dir.path() / "out.yaml").string() + "'");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("keyframes"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("pour_1.yaml"), std::string::npos) << run.err;
}

TEST(LearnCliTest, RefusesAMissingDemonstration) {
  TempDir dir;
  const RunResult run = runStratagem("learn '" + (dir.path() / "none.csv").string() + "' -o '" +
                                     (dir.path() / "out.yaml").string() + "'");
  EXPECT_EQ(run.exit_code, 2);
}

}  // namespace
}  // namespace stratagem::test
