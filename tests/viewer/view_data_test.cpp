// What a page embeds: a plan's configurations exactly at its node times, each drawable region
// over its span in its moving frame and green where the validator says it holds, red past a
// violation (the margins go on to the end), objects moving with their holder, and an
// execution's forces in its condition's frame with the threshold.
#include "stratagem/viewer/view_data.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "stratagem/api/pipelines.h"
#include "stratagem/api/problem.h"
#include "stratagem/strategy/strategy_io.h"
#include "stratagem/viewer/page.h"
#include "temp_dir.h"

namespace stratagem::viewer {
namespace {

using Json = nlohmann::json;
const std::string kSource = STRATAGEM_SOURCE_DIR;
const std::string kData = kSource + "/data/";

/// The pour-in, planned once for all tests of this file.
class PourInView : public ::testing::Test {
 protected:
  static void SetUpTestSuite() {
    problem_ = new api::Problem(api::loadProblem(kData + "strategies/pour_in.yaml", {}, {}, {}));
    api::PlanRequest request;
    request.parameters.seed = 1;
    const api::PlannedStrategy planned = api::planStrategy(*problem_, request);
    ASSERT_TRUE(planned.solved()) << planned.plan.message;
    trajectory_ = new validation::Trajectory(api::trajectoryOf(planned, *problem_));
  }
  static void TearDownTestSuite() {
    delete trajectory_;
    delete problem_;
  }

  /// The view of the plan checked against `problem`'s strategy.
  static Json viewAgainst(const api::Problem& problem) {
    validation::ValidationOptions options;
    options.record_margins = true;
    options.check_to_end = true;
    const auto report = api::checkTrajectory(problem, *trajectory_, options);
    const ViewContext context{problem.robot, problem.scene, problem.expanded, "pour", "<svg/>"};
    return planView(context, *trajectory_, report, {});
  }

  static const Json* region(const Json& view, const std::string& where, const std::string& shape) {
    for (const Json& r : view["regions"]) {
      if (r["where"] == where && r["shape"] == shape) return &r;
    }
    return nullptr;
  }

