#include "stratagem/learning/grasp_learning.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "pour_demonstrations.h"
#include "stratagem/core/error.h"
#include "stratagem/learning/strategy_learning.h"
#include "stratagem/strategy/strategy_io.h"

namespace stratagem::learning {
namespace {

using test::kDt;
using test::minimumJerk;
using test::sceneObject;

/// Pick and place, with a fixed Table (not recorded) and a recorded Shelf that stands still: H1
/// comes above a Block standing at another place per demonstration (0-2 s), carries it 20 cm
/// (2-4 s), and goes up without it (4-6 s). The block is recorded with 1 mm of wobble.
struct PickPlace {
  std::vector<Demonstration> demos;
  std::vector<std::vector<double>> keyframes;
};

PickPlace pickPlace(int count) {
  PickPlace out;
  for (int d = 0; d < count; ++d) {
    Demonstration demo;
    demo.name = "pick_" + std::to_string(d);
    robot::SceneObject table = sceneObject("Table", 0.04, "");
    robot::SceneObject shelf = sceneObject("Shelf", 0.3, "");
    demo.scene.objects = {table, shelf, sceneObject("Block", 0.12, "")};
    const Eigen::Vector3d block(0.5 + 0.05 * d, -0.1 + 0.04 * (d % 2), 0.8);
    const Eigen::Vector3d grip = block + Eigen::Vector3d(0, 0, 0.04);
    const Eigen::Vector3d start(0.3, 0.2, 1.1);
    const Eigen::Vector3d carry(0, 0.2, 0.05);
    for (int i = 0; i <= 300; ++i) {
      const double t = i * kDt;
      demo.times.push_back(t);
      const double wobble = 0.001 * std::sin(7 * t + d);
      const double u = minimumJerk(std::clamp(t / 2, 0.0, 1.0));
      const double v = minimumJerk(std::clamp((t - 2) / 2, 0.0, 1.0));
      const double w = minimumJerk(std::clamp((t - 4) / 2, 0.0, 1.0));
      const Eigen::Vector3d hand =
          Eigen::Vector3d(start + u * (grip - start)) + v * carry + Eigen::Vector3d(0, 0, 0.2 * w);
      const Eigen::Vector3d at = block + v * carry + Eigen::Vector3d(wobble, 0, 0);
      demo.poses["H1"].push_back({hand, Eigen::Quaterniond::Identity()});
      demo.poses["Block"].push_back({at, Eigen::Quaterniond::Identity()});
      demo.poses["Shelf"].push_back({Eigen::Vector3d(1, 0, 0.9), Eigen::Quaterniond::Identity()});
      demo.joints["G1"].push_back(Eigen::VectorXd::Constant(2, 0.5 * v));
    }
    out.keyframes.push_back({0.0, 2.0, 4.0, demo.times.back()});
    out.demos.push_back(std::move(demo));
  }
  return out;
}

TEST(GraspLearningTest, AnObjectThatStandsThenMovesWithAHandIsGraspedAndReleased) {
  const PickPlace pick = pickPlace(3);
  const std::vector<LearnedGrasp> grasps = learnGrasps(pick.demos, pick.keyframes);
  ASSERT_EQ(grasps.size(), 1u);
  EXPECT_EQ(grasps[0].object, "Block");
  EXPECT_EQ(grasps[0].hand, "H1");
  EXPECT_EQ(grasps[0].node, 1u);
  ASSERT_TRUE(grasps[0].release.has_value());
  EXPECT_EQ(*grasps[0].release, 2u);
  EXPECT_EQ(grasps[0].hand_joints, "G1");
  EXPECT_EQ(grasps[0].supports, (std::vector<std::string>{"Table", "Shelf"}));
  EXPECT_EQ(grasps[0].contact_from, 0u);  // the hand ends the first arc at the block
}

TEST(GraspLearningTest, TheLearnedChainAttachesDetachesAndLetsTouch) {
  const PickPlace pick = pickPlace(3);
  const LearnedStrategy learned = learnStrategy(pick.demos, pick.keyframes);
  const strategy::StrategyGraph& graph = learned.strategy;
  ASSERT_EQ(graph.nodes.size(), 4u);
  ASSERT_EQ(graph.nodes[1].attach.size(), 1u) << strategy::strategyYaml(graph);
  EXPECT_EQ(graph.nodes[1].attach[0].object, "Block");
  EXPECT_EQ(graph.nodes[1].attach[0].to, "H1");
  ASSERT_EQ(graph.nodes[2].detach.size(), 1u);
  EXPECT_EQ(graph.nodes[2].detach[0].object, "Block");
  const auto pairs = [](const strategy::Arc& arc) {
    std::vector<std::pair<std::string, std::string>> out;
    for (const auto& p : arc.allowed_contacts) out.emplace_back(p.first, p.second);
    return out;
  };
  using Pairs = std::vector<std::pair<std::string, std::string>>;
  EXPECT_EQ(pairs(graph.arcs[0]), (Pairs{{"H1", "Block"}, {"G1", "Block"}}));
  EXPECT_EQ(pairs(graph.arcs[1]), (Pairs{{"Block", "Table"}, {"Block", "Shelf"}}));
  EXPECT_DOUBLE_EQ(graph.arcs[1].contact_depth, kRestingDepth_m);
  EXPECT_TRUE(graph.arcs[2].allowed_contacts.empty());
  // While it is carried, the block's relation to the hand is the grasp's, not a region's.
  const auto relates = [](const strategy::DomainConstraint& c) {
    return (c.object.starts_with("Block") && c.region.frame == "H1") ||
           (c.object == "H1" && c.region.frame.starts_with("Block"));
  };
  for (const auto& c : graph.arcs[1].constraints)
    EXPECT_FALSE(relates(c)) << strategy::toShortString(c);
  for (const auto& c : graph.nodes[2].constraints)
    EXPECT_FALSE(relates(c)) << strategy::toShortString(c);
  // The written strategy is one `plan` reads: attach before detach, pairs of known names.
  EXPECT_NO_THROW(strategy::checkStructure(graph));
}

TEST(GraspLearningTest, NoGraspWhereNothingIsCarried) {
  const test::Demos pour = test::pourDemos(2);  // held objects only: the scene holds them
  EXPECT_TRUE(learnGrasps(pour.demos, pour.keyframes).empty());
  PickPlace pushed = pickPlace(2);  // the block moves, but not with the hand
  for (Demonstration& demo : pushed.demos)
    for (std::size_t i = 0; i < demo.times.size(); ++i)
      demo.poses["H1"][i].position = Eigen::Vector3d(0.3, 0.2 + 0.3 * demo.times[i] / 6, 1.1);
  EXPECT_TRUE(learnGrasps(pushed.demos, pushed.keyframes).empty());
  EXPECT_THROW(learnGrasps({}, {}), UsageError);
  strategy::StrategyGraph chain;
  chain.nodes.resize(2);
  chain.arcs.resize(1);
  LearnedGrasp beyond;
  beyond.object = "Block";
  beyond.hand = "H1";
  beyond.node = 2;  // the chain has nodes 0 and 1
  EXPECT_THROW(addGrasps(chain, {beyond}), UsageError);
}

}  // namespace
}  // namespace stratagem::learning
