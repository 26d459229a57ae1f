#pragma once
/// @file The keyframe segmenter (paper section VI): a model that gives, for each time point of
/// a demonstration, the probability that it is a node of the strategy graph, trained on
/// demonstrations with true keyframes, and the detection of keyframes from those
/// probabilities.
///
/// The model is a logistic regression over the keyframe features (keyframe_features.h), whose
/// context slices make it temporal: p(t) = 1 / (1 + exp(-(w . z(t) + b))), z the features
/// standardised by the training mean and scale. Training labels a time point positive when it
/// lies within a margin of a true keyframe, weights both classes to equal total weight (the
/// positives are few) and minimises the weighted mean log loss plus (l2 / 2) |w|^2 by Newton's
/// method with a backtracking line search from zero weights: the result is deterministic.
///
/// Model file `stratagem.segmenter/1` (JSON):
/// ```json
/// { "format": "stratagem.segmenter/1",
///   "features": {"half_window_seconds": 0.1, "pause_speed": 0.02, "still_speed": 0.01,
///                "still_angular_speed": 0.05, "still_joint_speed": 0.05,
///                "still_force_rate": 0.1, "context": 3, "context_step_seconds": 0.1},
///   "feature_names": ["min_speed@-3", "..."],
///   "mean": [0.4, "..."], "scale": [0.2, "..."], "weights": [-1.3, "..."], "bias": -0.7 }
/// ```
/// `feature_names` are those the `features` options give; `mean`, `scale` (> 0) and `weights`
/// have one number per name. Every key is required; unknown keys are an error.

#include <Eigen/Core>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "stratagem/learning/demonstration.h"
#include "stratagem/learning/keyframe_features.h"

