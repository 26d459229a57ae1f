#pragma once
/// @file A strategy with the robot and scene it is planned, checked or demonstrated in: what
/// every face loads first.

#include <filesystem>
#include <optional>
#include <vector>

#include "stratagem/robot/robot_model.h"
#include "stratagem/robot/scene.h"
#include "stratagem/strategy/strategy_graph.h"

namespace stratagem::api {

/// A strategy with the robot and scene it is planned or checked for.
struct Problem {
  strategy::StrategyGraph loaded;    ///< as written
  strategy::StrategyGraph expanded;  ///< sub-strategies inlined
  robot::RobotModel robot;           ///< the one given, else the strategy's
  robot::Scene scene;                ///< the one given, else the strategy's
};

/// Loads a strategy file, expands it, and loads the robot and scene files given (or the
/// strategy's defaults; InputError at the strategy file, key "robot" or "scene", when it names
/// none). `package_paths` are where the URDF's package:// URIs resolve.
Problem loadProblem(const std::filesystem::path& strategy,
                    const std::optional<std::filesystem::path>& robot,
                    const std::optional<std::filesystem::path>& scene,
                    const std::vector<std::filesystem::path>& package_paths);

/// A problem from a strategy already loaded and, when given, a robot and scene already loaded
/// (otherwise the strategy's default files, as loadProblem does).
Problem makeProblem(strategy::StrategyGraph loaded, std::optional<robot::RobotModel> robot,
                    std::optional<robot::Scene> scene,
                    const std::vector<std::filesystem::path>& package_paths);

}  // namespace stratagem::api
