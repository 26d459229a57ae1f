#include "stratagem/constraints/region.h"

#include <algorithm>
#include <string>
#include <utility>

#include "stratagem/core/error.h"

namespace stratagem::constraints {
namespace {

void requireSize(const char* what, Eigen::Index actual, int expected) {
  if (actual != expected) {
    throw UsageError(std::string("region: ") + what + " has " + std::to_string(actual) +
                     " components, expected " + std::to_string(expected));
  }
}

void requireShape(const MatrixRef& matrix, int rows, int cols) {
  if (matrix.rows() != rows || matrix.cols() != cols) {
    throw UsageError("region: error derivative is " + std::to_string(matrix.rows()) + "x" +
                     std::to_string(matrix.cols()) + ", expected " + std::to_string(rows) + "x" +
                     std::to_string(cols));
  }
}

}  // namespace

SamplingBounds::SamplingBounds(Eigen::VectorXd lo, Eigen::VectorXd hi)
    : lo_(std::move(lo)), hi_(std::move(hi)) {
  if (lo_.size() == 0 || lo_.size() != hi_.size()) {
    throw UsageError("sampling bounds: lo and hi must have the same non-zero size");
  }
  if (!lo_.allFinite() || !hi_.allFinite() || (lo_.array() > hi_.array()).any()) {
    throw UsageError("sampling bounds: need finite lo <= hi");
  }
}

SamplingBounds SamplingBounds::cube(int dimension, double half_width) {
  return SamplingBounds(Eigen::VectorXd::Constant(dimension, -half_width),
                        Eigen::VectorXd::Constant(dimension, half_width));
}

Region::Region(int dimension, int error_dimension)
    : dimension_(dimension), error_dimension_(error_dimension) {}

void Region::checkValue(const ConstVectorRef& value) const {
  requireSize("value", value.size(), dimension_);
}

const SamplingBounds* Region::boundsFor(const SamplingBounds& bounds) const {
  if (isBounded()) return nullptr;
  requireSize("sampling bounds", bounds.dimension(), dimension_);
  return &bounds;
}

bool Region::contains(const ConstVectorRef& value) const {
  checkValue(value);
  return doContains(value);
}

double Region::margin(const ConstVectorRef& value) const {
  checkValue(value);
  if (doContains(value)) return std::max(0.0, doDepth(value));
  Eigen::VectorXd e(errorDimension());
  Eigen::MatrixXd derivative(errorDimension(), dimension());
  doError(value, e, derivative);
  return -e.norm();
}

void Region::error(const ConstVectorRef& value, VectorRef error, MatrixRef derivative) const {
  checkValue(value);
  requireSize("error", error.size(), error_dimension_);
  requireShape(derivative, error_dimension_, dimension_);
  doError(value, error, derivative);
}

void Region::closestPoint(const ConstVectorRef& value, VectorRef closest) const {
  checkValue(value);
  requireSize("closest point", closest.size(), dimension_);
  doClosestPoint(value, closest);
}

bool Region::sample(Rng& rng, VectorRef value) const {
  if (!isBounded()) throw UsageError("region: an unbounded region needs sampling bounds");
  requireSize("sample", value.size(), dimension_);
  return doSample(rng, nullptr, value);
}

bool Region::sample(Rng& rng, const SamplingBounds& bounds, VectorRef value) const {
  requireSize("sample", value.size(), dimension_);
  return doSample(rng, boundsFor(bounds), value);
}

double Region::volume() const {
  if (!isBounded()) throw UsageError("region: an unbounded region needs sampling bounds");
  return doVolume(nullptr);
}

double Region::volume(const SamplingBounds& bounds) const { return doVolume(boundsFor(bounds)); }

}  // namespace stratagem::constraints
