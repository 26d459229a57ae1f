#include "stratagem/validation/trajectory.h"

#include "stratagem/core/error.h"
#include "validation_fixture.h"

namespace stratagem::test {
namespace {

using TrajectoryTest = ValidationFixture;

/// The key of the InputError that parsing `json` throws ("" when none is thrown).
std::string errorKey(const nlohmann::json& json, const robot::RobotModel& robot,
                     std::string* problem = nullptr) {
  try {
    validation::parseTrajectory(json.dump(), "t.json", robot);
  } catch (const InputError& e) {
    if (problem) *problem = e.problem();
    EXPECT_EQ(e.where().file, "t.json");
    return e.key();
  }
  return "";
}

TEST_F(TrajectoryTest, RoundTripsThroughJson) {
  const auto parsed = validation::parseTrajectory(toJson(trajectory_).dump(), "t.json", robot_);
  ASSERT_EQ(parsed.points.size(), 5u);
  EXPECT_EQ(parsed.points[3].t, 3.0);
  EXPECT_TRUE(parsed.points[3].q.isApprox(start_));
  EXPECT_EQ(parsed.node_times.at("mid"), 2.0);
  EXPECT_EQ(parsed.strategy, "test");
}

TEST_F(TrajectoryTest, InterpolatesLinearlyAndClamps) {
  validation::Trajectory t;
  t.points = {{0.0, Eigen::Vector2d(0, 0), {}}, {2.0, Eigen::Vector2d(2, -4), {}}};
  EXPECT_TRUE(t.at(0.5).isApprox(Eigen::Vector2d(0.5, -1)));
  EXPECT_TRUE(t.at(-1).isApprox(Eigen::Vector2d(0, 0)));
  EXPECT_TRUE(t.at(3).isApprox(Eigen::Vector2d(2, -4)));
}

TEST_F(TrajectoryTest, RefusesBadFormatAndJson) {
  auto json = toJson(trajectory_);
  json["format"] = "stratagem.trajectory/2";
  EXPECT_EQ(errorKey(json, robot_), "format");
  json.erase("format");
  EXPECT_EQ(errorKey(json, robot_), "format");
  EXPECT_THROW(validation::parseTrajectory("{\"format\": ", "t.json", robot_), InputError);
  EXPECT_THROW(validation::loadTrajectory("/nonexistent/t.json", robot_), InputError);
}

TEST_F(TrajectoryTest, NamesTheJointThatDiffers) {
  auto json = toJson(trajectory_);
  json["joint_names"][5] = "elbow";
  std::string problem;
  EXPECT_EQ(errorKey(json, robot_, &problem), "joint_names[5]");
  EXPECT_NE(problem.find("elbow"), std::string::npos);
  EXPECT_NE(problem.find("left_joint_6"), std::string::npos);
  json["joint_names"].erase(5);
  EXPECT_EQ(errorKey(json, robot_), "joint_names[5]");
}

TEST_F(TrajectoryTest, RefusesBadPoints) {
  auto json = toJson(trajectory_);
  json["points"][3]["t"] = 2.0;
  EXPECT_EQ(errorKey(json, robot_), "points[3].t");
  json = toJson(trajectory_);
  json["points"][1]["q"].erase(0);
  EXPECT_EQ(errorKey(json, robot_), "points[1].q");
  json = toJson(trajectory_);
  json["points"][2]["q"][4] = "x";
  EXPECT_EQ(errorKey(json, robot_), "points[2].q[4]");
  json = toJson(trajectory_);
  json["points"][0].erase("t");
  EXPECT_EQ(errorKey(json, robot_), "points[0].t");
  json["points"] = nlohmann::json::array();
  EXPECT_EQ(errorKey(json, robot_), "points");
}

TEST_F(TrajectoryTest, ReadsRecordedObjectPosesAndRefusesBadOnes) {
  auto json = toJson(trajectory_);
  json["points"][1]["objects"] = {
      {"Block", {{"xyz", {0.5, 0.1, 0.8}}, {"quat_wxyz", {0, 0, 0, 2}}}}};  // normalised on read
  const auto parsed = validation::parseTrajectory(json.dump(), "t.json", robot_);
  const Eigen::Isometry3d& block = parsed.points[1].objects.at("Block");
  EXPECT_TRUE(block.translation().isApprox(Eigen::Vector3d(0.5, 0.1, 0.8)));
  EXPECT_TRUE(
      block.linear().isApprox(Eigen::Matrix3d(Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitZ()))));
  EXPECT_TRUE(parsed.points[0].objects.empty());
  json["points"][1]["objects"]["Block"]["quat_wxyz"] = {0, 0, 0, 0};
  EXPECT_EQ(errorKey(json, robot_), "points[1].objects.Block.quat_wxyz");
  json["points"][1]["objects"]["Block"]["quat_wxyz"] = {1, 0, 0};
  EXPECT_EQ(errorKey(json, robot_), "points[1].objects.Block.quat_wxyz");
  json["points"][1]["objects"]["Block"]["quat_wxyz"] = {1, 0, 0, 0};
  json["points"][1]["objects"]["Block"]["xyz"] = {0, "a", 0};
  EXPECT_EQ(errorKey(json, robot_), "points[1].objects.Block.xyz[1]");
  json["points"][1]["objects"] = {1, 2};
  EXPECT_EQ(errorKey(json, robot_), "points[1].objects");
}

TEST_F(TrajectoryTest, RefusesNodeTimesThatAreNotNumbers) {
  auto json = toJson(trajectory_);
  json["node_times"]["mid"] = "soon";
  EXPECT_EQ(errorKey(json, robot_), "node_times.mid");
  json["node_times"] = nlohmann::json::array();
  EXPECT_EQ(errorKey(json, robot_), "node_times");
}

TEST_F(TrajectoryTest, RefusesANumberTooLargeForADouble) {
  // fuzz finding: nlohmann throws out_of_range (not parse_error) for -1e3081, and it escaped
  const auto file = std::filesystem::path(STRATAGEM_SOURCE_DIR) /
                    "tests/data/fuzz/trajectory/number_overflow.json";
  try {
    validation::loadTrajectory(file, robot_);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, file.string());
    EXPECT_NE(e.problem().find("invalid JSON"), std::string::npos) << e.what();
    EXPECT_NE(e.problem().find("number overflow"), std::string::npos) << e.what();
  }
}

TEST_F(TrajectoryTest, RefusesAnObjectBeyondTheWorkspaceBound) {
  auto json = toJson(trajectory_);
  json["points"][1]["objects"]["Block"] = {{"xyz", {0, 0, 1e300}}, {"quat_wxyz", {1, 0, 0, 0}}};
  std::string problem;
  EXPECT_EQ(errorKey(json, robot_, &problem), "points[1].objects.Block.xyz[2]");
  EXPECT_NE(problem.find("workspace bound (at most 1000 m"), std::string::npos) << problem;
}

}  // namespace
}  // namespace stratagem::test
