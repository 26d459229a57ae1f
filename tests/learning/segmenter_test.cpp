#include "stratagem/learning/segmenter.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "stratagem/core/error.h"
#include "stratagem/core/rng.h"
#include "temp_dir.h"

namespace stratagem::learning {
namespace {

constexpr double kDt = 0.01;  // 100 Hz, as motion capture

/// Minimum-jerk progress at tau in [0, 1].
double minimumJerk(double tau) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau * tau * tau * (10 - 15 * tau + 6 * tau * tau);
}

/// One move of the object between two waypoints.
struct Move {
  double t0, t1;  // seconds
  Eigen::Vector3d from, to;
  double yaw_from, yaw_to;  // radians
  double dip;               // in [0, 1): the speed at mid-move drops by this fraction
};

/// The warped time of a move: slows it down by `dip` at tau = 0.5 (a distractor that is no
/// keyframe), keeping 0 and 1 fixed.
double warp(double tau, double dip) {
  tau = std::clamp(tau, 0.0, 1.0);
  return tau + dip * std::sin(2 * std::numbers::pi * tau) / (2 * std::numbers::pi);
}

/// The object's pose at t: on the last move that has begun, or at the first waypoint.
PoseSample poseAt(const std::vector<Move>& moves, double t) {
  const Move* move = &moves.front();
  for (const Move& m : moves)
    if (m.t0 <= t) move = &m;
  const double s = minimumJerk(warp((t - move->t0) / (move->t1 - move->t0), move->dip));
  const double yaw = move->yaw_from + s * (move->yaw_to - move->yaw_from);
  return {move->from + s * (move->to - move->from),
          Eigen::Quaterniond(Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()))};
}

/// Random minimum-jerk moves between `segments` + 1 waypoints, half of them slowing down
/// mid-move, with a brief pause between moves and a rest at both ends. The true keyframes are the
/// start, the centre of each pause and the end.
std::vector<Move> randomMoves(Rng& rng, int segments, std::vector<double>& keyframes) {
  std::vector<Move> moves;
  Eigen::Vector3d at(rng.uniform(-0.3, 0.3), rng.uniform(-0.3, 0.3), rng.uniform(0.8, 1.0));
  double yaw = 0.0, t = rng.uniform(0.2, 0.4);
  keyframes = {0.0};
  for (int k = 0; k < segments; ++k) {
    Eigen::Vector3d direction(rng.normal(), rng.normal(), 0.3 * rng.normal());
    const Eigen::Vector3d to = at + rng.uniform(0.15, 0.4) * direction.normalized();
    const double turn = rng.uniform(-0.7, 0.7), duration = rng.uniform(0.8, 1.6);
    const double dip = rng.bernoulli(0.5) ? 0.7 : 0.0;
    moves.push_back({t, t + duration, at, to, yaw, yaw + turn, dip});
    const double pause = rng.uniform(0.15, 0.35);
    if (k + 1 < segments) keyframes.push_back(t + duration + pause / 2);
    at = to;
    yaw += turn;
    t += duration + pause;
  }
  keyframes.push_back(t + rng.uniform(0.0, 0.2));
  return moves;
}

/// A synthetic demonstration: the cup moves by `randomMoves` with 0.3 mm noise; the hand G1
/// opens its two joints (0.2 -> 0.9 rad) in the 0.3 s around one middle keyframe.
Demonstration syntheticDemonstration(std::uint64_t seed, int segments = 4) {
  Rng rng(seed);
  std::vector<double> keyframes;
  const std::vector<Move> moves = randomMoves(rng, segments, keyframes);
  const double opening = keyframes[keyframes.size() / 2];
  Demonstration demo;
  demo.name = "synthetic_" + std::to_string(seed);
  for (int i = 0; i * kDt <= keyframes.back() + 1e-9; ++i) {
    const double t = i * kDt;
    PoseSample pose = poseAt(moves, t);
    pose.position += 3e-4 * Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
    demo.times.push_back(t);
    demo.poses["Cup"].push_back(pose);
    const double aperture = 0.2 + 0.7 * minimumJerk((t - opening + 0.15) / 0.3);
    demo.joints["G1"].push_back(Eigen::Vector2d::Constant(aperture + 0.002 * rng.normal()));
  }
  keyframes.back() = demo.times.back();
  demo.keyframes = keyframes;
  return demo;
}

