#include "stratagem/learning/strategy_learning.h"

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <nlohmann/json.hpp>
#include <random>

#include "pour_demonstrations.h"
#include "region_spec_oracle.h"
#include "stratagem/constraints/frame_change.h"
#include "stratagem/constraints/region_spec.h"
#include "stratagem/core/error.h"
#include "stratagem/core/pose.h"
#include "stratagem/learning/smoothing.h"
#include "stratagem/strategy/strategy_io.h"
#include "temp_dir.h"

namespace stratagem::learning {
namespace {

using strategy::RegionType;
using test::Demos;
using test::kDt;
using test::minimumJerk;
using test::pourDemos;
using test::sceneObject;

/// The constraints module's region of a written region (degrees to radians).
std::shared_ptr<const constraints::Region> regionOf(const strategy::DomainConstraint& c,
                                                    int dimension) {
  return constraints::makeRegion(test::specOf(c.region), c.quantity, dimension);
}

/// How many of the values (in the constraint's frame) lie outside its region.
int outside(const strategy::DomainConstraint& c, const std::vector<Eigen::VectorXd>& values) {
  const auto region = regionOf(c, static_cast<int>(values.front().size()));
  const Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  const Eigen::Isometry3d offset = c.region.offset.toIsometry();
  int count = 0;
  for (const Eigen::VectorXd& v : values) {
    Eigen::VectorXd in = v;
    if (c.quantity == Quantity::kPosition) {
      in = constraints::pointInRegion(frame, offset, v.head<3>()).value;
    } else if (c.quantity != Quantity::kJoints) {
      in = constraints::vectorInRegion(frame, offset, v.head<3>()).value;
    }
    if (!region->contains(in)) ++count;
  }
  return count;
}

std::size_t nearest(const std::vector<double>& times, double t) {
  std::size_t best = 0;
  for (std::size_t i = 0; i < times.size(); ++i) {
    if (std::abs(times[i] - t) < std::abs(times[best] - t)) best = i;
  }
  return best;
}

/// Every constraint of the strategy holds on every training sample of its arc or node, as the
/// learner sees the samples (smoothed with the default half-window).
void expectHoldsOnTraining(const strategy::StrategyGraph& graph, const Demos& demos) {
  for (std::size_t d = 0; d < demos.demos.size(); ++d) {
    const Demonstration demo =
        smoothedDemonstration(demos.demos[d], LearningOptions{}.smoothing_half_window_s);
    const std::vector<double>& keys = demos.keyframes[d];
    for (std::size_t k = 0; k < graph.arcs.size(); ++k) {
      for (const auto& c : graph.arcs[k].constraints) {
        const auto values =
            constrainedValues(demo, {c.object, c.quantity}, c.region.frame,
                              nearest(demo.times, keys[k]), nearest(demo.times, keys[k + 1]));
        EXPECT_EQ(outside(c, values), 0)
            << demo.name << " arc " << k << " " << strategy::toShortString(c);
      }
    }
    for (std::size_t k = 0; k < graph.nodes.size(); ++k) {
      for (const auto& c : graph.nodes[k].constraints) {
        const std::size_t i = nearest(demo.times, keys[k]);
        const auto values = constrainedValues(demo, {c.object, c.quantity}, c.region.frame, i, i);
        EXPECT_EQ(outside(c, values), 0)
            << demo.name << " node " << k << " " << strategy::toShortString(c);
      }
    }
  }
}

const strategy::DomainConstraint* find(const std::vector<strategy::DomainConstraint>& all,
                                       const std::string& object, Quantity quantity) {
  for (const auto& c : all) {
    if (c.object == object && c.quantity == quantity) return &c;
  }
  return nullptr;
}

TEST(StrategyLearningTest, LearnsThePourInConstraintsFromThreeDemonstrations) {
  const Demos demos = pourDemos(3);
  const auto begin = std::chrono::steady_clock::now();
  const LearnedStrategy learned = learnStrategy(demos.demos, demos.keyframes);
  const double seconds =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - begin).count();
  std::cout << "learning 3 pour-like demonstrations: " << seconds << " s\n"
            << strategy::strategyYaml(learned.strategy);
  const strategy::StrategyGraph& graph = learned.strategy;
  ASSERT_EQ(graph.nodes.size(), 6u);
  EXPECT_EQ(graph.nodes.front().id, "start");
  EXPECT_EQ(graph.nodes[1].id, "n1");
  EXPECT_EQ(graph.nodes.back().id, "end");
  ASSERT_EQ(graph.arcs.size(), 5u);
  // 1. the cup is placed upright, here at one heading throughout (an orientation box); only H2
  // moves.
  const auto* cup_up = find(graph.arcs[0].constraints, "Cup", Quantity::kOrientation);
  ASSERT_NE(cup_up, nullptr);
  EXPECT_EQ(cup_up->region.frame, "world");
  for (int k = 0; k < 3; ++k) {
    EXPECT_LT(cup_up->region.max[k] - cup_up->region.min[k], 10.0) << k;
    EXPECT_TRUE(cup_up->region.min[k] <= 0 && cup_up->region.max[k] >= 0) << k;
  }
  EXPECT_EQ(graph.arcs[0].moving, std::vector<std::string>{"H2"});
  // 2. the bottle upright while it is brought above the cup.
  const auto* bottle_up = find(graph.arcs[1].constraints, "Bottle", Quantity::kAxisZ);
  ASSERT_NE(bottle_up, nullptr);
  EXPECT_EQ(bottle_up->region.frame, "world");
  EXPECT_LT(bottle_up->region.half_angle_deg.hi, 10.0);
  EXPECT_EQ(graph.arcs[1].moving, std::vector<std::string>{"H1"});
  // 3. and 4. the opening in the cup opening's frame while tilting, not in the world.
  for (const std::size_t k : {2u, 3u}) {
    const auto* opening = find(graph.arcs[k].constraints, "Bottle.opening", Quantity::kPosition);
    ASSERT_NE(opening, nullptr) << k;
    EXPECT_EQ(opening->region.frame, "Cup.opening") << k;
  }
  // At the tilted node the bottle is tilted (a change from above the cup, where it was upright).
  const auto* tilt = find(graph.nodes[3].constraints, "Bottle", Quantity::kAxisZ);
  ASSERT_NE(tilt, nullptr);
  EXPECT_EQ(tilt->region.frame, "world");
  for (const double upright_deg : {0.0, 30.0, 180.0}) {
    const Eigen::Vector3d up(std::sin(degToRad(upright_deg)), 0, std::cos(degToRad(upright_deg)));
    EXPECT_EQ(outside(*tilt, {Eigen::VectorXd(up)}), 1) << upright_deg;
  }
  // Once placed, the cup is held still: the later nodes say nothing of it.
  for (const std::size_t k : {2u, 3u, 4u}) {
    for (const auto& c : graph.nodes[k].constraints)
      EXPECT_NE(c.object.substr(0, 3), "Cup") << k << " " << strategy::toShortString(c);
  }
  // Neither the recorded but fixed Table nor the hands holding the objects are constrained.
  for (const auto& arc : graph.arcs) {
    for (const auto& c : arc.constraints) {
      EXPECT_NE(c.object.substr(0, 5), "Table") << strategy::toShortString(c);
      EXPECT_NE(c.object.front(), 'H') << strategy::toShortString(c);
    }
  }
  // Durations cover the demonstrated ones: from the shortest to the longest and a margin more.
  for (std::size_t k = 0; k < graph.arcs.size(); ++k) {
    double shortest = 1e9, longest = 0;
    for (const auto& keys : demos.keyframes) {
      EXPECT_TRUE(graph.arcs[k].duration.contains(keys[k + 1] - keys[k])) << k;
      shortest = std::min(shortest, keys[k + 1] - keys[k]);
      longest = std::max(longest, keys[k + 1] - keys[k]);
    }
    ASSERT_EQ(graph.arcs[k].duration.intervals().size(), 1u);
    EXPECT_DOUBLE_EQ(graph.arcs[k].duration.intervals()[0].lo, shortest) << k;
    EXPECT_DOUBLE_EQ(graph.arcs[k].duration.intervals()[0].hi,
                     longest * (1 + LearningOptions{}.duration_margin))
        << k;
  }
  expectHoldsOnTraining(graph, demos);
}

TEST(StrategyLearningTest, ANodeKeepsAChangeItsArcMakesThoughTheRegionIsWide) {
  // With a workspace ratio no region meets, only changes are kept at nodes: the tilt at the
  // tilted node (upright before), and nothing without the change criterion.
  const Demos demos = pourDemos(2);
  LearningOptions options;
  options.max_workspace_ratio = 1e-12;
  const auto tilt_of = [&](const LearningOptions& o) -> std::optional<strategy::DomainConstraint> {
    const LearnedStrategy learned = learnStrategy(demos.demos, demos.keyframes, o);
    const auto* found = find(learned.strategy.nodes[3].constraints, "Bottle", Quantity::kAxisZ);
    if (found == nullptr) return std::nullopt;
    return *found;  // a copy: the learned strategy dies here
  };
  const auto tilt = tilt_of(options);
  ASSERT_TRUE(tilt.has_value());
  EXPECT_EQ(outside(*tilt, {Eigen::VectorXd(Eigen::Vector3d::UnitZ())}), 1);
  options.max_change_ratio = 0;
  EXPECT_FALSE(tilt_of(options).has_value());
}

TEST(StrategyLearningTest, TheStrategyRoundTripsThroughTheReader) {
  const Demos demos = pourDemos(2);
  LearningOptions options;
  options.strategy_name = "pour_learned";
  const LearnedStrategy learned = learnStrategy(demos.demos, demos.keyframes, options);
  test::TempDir dir;
  const std::filesystem::path file = dir.path() / "learned.yaml";
  strategy::writeStrategy(file, learned.strategy);
  const strategy::StrategyGraph loaded = strategy::loadStrategy(file);
  EXPECT_EQ(loaded.name, "pour_learned");
  ASSERT_EQ(loaded.nodes.size(), learned.strategy.nodes.size());
  ASSERT_EQ(loaded.arcs.size(), learned.strategy.arcs.size());
  for (std::size_t k = 0; k < loaded.arcs.size(); ++k) {
    ASSERT_EQ(loaded.arcs[k].constraints.size(), learned.strategy.arcs[k].constraints.size());
    for (std::size_t c = 0; c < loaded.arcs[k].constraints.size(); ++c) {
      EXPECT_EQ(loaded.arcs[k].constraints[c].region,
                learned.strategy.arcs[k].constraints[c].region);
    }
    EXPECT_EQ(loaded.arcs[k].moving, learned.strategy.arcs[k].moving);
  }
  expectHoldsOnTraining(loaded, demos);
}

TEST(StrategyLearningTest, MoreDemonstrationsGiveLargerRegionsCoveringAll) {
  const Demos one = pourDemos(1);
  const Demos three = pourDemos(3);
  const auto volume_of = [](const LearnedStrategy& learned) {
    // The opening in the cup opening's frame while tilting.
    const auto* c =
        find(learned.strategy.arcs[2].constraints, "Bottle.opening", Quantity::kPosition);
    EXPECT_NE(c, nullptr);
    for (const auto& kept : learned.report.arcs[2].constraints) {
      if (c && kept.summary == strategy::toShortString(*c)) return kept.volume;
    }
    return 0.0;
  };
  // The hulls, without growth: more demonstrations enclose more.
  LearningOptions hull;
  hull.grow = false;
  const LearnedStrategy learned = learnStrategy(three.demos, three.keyframes, hull);
  const double alone = volume_of(learnStrategy(one.demos, one.keyframes, hull));
  EXPECT_LT(alone, volume_of(learned));
  expectHoldsOnTraining(learned.strategy, three);
  // One demonstration shows no spread: its regions grow by the prior.
  EXPECT_GT(volume_of(learnStrategy(one.demos, one.keyframes)), 10 * alone);
  expectHoldsOnTraining(learnStrategy(three.demos, three.keyframes).strategy, three);
}

TEST(StrategyLearningTest, AStillObjectGivesATightConstraintAndAFreeOneNone) {
  // Two objects moved by hands H1 and H2 over two segments: the Lid stays 10 cm above the
  // Box on the second segment while both move together; a Ball wanders at random throughout.
  std::vector<Demonstration> demos;
  std::vector<std::vector<double>> keyframes;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> wander(-0.3, 0.3);
  for (int d = 0; d < 3; ++d) {
    Demonstration demo;
    demo.name = "still_" + std::to_string(d);
    robot::SceneObject box = sceneObject("Box", 0.1, "");
    robot::SceneObject lid = sceneObject("Lid", 0.02, "");
    robot::SceneObject ball = sceneObject("Ball", 0.05, "");
    demo.scene.objects = {box, lid, ball};
    const Eigen::Vector3d start(0.2 * d, 0, 1);
    Eigen::Vector3d ball_at(wander(rng), wander(rng), 1 + wander(rng));
    for (int i = 0; i <= 200; ++i) {
      const double t = i * kDt;
      demo.times.push_back(t);
      const double u = minimumJerk(std::clamp(t - 2.0, 0.0, 2.0) / 2.0);
      const Eigen::Vector3d box_at = start + u * Eigen::Vector3d(0.3, 0.2, 0);
      const Eigen::Vector3d lid_at =
          t < 2.0 ? start + Eigen::Vector3d(0.3 * minimumJerk(t / 2), 0.4, 0.3)
                  : box_at + Eigen::Vector3d(0, 0, 0.1);
      if (i % 10 == 0) ball_at = Eigen::Vector3d(wander(rng), wander(rng), 1 + wander(rng));
      const Eigen::Quaterniond spin(Eigen::AngleAxisd(wander(rng) * 10, Eigen::Vector3d::UnitZ()) *
                                    Eigen::AngleAxisd(wander(rng) * 5, Eigen::Vector3d::UnitX()));
      demo.poses["Box"].push_back({box_at, Eigen::Quaterniond::Identity()});
      demo.poses["Lid"].push_back({lid_at, Eigen::Quaterniond::Identity()});
      demo.poses["Ball"].push_back({ball_at, spin});
    }
    keyframes.push_back({0.0, 2.0, demo.times.back()});
    demos.push_back(std::move(demo));
  }
  const LearnedStrategy learned = learnStrategy(demos, keyframes);
  const auto& second = learned.strategy.arcs[1].constraints;
  // The Lid in a frame on the Box, or the Box in a frame on the Lid: one relation.
  const strategy::DomainConstraint* relation = nullptr;
  for (const char* object : {"Lid.opening", "Lid", "Box.opening", "Box"}) {
    const auto* c = find(second, object, Quantity::kPosition);
    if (c && !relation) relation = c;
  }
  ASSERT_NE(relation, nullptr) << strategy::strategyYaml(learned.strategy);
  const bool lid = relation->object.starts_with("Lid");
  EXPECT_EQ(relation->region.frame, lid ? "Box.opening" : "Lid.opening")
      << strategy::toShortString(*relation);
  for (const auto& arc : learned.strategy.arcs) {
    for (const auto& c : arc.constraints) {
      EXPECT_NE(c.object.substr(0, 4), "Ball") << strategy::toShortString(c);
    }
  }
}

TEST(StrategyLearningTest, AnOrientationHeldThroughoutIsABoxAndATurningBodyKeepsItsAxes) {
  // H2 slides a Tray over two segments, kept level within 4 degrees (roll and pitch wander
  // otherwise in each demonstration) at a heading of 90 +- 2 degrees; H1 turns a Bottle by 90
  // degrees about x on the first segment and holds it on the second.
  std::vector<Demonstration> demos;
  std::vector<std::vector<double>> keyframes;
  for (int d = 0; d < 4; ++d) {
    Demonstration demo;
    demo.name = "level_" + std::to_string(d);
    demo.scene.objects = {sceneObject("Tray", 0.02, "H2"), sceneObject("Bottle", 0.25, "H1")};
    const double phase = 1.3 * d;
    for (int i = 0; i <= 300; ++i) {
      const double t = i * kDt;
      demo.times.push_back(t);
      const double u = minimumJerk(std::clamp(t / 3.0, 0.0, 1.0));
      const double roll = degToRad(4) * std::sin(2.1 * t + phase);
      const double pitch = degToRad(4) * std::cos(1.7 * t + 2 * phase);
      const double yaw = degToRad(90 + 2 * std::sin(0.9 * t + phase));
      const Eigen::Quaterniond level(rotationFromRpy(Eigen::Vector3d(roll, pitch, yaw)));
      const Eigen::Vector3d tray(0.5 + 0.05 * d + 0.3 * std::min(t, 6.0) / 6.0, -0.2, 0.8);
      demo.poses["H2"].push_back({tray, level});
      const Eigen::Quaterniond turn(Eigen::AngleAxisd(u * kPi / 2, Eigen::Vector3d::UnitX()));
      demo.poses["H1"].push_back({Eigen::Vector3d(0.3, 0.3 + 0.02 * d, 1.0), turn});
    }
    keyframes.push_back({0.0, 3.0, demo.times.back()});
    demos.push_back(std::move(demo));
  }
  const LearnedStrategy learned = learnStrategy(demos, keyframes);
  for (const auto& arc : learned.strategy.arcs) {
    const auto* level = find(arc.constraints, "Tray", Quantity::kOrientation);
    ASSERT_NE(level, nullptr) << strategy::strategyYaml(learned.strategy);
    EXPECT_EQ(level->region.frame, "world");
    for (int k = 0; k < 2; ++k) {  // level: roll and pitch within what was shown, and a little
      EXPECT_LE(level->region.min[k], -3.9);
      EXPECT_GE(level->region.min[k], -6.0);
      EXPECT_GE(level->region.max[k], 3.9);
      EXPECT_LE(level->region.max[k], 6.0);
    }
    EXPECT_GE(level->region.min[2], 86.0);
    EXPECT_LE(level->region.max[2], 94.0);
    for (const auto& c : arc.constraints) {  // the box says what the Tray's axes would
      EXPECT_FALSE(c.object == "Tray" && c.quantity != Quantity::kOrientation &&
                   c.quantity != Quantity::kPosition && c.quantity != Quantity::kVelocity)
          << strategy::toShortString(c);
      EXPECT_FALSE(c.object.starts_with("Bottle") && c.quantity == Quantity::kOrientation)
          << strategy::toShortString(c);
    }
  }
  expectHoldsOnTraining(learned.strategy, {demos, keyframes});
}

/// Four demonstrations: H2 lifts a Cup (10 cm tall) from its own start, then slides it to an
/// end spread `spread` m across in x between the demonstrations.
std::pair<std::vector<Demonstration>, std::vector<std::vector<double>>> slideDemos(double spread) {
  std::vector<Demonstration> demos;
  std::vector<std::vector<double>> keyframes;
  for (int d = 0; d < 4; ++d) {
    Demonstration demo;
    demo.name = "slide_" + std::to_string(d);
    demo.scene.objects = {sceneObject("Cup", 0.1, "H2")};
    const Eigen::Vector3d start(0.3 + 0.04 * d, -0.3, 0.8);
    const Eigen::Vector3d up = start + Eigen::Vector3d(0, 0, 0.1);
    const Eigen::Vector3d end(0.6 + spread * (d / 3.0 - 0.5), -0.1 + 0.003 * d, 0.9);
    for (int i = 0; i <= 200; ++i) {
      const double t = i * kDt;
      demo.times.push_back(t);
      const Eigen::Vector3d at = t < 2
                                     ? Eigen::Vector3d(start + minimumJerk(t / 2) * (up - start))
                                     : Eigen::Vector3d(up + minimumJerk((t - 2) / 2) * (end - up));
      demo.poses["H2"].push_back({at, Eigen::Quaterniond::Identity()});
    }
    keyframes.push_back({0.0, 2.0, demo.times.back()});
    demos.push_back(std::move(demo));
  }
  return {demos, keyframes};
}

TEST(StrategyLearningTest, TheEndKeepsAPlaceTheDemonstrationsAgreeOnNotWhereTheyStopped) {
  const auto [together, together_keys] = slideDemos(0.02);
  const LearnedStrategy target = learnStrategy(together, together_keys);
  const auto& end = target.strategy.nodes.back().constraints;
  const auto* place = find(end, "Cup.opening", Quantity::kPosition);  // the cup or its opening
  const double z = place ? 0.95 : 0.9;
  if (!place) place = find(end, "Cup", Quantity::kPosition);
  ASSERT_NE(place, nullptr) << strategy::strategyYaml(target.strategy);
  EXPECT_EQ(outside(*place, {Eigen::VectorXd(Eigen::Vector3d(0.6, -0.1, z))}), 0);
  EXPECT_EQ(outside(*place, {Eigen::VectorXd(Eigen::Vector3d(0.7, -0.1, z))}), 1);
  const auto [apart, apart_keys] = slideDemos(0.4);  // 40 cm apart: left anywhere
  const LearnedStrategy anywhere = learnStrategy(apart, apart_keys);
  for (const auto& c : anywhere.strategy.nodes.back().constraints)
    EXPECT_NE(c.quantity, Quantity::kPosition) << strategy::toShortString(c);
  expectHoldsOnTraining(target.strategy, {together, together_keys});
}

TEST(StrategyLearningTest, AFreeObjectIsLeftAloneWhereItStandsUntilItMoves) {
  // A Block (free, recorded) stands at another place in each demonstration while H1 comes down
  // above it, then moves with H1 as it is lifted.
  std::vector<Demonstration> demos;
  std::vector<std::vector<double>> keyframes;
  for (int d = 0; d < 4; ++d) {
    Demonstration demo;
    demo.name = "lift_" + std::to_string(d);
    demo.scene.objects = {sceneObject("Block", 0.12, "")};
    const Eigen::Vector3d block(0.5 + 0.06 * d, -0.1 + 0.05 * (d % 2), 0.8);
    const Eigen::Vector3d hand_start(0.3, 0.2, 1.1);
    const Eigen::Vector3d above = block + Eigen::Vector3d(0, 0, 0.06);
    for (int i = 0; i <= 200; ++i) {
      const double t = i * kDt;
      demo.times.push_back(t);
      const double lift = 0.15 * minimumJerk(std::clamp((t - 2) / 2, 0.0, 1.0));
      const Eigen::Vector3d hand =
          t < 2 ? Eigen::Vector3d(hand_start + minimumJerk(t / 2) * (above - hand_start))
                : Eigen::Vector3d(above + Eigen::Vector3d(0, 0, lift));
      demo.poses["H1"].push_back({hand, Eigen::Quaterniond::Identity()});
      demo.poses["Block"].push_back(
          {block + Eigen::Vector3d(0, 0, lift), Eigen::Quaterniond::Identity()});
    }
    keyframes.push_back({0.0, 2.0, demo.times.back()});
    demos.push_back(std::move(demo));
  }
  const LearnedStrategy learned = learnStrategy(demos, keyframes);
  const auto standing = [](const strategy::DomainConstraint& c) {
    return c.object.starts_with("Block");
  };
  for (const auto& c : learned.strategy.arcs[0].constraints)
    EXPECT_FALSE(standing(c)) << strategy::toShortString(c);
  for (const auto& c : learned.strategy.nodes[1].constraints)
    EXPECT_FALSE(standing(c)) << strategy::toShortString(c);
  // The hand's way to the block is in the block's frame, wherever it stands.
  const auto* approach = find(learned.strategy.nodes[1].constraints, "H1", Quantity::kPosition);
  ASSERT_NE(approach, nullptr) << strategy::strategyYaml(learned.strategy);
  EXPECT_TRUE(approach->region.frame.starts_with("Block")) << strategy::toShortString(*approach);
  expectHoldsOnTraining(learned.strategy, {demos, keyframes});
}

TEST(StrategyLearningTest, AHandThatMovesInAMinorityOfDemonstrationsIsHeldStill) {
  // Demonstration 1's first node is placed 1 s late, into the bottle's move: H1 moves on its
  // first segment there, not in the other two. The arc holds H1 still and moves H2.
  Demos demos = pourDemos(3);
  demos.keyframes[0][1] += 1.0;
  const LearnedStrategy learned = learnStrategy(demos.demos, demos.keyframes);
  EXPECT_EQ(learned.strategy.arcs[0].moving, std::vector<std::string>{"H2"});
  EXPECT_EQ(learned.strategy.arcs[1].moving, std::vector<std::string>{"H1"});
}

TEST(StrategyLearningTest, ReportsInTheLearnReportFormat) {
  const Demos demos = pourDemos(2);
  const LearnedStrategy learned = learnStrategy(demos.demos, demos.keyframes);
  const nlohmann::json json = nlohmann::json::parse(learnReportJson(learned.report));
  EXPECT_EQ(json["format"], "stratagem.learn-report/1");
  ASSERT_EQ(json["demos"].size(), 2u);
  EXPECT_EQ(json["demos"][0]["name"], "pour_1");
  EXPECT_EQ(json["demos"][0]["nodes"][0], "start");
  EXPECT_EQ(json["demos"][1]["keyframes"].size(), 6u);
  ASSERT_EQ(json["arcs"].size(), 5u);
  EXPECT_EQ(json["arcs"][2]["from"], "n2");
  EXPECT_GT(json["arcs"][2]["candidates"].get<int>(), 0);
  EXPECT_EQ(json["arcs"][2]["kept"].get<std::size_t>(),
            learned.strategy.arcs[2].constraints.size());
}

TEST(StrategyLearningTest, FramesAreOnlyWhatThePlanSceneHas) {
  // Without the cup's opening among the target frames, the opening above the cup is learned in
  // another frame; targetFrames lists objects and features.
  const Demos demos = pourDemos(2);
  robot::Scene scene = demos.demos.front().scene;
  std::vector<std::string> frames = targetFrames(scene);
  EXPECT_NE(std::find(frames.begin(), frames.end(), "Cup.opening"), frames.end());
  EXPECT_NE(std::find(frames.begin(), frames.end(), "Table"), frames.end());
  frames.erase(std::find(frames.begin(), frames.end(), "Cup.opening"));
  frames.erase(std::find(frames.begin(), frames.end(), "Cup"));
  LearningOptions options;
  options.target_frames = frames;
  const LearnedStrategy learned = learnStrategy(demos.demos, demos.keyframes, options);
  for (const auto& arc : learned.strategy.arcs)
    for (const auto& c : arc.constraints)
      EXPECT_EQ(c.region.frame.rfind("Cup", 0), std::string::npos) << strategy::toShortString(c);
  for (const auto& node : learned.strategy.nodes)
    for (const auto& c : node.constraints)
      EXPECT_EQ(c.region.frame.rfind("Cup", 0), std::string::npos) << strategy::toShortString(c);
}

TEST(StrategyLearningTest, ReportsTheFrameRuleAndTheWorldAlternative) {
  const Demos demos = pourDemos(3);
  const LearnedStrategy learned = learnStrategy(demos.demos, demos.keyframes);
  const nlohmann::json json = nlohmann::json::parse(learnReportJson(learned.report));
  EXPECT_EQ(json["frame_rule"], kFrameRule);
  // The opening in the cup opening's frame while tilting; the world's box lost, and why.
  bool found = false;
  for (const auto& kept : json["arcs"][2]["constraints"]) {
    if (kept["constraint"].get<std::string>().find("@Cup.opening") == std::string::npos) continue;
    found = true;
    ASSERT_TRUE(kept.contains("world_alternative")) << kept.dump();
    EXPECT_NE(kept["world_alternative"]["constraint"].get<std::string>().find("@world"),
              std::string::npos);
    EXPECT_FALSE(kept["world_alternative"]["refused"].get<std::string>().empty());
    EXPECT_GE(kept["growth"].get<double>(), 0.0);
  }
  EXPECT_TRUE(found) << json["arcs"][2].dump(2);
}

TEST(StrategyLearningTest, RefusesKeyframesThatDoNotFit) {
  Demos demos = pourDemos(2);
  auto wrong = demos.keyframes;
  wrong[1].pop_back();
  EXPECT_THROW(learnStrategy(demos.demos, wrong), InputError);
  wrong = demos.keyframes;
  std::swap(wrong[0][1], wrong[0][2]);
  EXPECT_THROW(learnStrategy(demos.demos, wrong), InputError);
  wrong = demos.keyframes;
  wrong[0].back() += 1.0;
  EXPECT_THROW(learnStrategy(demos.demos, wrong), InputError);
  EXPECT_THROW(learnStrategy({}, {}), UsageError);
  Demos other = pourDemos(2);
  other.demos[1].scene.objects.pop_back();  // no Bottle
  other.demos[1].poses.erase("H1");
  EXPECT_THROW(learnStrategy(other.demos, other.keyframes), InputError);
}

}  // namespace
}  // namespace stratagem::learning
