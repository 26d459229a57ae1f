#pragma once
/// @file Growing a learned region beyond the hull of its demonstrations, bound by bound: where
/// values lie against each bound of a region, how far one demonstration passes the others'
/// extremes at each bound in the region's frame (leave-one-out), and the region with each bound
/// moved out by its own growth: a cylinder whose demonstrations all reach the same radius keeps
/// it while its height grows.
///
/// The bounds that grow, in order: a box's min and max per component (min_0, max_0, min_1,
/// ...), a sphere's [r_in, r_out], a cylinder's [r_in, r_out, z_min, z_max], a direction cone's
/// [a_min, a_max] in degrees; an angle box (orientation, in degrees) grows like a box, each rpy
/// angle in degrees unwrapped to within 180 degrees of the box's centre (a box grown past a
/// whole turn frees that angle, and the pitch stays within [-90, 90]). A solid cone on
/// positions has none: it keeps its fit. Values are measured in the constraint's frame (as
/// constrainedValues gives them) and taken into the region's offset as the constraints module
/// does.

#include <Eigen/Core>
#include <span>
#include <vector>

#include "stratagem/strategy/strategy_graph.h"

namespace stratagem::learning {

/// The number of bounds of the region that grow (file comment); 0 when none does.
std::size_t growingBounds(const strategy::DomainConstraint& constraint);

/// Per bound (file comment), the value's coordinate, signed so that the value passes the bound
/// when its coordinate exceeds the bound's limit (boundLimits): -x and x for a box's component,
/// the distance from the centre (sphere) or the axis (cylinder), z, the angle from a cone's
/// axis in degrees; in the region's offset. Throws UsageError for a value of the wrong size.
std::vector<double> boundCoordinates(const strategy::DomainConstraint& constraint,
                                     const Eigen::VectorXd& value);

/// Per bound, its limit in the sign of boundCoordinates: -min and max, -r_in and r_out, ...
std::vector<double> boundLimits(const strategy::DomainConstraint& constraint);

/// Leave-one-out growth in the region's own frame: per demonstration d (its values; at least
/// two demonstrations, none empty) and bound, how far the `share`-quantile (in (0, 1]) of d's
/// coordinates passes the extreme coordinate of the other demonstrations; per bound the mean
/// over the demonstrations: the expected shortfall of a demonstration not seen. Only the
/// region's type and offset are used, not its limits (an angle box's centre too). Throws UsageError
/// for fewer than two demonstrations, an empty one or a share out of range.
std::vector<double> leaveOneOutGrowth(const strategy::DomainConstraint& constraint,
                                      const std::vector<std::vector<Eigen::VectorXd>>& demos,
                                      double share);

/// `region` with each bound moved out by its growth (outer bounds out, inner bounds in, radii
/// never below zero, angles within [0, 180]); `growth` holds one value >= 0 per bound (file
/// comment). Throws UsageError for a growth of the wrong size, negative or not finite.
strategy::Region inflated(strategy::Region region, Quantity quantity,
                          const std::vector<double>& growth);

/// The volume of the constraint's region as the constraints module measures it (solid angle
/// for a direction cone); infinite when the region is unbounded.
double regionVolume(const strategy::DomainConstraint& constraint);

}  // namespace stratagem::learning
