#include "stratagem/learning/alignment.h"

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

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
      !(options.detection.min_separation_seconds >= 0))
    throw UsageError(
        "alignDemonstrations: descriptor_sigma > 0, max_refinements >= 0 and a minimum "
        "separation >= 0 are required");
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
    keep(entity + ".path", cumulativeShare(n, options.still_path_metres / 10,
                                           options.still_path_metres, [&](auto a, auto b) {
                                             return (poses[b].position - poses[a].position).norm();
                                           }));
    keep(entity + ".rotation",
         cumulativeShare(n, options.still_rotation_radians / 10, options.still_rotation_radians,
                         [&](auto a, auto b) {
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

/// The first and last samples and every event of probabilityPeaks in between, with its
/// evidence (0 at the ends).
Candidates candidates(const Demonstration& demo, const std::vector<double>& p,
                      const KeyframeDetectionOptions& detection,
                      const std::map<std::string, std::vector<double>>& levels,
                      const std::vector<std::string>& names) {
  Candidates c;
  c.samples.push_back(0);
  c.evidence.push_back(0.0);
  for (const std::size_t sample : probabilityPeaks(p, demo.times, detection)) {
    c.samples.push_back(sample);
    c.evidence.push_back(logOdds(p[sample]));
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

/// The best placement of `nodes` nodes (first and last candidates fixed) by dynamic
/// programming: summed inner evidence, plus each segment's agreement with its consensus row
/// when `consensus` is not empty. Infeasible (score -inf, no nodes) when the candidates cannot
/// hold them at the separation.
Placement place(const Candidates& c, int nodes, const std::vector<Eigen::VectorXd>& consensus,
                double separation, double sigma) {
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
            consensus.empty() ? 0.0 : agreement(c, q, j, consensus[i - 1], sigma);
        const double value = best[i - 1][q] + segment + c.evidence[j];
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

/// The K with the best total evidence, from 2 up to two more than the most detections, and
/// the total evidence of each K tried.
int consensusNodes(const std::vector<Candidates>& all, const Alignment& alignment,
                   const AlignmentOptions& options, std::vector<double>& evidence_by_nodes) {
  std::size_t most = 0;
  for (const auto& d : alignment.detected) most = std::max(most, d.size());
  int chosen = 2;
  for (int k = 2; k <= static_cast<int>(most) + 2; ++k) {
    double total = 0.0;
    for (const Candidates& c : all)
      total += place(c, k, {}, options.detection.min_separation_seconds, 1.0).score;
    if (total == kInfeasible) break;
    evidence_by_nodes.push_back(total);
    if (total > evidence_by_nodes[static_cast<std::size_t>(chosen - 2)]) chosen = k;
  }
  return chosen;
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

/// Places every demonstration's nodes; throws when one cannot hold them.
std::vector<Placement> placeAll(const std::vector<Candidates>& all,
                                const std::vector<Demonstration>& demos, int nodes,
                                const std::vector<Eigen::VectorXd>& consensus,
                                const AlignmentOptions& options) {
  std::vector<Placement> placements;
  for (std::size_t i = 0; i < all.size(); ++i) {
    placements.push_back(place(all[i], nodes, consensus, options.detection.min_separation_seconds,
                               options.descriptor_sigma));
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

/// Steps 3 and 4 of the file comment: placement by evidence, then refined by the consensus of
/// the segment descriptors; records the result in `alignment`.
void placeAndRefine(const std::vector<Candidates>& all, const std::vector<Demonstration>& demos,
                    const AlignmentOptions& options, Alignment& alignment) {
  std::vector<Placement> placements = placeAll(all, demos, alignment.nodes, {}, options);
  std::vector<Eigen::VectorXd> consensus;
  const int rounds = demos.size() > 1 ? options.max_refinements : 0;
  for (int round = 0; round < rounds; ++round) {
    consensus = consensusDescriptors(all, placements);
    std::vector<Placement> refined = placeAll(all, demos, alignment.nodes, consensus, options);
    ++alignment.refinements;
    const bool settled = sameNodes(refined, placements);
    placements = std::move(refined);
    if (settled) break;
  }
  for (const Eigen::VectorXd& c : consensus) alignment.consensus.emplace_back(c.begin(), c.end());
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
    alignment.nodes = options.nodes
                          ? *options.nodes
                          : consensusNodes(all, alignment, options, alignment.evidence_by_nodes);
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
