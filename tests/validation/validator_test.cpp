#include "stratagem/validation/validator.h"

#include <cmath>

#include "stratagem/core/error.h"
#include "stratagem/core/pose.h"
#include "stratagem/core/rng.h"
#include "stratagem/robot/collision.h"
#include "stratagem/robot/kinematics.h"
#include "stratagem/validation/constraint_conversion.h"
#include "validation_fixture.h"

namespace stratagem::test {
namespace {

using validation::ViolationKind;
using ValidatorTest = ValidationFixture;

/// A configuration near `q` where some robot body touches the Table (empty when none found).
std::optional<Eigen::VectorXd> intoTable(const robot::RobotModel& robot, const robot::Scene& scene,
                                         const Eigen::VectorXd& q) {
  const robot::CollisionModel model(robot, scene);
  robot::CollisionData data(model);
  robot::RobotData kinematics(robot);
  for (const int joint : {21, 23, 1, 3}) {
    for (const double sign : {1.0, -1.0}) {
      for (double delta = 0.05; delta < 2.0; delta += 0.05) {
        Eigen::VectorXd moved = q;
        moved[joint] += sign * delta;
        robot::forwardKinematics(robot, kinematics, moved);
        const auto report = robot::checkCollisions(model, data, kinematics);
        for (const auto& pair : report.colliding)
          if (pair.name_a == "Table" || pair.name_b == "Table") return moved;
        if (report.inCollision()) break;
      }
    }
  }
  return std::nullopt;
}

TEST_F(ValidatorTest, StationaryTrajectoryAtStartIsValid) {
  const auto report = validation::validate(strategy_, robot_, scene_, trajectory_);
  EXPECT_TRUE(report.valid()) << report.violation->what;
  EXPECT_GE(report.samples, 5);
  EXPECT_TRUE(report.skipped.empty());
}

TEST_F(ValidatorTest, PointOutsideTheRegionViolatesTheArc) {
  trajectory_.points[1].q[20] += 0.4;  // right shoulder: the Cup leaves its 5 cm box
  const auto report = validation::validate(strategy_, robot_, scene_, trajectory_);
  ASSERT_FALSE(report.valid());
  EXPECT_EQ(report.violation->kind, ViolationKind::kConstraint) << report.violation->what;
  EXPECT_EQ(report.violation->where, "arc start -> mid");
  EXPECT_GT(report.violation->time, 0.0);
  EXPECT_LT(report.violation->time, 1.0);
  EXPECT_GT(report.violation->amount, 0.0);
  EXPECT_LT(report.violation->amount, 0.01);  // found within one dense step of the boundary
}

TEST_F(ValidatorTest, MarginsSayHowFarInsideEachConstraintStayed) {
  validation::ValidationOptions options;
  options.record_margins = true;
  const auto still = validation::validate(strategy_, robot_, scene_, trajectory_, options);
  ASSERT_TRUE(still.valid());
  ASSERT_EQ(still.margins.size(), 2u);
  const validation::ConstraintMargin& box = still.margins[0];
  EXPECT_EQ(box.where, "arc start -> mid");
  ASSERT_EQ(box.times.size(), box.values.size());
  ASSERT_FALSE(box.values.empty());
  for (const double m : box.values) EXPECT_NEAR(m, 0.05, 1e-9);  // the Cup at the box's centre
  const validation::ConstraintMargin& upright = still.margins[1];
  EXPECT_EQ(upright.where, "node mid");
  ASSERT_EQ(upright.times, std::vector<double>{2.0});
  EXPECT_GT(upright.minimum(), 0);
  EXPECT_LE(upright.minimum(), degToRad(10) + 1e-12);
  // Moved out of the box: the margin falls to minus the violation's amount where it is found.
  trajectory_.points[1].q[20] += 0.4;
  const auto moved = validation::validate(strategy_, robot_, scene_, trajectory_, options);
  ASSERT_FALSE(moved.valid());
  const validation::ConstraintMargin& left = moved.margins[0];
  EXPECT_NEAR(left.values.back(), -moved.violation->amount, 1e-12);
  EXPECT_EQ(left.timeOfMinimum(), moved.violation->time);
  EXPECT_LT(left.values.front(), 0.05 + 1e-9);
  // Not asked for, none are recorded.
  EXPECT_TRUE(validation::validate(strategy_, robot_, scene_, trajectory_).margins.empty());
}

TEST_F(ValidatorTest, DenseSamplesRespectTheStepBound) {
  trajectory_.points[4].q[4] += 0.5;  // left_joint_5, 0.5 rad over one segment: 29 steps
  const auto report = validation::validate(strategy_, robot_, scene_, trajectory_);
  EXPECT_TRUE(report.valid()) << report.violation->what;
  EXPECT_EQ(report.samples, 3 + 29 + 1);
}

TEST_F(ValidatorTest, MotionReachBoundsHowFarLinksAndHeldObjectsMove) {
  const std::vector<double> reach = validation::motionReach(robot_, scene_);
  const robot::Manipulator& holder = *robot_.findManipulator("H1");  // holds the Bottle
  const Eigen::Isometry3d bottle_grasp = holder.tcp * scene_.findObject("Bottle")->grasp;
  robot::RobotData a(robot_), b(robot_);
  Rng rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    Eigen::VectorXd q(robot_.dof()), dq(robot_.dof());
    double bound = 0;
    for (int i = 0; i < robot_.dof(); ++i) {
      q[i] = rng.uniform(robot_.lowerLimits()[i], robot_.upperLimits()[i]);
      dq[i] = rng.uniform(-0.05, 0.05);
      bound += reach[i] * std::abs(dq[i]);
    }
    robot::forwardKinematics(robot_, a, q);
    robot::forwardKinematics(robot_, b, q + dq);
    for (std::size_t l = 0; l < robot_.links().size(); ++l) {
      const double moved = (a.link_poses[l].translation() - b.link_poses[l].translation()).norm();
      ASSERT_LE(moved, bound + 1e-12) << robot_.links()[l].name;
    }
    const Eigen::Vector3d bottle_a = (a.link_poses[holder.tip] * bottle_grasp).translation();
    const Eigen::Vector3d bottle_b = (b.link_poses[holder.tip] * bottle_grasp).translation();
    ASSERT_LE((bottle_a - bottle_b).norm(), bound + 1e-12);
  }
}

TEST_F(ValidatorTest, ShoulderMotionIsSampledAtOneCentimetre) {
  trajectory_.points[4].q[0] -= 0.2;  // left_joint_1: 12 one-degree steps, but the hand is far
  const double lever = validation::motionReach(robot_, scene_)[0];
  ASSERT_GT(lever, 0.5);  // the shoulder carries the arm, the hand and the Bottle
  const auto report = validation::validate(strategy_, robot_, scene_, trajectory_);
  ASSERT_TRUE(report.valid()) << report.violation->what << " at " << report.violation->time;
  EXPECT_GE(report.samples, 4 + static_cast<int>(std::ceil(0.2 * lever / 0.01)));
}

TEST_F(ValidatorTest, NodeOutsideItsWindowIsInvalid) {
  trajectory_.node_times["mid"] = 4.0;
  trajectory_.node_times["end"] = 4.0;
  EXPECT_TRUE(validation::validate(strategy_, robot_, scene_, trajectory_).valid());
  trajectory_.points.push_back({6.0, start_, {}});
  trajectory_.node_times["mid"] = 5.5;
  trajectory_.node_times["end"] = 6.0;
  const auto report = validation::validate(strategy_, robot_, scene_, trajectory_);
  ASSERT_FALSE(report.valid());
  EXPECT_EQ(report.violation->kind, ViolationKind::kWindow);
  EXPECT_EQ(report.violation->where, "node mid");
  EXPECT_NEAR(report.violation->amount, 0.5, 1e-12);
}

TEST_F(ValidatorTest, DurationAndMissingNodeTimes) {
  trajectory_.node_times["end"] = 1.0;  // mid -> end of -1 s
  auto report = validation::validate(strategy_, robot_, scene_, trajectory_);
  ASSERT_FALSE(report.valid());
  EXPECT_EQ(report.violation->kind, ViolationKind::kDuration);
  EXPECT_EQ(report.violation->where, "arc mid -> end");
  trajectory_.node_times.erase("end");
  EXPECT_THROW(validation::validate(strategy_, robot_, scene_, trajectory_), InputError);
}

TEST_F(ValidatorTest, PointInTheTableIsACollision) {
  const auto moved = intoTable(robot_, scene_, start_);
  ASSERT_TRUE(moved.has_value());
  trajectory_.points[3].q = *moved;
  const auto report = validation::validate(strategy_, robot_, scene_, trajectory_);
  ASSERT_FALSE(report.valid());
  EXPECT_EQ(report.violation->kind, ViolationKind::kCollision);
  EXPECT_EQ(report.violation->what.rfind("collision ", 0), 0u);
  EXPECT_GT(report.violation->time, 2.0);
  EXPECT_LE(report.violation->time, 3.0);
}

TEST_F(ValidatorTest, ACollisionToleranceForgivesAGrazeOnlyUpToItsDepth) {
  const auto moved = intoTable(robot_, scene_, start_);
  ASSERT_TRUE(moved.has_value());
  trajectory_.points[3].q = *moved;
  const auto strict = validation::validate(strategy_, robot_, scene_, trajectory_);
  ASSERT_FALSE(strict.valid());
  ASSERT_EQ(strict.violation->kind, ViolationKind::kCollision);
  validation::ValidationOptions options;
  options.collision_tolerance = 0.5;  // deeper than any step into the table
  EXPECT_TRUE(validation::validate(strategy_, robot_, scene_, trajectory_, options).valid());
  options.collision_tolerance = 1e-9;
  const auto tight = validation::validate(strategy_, robot_, scene_, trajectory_, options);
  ASSERT_FALSE(tight.valid());
  EXPECT_EQ(tight.violation->kind, ViolationKind::kCollision);
  EXPECT_GT(tight.violation->amount, 1e-9);
}

TEST_F(ValidatorTest, JointOverItsLimitIsInvalid) {
  trajectory_.points[3].q[4] = robot_.upperLimits()[4] + 0.05;  // left_joint_5
  const auto report = validation::validate(strategy_, robot_, scene_, trajectory_);
  ASSERT_FALSE(report.valid());
  EXPECT_EQ(report.violation->kind, ViolationKind::kJointLimit) << report.violation->what;
  EXPECT_EQ(report.violation->what, "joint limit of left_joint_5");
  EXPECT_LT(report.violation->amount, 0.02);
}

TEST_F(ValidatorTest, ForceConstraintsAreSkipped) {
  strategy::DomainConstraint force;
  force.object = "ft_sensor";  // never resolved: force is skipped
  force.quantity = strategy::Quantity::kForce;
  force.region.max = {1, 1, 1};
  force.region.min = {-1, -1, -1};
  strategy_.arcs[1].constraints.push_back(force);
  const auto report = validation::validate(strategy_, robot_, scene_, trajectory_);
  EXPECT_TRUE(report.valid());
  ASSERT_EQ(report.skipped.size(), 1u);
  EXPECT_EQ(report.skipped[0].rfind("arc mid -> end: ", 0), 0u);
}

TEST_F(ValidatorTest, JointOutsideTheMovingGroupsDriftsOnTheArc) {
  strategy_.arcs[1].moving = std::vector<std::string>{"H2"};  // mid -> end, over [2, 4] s
  trajectory_.points[1].q[index("left_joint_5")] += 0.01;     // start -> mid lets it move
  trajectory_.points[3].q[index("left_joint_5")] += 0.01;     // but not mid -> end
  const auto report = validation::validate(strategy_, robot_, scene_, trajectory_);
  ASSERT_FALSE(report.valid());
  EXPECT_EQ(report.violation->kind, ViolationKind::kHeldStill) << report.violation->what;
  EXPECT_EQ(validation::toString(report.violation->kind), "held_still");
  EXPECT_EQ(report.violation->where, "arc mid -> end");
  EXPECT_EQ(report.violation->what, "joint left_joint_5 held still");
  EXPECT_GT(report.violation->time, 2.0);
  EXPECT_LE(report.violation->time, 3.0);
  EXPECT_NEAR(report.violation->amount, 0.01 * (report.violation->time - 2.0), 1e-12);
}

TEST_F(ValidatorTest, HandJointOutsideTheMovingGroupsIsHeldStill) {
  strategy_.arcs[0].moving = std::vector<std::string>{"H1", "H2", "G2"};  // start -> mid
  trajectory_.points[1].q[index("left_index_abd")] += 1e-5;               // in G1
  const auto report = validation::validate(strategy_, robot_, scene_, trajectory_);
  ASSERT_FALSE(report.valid());
  EXPECT_EQ(report.violation->kind, ViolationKind::kHeldStill);
  EXPECT_EQ(report.violation->where, "arc start -> mid");
  EXPECT_EQ(report.violation->what, "joint left_index_abd held still");
  EXPECT_GT(report.violation->time, 0.0);
  EXPECT_LE(report.violation->time, 1.0);
}

TEST_F(ValidatorTest, MovingOnlyTheAllowedGroupsIsValid) {
  strategy_.arcs[0].moving = std::vector<std::string>{};  // start -> mid: nothing moves
  strategy_.arcs[1].moving = std::vector<std::string>{"H1", "G2"};
  trajectory_.points[3].q[index("left_joint_7")] += 0.3;
  trajectory_.points[3].q[index("right_index_med")] -= 0.05;  // opens a finger a little
  trajectory_.points[1].q[index("left_joint_7")] += 0.5e-6;   // within hold_tolerance_rad
  const auto report = validation::validate(strategy_, robot_, scene_, trajectory_);
  EXPECT_TRUE(report.valid()) << report.violation->what << " at " << report.violation->time;
}

TEST_F(ValidatorTest, UnknownMovingGroupIsAnInputError) {
  strategy_.arcs[1].moving = std::vector<std::string>{"H1", "H3"};
  try {
    validation::validate(strategy_, robot_, scene_, trajectory_);
    FAIL() << "no InputError";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "moving");
    EXPECT_EQ(e.value(), "H3");
    EXPECT_NE(e.problem().find("mid -> end"), std::string::npos) << e.problem();
  }
}

