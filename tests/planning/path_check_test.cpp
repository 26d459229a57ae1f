#include "stratagem/planning/path_check.h"

#include <gtest/gtest.h>

#include "planning_support.h"

namespace stratagem::planning {
namespace {

using test::PlanningData;

TEST(ValidRunsTest, StateViolationsCutTicksAndStepViolationsCutSteps) {
  // One arc over ticks 0..9: its constraints fail at tick 3, a held joint moves into tick 6.
  std::vector<std::uint8_t> flags(10, 0);
  flags[3] = kArcStateViolated;
  flags[6] = kArcStepViolated;
  const auto runs = validRuns(flags, 1, 0);
  ASSERT_EQ(runs.size(), 3U);
  EXPECT_EQ(runs[0], (Interval<Tick>{0, 2}));
  EXPECT_EQ(runs[1], (Interval<Tick>{4, 5}));
  EXPECT_EQ(runs[2], (Interval<Tick>{6, 9}));
}

/// The sequential strategy's problem and the arc between two nodes of its split graph.
class PathCheckTest : public ::testing::Test {
 protected:
  PathCheckTest()
      : data_("tests/data/planning/sequential.yaml"),
        problem_(data_.robot, data_.scene, data_.expanded, data_.start, {}) {}

  std::size_t arc(const std::string& from, const std::string& to) const {
    const auto& names = problem_.mapping().node_of_variable;
    for (std::size_t k = 0; k < problem_.arcCount(); ++k) {
      if (names[problem_.arc(k).from] == from && names[problem_.arc(k).to] == to) return k;
    }
    ADD_FAILURE() << "no arc " << from << " -> " << to;
    return 0;
  }
  temporal::VarId variable(const std::string& id) const {
    return *problem_.mapping().variableOf(id);
  }
  /// Flags of `ticks` ticks, all clear.
  std::vector<std::uint8_t> clear(std::size_t ticks) const {
    return std::vector<std::uint8_t>(ticks * problem_.arcCount(), 0);
  }
  void set(std::vector<std::uint8_t>& flags, std::size_t tick, std::size_t k, std::uint8_t f) {
    flags[tick * problem_.arcCount() + k] = f;
  }

  PlanningData data_;
  PlanningProblem problem_;
};

TEST_F(PathCheckTest, ACleanPathIsConsistentWithTheTargetAtItsEnd) {
  const PathCheck check = checkPath(problem_, clear(201));
  ASSERT_TRUE(check.consistent());
  EXPECT_EQ(check.assignment[problem_.targetVariable()], 200);
  EXPECT_GE(check.assignment[variable("a")], 50);  // duration [0.5, 10] s
}

TEST_F(PathCheckTest, ANodeSitsWhereItsConstraintsHold) {
  auto flags = clear(201);
  const std::size_t node_a = arc("a", "a#out");
  for (std::size_t t = 0; t <= 200; ++t) {
    if (t != 120) set(flags, t, node_a, kArcStateViolated);
  }
  const PathCheck check = checkPath(problem_, flags);
  ASSERT_TRUE(check.consistent());
  EXPECT_EQ(check.assignment[variable("a")], 120);
}

TEST_F(PathCheckTest, AnArcViolatedWhereItMustHoldIsInconsistent) {
  auto flags = clear(201);
  // start -> a lasts at least 50 ticks from 0, so it covers tick 30 whatever a is.
  set(flags, 30, arc("start", "a"), kArcStateViolated);
  EXPECT_EQ(checkPath(problem_, flags).verdict, temporal::Verdict::kInconsistent);
}

TEST_F(PathCheckTest, APathTooShortForTheDurationsIsInconsistent) {
  // Two arcs of at least 0.5 s each cannot fit into 0.8 s.
  EXPECT_EQ(checkPath(problem_, clear(81)).verdict, temporal::Verdict::kInconsistent);
}

}  // namespace
}  // namespace stratagem::planning
