#include "stratagem/learning/region_growth.h"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "stratagem/core/error.h"
#include "stratagem/core/pose.h"

namespace stratagem::learning {
namespace {

using strategy::RegionType;

strategy::DomainConstraint constraint(Quantity quantity, strategy::Region region) {
  return {"Bottle.opening", quantity, std::move(region), {}};
}

strategy::Region box(std::vector<double> min, std::vector<double> max) {
  strategy::Region region;
  region.type = RegionType::kBox;
  region.min = std::move(min);
  region.max = std::move(max);
  return region;
}

strategy::Region cylinder() {
  strategy::Region region;
  region.type = RegionType::kCylinder;
  region.radius = {0.01, 0.03};
  region.z = {0.02, 0.3};
  return region;
}

TEST(RegionGrowthTest, MovesEachBoundByItsOwnGrowth) {
  const strategy::Region grown =
      inflated(box({0, 0, 0}, {1, 2, 3}), Quantity::kPosition, {0.1, 0.2, 0, 0, 0.5, 0});
  EXPECT_EQ(grown.min, (std::vector<double>{-0.1, 0, -0.5}));
  EXPECT_EQ(grown.max, (std::vector<double>{1.2, 2, 3}));
  const strategy::Region wider = inflated(cylinder(), Quantity::kPosition, {0.02, 0, 0.05, 0.01});
  EXPECT_DOUBLE_EQ(wider.radius.lo, 0.0);   // never below zero
  EXPECT_DOUBLE_EQ(wider.radius.hi, 0.03);  // the radius kept, the height grown
  EXPECT_DOUBLE_EQ(wider.z.lo, -0.03);
  EXPECT_DOUBLE_EQ(wider.z.hi, 0.31);
  strategy::Region cone;
  cone.type = RegionType::kCone;
  cone.half_angle_deg = {3, 170};
  const strategy::Region opened = inflated(cone, Quantity::kAxisZ, {15, 15});
  EXPECT_DOUBLE_EQ(opened.half_angle_deg.lo, 0.0);
  EXPECT_DOUBLE_EQ(opened.half_angle_deg.hi, 180.0);
  EXPECT_THROW(inflated(cone, Quantity::kAxisZ, {-1, 0}), UsageError);
  EXPECT_THROW(inflated(cone, Quantity::kAxisZ, {1}), UsageError);
  // A solid cone on positions has no growing bound.
  EXPECT_EQ(growingBounds(constraint(Quantity::kPosition, cone)), 0u);
}

TEST(RegionGrowthTest, GrowsAnAngleBoxInDegreesAcrossTheHalfTurn) {
  // A heading box [170, 190] degrees written as [170, 190]: a yaw of -175 degrees lies 5
  // degrees past 180, inside; one of -165 lies 5 degrees past its max. Grown by 200 degrees of
  // roll, the roll is free; the pitch stays within [-90, 90].
  strategy::Region angles = box({-2, -2, 170}, {2, 2, 190});
  angles.box_in_degrees = true;
  const auto c = constraint(Quantity::kOrientation, angles);
  ASSERT_EQ(growingBounds(c), 6u);
  const std::vector<double> at =
      boundCoordinates(c, Eigen::Vector3d(degToRad(1), degToRad(-3), degToRad(-165)));
  ASSERT_EQ(at.size(), 6u);
  EXPECT_NEAR(at[1], 1, 1e-9);    // roll 1 degree
  EXPECT_NEAR(at[2], 3, 1e-9);    // pitch -3: past its min of -2
  EXPECT_NEAR(at[5], 195, 1e-9);  // yaw -165 on the box's side: 195, past 190
  const strategy::Region grown =
      inflated(angles, Quantity::kOrientation, {200, 200, 100, 100, 1, 1});
  EXPECT_EQ(grown.min[0], -180);
  EXPECT_EQ(grown.max[0], 180);
  EXPECT_EQ(grown.min[1], -90);
  EXPECT_EQ(grown.max[1], 90);
  EXPECT_DOUBLE_EQ(grown.min[2], 169);
  EXPECT_DOUBLE_EQ(grown.max[2], 191);
}

TEST(RegionGrowthTest, PlacesValuesAgainstEachBound) {
  const auto c = constraint(Quantity::kPosition, cylinder());
  // 5 cm off the axis, 31 cm up: past r_out (0.05 > 0.03) and z_max (0.31 > 0.3).
  const std::vector<double> at = boundCoordinates(c, Eigen::Vector3d(0.03, 0.04, 0.31));
  ASSERT_EQ(at.size(), 4u);
  EXPECT_NEAR(at[0], -0.05, 1e-12);
  EXPECT_NEAR(at[1], 0.05, 1e-12);
  EXPECT_NEAR(at[2], -0.31, 1e-12);
  EXPECT_NEAR(at[3], 0.31, 1e-12);
  EXPECT_EQ(boundLimits(c), (std::vector<double>{-0.01, 0.03, -0.02, 0.3}));
  // The region's offset counts: the same value seen from an offset 0.1 m up.
  strategy::DomainConstraint raised = c;
  raised.region.offset = Pose{Eigen::Vector3d(0, 0, 0.1), Eigen::Vector3d::Zero()};
  EXPECT_NEAR(boundCoordinates(raised, Eigen::Vector3d(0.02, 0, 0.1))[3], 0.0, 1e-12);
  strategy::Region cone;
  cone.type = RegionType::kCone;
  cone.half_angle_deg = {0, 10};
  const double tilt = degToRad(25);
  EXPECT_NEAR(boundCoordinates(constraint(Quantity::kAxisZ, cone),
                               Eigen::Vector3d(std::sin(tilt), 0, std::cos(tilt)))[1],
              25.0, 1e-9);
  EXPECT_THROW(boundCoordinates(c, Eigen::Vector2d(0, 0)), UsageError);
}

TEST(RegionGrowthTest, GrowsByHowFarEachDemonstrationPassesTheOthers) {
  const auto c = constraint(Quantity::kPosition, box({0, 0, 0}, {1, 1, 1}));
  const auto at = [](double x) { return Eigen::VectorXd(Eigen::Vector3d(x, 0, 0)); };
  // x reaches 1.0, 1.2 and 1.5 in three demonstrations; left out, the last passes the others'
  // 1.2 by 0.3, the second none (1.5 is higher), the first none: the mean is 0.1.
  const std::vector<std::vector<Eigen::VectorXd>> demos{
      {at(0.5), at(1.0)}, {at(0.6), at(1.2)}, {at(0.55), at(1.5)}};
  const std::vector<double> growth = leaveOneOutGrowth(c, demos, 1.0);
  ASSERT_EQ(growth.size(), 6u);
  EXPECT_NEAR(growth[1], 0.1, 1e-12);  // max x
  // min x: 0.5, 0.6, 0.55; the first passes the others' lowest (0.55) by 0.05.
  EXPECT_NEAR(growth[0], 0.05 / 3, 1e-12);
  EXPECT_EQ(growth[2], 0.0);  // y never varies
  // The share: of 20 values, one far out is left to the rest.
  std::vector<Eigen::VectorXd> many;
  for (int i = 0; i < 19; ++i) many.push_back(at(1.0));
  many.push_back(at(3.0));
  const std::vector<std::vector<Eigen::VectorXd>> two{many, {at(1.0)}};
  EXPECT_NEAR(leaveOneOutGrowth(c, two, 1.0)[1], 1.0, 1e-12);  // (2 + 0) / 2
  EXPECT_EQ(leaveOneOutGrowth(c, two, 0.95)[1], 0.0);
  EXPECT_THROW(leaveOneOutGrowth(c, {many}, 1.0), UsageError);
  EXPECT_THROW(leaveOneOutGrowth(c, {many, {}}, 1.0), UsageError);
  EXPECT_THROW(leaveOneOutGrowth(c, two, 0.0), UsageError);
}

TEST(RegionGrowthTest, MeasuresVolumesAsTheConstraintsModuleDoes) {
  EXPECT_NEAR(regionVolume(constraint(Quantity::kPosition, box({0, 0, 0}, {1, 2, 3}))), 6.0, 1e-12);
  strategy::Region cone;
  cone.type = RegionType::kCone;
  cone.half_angle_deg = {0, 90};
  EXPECT_NEAR(regionVolume(constraint(Quantity::kAxisZ, cone)), 2 * kPi, 1e-9);
}

}  // namespace
}  // namespace stratagem::learning
