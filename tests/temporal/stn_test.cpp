#include "stratagem/temporal/stn.h"

#include <gtest/gtest.h>

#include <numeric>

#include "stratagem/core/error.h"
#include "stratagem/core/rng.h"

namespace stratagem::temporal {
namespace {

ConstraintId window(std::size_t i) { return {ConstraintId::Kind::kWindow, i}; }
ConstraintId duration(std::size_t i) { return {ConstraintId::Kind::kDuration, i}; }

TEST(StnTest, SequentialChainIsConsistentAtEarliestTimes) {
  Stn stn(3);
  stn.addRange(0, 1, 2, 5, duration(0));
  stn.addRange(1, 2, 1, 3, duration(1));
  const StnResult result = stn.solve();
  ASSERT_TRUE(result.consistent);
  EXPECT_EQ(result.assignment, (std::vector<Tick>{0, 2, 3}));
  EXPECT_TRUE(result.cycle.empty());
}

TEST(StnTest, NegativeCycleNamesExactlyItsConstraints) {
  Stn stn(4);
  stn.addRange(0, 3, 0, 100, window(0));   // not on the cycle
  stn.addRange(0, 1, 5, 10, duration(0));  // x1 >= 5
  stn.addRange(1, 2, 5, 10, duration(1));  // x2 >= x1 + 5
  stn.addRange(0, 2, 0, 8, window(1));     // x2 <= 8: cycle of length 8 - 5 - 5 < 0
  const StnResult result = stn.solve();
  ASSERT_FALSE(result.consistent);
  EXPECT_EQ(result.cycle, (std::vector<ConstraintId>{window(1), duration(0), duration(1)}));
}

TEST(StnTest, RelaxationImpliesBoundsOfAChainOnItsEnds) {
  TemporalNetwork network;
  const VarId a = network.addVariable("a");
  const VarId b = network.addVariable("b");
  const VarId c = network.addVariable("c");
  network.addDuration(a, b, TickUnion(2, 5));
  network.addDuration(b, c,
                      TickUnion({Interval<Tick>{1, 2}, Interval<Tick>{6, 7}}));  // hull [1, 7]
  network.addWindow(c, TickUnion(0, 10));
  const auto ac = relaxedDifferenceBounds(network, a, c);
  ASSERT_TRUE(ac.has_value());
  EXPECT_EQ(*ac, (Interval<Tick>{3, 10}));  // 2 + 1 up to t_c <= 10 with t_a >= 0
  const auto ca = relaxedDifferenceBounds(network, c, a);
  ASSERT_TRUE(ca.has_value());
  EXPECT_EQ(*ca, (Interval<Tick>{-10, -3}));
  network.addDuration(a, c, TickUnion(20, 30));  // beyond what the window leaves
  EXPECT_FALSE(relaxedDifferenceBounds(network, a, c).has_value());
}

TEST(StnTest, NegativeSelfLoopIsItsOwnCycle) {
  Stn stn(2);
  stn.addRange(0, 1, 0, 4, window(0));
  stn.addBound({1, 1, -1}, duration(3));
  const StnResult result = stn.solve();
  ASSERT_FALSE(result.consistent);
  EXPECT_EQ(result.cycle, (std::vector<ConstraintId>{duration(3)}));
}

TEST(StnTest, InfiniteBoundsBoundNothing) {
  Stn stn(3);
  stn.addRange(0, 1, -kTickInfinity, kTickInfinity, duration(0));
  stn.addBound({0, 2, kTickInfinity}, duration(1));
  stn.addRange(1, 2, 3, kTickInfinity, duration(2));
  stn.addRange(0, 1, 1, kTickInfinity, window(0));
  const StnResult result = stn.solve();
  ASSERT_TRUE(result.consistent);
  EXPECT_EQ(result.assignment, (std::vector<Tick>{0, 1, 4}));
}

TEST(StnTest, VariableWithoutLowerBoundGoesClosestToZero) {
  Stn stn(3);
  stn.addBound({0, 1, -3}, window(0));  // x1 <= -3, no lower bound
  stn.addBound({0, 2, 7}, window(1));   // x2 <= 7, no lower bound
  const StnResult result = stn.solve();
  ASSERT_TRUE(result.consistent);
  EXPECT_EQ(result.assignment, (std::vector<Tick>{0, -3, 0}));
}

TEST(StnTest, UnknownVariableIsMisuse) {
  Stn stn(2);
  EXPECT_THROW(stn.addBound({0, 2, 1}, window(0)), UsageError);
  EXPECT_THROW(Stn(0), UsageError);
}

/// Random difference bounds over n variables (tight enough to be inconsistent sometimes).
std::vector<DifferenceBound> randomBounds(Rng& rng, std::size_t n, std::size_t count) {
  std::vector<DifferenceBound> bounds;
  for (std::size_t k = 0; k < count; ++k) {
    bounds.push_back({rng.index(n), rng.index(n), rng.uniformInt(-6, 20)});
  }
  return bounds;
}

TEST(DistanceMatrixTest, IncrementalInsertionMatchesFloydWarshall) {
  Rng rng(11);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = 2 + rng.index(7);
    const auto bounds = randomBounds(rng, n, rng.index(3 * n));
    std::vector<std::uint32_t> tags(bounds.size());
    std::iota(tags.begin(), tags.end(), 0U);
    DistanceMatrix full(n);
    const bool consistent = full.closeAll(bounds, tags);
    DistanceMatrix incremental(n);
    bool accepted = true;
    for (std::size_t k = 0; k < bounds.size() && accepted; ++k) {
      accepted = incremental.insert(bounds[k], tags[k]);
    }
    ASSERT_EQ(accepted, consistent) << "trial " << trial;
    if (!consistent) continue;
    for (VarId i = 0; i < n; ++i) {
      for (VarId j = 0; j < n; ++j) EXPECT_EQ(incremental.distance(i, j), full.distance(i, j));
    }
  }
}

TEST(DistanceMatrixTest, RefusedInsertionChangesNothingAndUndoRestores) {
  Rng rng(12);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = 2 + rng.index(6);
    DistanceMatrix matrix(n);
    for (const DifferenceBound& b : randomBounds(rng, n, n)) {
      if (matrix.admits(b)) matrix.insert(b, 0);
    }
    std::vector<Tick> before;
    for (VarId i = 0; i < n; ++i) {
      for (VarId j = 0; j < n; ++j) before.push_back(matrix.distance(i, j));
    }
    const DistanceMatrix::Mark mark = matrix.mark();
    for (const DifferenceBound& b : randomBounds(rng, n, n)) {
      const bool admitted = matrix.admits(b);
      EXPECT_EQ(matrix.insert(b, 1), admitted);
    }
    matrix.undo(mark);
    std::vector<Tick> after;
    for (VarId i = 0; i < n; ++i) {
      for (VarId j = 0; j < n; ++j) after.push_back(matrix.distance(i, j));
    }
    EXPECT_EQ(before, after);
  }
}

