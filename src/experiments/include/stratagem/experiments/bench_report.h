#pragma once
/// @file A benchmark's results as the table of the paper's Table II (ours beside the paper's)
/// and as JSON (stratagem.bench/1, FORMATS.md).

#include <string>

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

}  // namespace stratagem::experiments
