#pragma once
/// @file Alignment of several demonstrations of one task to one node sequence (paper section
/// VI): the same number K of nodes in every demonstration, node i of each the same event.
///
/// How it is decided (deterministic: no randomness, ties go to the earlier choice):
/// 1. Per demonstration, the segmenter's node probability p(t) (nodeProbabilities) and its
///    plain detection (detectKeyframes, kept in Alignment::detected). The candidate node times
///    are the demonstration's first and last times and every event of keyframeEvents in
///    between (above the threshold or not: a weak keyframe is still a peak), each where the
///    demonstration rests within its run; a node's evidence is the log-odds log(p / (1 - p))
///    of the event's strength, clamped to +-kMaxNodeEvidence.
/// 2. K: AlignmentOptions::nodes when given; else by AlignmentOptions::node_count:
///    - kMajority (the default): each demonstration's own K, the K of the best evidence of its
///      K - 2 inner nodes (ordered, at least the detection's minimum separation apart and from
///      both ends; a peak above p = 0.5 adds evidence, one below costs it; ties to the smaller
///      K), and K the median of those (with an even count, of the two middle ones the one of
///      better total evidence), at most the largest K every demonstration can hold. One
///      demonstration's strong spurious stop is then one vote, not a node for all of them,
///      and a short true pause counts when most demonstrations show it;
///    - kEvidence: the K with the best total evidence, the sum over the demonstrations of their
///      best evidence for K. A few demonstrations' strong spurious stops can outweigh the
///      others' weak cost of an extra node (seed 8 of the README: 7 nodes for 6).
/// 3. Per demonstration, the K - 2 inner nodes with the best evidence (dynamic programming over
///    the candidates, order and separation as above). Then, with several demonstrations and
///    AlignmentOptions::phase_sigma > 0, drawn to a common phase: each node's phase (its time
///    as a share of its demonstration's) has the consensus phase, the median over the
///    demonstrations, and each demonstration is placed again maximising its evidence plus
///    -(phase - consensus)^2 / (2 phase_sigma^2) per inner node, the consensus recomputed,
///    until nothing changes (at most 5 rounds). A demonstration whose strong spurious stop and
///    weak true node shift every later node by one is then placed like the others.
/// 4. Correspondence by what the segments look like. A segment's descriptor holds, for each
///    pose entity that moves, the share of its path length and of its rotation angle that lies
///    in the segment; for each hand G<n> whose mean joint value changes, the segment's change
///    of it divided by its range; for each force sensor whose magnitude changes, likewise
///    (a path is counted in steps of at least a tenth of AlignmentOptions::still_path_metres
///    from the last counted point, a rotation likewise, so that noise does not add up). The
///    consensus descriptor of segment i is the per-component median over the demonstrations. Each
///    demonstration is then placed again maximising its evidence plus the agreement of its segments
///    with the consensus, -|d - c|^2 / (2 sigma^2) per segment, and the consensus recomputed, until
///    nothing changes (at most max_refinements rounds). A spurious or a missed peak in one
///    demonstration thereby does not shift its later nodes: the placement whose segments look like
///    everyone else's wins. Off by default (AlignmentOptions::max_refinements).
/// A single demonstration without AlignmentOptions::nodes is plain detection (its keyframes
/// are detectKeyframes'); with `nodes`, steps 3 and 4 as above.

#include <optional>
#include <string>
#include <vector>

#include "stratagem/learning/demonstration.h"
#include "stratagem/learning/segmenter.h"

namespace stratagem::learning {

/// Largest magnitude of a node's evidence (log-odds), so that p = 0 or 1 stays finite.
inline constexpr double kMaxNodeEvidence = 20.0;

/// How the node count is chosen (file comment, step 2).
enum class NodeCountRule {
  kMajority,  ///< the median of the demonstrations' own node counts
  kEvidence,  ///< the best summed evidence
};

/// How demonstrations are aligned.
struct AlignmentOptions {
  /// Threshold of the plain detections and the minimum separation of all nodes.
  KeyframeDetectionOptions detection;
  std::optional<int> nodes;  ///< K (>= 2) for every demonstration; consensus if unset
  NodeCountRule node_count = NodeCountRule::kMajority;  ///< the consensus rule
  double descriptor_sigma = 0.05;  ///< sigma of the segment agreement term, > 0
  /// Sigma of the phase agreement term (step 3), a share of the demonstration's duration;
  /// >= 0, 0: no phase consensus.
  double phase_sigma = 0.05;
  /// Rounds of step 4, >= 0; 0 (the default): evidence alone. The refinement puts right a
  /// demonstration with an extra stop among ones that agree, but path shares mislead it on
  /// paths that wander (planned ones, several metres of hand path for half a metre's move):
  /// on 10 demo-gen pour-ins it cut the keyframe F1 from 0.78 to 0.55.
  int max_refinements = 0;
  double still_path_metres = 0.02;      ///< an entity whose whole path is shorter does not move
  double still_rotation_radians = 0.1;  ///< likewise for its total rotation angle
  double still_joint_radians = 0.05;    ///< a hand whose mean joint value ranges less is still
  double still_force_newtons = 0.5;     ///< a sensor whose force magnitude ranges less is still
};

/// The aligned node sequence and what explains it.
struct Alignment {
  /// Per demonstration (in input order): one time per common node, K >= 2, increasing; the
  /// first and last are the demonstration's first and last times.
  std::vector<std::vector<double>> keyframes;
  int nodes = 0;  ///< K
  /// Per demonstration: the plain detection (detectKeyframes with AlignmentOptions::detection).
  std::vector<std::vector<double>> detected;
  /// Per demonstration, per node: the node probability at the aligned time.
  std::vector<std::vector<double>> probabilities;
  /// Per demonstration: its evidence (summed inner-node log-odds) plus its segments' agreement
  /// with the consensus (0 when there is one demonstration or no refinement).
  std::vector<double> scores;
  /// The total evidence of each K tried when K was chosen by consensus, from K = 2 (empty when
  /// AlignmentOptions::nodes was given or there is one demonstration).
  std::vector<double> evidence_by_nodes;
  /// Per demonstration, its own K (kMajority only; empty otherwise).
  std::vector<int> own_nodes;
  std::vector<std::string> descriptor_names;  ///< "Cup.path", "Cup.rotation", "G1.aperture", ...
  /// Per segment (K - 1): the consensus descriptor, one value per descriptor name.
  std::vector<std::vector<double>> consensus;
  int refinements = 0;  ///< rounds of step 4 that were run
  /// Per node, the consensus phase of step 3 (empty when it was not run).
  std::vector<double> phases;
};

/// Aligns `demos` to one node sequence as the file comment says. Throws UsageError for no
/// demonstrations, options out of range (nodes < 2, sigma <= 0, negative refinements) or a
/// model that does not fit its features; InputError (naming the demonstration) when a
/// demonstration is too short or has too few candidate peaks to hold K nodes at the minimum
/// separation.
Alignment alignDemonstrations(const SegmenterModel& model, const std::vector<Demonstration>& demos,
                              const AlignmentOptions& options = {});

}  // namespace stratagem::learning