TEST_F(ValidatorTest, ConstraintErrorsWithinTheToleranceHold) {
  auto& box_max = strategy_.arcs[0].constraints[0].region.max;  // the Cup's 5 cm box
  box_max[0] = cup_start_.x() - 5e-5;                           // the Cup stands 5e-5 m outside
  EXPECT_TRUE(validation::validate(strategy_, robot_, scene_, trajectory_).valid());
  validation::ValidationOptions exact;
  exact.constraint_tolerance = 0;
  EXPECT_FALSE(validation::validate(strategy_, robot_, scene_, trajectory_, exact).valid());
  box_max[0] = cup_start_.x() - 1e-3;
  const auto report = validation::validate(strategy_, robot_, scene_, trajectory_);
  ASSERT_FALSE(report.valid());
  EXPECT_EQ(report.violation->kind, ViolationKind::kConstraint);
  EXPECT_EQ(report.violation->where, "arc start -> mid");
  EXPECT_EQ(report.violation->time, 0.0);
  EXPECT_NEAR(report.violation->amount, 1e-3, 1e-9);
}

/// Inserts, between the points at 2 s and 3 s, a point at 2.5 s where `joint` is `delta` away
/// from the start and a point `back_s` later back at the start.
void addExcursion(validation::Trajectory& trajectory, int joint, double delta, double back_s) {
  validation::TrajectoryPoint out = trajectory.points[2];
  out.t = 2.5;
  out.q[joint] += delta;
  validation::TrajectoryPoint back = trajectory.points[2];
  back.t = 2.5 + back_s;
  trajectory.points.insert(trajectory.points.begin() + 3, {out, back});
}

