#include "stratagem/api/view.h"

#include <nlohmann/json.hpp>

#include "stratagem/api/data_directory.h"
#include "stratagem/api/pipelines.h"
#include "stratagem/core/file_input.h"
#include "stratagem/core/file_output.h"
#include "stratagem/validation/json_reading.h"
#include "stratagem/viewer/page.h"

namespace stratagem::api {
namespace {

namespace fs = std::filesystem;
using Json = nlohmann::json;

/// The validator's options for a page: every margin, over the whole motion.
validation::ValidationOptions marginOptions(const viewer::ViewOptions& view) {
  validation::ValidationOptions options;
  options.record_margins = true;
  options.check_to_end = true;
  options.constraint_tolerance = view.hold_tolerance;
  return options;
}

/// The viewer's script bundle (a few MB at most).
std::string readScript() {
  return readFileText(viewerScript(), "viewer's script", std::uintmax_t{64} << 20);
}

std::string titleOf(const ViewRequest& request, const Problem& problem, const std::string& kind) {
  return request.title.empty() ? problem.expanded.name + " — " + kind : request.title;
}

std::string page(const Problem& problem, const std::string& title,
                 const std::function<Json(const viewer::ViewContext&)>& view) {
  const viewer::ViewContext context{problem.robot, problem.scene, problem.expanded, title,
                                    viewer::graphSvg(problem.expanded)};
  return viewer::pageHtml(view(context), title, readScript());
}

}  // namespace

std::string planPage(const Problem& problem, const validation::Trajectory& trajectory,
                     const ViewRequest& request) {
  const validation::ValidationReport margins =
      checkTrajectory(problem, trajectory, marginOptions(request.options));
  return page(problem, titleOf(request, problem, "plan"), [&](const viewer::ViewContext& c) {
    return viewer::planView(c, trajectory, margins, request.options);
  });
}

std::string executionPage(const Problem& problem, const viewer::ExecutionRecord& record,
                          const ViewRequest& request) {
  const validation::ValidationReport margins =
      checkTrajectory(problem, viewer::executedTrajectory(record, problem.robot.name()),
                      marginOptions(request.options));
  return page(problem, titleOf(request, problem, "execution"), [&](const viewer::ViewContext& c) {
    return viewer::executionView(c, record, margins, request.options);
  });
}

std::string executionPage(const Problem& problem, const ExecutedStrategy& executed,
                          const Problem& ran_for, const ExecuteRequest& execute_request,
                          const ViewRequest& request) {
  const std::string text = executionText(executed, ran_for, execute_request);
  return executionPage(problem, viewer::parseExecution(text, "<execution>", problem.robot),
                       request);
}

std::string viewPage(const Problem& problem, const fs::path& motion, const ViewRequest& request) {
  const std::string text =
      readFileText(motion, "trajectory or execution file", viewer::kMaxExecutionBytes);
  std::string format;
  try {
    const Json root = Json::parse(text);
    if (root.is_object() && root.contains("format") && root["format"].is_string())
      format = root["format"].get<std::string>();
  } catch (const Json::exception&) {
    format.clear();  // parseTrajectory names what is malformed
  }
  if (format == "stratagem.execution/1")
    return executionPage(problem, viewer::parseExecution(text, motion.string(), problem.robot),
                         request);
  return planPage(problem, validation::parseTrajectory(text, motion.string(), problem.robot),
                  request);
}

std::string reportPage(const fs::path& bench_json, std::string title) {
  const validation::JsonFile in(bench_json.string());
  const Json bench =
      in.parse(readFileText(bench_json, "benchmark results", viewer::kMaxExecutionBytes),
               "stratagem.bench/1");
  in.member(bench, "rows", "", Json::value_t::array);
  in.member(bench, "results", "", Json::value_t::array);
  if (title.empty()) title = "stratagem bench — " + bench_json.filename().string();
  const Json data{{"format", "stratagem.report/1"}, {"title", title}, {"bench", bench}};
  return viewer::pageHtml(data, title, readScript());
}

void writePage(const fs::path& file, const std::string& html) { writeFileAtomically(file, html); }

}  // namespace stratagem::api