std::vector<Demonstration> demonstrations(std::uint64_t first, int count) {
  std::vector<Demonstration> demos;
  for (int i = 0; i < count; ++i) demos.push_back(syntheticDemonstration(first + i, 3 + i % 3));
  return demos;
}

/// The keyframes strictly between the first and the last.
std::vector<double> interior(const std::vector<double>& keyframes) {
  return {keyframes.begin() + 1, keyframes.end() - 1};
}

TEST(SegmenterTest, DetectsTheKeyframesOfHeldOutDemonstrations) {
  const SegmenterModel model = trainSegmenter(demonstrations(1, 8));
  int matched = 0;
  std::size_t detected = 0, truth = 0;
  for (const Demonstration& demo : demonstrations(100, 6)) {
    const std::vector<double> keyframes = detectKeyframes(model, demo);
    ASSERT_GE(keyframes.size(), 2u);
    EXPECT_EQ(keyframes.front(), demo.times.front());
    EXPECT_EQ(keyframes.back(), demo.times.back());
    const KeyframeScore score = scoreKeyframes(interior(keyframes), interior(*demo.keyframes), 0.2);
    matched += score.matched;
    detected += keyframes.size() - 2;
    truth += demo.keyframes->size() - 2;
  }
  const double precision = matched / static_cast<double>(detected);
  const double recall = matched / static_cast<double>(truth);
  EXPECT_GE(2 * precision * recall / (precision + recall), 0.8)
      << "precision " << precision << ", recall " << recall;
}

TEST(SegmenterTest, ProbabilitiesAreHigherAtKeyframesThanMidMove) {
  const SegmenterModel model = trainSegmenter(demonstrations(1, 8));
  const Demonstration demo = syntheticDemonstration(200, 4);
  const std::vector<double> p = nodeProbabilities(model, demo);
  ASSERT_EQ(p.size(), demo.times.size());
  const std::vector<double> keyframes = *demo.keyframes;
  for (std::size_t k = 1; k + 2 < keyframes.size(); ++k) {
    const auto index = [&](double t) { return static_cast<std::size_t>(std::lround(t / kDt)); };
    const double middle = (keyframes[k] + keyframes[k + 1]) / 2;
    EXPECT_GT(p[index(keyframes[k])], 0.5) << keyframes[k];
    EXPECT_LT(p[index(middle)], 0.5) << middle;
  }
}

/// A probability series at kDt from `segments`: {seconds, value} runs one after another.
struct ProbabilitySeries {
  std::vector<double> times, p;
};
ProbabilitySeries series(const std::vector<std::pair<double, double>>& segments) {
  ProbabilitySeries s;
  for (const auto& [seconds, value] : segments) {
    const auto samples = static_cast<int>(std::lround(seconds / kDt));
    for (int i = 0; i < samples; ++i) {
      s.times.push_back(static_cast<double>(s.times.size()) * kDt);
      s.p.push_back(value);
    }
  }
  return s;
}

TEST(SegmenterTest, APlateauWithDipsIsOneEventAtItsStrongestSample) {
  // 1 s low, a plateau 1.00 .. 2.19 s whose noise gives it three local maxima and a dip
  // below the threshold shorter than the separation, then low again.
  ProbabilitySeries s = series({{1.0, 0.1}, {0.4, 0.8}, {0.1, 0.4}, {0.7, 0.75}, {1.0, 0.1}});
  s.p[120] = 0.9;  // the strongest sample, off the middle
  s.p[170] = 0.85;
  const auto peaks = probabilityPeaks(s.p, s.times, KeyframeDetectionOptions{});
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_EQ(peaks[0], 120u);
  EXPECT_DOUBLE_EQ(s.p[peaks[0]], 0.9);
}

