// Execution files read back: what they hold, and each malformed file refused with its key.
#include "stratagem/viewer/execution_record.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "stratagem/core/error.h"
#include "temp_dir.h"

namespace stratagem::viewer {
namespace {

using Json = nlohmann::json;

const std::string kSource = STRATAGEM_SOURCE_DIR;
const std::string kExecution = kSource + "/tests/data/viewer/force_grasp.execution.json";

const robot::RobotModel& arm() {
  static const robot::RobotModel model =
      robot::RobotModel::load(kSource + "/data/robots/arm6_ft_hand.yaml");
  return model;
}

TEST(ExecutionRecordTest, ReadsWhatTheExecutorWrote) {
  const ExecutionRecord record = loadExecution(kExecution, arm());
  EXPECT_EQ(record.strategy, "force_grasp");
  ASSERT_EQ(record.samples.size(), 12u);
  EXPECT_EQ(record.samples[0].point.q.size(), arm().dof());
  EXPECT_TRUE(record.samples[0].sensors.contains("F1"));
  EXPECT_TRUE(record.success);
  EXPECT_EQ(record.reached, "end");
  ASSERT_FALSE(record.events.empty());
  EXPECT_EQ(record.events.front()["kind"], "node");
  const validation::Trajectory motion = executedTrajectory(record, arm().name());
  EXPECT_EQ(motion.points.size(), record.samples.size());
  EXPECT_EQ(motion.node_times, record.node_times);
}

/// The key of the InputError that parsing `json` raises ("" when none is raised).
std::string refusedKey(const Json& json) {
  try {
    parseExecution(json.dump(), "x.execution.json", arm());
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "x.execution.json");
    return e.key();
  }
  return "";
}

TEST(ExecutionRecordTest, RefusesMalformedFilesNamingTheKey) {
  const Json good = Json::parse(test::readFile(kExecution));
  EXPECT_EQ(refusedKey(good), "");
  const auto with = [&](const std::function<void(Json&)>& change) {
    Json json = good;
    change(json);
    return refusedKey(json);
  };
  EXPECT_EQ(with([](Json& j) { j["format"] = "stratagem.trajectory/1"; }), "format");
  EXPECT_EQ(with([](Json& j) { j["samples"][1]["t"] = j["samples"][0]["t"]; }), "samples[1].t");
  EXPECT_EQ(with([](Json& j) { j["samples"][0]["q"].erase(0); }), "samples[0].q");
  EXPECT_EQ(with([](Json& j) { j["samples"][2]["q"][1] = "x"; }), "samples[2].q[1]");
  EXPECT_EQ(with([](Json& j) {
              j["samples"][0]["sensors"]["F1"]["force"] = {1, 2};
            }),
            "samples[0].sensors.F1.force");
  EXPECT_EQ(with([](Json& j) { j["samples"][0]["objects"]["Block"]["xyz"][2] = 1e308; }),
            "samples[0].objects.Block.xyz[2]");
  EXPECT_EQ(with([](Json& j) { j["samples"] = Json::array(); }), "samples");
  EXPECT_EQ(with([](Json& j) { j["events"][1]["t"] = -1; }), "events[1].t");
  EXPECT_EQ(with([](Json& j) { j["events"][0].erase("kind"); }), "events[0].kind");
  EXPECT_EQ(with([](Json& j) { j.erase("outcome"); }), "outcome");
  EXPECT_EQ(with([](Json& j) { j["joint_names"][0] = "elbow"; }), "joint_names[0]");
}

TEST(ExecutionRecordTest, RefusesTextThatIsNotJson) {
  EXPECT_THROW(parseExecution("{\"format\": ", "x.json", arm()), InputError);
  EXPECT_THROW(parseExecution("[]", "x.json", arm()), InputError);
  EXPECT_THROW(parseExecution("{\"format\": 1e999}", "x.json", arm()), InputError);
  EXPECT_THROW(loadExecution(kSource + "/no/such.execution.json", arm()), InputError);
}

}  // namespace
}  // namespace stratagem::viewer
