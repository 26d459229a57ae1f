#include "region_properties.h"

#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "allocation_counter.h"

namespace stratagem::constraints::testing {
namespace {

constexpr int kValues = 150;            // random values per region
constexpr int kSamples = 4000;          // region samples per region
constexpr int kClosestSamples = 400;    // of which the closest points are checked against
constexpr int kReferenceDraws = 60000;  // Monte Carlo draws per region

double distanceOf(const RegionCase& c, const Value& a, const Value& b) {
  return c.distance ? c.distance(a, b) : (a - b).norm();
}

bool drawSample(const RegionCase& c, Rng& rng, Value& out) {
  out.resize(c.region->dimension());
  return c.bounds ? c.region->sample(rng, *c.bounds, out) : c.region->sample(rng, out);
}

double volumeOf(const RegionCase& c) {
  return c.bounds ? c.region->volume(*c.bounds) : c.region->volume();
}

bool withinBounds(const RegionCase& c, const Value& v) {
  return !c.bounds || ((v.array() >= c.bounds->lo().array()).all() &&
                       (v.array() <= c.bounds->hi().array()).all());
}

/// The region's error at v.
Value errorAt(const Region& region, const Value& v) {
  Value e(region.errorDimension());
  Eigen::MatrixXd d(region.errorDimension(), region.dimension());
  region.error(v, e, d);
  return e;
}

void checkValue(const RegionCase& c, const Value& v) {
  const Region& region = *c.region;
  Value e(region.errorDimension());
  Eigen::MatrixXd d(region.errorDimension(), region.dimension());
  region.error(v, e, d);
  Value closest(region.dimension());
  region.closestPoint(v, closest);
  ASSERT_TRUE(e.allFinite() && d.allFinite() && closest.allFinite()) << v.transpose();
  const bool inside = region.contains(v);
  EXPECT_EQ(inside, e.isZero(0)) << v.transpose() << " error " << e.transpose();
  EXPECT_TRUE(region.contains(closest)) << v.transpose() << " -> " << closest.transpose();
  if (inside) {
    EXPECT_EQ(closest, v);
    EXPECT_TRUE(d.isZero(0));
  }
  if (c.point_like) {
    EXPECT_LE((e - (v - closest)).norm(), 1e-12 * (1 + v.norm())) << v.transpose();
  }
}

std::vector<Value> drawSamples(const RegionCase& c, Rng& rng) {
  std::vector<Value> samples(kSamples);
  for (Value& s : samples) {
    const bool drawn = drawSample(c, rng, s);
    EXPECT_TRUE(drawn);
    if (!drawn) return {};
  }
  return samples;
}

void checkSamplesInside(const RegionCase& c, const std::vector<Value>& samples) {
  for (const Value& s : samples) {
    ASSERT_TRUE(c.region->contains(s)) << s.transpose();
    ASSERT_TRUE(withinBounds(c, s)) << s.transpose();
  }
}

void checkClosestAgainstSamples(const RegionCase& c, Rng& rng, const std::vector<Value>& samples) {
  for (int i = 0; i < kValues / 3; ++i) {
    const Value v = c.draw_value(rng);
    Value closest(v.size());
    c.region->closestPoint(v, closest);
    const double best = distanceOf(c, v, closest);
    for (std::size_t j = 0; j < samples.size() && j < kClosestSamples; ++j) {
      const Value& s = samples[j];
      ASSERT_LE(best, distanceOf(c, v, s) + 1e-9 * (1 + v.norm()))
          << "value " << v.transpose() << " closest " << closest.transpose() << " sample "
          << s.transpose();
    }
  }
}

/// The fraction of reference draws in the sampled set, and those draws.
std::vector<Value> referenceInside(const RegionCase& c, Rng& rng) {
  std::vector<Value> inside;
  for (int i = 0; i < kReferenceDraws; ++i) {
    Value v = c.draw_reference(rng);
    if (c.region->contains(v) && withinBounds(c, v)) inside.push_back(std::move(v));
  }
  return inside;
}

void checkVolume(const RegionCase& c, const std::vector<Value>& inside) {
  const double volume = volumeOf(c);
  ASSERT_TRUE(std::isfinite(volume) && volume >= 0) << volume;
  const double p = volume / c.reference_measure;
  const double estimate = static_cast<double>(inside.size()) / kReferenceDraws;
  const double sigma = std::sqrt(std::max(p * (1 - p), 1e-4) / kReferenceDraws);
  EXPECT_NEAR(estimate, p, 5 * sigma) << "volume " << volume << " of " << c.reference_measure;
}

/// The statistics whose distributions samples and Monte Carlo points must share: each
/// component, the length, and the distance from the z axis (the length of the first two).
double statistic(const Value& v, Eigen::Index which) {
  if (which < v.size()) return v[which];
  if (which == v.size()) return v.norm();
  return v.head(std::min<Eigen::Index>(2, v.size())).norm();
}

/// Samples and Monte Carlo points of the region agree on the share below thresholds of every
/// statistic.
void checkUniformity(const RegionCase& c, Rng& rng, const std::vector<Value>& samples,
                     const std::vector<Value>& inside) {
  if (inside.size() < 400 || samples.empty()) return;
  for (Eigen::Index which = 0; which < c.region->dimension() + 2; ++which) {
    const double threshold = statistic(samples[rng.index(samples.size())], which);
    const auto share = [&](const std::vector<Value>& values) {
      const auto below = std::count_if(values.begin(), values.end(), [&](const Value& v) {
        return statistic(v, which) < threshold;
      });
      return static_cast<double>(below) / static_cast<double>(values.size());
    };
    const double a = share(samples);
    const double b = share(inside);
    const double spread =
        std::sqrt(std::max(b * (1 - b), 1e-3) * (1.0 / samples.size() + 1.0 / inside.size()));
    EXPECT_NEAR(a, b, 5 * spread + 1e-3) << "statistic " << which << " below " << threshold;
  }
}

/// Differences of the error at v with step h: central, or one-sided (direction +1 or -1).
Eigen::MatrixXd difference(const Region& region, const Value& v, double h, int direction) {
  Eigen::MatrixXd d(region.errorDimension(), region.dimension());
  for (Eigen::Index j = 0; j < v.size(); ++j) {
    Value plus = v;
    Value minus = v;
    if (direction >= 0) plus[j] += h;
    if (direction <= 0) minus[j] -= h;
    d.col(j) = (errorAt(region, plus) - errorAt(region, minus)) / (direction == 0 ? 2 * h : h);
  }
  return d;
}

bool neighboursOutside(const Region& region, const Value& v, double h) {
  for (Eigen::Index j = 0; j < v.size(); ++j) {
    for (const double step : {-h, h}) {
      Value w = v;
      w[j] += step;
      if (region.contains(w)) return false;
    }
  }
  return !region.contains(v);
}

void checkDerivative(const RegionCase& c, Rng& rng) {
  const Region& region = *c.region;
  int checked = 0;
  int outside = 0;
  for (int i = 0; i < kValues; ++i) {
    const Value v = c.draw_value(rng);
    const double h = 1e-6 * (1 + v.norm());
    if (!neighboursOutside(region, v, 2 * h)) continue;
    ++outside;
    const Eigen::MatrixXd forward = difference(region, v, 2 * h, 1);
    const Eigen::MatrixXd backward = difference(region, v, 2 * h, -1);
    if ((forward - backward).norm() > 1e-3 * (1 + forward.norm())) continue;  // a kink nearby
    const Eigen::MatrixXd fine = difference(region, v, h / 4, 0);
    Value e(region.errorDimension());
    Eigen::MatrixXd d(region.errorDimension(), region.dimension());
    region.error(v, e, d);
    EXPECT_LE((d - fine).norm(), 1e-5 * (1 + fine.norm()))
        << "at " << v.transpose() << "\nanalytic\n"
        << d << "\nnumeric\n"
        << fine;
    ++checked;
  }
  if (outside >= 20) {
    EXPECT_GE(checked, outside / 2) << "too many values near kinks";
  }
}

void checkNoAllocation(const RegionCase& c, Rng& rng) {
  const Region& region = *c.region;
  const Value v = c.draw_value(rng);
  Value e(region.errorDimension());
  Eigen::MatrixXd d(region.errorDimension(), region.dimension());
  Value out(region.dimension());
  const std::size_t before = stratagem::testing::allocationCount();
  bool inside = region.contains(v);
  region.error(v, e, d);
  region.closestPoint(v, out);
  inside = (c.bounds ? region.sample(rng, *c.bounds, out) : region.sample(rng, out)) || inside;
  const double volume = volumeOf(c);
  const std::size_t after = stratagem::testing::allocationCount();
  EXPECT_EQ(after, before) << "allocations in region calls (" << inside << volume << ")";
}

/// Margins: minus the error norm outside; inside, >= 0 and, for regions in Euclidean space, a
/// radius of a ball around the value that stays inside (a random direction checked per sample).
void checkMargin(const RegionCase& c, Rng& rng, const std::vector<Value>& samples) {
  const Region& region = *c.region;
  for (int i = 0; i < kValues; ++i) {
    const Value v = c.draw_value(rng);
    if (region.contains(v)) continue;
    Value e(region.errorDimension());
    Eigen::MatrixXd d(region.errorDimension(), region.dimension());
    region.error(v, e, d);
    EXPECT_NEAR(region.margin(v), -e.norm(), 1e-12) << v.transpose();
  }
  const bool euclidean = c.point_like && !c.distance;
  for (const Value& v : samples) {
    const double margin = region.margin(v);
    ASSERT_GE(margin, 0) << v.transpose();
    if (!euclidean || !std::isfinite(margin)) continue;
    Value direction = Value::NullaryExpr(v.size(), [&] { return rng.normal(); });
    direction.normalize();
    EXPECT_TRUE(region.contains(v + 0.999 * margin * direction))
        << v.transpose() << " margin " << margin;
  }
}

}  // namespace

Value uniformInBox(Rng& rng, const Value& lo, const Value& hi) {
  Value v(lo.size());
  for (Eigen::Index i = 0; i < v.size(); ++i) v[i] = rng.uniform(lo[i], hi[i]);
  return v;
}

void useReferenceBox(RegionCase& c, const Value& lo, const Value& hi, double margin) {
  c.draw_reference = [lo, hi](Rng& rng) { return uniformInBox(rng, lo, hi); };
  c.reference_measure = (hi - lo).prod();
  const Value wide_lo = lo.array() - margin;
  const Value wide_hi = hi.array() + margin;
  c.draw_value = [wide_lo, wide_hi](Rng& rng) { return uniformInBox(rng, wide_lo, wide_hi); };
}

void checkRegionProperties(const RegionCase& c, Rng& rng) {
  for (int i = 0; i < kValues; ++i) checkValue(c, c.draw_value(rng));
  const std::vector<Value> samples = drawSamples(c, rng);
  for (int i = 0; i < 20 && i < static_cast<int>(samples.size()); ++i) checkValue(c, samples[i]);
  checkSamplesInside(c, samples);
  checkClosestAgainstSamples(c, rng, samples);
  const std::vector<Value> inside = referenceInside(c, rng);
  checkVolume(c, inside);
  checkUniformity(c, rng, samples, inside);
  checkDerivative(c, rng);
  checkNoAllocation(c, rng);
  checkMargin(c, rng, samples);
}

void checkFiniteAt(const Region& region, const Value& value) {
  Value e(region.errorDimension());
  Eigen::MatrixXd d(region.errorDimension(), region.dimension());
  region.error(value, e, d);
  Value closest(region.dimension());
  region.closestPoint(value, closest);
  EXPECT_TRUE(e.allFinite()) << value.transpose() << ": " << e.transpose();
  EXPECT_TRUE(d.allFinite()) << value.transpose() << ":\n" << d;
  EXPECT_TRUE(closest.allFinite()) << value.transpose() << ": " << closest.transpose();
  EXPECT_EQ(region.contains(value), e.isZero(0)) << value.transpose();
  EXPECT_TRUE(region.contains(closest)) << value.transpose() << " -> " << closest.transpose();
}

}  // namespace stratagem::constraints::testing
