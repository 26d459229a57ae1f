// Region::margin on values whose distance to the boundary is known by hand.
#include <gtest/gtest.h>

#include <cmath>

#include "stratagem/constraints/angle_box_region.h"
#include "stratagem/constraints/box_region.h"
#include "stratagem/constraints/cone_region.h"
#include "stratagem/constraints/cylinder_region.h"
#include "stratagem/constraints/direction_cone_region.h"
#include "stratagem/constraints/sphere_region.h"
#include "stratagem/core/pose.h"

namespace stratagem::constraints {
namespace {

constexpr double kInf = infinityOf<double>();

TEST(RegionMarginTest, BoxToTheNearestFaceInsideAndMinusTheDistanceOutside) {
  const BoxRegion box(Eigen::Vector3d(0, 0, 0), Eigen::Vector3d(1, 2, 3));
  EXPECT_DOUBLE_EQ(box.margin(Eigen::Vector3d(0.5, 1, 1.5)), 0.5);
  EXPECT_DOUBLE_EQ(box.margin(Eigen::Vector3d(0.9, 1, 1.5)), 0.1);
  EXPECT_NEAR(box.margin(Eigen::Vector3d(1.3, 2.4, 1)), -0.5, 1e-12);  // a corner 0.3, 0.4 away
  const BoxRegion half(Eigen::Vector3d(-kInf, -kInf, 0), Eigen::Vector3d(kInf, kInf, kInf));
  EXPECT_DOUBLE_EQ(half.margin(Eigen::Vector3d(5, -7, 0.25)), 0.25);
  const BoxRegion all(Eigen::Vector3d::Constant(-kInf), Eigen::Vector3d::Constant(kInf));
  EXPECT_EQ(all.margin(Eigen::Vector3d(1, 2, 3)), kInf);
}

TEST(RegionMarginTest, SphereShellToEitherRadius) {
  const SphereRegion shell({0.1, 0.5});
  EXPECT_NEAR(shell.margin(Eigen::Vector3d(0, 0.2, 0)), 0.1, 1e-12);
  EXPECT_NEAR(shell.margin(Eigen::Vector3d(0.4, 0, 0)), 0.1, 1e-12);
  EXPECT_NEAR(shell.margin(Eigen::Vector3d(0, 0, 0.7)), -0.2, 1e-12);
  EXPECT_NEAR(SphereRegion({0, 0.5}).margin(Eigen::Vector3d::Zero()), 0.5, 1e-12);
}

TEST(RegionMarginTest, CylinderToTheMantleOrACap) {
  const CylinderRegion cylinder({0, 0.04}, {0.0, 0.2});
  EXPECT_NEAR(cylinder.margin(Eigen::Vector3d(0.01, 0, 0.1)), 0.03, 1e-12);
  EXPECT_NEAR(cylinder.margin(Eigen::Vector3d(0, 0, 0.19)), 0.01, 1e-12);
  EXPECT_NEAR(cylinder.margin(Eigen::Vector3d(0.05, 0, 0.1)), -0.01, 1e-12);
}

TEST(RegionMarginTest, DirectionConeInRadians) {
  const DirectionConeRegion cone({0, degToRad(30)});
  EXPECT_NEAR(cone.margin(Eigen::Vector3d(0, 0, 2)), degToRad(30), 1e-12);
  const Eigen::Vector3d tilted(std::sin(degToRad(20)), 0, std::cos(degToRad(20)));
  EXPECT_NEAR(cone.margin(tilted), degToRad(10), 1e-12);
  const Eigen::Vector3d out(std::sin(degToRad(40)), 0, std::cos(degToRad(40)));
  EXPECT_NEAR(cone.margin(out), -degToRad(10), 1e-12);
}

TEST(RegionMarginTest, SolidConeToItsMantleAndTop) {
  const ConeRegion cone({0, degToRad(45)}, {0, 1});
  // on the axis at height 0.5: the mantle is 0.5 sin 45 away, the top 0.5
  EXPECT_NEAR(cone.margin(Eigen::Vector3d(0, 0, 0.5)), 0.5 * std::sin(degToRad(45)), 1e-12);
  EXPECT_NEAR(cone.margin(Eigen::Vector3d(0, 0, 0.9)), 0.1, 1e-12);
  EXPECT_NEAR(cone.margin(Eigen::Vector3d::Zero()), 0, 1e-12);  // the apex is on the boundary
}

TEST(RegionMarginTest, AngleBoxAcrossTheWrap) {
  const AngleBoxRegion box(Eigen::Vector3d(degToRad(170), -1, -1),
                           Eigen::Vector3d(degToRad(190), 1, 1));
  EXPECT_NEAR(box.margin(Eigen::Vector3d(-kPi + degToRad(5), 0, 0)), degToRad(5), 1e-12);
  EXPECT_NEAR(box.margin(Eigen::Vector3d(kPi, 0.5, 0)), degToRad(10), 1e-12);  // mid-arc
}

}  // namespace
}  // namespace stratagem::constraints
