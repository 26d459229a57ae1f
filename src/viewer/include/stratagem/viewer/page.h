#pragma once
/// @file A viewer page: one self-contained HTML file (viewer/web/DATA.md) of embedded data and
/// the inlined script bundle, the strategy graph drawn by Graphviz, and the robot's assets.

#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "stratagem/robot/robot_model.h"
#include "stratagem/robot/scene.h"
#include "stratagem/strategy/strategy_graph.h"

namespace stratagem::viewer {

/// The page: `data` embedded as JSON (every "<" written \u003c), then `script` inlined (every
/// "</" written "<\/", "<!--" "<\!--"): no embedded text ends its script element early.
std::string pageHtml(const nlohmann::json& data, const std::string& title,
                     const std::string& script);

/// Renders DOT text with Graphviz's `dot -T<format>` (svg, png, pdf, ...) into `output`,
/// atomically (a temporary file beside it, renamed into place). InputError when `dot` is not
/// installed or fails.
void renderGraph(const std::string& dot, const std::string& format,
                 const std::filesystem::path& output);

/// The graph as Graphviz's `dot -Tsvg` draws strategy::toDot(graph). InputError when `dot` is
/// not installed or fails.
std::string graphSvg(const strategy::StrategyGraph& graph);

/// The robot as a page draws it: {"name", "urdf": its URDF text, "meshes": {URI: {"format",
/// "base64"}} of its visual meshes and the PNG or JPEG textures their DAE files name (keyed by
/// the URI their relative path gives), "joint_names"}. InputError naming the file for a mesh or
/// URDF that cannot be read; meshes of formats other than STL, DAE and OBJ are left out (the page
/// draws none).
nlohmann::json robotAssets(const robot::RobotModel& robot);

/// The scene objects' shapes, shape origins and colours as a page draws them (without poses).
nlohmann::json objectShapes(const robot::Scene& scene);

/// `bytes` in base64 (RFC 4648, padded).
std::string base64(const std::string& bytes);

}  // namespace stratagem::viewer
