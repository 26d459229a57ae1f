#include "csv_table.h"

#include <charconv>
#include <cmath>
#include <fstream>
#include <set>
#include <sstream>
#include <string_view>

#include "stratagem/learning/demonstration.h"
#include "stratagem/yaml_io/yaml_reader.h"

namespace stratagem::learning::detail {

namespace {

/// One cell of a line: its text without surrounding blanks, and its 1-based column.
struct Cell {
  std::string_view text;  ///< trimmed
  int column;             ///< where the text starts (or the cell, when empty)
};

Cell trimmed(std::string_view text, std::size_t offset) {
  const std::size_t first = text.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {{}, static_cast<int>(offset) + 1};
  const std::size_t last = text.find_last_not_of(" \t");
  return {text.substr(first, last - first + 1), static_cast<int>(offset + first) + 1};
}

std::vector<Cell> splitCells(std::string_view line) {
  std::vector<Cell> cells;
  for (std::size_t start = 0;;) {
    const std::size_t comma = line.find(',', start);
    const std::size_t end = comma == std::string_view::npos ? line.size() : comma;
    cells.push_back(trimmed(line.substr(start, end - start), start));
    if (comma == std::string_view::npos) return cells;
    start = comma + 1;
  }
}

/// The lines of the text (views into it) without their line ends; a final newline ends the
/// last line; a UTF-8 byte-order mark is skipped.
std::vector<std::string_view> splitLines(std::string_view text) {
  if (text.starts_with("\xEF\xBB\xBF")) text.remove_prefix(3);
  std::vector<std::string_view> lines;
  while (!text.empty()) {
    const std::size_t end = text.find('\n');
    std::string_view line = text.substr(0, end);
    if (line.ends_with('\r')) line.remove_suffix(1);
    lines.push_back(line);
    if (end == std::string_view::npos) break;
    text.remove_prefix(end + 1);
  }
  return lines;
}

[[noreturn]] void refuseSize(const std::filesystem::path& file, std::uintmax_t max_bytes) {
  throw InputError({file.string()}, "demonstration CSV too large: at most " +
                                        std::to_string(max_bytes) + " bytes (" +
                                        std::to_string(max_bytes >> 20) + " MiB) are read");
}

/// The file's text; refused beyond max_bytes before it is read when the file has a size, and
/// as soon as the bytes read pass it otherwise (a pipe, /dev/zero), so memory stays bounded.
std::string readText(const std::filesystem::path& file, std::uintmax_t max_bytes) {
  std::ifstream in(file, std::ios::binary);
  if (!in || yaml_io::isDirectory(file)) {
    throw InputError({file.string()}, "cannot read demonstration CSV");
  }
  std::error_code error;
  if (const auto bytes = std::filesystem::file_size(file, error); !error && bytes > max_bytes) {
    refuseSize(file, max_bytes);
  }
  std::string text;
  char chunk[1 << 16];
  while (in.read(chunk, sizeof chunk) || in.gcount() > 0) {
    text.append(chunk, static_cast<std::size_t>(in.gcount()));
    if (text.size() > max_bytes) refuseSize(file, max_bytes);
  }
  return text;
}

/// The number in a cell, nullopt when it is empty.
std::optional<double> parseCell(const SourceLocation& where, const Cell& cell,
                                const std::string& channel) {
  if (cell.text.empty()) return std::nullopt;
  double value = 0;
  const char* end = cell.text.data() + cell.text.size();
  const auto [ptr, error] = std::from_chars(cell.text.data(), end, value);
  if (error != std::errc() || ptr != end || !std::isfinite(value)) {
    throw InputError(where, "expected a finite number", channel, std::string(cell.text));
  }
  return value;
}

void readHeader(const std::vector<Cell>& cells, CsvTable& table) {
  if (cells[0].text != "t") {
    throw InputError({table.file, 1, cells[0].column}, "the first column must be t (seconds)", "t",
                     std::string(cells[0].text));
  }
  if (cells.size() < 2) throw InputError({table.file, 1}, "no channels besides t", "t");
  std::set<std::string_view> seen;
  for (std::size_t i = 1; i < cells.size(); ++i) {
    const SourceLocation where{table.file, 1, cells[i].column};
    if (cells[i].text.empty()) throw InputError(where, "empty channel name");
    if (!seen.insert(cells[i].text).second) {
      throw InputError(where, "duplicate channel", std::string(cells[i].text));
    }
    table.channels.emplace_back(cells[i].text);
    table.channel_columns.push_back(cells[i].column);
  }
  table.values.resize(table.channels.size());
}

double readTime(const Cell& cell, int row, const CsvTable& table) {
  const SourceLocation where{table.file, row, cell.column};
  const std::optional<double> t = parseCell(where, cell, "t");
  if (!t) throw InputError(where, "missing time", "t");
  if (!table.times.empty() && *t <= table.times.back()) {
    std::ostringstream problem;
    problem << "time does not increase (the row before has t = " << table.times.back() << ")";
    throw InputError(where, problem.str(), "t", std::string(cell.text));
  }
  return *t;
}

void readRow(std::string_view line, int row, CsvTable& table) {
  const std::vector<Cell> cells = splitCells(line);
  if (cells.size() != table.channels.size() + 1) {
    throw InputError(
        {table.file, row},
        "ragged row: the header has " + std::to_string(table.channels.size() + 1) +
            " cells, this row " + std::to_string(cells.size()),
        "", line.size() <= 80 ? std::string(line) : std::string(line.substr(0, 77)) + "...");
  }
  table.times.push_back(readTime(cells[0], row, table));
  table.rows.push_back(row);
  for (std::size_t c = 0; c < table.channels.size(); ++c) {
    const SourceLocation where{table.file, row, cells[c + 1].column};
    table.values[c].push_back(parseCell(where, cells[c + 1], table.channels[c]));
  }
}

}  // namespace

CsvTable readCsvTable(const std::filesystem::path& file, std::uintmax_t max_bytes) {
  const std::string text = readText(file, max_bytes);
  const std::vector<std::string_view> lines = splitLines(text);
  CsvTable table;
  table.file = file.string();
  if (lines.empty()) throw InputError({table.file}, "empty demonstration CSV");
  readHeader(splitCells(lines[0]), table);
  for (std::size_t i = 1; i < lines.size(); ++i) {
    readRow(lines[i], static_cast<int>(i) + 1, table);
  }
  if (table.times.size() < kMinSamples) {
    throw InputError(
        {table.file, static_cast<int>(lines.size())},
        "a demonstration needs at least " + std::to_string(kMinSamples) + " rows of samples");
  }
  return table;
}

}  // namespace stratagem::learning::detail
