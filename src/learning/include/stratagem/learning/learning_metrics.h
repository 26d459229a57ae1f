#pragma once
/// @file How well learning recovered a known truth: keyframe F1 and timing, the overlap of a
/// learned and a true region of one constrained object, and the share of a held-back
/// demonstration that the learned constraints hold.
///
/// Region overlap is a Monte Carlo estimate. Both regions are expressed in one frame: their own
/// when they name the same frame, else the world, their frames resolved in a demonstration's
/// scene at a given time (framePose of constrained_values.h). Seeded samples are drawn uniformly in
/// a domain that bounds both regions, and each is tested with the constraints module's regions
/// (makeRegion, after the frame change of frame_change.h), so inside means what it means to the
/// planner and the validator. The domain depends on the quantity:
/// - position, and the vector quantities unless both regions are cones: the axis-aligned box
///   around both regions' bounding boxes (an unbounded side is cut at
///   OverlapOptions::unbounded_extent in the region's own frame);
/// - axis_x/y/z (unit vectors), and velocity, force and torque when both regions are cones on
///   their direction: the unit sphere;
/// - orientation: the rpy box around both angle boxes when both region frames coincide, else
///   rotations uniform over SO(3);
/// - joints: the box around both joint boxes.
/// IoU = samples in both / samples in either (0 when no sample is in either). The volume
/// ratio is learned volume / true volume as the regions measure them (Region::volume, an
/// unbounded region cut as above).
///
/// Coverage: a held-back demonstration, its samples split at its node times (the samples
/// nearest them, as strategy_learning.h splits them), is measured with constrainedValues of
/// constrained_values.h in each constraint's frame and tested against the constraint's region
/// at its offset (the constraints module's frame change and regions). An arc's sample is
/// inside when every constraint of the arc holds on it (an arc without constraints holds every
/// sample); a node's sample, the one nearest its time, when every constraint of the node does.
///
/// Allowance: how much of a true constraint c a set L of learned constraints allows, counting
/// equivalent forms (a true orientation box against learned axis cones). Each of S seeded
/// samples (OverlapOptions::samples) picks a demonstration sample uniformly from a segment (a
/// node: its one sample), draws a value x uniformly in c's region (rejection sampling in the
/// domain regionOverlap uses for c's quantity, c's frame resolved at that sample) and moves
/// the rigid body that carries c's object (rigidBodyOf; a feature's whole object with it)
/// minimally so that c's quantity of c's object in c's frame (as it stands) equals x:
/// - position: the body is translated;
/// - axis_x/y/z: the body is turned about the entity's origin by the shortest rotation taking
///   the entity's axis to x;
/// - orientation: the entity's rotation is set to x, its origin kept.
/// The sample is allowed when every constraint of L holds on the moved state: a position,
/// orientation or axis constraint whose object or frame lies on the moved body is measured on
/// the moved world poses; the others, and velocity, force and joint constraints, on the
/// unmoved sample. Quantities that cannot be moved so (velocity, force, torque, joints) are
/// scored by the same rule restricted to L's constraints of c's object and quantity, tested
/// on x itself. Allowance = allowed samples / samples: 1 when L is empty (nothing is
/// forbidden), and 1 when c's region cannot be sampled (constraints::kMaxRejectionDraws draws
/// in a row miss it: nothing of it to forbid). Membership and frame change are the constraints
/// module's, as for holdsOn and regionOverlap.
///
/// Success shares of n trials are bounded by the exact (Clopper–Pearson) two-sided interval.

#include <Eigen/Core>
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "stratagem/learning/demonstration.h"
#include "stratagem/learning/segmenter.h"
#include "stratagem/strategy/strategy_graph.h"

