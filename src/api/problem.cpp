#include "stratagem/api/problem.h"

#include <string>
#include <utility>

#include "stratagem/core/error.h"
#include "stratagem/strategy/hierarchy.h"
#include "stratagem/strategy/strategy_io.h"

namespace stratagem::api {
namespace {

/// The strategy's default file for `what` ("robot" or "scene"); InputError when it names none.
std::filesystem::path defaultFile(const strategy::StrategyGraph& loaded,
                                  const std::filesystem::path& file, const std::string& what) {
  if (file.empty()) {
    throw InputError({loaded.source.string()}, "the strategy names no " + what + ": give --" + what,
                     what);
  }
  return file;
}

}  // namespace

Problem loadProblem(const std::filesystem::path& strategy,
                    const std::optional<std::filesystem::path>& robot,
                    const std::optional<std::filesystem::path>& scene,
                    const std::vector<std::filesystem::path>& package_paths) {
  strategy::StrategyGraph loaded = strategy::loadStrategy(strategy);
  std::optional<robot::RobotModel> model;
  if (robot) model = robot::RobotModel::load(*robot, {package_paths});
  std::optional<robot::Scene> world;
  if (scene) world = robot::loadScene(*scene);
  return makeProblem(std::move(loaded), std::move(model), std::move(world), package_paths);
}

Problem makeProblem(strategy::StrategyGraph loaded, std::optional<robot::RobotModel> robot,
                    std::optional<robot::Scene> scene,
                    const std::vector<std::filesystem::path>& package_paths) {
  strategy::StrategyGraph expanded = strategy::expandHierarchy(loaded);
  if (!robot) {
    robot = robot::RobotModel::load(defaultFile(loaded, loaded.robot, "robot"), {package_paths});
  }
  if (!scene) scene = robot::loadScene(defaultFile(loaded, loaded.scene, "scene"));
  return {std::move(loaded), std::move(expanded), std::move(*robot), std::move(*scene)};
}

}  // namespace stratagem::api