  static api::Problem* problem_;
  static validation::Trajectory* trajectory_;
};

api::Problem* PourInView::problem_ = nullptr;
validation::Trajectory* PourInView::trajectory_ = nullptr;

TEST_F(PourInView, HoldsTheConfigurationOfEveryNodeTime) {
  const Json view = viewAgainst(*problem_);
  EXPECT_EQ(view["format"], "stratagem.view/1");
  EXPECT_EQ(view["kind"], "plan");
  const auto& times = view["times"];
  ASSERT_EQ(view["nodes"].size(), problem_->expanded.nodes.size());
  for (const Json& node : view["nodes"]) {
    const double t = node["time"];
    const auto at = std::find(times.begin(), times.end(), Json(t));
    ASSERT_NE(at, times.end()) << node["id"];
    const auto& q = view["q"][at - times.begin()];
    const Eigen::VectorXd expected = trajectory_->at(t);
    for (int j = 0; j < expected.size(); ++j) EXPECT_NEAR(q[j].get<double>(), expected[j], 1e-8);
  }
  EXPECT_LE(times.size(), 30 * times.back().get<double>() + 2 + 2 * view["nodes"].size());
}

TEST_F(PourInView, DrawsEachRegionOverItsSpanInItsFrameAndHoldsOnAValidPlan) {
  const Json view = viewAgainst(*problem_);
  const Json* cylinder = region(view, "arc above_cup -> tilted", "cylinder");
  ASSERT_NE(cylinder, nullptr);
  EXPECT_EQ(cylinder->at("object"), "Bottle.opening");
  EXPECT_FALSE(cylinder->at("direction").get<bool>());
  const long first = cylinder->at("samples")[0], last = cylinder->at("samples")[1];
  EXPECT_DOUBLE_EQ(view["times"][first].get<double>(), trajectory_->node_times.at("above_cup"));
  EXPECT_DOUBLE_EQ(view["times"][last].get<double>(), trajectory_->node_times.at("tilted"));
  EXPECT_EQ(cylinder->at("holds").size(), static_cast<std::size_t>(last - first + 1));
  for (const Json& r : view["regions"]) {
    for (const Json& h : r["holds"]) EXPECT_EQ(h, true) << r["where"] << ": " << r["what"];
  }
  const Json* cone = region(view, "arc cup_placed -> above_cup", "cone");
  ASSERT_NE(cone, nullptr);
  EXPECT_TRUE(cone->at("direction").get<bool>());
  EXPECT_GT(cone->at("anchors").size(), 1u);  // the bottle moves: its axis is drawn where it is
  EXPECT_EQ(cone->at("poses").size(), 1u);    // in the world frame
}

TEST_F(PourInView, MovesHeldObjectsAndKeepsFixedOnesStill) {
  const Json view = viewAgainst(*problem_);
  for (const Json& object : view["objects"]) {
    const auto* scene_object = problem_->scene.findObject(object["name"].get<std::string>());
    ASSERT_NE(scene_object, nullptr);
    EXPECT_EQ(object["poses"].size() > 1, scene_object->held_by.has_value()) << object["name"];
  }
}

TEST_F(PourInView, ShowsAViolationInRedAndMarginsToTheEnd) {
  // The plan against a stricter pour-in: the bottle kept within 1 degree of upright on its way.
  std::string text = test::readFile(kData + "strategies/pour_in.yaml");
  const std::string loose = "half_angle_deg: [0, 30]";  // the bottle's cones, only they
  for (std::size_t at; (at = text.find(loose)) != std::string::npos;)
    text.replace(at, loose.size(), "half_angle_deg: [0, 1]");
  const api::Problem strict =
      api::makeProblem(strategy::parseStrategy(text, kData + "strategies/strict.yaml"),
                       problem_->robot, problem_->scene, {});
  const Json view = viewAgainst(strict);
  const Json* cone = region(view, "arc cup_placed -> above_cup", "cone");
  ASSERT_NE(cone, nullptr);
  const auto& holds = cone->at("holds");
  EXPECT_NE(std::find(holds.begin(), holds.end(), Json(false)), holds.end());
  double last_margin_time = 0;
  for (const Json& m : view["margins"])
    last_margin_time = std::max(last_margin_time, m["times"].back().get<double>());
  EXPECT_NEAR(last_margin_time, trajectory_->points.back().t, 1e-6);
}

TEST(ExecutionView, PlotsTheSensedForceInTheConditionsFrameWithItsThreshold) {
  const api::Problem problem = api::loadProblem(kData + "strategies/force_grasp.yaml", {}, {}, {});
  const ExecutionRecord record =
      loadExecution(kSource + "/tests/data/viewer/force_grasp.execution.json", problem.robot);
  validation::ValidationOptions options;
  options.record_margins = true;
  options.check_to_end = true;
  const auto report =
      api::checkTrajectory(problem, executedTrajectory(record, problem.robot.name()), options);
  const ViewContext context{problem.robot, problem.scene, problem.expanded, "fg", "<svg/>"};
  const Json view = executionView(context, record, report, {});
  EXPECT_EQ(view["kind"], "execution");
  EXPECT_EQ(view["outcome"]["success"], true);
  EXPECT_EQ(view["events"].size(), record.events.size());
  const Json& f1 = view["forces"]["F1"];
  EXPECT_EQ(f1["frame"], "world");
  EXPECT_EQ(f1["times"].size(), record.samples.size());
  ASSERT_EQ(f1["thresholds"].size(), 2u);  // contact (more than 5 N up), and none yet
  EXPECT_EQ(f1["thresholds"][0]["arc"], "descend_done -> grasp");
  EXPECT_EQ(f1["thresholds"][0]["axis"], 2);
  EXPECT_EQ(f1["thresholds"][0]["min"], 5.0);
  EXPECT_TRUE(f1["thresholds"][0]["max"].is_null());
  EXPECT_EQ(f1["thresholds"][1]["max"], 5.0);
}

}  // namespace
}  // namespace stratagem::viewer
