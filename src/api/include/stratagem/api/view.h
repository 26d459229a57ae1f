#pragma once
/// @file The view and report pipelines every face shares: a plan or an execution drawn as one
/// self-contained HTML page (viewer/view_data.h), a benchmark's results as another.

#include <filesystem>
#include <string>

#include "stratagem/api/execute.h"
#include "stratagem/api/problem.h"
#include "stratagem/validation/trajectory.h"
#include "stratagem/viewer/execution_record.h"
#include "stratagem/viewer/view_data.h"

namespace stratagem::api {

/// How to draw a page.
struct ViewRequest {
  viewer::ViewOptions options;  ///< display rate, hold tolerance
  std::string title;            ///< the page title; made from the strategy and kind when empty
};

/// The page of a planned trajectory of the problem, with the validator's margins.
std::string planPage(const Problem& problem, const validation::Trajectory& trajectory,
                     const ViewRequest& request);

/// The page of an execution of the problem, with the validator's margins on what was executed.
std::string executionPage(const Problem& problem, const viewer::ExecutionRecord& record,
                          const ViewRequest& request);

/// The page of an execution run in this process (executeTrajectory, for `ran_for`), read back
/// from the `stratagem.execution/1` text it is written as: the page shows what its file would.
std::string executionPage(const Problem& problem, const ExecutedStrategy& executed,
                          const Problem& ran_for, const ExecuteRequest& execute_request,
                          const ViewRequest& request);

/// The page of a trajectory or execution file (told apart by its `format`). InputError at the
/// file for one that is neither or does not fit the problem's robot.
std::string viewPage(const Problem& problem, const std::filesystem::path& motion,
                     const ViewRequest& request);

/// The page of a benchmark's results (`stratagem.bench/1`, bench --json): planning times as
/// box plots beside the paper's, success rates. InputError at the file for another format.
std::string reportPage(const std::filesystem::path& bench_json, std::string title = "");

/// Writes a page atomically (writeFileAtomically).
void writePage(const std::filesystem::path& file, const std::string& html);

}  // namespace stratagem::api
