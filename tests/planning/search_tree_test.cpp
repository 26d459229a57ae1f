#include "stratagem/planning/search_tree.h"

#include <gtest/gtest.h>

#include <limits>

#include "stratagem/core/rng.h"

namespace stratagem::planning {
namespace {

TEST(SearchTreeTest, NearestAgreesWithALinearScan) {
  Rng rng(5);
  Eigen::VectorXd weights(4);
  weights << 1, 2, 0.5, 3;
  SearchTree tree(weights, 2);
  const temporal::Restrictions restrictions(2);
  const std::vector<std::uint8_t> flags(2, 0);
  for (int i = 0; i < 2000; ++i) {
    Eigen::VectorXd q(4);
    for (auto& v : q) v = rng.uniform(-3, 3);
    tree.add(i == 0 ? SearchTree::kNoParent : rng.index(tree.size()), i, q, restrictions, flags);
  }
  for (int query = 0; query < 200; ++query) {
    Eigen::VectorXd q(4);
    for (auto& v : q) v = rng.uniform(-3, 3);
    std::size_t best = 0;
    double best_distance = std::numeric_limits<double>::infinity();
    for (std::size_t n = 0; n < tree.size(); ++n) {
      const double d = tree.distance(tree.q(n), q);
      if (d < best_distance) {
        best_distance = d;
        best = n;
      }
    }
    EXPECT_DOUBLE_EQ(tree.distance(tree.q(tree.nearest(q)), q), best_distance) << best;
  }
}

TEST(SearchTreeTest, PathToRunsFromTheRoot) {
  SearchTree tree(Eigen::VectorXd::Ones(1), 1);
  const temporal::Restrictions restrictions(1);
  const std::vector<std::uint8_t> flags(1, 0);
  const auto root =
      tree.add(SearchTree::kNoParent, 0, Eigen::VectorXd::Zero(1), restrictions, flags);
  const auto a =
      tree.add(static_cast<std::int64_t>(root), 1, Eigen::VectorXd::Ones(1), restrictions, flags);
  tree.add(static_cast<std::int64_t>(root), 1, Eigen::VectorXd::Constant(1, 2), restrictions,
           flags);
  const auto b = tree.add(static_cast<std::int64_t>(a), 2, Eigen::VectorXd::Constant(1, 3),
                          restrictions, flags);
  EXPECT_EQ(tree.pathTo(b), (std::vector<std::size_t>{root, a, b}));
  EXPECT_EQ(tree.tick(b), 2);
  EXPECT_EQ(tree.q(b)[0], 3);
}

}  // namespace
}  // namespace stratagem::planning
