#include "stratagem/learning/learning_metrics.h"

#include <gtest/gtest.h>

#include <cmath>
#include <string>
#include <vector>

#include "stratagem/core/error.h"
#include "stratagem/core/pose.h"

namespace stratagem::learning {
namespace {

using strategy::DomainConstraint;
using strategy::RegionType;

DomainConstraint constraint(const std::string& object, Quantity quantity,
                            const strategy::Region& region) {
  DomainConstraint c;
  c.object = object;
  c.quantity = quantity;
  c.region = region;
  return c;
}

strategy::Region sphere(double radius, const Eigen::Vector3d& centre) {
  strategy::Region region;
  region.type = RegionType::kSphere;
  region.radius = {0.0, radius};
  region.offset.xyz = centre;
  return region;
}

strategy::Region box(std::vector<double> min, std::vector<double> max, bool degrees = false) {
  strategy::Region region;
  region.type = RegionType::kBox;
  region.min = std::move(min);
  region.max = std::move(max);
  region.box_in_degrees = degrees;
  return region;
}

strategy::Region cone(double half_angle_deg) {
  strategy::Region region;
  region.type = RegionType::kCone;
  region.half_angle_deg = {0.0, half_angle_deg};
  return region;
}

strategy::Region cylinder(const std::string& frame, const Pose& offset) {
  strategy::Region region;
  region.type = RegionType::kCylinder;
  region.frame = frame;
  region.offset = offset;
  region.radius = {0.0, 0.03};
  region.z = {0.0, 0.1};
  return region;
}

TEST(KeyframeAccuracyTest, ScoresThePairsWithinTheMarginAndTimesThem) {
  const KeyframeAccuracy accuracy =
      keyframeAccuracy({0.0, 1.05, 2.3, 5.0}, {0.0, 1.0, 2.0, 3.0, 5.0}, 0.2);
  EXPECT_EQ(accuracy.score.matched, 3);
  EXPECT_DOUBLE_EQ(accuracy.score.precision, 0.75);
  EXPECT_DOUBLE_EQ(accuracy.score.recall, 0.6);
  EXPECT_NEAR(accuracy.mean_timing_error_seconds, 0.05 / 3, 1e-12);
}

TEST(KeyframeAccuracyTest, PairsEachTrueKeyframeOnceWithTheFirstNearDetection) {
  const std::vector<KeyframePair> pairs = pairKeyframes({1.1, 0.95}, {1.0}, 0.2);
  ASSERT_EQ(pairs.size(), 1u);
  EXPECT_EQ(pairs[0].detected, 1u);  // 0.95 comes first in time
  const KeyframeAccuracy accuracy = keyframeAccuracy({1.1, 0.95}, {1.0}, 0.2);
  EXPECT_NEAR(accuracy.mean_timing_error_seconds, 0.05, 1e-12);
  EXPECT_DOUBLE_EQ(accuracy.score.precision, 0.5);
  EXPECT_EQ(keyframeAccuracy({}, {1.0}, 0.2).mean_timing_error_seconds, 0.0);
}

TEST(RegionOverlapTest, ConcentricSpheresOverlapByTheCubeOfTheirRadii) {
  const Eigen::Vector3d centre(0.5, 0, 1);
  const RegionOverlap overlap =
      regionOverlap(constraint("Bottle", Quantity::kPosition, sphere(0.1, centre)),
                    constraint("Bottle", Quantity::kPosition, sphere(0.2, centre)));
  EXPECT_NEAR(overlap.iou, 0.125, 0.01);
  EXPECT_NEAR(overlap.volume_ratio, 0.125, 1e-12);
  EXPECT_NEAR(overlap.true_volume, 4.0 / 3.0 * kPi * 0.008, 1e-12);
  EXPECT_GT(overlap.samples_in_either, 10000);
}

TEST(RegionOverlapTest, BoxesOffsetByHalfTheirWidthOverlapByAThird) {
  strategy::Region moved = box({0, 0, 0}, {1, 1, 1});
  moved.offset.xyz = Eigen::Vector3d(0.5, 0, 0);
  const RegionOverlap overlap =
      regionOverlap(constraint("H1", Quantity::kPosition, box({0, 0, 0}, {1, 1, 1})),
                    constraint("H1", Quantity::kPosition, moved));
  EXPECT_NEAR(overlap.iou, 1.0 / 3.0, 0.01);
  EXPECT_NEAR(overlap.volume_ratio, 1.0, 1e-12);
}

TEST(RegionOverlapTest, RotatedBoxesOverlapAsTheGeometrySays) {
  // A 2 x 1 x 1 box and the same turned 90 degrees about z (1 x 2 x 1): they share a unit
  // cube, their union is 3.
  strategy::Region turned = box({-1, -0.5, 0}, {1, 0.5, 1});
  turned.offset.rpy_deg = Eigen::Vector3d(0, 0, 90);
  const RegionOverlap overlap =
      regionOverlap(constraint("H1", Quantity::kPosition, box({-1, -0.5, 0}, {1, 0.5, 1})),
                    constraint("H1", Quantity::kPosition, turned));
  EXPECT_NEAR(overlap.iou, 1.0 / 3.0, 0.01);
}

TEST(RegionOverlapTest, DisjointRegionsDoNotOverlap) {
  const RegionOverlap overlap =
      regionOverlap(constraint("H1", Quantity::kPosition, sphere(0.1, Eigen::Vector3d::Zero())),
                    constraint("H1", Quantity::kPosition, sphere(0.1, Eigen::Vector3d(0.5, 0, 0))));
  EXPECT_EQ(overlap.iou, 0.0);
  EXPECT_GT(overlap.samples_in_either, 0);
}

TEST(RegionOverlapTest, CoaxialDirectionConesOverlapByTheirSolidAngles) {
  const double expected = (1 - std::cos(degToRad(30))) / (1 - std::cos(degToRad(60)));
  const RegionOverlap overlap = regionOverlap(constraint("Bottle", Quantity::kAxisZ, cone(30)),
                                              constraint("Bottle", Quantity::kAxisZ, cone(60)));
  EXPECT_NEAR(overlap.iou, expected, 0.015);
  EXPECT_NEAR(overlap.volume_ratio, expected, 1e-9);
  // Force cones compare directions too: the same figures.
  const RegionOverlap force = regionOverlap(constraint("F1", Quantity::kForce, cone(30)),
                                            constraint("F1", Quantity::kForce, cone(60)));
  EXPECT_NEAR(force.iou, expected, 0.015);
}

TEST(RegionOverlapTest, JointBoxesOverlapPerJoint) {
  const RegionOverlap overlap =
      regionOverlap(constraint("G1", Quantity::kJoints, box({0, 0}, {1, 1})),
                    constraint("G1", Quantity::kJoints, box({0.5, 0}, {1.5, 1})));
  EXPECT_NEAR(overlap.iou, 1.0 / 3.0, 0.01);
  EXPECT_THROW(regionOverlap(constraint("G1", Quantity::kJoints, box({0, 0}, {1, 1})),
                             constraint("G1", Quantity::kJoints, box({0, 0, 0}, {1, 1, 1}))),
               UsageError);
}

TEST(RegionOverlapTest, OrientationBoxesOverlapInTheirFrameOrOverRotations) {
  const strategy::Region wide = box({-60, -45, 0}, {60, 45, 120}, true);
  const strategy::Region later = box({-60, -45, 60}, {60, 45, 180}, true);
  // The same frame: a third of the yaw range is shared.
  const RegionOverlap same = regionOverlap(constraint("Bottle", Quantity::kOrientation, wide),
                                           constraint("Bottle", Quantity::kOrientation, later));
  EXPECT_NEAR(same.iou, 1.0 / 3.0, 0.01);
  EXPECT_NEAR(same.volume_ratio, 1.0, 1e-12);
  // The same regions with the second written about a frame turned 60 degrees in yaw: yaw
  // [0, 120] there is yaw [60, 180] in the first one's frame (rotations sampled uniformly).
  strategy::Region turned = wide;
  turned.offset.rpy_deg = Eigen::Vector3d(0, 0, 60);
  const RegionOverlap rotated = regionOverlap(constraint("Bottle", Quantity::kOrientation, wide),
                                              constraint("Bottle", Quantity::kOrientation, turned));
  EXPECT_NEAR(rotated.iou, 1.0 / 3.0, 0.03);
}

TEST(RegionOverlapTest, TheSameSeedGivesTheSameEstimate) {
  const auto a = constraint("H1", Quantity::kPosition, sphere(0.1, Eigen::Vector3d::Zero()));
  const auto b = constraint("H1", Quantity::kPosition, sphere(0.1, Eigen::Vector3d(0.1, 0, 0)));
  OverlapOptions options;
  options.samples = 5000;
  EXPECT_EQ(regionOverlap(a, b, options).iou, regionOverlap(a, b, options).iou);
  OverlapOptions other = options;
  other.seed = 2;
  EXPECT_NE(regionOverlap(a, b, options).iou, regionOverlap(a, b, other).iou);
}

TEST(RegionOverlapTest, AnUnboundedRegionIsCutAtTheExtent) {
  // z >= 0 against the unit cube: the half space is cut to [-2, 2]^2 x [0, 2].
  const RegionOverlap overlap =
      regionOverlap(constraint("H1", Quantity::kPosition, box({0, 0, 0}, {1, 1, 1})),
                    constraint("H1", Quantity::kPosition,
                               box({-INFINITY, -INFINITY, 0}, {INFINITY, INFINITY, INFINITY})));
  EXPECT_NEAR(overlap.true_volume, 32.0, 1e-9);
  EXPECT_NEAR(overlap.iou, 1.0 / 32.0, 0.005);
}

/// A Cup held by H1, which moves along x at 1 m/s: its opening 5 cm up its z axis, the Cup
/// turned 90 degrees about z in the TCP.
Demonstration movingCup() {
  Demonstration demo;
  demo.name = "moving_cup";
  robot::SceneObject cup;
  cup.name = "Cup";
  cup.shape.kind = robot::CollisionShape::Kind::kCylinder;
  cup.shape.size = Eigen::Vector3d(0.04, 0.1, 0);
  cup.features["opening"] = Pose{Eigen::Vector3d(0, 0, 0.05), Eigen::Vector3d::Zero()}.toIsometry();
  cup.held_by = "H1";
  cup.grasp = Pose{Eigen::Vector3d::Zero(), Eigen::Vector3d(0, 0, 90)}.toIsometry();
  demo.scene.objects = {cup};
  for (int i = 0; i <= 10; ++i) {
    demo.times.push_back(0.1 * i);
    demo.poses["H1"].push_back({Eigen::Vector3d(0.1 * i, 0, 0.8), Eigen::Quaterniond::Identity()});
  }
  return demo;
}

TEST(RegionOverlapTest, RegionsInDifferentFramesAreComparedInTheDemonstrationsWorld) {
  const Demonstration demo = movingCup();
  const auto learned =
      constraint("Bottle.opening", Quantity::kPosition, cylinder("Cup.opening", Pose{}));
  // The opening at t = 0.5: (0.5, 0, 0.85), turned 90 degrees about z.
  const Pose opening{Eigen::Vector3d(0.5, 0, 0.85), Eigen::Vector3d(0, 0, 90)};
  const auto truth = constraint("Bottle.opening", Quantity::kPosition, cylinder("world", opening));
  EXPECT_NEAR(regionOverlap(learned, truth, demo, 0.52).iou, 1.0, 1e-3);
  // At t = 0.3 the Cup is 20 cm away: no overlap.
  EXPECT_EQ(regionOverlap(learned, truth, demo, 0.3).iou, 0.0);
  // Raised by 5 cm along the opening's z: a third of the union is shared.
  const Pose raised{Eigen::Vector3d(0.5, 0, 0.9), Eigen::Vector3d(0, 0, 90)};
  const auto higher = constraint("Bottle.opening", Quantity::kPosition, cylinder("world", raised));
  EXPECT_NEAR(regionOverlap(learned, higher, demo, 0.5).iou, 1.0 / 3.0, 0.01);
}

TEST(RegionOverlapTest, RefusesWhatCannotBeCompared) {
  const auto cup = constraint("H1", Quantity::kPosition, cylinder("Cup.opening", Pose{}));
  const auto world = constraint("H1", Quantity::kPosition, cylinder("world", Pose{}));
  EXPECT_THROW(regionOverlap(cup, world), UsageError);
  EXPECT_THROW(
      regionOverlap(cup, constraint("H2", Quantity::kPosition, cylinder("Cup.opening", Pose{}))),
      UsageError);
  EXPECT_THROW(
      regionOverlap(cup, constraint("H1", Quantity::kVelocity, cylinder("Cup.opening", Pose{}))),
      UsageError);
  const auto handle = constraint("H1", Quantity::kPosition, cylinder("Cup.handle", Pose{}));
  EXPECT_THROW(regionOverlap(handle, world, movingCup(), 0.5), InputError);
  OverlapOptions none;
  none.samples = 0;
  EXPECT_THROW(regionOverlap(world, world, none), UsageError);
}

/// A chain start -> n1 -> end over the moving Cup demonstration (keyframes 0, 0.5, 1): on the
/// first arc H1 stays within x <= 0.3 (a box written about an offset 10 cm along x), the
/// second arc has no constraint, at n1 H1 lies within 1 cm of (0.5, 0, 0.8), and the Cup's
/// opening points up throughout the first arc.
strategy::StrategyGraph learnedChain() {
  strategy::StrategyGraph graph;
  graph.name = "learned";
  graph.nodes.resize(3);
  graph.nodes[0].id = "start";
  graph.nodes[1].id = "n1";
  graph.nodes[2].id = "end";
  graph.nodes[1].constraints.push_back(
      constraint("H1", Quantity::kPosition, sphere(0.01, Eigen::Vector3d(0.5, 0, 0.8))));
  strategy::Arc first;
  first.from = "start";
  first.to = "n1";
  strategy::Region near = box({-0.1, -1, 0}, {0.2, 1, 2});
  near.offset.xyz = Eigen::Vector3d(0.1, 0, 0);
  first.constraints.push_back(constraint("H1", Quantity::kPosition, near));
  first.constraints.push_back(constraint("Cup.opening", Quantity::kAxisZ, cone(5)));
  strategy::Arc second;
  second.from = "n1";
  second.to = "end";
  graph.arcs = {first, second};
  return graph;
}

TEST(CoverageTest, CountsTheSamplesEveryConstraintOfTheirArcOrNodeHolds) {
  const Coverage coverage = demonstrationCoverage(learnedChain(), movingCup(), {0.0, 0.5, 1.0});
  ASSERT_EQ(coverage.arcs.size(), 2u);
  EXPECT_EQ(coverage.arcs[0].from, "start");
  EXPECT_EQ(coverage.arcs[0].samples, 6);  // t = 0 ... 0.5
  EXPECT_EQ(coverage.arcs[0].inside, 4);   // x = 0 ... 0.3
  EXPECT_EQ(coverage.arcs[1].samples, 6);
  EXPECT_EQ(coverage.arcs[1].inside, 6);
  ASSERT_EQ(coverage.nodes.size(), 1u);
  EXPECT_EQ(coverage.nodes[0].from, "n1");
  EXPECT_EQ(coverage.nodes[0].inside, 1);
  EXPECT_EQ(coverage.samples, 13);
  EXPECT_DOUBLE_EQ(coverage.share, 11.0 / 13.0);
}

TEST(CoverageTest, NodeTimesPickTheSamplesNearestThem) {
  // n1 at 0.62 takes the sample at 0.6, 10 cm from the node's sphere; the first arc 7 samples.
  const Coverage coverage = demonstrationCoverage(learnedChain(), movingCup(), {0.0, 0.62, 1.0});
  EXPECT_EQ(coverage.arcs[0].samples, 7);
  EXPECT_EQ(coverage.nodes[0].inside, 0);
}

TEST(CoverageTest, RefusesKeyframesThatDoNotFitTheNodes) {
  EXPECT_THROW(demonstrationCoverage(learnedChain(), movingCup(), {0.0, 1.0}), UsageError);
  EXPECT_THROW(demonstrationCoverage(learnedChain(), movingCup(), {0.0, 0.8, 0.5}), UsageError);
  strategy::StrategyGraph elsewhere = learnedChain();
  elsewhere.arcs[1].constraints.push_back(
      constraint("H2", Quantity::kPosition, sphere(0.1, Eigen::Vector3d::Zero())));
  EXPECT_THROW(demonstrationCoverage(elsewhere, movingCup(), {0.0, 0.5, 1.0}), InputError);
}

TEST(ClopperPearsonTest, BoundsMatchTheExactIntervalsKnownValues) {
  EXPECT_NEAR(clopperPearsonLower(20, 20), 0.8316, 1e-4);  // 0.025^(1/20)
  EXPECT_NEAR(clopperPearsonLower(19, 20), 0.7513, 1e-4);
  EXPECT_NEAR(clopperPearsonLower(10, 20), 0.2720, 1e-4);
  EXPECT_EQ(clopperPearsonLower(0, 20), 0.0);
  EXPECT_NEAR(clopperPearsonUpper(10, 20), 0.7280, 1e-4);
  EXPECT_NEAR(clopperPearsonUpper(0, 20), 1 - 0.8316, 1e-4);
  EXPECT_EQ(clopperPearsonUpper(20, 20), 1.0);
  EXPECT_NEAR(clopperPearsonLower(20, 20, 0.9), std::pow(0.05, 1.0 / 20), 1e-12);
  // Nothing tried: nothing known.
  EXPECT_EQ(clopperPearsonLower(0, 0), 0.0);
  EXPECT_EQ(clopperPearsonUpper(0, 0), 1.0);
}

TEST(ClopperPearsonTest, RefusesCountsAndConfidencesOutOfRange) {
  EXPECT_THROW(clopperPearsonLower(3, 2), UsageError);
  EXPECT_THROW(clopperPearsonLower(-1, 2), UsageError);
  EXPECT_THROW(clopperPearsonUpper(1, 2, 1.0), UsageError);
  EXPECT_THROW(clopperPearsonUpper(1, 2, 0.0), UsageError);
}

/// The moving Cup with a fixed Table at (0.6, 0, 0.7), turned 30 degrees about z.
Demonstration cupOverTable() {
  Demonstration demo = movingCup();
  robot::SceneObject table;
  table.name = "Table";
  table.shape.kind = robot::CollisionShape::Kind::kBox;
  table.shape.size = Eigen::Vector3d(0.8, 0.8, 0.04);
  table.pose = Pose{Eigen::Vector3d(0.6, 0, 0.7), Eigen::Vector3d(0, 0, 30)}.toIsometry();
  demo.scene.objects.push_back(table);
  return demo;
}

/// The Cup's orientation within 0.05 rad per rpy angle of its recorded one (its x axis along
/// world +y), in the world frame.
DomainConstraint cupOrientationBox() {
  strategy::Region region = box({-0.05, -0.05, -0.05}, {0.05, 0.05, 0.05});
  region.offset.rpy_deg = Eigen::Vector3d(0, 0, 90);
  return constraint("Cup", Quantity::kOrientation, region);
}

/// An axis cone of the Cup in the world frame about the world direction the offset turns +z to.
DomainConstraint cupAxisCone(Quantity axis, const Eigen::Vector3d& offset_rpy_deg,
                             double half_angle_deg) {
  strategy::Region region = cone(half_angle_deg);
  region.offset.rpy_deg = offset_rpy_deg;
  return constraint("Cup", axis, region);
}

std::vector<const DomainConstraint*> pointers(const std::vector<DomainConstraint>& constraints) {
  std::vector<const DomainConstraint*> all;
  for (const DomainConstraint& c : constraints) all.push_back(&c);
  return all;
}

OverlapOptions allowanceSamples() {
  OverlapOptions options;
  options.samples = 2000;
  return options;
}

TEST(AllowanceTest, AxisConesThatContainAnOrientationBoxAllowAllOfIt) {
  // Within 0.05 rad per angle, the z and x axes tilt by at most 4.1 degrees.
  const std::vector<DomainConstraint> cones = {
      cupAxisCone(Quantity::kAxisZ, Eigen::Vector3d::Zero(), 5),
      cupAxisCone(Quantity::kAxisX, Eigen::Vector3d(-90, 0, 0), 5)};
  EXPECT_DOUBLE_EQ(constraintAllowance(cupOrientationBox(), pointers(cones), cupOverTable(), 0.0,
                                       1.0, allowanceSamples()),
                   1.0);
  // The same-quantity IoU cannot compare them.
  EXPECT_THROW(regionOverlap(cones[0], cupOrientationBox()), UsageError);
}

TEST(AllowanceTest, ACutThroughTheBoxAllowsItsShare) {
  // A hemisphere about world +y keeps the z axes leaning towards +y: half of the box.
  const std::vector<DomainConstraint> cones = {
      cupAxisCone(Quantity::kAxisZ, Eigen::Vector3d(-90, 0, 0), 90),
      cupAxisCone(Quantity::kAxisX, Eigen::Vector3d(-90, 0, 0), 5)};
  EXPECT_NEAR(constraintAllowance(cupOrientationBox(), pointers(cones), cupOverTable(), 0.0, 1.0,
                                  allowanceSamples()),
              0.5, 0.04);
}

TEST(AllowanceTest, APositionBoxInAnotherFrameAllowsTheCylinderItContains) {
  // The Cup's opening at t = 0.5 and 3 cm about the opening's z axis, up to 10 cm above.
  const Pose opening{Eigen::Vector3d(0.5, 0, 0.85), Eigen::Vector3d(0, 0, 90)};
  const auto truth = constraint("Cup.opening", Quantity::kPosition, cylinder("world", opening));
  // In the Table's frame the cylinder spans z 0.15 ... 0.25 and less than 0.2 across.
  strategy::Region around = box({-0.3, -0.3, 0.1}, {0.3, 0.3, 0.3});
  around.frame = "Table";
  const std::vector<DomainConstraint> contains = {
      constraint("Cup.opening", Quantity::kPosition, around)};
  const Demonstration demo = cupOverTable();
  EXPECT_DOUBLE_EQ(
      constraintAllowance(truth, pointers(contains), demo, 0.0, 1.0, allowanceSamples()), 1.0);
  strategy::Region lower = around;
  lower.max[2] = 0.2;
  const std::vector<DomainConstraint> half = {
      constraint("Cup.opening", Quantity::kPosition, lower)};
  EXPECT_NEAR(constraintAllowance(truth, pointers(half), demo, 0.0, 1.0, allowanceSamples()), 0.5,
              0.04);
  // The Table does not move with the Cup: a constraint it breaks forbids every sample.
  std::vector<DomainConstraint> broken = contains;
  broken.push_back(constraint("Table", Quantity::kPosition, sphere(0.1, Eigen::Vector3d::Zero())));
  EXPECT_EQ(constraintAllowance(truth, pointers(broken), demo, 0.0, 1.0, allowanceSamples()), 0.0);
}

TEST(AllowanceTest, SamplesComeFromTheSegmentAndTheMovedBodyIsMeasuredAgain) {
  // Turning the Cup about its origin leaves H1 (the same origin) in place: H1 within x <= 0.3
  // holds on 4 of the 11 samples of 0 ... 1 s, and on the one sample of a node at 0.2 s.
  std::vector<DomainConstraint> learned = {
      cupAxisCone(Quantity::kAxisZ, Eigen::Vector3d::Zero(), 5),
      constraint("H1", Quantity::kPosition, box({-1, -1, 0}, {0.3, 1, 2}))};
  const Demonstration demo = cupOverTable();
  const OverlapOptions options = allowanceSamples();
  EXPECT_NEAR(constraintAllowance(cupOrientationBox(), pointers(learned), demo, 0.0, 1.0, options),
              4.0 / 11.0, 0.04);
  EXPECT_EQ(constraintAllowance(cupOrientationBox(), pointers(learned), demo, 0.2, 0.2, options),
            1.0);
  EXPECT_EQ(constraintAllowance(cupOrientationBox(), pointers(learned), demo, 0.5, 0.5, options),
            0.0);
}

TEST(AllowanceTest, NothingLearnedAllowsEverything) {
  EXPECT_EQ(constraintAllowance(cupOrientationBox(), {}, cupOverTable(), 0.0, 1.0), 1.0);
}

TEST(AllowanceTest, AVelocityIsTestedOnTheDrawnValueAgainstTheSameQuantity) {
  // H1 moves at 1 m/s along x; the true box around that, learned boxes of the same quantity.
  const auto truth = constraint("H1", Quantity::kVelocity, box({0.9, -0.1, -0.1}, {1.1, 0.1, 0.1}));
  const std::vector<DomainConstraint> learned = {
      constraint("H1", Quantity::kVelocity, box({0.9, -0.1, -0.1}, {1.0, 0.1, 0.1})),
      // Not the same quantity: no part of this score.
      constraint("H1", Quantity::kPosition, sphere(0.01, Eigen::Vector3d::Zero()))};
  EXPECT_NEAR(
      constraintAllowance(truth, pointers(learned), cupOverTable(), 0.0, 1.0, allowanceSamples()),
      0.5, 0.04);
}

TEST(AllowanceTest, TheSameSeedGivesTheSameScoreAndBadInputIsRefused) {
  const std::vector<DomainConstraint> cones = {
      cupAxisCone(Quantity::kAxisZ, Eigen::Vector3d(-90, 0, 0), 90)};
  const Demonstration demo = cupOverTable();
  OverlapOptions options = allowanceSamples();
  const double once =
      constraintAllowance(cupOrientationBox(), pointers(cones), demo, 0, 1, options);
  EXPECT_EQ(constraintAllowance(cupOrientationBox(), pointers(cones), demo, 0, 1, options), once);
  EXPECT_THROW(constraintAllowance(cupOrientationBox(), pointers(cones), demo, 1, 0, options),
               UsageError);
  strategy::Region handle = cone(90);
  handle.frame = "Cup.handle";  // a feature the Cup does not have
  const std::vector<DomainConstraint> elsewhere = {constraint("Cup", Quantity::kAxisZ, handle)};
  EXPECT_THROW(constraintAllowance(cupOrientationBox(), pointers(elsewhere), demo, 0, 1, options),
               InputError);
  options.samples = 0;
  EXPECT_THROW(constraintAllowance(cupOrientationBox(), pointers(cones), demo, 0, 1, options),
               UsageError);
}

}  // namespace
}  // namespace stratagem::learning