TEST(SegmenterTest, PlateausFartherApartThanTheSeparationAreTwoEvents) {
  // Two flat plateaus 0.6 s apart (separation 0.5 s; each event at its plateau's middle), and
  // a weak local maximum between them.
  ProbabilitySeries s = series({{1.0, 0.1}, {0.3, 0.8}, {0.6, 0.1}, {0.3, 0.7}, {1.0, 0.1}});
  s.p[150] = 0.3;
  const auto peaks = probabilityPeaks(s.p, s.times, KeyframeDetectionOptions{});
  ASSERT_EQ(peaks.size(), 3u);
  EXPECT_NEAR(s.times[peaks[0]], 1.145, kDt);
  EXPECT_DOUBLE_EQ(s.p[peaks[0]], 0.8);
  EXPECT_EQ(peaks[1], 150u);
  EXPECT_DOUBLE_EQ(s.p[peaks[1]], 0.3);
  EXPECT_NEAR(s.times[peaks[2]], 2.045, kDt);
  EXPECT_DOUBLE_EQ(s.p[peaks[2]], 0.7);
  EXPECT_THROW(probabilityPeaks(s.p, {0.0, 0.01}, KeyframeDetectionOptions{}), UsageError);
}

TEST(SegmenterTest, ThePausesAtTheStartAndTheEndAreNoEvents) {
  // High from the first sample for 0.6 s, and for the last 0.5 s (dips shorter than the
  // separation merged): those are the start and end nodes; the plateau between is an event.
  ProbabilitySeries s = series({{0.6, 0.9}, {1.0, 0.1}, {0.3, 0.8}, {1.0, 0.1}, {0.5, 0.9}});
  s.p[20] = 0.3;  // a short dip inside the first run
  const auto peaks = probabilityPeaks(s.p, s.times, KeyframeDetectionOptions{});
  ASSERT_EQ(peaks.size(), 1u);
  EXPECT_NEAR(s.times[peaks[0]], 1.745, kDt);
  const ProbabilitySeries rest = series({{1.0, 0.1}, {0.3, 0.8}, {1.0, 0.1}});
  EXPECT_EQ(probabilityPeaks(rest.p, rest.times, KeyframeDetectionOptions{}).size(), 1u);
}

/// A hand that creeps into a stop after a long approach (4 s, 0.3 m along x), rests 0.3 s and
/// leaves quickly (1 s, 0.2 m down), with 1 mm of noise; a block stands still beside it.
struct CreepingStop {
  Demonstration demo;
  double arrive = 4.0, depart = 4.3;
  Eigen::Vector3d rest{0.3, 0, 0.2};
};

CreepingStop creepingStop() {
  CreepingStop c;
  Rng rng(5);
  for (int i = 0; i * kDt <= 6.0 + 1e-9; ++i) {
    const double t = i * kDt;
    Eigen::Vector3d hand(0.3 * minimumJerk(t / c.arrive), 0,
                         0.2 - 0.2 * minimumJerk((t - c.depart) / 1.0));
    const auto noise = [&] { return Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal()); };
    c.demo.times.push_back(t);
    c.demo.poses["H1"].push_back({hand + 1e-3 * noise(), Eigen::Quaterniond::Identity()});
    c.demo.poses["Block"].push_back(
        {Eigen::Vector3d(0.5, 0.1, 0) + 1e-3 * noise(), Eigen::Quaterniond::Identity()});
  }
  return c;
}

/// The hand's mean position over the 0.2 s around sample i.
Eigen::Vector3d meanHand(const Demonstration& demo, std::size_t i) {
  Eigen::Vector3d sum = Eigen::Vector3d::Zero();
  for (std::size_t j = i - 10; j <= i + 10; ++j) sum += demo.poses.at("H1")[j].position;
  return sum / 21;
}

