#include "stratagem/learning/enclosing.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <optional>
#include <vector>

#include <Eigen/Geometry>
#include <Eigen/LU>

#include "stratagem/core/error.h"
#include "stratagem/core/pose.h"

namespace stratagem::learning {
namespace {

constexpr double kTolerance = 1e-9;

// Brute force: the smallest ball through every subset of 1 to D + 1 points that holds them
// all, with the circumcentres written out independently of the solver's own formula.

std::optional<Circle> circleThrough(const std::vector<Eigen::Vector2d>& p) {
  if (p.size() == 1) return Circle{p[0], 0};
  if (p.size() == 2) return Circle{(p[0] + p[1]) / 2, (p[0] - p[1]).norm() / 2};
  const Eigen::Vector2d a = p[1] - p[0];
  const Eigen::Vector2d b = p[2] - p[0];
  const double d = 2 * (a.x() * b.y() - a.y() * b.x());
  if (std::abs(d) < 1e-14) return std::nullopt;
  const Eigen::Vector2d u((b.y() * a.squaredNorm() - a.y() * b.squaredNorm()) / d,
                          (a.x() * b.squaredNorm() - b.x() * a.squaredNorm()) / d);
  return Circle{p[0] + u, u.norm()};
}

std::optional<Ball> ballThrough(const std::vector<Eigen::Vector3d>& p) {
  if (p.size() == 1) return Ball{p[0], 0};
  if (p.size() == 2) return Ball{(p[0] + p[1]) / 2, (p[0] - p[1]).norm() / 2};
  const Eigen::Vector3d a = p[1] - p[0];
  const Eigen::Vector3d b = p[2] - p[0];
  if (p.size() == 3) {
    const Eigen::Vector3d n = a.cross(b);
    if (n.squaredNorm() < 1e-20) return std::nullopt;
    const Eigen::Vector3d u =
        (a.squaredNorm() * b - b.squaredNorm() * a).cross(n) / (2 * n.squaredNorm());
    return Ball{p[0] + u, u.norm()};
  }
  Eigen::Matrix3d m;
  m << a.transpose(), b.transpose(), (p[3] - p[0]).transpose();
  if (std::abs(m.determinant()) < 1e-14) return std::nullopt;
  const Eigen::Vector3d rhs(a.squaredNorm(), b.squaredNorm(), (p[3] - p[0]).squaredNorm());
  const Eigen::Vector3d u = m.fullPivLu().solve(rhs / 2);
  return Ball{p[0] + u, u.norm()};
}

template <int D, class Through>
double bruteForceRadius(const std::vector<Eigen::Matrix<double, D, 1>>& points, Through through) {
  const std::size_t n = points.size();
  double best = std::numeric_limits<double>::infinity();
  std::vector<Eigen::Matrix<double, D, 1>> subset;
  for (std::size_t mask = 1; mask < (std::size_t{1} << n); ++mask) {
    subset.clear();
    for (std::size_t i = 0; i < n; ++i) {
      if (mask & (std::size_t{1} << i)) subset.push_back(points[i]);
    }
    if (subset.size() > D + 1) continue;
    const auto ball = through(subset);
    if (!ball || ball->radius >= best) continue;
    const bool holds = std::all_of(points.begin(), points.end(), [&](const auto& p) {
      return (p - ball->centre).norm() <= ball->radius * (1 + kTolerance) + kTolerance;
    });
    if (holds) best = ball->radius;
  }
  return best;
}

template <int D>
void expectEncloses(const EnclosingBall<D>& ball,
                    const std::vector<Eigen::Matrix<double, D, 1>>& points) {
  for (const auto& p : points) EXPECT_LE((p - ball.centre).norm(), ball.radius + kTolerance);
}

TEST(EnclosingTest, CircleMatchesBruteForceOnRandomPoints) {
  Rng rng(7);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = 1 + rng.index(9);
    std::vector<Eigen::Vector2d> points(n);
    for (auto& p : points) p = Eigen::Vector2d(rng.uniform(-1, 1), rng.uniform(-2, 2));
    const Circle circle = minimumEnclosingCircle(points, rng);
    SCOPED_TRACE(::testing::Message() << "trial " << trial << ", " << n << " points");
    expectEncloses(circle, points);
    EXPECT_NEAR(circle.radius, bruteForceRadius<2>(points, circleThrough), kTolerance);
  }
}

TEST(EnclosingTest, BallMatchesBruteForceOnRandomPoints) {
  Rng rng(11);
  for (int trial = 0; trial < 200; ++trial) {
    const std::size_t n = 1 + rng.index(10);
    std::vector<Eigen::Vector3d> points(n);
    for (auto& p : points) p = Eigen::Vector3d(rng.normal(), rng.normal(), 0.3 * rng.normal());
    const Ball ball = minimumEnclosingBall(points, rng);
    SCOPED_TRACE(::testing::Message() << "trial " << trial << ", " << n << " points");
    expectEncloses(ball, points);
    EXPECT_NEAR(ball.radius, bruteForceRadius<3>(points, ballThrough), kTolerance);
  }
}

TEST(EnclosingTest, BallMatchesBruteForceOnMorePoints) {
  Rng rng(13);
  std::vector<Eigen::Vector3d> points(16);
  for (auto& p : points)
    p = Eigen::Vector3d(rng.uniform(0, 1), rng.uniform(0, 1), rng.uniform(0, 1));
  const Ball ball = minimumEnclosingBall(points, rng);
  expectEncloses(ball, points);
  EXPECT_NEAR(ball.radius, bruteForceRadius<3>(points, ballThrough), kTolerance);
}

TEST(EnclosingTest, HandlesDegenerateSets) {
  Rng rng(3);
  const std::vector<Eigen::Vector3d> same(5, Eigen::Vector3d(1, 2, 3));
  const Ball point = minimumEnclosingBall(same, rng);
  EXPECT_EQ(point.radius, 0);
  EXPECT_EQ(point.centre, Eigen::Vector3d(1, 2, 3));

  std::vector<Eigen::Vector3d> line;
  for (int i = 0; i <= 10; ++i) line.emplace_back(0.1 * i, 0.2 * i, -0.1 * i);
  const Ball segment = minimumEnclosingBall(line, rng);
  EXPECT_NEAR(segment.radius, Eigen::Vector3d(1, 2, -1).norm() / 2, kTolerance);
  EXPECT_TRUE(segment.centre.isApprox(Eigen::Vector3d(0.5, 1, -0.5), kTolerance));

  std::vector<Eigen::Vector2d> polygon;  // a regular 12-gon: every vertex on the circle
  for (int i = 0; i < 12; ++i) {
    polygon.emplace_back(3 + 2 * std::cos(kPi * i / 6), -1 + 2 * std::sin(kPi * i / 6));
  }
  const Circle circle = minimumEnclosingCircle(polygon, rng);
  EXPECT_NEAR(circle.radius, 2, kTolerance);
  EXPECT_TRUE(circle.centre.isApprox(Eigen::Vector2d(3, -1), kTolerance));

  std::vector<Eigen::Vector3d> flat;  // coplanar points: the ball is their circle's
  for (int i = 0; i < 8; ++i) flat.emplace_back(std::cos(kPi * i / 4), std::sin(kPi * i / 4), 0.5);
  const Ball disc = minimumEnclosingBall(flat, rng);
  EXPECT_NEAR(disc.radius, 1, kTolerance);
  EXPECT_TRUE(disc.centre.isApprox(Eigen::Vector3d(0, 0, 0.5), kTolerance));
}

TEST(EnclosingTest, ManyPointsAreEnclosedWhateverTheSeed) {
  Rng draw(5);
  std::vector<Eigen::Vector3d> points(5000);
  for (auto& p : points) p = Eigen::Vector3d(draw.normal(), draw.normal(), draw.normal());
  Rng first(1);
  Rng second(2);
  const Ball a = minimumEnclosingBall(points, first);
  const Ball b = minimumEnclosingBall(points, second);
  expectEncloses(a, points);
  EXPECT_NEAR(a.radius, b.radius, 1e-12);
  EXPECT_TRUE(a.centre.isApprox(b.centre, 1e-9));
  // Minimal: some point lies on the boundary (at least two do, in fact).
  const auto touching = std::count_if(points.begin(), points.end(), [&](const auto& p) {
    return (p - a.centre).norm() >= a.radius * (1 - 1e-12);
  });
  EXPECT_GE(touching, 2);
}

TEST(EnclosingTest, InPlaceReordersOnly) {
  Rng rng(9);
  std::vector<Eigen::Vector2d> points{{0, 0}, {4, 0}, {1, 1}, {2, -1}};
  const Circle copy = minimumEnclosingCircle(points, rng);
  const Circle in_place = minimumEnclosingCircleInPlace(points, rng);
  EXPECT_NEAR(copy.radius, 2, kTolerance);
  EXPECT_NEAR(in_place.radius, 2, kTolerance);
  EXPECT_EQ(points.size(), 4u);
}

TEST(EnclosingTest, RefusesNoPoints) {
  Rng rng(1);
  EXPECT_THROW(minimumEnclosingBall({}, rng), UsageError);
  EXPECT_THROW(minimumEnclosingCircle({}, rng), UsageError);
}

TEST(EnclosingTest, RefusesNonFinitePointsAtOnce) {
  // 40 NaN points took Welzl's recursion through every support set (learn hung for minutes).
  Rng rng(1);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  std::vector<Eigen::Vector2d> circle(40, Eigen::Vector2d(nan, 0));
  std::vector<Eigen::Vector3d> ball(40,
                                    Eigen::Vector3d(0, 0, std::numeric_limits<double>::infinity()));
  EXPECT_THROW(minimumEnclosingCircle(circle, rng), UsageError);
  EXPECT_THROW(minimumEnclosingBall(ball, rng), UsageError);
}

}  // namespace
}  // namespace stratagem::learning
