#pragma once
/// @file (internal to learning) Small measures of demonstrations and their scenes that several
/// learning steps share.

#include <cstddef>
#include <vector>

#include "stratagem/robot/scene.h"

namespace stratagem::learning {

/// A hand TCP's size, m, and a mesh object's (its extent is not read): what "near" means there.
inline constexpr double kHandSize_m = 0.1;

/// The index of the time in `times` (sorted, not empty) nearest `t`.
std::size_t nearestSample(const std::vector<double>& times, double t);

/// The largest extent of a scene object's shape, m: a box's longest side, a sphere's or a
/// cylinder's diameter or length; kHandSize_m for a mesh.
double objectSize(const robot::SceneObject& object);

}  // namespace stratagem::learning
