#include "stratagem/planning/path_check.h"

#include "stratagem/core/error.h"
#include "stratagem/temporal/dtp_solver.h"

namespace stratagem::planning {
namespace {

using temporal::Conjunct;
using temporal::ConstraintId;
using temporal::DifferenceBound;
using temporal::DisjunctiveConstraint;
using temporal::VarId;

/// lo <= x_to - x_from <= hi as a conjunct (infinite bounds dropped).
Conjunct between(VarId from, VarId to, Interval<Tick> allowed) {
  Conjunct c;
  if (allowed.hi < kTickInfinity) c.push_back({from, to, allowed.hi});
  if (allowed.lo > -kTickInfinity) c.push_back({to, from, -allowed.lo});
  return c;
}

/// One disjunct per interval of `allowed` for x_to - x_from.
DisjunctiveConstraint disjunction(ConstraintId id, VarId from, VarId to, const TickUnion& allowed) {
  DisjunctiveConstraint d{id, {}};
  for (const auto& interval : allowed.intervals())
    d.conjuncts.push_back(between(from, to, interval));
  return d;
}

}  // namespace

std::vector<Interval<Tick>> validRuns(std::span<const std::uint8_t> flags, std::size_t arc_count,
                                      std::size_t arc) {
  std::vector<Interval<Tick>> runs;
  const auto ticks = static_cast<Tick>(flags.size() / arc_count);
  Tick run_start = -1;  // -1: no run open
  for (Tick t = 0; t < ticks; ++t) {
    const std::uint8_t f = flags[static_cast<std::size_t>(t) * arc_count + arc];
    if (run_start >= 0 && ((f & kArcStateViolated) || (f & kArcStepViolated))) {
      runs.push_back({run_start, t - 1});
      run_start = -1;
    }
    if (run_start < 0 && !(f & kArcStateViolated)) run_start = t;
  }
  if (run_start >= 0) runs.push_back({run_start, ticks - 1});
  return runs;
}

PathCheck checkPath(const PlanningProblem& problem, std::span<const std::uint8_t> flags,
                    const Termination& termination) {
  const std::size_t arcs = problem.arcCount();
  if (arcs == 0 || flags.empty() || flags.size() % arcs != 0) {
    throw UsageError("checkPath: flags must hold arcCount() > 0 bytes per tick");
  }
  const auto& network = problem.mapping().network;
  const Tick last = static_cast<Tick>(flags.size() / arcs) - 1;
  temporal::DtpProblem dtp;
  dtp.variable_count = network.variableCount();
  for (std::size_t w = 0; w < network.windows().size(); ++w) {
    const auto& window = network.windows()[w];
    dtp.constraints.push_back(disjunction({ConstraintId::Kind::kWindow, w}, temporal::kStartVar,
                                          window.var, window.allowed));
  }
  for (std::size_t k = 0; k < arcs; ++k) {
    const auto& d = network.durations()[k];
    const ConstraintId id{ConstraintId::Kind::kDuration, k};
    dtp.constraints.push_back(disjunction(id, d.from, d.to, d.allowed));
    const ArcModel& arc = problem.arc(k);
    if (arc.constraints.empty() && !arc.restricts_motion) continue;
    DisjunctiveConstraint inside{id, {}};
    for (const auto& run : validRuns(flags, arcs, k)) {
      inside.conjuncts.push_back({DifferenceBound{arc.from, temporal::kStartVar, -run.lo},
                                  DifferenceBound{temporal::kStartVar, arc.to, run.hi}});
    }
    dtp.constraints.push_back(std::move(inside));
  }
  // Every variable within the path, the target at its end.
  for (VarId v = 1; v < network.variableCount(); ++v) {
    const Interval<Tick> allowed =
        v == problem.targetVariable() ? Interval<Tick>{last, last} : Interval<Tick>{0, last};
    dtp.constraints.push_back(
        {{ConstraintId::Kind::kWindow, 0}, {between(temporal::kStartVar, v, allowed)}});
  }
  const Termination capped = termination.withIterationCap(problem.parameters().goal_test_node_cap);
  const temporal::DtpResult result =
      temporal::solveDtp(dtp, capped, temporal::DtpOptions{.minimise_conflict = false});
  PathCheck check;
  check.verdict = result.verdict;
  check.search_nodes = result.search_nodes;
  if (result.verdict == temporal::Verdict::kConsistent) check.assignment = result.assignment;
  return check;
}

}  // namespace stratagem::planning
