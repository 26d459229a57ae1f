#pragma once
/// @file (internal to learning) Small measures of demonstrations and their scenes that several
/// learning steps share.

#include <cstddef>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

#include "stratagem/learning/demonstration.h"
#include "stratagem/robot/scene.h"

namespace stratagem::learning {

/// A hand TCP's size, m, and a mesh object's (its extent is not read): what "near" means there.
inline constexpr double kHandSize_m = 0.1;

/// Samples first..last (inclusive) of a demonstration.
using SampleRange = std::pair<std::size_t, std::size_t>;

/// The index of the time in `times` (sorted, not empty) nearest `t`.
std::size_t nearestSample(const std::vector<double>& times, double t);

/// The samples of segment k (keyframe k to keyframe k + 1) of `demo`.
SampleRange segmentOf(const Demonstration& demo, const std::vector<double>& keyframes,
                      std::size_t k);

/// How far `entity`'s pose in `frame` (a pose entity or `world`) gets over the range from where
/// it is at its first sample: metres, degrees.
std::pair<double, double> drift(const Demonstration& demo, std::string_view entity,
                                std::string_view frame, SampleRange range);

/// Thresholds under which a pose stands still (metres, degrees).
struct StillThresholds {
  double distance = 0.01;
  double angle_deg = 5.0;
};

/// Whether the entity's world pose stays within `still` of where it starts, over all of `demo`.
bool staysPut(const Demonstration& demo, std::string_view entity, const StillThresholds& still);

/// Whether the entity (an object or its feature) belongs to a fixed scene object: not held, and
/// without pose channels or staying put in the demonstration.
bool isFixedObject(const Demonstration& demo, std::string_view entity,
                   const StillThresholds& still);

/// The free scene objects: recorded (pose channels of their own), not held, not fixed.
std::vector<std::string> freeObjects(const Demonstration& demo, const StillThresholds& still);

/// The largest extent of a scene object's shape, m: a box's longest side, a sphere's or a
/// cylinder's diameter or length; kHandSize_m for a mesh.
double objectSize(const robot::SceneObject& object);

}  // namespace stratagem::learning
