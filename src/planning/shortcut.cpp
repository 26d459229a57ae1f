#include "stratagem/planning/shortcut.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "stratagem/core/error.h"
#include "stratagem/planning/path_check.h"
#include "stratagem/robot/collision.h"
#include "stratagem/robot/kinematics.h"
#include "variable_ticks.h"

namespace stratagem::planning {
namespace {

using Path = std::vector<Eigen::VectorXd>;
/// A line of as many ticks must be shorter by this fraction of the old joint length (so that
/// re-projecting a straight piece, shorter by rounding alone, is no gain).
constexpr double kMinGain = 1e-6;

/// The first event tick after tick i (the target sits at the last tick, so there is one).
Tick nextEvent(const std::vector<Tick>& ticks, Tick i) {
  Tick next = kTickInfinity;
  for (Tick t : ticks) {
    if (t > i) next = std::min(next, t);
  }
  return next;
}

/// The arcs whose proven interval covers [i, j] (with no event strictly inside, the arcs
/// covering any tick of (i, j)).
std::vector<std::size_t> coveringArcs(const PlanningProblem& problem,
                                      const std::vector<Tick>& ticks, Tick i, Tick j) {
  std::vector<std::size_t> arcs;
  for (std::size_t k = 0; k < problem.arcCount(); ++k) {
    if (ticks[problem.arc(k).from] <= i && ticks[problem.arc(k).to] >= j) arcs.push_back(k);
  }
  return arcs;
}

/// The configuration indices that some arc may move (problem.movable()) and every covering arc
/// may move.
std::vector<int> commonMovable(const PlanningProblem& problem,
                               const std::vector<std::size_t>& arcs) {
  std::vector<int> indices;
  for (std::size_t i = 0; i < problem.movable().size(); ++i) {
    bool movable = problem.movable()[i] != 0;
    for (std::size_t k : arcs) movable = movable && problem.arc(k).movable[i] != 0;
    if (movable) indices.push_back(static_cast<int>(i));
  }
  return indices;
}

/// Joint-space length of path[from..to].
double jointLength(const Path& path, std::size_t from, std::size_t to) {
  double length = 0;
  for (std::size_t t = from; t < to; ++t) length += (path[t + 1] - path[t]).norm();
  return length;
}

/// Whether every index of q_j - q_i outside the mask is zero.
bool stillOutside(const constraints::JointMask& mask, const Eigen::VectorXd& q_i,
                  const Eigen::VectorXd& q_j) {
  for (Eigen::Index k = 0; k < q_i.size(); ++k) {
    if (!mask.movable(static_cast<int>(k)) && q_i[k] != q_j[k]) return false;
  }
  return true;
}

/// One shortcutting run: the current path, its flags and node ticks, and the buffers.
class Shortcutter {
 public:
  Shortcutter(const PlanningProblem& problem, const Plan& solved, Rng& rng,
              const ShortcutOptions& options)
      : problem_(problem),
        rng_(rng),
        options_(options),
        plan_(solved),
        ticks_(variableTicks(problem, solved, "shortcut")),
        flag_workspace_(problem),
        projection_(problem.robot()),
        collision_(problem.collision()) {
    flags_ = flagRows(plan_.configurations, 0, plan_.configurations.size());
  }

  /// Draws a span and shortcuts it when that keeps the plan valid.
  void attempt();
  /// The plan as it stands.
  const Plan& plan() const { return plan_; }

 private:
  /// The straight line q_i -> q_j in `steps` steps, its inner points projected; nullopt when a
  /// projection fails, a step exceeds the limits or a step's middle misses the constraints.
  std::optional<Path> line(Tick i, Tick j, Tick steps, const std::vector<std::size_t>& arcs,
                           const constraints::JointMask& mask);
  /// The steps of the line q_i -> q_j (each index within step_fraction of its limit).
  Tick lineSteps(Tick i, Tick j) const;
  /// Whether the middle of every step q_i -> inner -> q_j lies within midpoint_tolerance of
  /// the set (the norm of its stacked error).
  bool midpointsHold(const constraints::ConstraintSet& set, const Eigen::VectorXd& q_i,
                     const Path& inner, const Eigen::VectorXd& q_j);
  /// Whether the step from -> to keeps every index within its step limit.
  bool withinStepLimits(const Eigen::VectorXd& from, const Eigen::VectorXd& to) const;
  /// Whether no inner point and no point inside a step of q_i -> inner -> q_j collides
  /// (the planner's collision_substeps per step).
  bool collisionFree(const Eigen::VectorXd& q_i, const Path& inner, const Eigen::VectorXd& q_j);
  /// Replaces ticks i..j by the line in `steps` steps when it is valid and shorter (as many
  /// ticks: a shorter joint length); whether it did.
  bool tryLine(Tick i, Tick j, Tick steps, const std::vector<std::size_t>& arcs,
               const constraints::JointMask& mask);
  /// Replaces ticks i..j by q_i, inner, q_j when the new path proves consistent; whether it did.
  bool commit(Tick i, Tick j, const Path& inner);
  /// The flag rows of path[from..to) (path[from - 1] being the previous configuration).
  std::vector<std::uint8_t> flagRows(const Path& path, std::size_t from, std::size_t to);

