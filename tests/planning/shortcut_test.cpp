#include "stratagem/planning/shortcut.h"

#include <gtest/gtest.h>

#include "hand_made_plan.h"
#include "planning_support.h"
#include "stratagem/core/error.h"
#include "stratagem/planning/path_check.h"

namespace stratagem::planning {
namespace {

using test::PlanningData;

/// Joint-space length of a path.
double jointLength(const std::vector<Eigen::VectorXd>& path) {
  double length = 0;
  for (std::size_t t = 1; t < path.size(); ++t) length += (path[t] - path[t - 1]).norm();
  return length;
}

/// tests/data/planning/post_hold.yaml with a hand-made staircase path: H1's joints 2 and 6
/// (configuration indices H1[1], H1[5]) alternately 20 ticks of 0.005 rad, 5 legs each, out to
/// node `lifted` (tick 200) and back: 400 ticks, where straight lines would need about 2 x 29.
class ShortcutTest : public ::testing::Test {
 protected:
  ShortcutTest()
      : data_("tests/data/planning/post_hold.yaml"),
        problem_(data_.robot, data_.scene, data_.expanded, data_.start, {}) {
    const auto& h1 = *data_.robot.findGroup("H1");
    plan_ = test::provenPlan(problem_, test::zigZag(data_.start, h1[1], h1[5], 0.005, 20, 10));
  }

  Plan shortcutWithSeed(std::uint64_t seed) const {
    Rng rng(seed);
    return shortcut(problem_, plan_, rng);
  }

  PlanningData data_;
  PlanningProblem problem_;
  Plan plan_;
};

TEST_F(ShortcutTest, TheHandMadePlanIsValid) {
  ASSERT_TRUE(plan_.solved());
  EXPECT_EQ(plan_.configurations.size(), 401U);
  EXPECT_EQ(plan_.node_ticks.at("lifted"), 200);
  EXPECT_TRUE(test::passesValidator(toTimedPath(plan_), data_));
}

TEST_F(ShortcutTest, ShortensAStaircaseAndKeepsItValid) {
  const Plan shortened = shortcutWithSeed(1);
  ASSERT_TRUE(shortened.solved());
  RecordProperty("ticks_before", static_cast<int>(plan_.configurations.size()) - 1);
  RecordProperty("ticks_after", static_cast<int>(shortened.configurations.size()) - 1);
  RecordProperty("length_before", std::to_string(jointLength(plan_.configurations)));
  RecordProperty("length_after", std::to_string(jointLength(shortened.configurations)));
  EXPECT_LT(shortened.configurations.size(), plan_.configurations.size() * 3 / 4);
  // Out to `lifted` and back along the diagonal instead of the staircase: near 2 x 0.5 sqrt(2)
  // rad, not 2.
  EXPECT_LT(jointLength(shortened.configurations), 0.75 * jointLength(plan_.configurations));
  EXPECT_EQ(shortened.configurations.front(), plan_.configurations.front());
  EXPECT_EQ(shortened.configurations.back(), plan_.configurations.back());
  EXPECT_GT(shortened.stats.goal_tests, 0U);
  const PathCheck check = checkPath(problem_, test::pathFlags(problem_, shortened.configurations));
  EXPECT_TRUE(check.consistent());
  EXPECT_TRUE(test::passesValidator(toTimedPath(shortened), data_));
}

TEST_F(ShortcutTest, KeepsTheDurationLowerBound) {
  // start -> lifted lasts at least 2 s = 200 ticks, lifted -> end at least 20: shortcuts that
  // would leave less are refused by the re-proof.
  const Plan shortened = shortcutWithSeed(1);
  EXPECT_GE(shortened.node_ticks.at("lifted") - shortened.node_ticks.at("start"), 200);
  EXPECT_GE(shortened.node_ticks.at("end") - shortened.node_ticks.at("lifted"), 20);
  EXPECT_EQ(shortened.node_ticks.at("end"), static_cast<Tick>(shortened.configurations.size()) - 1);
}

TEST_F(ShortcutTest, MovesOnlyTheJointsTheArcsMove) {
  const Plan shortened = shortcutWithSeed(2);
  const auto& h1 = *data_.robot.findGroup("H1");
  for (const Eigen::VectorXd& q : shortened.configurations) {
    for (Eigen::Index i = 0; i < q.size(); ++i) {
      if (std::find(h1.begin(), h1.end(), static_cast<int>(i)) == h1.end()) {
        ASSERT_EQ(q[i], data_.start[i]) << "index " << i;
      }
    }
  }
}

TEST_F(ShortcutTest, KeepsTheStepLimits) {
  const Plan shortened = shortcutWithSeed(3);
  for (std::size_t t = 1; t < shortened.configurations.size(); ++t) {
    const Eigen::VectorXd step = shortened.configurations[t] - shortened.configurations[t - 1];
    ASSERT_TRUE((step.array().abs() <= problem_.stepLimits().array()).all()) << "tick " << t;
  }
}

TEST_F(ShortcutTest, SameSeedSamePlan) {
  EXPECT_EQ(shortcutWithSeed(7).configurations, shortcutWithSeed(7).configurations);
}

TEST_F(ShortcutTest, StopsWhenTheTerminationSays) {
  Rng rng(1);
  const Plan same = shortcut(problem_, plan_, rng, {}, Termination::iterationCap(0));
  EXPECT_EQ(same.configurations, plan_.configurations);
  EXPECT_EQ(same.node_ticks, plan_.node_ticks);
}

TEST_F(ShortcutTest, RefusesBadInput) {
  Rng rng(1);
  EXPECT_THROW(shortcut(problem_, Plan{}, rng), UsageError);
  EXPECT_THROW(shortcut(problem_, plan_, rng, {.step_fraction = 0}), UsageError);
  EXPECT_THROW(shortcut(problem_, plan_, rng, {.midpoint_tolerance = -1}), UsageError);
}

}  // namespace
}  // namespace stratagem::planning
