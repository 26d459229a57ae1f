#pragma once
/// @file The constrained regions of a domain constraint (Table I of the paper, FORMATS.md
/// "Constrained regions") as pure geometry. A region works on a value that is already expressed
/// in the region's own frame (frame_change.h does that change); it knows nothing of robots, time
/// or strategies.
///
/// Every region answers the same questions: does it contain a value, what is the error vector
/// (the displacement from the region to the value, zero inside) and its derivative, which point
/// of it is closest, a uniform sample and its volume. Calls write into caller-provided buffers
/// and never allocate (pass plain vectors and matrices: fixed-size Eigen types bind without a
/// copy, expressions would make a temporary).

#include <Eigen/Core>

#include "stratagem/core/rng.h"

namespace stratagem::constraints {

/// A read-only value of any dimension (binds to Eigen::Vector3d and VectorXd without a copy).
using ConstVectorRef = Eigen::Ref<const Eigen::VectorXd>;
/// A writable vector buffer of the exact size the call asks for.
using VectorRef = Eigen::Ref<Eigen::VectorXd>;
/// A writable matrix buffer of the exact size the call asks for.
using MatrixRef = Eigen::Ref<Eigen::MatrixXd>;

/// Every inequality of a region's definition is relaxed by this much (in the value's units,
/// radians for angles), so that values on the boundary — as sampling and projection produce
/// them, rounded — count as inside; degenerate regions (min = max) can then be sampled.
inline constexpr double kBoundaryTolerance = 1e-9;

/// Rejection sampling gives up (sample() returns false) after this many draws.
inline constexpr int kMaxRejectionDraws = 100000;

/// A finite axis-aligned box [lo, hi] in value space (region frame) that bounds sampling and
/// volume where a region is unbounded.
class SamplingBounds {
 public:
  /// The box [lo, hi]; throws UsageError unless both are finite, of the same non-zero size,
  /// and lo <= hi per component.
  SamplingBounds(Eigen::VectorXd lo, Eigen::VectorXd hi);
  /// The cube [-half_width, half_width]^dimension.
  static SamplingBounds cube(int dimension, double half_width);

  /// The number of components.
  int dimension() const { return static_cast<int>(lo_.size()); }
  /// Lower corner.
  const Eigen::VectorXd& lo() const { return lo_; }
  /// Upper corner.
  const Eigen::VectorXd& hi() const { return hi_; }
  /// The volume of the box.
  double volume() const { return (hi_ - lo_).prod(); }

 private:
  Eigen::VectorXd lo_;
  Eigen::VectorXd hi_;
};

/// A constrained region R of the paper's domain constraint o(q) in R: the plugin interface of
/// every region type. The public functions check buffer sizes (throwing UsageError on a
/// mismatch) and call the private virtual ones (the Drake Eval/DoEval pattern).
class Region {
 public:
  virtual ~Region() = default;

  /// The number of components of a value (3, or the number of joints of a joint box).
  int dimension() const { return dimension_; }
  /// The number of components of the error: dimension(), or 1 for a direction cone.
  int errorDimension() const { return error_dimension_; }
  /// Whether the region is bounded; an unbounded region samples and measures only its
  /// intersection with SamplingBounds.
  virtual bool isBounded() const = 0;

  /// Whether value (dimension()) lies in the region, up to kBoundaryTolerance.
  bool contains(const ConstVectorRef& value) const;
  /// The error of value: zero exactly when contains(value); otherwise, for point-like regions,
  /// value - closestPoint(value). Writes error (errorDimension()) and its derivative with
  /// respect to value, derivative (errorDimension() x dimension()), zero inside. Where the
  /// derivative is undefined (a region's centre, axis or apex) both stay finite.
  void error(const ConstVectorRef& value, VectorRef error, MatrixRef derivative) const;
  /// How far value is inside the region: the distance to its boundary inside (a lower bound
  /// where the boundary is curved in the value's meridian plane: cones), minus the error norm
  /// outside; in the value's units (radians for direction cones and angle boxes), +infinity
  /// inside a region without a boundary in reach (a box with no finite bound). Allocates.
  double margin(const ConstVectorRef& value) const;
  /// Writes the point of the region closest to value (dimension()); value itself inside. Where
  /// several points are closest (a centre or axis), the one towards +x is taken.
  void closestPoint(const ConstVectorRef& value, VectorRef closest) const;

  /// Writes a sample uniform in the region (dimension()); throws UsageError when the region is
  /// unbounded. Returns true.
  bool sample(Rng& rng, VectorRef value) const;
  /// Writes a sample uniform in the region, or in its intersection with bounds when it is
  /// unbounded (bounds are ignored otherwise). Returns false when that intersection is empty
  /// or so thin that kMaxRejectionDraws draws missed it.
  bool sample(Rng& rng, const SamplingBounds& bounds, VectorRef value) const;

  /// The volume of the region (solid angle in steradians for a direction cone); throws
  /// UsageError when the region is unbounded.
  double volume() const;
  /// The volume of the region, or of its intersection with bounds when it is unbounded.
  double volume(const SamplingBounds& bounds) const;

 protected:
  /// A region over values of `dimension` components with errors of `error_dimension`.
  Region(int dimension, int error_dimension);
  Region(const Region&) = default;
  Region& operator=(const Region&) = default;

 private:
  virtual bool doContains(const ConstVectorRef& value) const = 0;
  virtual void doError(const ConstVectorRef& value, VectorRef error,
                       MatrixRef derivative) const = 0;
  virtual void doClosestPoint(const ConstVectorRef& value, VectorRef closest) const = 0;
  /// The distance from value, inside the region, to its boundary (>= 0).
  virtual double doDepth(const ConstVectorRef& value) const = 0;
  /// bounds is null for a bounded region.
  virtual bool doSample(Rng& rng, const SamplingBounds* bounds, VectorRef value) const = 0;
  /// bounds is null for a bounded region.
  virtual double doVolume(const SamplingBounds* bounds) const = 0;

  void checkValue(const ConstVectorRef& value) const;
  const SamplingBounds* boundsFor(const SamplingBounds& bounds) const;

  int dimension_;
  int error_dimension_;
};

}  // namespace stratagem::constraints
