#pragma once
/// @file Sensor noise filtered out of a demonstration before its regions are fitted. A region
/// encloses every value of a segment, so its size follows the largest noise excursion (about
/// 4 standard deviations over thousands of samples) rather than the motion; a centred moving
/// average over a short window cuts that by the square root of the samples averaged, while the
/// motion, smooth at that scale, barely changes (a bias of a h^2 / 6 for acceleration a and
/// half-window h).

#include "stratagem/learning/demonstration.h"

namespace stratagem::learning {

/// `demo` with every series replaced by its centred moving average over the samples within
/// `half_window_s` of each time (fewer at the ends: the window is cut at the demonstration's
/// first and last times): positions, hand joints and forces by their mean; orientations by the
/// normalised mean of the quaternions turned into the hemisphere of the window's middle sample
/// (the mean of close rotations). Times, scene, sensors, keyframes and gaps are kept. A
/// half-window of 0 returns `demo` unchanged. Throws UsageError for a negative or non-finite
/// half-window.
Demonstration smoothedDemonstration(const Demonstration& demo, double half_window_s);

}  // namespace stratagem::learning
