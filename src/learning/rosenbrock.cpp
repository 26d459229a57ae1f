#include "stratagem/learning/rosenbrock.h"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

#include "stratagem/core/error.h"

namespace stratagem::learning {
namespace {

/// A residual shorter than this fraction of its vector counts as linearly dependent.
constexpr double kDependence = 1e-10;

void checkArguments(const Eigen::VectorXd& x0, const Eigen::VectorXd& steps,
                    const RosenbrockOptions& options) {
  if (x0.size() == 0) throw UsageError("rosenbrock: empty starting point");
  if (steps.size() != x0.size()) throw UsageError("rosenbrock: one initial step per parameter");
  if ((steps.array() == 0).any() || !steps.allFinite()) {
    throw UsageError("rosenbrock: initial steps must be finite and non-zero");
  }
  if (options.max_evaluations < 1 || !(options.step_tolerance > 0) || !(options.expansion > 1) ||
      !(options.contraction > 0 && options.contraction < 1)) {
    throw UsageError("rosenbrock: options out of range");
  }
}

/// The search state of one run.
struct Search {
  Eigen::MatrixXd directions;  ///< orthonormal, one per column
  Eigen::VectorXd steps;       ///< signed step length per direction
  Eigen::VectorXd progress;    ///< the stage's accumulated move along each direction
  std::vector<bool> succeeded;
  std::vector<bool> failed;
};

/// Appends v, orthogonalised against the first `count` columns, as column `count` when it is
/// not (numerically) dependent on them; returns the new count.
Eigen::Index appendOrthogonal(Eigen::MatrixXd& basis, Eigen::Index count, Eigen::VectorXd v) {
  const double length = v.norm();
  for (Eigen::Index j = 0; j < count; ++j) v -= basis.col(j).dot(v) * basis.col(j);
  const double residual = v.norm();
  if (!(residual > kDependence * length)) return count;
  basis.col(count) = v / residual;
  return count + 1;
}

/// The direction indices by decreasing length of the stage's move along them.
std::vector<Eigen::Index> byProgress(const Eigen::VectorXd& progress) {
  std::vector<Eigen::Index> order(static_cast<std::size_t>(progress.size()));
  std::iota(order.begin(), order.end(), Eigen::Index{0});
  std::stable_sort(order.begin(), order.end(), [&](Eigen::Index a, Eigen::Index b) {
    return std::abs(progress[a]) > std::abs(progress[b]);
  });
  return order;
}

/// Rosenbrock's rotation at the end of a stage: the directions ordered by the length of the
/// stage's move along them; new direction k is the total move along directions k..n-1,
/// orthonormalised (Gram-Schmidt); the old directions fill in where moves are dependent.
void rotate(Search& s) {
  const Eigen::Index n = s.steps.size();
  const std::vector<Eigen::Index> order = byProgress(s.progress);
  const auto old = [&](Eigen::Index k) { return order[static_cast<std::size_t>(k)]; };
  Eigen::MatrixXd sums(n, n);  // column k: the move along directions old(k..n-1)
  Eigen::VectorXd tail = Eigen::VectorXd::Zero(n);
  for (auto k = n; k-- > 0;) {
    tail += s.progress[old(k)] * s.directions.col(old(k));
    sums.col(k) = tail;
  }
  Eigen::MatrixXd basis(n, n);
  Eigen::Index count = 0;
  for (Eigen::Index k = 0; k < n && count < n; ++k) {
    count = appendOrthogonal(basis, count, sums.col(k));
  }
  for (Eigen::Index k = 0; k < n && count < n; ++k) {
    count = appendOrthogonal(basis, count, s.directions.col(old(k)));
  }
  Eigen::VectorXd steps(n);
  for (Eigen::Index k = 0; k < n; ++k) steps[k] = std::abs(s.steps[old(k)]);
  s.directions = basis;
  s.steps = steps;
  s.progress.setZero();
  std::fill(s.succeeded.begin(), s.succeeded.end(), false);
  std::fill(s.failed.begin(), s.failed.end(), false);
}

bool stageComplete(const Search& s) {
  const auto all = [](const std::vector<bool>& flags) {
    return std::all_of(flags.begin(), flags.end(), [](bool f) { return f; });
  };
  return all(s.succeeded) && all(s.failed);
}

StopReason stopReason(const RosenbrockResult& result, const RosenbrockOptions& options,
                      const Termination& termination) {
  if (result.evaluations >= options.max_evaluations) return StopReason::kIterationCap;
  return termination.check(result.evaluations);
}

/// Probes direction i from the best point: a success (a strictly lower value) moves there and
/// expands the step; a failure reverses and contracts it.
void probe(const Objective& objective, Eigen::Index i, const RosenbrockOptions& options, Search& s,
           RosenbrockResult& result, Eigen::VectorXd& trial) {
  trial = result.x + s.steps[i] * s.directions.col(i);
  const double value = objective(trial);
  ++result.evaluations;
  const auto k = static_cast<std::size_t>(i);
  if (value < result.value) {
    result.x = trial;
    result.value = value;
    s.progress[i] += s.steps[i];
    s.steps[i] *= options.expansion;
    s.succeeded[k] = true;
  } else {
    s.steps[i] *= -options.contraction;
    s.failed[k] = true;
  }
}

}  // namespace

RosenbrockResult minimizeRosenbrock(const Objective& objective, const Eigen::VectorXd& x0,
                                    const Eigen::VectorXd& initial_steps,
                                    const RosenbrockOptions& options,
                                    const Termination& termination) {
  checkArguments(x0, initial_steps, options);
  const Eigen::Index n = x0.size();
  const auto size = static_cast<std::size_t>(n);
  Search s{Eigen::MatrixXd::Identity(n, n), initial_steps, Eigen::VectorXd::Zero(n),
           std::vector<bool>(size, false), std::vector<bool>(size, false)};
  RosenbrockResult result{x0, objective(x0), 1, 0, StopReason::kNone};
  Eigen::VectorXd trial(n);
  while (s.steps.cwiseAbs().maxCoeff() >= options.step_tolerance) {
    for (Eigen::Index i = 0; i < n; ++i) {
      result.stop = stopReason(result, options, termination);
      if (result.stop != StopReason::kNone) return result;
      probe(objective, i, options, s, result, trial);
    }
    if (stageComplete(s)) {
      rotate(s);
      ++result.stages;
    }
  }
  return result;
}

}  // namespace stratagem::learning
