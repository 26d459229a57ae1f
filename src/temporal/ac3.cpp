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

/// The from-ticks of F that some to-tick of T matches through the duration [lo, hi].
Interval<Tick> fromTicks(Interval<Tick> f, Interval<Tick> t, Interval<Tick> duration) {
  return {std::max(f.lo, saturatingAdd(t.lo, -duration.hi)),
          std::min(f.hi, saturatingAdd(t.hi, -duration.lo))};
}

/// The to-ticks of T that some from-tick of F matches through the duration [lo, hi].
Interval<Tick> toTicks(Interval<Tick> f, Interval<Tick> t, Interval<Tick> duration) {
  return {std::max(t.lo, saturatingAdd(f.lo, duration.lo)),
          std::min(t.hi, saturatingAdd(f.hi, duration.hi))};
}

/// The ticks of the pruned side's interval matched by the other side's through a duration
/// [lo, hi]; when the arc is violated, only by pairs whose arc [t_from, t_to] does not contain
/// the violated span [v_lo, v_hi] (the tick q, or the step [q - 1, q]): it ends before v_hi
/// (t_to <= v_hi - 1) or starts after v_lo (t_from >= v_lo + 1). Exact for the pair of
/// intervals: both ends are restricted together.
void reviseInterval(ArcSide side, Interval<Tick> pruned, Interval<Tick> other,
                    Interval<Tick> duration, Tick q, ArcViolation violation, Interval<Tick>* out,
                    std::size_t& count) {
  const bool from_side = side == ArcSide::kFrom;
  const Interval<Tick> f = from_side ? pruned : other;
  const Interval<Tick> t = from_side ? other : pruned;
  auto keep = [&](Interval<Tick> from, Interval<Tick> to) {
    if (from.lo > from.hi || to.lo > to.hi) return;
    const Interval<Tick> kept =
        from_side ? fromTicks(from, to, duration) : toTicks(from, to, duration);
    append(out, count, kept.lo, kept.hi);
  };
  if (violation == ArcViolation::kNone) {
    keep(f, t);
    return;
  }
  const Tick v_lo = violation == ArcViolation::kOverStep ? q - 1 : q;
  const Tick v_hi = q;
  keep(f, {t.lo, std::min(t.hi, v_hi - 1)});  // ends before the span
  keep({std::max(f.lo, v_lo + 1), f.hi}, t);  // starts after it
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
