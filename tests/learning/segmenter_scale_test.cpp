// The segmenter generalises over speed and size: its features are normalised per
// demonstration, so a model trained at one speed and size detects the keyframes of
// demonstrations performed much slower, faster, smaller or larger.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "stratagem/learning/segmenter.h"
#include "task_demonstrations.h"

namespace stratagem::learning {
namespace {

/// Eight demonstrations of random tasks (4 to 6 nodes) at the given speed (the moves take
/// 1 / speed as long; the pauses at the nodes stay 0.15-0.35 s) and size.
std::vector<Demonstration> demonstrations(std::uint64_t first, double speed, double size) {
  std::vector<Demonstration> demos;
  for (std::uint64_t seed = first; seed < first + 8; ++seed) {
    test::DemoStyle style;
    style.seed = seed * 31;
    style.speed = speed;
    style.size = size;
    demos.push_back(
        test::demonstrate(test::randomTask(seed, 4 + static_cast<int>(seed % 3)), style, "d"));
  }
  return demos;
}

/// The F1 within 0.2 s of the inner keyframes detected in `demos`, all taken together.
double heldOutF1(const SegmenterModel& model, const std::vector<Demonstration>& demos) {
  int matched = 0;
  std::size_t detected = 0, truth = 0;
  for (const Demonstration& demo : demos) {
    const std::vector<double> found = detectKeyframes(model, demo);
    const std::vector<double> inner(found.begin() + 1, found.end() - 1);
    const std::vector<double> true_inner(demo.keyframes->begin() + 1, demo.keyframes->end() - 1);
    matched += scoreKeyframes(inner, true_inner, 0.2).matched;
    detected += inner.size();
    truth += true_inner.size();
  }
  const double precision = matched / static_cast<double>(detected);
  const double recall = matched / static_cast<double>(truth);
  return 2 * precision * recall / (precision + recall);
}

class SegmenterScaleTest : public ::testing::TestWithParam<std::pair<double, double>> {};

TEST_P(SegmenterScaleTest, DetectsKeyframesAtAnotherSpeedAndSize) {
  static const SegmenterModel model = trainSegmenter(demonstrations(1, 1.0, 1.0));
  const auto [speed, size] = GetParam();
  EXPECT_GE(heldOutF1(model, demonstrations(100, speed, size)), 0.85)
      << "speed " << speed << ", size " << size;
}

INSTANTIATE_TEST_SUITE_P(SpeedAndSize, SegmenterScaleTest,
                         ::testing::Values(std::pair{1.0, 1.0}, std::pair{0.5, 1.0},
                                           std::pair{1.6, 1.0}, std::pair{1.0, 0.4},
                                           std::pair{1.0, 2.5}, std::pair{0.5, 2.5}));

}  // namespace
}  // namespace stratagem::learning
