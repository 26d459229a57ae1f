#include "stratagem/learning/enclosing.h"

#include <array>
#include <vector>

#include <Eigen/QR>

#include "stratagem/core/error.h"

namespace stratagem::learning {
namespace {

/// A point counts as inside a ball when its squared distance exceeds the squared radius by
/// less than this fraction (rounding on the boundary must not restart the search).
constexpr double kInsideSlack = 1e-12;

template <int D>
using Point = Eigen::Matrix<double, D, 1>;

/// The points that must lie on the boundary of the ball being built (at most D + 1).
template <int D>
struct Support {
  std::array<Point<D>, D + 1> points;
  int size = 0;
};

template <int D>
bool inside(const EnclosingBall<D>& ball, const Point<D>& p) {
  if (ball.radius < 0) return false;  // the empty ball
  return (p - ball.centre).squaredNorm() <= ball.radius * ball.radius * (1 + kInsideSlack);
}

/// The smallest ball with every support point on its boundary; its centre lies in their affine
/// hull, c = p0 + V lambda with (V^T V) lambda = |v_k|^2 / 2 for the columns v_k = p_k - p0.
/// An empty support gives an empty ball (radius -1), a single point a ball of radius 0.
template <int D>
EnclosingBall<D> ballThrough(const Support<D>& support) {
  if (support.size == 0) return {Point<D>::Zero(), -1};
  const Point<D>& p0 = support.points[0];
  if (support.size == 1) return {p0, 0};
  const int m = support.size - 1;
  using Edges = Eigen::Matrix<double, D, Eigen::Dynamic, 0, D, D>;
  using Gram = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, 0, D, D>;
  using Rhs = Eigen::Matrix<double, Eigen::Dynamic, 1, 0, D, 1>;
  Edges edges(D, m);
  for (int k = 0; k < m; ++k) edges.col(k) = support.points[static_cast<std::size_t>(k + 1)] - p0;
  const Gram gram = edges.transpose() * edges;
  const Rhs rhs = 0.5 * edges.colwise().squaredNorm().transpose();
  const Rhs lambda = gram.completeOrthogonalDecomposition().solve(rhs);
  EnclosingBall<D> ball{p0 + edges * lambda, 0};
  for (int k = 0; k < support.size; ++k) {
    const double distance = (support.points[static_cast<std::size_t>(k)] - ball.centre).norm();
    ball.radius = std::max(ball.radius, distance);
  }
  return ball;
}

/// The smallest ball enclosing points[0, end) with the support on its boundary (Welzl): each
/// point outside the ball so far must lie on the boundary of the ball of the points before it.
template <int D>
EnclosingBall<D> welzl(std::span<const Point<D>> points, std::size_t end, Support<D>& support) {
  EnclosingBall<D> ball = ballThrough(support);
  if (support.size == D + 1) return ball;
  for (std::size_t i = 0; i < end; ++i) {
    if (inside(ball, points[i])) continue;
    support.points[static_cast<std::size_t>(support.size++)] = points[i];
    ball = welzl(points, i, support);
    --support.size;
  }
  return ball;
}

template <int D>
EnclosingBall<D> enclose(std::span<Point<D>> points, Rng& rng) {
  if (points.empty()) throw UsageError("enclosing ball: no points");
  // A NaN point is inside no ball: Welzl's recursion would then try every support set
  // (exponential time, the hang of `learn` on a feature at 1e308 m).
  for (const Point<D>& p : points) {
    if (!p.allFinite()) throw UsageError("enclosing ball: a point is not finite");
  }
  for (std::size_t i = points.size(); i > 1; --i) std::swap(points[i - 1], points[rng.index(i)]);
  Support<D> support;
  EnclosingBall<D> ball = welzl<D>(points, points.size(), support);
  ball.radius = 0;
  for (const Point<D>& p : points) ball.radius = std::max(ball.radius, (p - ball.centre).norm());
  return ball;
}

}  // namespace

Circle minimumEnclosingCircle(std::span<const Eigen::Vector2d> points, Rng& rng) {
  std::vector<Eigen::Vector2d> copy(points.begin(), points.end());
  return enclose<2>(copy, rng);
}

Ball minimumEnclosingBall(std::span<const Eigen::Vector3d> points, Rng& rng) {
  std::vector<Eigen::Vector3d> copy(points.begin(), points.end());
  return enclose<3>(copy, rng);
}

Circle minimumEnclosingCircleInPlace(std::span<Eigen::Vector2d> points, Rng& rng) {
  return enclose<2>(points, rng);
}

Ball minimumEnclosingBallInPlace(std::span<Eigen::Vector3d> points, Rng& rng) {
  return enclose<3>(points, rng);
}

}  // namespace stratagem::learning