TEST_F(ValidatorTest, TooFastSegmentExceedsTheVelocityLimit) {
  const int joint = index("left_joint_5");
  const double limit = robot_.velocityLimits()[joint];
  ASSERT_TRUE(std::isfinite(limit));
  addExcursion(trajectory_, joint, 0.1, 0.1 / (2 * limit));  // back at twice the limit
  const auto report = validation::validate(strategy_, robot_, scene_, trajectory_);
  ASSERT_FALSE(report.valid());
  EXPECT_EQ(report.violation->kind, ViolationKind::kVelocityLimit) << report.violation->what;
  EXPECT_EQ(validation::toString(report.violation->kind), "velocity_limit");
  EXPECT_EQ(report.violation->time, 2.5);
  EXPECT_EQ(report.violation->where, "");
  EXPECT_EQ(report.violation->what, "velocity limit of left_joint_5");
  EXPECT_NEAR(report.violation->amount, limit, 1e-9);
}

TEST_F(ValidatorTest, SegmentBelowTheVelocityLimitIsValid) {
  const int joint = index("left_joint_5");
  const double limit = robot_.velocityLimits()[joint];
  addExcursion(trajectory_, joint, 0.1, 0.1 / (0.5 * limit));  // back at half the limit
  const auto report = validation::validate(strategy_, robot_, scene_, trajectory_);
  EXPECT_TRUE(report.valid()) << report.violation->what;
  validation::TrajectoryPoint& back = trajectory_.points[4];
  back.t = 2.5 + 0.1 / limit;  // exactly at the limit
  EXPECT_TRUE(validation::validate(strategy_, robot_, scene_, trajectory_).valid());
}

