#pragma once
/// @file The execute pipeline every face shares: a planned trajectory run in the simulated
/// world (execution/executor.h), in the world given, a perturbed one or the plan's own scene,
/// and written as `stratagem.execution/1` (and its executed motion as a trajectory).

#include <cstdint>
#include <filesystem>
#include <optional>

#include "stratagem/api/problem.h"
#include "stratagem/execution/executor.h"
#include "stratagem/validation/trajectory.h"

namespace stratagem::api {

/// How to execute a trajectory.
struct ExecuteRequest {
  execution::ExecutionOptions options;         ///< the simulation, monitoring and replanning
  std::optional<std::filesystem::path> world;  ///< the world as it really is (a scene file)
  std::optional<robot::Scene> world_scene;     ///< or that world already loaded (first)
  /// Draw the world from this seed instead: every object the strategy grasps moved by up to
  /// perturb_xy_m across, and made up to perturb_z_m taller or shorter (a box or cylinder:
  /// its bottom stays on its support, its top and features move; another shape: moved up or
  /// down) than the plan's scene has it.
  std::optional<std::uint64_t> perturb_seed;
  double perturb_xy_m = 0.005;  ///< the perturbation across, metres (>= 0)
  double perturb_z_m = 0.01;    ///< and up or down
};

/// An execution with the world it ran in.
struct ExecutedStrategy {
  execution::Execution execution;  ///< what happened
  robot::Scene world;              ///< the world it ran in
};

/// The world of `request`: its loaded world, else its file, else the problem's scene perturbed by
/// its seed, else the problem's scene. InputError as the scene loader does.
robot::Scene executionWorld(const Problem& problem, const ExecuteRequest& request);

/// Executes `trajectory` (planned for the problem) in executionWorld(problem, request).
ExecutedStrategy executeTrajectory(const Problem& problem, const validation::Trajectory& trajectory,
                                   const ExecuteRequest& request);

/// The execution as `stratagem.execution/1` text.
std::string executionText(const ExecutedStrategy& executed, const Problem& problem,
                          const ExecuteRequest& request);

/// Writes the execution as `stratagem.execution/1` (atomically).
void writeExecution(const std::filesystem::path& file, const ExecutedStrategy& executed,
                    const Problem& problem, const ExecuteRequest& request);

/// Writes the executed motion as `stratagem.trajectory/1` with the node times as executed.
void writeExecutedTrajectory(const std::filesystem::path& file, const ExecutedStrategy& executed,
                             const Problem& problem);

}  // namespace stratagem::api