TEST(SegmenterTest, AnEventLiesWhereTheDemonstrationRestsNotWhereItCreeps) {
  const CreepingStop c = creepingStop();
  // The node probability is high from 1 s before the arrival (the creep) to 0.2 s after the
  // departure, strongest 0.8 s before the arrival, where the hand is still 5 mm off.
  std::vector<double> p(c.demo.times.size(), 0.1);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (c.demo.times[i] > c.arrive - 1.0 && c.demo.times[i] < c.depart + 0.2) p[i] = 0.7;
  const std::size_t peak = 320;
  p[peak] = 0.9;
  ASSERT_GT((meanHand(c.demo, peak) - c.rest).norm(), 0.004);

  const std::vector<KeyframeEvent> events = keyframeEvents(c.demo, p);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_DOUBLE_EQ(events[0].strength, 0.9);
  EXPECT_LT((meanHand(c.demo, events[0].sample) - c.rest).norm(), 0.001);
  EXPECT_NEAR(c.demo.times[events[0].sample], (c.arrive + c.depart) / 2, 0.25);
}

TEST(SegmenterTest, AnEventWithoutARestStaysAtItsPeak) {
  // The same demonstration, high probability over the fast middle of the approach only.
  const CreepingStop c = creepingStop();
  std::vector<double> p(c.demo.times.size(), 0.1);
  for (std::size_t i = 150; i < 250; ++i) p[i] = 0.7;
  p[200] = 0.8;
  const std::vector<KeyframeEvent> events = keyframeEvents(c.demo, p);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].sample, 200u);
  EXPECT_THROW(keyframeEvents(c.demo, {0.1, 0.2}), UsageError);
}

TEST(SegmenterTest, TrainingIsDeterministic) {
  const std::vector<Demonstration> demos = demonstrations(1, 3);
  const SegmenterModel a = trainSegmenter(demos);
  const SegmenterModel b = trainSegmenter(demos);
  EXPECT_EQ(a.weights, b.weights);
  EXPECT_EQ(a.bias, b.bias);
  EXPECT_EQ(a.feature_names, keyframeFeatureNames(a.features));
}

TEST(SegmenterTest, RefusesDemonstrationsWithoutKeyframes) {
  std::vector<Demonstration> demos = demonstrations(1, 2);
  EXPECT_THROW(trainSegmenter({}), UsageError);
  demos[1].keyframes.reset();
  EXPECT_THROW(trainSegmenter(demos), UsageError);
}

TEST(SegmenterTest, ScoresDetectionsOneToOneWithinTheMargin) {
  const KeyframeScore score = scoreKeyframes({1.0, 1.05, 2.5, 4.0}, {1.02, 2.0, 4.1}, 0.2);
  EXPECT_EQ(score.matched, 2);  // 1.0 -> 1.02 and 4.0 -> 4.1; 1.05 finds 1.02 taken
  EXPECT_DOUBLE_EQ(score.precision, 0.5);
  EXPECT_DOUBLE_EQ(score.recall, 2.0 / 3.0);
  EXPECT_NEAR(score.f1, 4.0 / 7.0, 1e-12);
  EXPECT_EQ(scoreKeyframes({}, {}, 0.2).f1, 1.0);
}

TEST(SegmenterTest, SavedModelLoadsBackExactly) {
  const SegmenterModel model = trainSegmenter(demonstrations(1, 3));
  const test::TempDir dir;
  const auto file = dir.path() / "segmenter.json";
  saveSegmenter(model, file);
  const SegmenterModel loaded = loadSegmenter(file);
  EXPECT_EQ(loaded.feature_names, model.feature_names);
  EXPECT_EQ(loaded.mean, model.mean);
  EXPECT_EQ(loaded.scale, model.scale);
  EXPECT_EQ(loaded.weights, model.weights);
  EXPECT_EQ(loaded.bias, model.bias);
  EXPECT_EQ(loaded.features.context, model.features.context);
  EXPECT_EQ(loaded.features.half_window_seconds, model.features.half_window_seconds);
  const Demonstration demo = syntheticDemonstration(300);
  EXPECT_EQ(nodeProbabilities(loaded, demo), nodeProbabilities(model, demo));
}

/// The key of the InputError that loading `text` throws ("<none>" when nothing is thrown).
std::string errorKey(const std::string& text) {
  const test::TempDir dir;
  try {
    loadSegmenter(dir.write("bad.json", text));
  } catch (const InputError& e) {
    EXPECT_NE(e.where().file.find("bad.json"), std::string::npos);
    return e.key();
  }
  return "<none>";
}