TEST_F(ValidatorTest, ViolationsAreReportedInTimeOrder) {
  addExcursion(trajectory_, index("left_joint_5"), 0.1, 0.01);  // out from 2 s, back too fast
  const auto fast = validation::validate(strategy_, robot_, scene_, trajectory_);
  ASSERT_FALSE(fast.valid());
  EXPECT_EQ(fast.violation->kind, ViolationKind::kVelocityLimit);
  EXPECT_EQ(fast.violation->time, 2.5);
  strategy_.arcs[1].moving = std::vector<std::string>{"H2"};  // it must hold still from 2 s
  const auto held = validation::validate(strategy_, robot_, scene_, trajectory_);
  ASSERT_FALSE(held.valid());
  EXPECT_EQ(held.violation->kind, ViolationKind::kHeldStill);
  EXPECT_GT(held.violation->time, 2.0);
  EXPECT_LT(held.violation->time, 2.5);
  trajectory_.points[1].q[index("right_joint_1")] += 0.4;  // the Cup leaves its box before 1 s
  const auto early = validation::validate(strategy_, robot_, scene_, trajectory_);
  ASSERT_FALSE(early.valid());
  EXPECT_EQ(early.violation->kind, ViolationKind::kConstraint);
  EXPECT_LT(early.violation->time, 1.0);
}

