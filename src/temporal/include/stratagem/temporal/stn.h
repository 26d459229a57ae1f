#pragma once
/// @file Simple temporal problems: difference bounds x_to - x_from <= bound, decided by
/// shortest paths (Floyd–Warshall, and an incremental O(n^2) insertion for search), with
/// negative cycles explained by the constraints they come from.

#include <cstddef>
#include <cstdint>
#include <optional>
#include <span>
#include <vector>

#include "stratagem/core/interval_union.h"
#include "stratagem/temporal/temporal_network.h"

namespace stratagem::temporal {

/// One difference bound x_to - x_from <= bound, in ticks. A bound >= kTickInfinity bounds
/// nothing; bounds must be > -kTickInfinity.
struct DifferenceBound {
  VarId from;  ///< the subtracted variable
  VarId to;    ///< the variable bounded from above
  Tick bound;  ///< the largest allowed x_to - x_from, ticks
  bool operator==(const DifferenceBound&) const = default;
};

/// The shortest-path closure of a growing set of tagged difference bounds over n variables:
/// distance(i, j) is the tightest implied bound on x_j - x_i (kTickInfinity when none).
/// Insertions can be undone to a mark (a trail), so a search can go back without copies.
/// Every edge carries a caller-chosen tag (e.g. a constraint index) used to explain cycles.
class DistanceMatrix {
 public:
  /// Where the trail stood; undo() goes back to it.
  struct Mark {
    std::size_t cells;  ///< trail length
    std::size_t edges;  ///< edge count
  };

  /// n variables and no bound; edge_capacity edges and 4 n^2 trail cells are preallocated.
  explicit DistanceMatrix(std::size_t variable_count, std::size_t edge_capacity = 0);

  /// Number of variables.
  std::size_t variableCount() const { return n_; }
  /// The tightest implied bound on x_to - x_from (kTickInfinity when unbounded).
  Tick distance(VarId from, VarId to) const { return cells_[from * n_ + to]; }
  /// Whether adding `bound` would keep the bounds consistent (O(1)).
  bool admits(const DifferenceBound& bound) const;

  /// Forgets every bound (the trail too).
  void clear();
  /// Replaces all bounds by `bounds` (tags[k] for bounds[k]) and closes them with
  /// Floyd–Warshall, O(n^3). Returns false when they are inconsistent; the distances are then
  /// meaningless until clear() or another closeAll().
  bool closeAll(std::span<const DifferenceBound> bounds, std::span<const std::uint32_t> tags);
  /// Adds one bound and updates every distance in O(n^2). When it would close a negative
  /// cycle, returns false and changes nothing (cycleTags() then explains why).
  bool insert(const DifferenceBound& bound, std::uint32_t tag);

  /// The current position of the trail.
  Mark mark() const { return {trail_.size(), edges_.size()}; }
  /// Removes every insertion made after `mark`.
  void undo(Mark mark);

  /// Appends the tags of the edges of a shortest path from -> to (none when from == to).
  /// Pre-condition: consistent and distance(from, to) finite.
  void appendPathTags(VarId from, VarId to, std::vector<std::uint32_t>& tags);
  /// Appends the tags of the negative cycle `bound` would close with the current bounds
  /// (the path to -> from; the bound's own tag is not added). Pre-condition: !admits(bound).
  void appendCycleTags(const DifferenceBound& bound, std::vector<std::uint32_t>& tags) {
    appendPathTags(bound.to, bound.from, tags);
  }

  /// An assignment satisfying every bound, with x_0 = 0: each variable with a lower bound at
  /// its earliest time -distance(i, 0); then each variable without one (in id order) at the
  /// value closest to 0 that the variables placed before allow. Tightens the matrix to that
  /// assignment (call undo() or clear() to go back). Pre-condition: consistent, n >= 1.
  std::vector<Tick> fixEarliestAssignment();

 private:
  struct Edge {
    DifferenceBound bound;
    std::uint32_t tag;
  };
  struct TrailCell {
    std::size_t index;
    Tick old_distance;
  };
  Tick& at(VarId from, VarId to) { return cells_[from * n_ + to]; }
  void relaxThrough(const DifferenceBound& bound);
  void buildAdjacency();

  std::size_t n_;
  std::vector<Tick> cells_;
  std::vector<Edge> edges_;
  std::vector<TrailCell> trail_;
  // Scratch of appendPathTags (breadth-first search over tight edges).
  std::vector<std::size_t> adjacency_start_;
  std::vector<std::size_t> adjacency_;
  std::vector<std::size_t> parent_edge_;
  std::vector<VarId> frontier_;
  std::vector<VarId> columns_;  ///< scratch of relaxThrough
};

/// The outcome of solving a simple temporal problem.
struct StnResult {
  bool consistent = false;  ///< whether every bound can hold at once
  /// When consistent: a tick per variable, x_0 = 0, each at its earliest time
  /// (see DistanceMatrix::fixEarliestAssignment).
  std::vector<Tick> assignment;
  /// When inconsistent: the distinct constraints of the edges of one negative cycle, sorted.
  std::vector<ConstraintId> cycle;
};

/// A simple temporal problem: a conjunction of difference bounds, each tagged with the
/// constraint it came from. Variable 0 is the zero reference (the start).
class Stn {
 public:
  /// A problem over variable_count variables and no bound. Throws UsageError when
  /// variable_count is 0.
  explicit Stn(std::size_t variable_count);

  /// Adds x_to - x_from <= bound, coming from constraint `id`. Throws UsageError for an
  /// unknown variable.
  void addBound(const DifferenceBound& bound, ConstraintId id);
  /// Adds lo <= x_to - x_from <= hi (infinite ends add nothing), coming from `id`.
  void addRange(VarId from, VarId to, Tick lo, Tick hi, ConstraintId id);

  /// Number of variables.
  std::size_t variableCount() const { return n_; }
  /// Decides consistency with Floyd–Warshall (O(n^3)); explains an inconsistency by one
  /// negative cycle.
  StnResult solve() const;

 private:
  std::size_t n_;
  std::vector<DifferenceBound> bounds_;
  std::vector<ConstraintId> ids_;
};

/// The bounds on t_b - t_a that the convex relaxation of `network` implies: every window and
/// duration replaced by the hull of its intervals, every variable at or after the start. The
/// network's own values of t_b - t_a lie within them (a sufficient test of implication).
/// nullopt when a window or duration allows nothing or the relaxation is inconsistent.
std::optional<Interval<Tick>> relaxedDifferenceBounds(const TemporalNetwork& network, VarId a,
                                                      VarId b);

}  // namespace stratagem::temporal
