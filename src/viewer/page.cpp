#include "stratagem/viewer/page.h"

#include <unistd.h>

#include <atomic>
#include <boost/archive/iterators/base64_from_binary.hpp>
#include <boost/archive/iterators/transform_width.hpp>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "stratagem/core/error.h"
#include "stratagem/core/file_input.h"
#include "stratagem/core/file_output.h"
#include "stratagem/core/xml_text.h"
#include "stratagem/strategy/dot_export.h"

namespace stratagem::viewer {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

/// The largest mesh, texture or drawn graph a page embeds, bytes (64 MiB).
constexpr std::uintmax_t kMaxAssetBytes = 64u << 20;

/// The format a page can read of a file, by its extension, among `known` ("" when none).
std::string formatOf(const fs::path& file, std::initializer_list<const char*> known) {
  std::string extension = file.extension().string();
  for (char& c : extension) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  for (const char* format : known) {
    if (extension == std::string(".") + format)
      return format == std::string("jpeg") ? "jpg" : format;
  }
  return "";
}

/// The image files a COLLADA text names (`<init_from>` of a PNG or JPEG, relative to it).
std::vector<std::string> colladaImages(const std::string& text) {
  std::vector<std::string> images;
  const std::string open = "<init_from>", close = "</init_from>";
  for (std::size_t at = text.find(open); at != std::string::npos; at = text.find(open, at + 1)) {
    const std::size_t begin = at + open.size(), end = text.find(close, begin);
    if (end == std::string::npos) break;
    const std::string name = text.substr(begin, end - begin);
    if (!formatOf(name, {"png", "jpg", "jpeg"}).empty()) images.push_back(name);
  }
  return images;
}

/// `relative` resolved against the folder of `uri` ("package://p/meshes/wam/a.dae" and
/// "../images/x.jpg" give "package://p/meshes/images/x.jpg").
std::string resolvedUri(const std::string& uri, const std::string& relative) {
  const std::size_t scheme_end = uri.find("://");
  const std::size_t start = scheme_end == std::string::npos ? 0 : scheme_end + 3;
  const fs::path folder = fs::path(uri.substr(start)).parent_path();
  return uri.substr(0, start) + (folder / relative).lexically_normal().string();
}

/// Adds the textures a DAE mesh (`uri`, read from `file`) names and that exist beside it, keyed
/// by their URI as the mesh's relative path makes it ("package://p/meshes/images/a.jpg").
void addTextures(const std::string& uri, const fs::path& file, const std::string& text,
                 Json& meshes) {
  for (const std::string& image : colladaImages(text)) {
    const fs::path image_file = (file.parent_path() / image).lexically_normal();
    if (!fs::is_regular_file(image_file)) continue;  // the page draws it blank, with a warning
    meshes[resolvedUri(uri, image)] = {
        {"format", formatOf(image_file, {"png", "jpg", "jpeg"})},
        {"base64", base64(readFileText(image_file, "texture of " + uri, kMaxAssetBytes))}};
  }
}

/// JSON text that no HTML parser reads as markup inside a script element: every "<" (only ever
/// inside a JSON string) written as the escape \u003c.
std::string jsonForScript(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (const char c : json) {
    if (c == '<') {
      out += "\\u003c";
    } else {
      out += c;
    }
  }
  return out;
}

/// Script text with "</" written "<\/" and "<!--" written "<\!--" (both the same inside a
/// JavaScript string, where minified code has them), so nothing ends the script element early.
std::string scriptForScript(const std::string& script) {
  std::string out;
  out.reserve(script.size());
  for (std::size_t i = 0; i < script.size(); ++i) {
    out += script[i];
    if (script[i] == '<' &&
        (script.compare(i + 1, 1, "/") == 0 || script.compare(i + 1, 3, "!--") == 0))
      out += '\\';
  }
  return out;
}

/// A file name for this process's temporary files, unique per call.
fs::path temporaryName(const std::string& suffix) {
  static std::atomic<int> counter{0};
  return fs::temp_directory_path() /
         ("stratagem-" + std::to_string(::getpid()) + "-" + std::to_string(counter++) + suffix);
}

}  // namespace