namespace stratagem::learning {

/// Detected keyframes against the true ones: the one-to-one score and the timing of the pairs.
struct KeyframeAccuracy {
  KeyframeScore score;  ///< F1, precision, recall within the margin
  /// Mean |detected - true| of the matched pairs, seconds; 0 when nothing matched.
  double mean_timing_error_seconds = 0.0;
};

/// Scores `detected` against `truth` with pairKeyframes within `margin_seconds`.
KeyframeAccuracy keyframeAccuracy(const std::vector<double>& detected,
                                  const std::vector<double>& truth, double margin_seconds);

/// How regionOverlap samples.
struct OverlapOptions {
  int samples = 40000;     ///< Monte Carlo samples, > 0
  std::uint64_t seed = 1;  ///< the same seed gives the same estimate
  /// Where an unbounded region is cut, in its own frame: |component| <= this, in the
  /// quantity's units (metres for positions); > 0.
  double unbounded_extent = 2.0;
};

/// The overlap of a learned and a true region of the same constrained object and quantity.
struct RegionOverlap {
  double iou = 0.0;             ///< Monte Carlo intersection over union, in [0, 1]
  double volume_ratio = 0.0;    ///< learned volume / true volume (inf when the true one is 0)
  double learned_volume = 0.0;  ///< the learned region's volume
  double true_volume = 0.0;     ///< the true region's volume
  int samples_in_either = 0;    ///< samples inside at least one region (the IoU's support)
};

/// The overlap of `learned` and `truth`, both in one frame (their common frame when they name
/// the same one). Throws UsageError when they measure different objects or quantities, when
/// their frames differ (use the overload with a demonstration), and for options out of range;
/// throws as makeRegion does (UsageError) for regions that do not fit the quantity.
RegionOverlap regionOverlap(const strategy::DomainConstraint& learned,
                            const strategy::DomainConstraint& truth,
                            const OverlapOptions& options = {});

/// The overlap of `learned` and `truth`, compared in the world of `demo` at its sample nearest
/// `time` when their frames differ (framePose of constrained_values.h), as the overload above
/// otherwise. Throws InputError as framePose does for a frame that `demo` does not have,
/// UsageError for a demonstration without samples, and as the overload above.
RegionOverlap regionOverlap(const strategy::DomainConstraint& learned,
                            const strategy::DomainConstraint& truth, const Demonstration& demo,
                            double time, const OverlapOptions& options = {});

/// Per value, whether it lies in the constraint's region at its offset: values as
/// constrainedValues measures them in the constraint's frame. Throws UsageError as makeRegion
/// does for a region that does not fit the quantity.
std::vector<char> holdsOn(const strategy::DomainConstraint& constraint,
                          std::span<const Eigen::VectorXd> values);

/// How much of a demonstration one arc's or node's constraints hold.
struct SegmentCoverage {
  std::string from;  ///< node id of the arc's start (the node's id for a node)
  std::string to;    ///< node id of the arc's end (the node's id for a node)
  int samples = 0;   ///< samples tested
  int inside = 0;    ///< of those, samples on which every constraint holds
};

/// How much of a demonstration a learned strategy's constraints hold.
struct Coverage {
  std::vector<SegmentCoverage> arcs;   ///< per arc, in the strategy's order
  std::vector<SegmentCoverage> nodes;  ///< per node with constraints, in the strategy's order
  int samples = 0;                     ///< every sample tested (arcs' and nodes')
  int inside = 0;                      ///< of those, the samples inside
  double share = 1.0;                  ///< inside / samples (1 when nothing was tested)
};

/// The coverage of `demo` by `learned` (a strategy whose arcs join its nodes in time order),
/// `keyframes` the demonstration's time of each node of `learned`, in node order. Throws
/// UsageError when the keyframes do not match the nodes in number or decrease along an arc,
/// for a sub-strategy arc; InputError as constrainedValues does for an object or frame that
/// `demo` does not have; UsageError as makeRegion does for a region that does not fit.
Coverage demonstrationCoverage(const strategy::StrategyGraph& learned, const Demonstration& demo,
                               const std::vector<double>& keyframes);

/// The share of `truth`'s region that `learned` (none null) allows, as the file comment says, the
/// samples drawn from the samples of `demo` nearest `from_time` to nearest `to_time` (seconds;
/// equal times: a node's one sample), seeded by options.seed, the domain cut at
/// options.unbounded_extent. In [0, 1]. Throws UsageError for options out of range, from_time
/// > to_time or a demonstration without samples; InputError as framePose and
/// constrainedValues do for an object or frame that `demo` does not have; UsageError as
/// makeRegion does for a region that does not fit its quantity.
double constraintAllowance(const strategy::DomainConstraint& truth,
                           std::span<const strategy::DomainConstraint* const> learned,
                           const Demonstration& demo, double from_time, double to_time,
                           const OverlapOptions& options = {});

/// The lower end of the exact (Clopper–Pearson) two-sided `confidence` interval of a success
/// probability from `successes` of `trials`: the (1 - confidence) / 2 quantile of
/// Beta(successes, trials - successes + 1); 0 when successes == 0. Throws UsageError unless
/// 0 <= successes <= trials and 0 < confidence < 1.
double clopperPearsonLower(int successes, int trials, double confidence = 0.95);

/// The upper end of that interval: the (1 + confidence) / 2 quantile of Beta(successes + 1,
/// trials - successes); 1 when successes == trials. Throws as clopperPearsonLower does.
double clopperPearsonUpper(int successes, int trials, double confidence = 0.95);

}  // namespace stratagem::learning
