#include "stratagem/learning/alignment.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <numeric>

#include "stratagem/core/error.h"

namespace stratagem::learning {
namespace {

constexpr double kInfeasible = -std::numeric_limits<double>::infinity();

/// A demonstration prepared for alignment: its candidate node times and, per candidate, the
/// evidence and the descriptor levels (a segment's descriptor is the difference of the levels
/// at its ends).
struct Candidates {
  std::vector<std::size_t> samples;  ///< sample index of each candidate, increasing
  std::vector<double> times;         ///< seconds
  std::vector<double> evidence;      ///< log-odds; 0 for the first and last
  Eigen::MatrixXd levels;            ///< one row per candidate, one column per descriptor name
};

/// Node indices into the candidates, and the score of the placement.
struct Placement {
  std::vector<std::size_t> nodes;
  double score = kInfeasible;
};

void checkOptions(const AlignmentOptions& options) {
  if (options.nodes && *options.nodes < 2)
    throw UsageError("alignDemonstrations: nodes must be >= 2");
  if (!(options.descriptor_sigma > 0) || options.max_refinements < 0 ||
      !(options.phase_sigma >= 0) || !std::isfinite(options.phase_sigma) ||
      !(options.detection.min_separation_seconds >= 0))
    throw UsageError(
        "alignDemonstrations: descriptor_sigma > 0, phase_sigma >= 0, max_refinements >= 0 and a "
        "minimum separation >= 0 are required");
}

double logOdds(double p) {
  return std::clamp(std::log(p) - std::log1p(-p), -kMaxNodeEvidence, kMaxNodeEvidence);
}

/// The motion of a series counted in steps of at least `step` (distance from the last counted
/// point), cumulative per sample and divided by its total; empty when the total is below
/// `still`.
template <typename Distance>
std::vector<double> cumulativeShare(std::size_t samples, double step, double still,
                                    const Distance& distance) {
  std::vector<double> total(samples, 0.0);
  std::size_t anchor = 0;
  for (std::size_t i = 1; i < samples; ++i) {
    const double d = distance(anchor, i);
    total[i] = total[i - 1] + (d >= step ? d : 0.0);
    if (d >= step) anchor = i;
  }
  if (total.back() < still) return {};
  for (double& v : total) v /= total.back();
  return total;
}

/// A series divided by its range (max - min); empty when the range is below `still`.
std::vector<double> rangeScaled(std::vector<double> values, double still) {
  const auto [lo, hi] = std::minmax_element(values.begin(), values.end());
  const double range = *hi - *lo;
  if (range < still) return {};
  for (double& v : values) v /= range;
  return values;
}

/// The descriptor levels of every sample of `demo`, by descriptor name (only the entities,
/// hands and sensors that move).
std::map<std::string, std::vector<double>> descriptorLevels(const Demonstration& demo,
                                                            const AlignmentOptions& options) {
  std::map<std::string, std::vector<double>> levels;
  const std::size_t n = demo.times.size();
  const auto keep = [&](const std::string& name, std::vector<double> series) {
    if (!series.empty()) levels[name] = std::move(series);
  };
  for (const auto& [entity, poses] : demo.poses) {
    keep(entity + ".path",
         cumulativeShare(n, options.still_path_metres / 10, options.still_path_metres,
                         [&poses = poses](auto a, auto b) {
                           return (poses[b].position - poses[a].position).norm();
                         }));
    keep(entity + ".rotation",
         cumulativeShare(n, options.still_rotation_radians / 10, options.still_rotation_radians,
                         [&poses = poses](auto a, auto b) {
                           return poses[a].orientation.angularDistance(poses[b].orientation);
                         }));
  }
  for (const auto& [hand, joints] : demo.joints) {
    std::vector<double> mean(n);
    for (std::size_t i = 0; i < n; ++i) mean[i] = joints[i].mean();
    keep(hand + ".aperture", rangeScaled(std::move(mean), options.still_joint_radians));
  }
  for (const auto& [sensor, forces] : demo.forces) {
    std::vector<double> magnitude(n);
    for (std::size_t i = 0; i < n; ++i) magnitude[i] = forces[i].norm();
    keep(sensor + ".force", rangeScaled(std::move(magnitude), options.still_force_newtons));
  }
  return levels;
}

/// The first and last samples and every event of keyframeEvents in between, with its
/// evidence (0 at the ends).
Candidates candidates(const Demonstration& demo, const std::vector<double>& p,
                      const KeyframeDetectionOptions& detection,
                      const std::map<std::string, std::vector<double>>& levels,
                      const std::vector<std::string>& names) {
  Candidates c;
  c.samples.push_back(0);
  c.evidence.push_back(0.0);
  for (const KeyframeEvent& event : keyframeEvents(demo, p, detection)) {
    c.samples.push_back(event.sample);
    c.evidence.push_back(logOdds(event.strength));
  }
  c.samples.push_back(p.size() - 1);
  c.evidence.push_back(0.0);
  const auto m = static_cast<Eigen::Index>(c.samples.size());
  c.levels = Eigen::MatrixXd::Zero(m, static_cast<Eigen::Index>(names.size()));
  for (Eigen::Index j = 0; j < m; ++j) {
    const std::size_t s = c.samples[static_cast<std::size_t>(j)];
    c.times.push_back(demo.times[s]);
    for (std::size_t d = 0; d < names.size(); ++d) {
      const auto it = levels.find(names[d]);
      if (it != levels.end()) c.levels(j, static_cast<Eigen::Index>(d)) = it->second[s];
    }
  }
  return c;
}

/// The agreement of the segment between candidates a and b with `consensus`.
double agreement(const Candidates& c, std::size_t a, std::size_t b,
                 const Eigen::VectorXd& consensus, double sigma) {
  const auto ia = static_cast<Eigen::Index>(a), ib = static_cast<Eigen::Index>(b);
  return -(c.levels.row(ib) - c.levels.row(ia) - consensus.transpose()).squaredNorm() /
         (2 * sigma * sigma);
}

/// The consensus a placement is drawn to (both may be empty: evidence alone).
struct Consensus {
  std::vector<Eigen::VectorXd> descriptors;  ///< per segment (step 4)
  double descriptor_sigma = 1.0;
  std::vector<double> phases;  ///< per node, its time as a share of the demonstration's
  double phase_sigma = 1.0;
};

/// The phase term of node i on candidate j: -(phase - consensus)^2 / (2 sigma^2).
double phaseAgreement(const Candidates& c, std::size_t i, std::size_t j, const Consensus& to) {
  if (to.phases.empty()) return 0.0;
  const double span = c.times.back() - c.times.front();
  const double phase = (c.times[j] - c.times.front()) / span;
  const double off = phase - to.phases[i];
  return -off * off / (2 * to.phase_sigma * to.phase_sigma);
}

/// The best placement of `nodes` nodes (first and last candidates fixed) by dynamic
/// programming: summed inner evidence, plus each segment's agreement with the consensus
/// descriptors and each inner node's with the consensus phases, where given. Infeasible (score
/// -inf, no nodes) when the candidates cannot hold them at the separation.
Placement place(const Candidates& c, int nodes, const Consensus& consensus, double separation) {
  const std::size_t m = c.times.size(), k = static_cast<std::size_t>(nodes);
  std::vector<std::vector<double>> best(k, std::vector<double>(m, kInfeasible));
  std::vector<std::vector<std::size_t>> from(k, std::vector<std::size_t>(m, 0));
  best[0][0] = 0.0;
  for (std::size_t i = 1; i < k; ++i) {
    const bool last = i + 1 == k;
    for (std::size_t j = last ? m - 1 : 1; j < (last ? m : m - 1); ++j) {
      if (!last && c.times[m - 1] - c.times[j] < separation) break;
      for (std::size_t q = 0; q < j && c.times[j] - c.times[q] >= separation; ++q) {
        if (best[i - 1][q] == kInfeasible) continue;
        const double segment =
            consensus.descriptors.empty()
                ? 0.0
                : agreement(c, q, j, consensus.descriptors[i - 1], consensus.descriptor_sigma);
        const double phase = last ? 0.0 : phaseAgreement(c, i, j, consensus);
        const double value = best[i - 1][q] + segment + phase + c.evidence[j];
        if (value > best[i][j]) {
          best[i][j] = value;
          from[i][j] = q;
        }
      }
    }
  }
  Placement placement;
  placement.score = best[k - 1][m - 1];
  if (placement.score == kInfeasible) return placement;
  placement.nodes.assign(k, m - 1);
  for (std::size_t i = k - 1; i > 0; --i) placement.nodes[i - 1] = from[i][placement.nodes[i]];
  return placement;
}

[[noreturn]] void tooShort(const Demonstration& demo, int nodes, double separation) {
  throw InputError(SourceLocation{demo.name, 0, 0},
                   "the demonstration cannot hold " + std::to_string(nodes) + " nodes at least " +
                       std::to_string(separation) +
                       " s apart (too short or too few probability peaks)",
                   "nodes", std::to_string(nodes));
}

/// Per K from 2 up to two more than the most detections, each demonstration's best evidence
/// for K (its best placement), until some demonstration cannot hold K.
std::vector<std::vector<double>> scoresByNodes(const std::vector<Candidates>& all,
                                               const Alignment& alignment,
                                               const AlignmentOptions& options) {
  std::size_t most = 0;
  for (const auto& d : alignment.detected) most = std::max(most, d.size());
  std::vector<std::vector<double>> scores;
  for (int k = 2; k <= static_cast<int>(most) + 2; ++k) {
    std::vector<double> row;
    for (const Candidates& c : all)
      row.push_back(place(c, k, {}, options.detection.min_separation_seconds).score);
    if (std::find(row.begin(), row.end(), kInfeasible) != row.end()) break;
    scores.push_back(std::move(row));
  }
  return scores;
}

/// The index of the best value (ties to the earlier).
std::size_t bestIndex(const std::vector<double>& values) {
  return static_cast<std::size_t>(std::max_element(values.begin(), values.end()) - values.begin());
}

/// The median of the demonstrations' own K (of the two middle ones with an even count, the one
/// of better total evidence).
int majorityNodes(const std::vector<int>& own, const std::vector<double>& evidence) {
  std::vector<int> sorted = own;
  std::sort(sorted.begin(), sorted.end());
  const std::size_t h = sorted.size() / 2;
  int k = sorted[h];
  if (sorted.size() % 2 == 0) {
    const int other = sorted[h - 1];
    if (evidence[static_cast<std::size_t>(other - 2)] >= evidence[static_cast<std::size_t>(k - 2)])
      k = other;
  }
  return k;
}

/// K by the rule of the options (file comment, step 2); records what explains it: the total
/// evidence of each K and, for the majority, each demonstration's own K (its best evidence
/// alone, ties to the smaller K).
int consensusNodes(const std::vector<Candidates>& all, const AlignmentOptions& options,
                   Alignment& alignment) {
  const std::vector<std::vector<double>> scores = scoresByNodes(all, alignment, options);
  if (scores.empty()) return 2;
  for (const std::vector<double>& row : scores)
    alignment.evidence_by_nodes.push_back(std::accumulate(row.begin(), row.end(), 0.0));
  if (options.node_count == NodeCountRule::kEvidence)
    return static_cast<int>(bestIndex(alignment.evidence_by_nodes)) + 2;
  for (std::size_t d = 0; d < all.size(); ++d) {
    std::vector<double> own;
    for (const std::vector<double>& row : scores) own.push_back(row[d]);
    alignment.own_nodes.push_back(static_cast<int>(bestIndex(own)) + 2);
  }
  return majorityNodes(alignment.own_nodes, alignment.evidence_by_nodes);
}

double median(std::vector<double> values) {
  std::sort(values.begin(), values.end());
  const std::size_t h = values.size() / 2;
  return values.size() % 2 ? values[h] : (values[h - 1] + values[h]) / 2;
}

/// Per segment, the per-component median of the demonstrations' segment descriptors.
std::vector<Eigen::VectorXd> consensusDescriptors(const std::vector<Candidates>& all,
                                                  const std::vector<Placement>& placements) {
  const std::size_t segments = placements.front().nodes.size() - 1;
  const Eigen::Index dims = all.front().levels.cols();
  std::vector<Eigen::VectorXd> consensus(segments, Eigen::VectorXd(dims));
  std::vector<double> values(all.size());
  for (std::size_t s = 0; s < segments; ++s)
    for (Eigen::Index d = 0; d < dims; ++d) {
      for (std::size_t i = 0; i < all.size(); ++i) {
        const auto a = static_cast<Eigen::Index>(placements[i].nodes[s]);
        const auto b = static_cast<Eigen::Index>(placements[i].nodes[s + 1]);
        values[i] = all[i].levels(b, d) - all[i].levels(a, d);
      }
      consensus[s][d] = median(values);
    }
  return consensus;
}

/// Per node, the median over the demonstrations of its time as a share of theirs.
std::vector<double> consensusPhases(const std::vector<Candidates>& all,
                                    const std::vector<Placement>& placements) {
  std::vector<double> phases;
  std::vector<double> values(all.size());
  for (std::size_t k = 0; k < placements.front().nodes.size(); ++k) {
    for (std::size_t i = 0; i < all.size(); ++i) {
      const std::vector<double>& t = all[i].times;
      values[i] = (t[placements[i].nodes[k]] - t.front()) / (t.back() - t.front());
    }
    phases.push_back(median(values));
  }
  return phases;
}

/// Places every demonstration's nodes; throws when one cannot hold them.
std::vector<Placement> placeAll(const std::vector<Candidates>& all,
                                const std::vector<Demonstration>& demos, int nodes,
                                const Consensus& consensus, const AlignmentOptions& options) {
  std::vector<Placement> placements;
  for (std::size_t i = 0; i < all.size(); ++i) {
    placements.push_back(place(all[i], nodes, consensus, options.detection.min_separation_seconds));
    if (placements.back().nodes.empty())
      tooShort(demos[i], nodes, options.detection.min_separation_seconds);
  }
  return placements;
}

bool sameNodes(const std::vector<Placement>& a, const std::vector<Placement>& b) {
  for (std::size_t i = 0; i < a.size(); ++i)
    if (a[i].nodes != b[i].nodes) return false;
  return true;
}

/// The descriptor names of every demonstration, sorted and unique.
std::vector<std::string> descriptorNames(
    const std::vector<std::map<std::string, std::vector<double>>>& levels) {
  std::vector<std::string> names;
  for (const auto& demo : levels)
    for (const auto& [name, series] : demo) names.push_back(name);
  std::sort(names.begin(), names.end());
  names.erase(std::unique(names.begin(), names.end()), names.end());
  return names;
}

/// Rounds of the phase consensus at most (step 3).
constexpr int kPhaseRounds = 5;

/// Re-places the demonstrations, each drawn to the consensus that `next` makes of the current
/// placements, until nothing changes or `rounds` are done; returns the rounds run.
template <typename NextConsensus>
int refine(const std::vector<Candidates>& all, const std::vector<Demonstration>& demos,
           const AlignmentOptions& options, int nodes, int rounds,
           std::vector<Placement>& placements, Consensus& consensus, const NextConsensus& next) {
  int done = 0;
  for (; done < rounds; ++done) {
    next(placements, consensus);
    std::vector<Placement> refined = placeAll(all, demos, nodes, consensus, options);
    const bool settled = sameNodes(refined, placements);
    placements = std::move(refined);
    if (settled) return done + 1;
  }
  return done;
}

/// Steps 3 and 4 of the file comment: placement by evidence drawn to the consensus phases, then
/// refined by the consensus of the segment descriptors; records the result in `alignment`.
void placeAndRefine(const std::vector<Candidates>& all, const std::vector<Demonstration>& demos,
                    const AlignmentOptions& options, Alignment& alignment) {
  std::vector<Placement> placements = placeAll(all, demos, alignment.nodes, {}, options);
  Consensus consensus;
  consensus.descriptor_sigma = options.descriptor_sigma;
  consensus.phase_sigma = options.phase_sigma;
  const bool several = demos.size() > 1;
  if (several && options.phase_sigma > 0)
    refine(
        all, demos, options, alignment.nodes, kPhaseRounds, placements, consensus,
        [&](const std::vector<Placement>& p, Consensus& c) { c.phases = consensusPhases(all, p); });
  alignment.refinements =
      refine(all, demos, options, alignment.nodes, several ? options.max_refinements : 0,
             placements, consensus, [&](const std::vector<Placement>& p, Consensus& c) {
               c.descriptors = consensusDescriptors(all, p);
             });
  alignment.phases = consensus.phases;
  for (const Eigen::VectorXd& c : consensus.descriptors)
    alignment.consensus.emplace_back(c.begin(), c.end());
  for (std::size_t i = 0; i < all.size(); ++i) {
    std::vector<double> times;
    for (const std::size_t j : placements[i].nodes) times.push_back(all[i].times[j]);
    alignment.keyframes.push_back(std::move(times));
    alignment.scores.push_back(placements[i].score);
  }
}

}  // namespace

Alignment alignDemonstrations(const SegmenterModel& model, const std::vector<Demonstration>& demos,
                              const AlignmentOptions& options) {
  checkOptions(options);
  if (demos.empty()) throw UsageError("alignDemonstrations: no demonstrations");
  Alignment alignment;
  std::vector<std::vector<double>> probabilities;
  std::vector<std::map<std::string, std::vector<double>>> levels;
  for (const Demonstration& demo : demos) {
    if (demo.times.size() < 3 ||
        demo.times.back() - demo.times.front() < options.detection.min_separation_seconds)
      tooShort(demo, 2, options.detection.min_separation_seconds);
    probabilities.push_back(nodeProbabilities(model, demo));
    alignment.detected.push_back(detectKeyframes(model, demo, options.detection));
    levels.push_back(descriptorLevels(demo, options));
  }
  alignment.descriptor_names = descriptorNames(levels);
  std::vector<Candidates> all;
  for (std::size_t i = 0; i < demos.size(); ++i)
    all.push_back(candidates(demos[i], probabilities[i], options.detection, levels[i],
                             alignment.descriptor_names));

  if (demos.size() == 1 && !options.nodes) {
    alignment.keyframes = alignment.detected;
    alignment.nodes = static_cast<int>(alignment.detected.front().size());
    alignment.scores.push_back(0.0);
  } else {
    alignment.nodes = options.nodes ? *options.nodes : consensusNodes(all, options, alignment);
    placeAndRefine(all, demos, options, alignment);
  }
  for (std::size_t i = 0; i < demos.size(); ++i) {
    std::vector<double> p;
    for (const double t : alignment.keyframes[i]) {
      const auto at = std::lower_bound(demos[i].times.begin(), demos[i].times.end(), t);
      p.push_back(probabilities[i][static_cast<std::size_t>(at - demos[i].times.begin())]);
    }
    alignment.probabilities.push_back(std::move(p));
  }
  return alignment;
}

}  // namespace stratagem::learning
