// Short executions in MuJoCo, one per kind of event, each asserting on the executed state:
// the force-grasp's conditional arc taken on sensed force (the guarded descent ending early on
// a block higher than planned), the replanning after it, the attach's weld, a jump back when
// no force comes; with the fingers grip the fingers alone lift the block, no weld on; bad input
// exits as InputError.
#include "stratagem/execution/executor.h"

#include <gtest/gtest.h>

#include <algorithm>

#include "stratagem/api/execute.h"
#include "stratagem/api/pipelines.h"
#include "stratagem/api/problem.h"
#include "stratagem/core/error.h"
#include "stratagem/robot/kinematics.h"

namespace stratagem::execution {
namespace {

const std::string kData = std::string(STRATAGEM_SOURCE_DIR) + "/data/";

/// The force grasp, planned once for all tests of this file.
class ForceGraspExecution : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    problem_ =
        new api::Problem(api::loadProblem(kData + "strategies/force_grasp.yaml", {}, {}, {}));
    api::PlanRequest request;
    request.parameters.seed = 1;
    planned_ = new api::PlannedStrategy(api::planStrategy(*problem_, request));
    ASSERT_TRUE(planned_->solved()) << planned_->plan.message;
  }
  static void TearDownTestSuite() {
    delete planned_;
    delete problem_;
  }

  /// The plan scene with the block `dz` taller (its bottom on the table).
  static robot::Scene blockTaller(double dz) {
    robot::Scene world = problem_->scene;
    for (auto& o : world.objects)
      if (o.name == "Block") robot::changeHeight(o, dz);
    return world;
  }

  static Execution run(const robot::Scene& world, ExecutionOptions options = {}) {
    return execute(problem_->robot, problem_->scene, world, problem_->expanded, planned_->path,
                   options);
  }

  /// The events of a kind.
  static std::vector<ExecutionEvent> eventsOf(const Execution& e, const std::string& kind) {
    std::vector<ExecutionEvent> found;
    std::copy_if(e.events.begin(), e.events.end(), std::back_inserter(found),
                 [&](const ExecutionEvent& x) { return x.kind == kind; });
    return found;
  }

  /// How high the block ends above where it started, metres.
  static double lift(const Execution& e) {
    return e.samples.back().objects.at("Block").translation().z() -
           e.samples.front().objects.at("Block").translation().z();
  }

  static api::Problem* problem_;
  static api::PlannedStrategy* planned_;
};

/// The planned configuration at time t (linear between the plan's points).
Eigen::VectorXd plannedAt(const planning::TimedPath& path, double t) {
  const auto after = std::upper_bound(path.times.begin(), path.times.end(), t);
  if (after == path.times.begin()) return path.configurations.front();
  if (after == path.times.end()) return path.configurations.back();
  const auto k = static_cast<std::size_t>(after - path.times.begin());
  const double s = (t - path.times[k - 1]) / (path.times[k] - path.times[k - 1]);
  return (1 - s) * path.configurations[k - 1] + s * path.configurations[k];
}

/// The block's pose in H1's TCP frame now.
Eigen::Isometry3d blockInHand(const robot::RobotModel& robot, const SimulatedWorld& sim) {
  robot::RobotData data(robot);
  robot::forwardKinematics(robot, data, sim.configuration());
  return robot::tcpPose(robot, data, *robot.findManipulator("H1")).inverse() *
         sim.objectPose("Block");
}

api::Problem* ForceGraspExecution::problem_ = nullptr;
api::PlannedStrategy* ForceGraspExecution::planned_ = nullptr;

TEST_F(ForceGraspExecution, TheForceTakesTheGraspArcAndTheBlockIsLifted) {
  const Execution e = run(blockTaller(0.008));  // its top 8 mm higher than planned
  EXPECT_TRUE(e.outcome.success) << e.outcome.message;
  const auto guards = eventsOf(e, "guard");
  ASSERT_FALSE(guards.empty());
  EXPECT_EQ(guards.front().node, "descend_done");
  // the descent ended before its planned time: the hand met the higher block early
  EXPECT_LT(guards.front().t, planned_->path.node_times.at("descend_done"));
  const auto taken = eventsOf(e, "conditional_arc");
  ASSERT_FALSE(taken.empty());
  EXPECT_EQ(taken.front().to, "grasp");
  EXPECT_EQ(taken.front().priority, 1);
  EXPECT_FALSE(eventsOf(e, "replan").empty());
  const auto attach = eventsOf(e, "attach");
  ASSERT_EQ(attach.size(), 1u);
  EXPECT_EQ(attach.front().object, "Block");
  EXPECT_GT(lift(e), 0.05);  // lifted, and still held after the settling second
}

