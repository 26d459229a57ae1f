// Planning across grasps, releases and allowed contacts (strategy_planner.h), each plan re-checked
// by the independent validator, and the mutations of a valid plan that the validator must refuse.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "planning_support.h"
#include "stratagem/core/error.h"
#include "stratagem/core/rng.h"
#include "stratagem/planning/strategy_planner.h"
#include "stratagem/planning/time_parameterization.h"
#include "stratagem/validation/validator.h"

namespace stratagem::planning {
namespace {

using test::PlanningData;
using ::testing::HasSubstr;

/// A solved plan of `data` at `seed`, with the recorded object poses.
struct SolvedPlan {
  Plan plan;
  TimedPath path;
};

SolvedPlan solve(const PlanningData& data, std::uint64_t seed) {
  StrategyPlanOptions options;
  options.parameters.seed = seed;
  SolvedPlan solved{planStrategy(data.robot, data.scene, data.expanded, data.start, options,
                                 Termination::iterationCap(1'000'000)),
                    {}};
  if (solved.plan.solved()) {
    solved.path = toTimedPath(solved.plan);
    addObjectPoses(data.robot, solved.plan.worlds, solved.path);
  }
  return solved;
}

validation::ValidationReport check(const PlanningData& data, const strategy::StrategyGraph& graph,
                                   const validation::Trajectory& trajectory) {
  return validation::validate(graph, data.robot, data.scene, trajectory);
}

class ForceGraspTest : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    data_ = new PlanningData("data/strategies/force_grasp.yaml");
    solved_ = new SolvedPlan(solve(*data_, 1));
  }
  static void TearDownTestSuite() {
    delete solved_;
    delete data_;
  }
  static PlanningData* data_;
  static SolvedPlan* solved_;
};
PlanningData* ForceGraspTest::data_ = nullptr;
SolvedPlan* ForceGraspTest::solved_ = nullptr;

TEST_F(ForceGraspTest, GraspsTheBlockAndLiftsItWithTheHand) {
  const Plan& plan = solved_->plan;
  ASSERT_TRUE(plan.solved()) << plan.message;
  ASSERT_EQ(plan.worlds.size(), 5u);
  EXPECT_FALSE(plan.worlds[3].scene.findObject("Block")->held_by);
  EXPECT_EQ(plan.worlds[4].scene.findObject("Block")->held_by, "H1");
  EXPECT_EQ(plan.worlds[1].contacts.size(), 1u);  // the descent lets the hand press on the block
  EXPECT_TRUE(plan.worlds[4].segment.start().id == "grasped");
  const auto& first = solved_->path.objects.front().at("Block");
  const auto& last = solved_->path.objects.back().at("Block");
  EXPECT_GE(last.translation().z() - first.translation().z(), 0.10);
  EXPECT_TRUE(test::passesValidator(solved_->path, *data_));
}

TEST_F(ForceGraspTest, EverySeedGivesAValidPlanAndTheSameSeedTheSamePlan) {
  for (std::uint64_t seed = 2; seed <= 4; ++seed) {
    const SolvedPlan solved = solve(*data_, seed);
    ASSERT_TRUE(solved.plan.solved()) << "seed " << seed << ": " << solved.plan.message;
    EXPECT_TRUE(test::passesValidator(solved.path, *data_)) << "seed " << seed;
    EXPECT_EQ(solve(*data_, seed).plan.configurations, solved.plan.configurations);
  }
}

TEST_F(ForceGraspTest, ShortcutAndTimingKeepThePlanValid) {
  Rng rng(1);
  const Plan shorter =
      shortcutInWorlds(data_->robot, solved_->plan, PlannerParameters{}, rng, {}, {});
  ASSERT_TRUE(shorter.solved());
  EXPECT_LE(shorter.configurations.size(), solved_->plan.configurations.size());
  TimedPath path = toTimedPath(shorter);
  addObjectPoses(data_->robot, shorter.worlds, path);
  EXPECT_TRUE(test::passesValidator(path, *data_));
  const PlanningProblem whole(data_->robot, data_->scene, data_->expanded, data_->start, {});
  TimedPath timed = parameterizeTime(whole, shorter, {}).path;
  addObjectPoses(data_->robot, shorter.worlds, timed);
  EXPECT_TRUE(test::passesValidator(timed, *data_));
}

TEST_F(ForceGraspTest, ABlockMovedInTheHandAfterTheGraspIsRefused) {
  validation::Trajectory trajectory = test::toTrajectory(solved_->path, *data_);
  const double grasped = trajectory.node_times.at("grasped");
  auto point = std::find_if(trajectory.points.begin(), trajectory.points.end(),
                            [&](const auto& p) { return p.t > grasped + 0.1; });
  ASSERT_NE(point, trajectory.points.end());
  point->objects.at("Block").translation().x() += 0.01;
  const auto report = check(*data_, data_->expanded, trajectory);
  ASSERT_FALSE(report.valid());
  EXPECT_EQ(report.violation->kind, validation::ViolationKind::kObjectPose);
  EXPECT_THAT(report.violation->what,
              HasSubstr("Block moved in the grasp of H1 since node grasped"));
  EXPECT_NEAR(report.violation->amount, 0.01, 1e-6);
}

TEST_F(ForceGraspTest, ABlockThatMovesBeforeItIsGraspedIsRefused) {
  validation::Trajectory trajectory = test::toTrajectory(solved_->path, *data_);
  trajectory.points[3].objects.at("Block").translation().z() += 0.002;
  const auto report = check(*data_, data_->expanded, trajectory);
  ASSERT_FALSE(report.valid());
  EXPECT_EQ(report.violation->kind, validation::ViolationKind::kObjectPose);
  EXPECT_THAT(report.violation->what, HasSubstr("Block moved while standing"));
}

