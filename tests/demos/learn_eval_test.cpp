#include "stratagem/demos/learn_eval.h"

#include <gtest/gtest.h>

#include <vector>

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

}  // namespace
}  // namespace stratagem::demos
