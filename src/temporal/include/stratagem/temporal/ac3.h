#pragma once
/// @file AC-3 over variable restrictions with Remove-Inconsistent-Values (figs. 7 and 8 of the
/// paper, as DESIGN.md reads them): the per-tree-node temporal propagation of TDCSP-RRT.
/// Model / data split: an immutable compiled Ac3Network, per-node Restrictions, and an
/// Ac3Workspace of preallocated scratch; propagation allocates nothing.

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "stratagem/temporal/restrictions.h"
#include "stratagem/temporal/temporal_network.h"

namespace stratagem::temporal {

/// Which restriction of an arc a revision prunes: the `from` side (using the `to` side's
/// restriction) or the `to` side (using the `from` side's). The two are mirror images, so a
/// backward tree can use the same code on reversed arcs.
enum class ArcSide : std::uint8_t { kFrom, kTo };

/// How an arc's constraints fail at a new tree node at tick q, and so which arc spans its
/// restriction must exclude. Stored as a std::uint8_t in propagate()'s arc_violated flags.
enum class ArcViolation : std::uint8_t {
  kNone = 0,      ///< its constraints hold: nothing is pruned
  kAtTick = 1,    ///< a state constraint fails at q: the arc must not contain the tick q
  kOverStep = 2,  ///< a motion constraint (a held-still group) fails on the step q - 1 -> q:
                  ///< the arc must not contain both q - 1 and q
};

/// One arc: t_to - t_from must lie in one of its duration intervals.
struct Ac3Arc {
  VarId from;                  ///< earlier variable
  VarId to;                    ///< later variable
  std::size_t first_duration;  ///< its intervals start here in Ac3Network's duration list
  std::size_t duration_count;  ///< how many intervals (0: the arc can never hold)
};

/// The compiled, immutable AC-3 view of a TemporalNetwork: arc k is durations()[k]; windows
/// become the initial restrictions. Share it between threads; give each its own workspace.
class Ac3Network {
 public:
  /// Compiles `network`, with room for `capacity` intervals per restricted variable.
  explicit Ac3Network(const TemporalNetwork& network,
                      std::size_t capacity = Restrictions::kDefaultCapacity);

  /// Number of variables (the start included).
  std::size_t variableCount() const { return initial_.variableCount(); }
  /// Number of arcs (= durations of the network).
  std::size_t arcCount() const { return arcs_.size(); }
  /// Arc k.
  const Ac3Arc& arc(std::size_t k) const { return arcs_[k]; }
  /// The disjoint, sorted duration intervals of arc k, ticks.
  std::span<const Interval<Tick>> durations(std::size_t k) const {
    return {durations_.data() + arcs_[k].first_duration, arcs_[k].duration_count};
  }
  /// Most duration intervals on one arc.
  std::size_t maxDurationCount() const { return max_duration_count_; }
  /// Intervals per variable of the restrictions this network works with.
  std::size_t capacity() const { return initial_.capacity(); }
  /// The restrictions before any propagation: the start at {0}, every other variable in
  /// [0, +inf], each intersected with all its windows (merged beyond capacity).
  const Restrictions& initialRestrictions() const { return initial_; }
  /// The revisions (encoded 2 * arc + side) that must run again when variable v changes:
  /// every arc touching v, pruning its other end.
  std::span<const std::uint32_t> dependents(VarId v) const {
    return {dependents_.data() + dependents_start_[v],
            dependents_start_[v + 1] - dependents_start_[v]};
  }

 private:
  std::vector<Ac3Arc> arcs_;
  std::vector<Interval<Tick>> durations_;
  std::size_t max_duration_count_ = 0;
  Restrictions initial_;
  std::vector<std::size_t> dependents_start_;
  std::vector<std::uint32_t> dependents_;
};

/// Scratch for propagate(): the revision queue and interval buffers, sized for one network.
class Ac3Workspace {
 public:
  /// Buffers for `network`. A propagation stops (soundly, before its fixpoint) after
  /// revision_cap revisions; 0 picks 256 revisions per arc side. The cap guards against the
  /// endless creep of bounds around an inconsistent cycle through unbounded restrictions.
  explicit Ac3Workspace(const Ac3Network& network, std::size_t revision_cap = 0);

  /// Whether the last propagation that returned true reached its fixpoint (false when the
  /// revision cap stopped it first).
  bool reachedFixpoint() const { return reached_fixpoint_; }
  /// Revisions the last propagation made.
  std::size_t revisions() const { return revisions_; }

 private:
  friend bool removeInconsistentValues(const Ac3Network&, Restrictions&, std::size_t, ArcSide, Tick,
                                       ArcViolation, Ac3Workspace&);
  friend bool propagate(const Ac3Network&, Restrictions&, Ac3Workspace&);
  friend bool propagate(const Ac3Network&, Restrictions&, Tick, std::span<const std::uint8_t>,
                        Ac3Workspace&);
  void push(std::uint32_t revision);
  std::uint32_t pop();
  void clearQueue();
  bool run(const Ac3Network& network, Restrictions& restrictions, Tick q_time,
           std::span<const std::uint8_t> arc_violated);

  std::vector<std::uint32_t> queue_;  ///< ring buffer, each revision at most once
  std::vector<std::uint8_t> queued_;
  std::size_t head_ = 0;
  std::size_t size_ = 0;
  std::vector<Interval<Tick>> scratch_;
  std::size_t revision_cap_;
  std::size_t revisions_ = 0;
  bool reached_fixpoint_ = true;
};

/// Remove-Inconsistent-Values for one arc side: keeps of the pruned side's restriction the
/// ticks some tick of the other side matches through some duration interval. When the arc is
/// violated at the tick q_time (kAtTick), it must not cover it: kept ticks are those of an arc
/// that ends before q_time or starts after it (fig. 8). When violated over the step
/// q_time - 1 -> q_time (kOverStep), kept are those of an arc that ends by q_time - 1 or starts
/// at q_time or later.
/// Results beyond capacity merge their closest intervals (a sound over-approximation).
/// Returns whether the restriction changed.
bool removeInconsistentValues(const Ac3Network& network, Restrictions& restrictions,
                              std::size_t arc, ArcSide side, Tick q_time, ArcViolation violation,
                              Ac3Workspace& workspace);

/// Plain AC-3: revises every arc side until fixpoint. Returns false when a restriction became
/// empty (the restrictions are then partly pruned). Allocation-free. Use it on
/// initialRestrictions() for the root of a tree.
bool propagate(const Ac3Network& network, Restrictions& restrictions, Ac3Workspace& workspace);

/// AC-3 for a new tree node at tick q_time: first revises both sides of every arc with
/// arc_violated[k] != 0 (an ArcViolation: its constraints fail at the node's configuration or
/// on the step to it), then every side that depends on a change, until fixpoint.
/// `restrictions` should be the parent's (at its fixpoint). Returns false when a restriction
/// became empty: discard the node. Allocation-free. Throws UsageError when
/// arc_violated.size() != arcCount() or a flag is no ArcViolation.
bool propagate(const Ac3Network& network, Restrictions& restrictions, Tick q_time,
               std::span<const std::uint8_t> arc_violated, Ac3Workspace& workspace);

}  // namespace stratagem::temporal