  const PlanningProblem& problem_;
  Rng& rng_;
  const ShortcutOptions& options_;
  Plan plan_;
  std::vector<Tick> ticks_;  ///< per variable of problem.mapping()
  std::vector<std::uint8_t> flags_;
  FlagWorkspace flag_workspace_;
  constraints::ProjectionWorkspace projection_;
  robot::CollisionData collision_;
};

void Shortcutter::attempt() {
  const auto last = static_cast<Tick>(plan_.configurations.size()) - 1;
  if (last < 2) return;
  const Tick i = static_cast<Tick>(rng_.uniformInt(0, last - 2));
  const Tick next = nextEvent(ticks_, i);
  if (next - i < 2) return;
  const Tick j = static_cast<Tick>(rng_.uniformInt(i + 2, next));
  const Tick fewest = lineSteps(i, j);
  if (fewest > j - i) return;
  const auto arcs = coveringArcs(problem_, ticks_, i, j);
  const auto mask =
      constraints::JointMask::ofIndices(problem_.robot().dof(), commonMovable(problem_, arcs));
  const Path& path = plan_.configurations;
  if (!stillOutside(mask, path[static_cast<std::size_t>(i)], path[static_cast<std::size_t>(j)]))
    return;
  // Fewer ticks first; when that fails (a duration's lower bound, say), the same ticks along
  // the straight line.
  if (fewest < j - i && tryLine(i, j, fewest, arcs, mask)) return;
  tryLine(i, j, j - i, arcs, mask);
}

bool Shortcutter::tryLine(Tick i, Tick j, Tick steps, const std::vector<std::size_t>& arcs,
                          const constraints::JointMask& mask) {
  const auto inner = line(i, j, steps, arcs, mask);
  const Path& points = plan_.configurations;
  if (!inner || !collisionFree(points[static_cast<std::size_t>(i)], *inner,
                               points[static_cast<std::size_t>(j)])) {
    return false;
  }
  if (steps == j - i) {
    const Path& path = plan_.configurations;
    Path candidate{path[static_cast<std::size_t>(i)]};
    candidate.insert(candidate.end(), inner->begin(), inner->end());
    candidate.push_back(path[static_cast<std::size_t>(j)]);
    const double old_length =
        jointLength(path, static_cast<std::size_t>(i), static_cast<std::size_t>(j));
    if (jointLength(candidate, 0, candidate.size() - 1) >= (1 - kMinGain) * old_length)
      return false;
  }
  return commit(i, j, *inner);
}

Tick Shortcutter::lineSteps(Tick i, Tick j) const {
  const Eigen::VectorXd delta = plan_.configurations[static_cast<std::size_t>(j)] -
                                plan_.configurations[static_cast<std::size_t>(i)];
  const double ratio =
      (delta.array().abs() / (options_.step_fraction * problem_.stepLimits().array())).maxCoeff();
  return std::max<Tick>(1, static_cast<Tick>(std::ceil(ratio)));
}

std::optional<Path> Shortcutter::line(Tick i, Tick j, Tick steps,
                                      const std::vector<std::size_t>& arcs,
                                      const constraints::JointMask& mask) {
  constraints::ConstraintSet set;
  for (std::size_t k : arcs) {
    for (const auto& c : problem_.arc(k).constraints) set.add(c);
  }
  const Eigen::VectorXd& q_i = plan_.configurations[static_cast<std::size_t>(i)];
  const Eigen::VectorXd& q_j = plan_.configurations[static_cast<std::size_t>(j)];
  Path inner;
  for (Tick s = 1; s < steps; ++s) {
    Eigen::VectorXd q = q_i + (static_cast<double>(s) / static_cast<double>(steps)) * (q_j - q_i);
    if (set.errorDimension() > 0) {
      ++plan_.stats.projections;
      const auto result =
          problem_.projector().project(problem_.robot(), set, mask, q, rng_, projection_);
      if (!result.converged()) {
        ++plan_.stats.projection_failures;
        return std::nullopt;
      }
    }
    if (!withinStepLimits(inner.empty() ? q_i : inner.back(), q)) return std::nullopt;
    inner.push_back(std::move(q));
  }
  if (!withinStepLimits(inner.empty() ? q_i : inner.back(), q_j)) return std::nullopt;
  if (set.errorDimension() > 0 && !midpointsHold(set, q_i, inner, q_j)) return std::nullopt;
  return inner;
}

bool Shortcutter::midpointsHold(const constraints::ConstraintSet& set, const Eigen::VectorXd& q_i,
                                const Path& inner, const Eigen::VectorXd& q_j) {
  for (std::size_t s = 0; s <= inner.size(); ++s) {
    const Eigen::VectorXd& from = s == 0 ? q_i : inner[s - 1];
    const Eigen::VectorXd& to = s == inner.size() ? q_j : inner[s];
    constraints::evaluateSet(problem_.robot(), set, 0.5 * (from + to), projection_.set, false);
    if (projection_.set.error().norm() > options_.midpoint_tolerance) return false;
  }
  return true;
}

bool Shortcutter::withinStepLimits(const Eigen::VectorXd& from, const Eigen::VectorXd& to) const {
  return ((to - from).array().abs() <= problem_.stepLimits().array()).all();
}

bool Shortcutter::collisionFree(const Eigen::VectorXd& q_i, const Path& inner,
                                const Eigen::VectorXd& q_j) {
  // Every inner point, and inside every step of q_i -> inner -> q_j.
  for (std::size_t k = 0; k <= inner.size(); ++k) {
    const Eigen::VectorXd& from = k == 0 ? q_i : inner[k - 1];
    const Eigen::VectorXd& to = k == inner.size() ? q_j : inner[k];
    if (stepInteriorCollides(problem_, from, to, collision_, flag_workspace_,
                             plan_.stats.collision_checks)) {
      return false;
    }
    if (k == inner.size()) break;  // q_j itself is on the path already
    ++plan_.stats.collision_checks;
    robot::forwardKinematics(problem_.robot(), flag_workspace_.data, to);
    if (robot::inCollision(problem_.collision(), collision_, flag_workspace_.data)) return false;
  }
  return true;
}

bool Shortcutter::commit(Tick i, Tick j, const Path& inner) {
  const Path& path = plan_.configurations;
  const auto ui = static_cast<std::size_t>(i);
  const auto uj = static_cast<std::size_t>(j);
  Path candidate(path.begin(), path.begin() + static_cast<std::ptrdiff_t>(ui + 1));
  candidate.insert(candidate.end(), inner.begin(), inner.end());
  candidate.insert(candidate.end(), path.begin() + static_cast<std::ptrdiff_t>(uj), path.end());
  // A tick's flags depend on its configuration and the one before: only the new inner ticks
  // and q_j (reached from a new neighbour) change; the rows before and after are kept.
  const std::size_t arcs = problem_.arcCount();
  const std::size_t new_j = ui + inner.size() + 1;
  std::vector<std::uint8_t> flags(flags_.begin(),
                                  flags_.begin() + static_cast<std::ptrdiff_t>((ui + 1) * arcs));
  const auto changed = flagRows(candidate, ui + 1, new_j + 1);
  flags.insert(flags.end(), changed.begin(), changed.end());
  flags.insert(flags.end(), flags_.begin() + static_cast<std::ptrdiff_t>((uj + 1) * arcs),
               flags_.end());
  ++plan_.stats.goal_tests;
  const PathCheck check = checkPath(problem_, flags);
  if (!check.consistent()) return false;
  plan_.configurations = std::move(candidate);
  flags_ = std::move(flags);
  ticks_ = check.assignment;
  for (temporal::VarId v = 0; v < ticks_.size(); ++v) {
    plan_.node_ticks[problem_.originalNode(v)] = ticks_[v];
  }
  return true;
}

std::vector<std::uint8_t> Shortcutter::flagRows(const Path& path, std::size_t from,
                                                std::size_t to) {
  const std::size_t arcs = problem_.arcCount();
  std::vector<std::uint8_t> rows((to - from) * arcs);
  for (std::size_t t = from; t < to; ++t) {
    evaluateArcFlags(problem_, path[t], t > 0 ? &path[t - 1] : nullptr,
                     std::span<std::uint8_t>(rows).subspan((t - from) * arcs, arcs),
                     flag_workspace_);
  }
  return rows;
}

}  // namespace

Plan shortcut(const PlanningProblem& problem, const Plan& solved, Rng& rng,
              const ShortcutOptions& options, const Termination& termination) {
  if (!solved.solved() || solved.configurations.empty()) {
    throw UsageError("shortcut: the plan is not solved");
  }
  if (!(options.step_fraction > 0 && options.step_fraction <= 1)) {
    throw UsageError("shortcut: step_fraction must lie in (0, 1]");
  }
  if (!(options.midpoint_tolerance >= 0)) {
    throw UsageError("shortcut: midpoint_tolerance must be >= 0");
  }
  Shortcutter shortcutter(problem, solved, rng, options);
  for (std::uint64_t a = 0; a < options.attempts && !termination.shouldStop(a); ++a) {
    shortcutter.attempt();
  }
  return shortcutter.plan();
}

}  // namespace stratagem::planning