namespace stratagem::learning {

/// A trained keyframe model: feature options, names, standardisation and logistic weights.
struct SegmenterModel {
  KeyframeFeatureOptions features;         ///< how the features are computed
  std::vector<std::string> feature_names;  ///< keyframeFeatureNames(features)
  Eigen::VectorXd mean;                    ///< training mean of each feature
  Eigen::VectorXd scale;                   ///< training standard deviation (1 if constant), > 0
  Eigen::VectorXd weights;                 ///< logistic weight of each standardised feature
  double bias = 0.0;                       ///< logistic intercept
};

/// How the segmenter is trained.
struct SegmenterTrainingOptions {
  KeyframeFeatureOptions features;    ///< the features the model uses
  double label_margin_seconds = 0.1;  ///< a time within it of a true keyframe is positive
  double l2 = 1e-3;                   ///< L2 weight on the weights (not the bias), >= 0
  int max_iterations = 50;            ///< Newton iterations, > 0
  double tolerance = 1e-8;            ///< stop when the largest Newton step component is below
};

/// How keyframes are picked from the node probabilities.
struct KeyframeDetectionOptions {
  double threshold = 0.5;               ///< least probability of a detected keyframe
  double min_separation_seconds = 0.5;  ///< least time between two keyframes, seconds
  /// Half-window of the moving mean under which keyframeEvents looks for a rest, seconds (> 0).
  double rest_half_window_s = 0.1;
};

/// One keyframe event of a demonstration.
struct KeyframeEvent {
  std::size_t sample = 0;  ///< where the node is placed
  double strength = 0;     ///< the node probability at the event's peak
};

/// How well detected keyframes match true ones.
struct KeyframeScore {
  int matched = 0;         ///< detections paired one-to-one with a true keyframe within margin
  double precision = 0.0;  ///< matched / detections (1 when there are none)
  double recall = 0.0;     ///< matched / true keyframes (1 when there are none)
  double f1 = 0.0;         ///< harmonic mean of precision and recall (0 when both are 0)
};

/// Trains the model on `demos`, each with true keyframes. Throws UsageError for an empty list,
/// a demonstration without keyframes, options out of range, or labels of one class only.
SegmenterModel trainSegmenter(const std::vector<Demonstration>& demos,
                              const SegmenterTrainingOptions& options = {});

/// The probability, per time point of `demo`, that it is a node. Throws UsageError when the
/// model's names, mean, scale and weights do not fit its feature options, and as
/// keyframeFeatures does.
std::vector<double> nodeProbabilities(const SegmenterModel& model, const Demonstration& demo);

/// The sample indices of the events of the node probabilities `p` at `times` (same length,
/// increasing), in time order, neither at the first nor the last sample (an event's strength is
/// p at its sample). A keyframe is a pause or a slow turn, so p
/// stays high for a while there and noise gives that plateau several local maxima: every
/// maximal run of samples at or above options.threshold is one event, runs less than
/// options.min_separation_seconds apart are merged, and the event lies at the run's largest p
/// (of equal ones, the one nearest the middle of them). A run that begins at the first sample
/// or ends at the last is no event: it is the pause at the start or the end, whose nodes are
/// those samples. Every local maximum below the threshold outside the runs is an event too (a
/// weak keyframe).
std::vector<std::size_t> probabilityPeaks(const std::vector<double>& p,
                                          const std::vector<double>& times,
                                          const KeyframeDetectionOptions& options);

/// The events of probabilityPeaks for `demo` and its node probabilities `p`, each placed where
/// the demonstration rests within the event's run of high probability: the middle of the
/// longest part of the run over which every recorded pose and hand joint stays within its noise
/// (estimated from the demonstration). The run of a stop also holds the slow end of the motion
/// into it and the slow start of the one out, and its strongest probability can lie where a
/// long approach still creeps, millimetres off its rest. An event without such a rest (a slow
/// turn, a weak peak) stays at its peak. Throws UsageError for a `p` of another length.
std::vector<KeyframeEvent> keyframeEvents(const Demonstration& demo, const std::vector<double>& p,
                                          const KeyframeDetectionOptions& options = {});

/// The keyframe times of `demo`, increasing: its first and last times always, and every event
/// of keyframeEvents at or above the threshold, strongest first, that lies at least the
/// minimum separation from every keyframe already taken (non-maximum suppression).
std::vector<double> detectKeyframes(const SegmenterModel& model, const Demonstration& demo,
                                    const KeyframeDetectionOptions& options = {});

/// A detected keyframe paired with a true one.
struct KeyframePair {
  std::size_t detected = 0;  ///< index into the detections
  std::size_t truth = 0;     ///< index into the true keyframes
};

/// Pairs each detection, in time order, with the nearest unpaired true keyframe within
/// `margin_seconds`; the pairs in the detections' time order.
std::vector<KeyframePair> pairKeyframes(const std::vector<double>& detected,
                                        const std::vector<double>& truth, double margin_seconds);

/// Scores the pairing of pairKeyframes.
KeyframeScore scoreKeyframes(const std::vector<double>& detected, const std::vector<double>& truth,
                             double margin_seconds);

/// The model's detection scored over the inner keyframes (the first and last times, always
/// nodes, are not scored) of all `demos` together; each needs its true keyframes (UsageError
/// otherwise).
KeyframeScore scoreDetection(const SegmenterModel& model, const std::vector<Demonstration>& demos,
                             const KeyframeDetectionOptions& detection, double margin_seconds);

/// Writes `model` to `file` as `stratagem.segmenter/1` (numbers exact). Throws UsageError for
/// a model that does not fit its feature options, InputError when the file cannot be written.
void saveSegmenter(const SegmenterModel& model, const std::filesystem::path& file);

/// The largest `context` a segmenter file may give (neighbours each side; the model has 6 * (2 *
/// context + 1) features).
inline constexpr int kMaxSegmenterContext = 100;
/// The largest segmenter file read, bytes (16 MiB).
inline constexpr std::uintmax_t kMaxSegmenterBytes = 16u << 20;

/// Reads a `stratagem.segmenter/1` file. Throws InputError with the file and key for an
/// unreadable file or one larger than kMaxSegmenterBytes, invalid JSON (a number too large for a
/// double included), a wrong format, a missing, unknown or mistyped key, a number that is not
/// finite, options out of range (`context` in [0, kMaxSegmenterContext]), feature names other
/// than the options give, a length that differs from the names', or a scale that is not > 0.
SegmenterModel loadSegmenter(const std::filesystem::path& file);

}  // namespace stratagem::learning
