#include <set>

#include "stratagem/api/execute.h"
#include "stratagem/core/file_output.h"
#include "stratagem/core/rng.h"
#include "stratagem/execution/execution_json.h"

namespace stratagem::api {
namespace {

/// The trajectory as the executor tracks it.
planning::TimedPath pathOf(const validation::Trajectory& trajectory) {
  planning::TimedPath path;
  for (const validation::TrajectoryPoint& p : trajectory.points) {
    path.times.push_back(p.t);
    path.configurations.push_back(p.q);
  }
  path.node_times = trajectory.node_times;
  return path;
}

}  // namespace

robot::Scene executionWorld(const Problem& problem, const ExecuteRequest& request) {
  if (request.world_scene) return *request.world_scene;
  if (request.world) return robot::loadScene(*request.world);
  robot::Scene world = problem.scene;
  if (!request.perturb_seed) return world;
  if (!(request.perturb_xy_m >= 0 && request.perturb_z_m >= 0)) {
    throw UsageError("execute: perturbation ranges must be >= 0");
  }
  std::set<std::string> grasped;
  for (const strategy::Node& n : problem.expanded.nodes)
    for (const strategy::Attachment& a : n.attach) grasped.insert(a.object);
  Rng rng(*request.perturb_seed);
  for (robot::SceneObject& o : world.objects) {
    if (!grasped.count(o.name) || o.held_by) continue;
    o.pose.translation() += Eigen::Vector3d(rng.uniform(-1, 1) * request.perturb_xy_m,
                                            rng.uniform(-1, 1) * request.perturb_xy_m, 0);
    const double dz = rng.uniform(-1, 1) * request.perturb_z_m;
    const auto kind = o.shape.kind;
    if (kind == robot::CollisionShape::Kind::kBox ||
        kind == robot::CollisionShape::Kind::kCylinder) {
      robot::changeHeight(o, dz);  // standing on its support: taller or shorter
    } else {
      o.pose.translation().z() += dz;
    }
  }
  return world;
}

ExecutedStrategy executeTrajectory(const Problem& problem, const validation::Trajectory& trajectory,
                                   const ExecuteRequest& request) {
  ExecutedStrategy executed;
  executed.world = executionWorld(problem, request);
  executed.execution = execution::execute(problem.robot, problem.scene, executed.world,
                                          problem.expanded, pathOf(trajectory), request.options);
  return executed;
}

std::string executionText(const ExecutedStrategy& executed, const Problem& problem,
                          const ExecuteRequest& request) {
  const bool given = request.world || request.world_scene;
  const execution::WorldRecord world{given ? std::nullopt : request.perturb_seed, problem.scene,
                                     executed.world};
  return execution::executionJson(executed.execution, problem.loaded.name, problem.robot,
                                  request.options, world);
}

void writeExecution(const std::filesystem::path& file, const ExecutedStrategy& executed,
                    const Problem& problem, const ExecuteRequest& request) {
  writeFileAtomically(file, executionText(executed, problem, request));
}

void writeExecutedTrajectory(const std::filesystem::path& file, const ExecutedStrategy& executed,
                             const Problem& problem) {
  writeFileAtomically(file, execution::executedTrajectoryJson(executed.execution,
                                                              problem.loaded.name, problem.robot));
}

}  // namespace stratagem::api
