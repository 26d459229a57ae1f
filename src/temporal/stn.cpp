#include "stratagem/temporal/stn.h"

#include <algorithm>
#include <numeric>

#include "stratagem/core/error.h"

namespace stratagem::temporal {

namespace {

constexpr std::size_t kNoEdge = static_cast<std::size_t>(-1);

bool finite(Tick distance) { return distance < kTickInfinity; }

/// a + b for finite distances (|a|, |b| <= kTickInfinity cannot overflow), kept above
/// -kTickInfinity. Inlined in the O(n^2) loops where saturatingAdd's call would dominate.
Tick addFinite(Tick a, Tick b) { return std::max(a + b, -kTickInfinity); }

}  // namespace

DistanceMatrix::DistanceMatrix(std::size_t variable_count, std::size_t edge_capacity)
    : n_(variable_count),
      adjacency_start_(variable_count + 1),
      parent_edge_(variable_count),
      frontier_(variable_count),
      columns_(variable_count) {
  cells_.resize(n_ * n_);
  edges_.reserve(edge_capacity);
  adjacency_.reserve(edge_capacity);
  trail_.reserve(4 * n_ * n_);
  clear();
}

bool DistanceMatrix::admits(const DifferenceBound& bound) const {
  const Tick back = distance(bound.to, bound.from);
  return !finite(bound.bound) || !finite(back) || saturatingAdd(bound.bound, back) >= 0;
}

void DistanceMatrix::clear() {
  std::fill(cells_.begin(), cells_.end(), kTickInfinity);
  for (VarId i = 0; i < n_; ++i) at(i, i) = 0;
  edges_.clear();
  trail_.clear();
}

bool DistanceMatrix::closeAll(std::span<const DifferenceBound> bounds,
                              std::span<const std::uint32_t> tags) {
  clear();
  for (std::size_t k = 0; k < bounds.size(); ++k) {
    const DifferenceBound& b = bounds[k];
    if (!finite(b.bound)) continue;
    edges_.push_back({b, tags[k]});
    at(b.from, b.to) = std::min(at(b.from, b.to), b.bound);
  }
  for (VarId k = 0; k < n_; ++k) {
    for (VarId i = 0; i < n_; ++i) {
      const Tick dik = at(i, k);
      if (!finite(dik)) continue;
      for (VarId j = 0; j < n_; ++j) {
        const Tick dkj = at(k, j);
        if (finite(dkj)) at(i, j) = std::min(at(i, j), addFinite(dik, dkj));
      }
    }
  }
  for (VarId i = 0; i < n_; ++i) {
    if (at(i, i) < 0) return false;
  }
  return true;
}

bool DistanceMatrix::insert(const DifferenceBound& bound, std::uint32_t tag) {
  if (!finite(bound.bound)) return true;
  if (!admits(bound)) return false;
  edges_.push_back({bound, tag});
  if (bound.bound < distance(bound.from, bound.to)) relaxThrough(bound);
  return true;
}

void DistanceMatrix::relaxThrough(const DifferenceBound& bound) {
  // Every new shortest path i -> j is i -> from, the new edge, to -> j. Only columns j where
  // from -> to -> j beats from -> j, and rows i where i -> from -> to beats i -> to, can
  // improve; the row of `to` and the column of `from` stay as they are while consistent.
  const Tick* to_row = &cells_[bound.to * n_];
  const Tick* from_row = &cells_[bound.from * n_];
  std::size_t column_count = 0;
  for (VarId j = 0; j < n_; ++j) {
    if (finite(to_row[j]) && addFinite(bound.bound, to_row[j]) < from_row[j]) {
      columns_[column_count++] = j;
    }
  }
  for (VarId i = 0; i < n_; ++i) {
    const Tick di = distance(i, bound.from);
    if (!finite(di)) continue;
    const Tick through = addFinite(di, bound.bound);
    if (through >= distance(i, bound.to)) continue;
    Tick* row = &cells_[i * n_];
    for (std::size_t c = 0; c < column_count; ++c) {
      const VarId j = columns_[c];
      const Tick candidate = addFinite(through, to_row[j]);
      if (candidate < row[j]) {
        trail_.push_back({i * n_ + j, row[j]});
        row[j] = candidate;
      }
    }
  }
}

void DistanceMatrix::undo(Mark mark) {
  while (trail_.size() > mark.cells) {
    cells_[trail_.back().index] = trail_.back().old_distance;
    trail_.pop_back();
  }
  edges_.resize(mark.edges);
}

void DistanceMatrix::buildAdjacency() {
  // Counting sort of the edges by their `from` variable (compressed sparse rows).
  std::fill(adjacency_start_.begin(), adjacency_start_.end(), 0);
  for (const Edge& e : edges_) ++adjacency_start_[e.bound.from + 1];
  std::partial_sum(adjacency_start_.begin(), adjacency_start_.end(), adjacency_start_.begin());
  adjacency_.resize(edges_.size());
  for (std::size_t k = 0; k < edges_.size(); ++k) {
    adjacency_[adjacency_start_[edges_[k].bound.from]++] = k;
  }
  // Each start now holds the end of its run, which is the next run's start: shift back.
  std::copy_backward(adjacency_start_.begin(), adjacency_start_.end() - 1, adjacency_start_.end());
  adjacency_start_[0] = 0;
}

void DistanceMatrix::appendPathTags(VarId from, VarId to, std::vector<std::uint32_t>& tags) {
  if (from == to) return;
  buildAdjacency();
  std::fill(parent_edge_.begin(), parent_edge_.end(), kNoEdge);
  std::size_t head = 0;
  std::size_t tail = 0;
  frontier_[tail++] = from;
  // Breadth-first over the edges that lie on some shortest path from `from`.
  while (head < tail && parent_edge_[to] == kNoEdge) {
    const VarId a = frontier_[head++];
    for (std::size_t k = adjacency_start_[a]; k < adjacency_start_[a + 1]; ++k) {
      const DifferenceBound& e = edges_[adjacency_[k]].bound;
      const bool tight = saturatingAdd(distance(from, a), e.bound) == distance(from, e.to);
      if (!tight || e.to == from || parent_edge_[e.to] != kNoEdge) continue;
      parent_edge_[e.to] = adjacency_[k];
      frontier_[tail++] = e.to;
    }
  }
  for (VarId v = to; v != from; v = edges_[parent_edge_[v]].bound.from) {
    tags.push_back(edges_[parent_edge_[v]].tag);
  }
}

std::vector<Tick> DistanceMatrix::fixEarliestAssignment() {
  std::vector<Tick> assignment(n_, 0);
  std::vector<std::uint8_t> placed(n_, 0);
  placed[0] = 1;
  bool all_bounded = true;
  for (VarId i = 1; i < n_; ++i) all_bounded = all_bounded && finite(distance(i, 0));
  // Variables with a lower bound first: placing one at its earliest time changes no other
  // variable's lower bound (so without unbounded ones nothing need be inserted). Then the
  // others, each as close to 0 as the variables placed before allow.
  for (const bool bounded_only : {true, false}) {
    for (VarId i = 1; i < n_; ++i) {
      const Tick back = distance(i, 0);
      if (placed[i] || (bounded_only && !finite(back))) continue;
      const Tick value = finite(back) ? -back : std::min<Tick>(distance(0, i), 0);
      if (!all_bounded) {
        insert({0, i, value}, 0);
        insert({i, 0, -value}, 0);
      }
      assignment[i] = value;
      placed[i] = 1;
    }
  }
  return assignment;
}

Stn::Stn(std::size_t variable_count) : n_(variable_count) {
  if (n_ == 0) throw UsageError("simple temporal network: no variable");
}

void Stn::addBound(const DifferenceBound& bound, ConstraintId id) {
  if (bound.from >= n_ || bound.to >= n_) {
    throw UsageError("simple temporal network: unknown variable in a bound");
  }
  bounds_.push_back(bound);
  ids_.push_back(id);
}

void Stn::addRange(VarId from, VarId to, Tick lo, Tick hi, ConstraintId id) {
  if (hi < kTickInfinity) addBound({from, to, hi}, id);
  if (lo > -kTickInfinity) addBound({to, from, -lo}, id);
}

StnResult Stn::solve() const {
  std::vector<std::uint32_t> tags(bounds_.size());
  std::iota(tags.begin(), tags.end(), 0U);
  DistanceMatrix matrix(n_, bounds_.size());
  StnResult result;
  if (matrix.closeAll(bounds_, tags)) {
    result.consistent = true;
    result.assignment = matrix.fixEarliestAssignment();
    return result;
  }
  // Replay the bounds one by one: the first that is refused closes a negative cycle.
  matrix.clear();
  std::vector<std::uint32_t> cycle;
  for (std::uint32_t k = 0; k < bounds_.size(); ++k) {
    if (matrix.insert(bounds_[k], k)) continue;
    cycle.push_back(k);
    matrix.appendCycleTags(bounds_[k], cycle);
    break;
  }
  for (std::uint32_t k : cycle) result.cycle.push_back(ids_[k]);
  std::sort(result.cycle.begin(), result.cycle.end());
  result.cycle.erase(std::unique(result.cycle.begin(), result.cycle.end()), result.cycle.end());
  return result;
}

std::optional<Interval<Tick>> relaxedDifferenceBounds(const TemporalNetwork& network, VarId a,
                                                      VarId b) {
  std::vector<DifferenceBound> bounds;
  // The hull of t_y - t_x in `range` as up to two difference bounds; false when it is empty.
  const auto addHull = [&bounds](VarId x, VarId y, const TickUnion& range) {
    if (range.empty()) return false;
    const Tick hi = range.intervals().back().hi;
    const Tick lo = range.intervals().front().lo;
    if (hi < kTickInfinity) bounds.push_back({x, y, hi});
    if (lo > -kTickInfinity) bounds.push_back({y, x, -lo});
    return true;
  };
  for (VarId v = 1; v < network.variableCount(); ++v) bounds.push_back({v, kStartVar, 0});
  for (const Window& window : network.windows()) {
    if (!addHull(kStartVar, window.var, window.allowed)) return std::nullopt;
  }
  for (const Duration& duration : network.durations()) {
    if (!addHull(duration.from, duration.to, duration.allowed)) return std::nullopt;
  }
  DistanceMatrix distances(network.variableCount());
  const std::vector<std::uint32_t> tags(bounds.size(), 0);
  if (!distances.closeAll(bounds, tags)) return std::nullopt;
  return Interval<Tick>{-distances.distance(b, a), distances.distance(a, b)};
}

}  // namespace stratagem::temporal
