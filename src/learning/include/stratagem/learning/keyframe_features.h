#pragma once
/// @file Per time point features of a demonstration for the keyframe model (DESIGN.md
/// "Learning", paper section VI): what a keyframe looks like in the recorded motion.
///
/// Rates are taken over a window rather than between neighbouring samples, so that sensor
/// noise is averaged out: the rate of a series at t is the change between t - h and t + h
/// (both clamped to the demonstration) divided by the time between them, h =
/// KeyframeFeatureOptions::half_window_seconds. Values between samples are interpolated
/// linearly (positions, joints, force magnitudes) or by slerp (orientations).
///
/// The base features at a time point, each a number in [0, 1]; an entity "moves" when its
/// largest rate over the demonstration exceeds the option's still threshold:
/// - `min_speed`: the smallest, over the moving pose entities, of the entity's linear speed
///   divided by its largest speed in the demonstration (0 when none moves);
/// - `local_min`: the fraction of the moving pose entities whose speed at t is the smallest
///   within [t - h, t + h];
/// - `min_angular_speed`: as `min_speed` for the angular speed of the rotating pose entities;
/// - `aperture_speed`: the largest, over the hands G<n> whose joints move, of the joint speed
///   (norm of the joint rates) divided by its largest value (grasp aperture change);
/// - `force_change`: the largest, over the sensors whose force changes, of the rate of change
///   of the force magnitude divided by its largest value;
/// - `pause`: the fraction of the moving pose entities slower than `pause_speed`.
/// The feature vector of a time point holds each base feature at t + j * context_step for
/// j = -context ... context (clamped to the demonstration), so the model sees the temporal
/// neighbourhood as a dynamic Bayesian network's slices would; a feature is named
/// `BASE@j` ("min_speed@-2").

#include <Eigen/Core>
#include <string>
#include <vector>

#include "stratagem/learning/demonstration.h"

namespace stratagem::learning {

/// How the keyframe features are computed.
struct KeyframeFeatureOptions {
  double half_window_seconds = 0.1;   ///< h of the rate windows, seconds, > 0
  double pause_speed = 0.02;          ///< m/s below which a moving entity pauses
  double still_speed = 0.01;          ///< m/s: largest speed at or below it = not moving
  double still_angular_speed = 0.05;  ///< rad/s: the same for rotation
  double still_joint_speed = 0.05;    ///< rad/s: the same for a hand's joints
  double still_force_rate = 0.1;      ///< N/s: the same for a force magnitude
  int context = 3;                    ///< neighbours each side in the feature vector, >= 0
  double context_step_seconds = 0.1;  ///< time between neighbours, seconds, > 0
};

/// The features of every time point of a demonstration.
struct KeyframeFeatures {
  std::vector<std::string> names;  ///< one per column, `BASE@j`
  std::vector<double> times;       ///< the demonstration's times, seconds
  Eigen::MatrixXd values;          ///< one row per time, one column per name
};

/// The names of the base features, in column order within one context slice.
const std::vector<std::string>& keyframeBaseFeatureNames();

/// The feature names that `options` give, in column order (base features of slice -context,
/// then of the next slice, ...). Throws UsageError for options out of range.
std::vector<std::string> keyframeFeatureNames(const KeyframeFeatureOptions& options);

/// The features of `demo` at its own times, as the file comment defines them. Throws
/// UsageError for options out of range or a demonstration with fewer than two times or a series
/// whose length differs from the times'.
KeyframeFeatures keyframeFeatures(const Demonstration& demo,
                                  const KeyframeFeatureOptions& options = {});

}  // namespace stratagem::learning
