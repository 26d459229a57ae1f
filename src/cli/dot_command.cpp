// `stratagem dot`: strategy graphs as Graphviz DOT, or rendered through Graphviz.
#include <fmt/format.h>

#include <cstdio>
#include <fstream>
#include <iostream>

#include "commands.h"
#include "stratagem/core/error.h"
#include "stratagem/core/file_output.h"
#include "stratagem/strategy/dot_export.h"
#include "stratagem/strategy/hierarchy.h"
#include "stratagem/strategy/strategy_io.h"

namespace stratagem::cli {
namespace {

/// The Graphviz output format of a file name ("dot" for plain DOT text).
std::string formatOf(const std::filesystem::path& output) {
  const std::string ext = output.extension().string();
  for (const char* known : {".dot", ".gv", ".svg", ".png", ".pdf"}) {
    if (ext == known) return ext == ".gv" ? "dot" : ext.substr(1);
  }
  throw InputError({}, "unknown output format: use .dot, .gv, .svg, .png or .pdf", "--output",
                   output.string());
}

void render(const std::filesystem::path& output, const std::string& format,
            const std::string& dot) {
  if (std::system("command -v dot >/dev/null 2>&1") != 0) {
    throw InputError({}, "Graphviz's `dot` is not installed; write a .dot file instead", "--output",
                     output.string());
  }
  const std::filesystem::path temporary = temporaryPathBeside(output);
  const std::string command = fmt::format("dot -T{} -o '{}'", format, temporary.string());
  FILE* pipe = ::popen(command.c_str(), "w");
  if (pipe == nullptr) throw InputError({}, "cannot start Graphviz", "--output", output.string());
  std::fwrite(dot.data(), 1, dot.size(), pipe);
  if (::pclose(pipe) != 0) {
    std::filesystem::remove(temporary);
    throw InputError({output.string()}, "Graphviz failed to render the graph");
  }
  moveIntoPlace(temporary, output);
}

}  // namespace

int runDot(const DotOptions& options) {
  const std::string format = options.output ? formatOf(*options.output) : "dot";
  strategy::StrategyGraph graph = strategy::loadStrategy(options.strategy);
  if (options.expand) graph = strategy::expandHierarchy(graph);
  const std::string dot = strategy::toDot(graph);
  if (!options.output) {
    std::cout << dot;
  } else if (format == "dot") {
    writeFileAtomically(*options.output, dot);
  } else {
    render(*options.output, format, dot);
  }
  return kExitOk;
}

}  // namespace stratagem::cli
