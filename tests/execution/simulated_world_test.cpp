// The MuJoCo world written from our models: it loads, holds still under gravity, senses
// contact with the documented sign, and welds a grasped object to the hand; with the fingers
// grip an attach welds nothing (executor_test lifts the block with the fingers).
#include "stratagem/execution/simulated_world.h"

#include <gtest/gtest.h>

#include "stratagem/core/error.h"
#include "stratagem/robot/kinematics.h"

namespace stratagem::execution {
namespace {

const std::string kData = std::string(STRATAGEM_SOURCE_DIR) + "/data/";

/// The arm with the F/T sensor above the block of table_grasp, noise off.
struct GraspWorld {
  robot::RobotModel robot = robot::RobotModel::load(kData + "robots/arm6_ft_hand.yaml");
  robot::Scene scene = robot::loadScene(kData + "scenes/table_grasp.yaml");
  Eigen::VectorXd start = robot::startConfiguration(robot, scene);
  SimOptions options = [] {
    SimOptions o;
    o.force_noise.setZero();
    o.torque_noise.setZero();
    return o;
  }();
};

TEST(SimulatedWorldTest, WritesEveryLinkJointMimicServoAndSensor) {
  const GraspWorld w;
  const std::string xml = worldXml(w.robot, w.scene, {"Block"}, w.options);
  EXPECT_NE(xml.find(R"(name="link:bh_f1_distal")"), std::string::npos);
  EXPECT_NE(xml.find(R"(joint1="joint:bh_f1_dist")"), std::string::npos);  // a mimic joint
  EXPECT_NE(xml.find(R"(<position name="joint:bh_spread")"), std::string::npos);
  EXPECT_NE(xml.find(R"(<force site="sensor:F1"/>)"), std::string::npos);
  EXPECT_NE(xml.find(R"(<body name="object:Block")"), std::string::npos);  // free
  EXPECT_EQ(xml.find(R"(<body name="object:Table")"), std::string::npos);  // static
  const SimulatedWorld sim(w.robot, w.scene, {"Block"}, w.start, w.options);
  EXPECT_TRUE(sim.configuration().isApprox(w.start, 1e-12));
}

TEST(SimulatedWorldTest, HoldsTheStartUnderGravityAndReadsNoForceThere) {
  GraspWorld w;
  SimulatedWorld sim(w.robot, w.scene, {"Block"}, w.start, w.options);
  for (int k = 0; k < 500; ++k) sim.track(w.start);  // one second
  EXPECT_NEAR(sim.time(), 1.0, 1e-9);
  EXPECT_LT((sim.configuration() - w.start).cwiseAbs().maxCoeff(), 2e-3);
  const Wrench reading = sim.sensor("F1");
  EXPECT_LT(reading.force.norm(), 0.5) << reading.force.transpose();  // its own weight compensated
  // the block stands where the scene has it
  const Eigen::Vector3d block = w.scene.findObject("Block")->pose.translation();
  EXPECT_LT((sim.objectPose("Block").translation() - block).norm(), 2e-3);
}

/// The arm's configuration with the TCP moved by `down` metres straight down (IK-free: the
/// joint-space direction from a finite difference of the TCP's height).
Eigen::VectorXd lowered(const robot::RobotModel& robot, const Eigen::VectorXd& q, double down) {
  const robot::Manipulator& arm = *robot.findManipulator("H1");
  robot::RobotData data(robot);
  Eigen::VectorXd step = Eigen::VectorXd::Zero(q.size());
  Eigen::MatrixXd jacobian(3, arm.q_indices.size());
  robot::forwardKinematics(robot, data, q);
  const Eigen::Vector3d at = robot::tcpPose(robot, data, arm).translation();
  for (std::size_t k = 0; k < arm.q_indices.size(); ++k) {
    Eigen::VectorXd moved = q;
    moved[arm.q_indices[k]] += 1e-6;
    robot::forwardKinematics(robot, data, moved);
    jacobian.col(static_cast<Eigen::Index>(k)) =
        (robot::tcpPose(robot, data, arm).translation() - at) / 1e-6;
  }
  const Eigen::VectorXd dq =
      jacobian.completeOrthogonalDecomposition().solve(Eigen::Vector3d(0, 0, -down));
  Eigen::VectorXd out = q;
  for (std::size_t k = 0; k < arm.q_indices.size(); ++k)
    out[arm.q_indices[k]] += dq[static_cast<Eigen::Index>(k)];
  return out;
}

TEST(SimulatedWorldTest, PressingOnTheBlockReadsItsReactionUpwards) {
  GraspWorld w;
  SimulatedWorld sim(w.robot, w.scene, {"Block"}, w.start, w.options);
  // the start is 0.25 m above the top; the knuckles are about 4 cm below the TCP
  const Eigen::VectorXd target = lowered(w.robot, w.start, 0.25 - 0.04 + 0.01);
  double most = 0;
  for (int k = 0; k < 1500; ++k) {
    const double s = std::min(1.0, k / 1000.0);
    sim.track((1 - s) * w.start + s * target);
    robot::RobotData data(w.robot);
    robot::forwardKinematics(w.robot, data, sim.configuration());
    const Eigen::Matrix3d R = data.link_poses[w.robot.findSensor("F1")->link].rotation();
    most = std::max(most, (R * sim.sensor("F1").force).z());  // in the world frame
  }
  EXPECT_GT(most, 5.0);
}

TEST(SimulatedWorldTest, AnAttachedObjectRisesWithTheHandAndFallsWhenReleased) {
  GraspWorld w;
  SimulatedWorld sim(w.robot, w.scene, {"Block"}, w.start, w.options);
  const Eigen::Vector3d before = sim.objectPose("Block").translation();
  sim.attach("Block", "H1");
  EXPECT_TRUE(sim.held("Block"));
  const Eigen::VectorXd up = lowered(w.robot, w.start, -0.1);
  for (int k = 0; k < 750; ++k) sim.track(up);
  EXPECT_GT(sim.objectPose("Block").translation().z() - before.z(), 0.08);
  sim.detach("Block");
  EXPECT_FALSE(sim.held("Block"));
  for (int k = 0; k < 500; ++k) sim.track(up);
  EXPECT_LT(sim.objectPose("Block").translation().z() - before.z(), 0.01);  // back on the table
}

/// +1 on the inner finger joints of G1 (they close with rising angle), 0 elsewhere.
Eigen::VectorXd closingFingers(const robot::RobotModel& robot) {
  Eigen::VectorXd closing = Eigen::VectorXd::Zero(robot.dof());
  const std::vector<int>& hand = robot.hands().front().q_indices;  // spread, F1, F2, F3
  for (std::size_t k = 1; k < hand.size(); ++k) closing[hand[k]] = 1;
  return closing;
}

/// Tracks from `from` to `to` in `periods` control periods, then holds `to` as long.
void moveAndHold(SimulatedWorld& sim, const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                 int periods) {
  for (int k = 0; k < 2 * periods; ++k) {
    const double s = std::min(1.0, static_cast<double>(k) / periods);
    sim.track((1 - s) * from + s * to);
  }
}

TEST(SimulatedWorldTest, WithTheFingersGripAnAttachFarFromTheBlockHoldsNothing) {
  GraspWorld w;
  w.options.grip = Grip::kFingers;
  SimulatedWorld sim(w.robot, w.scene, {"Block"}, w.start, w.options);
  const Eigen::Vector3d before = sim.objectPose("Block").translation();
  sim.attach("Block", "H1", closingFingers(w.robot));  // the hand 25 cm above it: no weld
  EXPECT_FALSE(sim.held("Block"));
  moveAndHold(sim, w.start, lowered(w.robot, w.start, -0.1), 375);
  EXPECT_FALSE(sim.welded("Block"));
  EXPECT_LT((sim.objectPose("Block").translation() - before).norm(), 2e-3);  // still standing
}

TEST(SimulatedWorldTest, HeldObjectsStartWeldedAtTheirGrasp) {
  const robot::RobotModel robot = robot::RobotModel::load(kData + "robots/bimanual_lwr.yaml");
  const robot::Scene scene = robot::loadScene(kData + "scenes/kitchen.yaml");
  const Eigen::VectorXd start = robot::startConfiguration(robot, scene);
  SimulatedWorld sim(robot, scene, {}, start, SimOptions{});
  EXPECT_TRUE(sim.held("Cup") && sim.held("Bottle"));
  robot::RobotData data(robot);
  robot::forwardKinematics(robot, data, start);
  const auto& cup = *scene.findObject("Cup");
  const Eigen::Isometry3d expected =
      robot::tcpPose(robot, data, *robot.findManipulator(*cup.held_by)) * cup.grasp;
  for (int k = 0; k < 250; ++k) sim.track(start);
  EXPECT_LT((sim.objectPose("Cup").translation() - expected.translation()).norm(), 5e-3);
}

TEST(SimulatedWorldTest, TheFingersGripRefusesHeldObjectsTheFingersDoNotEnclose) {
  // the bimanual start wraps the cup and the bottle with >= 6 mm clearance: no finger touches
  const robot::RobotModel robot = robot::RobotModel::load(kData + "robots/bimanual_lwr.yaml");
  const robot::Scene scene = robot::loadScene(kData + "scenes/kitchen.yaml");
  SimOptions options;
  options.grip = Grip::kFingers;
  try {
    const SimulatedWorld sim(robot, scene, {}, robot::startConfiguration(robot, scene), options);
    FAIL() << "built a world whose held objects nothing holds";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("--grip fingers"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("does not grip"), std::string::npos) << e.what();
  }
}

TEST(SimulatedWorldTest, GripNamesAreCheckedWithTheOptionNamed) {
  EXPECT_EQ(gripNamed("weld", "--grip"), Grip::kWeld);
  EXPECT_EQ(gripNamed(gripName(Grip::kFingers), "--grip"), Grip::kFingers);
  try {
    gripNamed("glue", "--grip");
    FAIL() << "took glue";
  } catch (const UsageError& e) {
    EXPECT_EQ(std::string(e.what()), "--grip: expected weld or fingers, got 'glue'");
  }
}

}  // namespace
}  // namespace stratagem::execution
