#include "stratagem/experiments/bench_report.h"

#include "stratagem/core/file_output.h"

#include <fmt/format.h>
#include <sys/utsname.h>

#include <chrono>
#include <ctime>
#include <fstream>
#include <nlohmann/json.hpp>
#include <optional>
#include <thread>

namespace stratagem::experiments {
namespace {

std::string cpuModel() {
  std::ifstream cpuinfo("/proc/cpuinfo");
  std::string line;
  while (std::getline(cpuinfo, line)) {
    if (line.rfind("model name", 0) != 0) continue;
    const std::size_t colon = line.find(':');
    if (colon != std::string::npos) return line.substr(line.find_first_not_of(' ', colon + 1));
  }
  return {};
}

std::string todayUtc() {
  const std::time_t now = std::chrono::system_clock::to_time_t(std::chrono::system_clock::now());
  std::tm utc{};
  gmtime_r(&now, &utc);
  return fmt::format("{:04}-{:02}-{:02}", utc.tm_year + 1900, utc.tm_mon + 1, utc.tm_mday);
}

std::string seconds(double s) {
  return s < 10 ? fmt::format("{:.3f}", s) : fmt::format("{:.1f}", s);
}

std::string percent(double rate) { return fmt::format("{:.0f}%", 100 * rate); }

std::string paperTime(const PaperFigure* figure) {
  if (figure == nullptr) return "";
  if (figure->time_s) return seconds(*figure->time_s);
  if (figure->time_above_s) return fmt::format(">{:g}", *figure->time_above_s);
  return "–";
}

std::string paperSuccess(const PaperFigure* figure) {
  if (figure == nullptr) return "";
  return figure->success ? percent(*figure->success) : "–";
}

/// The speed-up over the paper: its median time over ours ("" without both).
std::string speedUp(const PaperFigure* figure, const RowSummary& row) {
  if (figure == nullptr || !row.time || !figure->time_s || row.time->median <= 0) return "";
  const double ratio = *figure->time_s / row.time->median;
  return ratio >= 10 ? fmt::format("{:.0f}x", ratio) : fmt::format("{:.2g}x", ratio);
}

/// The median planning time over the median time of checking the answer ("" without both).
std::string planOverCheck(const RowSummary& row) {
  if (!row.time || !row.check_median_s || *row.check_median_s <= 0) return "";
  return fmt::format("{:.0f}x", row.time->median / *row.check_median_s);
}

std::vector<std::vector<std::string>> tableCells(const Suite& suite, const BenchResult& result) {
  std::vector<std::vector<std::string>> cells{{"experiment", "planner", "success", "paper",
                                               "median s", "p10 s", "p90 s", "paper s", "speed-up",
                                               "plan/check", "refused by check"}};
  for (const RowSummary& row : result.rows) {
    const Experiment& experiment = suite.experiments[row.experiment];
    const PaperFigure* figure = paperFigureFor(experiment, row.planner);
    const bool unsupported = row.runs > 0 && row.unsupported == row.runs;
    cells.push_back(
        {experiment.title.empty() ? experiment.id : experiment.id + " " + experiment.title,
         row.planner,
         unsupported ? "unsupported"
         : row.runs == 0
             ? "not run"
             : fmt::format("{}/{} ({})", row.successes, row.runs, percent(row.successRate())),
         paperSuccess(figure), row.time ? seconds(row.time->median) : "–",
         row.time ? seconds(row.time->p10) : "–", row.time ? seconds(row.time->p90) : "–",
         paperTime(figure), speedUp(figure, row), planOverCheck(row), std::to_string(row.invalid)});
  }
  return cells;
}

/// One line of the table from cells already padded to their column's width.
std::string joinRow(const std::vector<std::string>& row, TableStyle style) {
  std::string line = style == TableStyle::kMarkdown ? "| " : "";
  for (const std::string& cell : row) {
    line += cell;
    line += style == TableStyle::kMarkdown ? " | " : "  ";
  }
  while (!line.empty() && line.back() == ' ') line.pop_back();
  return line + "\n";
}

/// Display width: the characters, not the bytes (the dash is three bytes in UTF-8).
std::size_t width(const std::string& text) {
  std::size_t n = 0;
  for (const unsigned char c : text) n += (c & 0xC0) != 0x80 ? 1 : 0;
  return n;
}

nlohmann::json paperJson(const PaperFigure& figure) {
  nlohmann::json paper = nlohmann::json::object();
  if (figure.time_s) paper["time_s"] = *figure.time_s;
  if (figure.time_above_s) paper["time_above_s"] = *figure.time_above_s;
  if (figure.success) paper["success"] = *figure.success;
  return paper;
}

}  // namespace

std::string machineDescription() {
  std::string description = cpuModel();
  description += fmt::format("{}{} logical cores", description.empty() ? "" : ", ",
                             std::thread::hardware_concurrency());
  utsname system{};
  if (uname(&system) == 0) description += fmt::format(", {} {}", system.sysname, system.release);
  return description;
}

std::string formatTable(const Suite& suite, const BenchResult& result, TableStyle style) {
  auto cells = tableCells(suite, result);
  std::vector<std::size_t> widths(cells.front().size(), 0);
  for (auto& row : cells) {
    for (std::size_t c = 0; c < row.size(); ++c) {
      widths[c] = std::max(widths[c], width(row[c]));
    }
  }
  for (auto& row : cells) {
    for (std::size_t c = 0; c < row.size(); ++c)
      row[c] += std::string(widths[c] - width(row[c]), ' ');
  }
  std::string table = joinRow(cells.front(), style);
  if (style == TableStyle::kMarkdown) {
    std::vector<std::string> rule;
    for (const std::size_t w : widths) rule.emplace_back(w, '-');
    table += joinRow(rule, style);
  }
  for (std::size_t r = 1; r < cells.size(); ++r) table += joinRow(cells[r], style);
  return table;
}

namespace {

/// The run as JSON (the entries of "results", plus the planner's counters).
nlohmann::json runJson(const Suite& suite, const RunOutcome& run) {
  return {{"experiment", suite.experiments[run.experiment].id},
          {"planner", run.planner},
          {"seed", run.seed},
          {"status", planning::toString(run.status)},
          {"valid", run.valid},
          {"time_s", run.time_s},
          {"check_s", run.check_s},
          {"iterations", run.stats.iterations},
          {"tree_nodes", run.stats.tree_nodes},
          {"path_digest", fmt::format("{:016x}", run.path_digest)},
          {"failure", run.failure}};
}

}  // namespace

std::string benchJson(const Suite& suite, const BenchResult& result, const BenchOptions& options,
                      const std::string& machine) {
  nlohmann::json rows = nlohmann::json::array();
  for (const RowSummary& row : result.rows) {
    const Experiment& experiment = suite.experiments[row.experiment];
    nlohmann::json entry{{"experiment", experiment.id},
                         {"title", experiment.title},
                         {"strategy", experiment.strategy.string()},
                         {"planner", row.planner},
                         {"runs", row.runs},
                         {"successes", row.successes},
                         {"invalid", row.invalid},
                         {"unsupported", row.unsupported}};
    entry["time_s"] = row.time ? nlohmann::json{{"median", row.time->median},
                                                {"p10", row.time->p10},
                                                {"p90", row.time->p90}}
                               : nlohmann::json(nullptr);
    if (row.check_median_s) entry["check_s"] = {{"median", *row.check_median_s}};
    if (const PaperFigure* figure = paperFigureFor(experiment, row.planner)) {
      entry["paper"] = paperJson(*figure);
    }
    if (!row.first_failure.empty()) entry["first_failure"] = row.first_failure;
    rows.push_back(std::move(entry));
  }
  nlohmann::json runs = nlohmann::json::array();
  for (const RunOutcome& run : result.runs) runs.push_back(runJson(suite, run));
  const nlohmann::json document{
      {"format", "stratagem.bench/1"}, {"machine", machine},      {"date", todayUtc()},
      {"budget_s", options.budget_s},  {"runs", options.runs},    {"threads", options.threads},
      {"wall_s", result.wall_s},       {"rows", std::move(rows)}, {"results", std::move(runs)}};
  return document.dump(2) + "\n";
}

namespace {

planning::PlanStatus statusNamed(const std::string& name, const SourceLocation& where) {
  using planning::PlanStatus;
  for (PlanStatus status :
       {PlanStatus::kSolved, PlanStatus::kTimeout, PlanStatus::kInvalidStart,
        PlanStatus::kInvalidGoal, PlanStatus::kTemporallyInconsistent, PlanStatus::kUnsupported}) {
    if (planning::toString(status) == name) return status;
  }
  throw InputError(where, "unknown planner status", "status", name);
}

/// The run of one log line, or nullopt when its experiment is not in the suite.
std::optional<RunOutcome> runOfLine(const Suite& suite, const std::string& text,
                                    const SourceLocation& where) {
  const nlohmann::json line = nlohmann::json::parse(text);
  const std::string id = line.at("experiment").get<std::string>();
  const auto experiment = std::find_if(suite.experiments.begin(), suite.experiments.end(),
                                       [&](const Experiment& e) { return e.id == id; });
  if (experiment == suite.experiments.end()) return std::nullopt;
  RunOutcome run;
  run.experiment = static_cast<std::size_t>(experiment - suite.experiments.begin());
  run.planner = line.at("planner").get<std::string>();
  run.seed = line.at("seed").get<std::uint64_t>();
  run.status = statusNamed(line.at("status").get<std::string>(), where);
  run.valid = line.at("valid").get<bool>();
  run.time_s = line.at("time_s").get<double>();
  run.check_s = line.value("check_s", 0.0);  // logs written before it was measured lack it
  run.stats.iterations = line.at("iterations").get<std::uint64_t>();
  run.stats.tree_nodes = line.at("tree_nodes").get<std::size_t>();
  run.failure = line.at("failure").get<std::string>();
  run.path_digest = std::stoull(line.at("path_digest").get<std::string>(), nullptr, 16);
  return run;
}

}  // namespace

std::string runLine(const Suite& suite, const RunOutcome& run) {
  return runJson(suite, run).dump() + "\n";
}

std::filesystem::path runLogOf(const std::filesystem::path& json) {
  return json.string() + ".runs.jsonl";
}

std::vector<RunOutcome> readRunLog(const Suite& suite, const std::filesystem::path& file) {
  std::vector<RunOutcome> runs;
  readAppendedLines(file, "run log", [&](const std::string& text, const SourceLocation& where) {
    if (auto run = runOfLine(suite, text, where)) runs.push_back(std::move(*run));
  });
  return runs;
}

}  // namespace stratagem::experiments
