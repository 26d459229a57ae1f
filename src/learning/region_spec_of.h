#pragma once
/// @file (internal to learning) A written region as the constraints module's spec, so that
/// learning measures regions exactly as the planner and the validator do.

#include "stratagem/constraints/region_spec.h"
#include "stratagem/strategy/strategy_graph.h"

namespace stratagem::learning {

/// The constraints module's spec of a region as written (degrees to radians).
constraints::RegionSpec regionSpecOf(const strategy::Region& region);

}  // namespace stratagem::learning