TEST(ConstraintConversionTest, ConvertsDegreesToRadians) {
  strategy::DomainConstraint c;
  c.object = "Cup";
  c.quantity = strategy::Quantity::kOrientation;
  c.region.min = {-90, 0, 0};
  c.region.max = {90, 180, 45};
  c.region.box_in_degrees = true;
  c.region.frame = "Table";
  c.region.offset.xyz = {0, 0, 1};
  const auto spec = validation::toConstraintSpec(c);
  EXPECT_EQ(spec.quantity, constraints::Quantity::kOrientation);
  EXPECT_NEAR(spec.region.min[0], -kPi / 2, 1e-15);
  EXPECT_NEAR(spec.region.max[1], kPi, 1e-15);
  EXPECT_EQ(spec.frame, "Table");
  EXPECT_NEAR(spec.offset.translation().z(), 1.0, 1e-15);
  c.quantity = strategy::Quantity::kAxisZ;
  c.region.type = strategy::RegionType::kCone;
  c.region.half_angle_deg = {0, 30};
  EXPECT_NEAR(validation::toConstraintSpec(c).region.half_angle.hi, kPi / 6, 1e-15);
  EXPECT_EQ(validation::toConstraintSpec(c).region.shape, constraints::RegionShape::kCone);
}

}  // namespace
}  // namespace stratagem::test
