// `stratagem check`: the independent validation of a trajectory against a strategy.
#include <fmt/format.h>

#include <algorithm>
#include <cmath>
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

/// JSON has no infinity: a margin without a boundary in reach is null.
Json number(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json reportJson(const ValidationReport& report, bool margins) {
  Json json{{"valid", report.valid()},
            {"violation", report.violation ? violationJson(*report.violation) : Json(nullptr)},
            {"samples", report.samples},
            {"skipped", report.skipped}};
  if (margins) {
    Json list = Json::array();
    for (const validation::ConstraintMargin& m : report.margins) {
      list.push_back({{"where", m.where},
                      {"what", m.what},
                      {"min", number(m.minimum())},
                      {"at", m.timeOfMinimum()},
                      {"samples", m.values.size()}});
    }
    json["margins"] = list;
  }
  return json;
}

/// Each constraint's smallest margin, the closest first.
void printMargins(const ValidationReport& report) {
  std::vector<const validation::ConstraintMargin*> sorted;
  for (const auto& m : report.margins) sorted.push_back(&m);
  std::stable_sort(sorted.begin(), sorted.end(),
                   [](const auto* a, const auto* b) { return a->minimum() < b->minimum(); });
  std::cout << "smallest margin of each constraint (m, or rad for orientations; < 0 outside):\n";
  for (const auto* m : sorted) {
    std::cout << fmt::format("  {:>10.6f} at t = {:>8.3f} s  {}: {}\n", m->minimum(),
                             m->timeOfMinimum(), m->where, m->what);
  }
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
  validation::ValidationOptions check = options.tolerances;
  check.record_margins = options.margins;
  const ValidationReport report = api::checkTrajectory(files, trajectory, check);
  if (options.json) {
    std::cout << reportJson(report, options.margins).dump() << "\n";
  } else {
    printText(report);
    if (options.margins) printMargins(report);
  }
  return report.valid() ? kExitOk : kExitNegative;
}

}  // namespace stratagem::cli
