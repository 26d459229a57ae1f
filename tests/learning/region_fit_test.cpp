#include "stratagem/learning/region_fit.h"

#include <gtest/gtest.h>

#include <atomic>
#include <cmath>
#include <memory>
#include <vector>

#include <Eigen/Geometry>

#include "region_spec_oracle.h"
#include "stratagem/constraints/box_region.h"
#include "stratagem/constraints/cone_region.h"
#include "stratagem/constraints/cylinder_region.h"
#include "stratagem/constraints/direction_cone_region.h"
#include "stratagem/constraints/frame_change.h"
#include "stratagem/constraints/region_spec.h"
#include "stratagem/constraints/sphere_region.h"
#include "stratagem/core/error.h"
#include "stratagem/core/pose.h"

namespace stratagem::learning {
namespace {

using strategy::RegionType;
using Points = std::vector<Eigen::Vector3d>;

// ---- the constraints module's view of a fitted region ----------------------------------------

using test::specOf;

/// A reference-frame value in the fitted region's frame, by the constraints module's frame change.
Eigen::Vector3d inRegion(const strategy::Region& region, Quantity quantity,
                         const Eigen::Vector3d& value) {
  const Eigen::Isometry3d world = Eigen::Isometry3d::Identity();
  const Eigen::Isometry3d offset = region.offset.toIsometry();
  if (quantity == Quantity::kPosition)
    return constraints::pointInRegion(world, offset, value).value;
  if (quantity == Quantity::kOrientation) {
    return constraints::orientationInRegion(world, offset, rotationFromRpy(value)).value;
  }
  return constraints::vectorInRegion(world, offset, value).value;
}

/// Every value lies in the fitted region and its volume is the region's own, as the constraints
/// module evaluates them.
void expectEncloses(const FittedRegion& fit, Quantity quantity, const Points& values) {
  const auto region = constraints::makeRegion(specOf(fit.region), quantity, 3);
  int outside = 0;
  for (const Eigen::Vector3d& v : values) {
    if (!region->contains(inRegion(fit.region, quantity, v))) ++outside;
  }
  EXPECT_EQ(outside, 0) << "of " << values.size();
  EXPECT_NEAR(region->volume(), fit.volume, 1e-9 * std::max(1.0, fit.volume));
}

// ---- values sampled in known regions ---------------------------------------------------------

Eigen::Isometry3d randomFrame(Rng& rng) {
  Eigen::Quaterniond q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.linear() = q.normalized().toRotationMatrix();
  frame.translation() = Eigen::Vector3d(rng.uniform(-1, 1), rng.uniform(-1, 1), rng.uniform(0, 1));
  return frame;
}

/// n samples of `region` (in its own frame) as seen in a reference frame in which the region
/// stands at `frame`: points move with the whole frame, vectors only rotate.
Points samples(const constraints::Region& region, const Eigen::Isometry3d& frame, int n, Rng& rng,
               bool points = true) {
  Points values;
  Eigen::Vector3d u;
  for (int i = 0; i < n; ++i) {
    region.sample(rng, u);
    values.push_back(points ? Eigen::Vector3d(frame * u) : Eigen::Vector3d(frame.linear() * u));
  }
  return values;
}

constexpr double kVolumeSlack = 1e-6;  // relative

// ---- spheres ---------------------------------------------------------------------------------

TEST(RegionFitTest, SphereEnclosesABall) {
  Rng rng(1);
  const constraints::SphereRegion known({0, 0.1});
  const Points values = samples(known, randomFrame(rng), 300, rng);
  const FittedRegion fit = fitRegion(RegionType::kSphere, Quantity::kPosition, values);
  EXPECT_EQ(fit.region.type, RegionType::kSphere);
  EXPECT_EQ(fit.region.radius.lo, 0);  // a filled ball has no informative hole
  EXPECT_TRUE(fit.region.offset.rpy_deg.isZero());
  EXPECT_LE(fit.volume, known.volume() * (1 + kVolumeSlack));
  expectEncloses(fit, Quantity::kPosition, values);
}

TEST(RegionFitTest, SphereKeepsAnInformativeHole) {
  Rng rng(2);
  const constraints::SphereRegion shell({0.08, 0.1});
  const Points values = samples(shell, randomFrame(rng), 500, rng);
  const FittedRegion fit = fitRegion(RegionType::kSphere, Quantity::kPosition, values);
  EXPECT_GT(fit.region.radius.lo, 0.07);
  EXPECT_LE(fit.region.radius.hi, 0.1 + 1e-12);
  expectEncloses(fit, Quantity::kPosition, values);
  RegionFitOptions solid;
  solid.min_inner_fraction = 1;  // only exact shells keep an inner radius
  EXPECT_EQ(fitRegion(RegionType::kSphere, Quantity::kPosition, values, solid).region.radius.lo, 0);
}

TEST(RegionFitTest, SphereOfAVectorIsCentredAtTheOrigin) {
  const Points forces{{0, 0, 5}, {0, 3, 4}, {0, 0, -6}};
  const FittedRegion fit = fitRegion(RegionType::kSphere, Quantity::kForce, forces);
  EXPECT_TRUE(fit.region.offset.isIdentity());
  EXPECT_NEAR(fit.region.radius.hi, 6, 1e-12);
  EXPECT_NEAR(fit.region.radius.lo, 5, 1e-12);  // (5/6)^3 of the ball is hollow
  expectEncloses(fit, Quantity::kForce, forces);
}

// ---- cylinders -------------------------------------------------------------------------------

TEST(RegionFitTest, CylinderEnclosesACylinderInARandomFrame) {
  Rng rng(3);
  for (int trial = 0; trial < 5; ++trial) {
    const constraints::CylinderRegion known({0, 0.05}, {0, 0.3});
    const Points values = samples(known, randomFrame(rng), 300, rng);
    const FittedRegion fit = fitRegion(RegionType::kCylinder, Quantity::kPosition, values);
    SCOPED_TRACE(::testing::Message() << "trial " << trial);
    EXPECT_LE(fit.volume, known.volume() * (1 + kVolumeSlack));
    EXPECT_GT(fit.volume, 0.8 * known.volume());
    EXPECT_NEAR(fit.region.z.lo, -fit.region.z.hi, 1e-12);  // centred at its offset
    expectEncloses(fit, Quantity::kPosition, values);
  }
}

TEST(RegionFitTest, CylinderFindsTheAnnulusOfACircleDrawnOnATable) {
  // The paper's example: a fingertip drawing a circle keeps to an annulus of negligible height.
  Rng rng(4);
  const constraints::CylinderRegion known({0.08, 0.1}, {0, 0.002});
  const Points values = samples(known, randomFrame(rng), 400, rng);
  const FittedRegion fit = fitRegion(RegionType::kCylinder, Quantity::kPosition, values);
  EXPECT_GT(fit.region.radius.lo, 0.07);
  EXPECT_LE(fit.region.z.hi - fit.region.z.lo, 0.002 + 1e-9);
  EXPECT_LE(fit.volume, known.volume() * (1 + kVolumeSlack));
  expectEncloses(fit, Quantity::kPosition, values);
}

TEST(RegionFitTest, CylinderOfAFewPointsScatteredAboutTheFrameAxisIsCentredOnIt) {
  // A descent within 3 mm of a point 1.1 mm off the frame's z axis (where a few
  // demonstrations happened to go): the cylinder about that axis (what a hand held over a
  // block's axis means) is taken, while a descent far off the axis keeps its own centre.
  Points near_axis;
  for (int i = 0; i < 40; ++i) {
    const double angle = 2.4 * i, radius = 0.003 * std::sqrt((i % 10 + 1) / 10.0);
    near_axis.emplace_back(0.0008 + radius * std::cos(angle), 0.0008 + radius * std::sin(angle),
                           0.005 * i);
  }
  const FittedRegion centred = fitRegion(RegionType::kCylinder, Quantity::kPosition, near_axis);
  EXPECT_TRUE(centred.region.offset.xyz.head<2>().isZero());
  EXPECT_TRUE(centred.region.offset.rpy_deg.isZero());
  expectEncloses(centred, Quantity::kPosition, near_axis);

  Points far_off = near_axis;
  for (Eigen::Vector3d& p : far_off) p.x() += 0.2;
  const FittedRegion off = fitRegion(RegionType::kCylinder, Quantity::kPosition, far_off);
  EXPECT_GT(off.region.offset.xyz.x(), 0.19);
  expectEncloses(off, Quantity::kPosition, far_off);

  RegionFitOptions never;
  never.centred_slack = 1.0;
  const FittedRegion free = fitRegion(RegionType::kCylinder, Quantity::kPosition, near_axis, never);
  EXPECT_FALSE(free.region.offset.xyz.head<2>().isZero());
  EXPECT_LT(free.volume, centred.volume);
  never.centred_slack = 0.5;
  EXPECT_THROW(fitRegion(RegionType::kCylinder, Quantity::kPosition, near_axis, never), UsageError);
}

TEST(RegionFitTest, CylinderOfAVelocityHasOnlyARotation) {
  Rng rng(5);
  const constraints::CylinderRegion known({0, 0.05}, {0.2, 0.5});
  Eigen::Isometry3d frame = randomFrame(rng);
  const Points values = samples(known, frame, 300, rng, false);
  const FittedRegion fit = fitRegion(RegionType::kCylinder, Quantity::kVelocity, values);
  EXPECT_TRUE(fit.region.offset.xyz.isZero());
  EXPECT_GT(fit.region.z.lo, 0.1);  // along the velocity's direction, away from the origin
  EXPECT_LE(fit.volume, known.volume() * (1 + kVolumeSlack));
  expectEncloses(fit, Quantity::kVelocity, values);
}

// ---- cones -----------------------------------------------------------------------------------

TEST(RegionFitTest, DirectionConeEnclosesACap) {
  Rng rng(6);
  for (int trial = 0; trial < 5; ++trial) {
    const constraints::DirectionConeRegion known({0, degToRad(25)});
    const Points values = samples(known, randomFrame(rng), 300, rng, false);
    const FittedRegion fit = fitRegion(RegionType::kCone, Quantity::kAxisZ, values);
    SCOPED_TRACE(::testing::Message() << "trial " << trial);
    EXPECT_EQ(fit.region.half_angle_deg.lo, 0);
    EXPECT_LE(fit.region.half_angle_deg.hi, 25 + 1e-9);
    EXPECT_TRUE(fit.region.offset.xyz.isZero());
    EXPECT_LE(fit.volume, known.volume() * (1 + kVolumeSlack));
    expectEncloses(fit, Quantity::kAxisZ, values);
  }
}

TEST(RegionFitTest, DirectionConeKeepsARing) {
  Rng rng(7);
  const constraints::DirectionConeRegion ring({degToRad(40), degToRad(50)});
  const Points values = samples(ring, randomFrame(rng), 400, rng, false);
  const FittedRegion fit = fitRegion(RegionType::kCone, Quantity::kAxisX, values);
  EXPECT_GT(fit.region.half_angle_deg.lo, 35);
  EXPECT_LE(fit.volume, ring.volume() * (1 + kVolumeSlack));
  expectEncloses(fit, Quantity::kAxisX, values);
}

TEST(RegionFitTest, DirectionConeOfVelocitiesLeavesOutRest) {
  Points velocities{{0, 0, 0}, {0.1, 0, 1}, {0, 0.2, 2}, {-0.1, 0, 0.5}, {0, 0, 0}};
  const FittedRegion fit = fitRegion(RegionType::kCone, Quantity::kVelocity, velocities);
  EXPECT_EQ(fit.ignored, 2u);
  velocities.erase(velocities.begin());
  velocities.pop_back();
  expectEncloses(fit, Quantity::kVelocity, velocities);
  const FittedRegion rest =
      fitRegion(RegionType::kCone, Quantity::kVelocity, Points(3, Eigen::Vector3d::Zero()));
  EXPECT_EQ(rest.ignored, 3u);
  EXPECT_EQ(rest.region.half_angle_deg.hi, 180);
  EXPECT_NEAR(rest.volume, 4 * kPi, 1e-12);
}

TEST(RegionFitTest, PositionConeEnclosesACone) {
  Rng rng(8);
  for (int trial = 0; trial < 3; ++trial) {
    const constraints::ConeRegion known({0, degToRad(20)}, {0.1, 0.3});
    const Points values = samples(known, randomFrame(rng), 400, rng);
    const FittedRegion fit = fitRegion(RegionType::kCone, Quantity::kPosition, values);
    SCOPED_TRACE(::testing::Message() << "trial " << trial);
    EXPECT_GE(fit.region.z.lo, 0);
    EXPECT_LT(fit.region.half_angle_deg.hi, 90);
    EXPECT_LE(fit.volume, known.volume() * (1 + kVolumeSlack));
    expectEncloses(fit, Quantity::kPosition, values);
  }
}

// ---- boxes -----------------------------------------------------------------------------------

TEST(RegionFitTest, OrientedBoxBeatsTheAxisAlignedOne) {
  Rng rng(9);
  const constraints::BoxRegion known(Eigen::Vector3d(-0.2, -0.05, -0.01),
                                     Eigen::Vector3d(0.2, 0.05, 0.01));
  const Points values = samples(known, randomFrame(rng), 500, rng);
  const FittedRegion fit = fitRegion(RegionType::kBox, Quantity::kPosition, values);
  EXPECT_FALSE(fit.region.offset.rpy_deg.isZero());
  EXPECT_NEAR(fit.region.min[0], -fit.region.max[0], 1e-12);  // centred at its offset
  EXPECT_LE(fit.volume, known.volume() * 1.05);
  expectEncloses(fit, Quantity::kPosition, values);
}

TEST(RegionFitTest, AxisAlignedValuesKeepTheAxisAlignedBox) {
  const Points values{{0, 0, 0}, {1, 0, 0}, {0, 2, 0}, {0, 0, 3}, {1, 2, 3}};
  const FittedRegion fit = fitRegion(RegionType::kBox, Quantity::kPosition, values);
  EXPECT_TRUE(fit.region.offset.isIdentity());
  EXPECT_EQ(fit.region.min, (std::vector<double>{0, 0, 0}));
  EXPECT_EQ(fit.region.max, (std::vector<double>{1, 2, 3}));
  EXPECT_DOUBLE_EQ(fit.volume, 6);
  expectEncloses(fit, Quantity::kPosition, values);
}

/// A frame at `at`, turned by `deg` about x.
Eigen::Isometry3d turnedAboutX(double deg, const Eigen::Vector3d& at = Eigen::Vector3d::Zero()) {
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();
  frame.linear() = Eigen::AngleAxisd(degToRad(deg), Eigen::Vector3d::UnitX()).toRotationMatrix();
  frame.translation() = at;
  return frame;
}

TEST(RegionFitTest, TheRegionInTheFramesOwnAxesIsTakenWithinTheSlack) {
  // Values of regions turned 3 degrees from the frame's axes: the optimum follows them, but a
  // person meant the frame's axes (upright, a cup's axis), and those are near enough.
  Rng rng(21);
  const constraints::BoxRegion box(Eigen::Vector3d(-0.1, -0.1, -0.2),
                                   Eigen::Vector3d(0.1, 0.1, 0.2));
  const constraints::CylinderRegion cylinder({0, 0.05}, {0, 0.3});
  const constraints::DirectionConeRegion cap({0, degToRad(20)});
  const Eigen::Isometry3d turned = turnedAboutX(3, Eigen::Vector3d(0.3, 0.1, 0.5));
  const struct {
    RegionType type;
    Quantity quantity;
    Points values;
  } cases[] = {{RegionType::kBox, Quantity::kPosition, samples(box, turned, 400, rng)},
               {RegionType::kCylinder, Quantity::kPosition, samples(cylinder, turned, 400, rng)},
               {RegionType::kCone, Quantity::kAxisZ, samples(cap, turned, 400, rng, false)}};
  for (const auto& c : cases) {
    SCOPED_TRACE(::testing::Message() << strategy::toString(c.type));
    RegionFitOptions strict;
    strict.axis_aligned_slack = 1;
    const FittedRegion optimum = fitRegion(c.type, c.quantity, c.values, strict);
    const FittedRegion aligned = fitRegion(c.type, c.quantity, c.values);
    EXPECT_NEAR(optimum.region.offset.rpy_deg.x(), 3, 1);
    EXPECT_TRUE(aligned.region.offset.rpy_deg.isZero());
    EXPECT_GT(aligned.volume, optimum.volume);
    EXPECT_LE(aligned.volume, RegionFitOptions{}.axis_aligned_slack * optimum.volume);
    expectEncloses(aligned, c.quantity, c.values);
  }
}

TEST(RegionFitTest, ForceBoxKeepsItsBoundsWithoutTranslation) {
  Rng rng(10);
  const constraints::BoxRegion known(Eigen::Vector3d(2, -0.5, 4), Eigen::Vector3d(3, 0.5, 9));
  const Points values = samples(known, randomFrame(rng), 300, rng, false);
  const FittedRegion fit = fitRegion(RegionType::kBox, Quantity::kForce, values);
  EXPECT_TRUE(fit.region.offset.xyz.isZero());
  EXPECT_LE(fit.volume, known.volume() * 1.05);
  expectEncloses(fit, Quantity::kForce, values);
}

TEST(RegionFitTest, JointBoxIsPerJoint) {
  const std::vector<Eigen::VectorXd> joints{Eigen::VectorXd::LinSpaced(7, 0, 0.6),
                                            Eigen::VectorXd::LinSpaced(7, -0.1, 0.5),
                                            Eigen::VectorXd::LinSpaced(7, 0.2, 0.3)};
  const FittedRegion fit = fitRegion(RegionType::kBox, Quantity::kJoints, joints);
  ASSERT_EQ(fit.region.min.size(), 7u);
  EXPECT_FALSE(fit.region.box_in_degrees);
  EXPECT_DOUBLE_EQ(fit.region.min[0], -0.1);
  EXPECT_DOUBLE_EQ(fit.region.max[6], 0.6);
  const auto region = constraints::makeRegion(specOf(fit.region), Quantity::kJoints, 7);
  for (const Eigen::VectorXd& q : joints) EXPECT_TRUE(region->contains(q));
  EXPECT_NEAR(fit.volume, region->volume(), 1e-15);
}

TEST(RegionFitTest, OrientationBoxTakesTheShortArcAcrossYaw180) {
  Rng rng(11);
  Points rpy;
  for (int i = 0; i < 100; ++i) {
    rpy.emplace_back(rng.uniform(-0.1, 0.1), rng.uniform(-0.2, 0.2),
                     wrapAngle(kPi + rng.uniform(-0.3, 0.3)));
  }
  const FittedRegion fit = fitRegion(RegionType::kBox, Quantity::kOrientation, rpy);
  EXPECT_TRUE(fit.region.box_in_degrees);
  EXPECT_LT(fit.region.max[2] - fit.region.min[2], radToDeg(0.6) + 1e-9);
  EXPECT_GT(fit.region.max[2], 180);  // [180 - a, 180 + b]: across the wrap
  expectEncloses(fit, Quantity::kOrientation, rpy);
}

// ---- options and misuse ----------------------------------------------------------------------

TEST(RegionFitTest, PaddingWidensEveryBound) {
  Rng rng(12);
  const constraints::CylinderRegion known({0.02, 0.05}, {0, 0.1});
  const Points values = samples(known, randomFrame(rng), 200, rng);
  RegionFitOptions padded;
  padded.padding = 0.001;
  padded.angle_padding_deg = 1;
  const FittedRegion sphere = fitRegion(RegionType::kSphere, Quantity::kPosition, values);
  const FittedRegion wider = fitRegion(RegionType::kSphere, Quantity::kPosition, values, padded);
  EXPECT_NEAR(wider.region.radius.hi, sphere.region.radius.hi + 0.001, 1e-12);
  const Points directions = samples(constraints::DirectionConeRegion({0, 0.3}),
                                    Eigen::Isometry3d::Identity(), 100, rng, false);
  const FittedRegion cone = fitRegion(RegionType::kCone, Quantity::kAxisZ, directions);
  const FittedRegion wide = fitRegion(RegionType::kCone, Quantity::kAxisZ, directions, padded);
  EXPECT_NEAR(wide.region.half_angle_deg.hi, cone.region.half_angle_deg.hi + 1, 1e-3);
  const FittedRegion box = fitRegion(RegionType::kBox, Quantity::kPosition, values, padded);
  expectEncloses(box, Quantity::kPosition, values);
}

TEST(RegionFitTest, SameInputSameRegion) {
  Rng rng(13);
  const constraints::CylinderRegion known({0, 0.05}, {0, 0.3});
  const Points values = samples(known, randomFrame(rng), 200, rng);
  for (const RegionType type :
       {RegionType::kBox, RegionType::kSphere, RegionType::kCylinder, RegionType::kCone}) {
    const FittedRegion a = fitRegion(type, Quantity::kPosition, values);
    const FittedRegion b = fitRegion(type, Quantity::kPosition, values);
    EXPECT_EQ(a.region.offset.xyz, b.region.offset.xyz);
    EXPECT_EQ(a.region.offset.rpy_deg, b.region.offset.rpy_deg);
    EXPECT_EQ(a.volume, b.volume);
    EXPECT_EQ(a.evaluations, b.evaluations);
  }
}

TEST(RegionFitTest, OneValueGivesAPointRegion) {
  const Points one{{0.5, -0.2, 1.0}};
  const FittedRegion fit = fitRegion(RegionType::kSphere, Quantity::kPosition, one);
  EXPECT_EQ(fit.region.offset.xyz, one[0]);
  EXPECT_EQ(fit.region.radius.hi, 0);
  EXPECT_EQ(fit.volume, 0);
  expectEncloses(fit, Quantity::kPosition, one);
  expectEncloses(fitRegion(RegionType::kCylinder, Quantity::kPosition, one), Quantity::kPosition,
                 one);
  expectEncloses(fitRegion(RegionType::kCone, Quantity::kPosition, one), Quantity::kPosition, one);
}

TEST(RegionFitTest, CancelledFitStillEncloses) {
  Rng rng(14);
  const Points values = samples(constraints::SphereRegion({0, 0.1}), randomFrame(rng), 50, rng);
  const std::atomic<bool> cancel{true};
  const FittedRegion fit = fitRegion(RegionType::kCylinder, Quantity::kPosition, values, {},
                                     Termination().withCancelFlag(&cancel));
  EXPECT_EQ(fit.stop, StopReason::kCancelled);
  expectEncloses(fit, Quantity::kPosition, values);
}

TEST(RegionFitTest, RefusesMisuse) {
  const Points values{{0, 0, 1}};
  EXPECT_THROW(fitRegion(RegionType::kSphere, Quantity::kPosition, Points()), UsageError);
  EXPECT_THROW(fitRegion(RegionType::kCone, Quantity::kOrientation, values), UsageError);
  EXPECT_THROW(fitRegion(RegionType::kSphere, Quantity::kJoints, values), UsageError);
  RegionFitOptions negative;
  negative.padding = -1;
  EXPECT_THROW(fitRegion(RegionType::kBox, Quantity::kPosition, values, negative), UsageError);
  const std::vector<Eigen::VectorXd> short_values{Eigen::VectorXd::Zero(2)};
  EXPECT_THROW(fitRegion(RegionType::kBox, Quantity::kPosition, short_values), UsageError);
  const Points nan{{0, std::nan(""), 0}};
  EXPECT_THROW(fitRegion(RegionType::kBox, Quantity::kPosition, nan), UsageError);
}

}  // namespace
}  // namespace stratagem::learning
