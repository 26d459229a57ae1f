#include "stratagem/api/data_directory.h"

#include <dlfcn.h>

#include <cstdlib>
#include <string>
#include <system_error>

#include "stratagem/core/error.h"

namespace stratagem::api {
namespace {

/// Parents of the binary's folder looked at, the folder itself included (a Python module sits
/// at PREFIX/lib/python3/dist-packages/stratagem/, four below PREFIX).
constexpr int kParentsSearched = 5;

/// The file of the binary (program or shared object) this function is linked into.
std::filesystem::path thisBinary() {
  Dl_info info{};
  const std::string shared =
      dladdr(reinterpret_cast<void*>(&thisBinary), &info) != 0 && info.dli_fname != nullptr
          ? info.dli_fname
          : "";
  std::error_code error;
  // The main program's own entry names it only as it was started: /proc/self/exe is exact.
  if (shared.find(".so") != std::string::npos) {
    const auto path = std::filesystem::canonical(shared, error);
    if (!error) return path;
  }
  const auto program = std::filesystem::canonical("/proc/self/exe", error);
  return error ? std::filesystem::path() : program;
}

/// The first share/stratagem/NAME folder in the binary's folder or one of its parents.
std::filesystem::path sharedFolder(const std::string& name, const std::string& what,
                                   const std::string& remedy) {
  const std::filesystem::path binary = thisBinary();
  std::filesystem::path folder = binary.parent_path();
  for (int level = 0; level <= kParentsSearched && !folder.empty(); ++level) {
    const std::filesystem::path candidate = folder / "share" / "stratagem" / name;
    if (std::filesystem::is_directory(candidate)) return candidate;
    if (folder == folder.parent_path()) break;
    folder = folder.parent_path();
  }
  throw InputError({binary.string()}, "cannot find " + what + " (share/stratagem/" + name +
                                          " beside this binary or above it): " + remedy);
}

}  // namespace

std::filesystem::path dataDirectory() {
  if (const char* env = std::getenv("STRATAGEM_DATA"); env != nullptr && *env != '\0') {
    if (!std::filesystem::is_directory(env)) {
      throw InputError({}, "STRATAGEM_DATA is not a folder", "STRATAGEM_DATA", env);
    }
    return env;
  }
  return sharedFolder("data", "the shipped data",
                      "reinstall, or set STRATAGEM_DATA to the data folder");
}

std::filesystem::path viewerScript() {
  const std::filesystem::path script =
      sharedFolder("viewer", "the viewer's script",
                   "build with node and npm installed (scripts/install-deps.sh), or reinstall") /
      "viewer.js";
  if (!std::filesystem::is_regular_file(script))
    throw InputError({script.string()}, "the viewer's script is missing: rebuild or reinstall");
  return script;
}

std::filesystem::path defaultSegmenter() { return dataDirectory() / "models" / "segmenter.json"; }

}  // namespace stratagem::api
