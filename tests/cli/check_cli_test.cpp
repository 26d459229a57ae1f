// `stratagem check` end to end: a trajectory at the kitchen's start configuration, standing
// still or moving one joint.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test.h"

namespace stratagem::test {
namespace {

using Json = nlohmann::json;

const std::string kData = std::string(STRATAGEM_SOURCE_DIR) + "/data/";

/// A strategy for the bimanual robot in the kitchen: start -> end in [1, 10] s, the Cup upright;
/// `moving` is the arc's `moving:` list as YAML, none when empty.
std::string strategyYaml(const std::string& moving = "") {
  return "strategy: upright\nrobot: " + kData + "robots/bimanual_lwr.yaml\nscene: " + kData +
         "scenes/kitchen.yaml\nnodes:\n  - id: start\n  - id: end\n    time: [0, 5]\n"
         "arcs:\n  - from: start\n    to: end\n    duration: [1, 10]\n" +
         (moving.empty() ? "" : "    moving: " + moving + "\n") +
         "    constraints:\n"
         "      - {object: Cup, quantity: axis_z, region: {type: cone, frame: world, "
         "half_angle_deg: [0, 10]}}\n";
}

/// A trajectory standing still at the start configuration from 0 to `end_s` seconds.
Json stationary(double end_s) {
  const RunResult start =
      runStratagem("robot check '" + kData + "robots/bimanual_lwr.yaml' --scene '" + kData +
                   "scenes/kitchen.yaml' --json");
  EXPECT_EQ(start.exit_code, 0) << start.err;
  const Json report = Json::parse(start.out);
  return {{"format", "stratagem.trajectory/1"},
          {"joint_names", report.at("joint_names")},
          {"points", {{{"t", 0.0}, {"q", report.at("q")}}, {{"t", end_s}, {"q", report.at("q")}}}},
          {"node_times", {{"start", 0.0}, {"end", end_s}}}};
}

/// `trajectory` with a point inserted before its last one: at `t_s`, joint `index` (a
/// configuration index) `delta` radians away from the first point.
Json withPoint(Json trajectory, double t_s, int index, double delta) {
  Json q = trajectory["points"][0]["q"];
  q[index] = q[index].get<double>() + delta;
  auto& points = trajectory["points"];
  points.insert(points.end() - 1, Json{{"t", t_s}, {"q", q}});
  return trajectory;
}

class CheckCliTest : public ::testing::Test {
 protected:
  /// Runs `stratagem check` on the strategy (with `moving`, see strategyYaml) and this
  /// trajectory.
  RunResult check(const Json& trajectory, const std::string& extra = "",
                  const std::string& moving = "") {
    const auto strategy = dir_.write("upright.yaml", strategyYaml(moving));
    const auto file = dir_.write("t.trajectory.json", trajectory.dump());
    return runStratagem("check '" + strategy.string() + "' '" + file.string() + "' " + extra);
  }

