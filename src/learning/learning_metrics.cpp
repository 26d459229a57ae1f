#include "stratagem/learning/learning_metrics.h"

#include "stratagem/constraints/constrained_object.h"

#include <algorithm>
#include <array>
#include <boost/math/distributions/beta.hpp>
#include <cmath>
#include <limits>
#include <memory>
#include <string>

#include "demo_measures.h"
#include "region_spec_of.h"
#include "stratagem/constraints/frame_change.h"
#include "stratagem/constraints/region.h"
#include "stratagem/constraints/region_spec.h"
#include "stratagem/core/error.h"
#include "stratagem/core/pose.h"
#include "stratagem/core/rng.h"
#include "stratagem/learning/constrained_values.h"

namespace stratagem::learning {
namespace {

using strategy::RegionType;

int dimensionOf(const strategy::Region& region, Quantity quantity) {
  return quantity == Quantity::kJoints ? static_cast<int>(region.min.size()) : 3;
}

/// A region with its pose in the frame both regions are compared in.
struct PlacedRegion {
  constraints::RegionSpec spec;
  std::shared_ptr<const constraints::Region> region;
  Eigen::Isometry3d frame = Eigen::Isometry3d::Identity();   ///< its frame in the common one
  Eigen::Isometry3d offset = Eigen::Isometry3d::Identity();  ///< its offset in its frame
  Eigen::Isometry3d pose() const { return frame * offset; }
};

PlacedRegion placed(const strategy::DomainConstraint& constraint, const Eigen::Isometry3d& frame) {
  PlacedRegion placed;
  placed.spec = regionSpecOf(constraint.region);
  placed.region = constraints::makeRegion(placed.spec, constraint.quantity,
                                          dimensionOf(constraint.region, constraint.quantity));
  placed.frame = frame;
  placed.offset = constraint.region.offset.toIsometry();
  return placed;
}

double cut(double value, double extent) { return std::clamp(value, -extent, extent); }

/// The axis-aligned bounding box [lo, hi] of a 3-component region in its own frame, every
/// side cut at `extent`.
std::array<Eigen::Vector3d, 2> ownBounds(const constraints::RegionSpec& spec, double extent) {
  const Eigen::Vector3d cube = Eigen::Vector3d::Constant(extent);
  switch (spec.shape) {
    case constraints::RegionShape::kBox:
      return {spec.min.cwiseMax(-cube), spec.max.cwiseMin(cube)};
    case constraints::RegionShape::kSphere: {
      const double r = std::min(spec.radius.hi, extent);
      return {Eigen::Vector3d::Constant(-r), Eigen::Vector3d::Constant(r)};
    }
    case constraints::RegionShape::kCylinder: {
      const double r = std::min(spec.radius.hi, extent);
      return {Eigen::Vector3d(-r, -r, cut(spec.z.lo, extent)),
              Eigen::Vector3d(r, r, cut(spec.z.hi, extent))};
    }
    case constraints::RegionShape::kCone: {
      if (spec.half_angle.hi >= kPi / 2)
        return {Eigen::Vector3d(-extent, -extent, cut(spec.z.lo, extent)),
                Eigen::Vector3d(extent, extent, cut(spec.z.hi, extent))};
      const double z_hi = cut(spec.z.hi, extent);
      const double rho = std::min(std::max(z_hi, 0.0) * std::tan(spec.half_angle.hi), extent);
      return {Eigen::Vector3d(-rho, -rho, std::clamp(spec.z.lo, 0.0, extent)),
              Eigen::Vector3d(rho, rho, z_hi)};
    }
  }
  throw UsageError("unknown region shape");
}

/// Where the Monte Carlo samples are drawn.
struct SamplingDomain {
  enum class Kind { kBox, kSphere, kRotations };
  Kind kind = Kind::kBox;
  Eigen::VectorXd lo;  ///< kBox: lower corner
  Eigen::VectorXd hi;  ///< kBox: upper corner
  /// The samples are the region-frame values of both regions (joints; orientations of two
  /// regions whose frames coincide), with no frame change.
  bool direct = false;
};

/// The bounding box of a 3-component region in the common frame: its own box's corners moved
/// by its pose (points) or its rotation (vectors).
std::array<Eigen::Vector3d, 2> commonBounds(const PlacedRegion& region, Quantity quantity,
                                            double extent) {
  const auto [lo, hi] = ownBounds(region.spec, extent);
  const Eigen::Isometry3d pose = region.pose();
  Eigen::Vector3d common_lo = Eigen::Vector3d::Constant(std::numeric_limits<double>::infinity());
  Eigen::Vector3d common_hi = -common_lo;
  for (int corner = 0; corner < 8; ++corner) {
    const Eigen::Vector3d own((corner & 1) ? hi.x() : lo.x(), (corner & 2) ? hi.y() : lo.y(),
                              (corner & 4) ? hi.z() : lo.z());
    const Eigen::Vector3d moved =
        quantity == Quantity::kPosition ? Eigen::Vector3d(pose * own) : pose.linear() * own;
    common_lo = common_lo.cwiseMin(moved);
    common_hi = common_hi.cwiseMax(moved);
  }
  return {common_lo, common_hi};
}

SamplingDomain boxAround(const PlacedRegion& a, const PlacedRegion& b, Quantity quantity,
                         double extent) {
  const auto box_a = commonBounds(a, quantity, extent);
  const auto box_b = commonBounds(b, quantity, extent);
  return {SamplingDomain::Kind::kBox, box_a[0].cwiseMin(box_b[0]), box_a[1].cwiseMax(box_b[1]),
          false};
}

/// The box around both boxes of joints (cut at `extent`) or of coinciding orientation regions
/// (angles are finite; a width of at most a turn).
SamplingDomain directBoxAround(const PlacedRegion& a, const PlacedRegion& b, double extent,
                               bool angles) {
  Eigen::VectorXd lo = a.spec.min.cwiseMin(b.spec.min);
  Eigen::VectorXd hi = a.spec.max.cwiseMax(b.spec.max);
  if (angles) {
    hi = hi.cwiseMin((lo.array() + 2 * kPi).matrix());
  } else {
    lo = lo.cwiseMax(-extent);
    hi = hi.cwiseMin(extent);
  }
  return {SamplingDomain::Kind::kBox, std::move(lo), std::move(hi), true};
}

bool sameRotation(const PlacedRegion& a, const PlacedRegion& b) {
  return (a.pose().linear() - b.pose().linear()).norm() < 1e-12;
}

SamplingDomain domainFor(const PlacedRegion& a, const PlacedRegion& b, Quantity quantity,
                         double extent) {
  switch (quantity) {
    case Quantity::kJoints:
      return directBoxAround(a, b, extent, false);
    case Quantity::kOrientation:
      if (sameRotation(a, b)) return directBoxAround(a, b, extent, true);
      return {SamplingDomain::Kind::kRotations, {}, {}, false};
    case Quantity::kAxisX:
    case Quantity::kAxisY:
    case Quantity::kAxisZ:
      return {SamplingDomain::Kind::kSphere, {}, {}, false};
    default:
      break;
  }
  const bool both_cones = a.spec.shape == constraints::RegionShape::kCone &&
                          b.spec.shape == constraints::RegionShape::kCone;
  if (isDirection(quantity) && both_cones) return {SamplingDomain::Kind::kSphere, {}, {}, false};
  return boxAround(a, b, quantity, extent);
}

Eigen::Vector3d unitNormal(Rng& rng) {
  Eigen::Vector3d v(rng.normal(), rng.normal(), rng.normal());
  while (v.squaredNorm() < 1e-24) v = Eigen::Vector3d(rng.normal(), rng.normal(), rng.normal());
  return v.normalized();
}

Eigen::Matrix3d uniformRotation(Rng& rng) {
  Eigen::Quaterniond q(rng.normal(), rng.normal(), rng.normal(), rng.normal());
  while (q.squaredNorm() < 1e-24)
    q = Eigen::Quaterniond(rng.normal(), rng.normal(), rng.normal(), rng.normal());
  return q.normalized().toRotationMatrix();
}

/// Whether a common-frame value (a point or vector) or rotation lies in the region.
bool holdsVector(const PlacedRegion& region, Quantity quantity, const Eigen::Vector3d& value) {
  const Eigen::Vector3d in_region =
      quantity == Quantity::kPosition
          ? constraints::pointInRegion(region.frame, region.offset, value).value
          : constraints::vectorInRegion(region.frame, region.offset, value).value;
  return region.region->contains(in_region);
}

bool holdsRotation(const PlacedRegion& region, const Eigen::Matrix3d& rotation) {
  return region.region->contains(
      constraints::orientationInRegion(region.frame, region.offset, rotation).value);
}

/// Whether a value drawn from `domain` lies in the region: region-frame values directly, the
/// others after the frame change.
bool holdsDrawn(const PlacedRegion& region, Quantity quantity, const SamplingDomain& domain,
                const Eigen::VectorXd& value) {
  return domain.direct ? region.region->contains(value)
                       : holdsVector(region, quantity, value.head<3>());
}

/// Writes one value uniform in a box or sphere domain (sized as the domain's values).
void draw(const SamplingDomain& domain, Rng& rng, Eigen::VectorXd& value) {
  if (domain.kind == SamplingDomain::Kind::kSphere) {
    value = unitNormal(rng);
    return;
  }
  for (Eigen::Index i = 0; i < value.size(); ++i)
    value[i] = rng.uniform(domain.lo[i], domain.hi[i]);
}

/// Counts the samples of the domain in `a`, in `b` and in both.
struct Counts {
  int either = 0;
  int both = 0;
};

void tally(bool in_a, bool in_b, Counts& counts) {
  counts.either += (in_a || in_b) ? 1 : 0;
  counts.both += (in_a && in_b) ? 1 : 0;
}

Counts countSamples(const PlacedRegion& a, const PlacedRegion& b, Quantity quantity,
                    const SamplingDomain& domain, const OverlapOptions& options) {
  Rng rng(options.seed);
  Counts counts;
  Eigen::VectorXd value(domain.kind == SamplingDomain::Kind::kBox ? domain.lo.size() : 3);
  for (int s = 0; s < options.samples; ++s) {
    if (domain.kind == SamplingDomain::Kind::kRotations) {
      const Eigen::Matrix3d rotation = uniformRotation(rng);
      tally(holdsRotation(a, rotation), holdsRotation(b, rotation), counts);
      continue;
    }
    draw(domain, rng, value);
    tally(holdsDrawn(a, quantity, domain, value), holdsDrawn(b, quantity, domain, value), counts);
  }
  return counts;
}

double volumeOf(const PlacedRegion& region, double extent) {
  if (region.region->isBounded()) return region.region->volume();
  return region.region->volume(
      constraints::SamplingBounds::cube(region.region->dimension(), extent));
}

void checkOverlapOptions(const OverlapOptions& options, const std::string& who) {
  if (options.samples <= 0 || !(options.unbounded_extent > 0) ||
      !std::isfinite(options.unbounded_extent))
    throw UsageError(who + ": samples and unbounded_extent must be > 0");
}

void checkComparable(const strategy::DomainConstraint& learned,
                     const strategy::DomainConstraint& truth, const OverlapOptions& options) {
  if (learned.object != truth.object || learned.quantity != truth.quantity)
    throw UsageError("regionOverlap: '" + learned.object + " " +
                     std::string(toString(learned.quantity)) + "' and '" + truth.object + " " +
                     std::string(toString(truth.quantity)) +
                     "' are not the same constrained object and quantity");
  if (learned.quantity == Quantity::kJoints && learned.region.min.size() != truth.region.min.size())
    throw UsageError("regionOverlap: joint boxes of " + std::to_string(learned.region.min.size()) +
                     " and " + std::to_string(truth.region.min.size()) + " joints");
  checkOverlapOptions(options, "regionOverlap");
}

RegionOverlap overlapOf(const PlacedRegion& learned, const PlacedRegion& truth, Quantity quantity,
                        const OverlapOptions& options) {
  const SamplingDomain domain = domainFor(learned, truth, quantity, options.unbounded_extent);
  const Counts counts = countSamples(learned, truth, quantity, domain, options);
  RegionOverlap overlap;
  overlap.samples_in_either = counts.either;
  overlap.iou = counts.either > 0 ? counts.both / static_cast<double>(counts.either) : 0.0;
  overlap.learned_volume = volumeOf(learned, options.unbounded_extent);
  overlap.true_volume = volumeOf(truth, options.unbounded_extent);
  overlap.volume_ratio = overlap.true_volume > 0 ? overlap.learned_volume / overlap.true_volume
                                                 : std::numeric_limits<double>::infinity();
  return overlap;
}

/// The index of the sample of `demo` nearest `time`.
std::size_t nearestSample(const Demonstration& demo, double time) {
  return learning::nearestSample(demo.times, time);
}

/// Whether a value measured in the region's frame (constrainedValues) lies in the region at
/// its offset.
bool holdsMeasured(const PlacedRegion& region, Quantity quantity, const Eigen::VectorXd& value) {
  if (quantity == Quantity::kJoints) return region.region->contains(value);
  const Eigen::Vector3d v = value.head<3>();
  if (quantity == Quantity::kOrientation) return holdsRotation(region, rotationFromRpy(v));
  return holdsVector(region, quantity, v);
}

/// Per sample first..last of `demo`: whether every constraint holds on it.
std::vector<char> holdAll(const std::vector<strategy::DomainConstraint>& constraints,
                          const Demonstration& demo, std::size_t first, std::size_t last) {
  std::vector<char> inside(last - first + 1, 1);
  for (const strategy::DomainConstraint& c : constraints) {
    const std::vector<char> holds =
        holdsOn(c, constrainedValues(demo, {c.object, c.quantity}, c.region.frame, first, last));
    for (std::size_t i = 0; i < holds.size(); ++i) inside[i] = inside[i] && holds[i];
  }
  return inside;
}

SegmentCoverage coverSamples(const std::vector<strategy::DomainConstraint>& constraints,
                             const Demonstration& demo, std::size_t first, std::size_t last) {
  SegmentCoverage segment;
  const std::vector<char> inside = holdAll(constraints, demo, first, last);
  segment.samples = static_cast<int>(inside.size());
  segment.inside = static_cast<int>(std::count(inside.begin(), inside.end(), char{1}));
  return segment;
}

void add(const SegmentCoverage& segment, Coverage& coverage) {
  coverage.samples += segment.samples;
  coverage.inside += segment.inside;
}

/// Whether constraintAllowance moves a body to give the quantity its value.
bool isMovable(Quantity quantity) {
  return quantity == Quantity::kPosition || quantity == Quantity::kOrientation ||
         quantity == Quantity::kAxisX || quantity == Quantity::kAxisY ||
         quantity == Quantity::kAxisZ;
}

/// A learned constraint tested on each allowance sample, its region made once.
struct SampledTest {
  const strategy::DomainConstraint* constraint;
  PlacedRegion region;  ///< its frame set per sample
  bool object_moves;    ///< its object lies on the moved body
  bool frame_moves;     ///< its frame lies on the moved body
};

/// The learned constraints of an allowance: those tested per sample and the others, which
/// hold or not on the unmoved demonstration.
struct SplitConstraints {
  std::vector<SampledTest> sampled;
  std::vector<strategy::DomainConstraint> unmoved;
};

SplitConstraints splitLearned(const strategy::DomainConstraint& truth,
                              std::span<const strategy::DomainConstraint* const> learned,
                              const Demonstration& demo) {
  SplitConstraints split;
  const bool movable = isMovable(truth.quantity);
  const std::string body = movable ? rigidBodyOf(demo, truth.object) : std::string();
  for (const strategy::DomainConstraint* c : learned) {
    const bool same = c->object == truth.object && c->quantity == truth.quantity;
    const bool object_moves = movable && rigidBodyOf(demo, c->object) == body;
    const bool frame_moves = movable && rigidBodyOf(demo, c->region.frame) == body;
    if (movable ? isMovable(c->quantity) && (object_moves || frame_moves) : same) {
      split.sampled.push_back(
          {c, placed(*c, Eigen::Isometry3d::Identity()), object_moves, frame_moves});
    } else if (movable) {
      split.unmoved.push_back(*c);
    }
  }
  return split;
}

/// The world motion of the body that gives `truth`'s quantity of an entity at world pose
/// `entity` the drawn value `x` (world point or direction; orientation: rpy in the region).
Eigen::Isometry3d bodyMotion(const PlacedRegion& truth, Quantity quantity,
                             const Eigen::Isometry3d& entity, const Eigen::VectorXd& x) {
  const Eigen::Vector3d origin = entity.translation();
  Eigen::Isometry3d motion = Eigen::Isometry3d::Identity();
  if (quantity == Quantity::kPosition) {
    motion.translation() = x.head<3>() - origin;
    return motion;
  }
  motion.linear() = quantity == Quantity::kOrientation
                        ? Eigen::Matrix3d(truth.pose().linear() * rotationFromRpy(x.head<3>()) *
                                          entity.linear().transpose())
                        : Eigen::Quaterniond::FromTwoVectors(
                              entity.linear().col(*constraints::axisOf(quantity)), x.head<3>())
                              .toRotationMatrix();
  motion.translation() = origin - motion.linear() * origin;  // turned about the origin
  return motion;
}

/// Whether a position, orientation or axis constraint holds on an entity at world pose
/// `entity`, the constraint's frame at world pose `frame`.
bool holdsOnPose(PlacedRegion& region, Quantity quantity, const Eigen::Isometry3d& entity,
                 const Eigen::Isometry3d& frame) {
  region.frame = frame;
  if (quantity == Quantity::kPosition) return holdsVector(region, quantity, entity.translation());
  if (quantity == Quantity::kOrientation) return holdsRotation(region, entity.linear());
  return holdsVector(region, quantity, entity.linear().col(*constraints::axisOf(quantity)));
}

/// Whether every sampled test holds at sample i with the body moved by `motion`.
bool holdsMoved(std::vector<SampledTest>& tests, const Demonstration& demo, std::size_t i,
                const Eigen::Isometry3d& motion) {
  for (SampledTest& test : tests) {
    const strategy::DomainConstraint& c = *test.constraint;
    Eigen::Isometry3d entity = framePose(demo, c.object, i);
    Eigen::Isometry3d frame = framePose(demo, c.region.frame, i);
    if (test.object_moves) entity = motion * entity;
    if (test.frame_moves) frame = motion * frame;
    if (!holdsOnPose(test.region, c.quantity, entity, frame)) return false;
  }
  return true;
}

/// Whether every sampled test (of the truth's object and quantity) holds on the drawn value.
bool holdsValue(std::vector<SampledTest>& tests, const Demonstration& demo, std::size_t i,
                const SamplingDomain& domain, const Eigen::VectorXd& x) {
  for (SampledTest& test : tests) {
    test.region.frame = framePose(demo, test.constraint->region.frame, i);
    if (!holdsDrawn(test.region, test.constraint->quantity, domain, x)) return false;
  }
  return true;
}

/// Draws a value of `domain` inside `region` by rejection; false when
/// constraints::kMaxRejectionDraws draws in a row miss it.
bool drawInside(const PlacedRegion& region, Quantity quantity, const SamplingDomain& domain,
                Rng& rng, Eigen::VectorXd& value) {
  for (int draws = 0; draws < constraints::kMaxRejectionDraws; ++draws) {
    draw(domain, rng, value);
    if (holdsDrawn(region, quantity, domain, value)) return true;
  }
  return false;
}

void checkTrials(int successes, int trials, double confidence) {
  if (successes < 0 || successes > trials || !(confidence > 0 && confidence < 1))
    throw UsageError("clopperPearson: need 0 <= successes <= trials and 0 < confidence < 1");
}

}  // namespace

std::vector<char> holdsOn(const strategy::DomainConstraint& constraint,
                          std::span<const Eigen::VectorXd> values) {
  const PlacedRegion region = placed(constraint, Eigen::Isometry3d::Identity());
  std::vector<char> holds;
  holds.reserve(values.size());
  for (const Eigen::VectorXd& value : values)
    holds.push_back(holdsMeasured(region, constraint.quantity, value) ? 1 : 0);
  return holds;
}

KeyframeAccuracy keyframeAccuracy(const std::vector<double>& detected,
                                  const std::vector<double>& truth, double margin_seconds) {
  KeyframeAccuracy accuracy;
  accuracy.score = scoreKeyframes(detected, truth, margin_seconds);
  const std::vector<KeyframePair> pairs = pairKeyframes(detected, truth, margin_seconds);
  double total = 0;
  for (const KeyframePair& pair : pairs)
    total += std::abs(detected[pair.detected] - truth[pair.truth]);
  accuracy.mean_timing_error_seconds =
      pairs.empty() ? 0.0 : total / static_cast<double>(pairs.size());
  return accuracy;
}

Coverage demonstrationCoverage(const strategy::StrategyGraph& learned, const Demonstration& demo,
                               const std::vector<double>& keyframes) {
  if (keyframes.size() != learned.nodes.size())
    throw UsageError("demonstrationCoverage: " + std::to_string(keyframes.size()) +
                     " keyframes for " + std::to_string(learned.nodes.size()) + " nodes");
  if (demo.times.empty()) throw UsageError("demonstrationCoverage: demonstration without samples");
  Coverage coverage;
  for (const strategy::Arc& arc : learned.arcs) {
    if (arc.sub_strategy) throw UsageError("demonstrationCoverage: a sub-strategy arc");
    const std::size_t from = nearestSample(demo, keyframes[learned.nodeIndex(arc.from).value()]);
    const std::size_t to = nearestSample(demo, keyframes[learned.nodeIndex(arc.to).value()]);
    if (to < from) throw UsageError("demonstrationCoverage: keyframes decrease along an arc");
    SegmentCoverage segment = coverSamples(arc.constraints, demo, from, to);
    segment.from = arc.from;
    segment.to = arc.to;
    add(segment, coverage);
    coverage.arcs.push_back(std::move(segment));
  }
  for (std::size_t n = 0; n < learned.nodes.size(); ++n) {
    const strategy::Node& node = learned.nodes[n];
    if (node.constraints.empty()) continue;
    const std::size_t sample = nearestSample(demo, keyframes[n]);
    SegmentCoverage segment = coverSamples(node.constraints, demo, sample, sample);
    segment.from = segment.to = node.id;
    add(segment, coverage);
    coverage.nodes.push_back(std::move(segment));
  }
  if (coverage.samples > 0)
    coverage.share = coverage.inside / static_cast<double>(coverage.samples);
  return coverage;
}

RegionOverlap regionOverlap(const strategy::DomainConstraint& learned,
                            const strategy::DomainConstraint& truth,
                            const OverlapOptions& options) {
  checkComparable(learned, truth, options);
  if (learned.region.frame != truth.region.frame)
    throw UsageError("regionOverlap: the regions stand in frames '" + learned.region.frame +
                     "' and '" + truth.region.frame + "'; give a demonstration to resolve them");
  const Eigen::Isometry3d common = Eigen::Isometry3d::Identity();
  return overlapOf(placed(learned, common), placed(truth, common), truth.quantity, options);
}

RegionOverlap regionOverlap(const strategy::DomainConstraint& learned,
                            const strategy::DomainConstraint& truth, const Demonstration& demo,
                            double time, const OverlapOptions& options) {
  if (learned.region.frame == truth.region.frame) return regionOverlap(learned, truth, options);
  checkComparable(learned, truth, options);
  if (demo.times.empty()) throw UsageError("regionOverlap: demonstration without samples");
  const std::size_t sample = nearestSample(demo, time);
  return overlapOf(placed(learned, framePose(demo, learned.region.frame, sample)),
                   placed(truth, framePose(demo, truth.region.frame, sample)), truth.quantity,
                   options);
}

double constraintAllowance(const strategy::DomainConstraint& truth,
                           std::span<const strategy::DomainConstraint* const> learned,
                           const Demonstration& demo, double from_time, double to_time,
                           const OverlapOptions& options) {
  checkOverlapOptions(options, "constraintAllowance");
  if (demo.times.empty()) throw UsageError("constraintAllowance: demonstration without samples");
  if (!(from_time <= to_time)) throw UsageError("constraintAllowance: from_time > to_time");
  const std::size_t first = nearestSample(demo, from_time);
  const std::size_t last = nearestSample(demo, to_time);
  SplitConstraints split = splitLearned(truth, learned, demo);
  const std::vector<char> unmoved = holdAll(split.unmoved, demo, first, last);
  PlacedRegion region = placed(truth, Eigen::Isometry3d::Identity());
  Eigen::VectorXd x(region.region->dimension());
  Rng rng(options.seed);
  int drawn = 0;
  int allowed = 0;
  for (; drawn < options.samples; ++drawn) {
    const std::size_t i = first + rng.index(last - first + 1);
    region.frame = framePose(demo, truth.region.frame, i);
    const SamplingDomain domain =
        domainFor(region, region, truth.quantity, options.unbounded_extent);
    if (!drawInside(region, truth.quantity, domain, rng, x)) break;
    if (!unmoved[i - first]) continue;
    const bool holds =
        isMovable(truth.quantity)
            ? holdsMoved(split.sampled, demo, i,
                         bodyMotion(region, truth.quantity, framePose(demo, truth.object, i), x))
            : holdsValue(split.sampled, demo, i, domain, x);
    allowed += holds ? 1 : 0;
  }
  return drawn > 0 ? allowed / static_cast<double>(drawn) : 1.0;
}

double clopperPearsonLower(int successes, int trials, double confidence) {
  checkTrials(successes, trials, confidence);
  if (successes == 0) return 0.0;
  const boost::math::beta_distribution<double> beta(successes, trials - successes + 1);
  return boost::math::quantile(beta, (1 - confidence) / 2);
}

double clopperPearsonUpper(int successes, int trials, double confidence) {
  checkTrials(successes, trials, confidence);
  if (successes == trials) return 1.0;
  const boost::math::beta_distribution<double> beta(successes + 1, trials - successes);
  return boost::math::quantile(beta, (1 + confidence) / 2);
}

}  // namespace stratagem::learning
