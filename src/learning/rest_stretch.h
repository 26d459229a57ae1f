#pragma once
/// @file (internal to learning) Where a demonstration rests within a slow stretch: a keyframe
/// is where the demonstrator stops, and the node probability stays high over the slow ends of
/// the motions on either side as well (a long approach creeps its last centimetre), so the
/// strongest probability may lie where the hand still creeps, millimetres from its rest.

#include <cstddef>
#include <vector>

#include "demo_measures.h"
#include "stratagem/learning/demonstration.h"

namespace stratagem::learning {

/// Finds the rest within a stretch of samples of one demonstration. The demonstration is
/// smoothed (moving mean); the noise left in each channel (a pose's position, its orientation,
/// a hand's joints) is estimated from the raw samples' residual to that mean (a median, robust
/// to the motion), divided by the root of the window's sample count.
class RestFinder {
 public:
  /// Smooths `demo` with `half_window_s` (> 0) and estimates its channels' noise.
  RestFinder(const Demonstration& demo, double half_window_s);

  /// The middle sample of the longest part of `stretch` over which every channel stays within
  /// kRestNoiseMultiple of its noise level (positions and joints per axis, from their least to
  /// their largest value; orientations from the part's first sample); `fallback` when that part
  /// is shorter than the smoothing window (a slow turn rather than a stop).
  std::size_t restingMiddle(SampleRange stretch, std::size_t fallback) const;

  /// How many noise levels a channel may wander within a rest: the range of smoothed noise over
  /// a pause of a few windows stays within about 4 of them.
  static constexpr double kRestNoiseMultiple = 6.0;

 private:
  /// A position's or a hand's joints, smoothed, per sample.
  struct ValueChannel {
    std::vector<Eigen::VectorXd> values;
    double tolerance = 0;  ///< kRestNoiseMultiple noise levels
  };
  /// An orientation, smoothed, per sample.
  struct OrientationChannel {
    std::vector<Eigen::Quaterniond> orientations;
    double tolerance = 0;  ///< kRestNoiseMultiple noise levels, radians
  };
  /// The last sample from `first` on (at most `last`) up to which every channel stays put.
  std::size_t restsUntil(std::size_t first, std::size_t last) const;

  std::vector<ValueChannel> values_;
  std::vector<OrientationChannel> orientations_;
  std::size_t window_samples_ = 1;
};

}  // namespace stratagem::learning