TEST_F(ForceGraspExecution, WithTheFingersGripTheFingersAloneLiftTheBlock) {
  // the plan tracked up to `grasped` in a world whose block is 4 mm off across its width (one
  // side's fingers stop short of it), the block attached there with the inner finger joints'
  // closing, then the lift and a second at its end
  const robot::RobotModel& robot = problem_->robot;
  const planning::TimedPath& path = planned_->path;
  robot::Scene world = problem_->scene;
  for (auto& o : world.objects)
    if (o.name == "Block")
      o.pose.translation() += o.pose.rotation() * Eigen::Vector3d(0, -0.004, 0);
  SimOptions options;
  options.grip = Grip::kFingers;
  SimulatedWorld sim(robot, world, {"Block"}, path.configurations.front(), options);
  const double grasped = path.node_times.at("grasped"), period = 1 / options.control_rate_hz;
  while (sim.time() < grasped) sim.track(plannedAt(path, sim.time() + period));
  const Eigen::Vector3d before = sim.objectPose("Block").translation();
  Eigen::VectorXd closing = Eigen::VectorXd::Zero(robot.dof());
  const Eigen::VectorXd moved =
      plannedAt(path, grasped) - plannedAt(path, path.node_times.at("grasp"));
  for (const int i : robot.hands().front().q_indices)
    if (std::abs(moved[i]) > 1e-3) closing[i] = moved[i] > 0 ? 1 : -1;
  EXPECT_EQ(closing.cwiseAbs().sum(), 3) << "the three inner finger joints closed";
  sim.attach("Block", "H1", closing);
  EXPECT_FALSE(sim.welded("Block"));
  for (int k = 0; k < 100; ++k) sim.track(plannedAt(path, grasped));  // the squeeze settles
  EXPECT_TRUE(sim.gripped("Block"));
  const Eigen::Isometry3d grasp = blockInHand(robot, sim);
  const double end = path.times.back() + 1;
  while (sim.time() < end) sim.track(plannedAt(path, sim.time() + period));
  EXPECT_FALSE(sim.welded("Block"));
  EXPECT_TRUE(sim.held("Block"));
  EXPECT_GT(sim.objectPose("Block").translation().z() - before.z(), 0.05);
  EXPECT_LT((blockInHand(robot, sim).translation() - grasp.translation()).norm(), 5e-3);
}

TEST_F(ForceGraspExecution, WithTheFingersGripTheExecutionLiftsTheBlock) {
  ExecutionOptions options;
  options.sim.grip = Grip::kFingers;
  const Execution e = run(problem_->scene, options);
  EXPECT_TRUE(e.outcome.success) << e.outcome.message;
  ASSERT_EQ(eventsOf(e, "attach").size(), 1u);
  EXPECT_TRUE(eventsOf(e, "attach").front().message.empty());
  EXPECT_GT(lift(e), 0.05);
}

TEST_F(ForceGraspExecution, ABlockLowerThanPlannedIsFoundByMovingOnDown) {
  const Execution e = run(blockTaller(-0.008));  // 8 mm lower: the plan ends above it
  EXPECT_TRUE(e.outcome.success) << e.outcome.message;
  const auto guards = eventsOf(e, "guard");
  ASSERT_FALSE(guards.empty());
  EXPECT_GT(guards.front().t, planned_->path.node_times.at("descend_done"));  // after its end
  EXPECT_GT(lift(e), 0.05);
}

TEST_F(ForceGraspExecution, ABlockFarLowerThanPlannedIsNotGrasped) {
  // 4 cm lower: beyond the guarded move's reach (2.5 cm) the hand meets the block only with
  // its fingertips, or the table; the execution fails and the block stays on the table
  const Execution e = run(blockTaller(-0.04));
  EXPECT_FALSE(e.outcome.success);
  ASSERT_FALSE(eventsOf(e, "failure").empty());
  EXPECT_TRUE(eventsOf(e, "attach").empty() ||
              !eventsOf(e, "attach").front().message.empty());  // not held
  EXPECT_LT(lift(e), 0.01);
}

TEST_F(ForceGraspExecution, MonitorsEveryArcConstraintWithItsMargin) {
  const Execution e = run(problem_->scene);
  ASSERT_FALSE(e.monitor.empty());
  const auto descent = std::find_if(e.monitor.begin(), e.monitor.end(), [](const auto& m) {
    return m.where == "arc above_object -> descend_done";
  });
  ASSERT_NE(descent, e.monitor.end());
  EXPECT_GT(descent->samples, 5);
  EXPECT_LT(descent->min_margin, 0.01);
  EXPECT_EQ(e.samples.front().t, 0.0);
  EXPECT_EQ(e.samples.front().q.size(), problem_->robot.dof());
}

