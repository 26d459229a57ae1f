#pragma once
/// @file The pipelines every face runs (DESIGN.md: the faces parse, call these and print):
/// plan -> shortcut -> time -> write, check, learn, and demonstrations made into a folder.

#include <atomic>
#include <filesystem>
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "stratagem/api/problem.h"
#include "stratagem/demos/demo_generator.h"
#include "stratagem/learning/alignment.h"
#include "stratagem/learning/demonstration.h"
#include "stratagem/learning/strategy_learning.h"
#include "stratagem/planning/planning_problem.h"
#include "stratagem/planning/strategy_planner.h"
#include "stratagem/validation/trajectory.h"
#include "stratagem/validation/validator.h"

namespace stratagem::api {

/// How to plan, shorten and time a strategy.
struct PlanRequest {
  std::string planner = "tdcsp-birrt";     ///< a name of planning::plannerNames()
  planning::PlannerParameters parameters;  ///< seed, tick, step, projector, ...
  double budget_s = 20;                    ///< planning time budget, seconds (and shortcutting's)
  bool shortcut = true;                    ///< shorten the path (keeps validity)
  bool retime = true;  ///< time it within velocity/acceleration limits (keeps node times valid)
  /// Joint acceleration limit for the timing, rad/s^2. With `retime`, the planner also turns
  /// down segment solutions that cannot be timed within it (StrategyPlanOptions).
  double acceleration = 4.0;
  /// Called before every segment attempt (may be empty).
  std::function<void(const planning::PlanProgress&)> progress;
  const std::atomic<bool>* cancel = nullptr;  ///< stops planning once true (may be null)
};

/// Throws UsageError naming what is out of range in `request` (planner, parameters, budget,
/// acceleration).
void checkPlanRequest(const PlanRequest& request);

/// A strategy planned: the raw plan and, when solved, the path to execute.
struct PlannedStrategy {
  planning::Plan plan;       ///< as the planner returned it (status, message, stats, worlds)
  planning::TimedPath path;  ///< shortened and timed, with object poses; empty when unsolved
  bool within_acceleration_limits = false;  ///< whether `path` keeps the acceleration limit
  std::string timing_message;               ///< why the tick timing was kept, empty otherwise
  /// Whether a plan was found.
  bool solved() const { return plan.solved(); }
};

/// Plans the problem from its scene's start configuration, then (as `request` says) shortens
/// the path in the plan's worlds and times it. UsageError for a bad request (checkPlanRequest),
/// InputError for a strategy the robot and scene cannot plan (planning::planStrategy).
PlannedStrategy planStrategy(const Problem& problem, const PlanRequest& request);

/// Writes the path of a solved plan as trajectory JSON (atomically); UsageError when unsolved.
void writePlannedStrategy(const std::filesystem::path& file, const PlannedStrategy& planned,
                          const Problem& problem, const PlanRequest& request);

/// The independent check of a trajectory against the problem's expanded strategy.
validation::ValidationReport checkTrajectory(const Problem& problem,
                                             const validation::Trajectory& trajectory,
                                             const validation::ValidationOptions& options = {});

/// The trajectory of a solved plan as the validator reads it (the path, its node times and
/// object poses). UsageError when unsolved.
validation::Trajectory trajectoryOf(const PlannedStrategy& planned, const Problem& problem);

/// How to learn a strategy from demonstrations.
struct LearnRequest {
  /// The keyframe model; the shipped one (defaultSegmenter()) when unset.
  std::optional<std::filesystem::path> segmenter;
  bool true_keyframes = false;           ///< use the demonstrations' own keyframes
  learning::LearningOptions learning;    ///< padding, thresholds, robot and scene defaults
  learning::AlignmentOptions alignment;  ///< how the segmenter's keyframes are aligned
};

/// Learns a strategy from demonstrations (keyframes by the segmenter and aligned, or their
/// true ones). `learning.robot` and `learning.scene` are made absolute (the writer writes them
/// relative to the strategy's folder); with a scene, only its objects and features are frames.
/// InputError when true keyframes are asked for and a demonstration has none (at its YAML).
learning::LearnedStrategy learnStrategy(const std::vector<learning::Demonstration>& demos,
                                        LearnRequest request);

/// A demonstration's true keyframes as a chain: its first and last times added when the YAML
/// leaves them out. InputError at its YAML (`csv` with extension .yaml) when it has none.
std::vector<double> trueKeyframeChain(const learning::Demonstration& demo,
                                      const std::filesystem::path& csv);

/// What makeDemonstrations did.
struct DemoBatch {
  std::vector<std::filesystem::path> written;  ///< CSV files made and written now
  int kept = 0;               ///< found whole from an earlier run (resume) and left as they were
  int missing = 0;            ///< could not be planned
  bool interrupted = false;   ///< options.cancel became true: the rest were not made
  double motion_seconds = 0;  ///< of motion, over the written ones
  std::size_t samples = 0;    ///< over the written ones
  std::size_t keyframes = 0;  ///< of the last written one
};

/// Makes options.count demonstrations of the problem (demos::generateDemonstration) and writes
/// each into `folder` (created) as soon as it is made; with `resume`, a demonstration whose CSV
/// and YAML are both there is kept. `progress` is called before every attempt.
DemoBatch makeDemonstrations(const Problem& problem, const demos::DemoGenOptions& options,
                             const std::filesystem::path& folder, bool resume,
                             const std::function<void(const demos::DemoProgress&)>& progress);

/// Makes options.count demonstrations of the problem in memory (those that cannot be planned
/// are left out; none once options.cancel becomes true). `progress` is called before every
/// attempt.
std::vector<learning::Demonstration> generateDemonstrations(
    const Problem& problem, const demos::DemoGenOptions& options,
    const std::function<void(const demos::DemoProgress&)>& progress);

}  // namespace stratagem::api
