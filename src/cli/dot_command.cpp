// `stratagem dot`: strategy graphs as Graphviz DOT, or rendered through Graphviz.
#include <iostream>

#include "commands.h"
#include "stratagem/core/error.h"
#include "stratagem/core/file_output.h"
#include "stratagem/strategy/dot_export.h"
#include "stratagem/strategy/hierarchy.h"
#include "stratagem/strategy/strategy_io.h"
#include "stratagem/viewer/page.h"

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
    viewer::renderGraph(dot, format, *options.output);
  }
  return kExitOk;
}

}  // namespace stratagem::cli