TEST_F(ForceGraspExecution, APreplannedContinuationIsUsedNearTheNominalStateOnly) {
  ExecutionOptions options;
  options.preplan = true;
  const auto preplannedUse = [](const Execution& e) {
    std::vector<ExecutionEvent> used;
    for (const ExecutionEvent& x : eventsOf(e, "replan"))
      if (x.message.rfind("preplanned continuation", 0) == 0) used.push_back(x);
    return used;
  };
  // the world as planned: the guard ends the descent next to the nominal state
  const Execution nominal = run(problem_->scene, options);
  EXPECT_TRUE(nominal.outcome.success) << nominal.outcome.message;
  const auto planned_ahead = eventsOf(nominal, "replan");
  ASSERT_FALSE(planned_ahead.empty());
  EXPECT_EQ(planned_ahead.front().t, 0.0);
  const auto used = preplannedUse(nominal);
  ASSERT_EQ(used.size(), 1u);
  EXPECT_EQ(used.front().node, "grasp");
  EXPECT_EQ(used.front().planning_s, 0.0);
  EXPECT_GT(lift(nominal), 0.05);
  // 8 mm taller: the guard stops the hand far from the nominal state; planned again
  const Execution taller = run(blockTaller(0.008), options);
  EXPECT_TRUE(taller.outcome.success) << taller.outcome.message;
  EXPECT_TRUE(preplannedUse(taller).empty());
  const auto replanned = eventsOf(taller, "replan");
  EXPECT_TRUE(std::any_of(replanned.begin(), replanned.end(), [](const ExecutionEvent& x) {
    return x.message == "off the plan after the guarded arc";
  }));
}

/// The largest |q - q_ref| of an execution's samples before `until` (seconds).
double trackingError(const Execution& e, double until) {
  double worst = 0;
  for (const ExecutedSample& s : e.samples)
    if (s.t < until) worst = std::max(worst, (s.q - s.q_ref).cwiseAbs().maxCoeff());
  return worst;
}

TEST_F(ForceGraspExecution, FeedForwardTracksTheFreeMotionClosely) {
  // before the descent meets the block: free motion, where the servo alone lags by 2 v / omega
  const double until = planned_->path.node_times.at("above_object") + 0.5;
  ExecutionOptions servo_only;
  servo_only.feed_forward = false;
  const double with = trackingError(run(problem_->scene), until);
  const double without = trackingError(run(problem_->scene, servo_only), until);
  EXPECT_LT(with, 0.005) << "with feed-forward";
  EXPECT_LT(with, without / 4) << "feed-forward " << with << ", servo alone " << without;
}

TEST_F(ForceGraspExecution, TheLiftedBlockStaysInItsWeld) {
  // the block's recorded pose is that of the configuration recorded with it: it moves with
  // the hand as welded, not one step behind
  const Execution e = run(problem_->scene);
  ASSERT_TRUE(e.outcome.success) << e.outcome.message;
  const robot::RobotModel& robot = problem_->robot;
  robot::RobotData data(robot);
  const robot::Manipulator& hand = *robot.findManipulator("H1");
  const double grasped = e.node_times.at("grasped");
  std::optional<Eigen::Isometry3d> grasp;
  double worst = 0;
  for (const ExecutedSample& s : e.samples) {
    if (s.t <= grasped + 0.02) continue;
    robot::forwardKinematics(robot, data, s.q);
    const Eigen::Isometry3d relative =
        robot::tcpPose(robot, data, hand).inverse() * s.objects.at("Block");
    if (!grasp) grasp = relative;
    worst = std::max(worst, (relative.translation() - grasp->translation()).norm());
  }
  EXPECT_LT(worst, 1e-3) << "the block shifted in the hand by " << worst << " m";
}

TEST_F(ForceGraspExecution, BadInputIsAnInputError) {
  robot::Scene extra = problem_->scene;
  robot::SceneObject ghost = extra.objects.back();
  ghost.name = "Ghost";
  extra.objects.push_back(ghost);
  EXPECT_THROW(run(extra), InputError);
  strategy::StrategyGraph graph = problem_->expanded;
  graph.conditional_arcs.front().condition.front().object = "F9";
  EXPECT_THROW(
      execute(problem_->robot, problem_->scene, problem_->scene, graph, planned_->path, {}),
      InputError);
}

}  // namespace
}  // namespace stratagem::execution
