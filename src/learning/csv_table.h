#pragma once
/// @file Internal: the demonstration CSV as a table of cells (no meaning given to channels yet).

#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "stratagem/core/error.h"
#include "stratagem/learning/demonstration.h"

namespace stratagem::learning::detail {

/// A parsed demonstration CSV: the `t` column and one column of optional numbers per channel.
struct CsvTable {
  std::string file;                   ///< display name of the file
  std::vector<std::string> channels;  ///< header cells after `t`, in file order
  std::vector<int> channel_columns;   ///< 1-based character column of each header cell
  std::vector<double> times;          ///< `t` of each row, seconds, strictly increasing
  std::vector<int> rows;              ///< 1-based file line of each row (the header is 1)
  /// values[c][r]: channel c in row r; nullopt for an empty cell.
  std::vector<std::vector<std::optional<double>>> values;

  /// Where row r is (its file line).
  SourceLocation atRow(std::size_t r) const { return {file, rows[r]}; }
  /// Where the header cell of channel c is.
  SourceLocation atChannel(std::size_t c) const { return {file, 1, channel_columns[c]}; }
};

/// Reads the CSV. Throws InputError for an unreadable file, a header that does not start with
/// `t` or has no channel, an empty or duplicate header cell, a row whose cell count differs
/// from the header's (ragged), a cell that is not a finite number, an empty `t`, a time that
/// does not increase, fewer than kMinSamples rows, and a file larger than `max_bytes` (refused
/// before reading when the file has a size, as soon as the bytes read pass it otherwise).
CsvTable readCsvTable(const std::filesystem::path& file, std::uintmax_t max_bytes = kMaxCsvBytes);

}  // namespace stratagem::learning::detail