  TempDir dir_;
};

TEST_F(CheckCliTest, StationaryTrajectoryIsValid) {
  const RunResult run = check(stationary(2.0), "--json");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const Json report = Json::parse(run.out);
  EXPECT_TRUE(report.at("valid").get<bool>());
  EXPECT_TRUE(report.at("violation").is_null());
  EXPECT_GE(report.at("samples").get<int>(), 2);
  EXPECT_TRUE(report.at("skipped").empty());
  const RunResult text = check(stationary(2.0));
  EXPECT_EQ(text.exit_code, 0);
  EXPECT_NE(text.out.find("valid"), std::string::npos);
}

TEST_F(CheckCliTest, MarginsGiveEachConstraintsClosestApproach) {
  const Json tilting = withPoint(stationary(2.0), 1.0, 20, 0.05);  // the right shoulder
  const RunResult run = check(tilting, "--json --margins");
  ASSERT_EQ(run.exit_code, 0) << run.err << run.out;
  const Json margins = Json::parse(run.out).at("margins");
  ASSERT_EQ(margins.size(), 1u);
  EXPECT_EQ(margins[0].at("where"), "arc start -> end");
  const double min = margins[0].at("min").get<double>();
  EXPECT_GT(min, 0);
  EXPECT_LT(min, 10 * 3.141592653589793 / 180);
  EXPECT_GE(margins[0].at("at").get<double>(), 0);
  EXPECT_LE(margins[0].at("at").get<double>(), 2);
  EXPECT_GT(margins[0].at("samples").get<int>(), 2);
  const RunResult text = check(tilting, "--margins");
  EXPECT_NE(text.out.find("smallest margin"), std::string::npos) << text.out;
  EXPECT_NE(text.out.find("arc start -> end"), std::string::npos) << text.out;
  EXPECT_FALSE(Json::parse(check(tilting, "--json").out).contains("margins"));
}

TEST_F(CheckCliTest, NodeOutsideItsWindowExitsOne) {
  const RunResult run = check(stationary(6.0), "--json");
  ASSERT_EQ(run.exit_code, 1) << run.err;
  const Json violation = Json::parse(run.out).at("violation");
  EXPECT_EQ(violation.at("kind"), "window");
  EXPECT_EQ(violation.at("where"), "node end");
  EXPECT_NEAR(violation.at("amount").get<double>(), 1.0, 1e-12);
  const RunResult text = check(stationary(6.0));
  EXPECT_EQ(text.exit_code, 1);
  EXPECT_NE(text.out.find("invalid at t = 6 s: node end"), std::string::npos) << text.out;
}

TEST_F(CheckCliTest, JointOutsideTheMovingGroupsMustHoldStill) {
  const Json drifting = withPoint(stationary(2.0), 1.0, 0, 0.01);  // left_joint_1, in H1
  EXPECT_EQ(check(drifting, "--json", "[H1]").exit_code, 0);
  const RunResult run = check(drifting, "--json", "[H2, G1]");
  ASSERT_EQ(run.exit_code, 1) << run.err;
  const Json violation = Json::parse(run.out).at("violation");
  EXPECT_EQ(violation.at("kind"), "held_still");
  EXPECT_EQ(violation.at("where"), "arc start -> end");
  EXPECT_EQ(violation.at("what"), "joint left_joint_1 held still");
  EXPECT_GT(violation.at("time").get<double>(), 0.0);
  EXPECT_LE(violation.at("time").get<double>(), 1.0);
  const RunResult text = check(drifting, "", "[H2, G1]");
  EXPECT_NE(text.out.find(": arc start -> end: joint left_joint_1 held still (by "),
            std::string::npos)
      << text.out;
}

TEST_F(CheckCliTest, TooFastSegmentExitsOne) {
  // left_joint_5 (limit about 3.56 rad/s): out by 0.1 rad in 1 s, back in 0.01 s
  const Json fast = withPoint(withPoint(stationary(2.0), 1.0, 4, 0.1), 1.01, 4, 0.0);
  const RunResult run = check(fast, "--json");
  ASSERT_EQ(run.exit_code, 1) << run.err;
  const Json violation = Json::parse(run.out).at("violation");
  EXPECT_EQ(violation.at("kind"), "velocity_limit");
  EXPECT_EQ(violation.at("time").get<double>(), 1.0);
  EXPECT_EQ(violation.at("what"), "velocity limit of left_joint_5");
  EXPECT_GT(violation.at("amount").get<double>(), 5.0);
  const RunResult text = check(fast);
  EXPECT_NE(text.out.find("invalid at t = 1 s: velocity limit of left_joint_5 (by "),
            std::string::npos)
      << text.out;
}

TEST_F(CheckCliTest, UnknownMovingGroupExitsTwo) {
  const RunResult run = check(stationary(2.0), "", "[H1, H7]");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("upright.yaml"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("key 'moving', value 'H7'"), std::string::npos) << run.err;
}

TEST_F(CheckCliTest, BadInputExitsTwo) {
  Json trajectory = stationary(2.0);
  trajectory["points"][1]["t"] = 0.0;
  const RunResult run = check(trajectory);
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("points[1].t"), std::string::npos) << run.err;
  trajectory = stationary(2.0);
  trajectory["node_times"].erase("end");
  EXPECT_EQ(check(trajectory).exit_code, 2);
  EXPECT_EQ(
      runStratagem("check '" + kData + "strategies/pour_in.yaml' /nonexistent.json").exit_code, 2);
}

}  // namespace
}  // namespace stratagem::test
