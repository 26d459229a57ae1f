#include "stratagem/learning/keyframe_features.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <string>

#include "stratagem/core/error.h"

namespace stratagem::learning {
namespace {

constexpr double kDt = 0.01;

/// Cup moves along x at 0.5 m/s for 1 s, pauses 1 s, moves on for 1 s (times 0 ... 3 s).
Demonstration moveStopMove() {
  Demonstration demo;
  demo.name = "move_stop_move";
  for (int i = 0; i <= 300; ++i) {
    const double t = i * kDt;
    const double x = 0.5 * (std::min(t, 1.0) + std::max(t - 2.0, 0.0));
    demo.times.push_back(t);
    demo.poses["Cup"].push_back({Eigen::Vector3d(x, 0, 0), Eigen::Quaterniond::Identity()});
  }
  return demo;
}

/// The column of `name` in `features`.
Eigen::Index column(const KeyframeFeatures& features, const std::string& name) {
  const auto it = std::find(features.names.begin(), features.names.end(), name);
  EXPECT_NE(it, features.names.end()) << name;
  return it - features.names.begin();
}

/// The feature `name` at the sample nearest time t.
double at(const KeyframeFeatures& features, const std::string& name, double t) {
  return features.values(std::lround(t / kDt), column(features, name));
}

TEST(KeyframeFeaturesTest, NamesEveryBaseFeatureInEveryContextSlice) {
  KeyframeFeatureOptions options;
  options.context = 2;
  const std::vector<std::string> names = keyframeFeatureNames(options);
  ASSERT_EQ(names.size(), 5 * keyframeBaseFeatureNames().size());
  EXPECT_EQ(names.front(), "min_speed@-2");
  EXPECT_EQ(names.back(), "pause@2");
  const KeyframeFeatures features = keyframeFeatures(moveStopMove(), options);
  EXPECT_EQ(features.names, names);
  EXPECT_EQ(features.values.rows(), 301);
  EXPECT_EQ(features.values.cols(), static_cast<Eigen::Index>(names.size()));
}

TEST(KeyframeFeaturesTest, SpeedDropsAndPauseRisesWhileTheObjectStands) {
  const KeyframeFeatures features = keyframeFeatures(moveStopMove());
  EXPECT_NEAR(at(features, "min_speed@0", 0.5), 1.0, 1e-9);
  EXPECT_NEAR(at(features, "min_speed@0", 1.5), 0.0, 1e-9);
  EXPECT_NEAR(at(features, "min_speed@0", 1.05), 0.25, 1e-9);  // half the window moves
  EXPECT_EQ(at(features, "pause@0", 1.5), 1.0);
  EXPECT_EQ(at(features, "pause@0", 0.5), 0.0);
  EXPECT_EQ(at(features, "local_min@0", 1.5), 1.0);
  EXPECT_EQ(at(features, "min_angular_speed@0", 1.5), 0.0);  // no entity rotates
  EXPECT_EQ(at(features, "aperture_speed@0", 1.5), 0.0);     // no hands
  EXPECT_EQ(at(features, "force_change@0", 1.5), 0.0);       // no sensors
}

TEST(KeyframeFeaturesTest, ContextSlicesAreTheBaseFeaturesAtShiftedTimes) {
  const KeyframeFeatures features = keyframeFeatures(moveStopMove());
  for (const double t : {0.5, 0.95, 1.0, 1.7, 2.05}) {
    EXPECT_NEAR(at(features, "min_speed@1", t), at(features, "min_speed@0", t + 0.1), 1e-9) << t;
    EXPECT_NEAR(at(features, "min_speed@-3", t), at(features, "min_speed@0", t - 0.3), 1e-9) << t;
  }
  // Clamped at the ends of the demonstration.
  EXPECT_NEAR(at(features, "min_speed@-2", 0.0), at(features, "min_speed@0", 0.0), 1e-12);
}

TEST(KeyframeFeaturesTest, ApertureAndForceChangesPeakWhereTheyHappen) {
  Demonstration demo = moveStopMove();
  for (const double t : demo.times) {
    const double closing = std::clamp((t - 1.4) / 0.2, 0.0, 1.0);  // fingers close 1.4 - 1.6 s
    Eigen::VectorXd joints(2);
    joints << 0.8 - 0.6 * closing, 0.8 - 0.6 * closing;
    demo.joints["G1"].push_back(joints);
    demo.forces["F1"].push_back(Eigen::Vector3d(0, 0, 5.0 * closing));
  }
  const KeyframeFeatures features = keyframeFeatures(demo);
  EXPECT_NEAR(at(features, "aperture_speed@0", 1.5), 1.0, 1e-9);
  EXPECT_NEAR(at(features, "aperture_speed@0", 0.5), 0.0, 1e-9);
  EXPECT_NEAR(at(features, "force_change@0", 1.5), 1.0, 1e-9);
  EXPECT_NEAR(at(features, "force_change@0", 2.5), 0.0, 1e-9);
}

TEST(KeyframeFeaturesTest, AngularSpeedFollowsTheRotation) {
  Demonstration demo = moveStopMove();
  for (std::size_t i = 0; i < demo.times.size(); ++i) {
    const double angle = 0.5 * std::min(demo.times[i], 1.0);  // 0.5 rad/s until 1 s
    demo.poses["Cup"][i].orientation = Eigen::AngleAxisd(angle, Eigen::Vector3d::UnitZ());
  }
  const KeyframeFeatures features = keyframeFeatures(demo);
  EXPECT_NEAR(at(features, "min_angular_speed@0", 0.5), 1.0, 1e-6);
  EXPECT_NEAR(at(features, "min_angular_speed@0", 2.5), 0.0, 1e-9);
}

TEST(KeyframeFeaturesTest, RefusesBadOptionsAndDemonstrations) {
  KeyframeFeatureOptions options;
  options.half_window_seconds = 0;
  EXPECT_THROW(keyframeFeatures(moveStopMove(), options), UsageError);
  options = {};
  options.context = -1;
  EXPECT_THROW(keyframeFeatureNames(options), UsageError);
  Demonstration demo = moveStopMove();
  demo.poses["Cup"].pop_back();
  EXPECT_THROW(keyframeFeatures(demo), UsageError);
  demo.times.resize(1);
  EXPECT_THROW(keyframeFeatures(demo), UsageError);
}

}  // namespace
}  // namespace stratagem::learning
