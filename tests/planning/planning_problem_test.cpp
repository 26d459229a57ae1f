#include "stratagem/planning/planning_problem.h"

#include <gtest/gtest.h>

#include "planning_support.h"
#include "stratagem/core/error.h"
#include "stratagem/robot/kinematics.h"

namespace stratagem::planning {
namespace {

using test::PlanningData;

TEST(PlanningProblemTest, SplitsNodeConstraintsOntoZeroArcs) {
  const PlanningData data("data/strategies/pour_in.yaml");
  const PlanningProblem problem(data.robot, data.scene, data.expanded, data.start, {});
  // 5 arcs + 4 split nodes with constraints.
  EXPECT_EQ(problem.arcCount(), 9U);
  EXPECT_EQ(problem.graph().nodes.back().id, "end");
  EXPECT_EQ(problem.targetVariable(), problem.graph().nodes.size() - 1);
  EXPECT_FALSE(problem.goalSet().empty() && problem.arc(problem.arcCount() - 1).set.empty());
  for (std::size_t k = 0; k < problem.arcCount(); ++k) {
    EXPECT_FALSE(problem.ordered(k, k) && problem.arc(k).from == problem.arc(k).to);
  }
}

TEST(PlanningProblemTest, OrdersSequentialArcs) {
  const PlanningData data("data/strategies/pour_in.yaml");
  const PlanningProblem problem(data.robot, data.scene, data.expanded, data.start, {});
  // In a chain every two arcs are ordered.
  for (std::size_t a = 0; a < problem.arcCount(); ++a) {
    for (std::size_t b = 0; b < problem.arcCount(); ++b) {
      if (a != b) {
        EXPECT_TRUE(problem.ordered(a, b)) << a << " " << b;
      }
    }
  }
}

TEST(PlanningProblemTest, MovingGroupsBecomeMasks) {
  const PlanningData data("data/strategies/pour_in.yaml");
  const PlanningProblem problem(data.robot, data.scene, data.expanded, data.start, {});
  const ArcModel& place_cup = problem.arc(0);
  ASSERT_TRUE(place_cup.restricts_motion);
  const auto* h2 = data.robot.findGroup("H2");
  const auto* h1 = data.robot.findGroup("H1");
  ASSERT_NE(h2, nullptr);
  ASSERT_NE(h1, nullptr);
  for (int i : *h2) EXPECT_TRUE(place_cup.movable[static_cast<std::size_t>(i)]);
  for (int i : *h1) EXPECT_FALSE(place_cup.movable[static_cast<std::size_t>(i)]);
}

TEST(PlanningProblemTest, StepLimitsFollowVelocityLimits) {
  const PlanningData data("data/strategies/pour_in.yaml");
  PlannerParameters parameters;
  parameters.tick_seconds = 0.01;
  parameters.velocity_scale = 0.5;
  const PlanningProblem problem(data.robot, data.scene, data.expanded, data.start, parameters);
  const Eigen::VectorXd& v = data.robot.velocityLimits();
  for (Eigen::Index i = 0; i < v.size(); ++i) {
    EXPECT_LE(problem.stepLimits()[i], 0.5 * v[i] * 0.01 + 1e-15);
    EXPECT_GT(problem.stepLimits()[i], 0);
  }
}

TEST(PlanningProblemTest, FlagsMarkViolatedStatesAndHeldStillSteps) {
  const PlanningData data("data/strategies/pour_in.yaml");
  const PlanningProblem problem(data.robot, data.scene, data.expanded, data.start, {});
  FlagWorkspace workspace(problem);
  std::vector<std::uint8_t> flags(problem.arcCount());
  evaluateArcFlags(problem, data.start, nullptr, flags, workspace);
  // At the start the cup and bottle are upright: arc 0 (cup upright) holds.
  EXPECT_EQ(flags[0], 0);
  // Moving an H1 joint violates the held-still rule of arc 0 (only H2 moves there).
  Eigen::VectorXd moved = data.start;
  moved[(*data.robot.findGroup("H1"))[0]] += 0.01;
  evaluateArcFlags(problem, moved, &data.start, flags, workspace);
  EXPECT_TRUE(flags[0] & kArcStepViolated);
  EXPECT_FALSE(flags[0] & kArcStateViolated);
}

TEST(PlanningProblemTest, AVelocityBoundMustHoldAlongTheWholeStep) {
  const PlanningData data("tests/data/planning/post_velocity.yaml");
  // One joint turns: the Bottle moves on a circle, faster along it than the chord says.
  Eigen::VectorXd turned = data.start;
  turned[(*data.robot.findGroup("H1"))[0]] += 0.2;
  const double tick = PlannerParameters{}.tick_seconds;
  const auto speed = [&](const Eigen::VectorXd& from, const Eigen::VectorXd& to, double dt) {
    const PlanningProblem problem(data.robot, data.scene, data.expanded, data.start, {});
    const auto& velocity = problem.arc(0).constraints.front();
    robot::RobotData kinematics(data.robot);
    robot::forwardKinematics(data.robot, kinematics, to);
    constraints::ConstraintWorkspace workspace(data.robot);
    Eigen::VectorXd value(velocity.dimension());
    Eigen::VectorXd error(velocity.errorDimension());
    velocity.evaluate(data.robot, kinematics, {&from, dt, {}}, workspace, value, error);
    return value.norm();
  };
  const double chord = speed(data.start, turned, tick);
  const double along = speed(turned - 1e-5 * (turned - data.start), turned, 1e-5 * tick);
  ASSERT_GT(along, 1.001 * chord);
  const auto flagsWithBound = [&](double bound, StepTime time) {
    strategy::StrategyGraph bounded = data.expanded;
    bounded.arcs[0].constraints.at(0).region.radius = {0, bound};
    const PlanningProblem problem(data.robot, data.scene, bounded, data.start, {});
    FlagWorkspace workspace(problem);
    std::vector<std::uint8_t> flags(problem.arcCount());
    if (time == StepTime::kIntoQ) {
      evaluateArcFlags(problem, turned, &data.start, flags, workspace, time);
    } else {
      evaluateArcFlags(problem, data.start, &turned, flags, workspace, time);
    }
    return flags[0];
  };
  // A bound the chord keeps but the motion along the step exceeds is violated, whichever end
  // of the step the flags are for; a bound above the speed along the step holds.
  for (const StepTime time : {StepTime::kIntoQ, StepTime::kFromQ}) {
    EXPECT_TRUE(flagsWithBound(0.5 * (chord + along), time) & kArcStateViolated);
    EXPECT_FALSE(flagsWithBound(1.001 * along, time) & kArcStateViolated);
  }
}

TEST(PlanningProblemTest, RejectsBadParameters) {
  const PlanningData data("data/strategies/pour_in.yaml");
  PlannerParameters parameters;
  parameters.projector = "simplex";
  EXPECT_THROW(PlanningProblem(data.robot, data.scene, data.expanded, data.start, parameters),
               UsageError);
  parameters = {};
  parameters.velocity_scale = 0;
  EXPECT_THROW(PlanningProblem(data.robot, data.scene, data.expanded, data.start, parameters),
               UsageError);
  parameters = {};
  parameters.tick_seconds = -1;
  EXPECT_THROW(checkParameters(parameters), UsageError);
}

}  // namespace
}  // namespace stratagem::planning
