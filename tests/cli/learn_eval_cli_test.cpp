// `stratagem learn-eval` end to end on the smallest sequential strategy: a segmenter trained in
// the test on demonstrations `demo-gen` makes, the table and the JSON, exit codes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdint>
#include <cstdlib>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <vector>

#include "cli_test.h"
#include "stratagem/learning/demonstration.h"
#include "stratagem/learning/segmenter.h"

namespace stratagem::test {
namespace {

const std::string kSource = std::string(STRATAGEM_SOURCE_DIR) + "/";
const std::string kSequential = kSource + "tests/data/planning/sequential.yaml";

/// A segmenter trained on three demonstrations of the sequential strategy (seed 50, not the
/// evaluation's), written to `folder`/model.json.
std::filesystem::path trainedSegmenter(const std::filesystem::path& folder) {
  const RunResult made = runStratagem("demo-gen '" + kSequential + "' --n 3 --seed 50 -o '" +
                                      (folder / "train").string() + "'");
  EXPECT_EQ(made.exit_code, 0) << made.out << made.err;
  std::vector<learning::Demonstration> demos;
  for (const char* stem : {"sequential_01", "sequential_02", "sequential_03"})
    demos.push_back(learning::loadDemonstration(folder / "train" / (std::string(stem) + ".csv")));
  const std::filesystem::path model = folder / "model.json";
  learning::saveSegmenter(learning::trainSegmenter(demos), model);
  return model;
}

TEST(LearnEvalCliTest, ScoresEachTrainingCountInATableAndJson) {
  const TempDir dir;
  const std::filesystem::path model = trainedSegmenter(dir.path());
  const std::filesystem::path json = dir.path() / "eval.json";
  const RunResult run = runStratagem("learn-eval '" + kSequential +
                                     "' --train 1 --held-out 1 --scenes 1 --budget 5 --seed 3 "
                                     "--plan-margin 0.15 --iou-samples 2000 --segmenter '" +
                                     model.string() + "' --json '" + json.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("learn-eval sequential: 2 demonstrations generated"), std::string::npos)
      << run.out;
  EXPECT_NE(run.out.find("coverage"), std::string::npos) << run.out;
  EXPECT_NE(run.err.find("learning (n = 1)"), std::string::npos) << run.err;
  const nlohmann::json result = nlohmann::json::parse(readFile(json));
  EXPECT_EQ(result["format"], "stratagem.learn-eval/1");
  EXPECT_EQ(result["held_out"], 1);
  ASSERT_EQ(result["rows"].size(), 1u);
  const nlohmann::json& row = result["rows"][0];
  EXPECT_EQ(row["train"], 1);
  EXPECT_EQ(row["true_nodes"], 3);
  EXPECT_EQ(row["keyframes"]["true"], 3);
  EXPECT_GE(row["keyframes"]["matched"].get<int>(), 2);  // start and end at least
  EXPECT_LT(row["keyframes"]["timing_error_s"].get<double>(), 0.2);
  // Four true constraints (two arcs, two nodes), each listed matched or not.
  EXPECT_EQ(row["regions"]["true_constraints"], 4);
  EXPECT_EQ(row["regions"]["constraints"].size(), 4u);
  EXPECT_GT(row["coverage"]["samples"].get<int>(), 100);
  // Per learned arc (two) and constrained node: the held-out samples, summing to the total.
  int segment_samples = 0, segment_inside = 0;
  for (const nlohmann::json& segment : row["coverage"]["segments"]) {
    segment_samples += segment["samples"].get<int>();
    segment_inside += segment["inside"].get<int>();
    EXPECT_LE(segment["inside"].get<int>(), segment["samples"].get<int>());
  }
  EXPECT_GE(row["coverage"]["segments"].size(), 2u);
  EXPECT_EQ(row["coverage"]["segments"][0]["from"], "start");
  EXPECT_EQ(segment_samples, row["coverage"]["samples"].get<int>());
  EXPECT_EQ(segment_inside, row["coverage"]["inside"].get<int>());
  EXPECT_EQ(row["planning"]["scenes"], 1);
  // One outcome per scene, in the JSON and the table's notes.
  ASSERT_EQ(row["planning"]["outcomes"].size(), 1u);
  const std::string outcome = row["planning"]["outcomes"][0];
  EXPECT_EQ(outcome == "satisfies the true strategy", row["planning"]["satisfied"] == 1) << outcome;
  EXPECT_NE(run.out.find("n = 1, scene 1: " + outcome), std::string::npos) << run.out;
  EXPECT_GT(row["learning_s"].get<double>(), 0.0);
  // The learned strategy, as `learn` writes it.
  EXPECT_EQ(row["learned_strategy"].get<std::string>().rfind("strategy: ", 0), 0u)
      << row["learned_strategy"];
}

TEST(LearnEvalCliTest, TrueKeyframesBypassTheSegmenter) {
  const TempDir dir;
  const std::filesystem::path json = dir.path() / "eval.json";
  const RunResult run = runStratagem("learn-eval '" + kSequential +
                                     "' --train 2 --held-out 1 --scenes 0 --seed 3 "
                                     "--iou-samples 2000 --true-keyframes --json '" +
                                     json.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  const nlohmann::json row = nlohmann::json::parse(readFile(json))["rows"][0];
  // The learned chain has the true nodes at the true times, so every keyframe matches at once.
  EXPECT_EQ(row["nodes"], row["true_nodes"]);
  EXPECT_EQ(row["keyframes"]["matched"], row["keyframes"]["true"]);
  EXPECT_DOUBLE_EQ(row["keyframes"]["timing_error_s"].get<double>(), 0.0);
  EXPECT_EQ(row["coverage"]["skipped_demos"], 0);
  EXPECT_GT(row["coverage"]["samples"].get<int>(), 100);
}

TEST(LearnEvalCliTest, SeedsGiveOneEvaluationEachAndTheWorstRow) {
  const TempDir dir;
  const std::filesystem::path json = dir.path() / "eval.json";
  const RunResult run = runStratagem("learn-eval '" + kSequential +
                                     "' --train 1 --held-out 0 --scenes 1 --budget 5 --seeds 3,4 "
                                     "--iou-samples 2000 --allow-samples 500 --true-keyframes "
                                     "--json '" +
                                     json.string() + "'");
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("learn-eval sequential, seed 4:"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("worst over 2 seeds"), std::string::npos) << run.out;
  EXPECT_NE(run.out.find("allow"), std::string::npos) << run.out;
  EXPECT_NE(run.err.find("seed 3: learning (n = 1)"), std::string::npos) << run.err;
  const nlohmann::json result = nlohmann::json::parse(readFile(json));
  EXPECT_EQ(result["format"], "stratagem.learn-eval/1");
  ASSERT_EQ(result["seeds"].size(), 2u);
  ASSERT_EQ(result["worst"].size(), 1u);
  int fewest = 1;
  for (std::size_t k = 0; k < 2; ++k) {
    const nlohmann::json& seed = result["seeds"][k];
    EXPECT_EQ(seed["seed"], 3 + k);
    ASSERT_EQ(seed["rows"].size(), 1u);
    const nlohmann::json& row = seed["rows"][0];
    // One success in one scene: the exact 95% interval starts at 0.025; none: at 0.
    const int satisfied = row["planning"]["satisfied"];
    EXPECT_NEAR(row["planning"]["satisfied_lower95"].get<double>(), satisfied == 1 ? 0.025 : 0.0,
                1e-9);
    EXPECT_TRUE(row["planning"].contains("planned_lower95"));
    fewest = std::min(fewest, satisfied);
    // The true keyframes map every node, so every true constraint gets an allowance.
    double sum = 0;
    for (const nlohmann::json& match : row["regions"]["constraints"]) {
      const double allowance = match["allowance"];
      EXPECT_GE(allowance, 0.0);
      EXPECT_LE(allowance, 1.0);
      sum += allowance;
    }
    EXPECT_NEAR(row["regions"]["mean_allowance"].get<double>(), sum / 4, 1e-9);
  }
  const nlohmann::json& worst = result["worst"][0];
  EXPECT_EQ(worst["train"], 1);
  EXPECT_EQ(worst["planning"]["satisfied"], fewest);
  const std::uint64_t seed = worst["seed"];
  EXPECT_TRUE(seed == 3 || seed == 4) << seed;
}

/// `json` without the wall-clock figures, which differ from run to run.
nlohmann::json withoutTimes(nlohmann::json json) {
  for (nlohmann::json& seed : json["seeds"]) {
    seed.erase("generation_s");
    for (nlohmann::json& row : seed["rows"]) row.erase("learning_s");
  }
  for (nlohmann::json& row : json["worst"]) row.erase("learning_s");
  return json;
}

TEST(LearnEvalCliTest, SigintKeepsTheSeedsFinishedAndResumeGivesTheUninterruptedResult) {
  const TempDir dir;
  const std::string options =
      "' --train 1 --held-out 0 --scenes 1 --budget 5 --seeds 3,4 "
      "--iou-samples 500 --allow-samples 200 --true-keyframes ";
  const std::string whole = (dir.path() / "whole.json").string();
  ASSERT_EQ(
      runStratagem("learn-eval '" + kSequential + options + "--json '" + whole + "'").exit_code, 0);
  // Interrupted as soon as the first seed is in the log.
  const std::string part = (dir.path() / "part.json").string();
  const std::string log = part + ".seeds.jsonl";
  const std::string out = (dir.path() / "out").string();
  const int status = std::system(("'" + std::string(STRATAGEM_EXE) + "' learn-eval '" +
                                  kSequential + options + "--json '" + part + "' >'" + out +
                                  "' 2>/dev/null & pid=$!; for i in $(seq 1200); do [ -s '" + log +
                                  "' ] && break; sleep 0.05; done; kill -INT $pid; wait $pid")
                                     .c_str());
  ASSERT_TRUE(WIFEXITED(status));
  ASSERT_EQ(WEXITSTATUS(status), 130) << readFile(out);
  EXPECT_NE(readFile(out).find("--resume " + part), std::string::npos) << readFile(out);
  EXPECT_FALSE(std::filesystem::exists(part));  // no result of a part
  const std::string logged = readFile(log);
  EXPECT_EQ(std::count(logged.begin(), logged.end(), '\n'), 1);
  const RunResult resumed =
      runStratagem("learn-eval '" + kSequential + options + "--resume '" + part + "'");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.out << resumed.err;
  EXPECT_EQ(withoutTimes(nlohmann::json::parse(readFile(part))),
            withoutTimes(nlohmann::json::parse(readFile(whole))));
  const std::string both = readFile(log);
  EXPECT_EQ(std::count(both.begin(), both.end(), '\n'), 2);
  // --resume is for --seeds runs, and not with --json.
  EXPECT_EQ(runStratagem("learn-eval '" + kSequential + "' --resume '" + part + "'").exit_code, 2);
  EXPECT_EQ(
      runStratagem("learn-eval '" + kSequential + options + "--resume '" + part + "' --json x.json")
          .exit_code,
      2);
}

TEST(LearnEvalCliTest, BadInputExitsTwo) {
  const TempDir dir;
  const RunResult zero = runStratagem("learn-eval '" + kSequential + "' --train 0,1");
  EXPECT_EQ(zero.exit_code, 2) << zero.err;
  EXPECT_NE(zero.err.find("train count"), std::string::npos) << zero.err;
  const RunResult missing = runStratagem("learn-eval '" + kSource + "no_such.yaml'");
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
  const RunResult model = runStratagem("learn-eval '" + kSequential + "' --segmenter '" +
                                       (dir.path() / "none.json").string() + "'");
  EXPECT_EQ(model.exit_code, 2) << model.err;
  EXPECT_NE(model.err.find("none.json"), std::string::npos) << model.err;
  const RunResult scenes = runStratagem("learn-eval '" + kSequential + "' --scenes -1");
  EXPECT_EQ(scenes.exit_code, 2) << scenes.err;
  const RunResult both = runStratagem("learn-eval '" + kSequential + "' --seed 1 --seeds 2,3");
  EXPECT_EQ(both.exit_code, 2) << both.err;
  EXPECT_NE(both.err.find("--seed or --seeds"), std::string::npos) << both.err;
  const RunResult margin = runStratagem("learn-eval '" + kSequential + "' --plan-margin 0.5");
  EXPECT_EQ(margin.exit_code, 2) << margin.err;
  EXPECT_NE(margin.err.find("--plan-margin"), std::string::npos) << margin.err;
  const RunResult allow = runStratagem("learn-eval '" + kSequential + "' --allow-samples 0");
  EXPECT_EQ(allow.exit_code, 2) << allow.err;
}

}  // namespace
}  // namespace stratagem::test
