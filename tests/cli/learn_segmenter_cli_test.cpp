// `stratagem learn-segmenter` end to end: training, the printed F1, the model file, bad input.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "cli_test.h"
#include "stratagem/learning/segmenter.h"
#include "task_demonstrations.h"

namespace stratagem::test {
namespace {

/// Writes `count` training demonstrations (seeds from `first`) and returns their CSV paths,
/// quoted and joined by spaces.
std::string writeDemos(const TempDir& dir, std::uint64_t first, int count) {
  std::string args;
  for (const learning::Demonstration& demo : trainingDemonstrations(first, count))
    args += " '" + learning::writeDemonstration(dir.path(), demo).string() + "'";
  return args;
}

/// The number after `label` in `text`.
double numberAfter(const std::string& text, const std::string& label) {
  const auto at = text.find(label);
  EXPECT_NE(at, std::string::npos) << text;
  return at == std::string::npos ? -1.0 : std::stod(text.substr(at + label.size()));
}

TEST(LearnSegmenterCliTest, TrainsSavesAndScoresHeldOutDemonstrations) {
  TempDir dir;
  const std::string demos = writeDemos(dir, 1, 10);
  const auto model = dir.path() / "segmenter.json";
  const RunResult run =
      runStratagem("learn-segmenter" + demos + " -o '" + model.string() + "' --holdout 3");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  EXPECT_NE(run.out.find("trained on 7 demonstrations"), std::string::npos) << run.out;
  EXPECT_GE(numberAfter(run.out, "training F1 "), 0.8);
  EXPECT_GE(numberAfter(run.out, "held-out (3 demonstrations) F1 "), 0.8);
  const learning::SegmenterModel loaded = learning::loadSegmenter(model);
  EXPECT_EQ(loaded.feature_names, learning::keyframeFeatureNames(loaded.features));
}

TEST(LearnSegmenterCliTest, FeatureOptionsReachTheModel) {
  TempDir dir;
  const auto model = dir.path() / "segmenter.json";
  const RunResult run =
      runStratagem("learn-segmenter" + writeDemos(dir, 1, 3) + " -o '" + model.string() +
                   "' --context 1 --half-window 0.05 --still-force-rate 7");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const learning::SegmenterModel loaded = learning::loadSegmenter(model);
  EXPECT_EQ(loaded.features.context, 1);
  EXPECT_EQ(loaded.features.half_window_seconds, 0.05);
  EXPECT_EQ(loaded.features.still_force_rate, 7.0);
}

TEST(LearnSegmenterCliTest, RefusesDemonstrationsWithoutKeyframes) {
  TempDir dir;
  learning::Demonstration demo = trainingDemonstrations(1, 1).front();
  demo.keyframes.reset();
  demo.name = "unlabelled";
  const auto csv = learning::writeDemonstration(dir.path(), demo);
  const RunResult run = runStratagem("learn-segmenter" + writeDemos(dir, 2, 2) + " '" +
                                     csv.string() + "' -o '" + dir.path().string() + "/m.json'");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("unlabelled.yaml"), std::string::npos) << run.err;
  EXPECT_NE(run.err.find("keyframes"), std::string::npos) << run.err;
}

TEST(LearnSegmenterCliTest, RefusesAHoldoutThatLeavesNothingToTrainOn) {
  TempDir dir;
  const RunResult run = runStratagem("learn-segmenter" + writeDemos(dir, 1, 2) + " -o '" +
                                     dir.path().string() + "/m.json' --holdout 2");
  EXPECT_EQ(run.exit_code, 2);
  EXPECT_NE(run.err.find("--holdout"), std::string::npos) << run.err;
}

}  // namespace
}  // namespace stratagem::test
