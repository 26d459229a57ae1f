#include "stratagem/learning/constrained_values.h"

#include <gtest/gtest.h>

#include <cmath>

#include "pour_demonstrations.h"

#include "stratagem/core/error.h"
#include "stratagem/core/pose.h"

namespace stratagem::learning {
namespace {

constexpr double kDt = 0.01;

/// A fixed Cup turned 90 degrees about x at (1, 0, 0); a Bottle held by H1 at a grasp 5 cm along
/// the TCP's z axis and turned 90 degrees about y; H1 moves along x at 0.5 m/s, turned 90 degrees
/// about z; a hand G1 closing; a force sensor F1 in the frame of H1.
Demonstration scene() {
  Demonstration demo;
  demo.name = "scene_demo";
  robot::SceneObject cup = test::sceneObject("Cup", 0.1, "");
  cup.pose = Pose{Eigen::Vector3d(1, 0, 0), Eigen::Vector3d(90, 0, 0)}.toIsometry();
  robot::SceneObject bottle = test::sceneObject("Bottle", 0.25, "H1");
  bottle.grasp = Pose{Eigen::Vector3d(0, 0, 0.05), Eigen::Vector3d(0, 90, 0)}.toIsometry();
  demo.scene.objects = {cup, bottle};
  demo.sensor_frames["F1"] = "H1";
  const Eigen::Quaterniond turned(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitZ()));
  for (int i = 0; i <= 100; ++i) {
    const double t = i * kDt;
    demo.times.push_back(t);
    demo.poses["H1"].push_back({Eigen::Vector3d(0.5 * t, 0, 1), turned});
    demo.joints["G1"].push_back(Eigen::Vector2d(t, 2 * t));
    demo.forces["F1"].push_back(Eigen::Vector3d(1, 0, 0));
  }
  return demo;
}

Eigen::Vector3d value(const Demonstration& demo, const std::string& object, Quantity quantity,
                      const std::string& frame, std::size_t i) {
  const auto values = constrainedValues(demo, {object, quantity}, frame, i, i);
  EXPECT_EQ(values.size(), 1u);
  return values.front();
}

TEST(ConstrainedValuesTest, ListsObjectsFeaturesAndHandsAsEntities) {
  const std::vector<std::string> expected = {"Cup", "Cup.opening", "Bottle", "Bottle.opening",
                                             "H1"};
  EXPECT_EQ(poseEntities(scene()), expected);
  EXPECT_TRUE(hasFrame(scene(), "world"));
  EXPECT_FALSE(hasFrame(scene(), "Cup.handle"));
  EXPECT_EQ(rigidBodyOf(scene(), "Bottle.opening"), "H1");
  EXPECT_EQ(rigidBodyOf(scene(), "Bottle"), "H1");
  EXPECT_EQ(rigidBodyOf(scene(), "Cup.opening"), "Cup");
  EXPECT_EQ(rigidBodyOf(scene(), "H1"), "H1");
}

TEST(ConstrainedValuesTest, AFeatureOfARotatedObjectIsItsPoseTimesTheOffset) {
  // The Cup turned 90 degrees about x: its z axis is world -y, its opening 5 cm along it.
  const Demonstration demo = scene();
  EXPECT_TRUE(value(demo, "Cup.opening", Quantity::kPosition, "world", 0)
                  .isApprox(Eigen::Vector3d(1, -0.05, 0), 1e-12));
  EXPECT_TRUE(value(demo, "Cup.opening", Quantity::kAxisZ, "world", 0)
                  .isApprox(Eigen::Vector3d(0, -1, 0), 1e-12));
  // World origin in the Cup frame: R^T (0 - (1, 0, 0)).
  EXPECT_TRUE(value(demo, "Cup", Quantity::kPosition, "Cup.opening", 0)
                  .isApprox(Eigen::Vector3d(0, 0, -0.05), 1e-12));
}

TEST(ConstrainedValuesTest, AHeldObjectFollowsItsHolderTimesTheGrasp) {
  // H1 at (0.5 t, 0, 1) turned 90 degrees about z; the grasp puts the Bottle 5 cm along the TCP
  // z (world z) and turns it 90 degrees about y, so its z axis is the TCP's x: world y.
  const Demonstration demo = scene();
  EXPECT_TRUE(value(demo, "Bottle", Quantity::kPosition, "world", 50)
                  .isApprox(Eigen::Vector3d(0.25, 0, 1.05), 1e-12));
  EXPECT_TRUE(value(demo, "Bottle", Quantity::kAxisZ, "world", 50)
                  .isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  EXPECT_TRUE(value(demo, "Bottle.opening", Quantity::kPosition, "world", 50)
                  .isApprox(Eigen::Vector3d(0.25, 0.125, 1.05), 1e-12));
  // In the Cup.opening frame (origin (1, -0.05, 0), z = -y, y = z): R^T (p - o).
  EXPECT_TRUE(value(demo, "Bottle.opening", Quantity::kPosition, "Cup.opening", 50)
                  .isApprox(Eigen::Vector3d(-0.75, 1.05, -0.175), 1e-12));
  // Directions change by rotation only: the Bottle's z (world y) is the Cup's -z.
  EXPECT_TRUE(value(demo, "Bottle", Quantity::kAxisZ, "Cup", 50)
                  .isApprox(Eigen::Vector3d(0, 0, -1), 1e-12));
}

TEST(ConstrainedValuesTest, VelocityIsTheWindowedWorldRateInTheFramesRotation) {
  const Demonstration demo = scene();
  EXPECT_TRUE(value(demo, "Bottle.opening", Quantity::kVelocity, "world", 50)
                  .isApprox(Eigen::Vector3d(0.5, 0, 0), 1e-9));
  // In the H1 frame (turned 90 degrees about z) world x is -y.
  EXPECT_TRUE(value(demo, "Bottle.opening", Quantity::kVelocity, "H1", 50)
                  .isApprox(Eigen::Vector3d(0, -0.5, 0), 1e-9));
  // At the first sample the window is clamped to [0, h]: still the same rate.
  EXPECT_TRUE(value(demo, "H1", Quantity::kVelocity, "world", 0)
                  .isApprox(Eigen::Vector3d(0.5, 0, 0), 1e-9));
  // The fixed Cup does not move.
  EXPECT_TRUE(value(demo, "Cup", Quantity::kVelocity, "world", 30).isZero(1e-12));
}

TEST(ConstrainedValuesTest, VelocityAveragesAStepOverTheWindow) {
  Demonstration demo = scene();
  // H1 jumps 1 cm between 0.50 and 0.51 s: the window of 0.1 s each side sees it as 0.05 m/s.
  for (std::size_t i = 0; i < demo.times.size(); ++i) {
    demo.poses["H1"][i].position = Eigen::Vector3d(demo.times[i] > 0.505 ? 0.01 : 0.0, 0, 1);
  }
  EXPECT_NEAR(value(demo, "H1", Quantity::kVelocity, "world", 50).x(), 0.05, 1e-9);
  EXPECT_NEAR(value(demo, "H1", Quantity::kVelocity, "world", 80).x(), 0.0, 1e-12);
}

TEST(ConstrainedValuesTest, JointsAreTheRecordedValuesAndForcesTurnIntoTheFrame) {
  const Demonstration demo = scene();
  const auto joints = constrainedValues(demo, {"G1", Quantity::kJoints}, "world", 10, 20);
  ASSERT_EQ(joints.size(), 11u);
  EXPECT_TRUE(joints.back().isApprox(Eigen::Vector2d(0.2, 0.4), 1e-12));
  // F1 reads (1, 0, 0) in H1's frame: world y; in the Cup frame (+y = world z, +z = world -y).
  EXPECT_TRUE(value(demo, "F1", Quantity::kForce, "H1", 5).isApprox(Eigen::Vector3d(1, 0, 0)));
  EXPECT_TRUE(
      value(demo, "F1", Quantity::kForce, "world", 5).isApprox(Eigen::Vector3d(0, 1, 0), 1e-12));
  EXPECT_TRUE(
      value(demo, "F1", Quantity::kForce, "Cup", 5).isApprox(Eigen::Vector3d(0, 0, -1), 1e-12));
}

TEST(ConstrainedValuesTest, OrientationIsTheRotationRelativeToTheFrameAsRpy) {
  const Demonstration demo = scene();
  EXPECT_TRUE(value(demo, "H1", Quantity::kOrientation, "world", 0)
                  .isApprox(Eigen::Vector3d(0, 0, kPi / 2), 1e-12));
  EXPECT_TRUE(value(demo, "Cup", Quantity::kOrientation, "Cup.opening", 0).isZero(1e-12));
}

TEST(ConstrainedValuesTest, RefusesWhatTheDemonstrationDoesNotHave) {
  const Demonstration demo = scene();
  EXPECT_THROW(constrainedValues(demo, {"Jug", Quantity::kPosition}, "world", 0, 1), InputError);
  EXPECT_THROW(constrainedValues(demo, {"Cup", Quantity::kPosition}, "Jug", 0, 1), InputError);
  EXPECT_THROW(constrainedValues(demo, {"G1", Quantity::kPosition}, "world", 0, 1), InputError);
  EXPECT_THROW(constrainedValues(demo, {"Cup", Quantity::kJoints}, "world", 0, 1), InputError);
  EXPECT_THROW(constrainedValues(demo, {"G1", Quantity::kJoints}, "Cup", 0, 1), InputError);
  EXPECT_THROW(constrainedValues(demo, {"H1", Quantity::kForce}, "world", 0, 1), InputError);
  EXPECT_THROW(constrainedValues(demo, {"F1", Quantity::kTorque}, "world", 0, 1), InputError);
  EXPECT_THROW(constrainedValues(demo, {"Cup", Quantity::kPosition}, "world", 5, 4), UsageError);
  EXPECT_THROW(constrainedValues(demo, {"Cup", Quantity::kPosition}, "world", 0, 101), UsageError);
  try {
    constrainedValues(demo, {"Cup", Quantity::kPosition}, "Jug", 0, 1);
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "scene_demo");
    EXPECT_EQ(e.key(), "frame");
    EXPECT_EQ(e.value(), "Jug");
  }
}

}  // namespace
}  // namespace stratagem::learning
