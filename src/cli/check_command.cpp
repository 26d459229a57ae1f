// `stratagem check`: the independent validation of a trajectory against a strategy.
#include <fmt/format.h>

#include <iostream>
#include <nlohmann/json.hpp>

#include "cli_output.h"
#include "commands.h"
#include "stratagem/api/pipelines.h"
#include "stratagem/core/error.h"
#include "stratagem/validation/trajectory.h"
#include "stratagem/validation/validator.h"

namespace stratagem::cli {
namespace {

using Json = nlohmann::ordered_json;
using validation::ValidationReport;
using validation::Violation;

Json violationJson(const Violation& v) {
  return Json{{"kind", validation::toString(v.kind)},
              {"time", v.time},
              {"where", v.where},
              {"what", v.what},
              {"amount", v.amount}};
}

Json reportJson(const ValidationReport& report) {
  return Json{{"valid", report.valid()},
              {"violation", report.violation ? violationJson(*report.violation) : Json(nullptr)},
              {"samples", report.samples},
              {"skipped", report.skipped}};
}

void printText(const ValidationReport& report) {
  if (const auto& v = report.violation) {
    const std::string where = v->where.empty() ? "" : v->where + ": ";
    std::cout << fmt::format("invalid at t = {} s: {}{} (by {:.6g})\n", formatSeconds(v->time),
                             where, v->what, v->amount);
  } else {
    std::cout << fmt::format("valid ({} samples)\n", report.samples);
  }
  for (const auto& s : report.skipped)
    std::cout << "skipped (not checkable offline): " << s << "\n";
}

}  // namespace

int runCheck(const CheckOptions& options) {
  const api::Problem files =
      api::loadProblem(options.strategy, options.robot, options.scene, options.package_paths);
  const validation::Trajectory trajectory =
      validation::loadTrajectory(options.trajectory, files.robot);
  const ValidationReport report = api::checkTrajectory(files, trajectory);
  if (options.json)
    std::cout << reportJson(report).dump() << "\n";
  else
    printText(report);
  return report.valid() ? kExitOk : kExitNegative;
}

}  // namespace stratagem::cli
