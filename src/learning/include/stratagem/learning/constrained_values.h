#pragma once
/// @file The values a candidate constrained object takes along a demonstration, in a reference
/// frame (FORMATS.md "Constrained objects"), exactly as the constraints module measures them on
/// a plan, so that a region fitted to them holds for the planner and the validator.
///
/// Entities and their world poses at sample i of a demonstration:
/// - a scene object: its own pose channels when it has them; else, when it is held
///   (`held_by`), its holder's pose times its `grasp`; else its fixed scene `pose`;
/// - an object feature `Object.feature`: the object's pose times the feature's offset;
/// - a hand's TCP `H<n>`: its pose channels;
/// - `world`: the identity.
/// Quantities, for a frame F with world pose (R_F, t_F) at sample i (DomainConstraint):
/// - position: R_F^T (p - t_F) for the entity's origin p;
/// - orientation: URDF rpy (radians) of R_F^T R;
/// - axis_x / axis_y / axis_z: R_F^T times that column of the entity's rotation (directions
///   change by rotation only);
/// - velocity: R_F^T v, v the world velocity of the entity's origin as the windowed rate of
///   keyframe_features.h: (p(t + h) - p(t - h)) / (2h), both times clamped to the
///   demonstration, positions interpolated linearly between samples;
/// - joints of a hand `G<n>`: its recorded joint values (no frame: only `world`);
/// - force of a sensor `F<n>`: R_F^T R_S f, f the recorded reading in the sensor's frame S
///   (Demonstration::sensor_frames; the reading is as the sensor gives it, so a sensor on a
///   hand reads in the hand's frame).
/// A frame is recomputed in every demonstration: a cup moved between demonstrations changes
/// the frame `Cup.opening` of each.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "stratagem/core/quantity.h"
#include "stratagem/learning/demonstration.h"

namespace stratagem::learning {

/// A candidate constrained object: a name as a strategy writes it and what is measured on it.
struct CandidateObject {
  std::string object;  ///< "Bottle", "Bottle.opening", "H1", "G1" (joints), "F1" (force)
  Quantity quantity = Quantity::kPosition;  ///< what is measured on it
  /// Whether both name the same object and quantity.
  bool operator==(const CandidateObject&) const = default;
};

/// How constrainedValues computes rates.
struct ConstrainedValueOptions {
  /// h of the velocity window, seconds (> 0); the same as the keyframe features' default.
  double half_window_seconds = 0.1;
};

/// The entities with a pose in `demo`, in a fixed order: the scene objects (scene order), each
/// followed by its features (name order), then the hands H<n> of the pose channels (name
/// order). Each is a possible constrained object and a possible reference frame (with
/// `world`).
std::vector<std::string> poseEntities(const Demonstration& demo);

/// Whether `frame` is `world` or one of poseEntities(demo).
bool hasFrame(const Demonstration& demo, std::string_view frame);

/// The rigid body that carries a pose entity: a feature's object, then a held object's holder
/// (`held_by`), e.g. "H1" for "Bottle.opening" when H1 holds the Bottle; the
/// entity itself otherwise; "world" for `world`.
std::string rigidBodyOf(const Demonstration& demo, std::string_view entity);

/// The world pose of a pose entity (or `world`) at sample `i` of `demo`, as the file comment
/// says. Throws InputError (file: the demonstration's name, key "frame") for a name that is no
/// pose entity of `demo`, UsageError for `i` out of range.
Eigen::Isometry3d framePose(const Demonstration& demo, std::string_view entity, std::size_t i);

/// The values of `candidate` in `frame` at samples first..last (inclusive) of `demo`, one
/// vector per sample (3 components, or the hand's joints), as the file comment says. Throws
/// InputError (file: the demonstration's name) for an object or frame the demonstration does
/// not have, a quantity that does not fit the object (joints of a G<n>, force of an F<n>,
/// torque never: demonstrations record no torques, any other of a pose entity), and a frame
/// other than `world` for joints; UsageError for first > last, last out of range or options
/// out of range.
std::vector<Eigen::VectorXd> constrainedValues(const Demonstration& demo,
                                               const CandidateObject& candidate,
                                               std::string_view frame, std::size_t first,
                                               std::size_t last,
                                               const ConstrainedValueOptions& options = {});

}  // namespace stratagem::learning