std::string pageHtml(const Json& data, const std::string& title, const std::string& script) {
  return "<!doctype html><html><head><meta charset=\"utf-8\"><title>" + xmlEscaped(title) +
         "</title></head><body>\n<script id=\"stratagem-data\" type=\"application/json\">" +
         jsonForScript(data.dump(-1, ' ', false, Json::error_handler_t::replace)) +
         "</script>\n<script>" + scriptForScript(script) + "</script></body></html>\n";
}

void renderGraph(const std::string& dot, const std::string& format, const fs::path& output) {
  if (std::system("command -v dot >/dev/null 2>&1") != 0) {
    throw InputError({}, "Graphviz's `dot` is not installed (scripts/install-deps.sh installs it)",
                     "output", output.string());
  }
  const fs::path temporary = temporaryPathBeside(output);
  const std::string command = "dot -T" + format + " -o '" + temporary.string() + "'";
  FILE* pipe = ::popen(command.c_str(), "w");
  if (pipe == nullptr) throw InputError({}, "cannot start Graphviz", "output", output.string());
  std::fwrite(dot.data(), 1, dot.size(), pipe);
  if (::pclose(pipe) != 0) {
    std::error_code ignored;
    fs::remove(temporary, ignored);
    throw InputError({output.string()}, "Graphviz failed to render the graph");
  }
  moveIntoPlace(temporary, output);
}

std::string graphSvg(const strategy::StrategyGraph& graph) {
  const fs::path svg = temporaryName(".svg");
  renderGraph(strategy::toDot(graph), "svg", svg);
  std::string text = readFileText(svg, "graph drawn by dot", kMaxAssetBytes);
  std::error_code ignored;
  fs::remove(svg, ignored);
  const std::size_t start = text.find("<svg");
  return start == std::string::npos ? text : text.substr(start);
}

std::string base64(const std::string& bytes) {
  using namespace boost::archive::iterators;
  using Encoder = base64_from_binary<transform_width<std::string::const_iterator, 6, 8>>;
  std::string out(Encoder(bytes.begin()), Encoder(bytes.end()));
  out.append((3 - bytes.size() % 3) % 3, '=');
  return out;
}

Json robotAssets(const robot::RobotModel& robot) {
  Json meshes = Json::object();
  for (const auto& [uri, file] : robot.visualMeshFiles()) {
    const std::string format = formatOf(file, {"stl", "dae", "obj"});
    if (format.empty()) continue;
    const std::string bytes = readFileText(file, "mesh of " + uri, kMaxAssetBytes);
    if (format == "dae") addTextures(uri, file, bytes, meshes);
    meshes[uri] = {{"format", format}, {"base64", base64(bytes)}};
  }
  return {{"name", robot.name()},
          {"urdf", readFileText(robot.urdfFile(), "URDF", robot::kMaxUrdfBytes)},
          {"meshes", std::move(meshes)},
          {"joint_names", robot.jointNames()}};
}

Json objectShapes(const robot::Scene& scene) {
  static constexpr const char* kPalette[] = {"#8c6d31", "#4e79a7", "#e15759", "#76b7b2",
                                             "#edc948", "#b07aa1", "#ff9da7", "#9c755f"};
  Json objects = Json::array();
  for (std::size_t i = 0; i < scene.objects.size(); ++i) {
    const robot::CollisionShape& shape = scene.objects[i].shape;
    Json json;
    switch (shape.kind) {
      case robot::CollisionShape::Kind::kBox:
        json = {{"type", "box"}, {"size", {shape.size.x(), shape.size.y(), shape.size.z()}}};
        break;
      case robot::CollisionShape::Kind::kSphere:
        json = {{"type", "sphere"}, {"radius", shape.size.x()}};
        break;
      case robot::CollisionShape::Kind::kCylinder:
        json = {{"type", "cylinder"}, {"radius", shape.size.x()}, {"length", shape.size.y()}};
        break;
      case robot::CollisionShape::Kind::kMesh:
        continue;  // scenes have no meshes (robot::loadScene)
    }
    objects.push_back({{"name", scene.objects[i].name},
                       {"shape", std::move(json)},
                       {"origin", {0, 0, 0, 1, 0, 0, 0}},
                       {"color", kPalette[i % std::size(kPalette)]}});
  }
  return objects;
}

}  // namespace stratagem::viewer
