#include "stratagem/temporal/ac3.h"

#include <gtest/gtest.h>

#include "allocation_counter.h"
#include "oracles.h"
#include "stratagem/core/error.h"
#include "twenty_arc_network.h"

namespace stratagem::temporal {
namespace {

/// One arc a -> b with the given durations; a and b restricted by hand.
struct OneArc {
  TemporalNetwork network;
  VarId a = network.addVariable("a");
  VarId b = network.addVariable("b");
  explicit OneArc(const TickUnion& durations) { network.addDuration(a, b, durations); }
};

TEST(Ac3NetworkTest, InitialRestrictionsIntersectWindowsWithTheDefaults) {
  TemporalNetwork network;
  const VarId a = network.addVariable("a");
  const VarId b = network.addVariable("b");
  network.addVariable("c");
  network.addWindow(a, {-5, 3});
  network.addWindow(b, {{0, 10}, {20, 30}});
  network.addWindow(b, {5, 25});
  const Ac3Network net(network);
  const Restrictions& r = net.initialRestrictions();
  EXPECT_EQ(r.toUnion(kStartVar), TickUnion(0, 0));
  EXPECT_EQ(r.toUnion(a), TickUnion(0, 3));
  EXPECT_EQ(r.toUnion(b), (TickUnion{{5, 10}, {20, 25}}));
  EXPECT_EQ(r.toUnion(3), TickUnion(0, kTickInfinity));
}

TEST(Ac3NetworkTest, DependentsPruneTheOtherEnd) {
  OneArc arc(TickUnion(1, 2));
  const Ac3Network net(arc.network);
  ASSERT_EQ(net.dependents(arc.a).size(), 1U);
  EXPECT_EQ(net.dependents(arc.a)[0], 1U);  // arc 0, prune `to`
  EXPECT_EQ(net.dependents(arc.b)[0], 0U);  // arc 0, prune `from`
  EXPECT_TRUE(net.dependents(kStartVar).empty());
}

TEST(RemoveInconsistentValuesTest, KeepsSupportedTicksWhenTheArcHolds) {
  OneArc arc(TickUnion(2, 5));
  const Ac3Network net(arc.network);
  Ac3Workspace ws(net);
  Restrictions r = net.initialRestrictions();
  r.set(arc.a, TickUnion(0, 30));
  r.set(arc.b, TickUnion(0, 20));
  EXPECT_TRUE(removeInconsistentValues(net, r, 0, ArcSide::kFrom, 6, ArcViolation::kNone, ws));
  EXPECT_EQ(r.toUnion(arc.a), TickUnion(0, 18));  // [0 - 5, 20 - 2] & [0, 30]
  EXPECT_TRUE(removeInconsistentValues(net, r, 0, ArcSide::kTo, 6, ArcViolation::kNone, ws));
  EXPECT_EQ(r.toUnion(arc.b), TickUnion(2, 20));  // [0 + 2, 18 + 5] & [0, 20]
  EXPECT_FALSE(removeInconsistentValues(net, r, 0, ArcSide::kFrom, 6, ArcViolation::kNone, ws));
}

TEST(RemoveInconsistentValuesTest, ViolatedArcMustNotCoverTheNodeTick) {
  OneArc arc(TickUnion(2, 5));
  const Ac3Network net(arc.network);
  Ac3Workspace ws(net);
  Restrictions r = net.initialRestrictions();
  r.set(arc.a, TickUnion(0, 10));
  r.set(arc.b, TickUnion(0, 20));
  // from: [r, s] = [0, 10], q = 6 in [0, 15]: ends before ([0, 6 - 1 - 2]) or starts after.
  EXPECT_TRUE(removeInconsistentValues(net, r, 0, ArcSide::kFrom, 6, ArcViolation::kAtTick, ws));
  EXPECT_EQ(r.toUnion(arc.a), (TickUnion{{0, 3}, {7, 10}}));
  // to, per from interval: [0, 3] gives [2, 8], of which t_to <= 5 ends before 6; [7, 10]
  // gives [9, 15], all starting after 6.
  EXPECT_TRUE(removeInconsistentValues(net, r, 0, ArcSide::kTo, 6, ArcViolation::kAtTick, ws));
  EXPECT_EQ(r.toUnion(arc.b), (TickUnion{{2, 5}, {9, 15}}));
}

TEST(RemoveInconsistentValuesTest, ViolatedStepMustNotLieInsideTheArc) {
  OneArc arc(TickUnion(2, 5));
  const Ac3Network net(arc.network);
  Ac3Workspace ws(net);
  Restrictions r = net.initialRestrictions();
  r.set(arc.a, TickUnion(0, 10));
  r.set(arc.b, TickUnion(0, 20));
  // The step 5 -> 6 must not lie inside [t_from, t_to]: the arc ends by 5 (t_from <= 3) or
  // starts at 6 or later; unlike a violated tick 6, t_from = 6 and t_to = 5 stay possible.
  EXPECT_TRUE(removeInconsistentValues(net, r, 0, ArcSide::kFrom, 6, ArcViolation::kOverStep, ws));
  EXPECT_EQ(r.toUnion(arc.a), (TickUnion{{0, 3}, {6, 10}}));
  EXPECT_TRUE(removeInconsistentValues(net, r, 0, ArcSide::kTo, 6, ArcViolation::kOverStep, ws));
  EXPECT_EQ(r.toUnion(arc.b), (TickUnion{{2, 5}, {8, 15}}));
}

TEST(RemoveInconsistentValuesTest, ViolationOutsideTheCoverRangeChangesNothing) {
  OneArc arc(TickUnion(2, 5));
  const Ac3Network net(arc.network);
  Ac3Workspace ws(net);
  Restrictions r = net.initialRestrictions();
  r.set(arc.a, TickUnion(10, 12));
  r.set(arc.b, TickUnion(12, 17));
  // Cover range of from is [10, 12 + 5]: q = 9 and q = 18 lie outside, q = 13 does not.
  EXPECT_FALSE(removeInconsistentValues(net, r, 0, ArcSide::kFrom, 9, ArcViolation::kAtTick, ws));
  EXPECT_FALSE(removeInconsistentValues(net, r, 0, ArcSide::kFrom, 18, ArcViolation::kAtTick, ws));
  EXPECT_TRUE(removeInconsistentValues(net, r, 0, ArcSide::kFrom, 13, ArcViolation::kAtTick, ws));
  EXPECT_EQ(r.toUnion(arc.a), TickUnion(10, 10));  // only t_from = 10 can end by 12 < 13
}

TEST(RemoveInconsistentValuesTest, EachDurationDisjunctSupportsItsOwnTicks) {
  OneArc arc(TickUnion{{1, 1}, {10, 11}});
  const Ac3Network net(arc.network);
  Ac3Workspace ws(net);
  Restrictions r = net.initialRestrictions();
  r.set(arc.a, TickUnion(0, 100));
  r.set(arc.b, TickUnion(20, 21));
  EXPECT_TRUE(removeInconsistentValues(net, r, 0, ArcSide::kFrom, 0, ArcViolation::kNone, ws));
  EXPECT_EQ(r.toUnion(arc.a), (TickUnion{{9, 11}, {19, 20}}));
}

TEST(RemoveInconsistentValuesTest, SplitsBeyondCapacityStayInsideTheOldRestriction) {
  OneArc arc(TickUnion(0, 0));
  const Ac3Network net(arc.network, 1);
  Ac3Workspace ws(net);
  Restrictions r = net.initialRestrictions();
  r.set(arc.a, TickUnion(0, 10));
  r.set(arc.b, TickUnion(0, 10));
  // [0, 4] u [6, 10] needs two intervals: with capacity 1 it stays [0, 10] (sound).
  EXPECT_FALSE(removeInconsistentValues(net, r, 0, ArcSide::kFrom, 5, ArcViolation::kAtTick, ws));
  EXPECT_EQ(r.toUnion(arc.a), TickUnion(0, 10));
}

TEST(Ac3Test, PropagatesAChainToFixpoint) {
  TemporalNetwork network;
  const VarId a = network.addVariable("a");
  const VarId b = network.addVariable("b");
  network.addDuration(kStartVar, a, {{1, 2}, {6, 7}});
  network.addDuration(a, b, {3, 4});
  network.addWindow(b, {0, 9});
  const Ac3Network net(network);
  Ac3Workspace ws(net);
  Restrictions r = net.initialRestrictions();
  ASSERT_TRUE(propagate(net, r, ws));
  EXPECT_TRUE(ws.reachedFixpoint());
  EXPECT_EQ(r.toUnion(a), (TickUnion{{1, 2}, {6, 6}}));
  EXPECT_EQ(r.toUnion(b), (TickUnion{{4, 6}, {9, 9}}));
  // A node at tick 5 where the arc a -> b is violated: that arc must end before 5 or start
  // after it, so a in [1, 2] with b = a + 3 <= 4... or a = 6.
  Restrictions child = r;
  const std::vector<std::uint8_t> violated{0, 1};
  ASSERT_TRUE(propagate(net, child, 5, violated, ws));
  EXPECT_EQ(child.toUnion(a), (TickUnion{{1, 1}, {6, 6}}));
  EXPECT_EQ(child.toUnion(b), (TickUnion{{4, 4}, {9, 9}}));
}

TEST(Ac3Test, EmptyRestrictionDiscardsTheNode) {
  TemporalNetwork network;
  const VarId a = network.addVariable("a");
  network.addDuration(kStartVar, a, {0, 10});
  const Ac3Network net(network);
  Ac3Workspace ws(net);
  Restrictions r = net.initialRestrictions();
  ASSERT_TRUE(propagate(net, r, ws));
  Restrictions child = r;
  // Violated at 0, where the arc always starts: no assignment survives.
  EXPECT_FALSE(propagate(net, child, 0, std::vector<std::uint8_t>{1}, ws));
  EXPECT_THROW(propagate(net, child, 0, std::vector<std::uint8_t>{}, ws), UsageError);
  EXPECT_THROW(propagate(net, child, 0, std::vector<std::uint8_t>{3}, ws), UsageError);
}

TEST(Ac3Test, RevisionCapStopsCreepAroundAnInconsistentCycle) {
  TemporalNetwork network;
  const VarId a = network.addVariable("a");
  const VarId b = network.addVariable("b");
  network.addDuration(a, b, {1, 1});
  network.addDuration(b, a, {1, 1});
  const Ac3Network net(network);
  Ac3Workspace ws(net, 100);
  Restrictions r = net.initialRestrictions();
  EXPECT_TRUE(propagate(net, r, ws));
  EXPECT_FALSE(ws.reachedFixpoint());
  EXPECT_EQ(ws.revisions(), 100U);
}

/// Random ArcViolation flags, one per arc, each set with probability p (at a tick or over a
/// step, equally likely).
std::vector<std::uint8_t> randomFlags(Rng& rng, std::size_t count, double p) {
  std::vector<std::uint8_t> flags(count);
  for (auto& f : flags) f = rng.bernoulli(p) ? (rng.bernoulli(0.5) ? 1 : 2) : 0;
  return flags;
}

/// Whether no violated arc's [t_from, t_to] contains its violated span: q, or [q - 1, q].
bool avoidsViolatedArcs(const TemporalNetwork& network, const std::vector<Tick>& t, Tick q,
                        const std::vector<std::uint8_t>& violated) {
  for (std::size_t k = 0; k < violated.size(); ++k) {
    const Duration& d = network.durations()[k];
    const Tick span_lo = violated[k] == 2 ? q - 1 : q;
    if (violated[k] && t[d.from] <= span_lo && q <= t[d.to]) return false;
  }
  return true;
}

/// Every solution (of the network, avoiding the violated arcs at q) lies in r.
void expectCovers(const TemporalNetwork& network, Tick horizon, const Restrictions& r, bool ok,
                  Tick q, const std::vector<std::uint8_t>& violated, int trial) {
  testing::forEachSolution(network, horizon, [&](const std::vector<Tick>& t) {
    if (!avoidsViolatedArcs(network, t, q, violated)) return true;
    EXPECT_TRUE(ok) << "trial " << trial;
    for (VarId v = 0; v < t.size(); ++v) EXPECT_TRUE(r.contains(v, t[v])) << "trial " << trial;
    return ok;
  });
}

/// No revision of any arc side changes r (with the violation flags, if any).
void expectFixpoint(const Ac3Network& net, const Restrictions& r, Tick q,
                    const std::vector<std::uint8_t>& violated, Ac3Workspace& ws, int trial) {
  for (std::size_t k = 0; k < net.arcCount(); ++k) {
    for (ArcSide side : {ArcSide::kFrom, ArcSide::kTo}) {
      Restrictions copy = r;
      EXPECT_FALSE(removeInconsistentValues(net, copy, k, side, q,
                                            static_cast<ArcViolation>(violated[k]), ws))
          << "trial " << trial << " arc " << k;
    }
  }
}

TEST(Ac3OracleTest, NeverRemovesAValueOfAConsistentAssignment) {
  Rng rng(99);
  int emptied = 0;
  int narrowed = 0;
  for (int trial = 0; trial < 10000; ++trial) {
    Tick horizon = 0;
    const TemporalNetwork network = testing::randomSmallNetwork(rng, horizon);
    const std::size_t capacity = rng.bernoulli(0.3) ? 1 + rng.index(2) : 8;
    const Ac3Network net(network, capacity);
    Ac3Workspace ws(net);
    Restrictions root = net.initialRestrictions();
    const bool root_ok = propagate(net, root, ws);
    const std::vector<std::uint8_t> none(net.arcCount(), 0);
    expectCovers(network, horizon, root, root_ok, 0, none, trial);
    if (!root_ok || net.arcCount() == 0) continue;
    if (capacity == 8) expectFixpoint(net, root, 0, none, ws, trial);
    for (int node = 0; node < 4; ++node) {
      const Tick q = rng.uniformInt(0, horizon);
      const std::vector<std::uint8_t> violated = randomFlags(rng, net.arcCount(), 0.5);
      Restrictions child = root;
      const bool child_ok = propagate(net, child, q, violated, ws);
      expectCovers(network, horizon, child, child_ok, q, violated, trial);
      emptied += child_ok ? 0 : 1;
      narrowed += child_ok && !(child == root) ? 1 : 0;
      if (child_ok && capacity == 8) expectFixpoint(net, child, q, violated, ws, trial);
    }
  }
  EXPECT_GT(emptied, 500);  // the check had teeth
  EXPECT_GT(narrowed, 800);
}

using stratagem::testing::twentyArcNetwork;

TEST(Ac3AllocationTest, PropagationAllocatesNothing) {
  const TemporalNetwork network = twentyArcNetwork();
  const Ac3Network net(network);
  ASSERT_EQ(net.arcCount(), 20U);
  Ac3Workspace ws(net);
  Restrictions parent = net.initialRestrictions();
  ASSERT_TRUE(propagate(net, parent, ws));
  Restrictions child = parent;
  std::vector<std::uint8_t> violated(net.arcCount(), 0);
  const std::size_t before = stratagem::testing::allocationCount();
  int pruned = 0;
  for (Tick q = 0; q < 300; ++q) {
    child = parent;
    violated[static_cast<std::size_t>(q) % violated.size()] = 1;
    const bool ok = propagate(net, child, q, violated, ws);
    violated[static_cast<std::size_t>(q) % violated.size()] = 0;
    pruned += ok && !(child == parent) ? 1 : 0;
    child = parent;
    propagate(net, child, ws);
    removeInconsistentValues(net, child, 3, ArcSide::kTo, q, ArcViolation::kAtTick, ws);
  }
  const std::size_t after = stratagem::testing::allocationCount();
  EXPECT_EQ(after, before);
  EXPECT_GT(pruned, 10);  // the loop did real work
}

}  // namespace
}  // namespace stratagem::temporal
