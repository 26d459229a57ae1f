#include "stratagem/demos/learn_eval.h"

#include <gtest/gtest.h>

#include <vector>

#include "stratagem/core/error.h"
#include "stratagem/strategy/strategy_io.h"

namespace stratagem::demos {
namespace {

const std::string kData = std::string(STRATAGEM_SOURCE_DIR) + "/data/";

TEST(NodeMapTest, ASettleWhereNothingMovesMayShareOneLearnedNode) {
  // force_grasp: start, above_object, descend_done, grasp, grasped, end; the settle
  // descend_done -> grasp allows 0 s, the other arcs do not.
  const strategy::StrategyGraph truth =
      strategy::loadStrategy(kData + "strategies/force_grasp.yaml");
  const std::vector<bool> share = mayShare(truth);
  EXPECT_EQ(share, (std::vector<bool>{false, false, false, true, false, false}));
  const std::vector<double> truth_times{0, 2, 4, 4.3, 6, 9};
  // Five learned nodes: the settle's two true nodes are one.
  const std::vector<int> map = nodeMap(5, share, truth_times, {0, 2.1, 4.1, 6.1, 9});
  EXPECT_EQ(map, (std::vector<int>{0, 1, 2, 2, 3, 4}));
  // Where no true arc allows 0 s, fewer learned nodes than true ones cannot map.
  EXPECT_TRUE(nodeMap(5, std::vector<bool>(6, false), truth_times, {0, 2.1, 4.1, 6.1, 9}).empty());
}

TEST(NodeMapTest, MapsByOrderOrByTimeOverAnExtraNode) {
  const std::vector<bool> share(4, false);
  const std::vector<double> truth_times{0, 1, 2, 3};
  EXPECT_EQ(nodeMap(4, share, truth_times, {0, 1.1, 2.2, 3}), (std::vector<int>{0, 1, 2, 3}));
  // An extra learned node at 0.4 s is passed over.
  EXPECT_EQ(nodeMap(5, share, truth_times, {0, 0.4, 1.05, 2.1, 3}), (std::vector<int>{0, 2, 3, 4}));
  EXPECT_TRUE(nodeMap(5, share, truth_times, {0, 1, 3}).empty());  // times do not fit
}

TEST(PlannedStrategyTest, NarrowsPlacesButKeepsCapsAndTheStartArcAsLearned) {
  // start -> n1 -> end: a cap on the arc from the start and on the next arc, a box at n1 and
  // on the arc from it.
  strategy::DomainConstraint cap{"Cup", Quantity::kAxisZ, {}, {}};
  cap.region.type = strategy::RegionType::kCone;
  cap.region.half_angle_deg = {0, 10};
  strategy::DomainConstraint place{"Cup", Quantity::kPosition, {}, {}};
  place.region.min = {0, 0, 0};
  place.region.max = {0.1, 0.1, 0.1};
  strategy::StrategyGraph learned;
  learned.nodes.resize(3);
  learned.nodes[0].id = "start";
  learned.nodes[1].id = "n1";
  learned.nodes[2].id = "end";
  learned.nodes[1].constraints = {place};
  learned.arcs.resize(2);
  learned.arcs[0].from = "start";
  learned.arcs[0].to = "n1";
  learned.arcs[0].constraints = {cap, place};
  learned.arcs[1].from = "n1";
  learned.arcs[1].to = "end";
  learned.arcs[1].constraints = {cap};
  learned.arcs[1].duration = TimeUnion(1, 2);
  const strategy::StrategyGraph planned = plannedStrategy(learned, 0.1);
  EXPECT_DOUBLE_EQ(planned.nodes[1].constraints[0].region.min[0], 0.01);  // narrowed
  EXPECT_DOUBLE_EQ(planned.nodes[1].constraints[0].region.max[0], 0.09);
  EXPECT_EQ(planned.arcs[0].constraints[0].region, cap.region);  // the start arc: as learned
  EXPECT_EQ(planned.arcs[0].constraints[1].region, place.region);
  EXPECT_EQ(planned.arcs[1].constraints[0].region, cap.region);  // a cap: as learned
  EXPECT_EQ(planned.arcs[1].duration, TimeUnion(1.1, 1.9));
  EXPECT_THROW(plannedStrategy(learned, 0.5), UsageError);
}

}  // namespace
}  // namespace stratagem::demos
