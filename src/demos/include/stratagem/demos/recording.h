#pragma once
/// @file A re-timed motion recorded as a demonstration (FORMATS.md "Demonstration"), with
/// sensor noise: what a motion-capture system and data gloves would have seen.

#include <string>
#include <vector>

#include "stratagem/core/rng.h"
#include "stratagem/demos/human_timing.h"
#include "stratagem/learning/demonstration.h"
#include "stratagem/planning/planner.h"
#include "stratagem/robot/robot_model.h"
#include "stratagem/robot/scene.h"

namespace stratagem::demos {

/// Standard deviations of the Gaussian sensor noise added to every recorded sample.
struct NoiseOptions {
  double position_m = 0.001;  ///< per component of every position, metres (>= 0)
  double angle_deg = 0.5;     ///< per component of a small rotation applied to every pose (>= 0)
  double joint_rad = 0.005;   ///< per hand joint value, radians (>= 0)
  double force_n = 0.2;       ///< per force component, newtons (>= 0)
};

/// Throws UsageError naming the option when a deviation is negative or not finite.
void checkNoiseOptions(const NoiseOptions& options);

/// The demonstration `name` of `motion` on `robot` in `scene` (written inline): at every sample
/// time the world pose of the TCP of every manipulator named H<n> and of every scene object (a
/// held one moves with its holder), the joint values of every hand named G<n>, and for every
/// sensor named F<n> a force in the world frame. Groups named otherwise (such as fingertip
/// manipulators Tip1) are not channels a demonstration has, and are left out. There is no contact
/// model: the true force is zero, so a force channel is noise alone (forces are recorded so a
/// force-aware segmenter sees a realistic, uninformative channel). Noise as `noise` says, drawn
/// from `rng`; a pose's rotation noise is the exponential of a rotation vector with independent
/// normal components. keyframes = motion.keyframes(). Throws UsageError when motion has fewer than
/// 2 samples. With the worlds of the plan the motion re-times (a strategy that grasps or
/// releases), each object moves as its world says from the time of the world's start node on.
learning::Demonstration recordDemonstration(const robot::RobotModel& robot,
                                            const robot::Scene& scene, const HumanMotion& motion,
                                            const NoiseOptions& noise, const std::string& name,
                                            Rng& rng,
                                            const std::vector<planning::PlanWorld>& worlds = {});

}  // namespace stratagem::demos