/// A valid model file with context 0 and `replace` of the text put in place of `of`.
std::string modelText(const std::string& of = "", const std::string& replace = "") {
  std::string text = R"({"format": "stratagem.segmenter/1",
    "features": {"half_window_seconds": 0.1, "pause_speed": 0.02, "still_speed": 0.01,
                 "still_angular_speed": 0.05, "still_joint_speed": 0.05,
                 "still_force_rate": 0.1, "context": 0, "context_step_seconds": 0.1},
    "feature_names": ["min_speed@0", "local_min@0", "min_angular_speed@0", "aperture_speed@0",
                      "force_change@0", "pause@0"],
    "mean": [0, 0, 0, 0, 0, 0], "scale": [1, 1, 1, 1, 1, 1], "weights": [1, 2, 3, 4, 5, 6],
    "bias": -1})";
  if (!of.empty()) text.replace(text.find(of), of.size(), replace);
  return text;
}

TEST(SegmenterTest, BadModelFilesNameTheirFileAndKey) {
  EXPECT_EQ(errorKey(modelText()), "<none>");
  EXPECT_EQ(errorKey("{"), "");
  EXPECT_EQ(errorKey(modelText("segmenter/1", "segmenter/2")), "format");
  EXPECT_EQ(errorKey(modelText(R"("bias": -1)", R"("bias": "x")")), "bias");
  EXPECT_EQ(errorKey(modelText(R"(,
    "bias": -1)",
                               "")),
            "bias");
  EXPECT_EQ(errorKey(modelText(R"("bias")", R"("colour": 1, "bias")")), "colour");
  EXPECT_EQ(errorKey(modelText(R"("context": 0)", R"("context": 0.5)")), "features.context");
  EXPECT_EQ(errorKey(modelText(R"("context": 0)", R"("context": 1)")), "feature_names");
  EXPECT_EQ(errorKey(modelText("pause@0", "rest@0")), "feature_names[5]");
  EXPECT_EQ(errorKey(modelText("[1, 2, 3, 4, 5, 6]", "[1, 2]")), "weights");
  EXPECT_EQ(errorKey(modelText("[1, 1, 1, 1, 1, 1]", "[1, 1, 0, 1, 1, 1]")), "scale[2]");
  EXPECT_EQ(errorKey(modelText(R"("pause_speed": 0.02, )", "")), "features.pause_speed");
  EXPECT_THROW(loadSegmenter("/nonexistent/segmenter.json"), InputError);
}

TEST(SegmenterTest, RefusesFuzzFindingsWithTheirKey) {
  const auto fuzz = [](const std::string& name) {
    const auto file =
        std::filesystem::path(STRATAGEM_SOURCE_DIR) / "tests/data/fuzz/segmenter" / name;
    try {
      loadSegmenter(file);
    } catch (const InputError& e) {
      EXPECT_EQ(e.where().file, file.string());
      return e;
    }
    ADD_FAILURE() << "no InputError for " << name;
    return InputError({}, "none");
  };
  // nlohmann threw out_of_range (not parse_error) past the uncaught handler
  const InputError overflow = fuzz("number_overflow.json");
  EXPECT_THAT(overflow.problem(), ::testing::HasSubstr("invalid JSON"));
  EXPECT_THAT(overflow.problem(), ::testing::HasSubstr("number overflow"));
  // 2^31 - 1 neighbours each side: billions of feature names were being made
  const InputError context = fuzz("huge_context.json");
  EXPECT_EQ(context.key(), "features.context");
  EXPECT_THAT(context.problem(), ::testing::HasSubstr("an integer in [0, 100]"));
  EXPECT_EQ(errorKey(modelText(R"("context": 0)", R"("context": 4294967296)")), "features.context");
  EXPECT_EQ(errorKey(modelText(R"("bias": -1)", R"("bias": 1e999)")), "");
}

}  // namespace
}  // namespace stratagem::learning
