#include "stratagem/temporal/ac3.h"

#include <algorithm>

#include "stratagem/core/error.h"

namespace stratagem::temporal {

namespace {

/// Adds [lo, hi] to out[count] when not empty.
void append(Interval<Tick>* out, std::size_t& count, Tick lo, Tick hi) {
  if (lo <= hi) out[count++] = {lo, hi};
}

/// Sorts and merges overlapping or touching intervals in place; returns the new count.
std::size_t normalise(Interval<Tick>* parts, std::size_t count) {
  std::sort(parts, parts + count,
            [](const Interval<Tick>& a, const Interval<Tick>& b) { return a.lo < b.lo; });
  std::size_t kept = 0;
  for (std::size_t i = 0; i < count; ++i) {
    if (kept > 0 && parts[i].lo <= saturatingAdd(parts[kept - 1].hi, 1)) {
      parts[kept - 1].hi = std::max(parts[kept - 1].hi, parts[i].hi);
    } else {
      parts[kept++] = parts[i];
    }
  }
  return kept;
}

/// The ticks of the pruned side's interval [a, b] matched by the other side's [c, d] through
/// a duration [lo, hi], minus, when the arc is violated, those whose arc would cover the
/// violated span: the tick q, or the step [q - 1, q].
void reviseInterval(ArcSide side, Interval<Tick> pruned, Interval<Tick> other,
                    Interval<Tick> duration, Tick q, ArcViolation violation, Interval<Tick>* out,
                    std::size_t& count) {
  const bool from_side = side == ArcSide::kFrom;
  // from = to - duration, to = from + duration.
  const Tick r = std::max(pruned.lo, from_side ? saturatingAdd(other.lo, -duration.hi)
                                               : saturatingAdd(other.lo, duration.lo));
  const Tick s = std::min(pruned.hi, from_side ? saturatingAdd(other.hi, -duration.lo)
                                               : saturatingAdd(other.hi, duration.hi));
  if (r > s) return;
  // The arc must not contain the violated span [v_lo, v_hi]; it can only for
  // cover_lo <= v_lo and v_hi <= cover_hi.
  const Tick v_lo = violation == ArcViolation::kOverStep ? q - 1 : q;
  const Tick v_hi = q;
  const Tick cover_lo = from_side ? r : saturatingAdd(r, -duration.hi);
  const Tick cover_hi = from_side ? saturatingAdd(s, duration.hi) : s;
  if (violation == ArcViolation::kNone || v_lo < cover_lo || v_hi > cover_hi) {
    append(out, count, r, s);
    return;
  }
  // Ends before v_hi (t_to <= v_hi - 1), or starts after v_lo (t_from >= v_lo + 1).
  const Tick ends_before = from_side ? saturatingAdd(v_hi - 1, -duration.lo) : v_hi - 1;
  const Tick starts_after = from_side ? v_lo + 1 : saturatingAdd(v_lo + 1, duration.lo);
  append(out, count, r, std::min(s, ends_before));
  append(out, count, std::max(r, starts_after), s);
}

constexpr std::uint32_t encode(std::size_t arc, ArcSide side) {
  return static_cast<std::uint32_t>(2 * arc + (side == ArcSide::kTo ? 1 : 0));
}

}  // namespace

Ac3Network::Ac3Network(const TemporalNetwork& network, std::size_t capacity)
    : initial_(network.variableCount(), capacity) {
  for (VarId v = 0; v < network.variableCount(); ++v) {
    initial_.set(v, v == kStartVar ? TickUnion(0, 0) : TickUnion(0, kTickInfinity));
  }
  for (const Window& w : network.windows()) {
    initial_.set(w.var, initial_.toUnion(w.var).intersect(w.allowed));
  }
  std::vector<std::vector<std::uint32_t>> touching(network.variableCount());
  for (const Duration& d : network.durations()) {
    const std::size_t k = arcs_.size();
    const auto& parts = d.allowed.intervals();
    arcs_.push_back({d.from, d.to, durations_.size(), parts.size()});
    durations_.insert(durations_.end(), parts.begin(), parts.end());
    max_duration_count_ = std::max(max_duration_count_, parts.size());
    touching[d.from].push_back(encode(k, ArcSide::kTo));
    touching[d.to].push_back(encode(k, ArcSide::kFrom));
  }
  dependents_start_.push_back(0);
  for (const auto& list : touching) {
    dependents_.insert(dependents_.end(), list.begin(), list.end());
    dependents_start_.push_back(dependents_.size());
  }
}

Ac3Workspace::Ac3Workspace(const Ac3Network& network, std::size_t revision_cap)
    : queue_(2 * network.arcCount()),
      queued_(2 * network.arcCount()),
      scratch_(2 * network.capacity() * network.capacity() *
               std::max<std::size_t>(1, network.maxDurationCount())),
      revision_cap_(revision_cap != 0 ? revision_cap : 256 * 2 * network.arcCount()) {}

void Ac3Workspace::push(std::uint32_t revision) {
  if (queued_[revision]) return;
  queued_[revision] = 1;
  queue_[(head_ + size_++) % queue_.size()] = revision;
}

std::uint32_t Ac3Workspace::pop() {
  const std::uint32_t revision = queue_[head_];
  head_ = (head_ + 1) % queue_.size();
  --size_;
  queued_[revision] = 0;
  return revision;
}

bool removeInconsistentValues(const Ac3Network& network, Restrictions& restrictions,
                              std::size_t arc, ArcSide side, Tick q_time, ArcViolation violation,
                              Ac3Workspace& workspace) {
  const Ac3Arc& a = network.arc(arc);
  const VarId pruned = side == ArcSide::kFrom ? a.from : a.to;
  const VarId other = side == ArcSide::kFrom ? a.to : a.from;
  const auto old = restrictions.intervals(pruned);
  Interval<Tick>* out = workspace.scratch_.data();
  std::size_t count = 0;
  for (const Interval<Tick>& p : old) {
    for (const Interval<Tick>& o : restrictions.intervals(other)) {
      for (const Interval<Tick>& d : network.durations(arc)) {
        reviseInterval(side, p, o, d, q_time, violation, out, count);
      }
    }
  }
  count = normalise(out, count);
  count = mergeToCapacity({out, count}, restrictions.capacity(), old);
  if (std::equal(out, out + count, old.begin(), old.end())) return false;
  restrictions.set(pruned, std::span<const Interval<Tick>>(out, count));
  return true;
}

void Ac3Workspace::clearQueue() {
  while (size_ > 0) pop();
}

bool Ac3Workspace::run(const Ac3Network& network, Restrictions& restrictions, Tick q_time,
                       std::span<const std::uint8_t> arc_violated) {
  revisions_ = 0;
  reached_fixpoint_ = false;
  while (size_ > 0) {
    if (revisions_ == revision_cap_) {
      clearQueue();
      return true;  // sound, only not at the fixpoint
    }
    ++revisions_;
    const std::uint32_t revision = pop();
    const std::size_t arc = revision / 2;
    const ArcSide side = revision % 2 == 0 ? ArcSide::kFrom : ArcSide::kTo;
    const auto violation =
        arc_violated.empty() ? ArcViolation::kNone : static_cast<ArcViolation>(arc_violated[arc]);
    if (!removeInconsistentValues(network, restrictions, arc, side, q_time, violation, *this)) {
      continue;
    }
    const VarId changed = side == ArcSide::kFrom ? network.arc(arc).from : network.arc(arc).to;
    if (restrictions.empty(changed)) {
      clearQueue();
      return false;
    }
    for (std::uint32_t dependent : network.dependents(changed)) push(dependent);
  }
  reached_fixpoint_ = true;
  return true;
}

bool propagate(const Ac3Network& network, Restrictions& restrictions, Ac3Workspace& workspace) {
  if (restrictions.anyEmpty()) return false;
  for (std::size_t k = 0; k < network.arcCount(); ++k) {
    workspace.push(encode(k, ArcSide::kFrom));
    workspace.push(encode(k, ArcSide::kTo));
  }
  return workspace.run(network, restrictions, 0, {});
}

bool propagate(const Ac3Network& network, Restrictions& restrictions, Tick q_time,
               std::span<const std::uint8_t> arc_violated, Ac3Workspace& workspace) {
  if (arc_violated.size() != network.arcCount()) {
    throw UsageError("propagate: arc_violated must hold one flag per arc");
  }
  for (const std::uint8_t flag : arc_violated) {
    if (flag > static_cast<std::uint8_t>(ArcViolation::kOverStep)) {
      throw UsageError("propagate: arc_violated holds a value that is no ArcViolation");
    }
  }
  if (restrictions.anyEmpty()) return false;
  for (std::size_t k = 0; k < network.arcCount(); ++k) {
    if (arc_violated[k] == 0) continue;
    workspace.push(encode(k, ArcSide::kFrom));
    workspace.push(encode(k, ArcSide::kTo));
  }
  return workspace.run(network, restrictions, q_time, arc_violated);
}

}  // namespace stratagem::temporal