TEST_F(ForceGraspTest, AContactOutsideTheArcsThatAllowItIsACollision) {
  // The knuckles keep pressing on the block while the fingers close: allowed on the descent
  // and the settle only, that touch collides.
  strategy::StrategyGraph graph = data_->expanded;
  ASSERT_EQ(graph.arcs[3].from, "grasp");
  graph.arcs[3].allowed_contacts.clear();
  const auto report = check(*data_, graph, test::toTrajectory(solved_->path, *data_));
  ASSERT_FALSE(report.valid());
  EXPECT_EQ(report.violation->kind, validation::ViolationKind::kCollision);
  EXPECT_THAT(report.violation->what, HasSubstr("Block"));
  EXPECT_GT(report.violation->time, solved_->path.node_times.at("grasp"));
  EXPECT_GT(report.violation->amount, 0);      // how deep, in metres
  EXPECT_LE(report.violation->amount, 0.006);  // within what the descent allows
}

TEST_F(ForceGraspTest, AGraspThatIsNeverMadeLeavesTheBlockBehind) {
  // Without the attach the block stays on the table, and the fingers pressing into its faces
  // collide with it as the hand lifts.
  strategy::StrategyGraph graph = data_->expanded;
  graph.nodes[4].attach.clear();
  validation::Trajectory trajectory = test::toTrajectory(solved_->path, *data_);
  for (auto& point : trajectory.points) point.objects.clear();
  const auto report = check(*data_, graph, trajectory);
  ASSERT_FALSE(report.valid());
  EXPECT_EQ(report.violation->kind, validation::ViolationKind::kCollision);
  EXPECT_THAT(report.violation->what, HasSubstr("Block"));
  EXPECT_GT(report.violation->time, solved_->path.node_times.at("grasped"));
}

TEST(PickPlaceTest, PutsTheCupDownWhereTheTargetIsAndTheValidatorAgrees) {
  const PlanningData data("data/strategies/pick_place.yaml");
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    const SolvedPlan solved = solve(data, seed);
    ASSERT_TRUE(solved.plan.solved()) << "seed " << seed << ": " << solved.plan.message;
    EXPECT_TRUE(test::passesValidator(solved.path, data)) << "seed " << seed;
    const robot::SceneObject& cup = *solved.plan.worlds.back().scene.findObject("Cup");
    EXPECT_FALSE(cup.held_by) << "released at the end";
    const Eigen::Vector3d start = data.scene.findObject("Cup")->pose.translation();
    EXPECT_GT((cup.pose.translation() - start).head<2>().norm(), 0.2);  // carried elsewhere
    // the left arm and hand never move
    for (const int i : *data.robot.findGroup("H1")) {
      EXPECT_EQ(solved.plan.configurations.back()[i], data.start[i]);
    }
  }
}

TEST(PickPlaceTest, ACupThatMovesAfterItsReleaseIsRefused) {
  const PlanningData data("data/strategies/pick_place.yaml");
  const SolvedPlan solved = solve(data, 1);
  ASSERT_TRUE(solved.plan.solved()) << solved.plan.message;
  validation::Trajectory trajectory = test::toTrajectory(solved.path, data);
  trajectory.points.back().objects.at("Cup").translation().y() += 0.005;
  const auto report = check(data, data.expanded, trajectory);
  ASSERT_FALSE(report.valid());
  EXPECT_EQ(report.violation->kind, validation::ViolationKind::kObjectPose);
  EXPECT_THAT(report.violation->what, HasSubstr("Cup moved while standing since node placed"));
  // and one never let go: it rises with the hand, and the end's "hand above the cup" fails
  strategy::StrategyGraph kept = data.expanded;
  const auto placed = kept.nodeIndex("placed");
  ASSERT_TRUE(placed);
  kept.nodes[*placed].detach.clear();
  validation::Trajectory bare = test::toTrajectory(solved.path, data);
  for (auto& point : bare.points) point.objects.clear();
  const auto kept_report = check(data, kept, bare);
  ASSERT_FALSE(kept_report.valid());
  EXPECT_EQ(kept_report.violation->kind, validation::ViolationKind::kConstraint);
  EXPECT_EQ(kept_report.violation->where, "node end");
}

TEST(PickAndPlaceInputTest, RefusesGraspsTheSegmentsCannotPlan) {
  PlanningData data("data/strategies/force_grasp.yaml");
  strategy::StrategyGraph graph = data.expanded;
  // a second path around the grasp node: the planner cannot tell when the block is held
  strategy::Arc bypass;
  bypass.from = "grasp";
  bypass.to = "end";
  bypass.moving = std::vector<std::string>{"H1"};  // not a duration the rest implies
  graph.arcs.push_back(bypass);
  try {
    planStrategy(data.robot, data.scene, graph, data.start, {}, Termination::timeBudget(1));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.problem(), HasSubstr("every path from start to target"));
    EXPECT_EQ(e.key(), "attach");
    EXPECT_EQ(e.value(), "grasped");
  }
  graph = data.expanded;
  graph.nodes[4].attach[0].to = "H9";
  EXPECT_THROW(planStrategy(data.robot, data.scene, graph, data.start, {}, {}), InputError);
  graph = data.expanded;
  graph.arcs[1].allowed_contacts[0].second = "Nothing";
  try {
    planStrategy(data.robot, data.scene, graph, data.start, {}, {});
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "allowed_contacts");
    EXPECT_EQ(e.value(), "Nothing");
    EXPECT_GT(e.where().line, 0);
  }
}

}  // namespace
}  // namespace stratagem::planning
