#include "stratagem/learning/alignment.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <string>
#include <vector>

#include "stratagem/core/error.h"
#include "task_demonstrations.h"

namespace stratagem::learning {
namespace {

using test::demonstrate;
using test::DemoStyle;

/// The alignment with the segment-descriptor refinement on (off by default).
AlignmentOptions refined() {
  AlignmentOptions options;
  options.max_refinements = 5;
  return options;
}

const SegmenterModel& trainedModel() {
  static const SegmenterModel model = trainSegmenter(test::trainingDemonstrations(1, 10));
  return model;
}

/// Five demonstrations of one five-node task at different speeds and pauses; the third stops
/// half-way through its second move (a pause that is no node), the fifth passes node 2
/// without stopping (a weak keyframe).
std::vector<Demonstration> taskDemonstrations(std::uint64_t task_seed) {
  const test::SyntheticTask task = test::randomTask(task_seed, 5);
  const double speeds[] = {0.7, 0.9, 1.0, 1.2, 1.4};
  std::vector<Demonstration> demos;
  for (int i = 0; i < 5; ++i) {
    DemoStyle style;
    style.seed = task_seed * 100 + static_cast<std::uint64_t>(i);
    style.speed = speeds[i];
    style.pause_min_s = 0.1 + 0.05 * i;
    style.pause_max_s = 0.3 + 0.05 * i;
    if (i == 2) style.extra_stop_in_move = 1;
    if (i == 4) style.weak_node = 2;
    demos.push_back(demonstrate(task, style, "task_" + std::to_string(i)));
  }
  return demos;
}

void expectMatchesTruth(const Alignment& alignment, const std::vector<Demonstration>& demos) {
  ASSERT_EQ(alignment.keyframes.size(), demos.size());
  for (std::size_t d = 0; d < demos.size(); ++d) {
    const std::vector<double>& truth = *demos[d].keyframes;
    ASSERT_EQ(alignment.keyframes[d].size(), truth.size()) << demos[d].name;
    for (std::size_t i = 0; i < truth.size(); ++i)
      EXPECT_NEAR(alignment.keyframes[d][i], truth[i], 0.2) << demos[d].name << " node " << i;
  }
}

TEST(AlignmentTest, AlignsEveryDemonstrationToTheTrueNodes) {
  for (const std::uint64_t task : {11u, 12u, 13u}) {
    const std::vector<Demonstration> demos = taskDemonstrations(task);
    const Alignment alignment = alignDemonstrations(trainedModel(), demos, refined());
    EXPECT_EQ(alignment.nodes, 5) << "task " << task;
    expectMatchesTruth(alignment, demos);
    EXPECT_EQ(alignment.consensus.size(), 4u);
    EXPECT_GE(alignment.refinements, 1);
  }
}

TEST(AlignmentTest, TheExtraStopAndTheWeakKeyframeMisleadPlainDetection) {
  // The difficulty is real: detected alone, the demonstration with the extra stop has a node
  // too many or the one with the weak keyframe one too few, in at least one task.
  int misdetected = 0;
  for (const std::uint64_t task : {11u, 12u, 13u}) {
    const Alignment alignment =
        alignDemonstrations(trainedModel(), taskDemonstrations(task), refined());
    misdetected += alignment.detected[2].size() != 5 || alignment.detected[4].size() != 5;
  }
  EXPECT_GE(misdetected, 1);
}

/// Whether every node of every demonstration is within 0.2 s of its true time.
bool matchesTruth(const Alignment& alignment, const std::vector<Demonstration>& demos) {
  for (std::size_t d = 0; d < demos.size(); ++d) {
    const std::vector<double>& truth = *demos[d].keyframes;
    if (alignment.keyframes[d].size() != truth.size()) return false;
    for (std::size_t i = 0; i < truth.size(); ++i)
      if (std::abs(alignment.keyframes[d][i] - truth[i]) > 0.2) return false;
  }
  return true;
}

TEST(AlignmentTest, ConsensusOutvotesASpuriousNodeWithoutDescriptors) {
  // The default options: evidence alone.
  const Alignment alignment = alignDemonstrations(trainedModel(), taskDemonstrations(12));
  EXPECT_EQ(alignment.nodes, 5);
  EXPECT_EQ(alignment.refinements, 0);
  EXPECT_TRUE(alignment.consensus.empty());
  ASSERT_GE(alignment.evidence_by_nodes.size(), 4u);
  EXPECT_GT(alignment.evidence_by_nodes[3], alignment.evidence_by_nodes[2]);  // K = 5 over 4
  if (alignment.evidence_by_nodes.size() > 4) {
    EXPECT_GT(alignment.evidence_by_nodes[3], alignment.evidence_by_nodes[4]);  // and over 6
  }
}

/// Five demonstrations of one task: `odd` styles the second and the fourth.
std::vector<Demonstration> twoOddDemonstrations(std::uint64_t task_seed,
                                                const std::function<void(DemoStyle&)>& odd) {
  const test::SyntheticTask task = test::randomTask(task_seed, 5);
  std::vector<Demonstration> demos;
  for (int i = 0; i < 5; ++i) {
    DemoStyle style;
    style.seed = task_seed * 100 + static_cast<std::uint64_t>(i);
    style.speed = 0.8 + 0.1 * i;
    if (i == 1 || i == 3) odd(style);
    demos.push_back(demonstrate(task, style, "task_" + std::to_string(i)));
  }
  return demos;
}

TEST(AlignmentTest, TheMajorityOfDemonstrationsDecidesTheNodeCount) {
  // Two of five demonstrations stop half-way through a move, two others pass a node without
  // stopping: each is a minority, so the median of the demonstrations' own counts keeps 5.
  for (const std::uint64_t task : {11u, 12u, 13u}) {
    const auto extra = twoOddDemonstrations(task, [](DemoStyle& s) { s.extra_stop_in_move = 1; });
    const Alignment a = alignDemonstrations(trainedModel(), extra);
    EXPECT_EQ(a.nodes, 5) << task;
    ASSERT_EQ(a.own_nodes.size(), 5u);
    EXPECT_GE(std::count(a.own_nodes.begin(), a.own_nodes.end(), 5), 3) << task;
    // Where the nodes go is placement's business (the descriptors put the extra stop right).
    EXPECT_TRUE(matchesTruth(alignDemonstrations(trainedModel(), extra, refined()), extra)) << task;
    const auto weak = twoOddDemonstrations(task, [](DemoStyle& s) { s.weak_node = 2; });
    EXPECT_EQ(alignDemonstrations(trainedModel(), weak).nodes, 5) << task;
  }
}

TEST(AlignmentTest, TheEvidenceRuleSumsOverTheDemonstrations) {
  const std::vector<Demonstration> demos = taskDemonstrations(12);
  AlignmentOptions options;
  options.node_count = NodeCountRule::kEvidence;
  const Alignment a = alignDemonstrations(trainedModel(), demos, options);
  EXPECT_TRUE(a.own_nodes.empty());
  const auto best = std::max_element(a.evidence_by_nodes.begin(), a.evidence_by_nodes.end());
  EXPECT_EQ(a.nodes, static_cast<int>(best - a.evidence_by_nodes.begin()) + 2);
}

TEST(AlignmentTest, SegmentDescriptorsPickTheTrueNodeOverTheExtraStop) {
  // By evidence alone the extra stop may replace a true node (it looks like one); the
  // segments' agreement with the other demonstrations puts it right.
  // The common phase (the default) puts them right too.
  AlignmentOptions evidence_only;
  evidence_only.phase_sigma = 0;
  int wrong_by_evidence = 0;
  for (const std::uint64_t task : {11u, 12u, 13u, 14u, 15u}) {
    const std::vector<Demonstration> demos = taskDemonstrations(task);
    wrong_by_evidence +=
        !matchesTruth(alignDemonstrations(trainedModel(), demos, evidence_only), demos);
    EXPECT_TRUE(matchesTruth(alignDemonstrations(trainedModel(), demos, refined()), demos)) << task;
    EXPECT_TRUE(matchesTruth(alignDemonstrations(trainedModel(), demos), demos)) << task;
  }
  EXPECT_GE(wrong_by_evidence, 1);
}

TEST(AlignmentTest, OneDemonstrationIsPlainDetection) {
  const std::vector<Demonstration> demos = {taskDemonstrations(11)[0]};
  const Alignment alignment = alignDemonstrations(trainedModel(), demos, refined());
  EXPECT_EQ(alignment.keyframes.front(), detectKeyframes(trainedModel(), demos.front()));
  EXPECT_EQ(alignment.nodes, static_cast<int>(alignment.keyframes.front().size()));
  expectMatchesTruth(alignment, demos);
}

TEST(AlignmentTest, GivenNodeCountIsPlacedInEveryDemonstration) {
  const std::vector<Demonstration> demos = taskDemonstrations(13);
  AlignmentOptions options = refined();
  options.nodes = 5;
  const Alignment alignment = alignDemonstrations(trainedModel(), demos, options);
  EXPECT_TRUE(alignment.evidence_by_nodes.empty());
  expectMatchesTruth(alignment, demos);
  for (std::size_t d = 0; d < demos.size(); ++d) {
    ASSERT_EQ(alignment.probabilities[d].size(), 5u);
    EXPECT_EQ(alignment.keyframes[d].front(), demos[d].times.front());
    EXPECT_EQ(alignment.keyframes[d].back(), demos[d].times.back());
  }
  options.nodes = 3;
  for (const auto& keyframes : alignDemonstrations(trainedModel(), demos, options).keyframes)
    EXPECT_EQ(keyframes.size(), 3u);
}

TEST(AlignmentTest, IsDeterministic) {
  const std::vector<Demonstration> demos = taskDemonstrations(11);
  const Alignment a = alignDemonstrations(trainedModel(), demos, refined());
  const Alignment b = alignDemonstrations(trainedModel(), demos, refined());
  EXPECT_EQ(a.keyframes, b.keyframes);
  EXPECT_EQ(a.scores, b.scores);
  EXPECT_EQ(a.consensus, b.consensus);
}

TEST(AlignmentTest, DescribesSegmentsByWhatMoves) {
  const Alignment alignment =
      alignDemonstrations(trainedModel(), taskDemonstrations(11), refined());
  const std::vector<std::string> names = {"Cup.path", "Cup.rotation", "G1.aperture"};
  ASSERT_EQ(alignment.descriptor_names, names);
  double path = 0.0, aperture = 0.0;
  for (const std::vector<double>& segment : alignment.consensus) {
    path += segment[0];
    aperture += segment[2];
  }
  EXPECT_NEAR(path, 1.0, 0.05);      // the path's shares add up to all of it
  EXPECT_NEAR(aperture, 1.0, 0.05);  // the hand opens by its whole range once
}

TEST(AlignmentTest, RefusesBadInput) {
  EXPECT_THROW(alignDemonstrations(trainedModel(), {}), UsageError);
  std::vector<Demonstration> demos = taskDemonstrations(11);
  AlignmentOptions options;
  options.nodes = 1;
  EXPECT_THROW(alignDemonstrations(trainedModel(), demos, options), UsageError);
  options.nodes = 40;
  try {
    alignDemonstrations(trainedModel(), demos, options);
    ADD_FAILURE() << "40 nodes fitted";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "task_0");
    EXPECT_EQ(e.key(), "nodes");
  }
  Demonstration& shortest = demos[3];
  shortest.times.resize(20);  // 0.2 s, less than the minimum separation
  for (auto& [entity, poses] : shortest.poses) poses.resize(20);
  for (auto& [hand, joints] : shortest.joints) joints.resize(20);
  try {
    alignDemonstrations(trainedModel(), demos, refined());
    ADD_FAILURE() << "a 0.2 s demonstration was aligned";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "task_3");
  }
}

}  // namespace
}  // namespace stratagem::learning