TEST(DistanceMatrixTest, CycleTagsExplainTheRefusal) {
  Rng rng(13);
  int refusals = 0;
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = 2 + rng.index(6);
    const auto bounds = randomBounds(rng, n, 3 * n);
    DistanceMatrix matrix(n);
    for (std::uint32_t k = 0; k < bounds.size(); ++k) {
      if (matrix.insert(bounds[k], k)) continue;
      ++refusals;
      std::vector<std::uint32_t> tags;
      matrix.appendCycleTags(bounds[k], tags);
      // The explained edges and the refused bound alone must already be inconsistent.
      Stn stn(n);
      stn.addBound(bounds[k], {ConstraintId::Kind::kDuration, k});
      for (std::uint32_t t : tags) stn.addBound(bounds[t], {ConstraintId::Kind::kDuration, t});
      EXPECT_FALSE(stn.solve().consistent) << "trial " << trial;
      break;
    }
  }
  EXPECT_GT(refusals, 50);
}

TEST(DistanceMatrixTest, FixedEarliestAssignmentSatisfiesEveryBound) {
  Rng rng(14);
  for (int trial = 0; trial < 300; ++trial) {
    const std::size_t n = 1 + rng.index(7);
    DistanceMatrix matrix(n);
    const auto bounds = randomBounds(rng, n, 2 * n);
    std::vector<DifferenceBound> kept;
    for (const DifferenceBound& b : bounds) {
      if (matrix.insert(b, 0)) kept.push_back(b);
    }
    std::vector<Tick> earliest(n);
    for (VarId i = 0; i < n; ++i) earliest[i] = -matrix.distance(i, 0);
    const std::vector<Tick> t = matrix.fixEarliestAssignment();
    EXPECT_EQ(t[0], 0);
    for (const DifferenceBound& b : kept) EXPECT_LE(t[b.to] - t[b.from], b.bound);
    for (VarId i = 0; i < n; ++i) {
      if (earliest[i] > -kTickInfinity) {
        EXPECT_EQ(t[i], earliest[i]);
      }
    }
  }
}

}  // namespace
}  // namespace stratagem::temporal
