#pragma once
/// @file Synthetic human-like demonstrations of a strategy (`stratagem demo-gen`): per
/// demonstration a scene with its fixed objects placed anew, a plan of the strategy by the
/// project's planner (collision-free, satisfying every constraint, with proven node times),
/// shortened, re-timed like a person's motion (human_timing.h) and recorded with sensor noise
/// (recording.h), its true keyframes the re-timed node times.

#include <atomic>
#include <cstdint>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "stratagem/demos/human_timing.h"
#include "stratagem/demos/placement.h"
#include "stratagem/demos/recording.h"
#include "stratagem/learning/demonstration.h"
#include "stratagem/planning/planning_problem.h"
#include "stratagem/robot/robot_model.h"
#include "stratagem/robot/scene.h"
#include "stratagem/strategy/strategy_graph.h"

namespace stratagem::demos {

/// What generateDemonstrations makes, and how.
struct DemoGenOptions {
  int count = 10;                    ///< demonstrations, >= 1
  std::uint64_t seed = 1;            ///< same seed, same demonstrations
  std::string name = "demo";         ///< file stems NAME_01, NAME_02, ... (non-empty)
  double placement_jitter_m = 0.05;  ///< fixed objects moved on the table per demonstration
  double placement_yaw_deg = kDefaultPlacementYawDeg;  ///< and turned about the vertical
  /// The fixed objects the strategy's constraints name (taskObjects of placement.h: a cup to
  /// pour into) are placed anywhere within +- this of their scene place instead, >= 0.
  double task_area_m = 0.15;
  /// Each held object's grasp turned about the object's own z axis within +- this per
  /// demonstration (turnedGrasps of placement.h: a bottle grasped at another turn), degrees,
  /// in [0, 180].
  double grasp_yaw_deg = 0;
  TimingOptions timing;                 ///< sample rate, pauses, time warping, natural speed
  NoiseOptions noise;                   ///< sensor noise
  std::string planner = "tdcsp-birrt";  ///< a name of planning::plannerNames()
  double budget_s = 20;                 ///< planning time budget of one attempt, seconds (> 0)
  /// Iteration cap of one attempt (0: none). A cap rather than the clock gives the same files
  /// for the same seed on any machine, however slow (a sanitizer build).
  std::uint64_t max_iterations = 0;
  /// The planner's parameters; the seed is replaced by one derived from `seed`, the
  /// demonstration's index and the attempt.
  planning::PlannerParameters parameters;
  int attempts = 5;  ///< placements and plans tried per demonstration before giving up, >= 1
  /// Random shortcut attempts on the planned path before re-timing (planning::shortcut; it
  /// stays valid): RRT paths wander, a person's hand goes rather straight. 0 keeps the path.
  /// (On pour_in, 10x more attempts shorten the motion by about 10% at 6x the time.)
  int shortcut_attempts = 100;
  /// Plans made per demonstration in its placed scene (seeds from demoSeed); the one with the
  /// shortest joint-space path is kept: a person moves rather directly, while a plan whose goal
  /// lands in another arm posture makes metres of detour. >= 1.
  int plans = 3;
  /// The plan is made for withRegionMargin(strategy, region_margin): a person keeps a cup well
  /// upright, clear of the allowed angle, and likewise for radii (region_margin.h). In [0, 0.5); 0
  /// plans the strategy itself.
  double region_margin = 0.15;
  /// When set and true, planning stops at once and the demonstration being made is abandoned
  /// (generateDemonstration returns nullopt); must outlive the call.
  const std::atomic<bool>* cancel = nullptr;
};

/// The file stem of demonstration `index` (0-based) of `count` named `name`: NAME_01, two
/// digits or as many as the count needs.
std::string demoName(const std::string& name, int index, int count);

/// Throws UsageError naming the option when one is out of range (the planner's parameters and
/// name included).
void checkDemoGenOptions(const DemoGenOptions& options);

/// Where generateDemonstrations is, for a progress display.
struct DemoProgress {
  int demo = 0;          ///< 0-based demonstration being made
  int count = 1;         ///< how many
  int attempt = 0;       ///< 0-based attempt at it
  double elapsed_s = 0;  ///< since generateDemonstrations began
};

/// Called before every attempt (may be empty).
using DemoProgressCallback = std::function<void(const DemoProgress&)>;

/// One generated demonstration with what it was made from (the truth, before noise).
struct GeneratedDemonstration {
  learning::Demonstration demo;    ///< as recorded (noise included); its scene is `scene`
  HumanMotion motion;              ///< the re-timed motion before noise
  robot::Scene scene;              ///< the placed scene
  std::uint64_t planner_seed = 0;  ///< the seed of the plan that was used
  int attempts = 1;                ///< attempts it took
};

/// The seed of attempt `attempt` at demonstration `index` (0-based) for `seed`: a SplitMix64
/// mix of the three, so each demonstration is the same whatever the count.
std::uint64_t demoSeed(std::uint64_t seed, int index, int attempt);

/// Demonstration `index` (0-based, named NAME_01 for index 0, two digits or as many as the
/// count needs): per attempt (seeded by demoSeed) a placed scene (placedScene with the robot
/// check), options.plans plans by options.planner from the scene's start configuration, each
/// within budget_s (of the strategy narrowed by options.region_margin) and shortened by
/// options.shortcut_attempts, the shortest in joint space re-timed (humanLikeMotion) and recorded
/// (recordDemonstration). nullopt when every attempt failed to plan. Deterministic for a seed
/// when every plan is found well within its budget (a plan cut short by the clock may differ).
/// Throws InputError for a constraint that does not resolve against robot and scene, UsageError
/// for options out of range.
std::optional<GeneratedDemonstration> generateDemonstration(
    const robot::RobotModel& robot, const robot::Scene& scene,
    const strategy::StrategyGraph& expanded, const DemoGenOptions& options, int index,
    const DemoProgressCallback& progress = {});

/// Human-like demonstrations of `expanded` (sub-strategies inlined) in variants of `scene`,
/// with true keyframes (the node times); deterministic for a seed (see generateDemonstration).
/// Demonstrations 0 .. count-1 in order; one that could not be planned is left out (its name
/// is missing from the sequence).
std::vector<learning::Demonstration> generateDemonstrations(
    const robot::RobotModel& robot, const robot::Scene& scene,
    const strategy::StrategyGraph& expanded, const DemoGenOptions& options,
    const DemoProgressCallback& progress = {});

}  // namespace stratagem::demos
