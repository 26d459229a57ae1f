#pragma once
/// @file A benchmark's results as the table of the paper's Table II (ours beside the paper's)
/// and as JSON (stratagem.bench/1, FORMATS.md).

#include <filesystem>
#include <string>
#include <vector>

#include "stratagem/experiments/bench_runner.h"
#include "stratagem/experiments/suite.h"

namespace stratagem::experiments {

/// The machine the benchmark ran on: CPU model, logical cores, kernel ("unknown" parts left out).
std::string machineDescription();

/// How the table is laid out.
enum class TableStyle {
  kText,      ///< aligned columns for a terminal
  kMarkdown,  ///< a Markdown table (for the README)
};

/// The table: per experiment and planner the success rate (ours, the paper's), the median,
/// p10 and p90 of the successful runs' planning times, the paper's time and the speed-up
/// (paper's median / ours), and how many solutions the validator refused.
std::string formatTable(const Suite& suite, const BenchResult& result, TableStyle style);

/// The JSON document: format, machine, date, budget, runs, threads, rows with the paper's
/// figures, and every run's outcome under "results".
std::string benchJson(const Suite& suite, const BenchResult& result, const BenchOptions& options,
                      const std::string& machine);

/// One finished run as one line of JSON (with its newline), as "results" lists it plus the
/// planner's counters: what `bench --json FILE` appends to FILE's run log as each run ends.
std::string runLine(const Suite& suite, const RunOutcome& run);

/// The runs of a run log (lines of runLine) whose experiment is in `suite`; a last line cut
/// short by an interruption is left out. Throws InputError at the file and line for any other
/// line that is not such a run.
std::vector<RunOutcome> readRunLog(const Suite& suite, const std::filesystem::path& file);

/// The run log of a benchmark's JSON file: FILE.runs.jsonl beside it.
std::filesystem::path runLogOf(const std::filesystem::path& json);

}  // namespace stratagem::experiments
