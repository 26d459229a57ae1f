#include "gap_filling.h"

#include <cmath>
#include <optional>
#include <sstream>

#include "stratagem/yaml_io/yaml_writer.h"

namespace stratagem::learning::detail {

namespace {

/// Rows first..last (indices into the table's rows), all missing, with samples on both sides.
struct Run {
  std::size_t first;  ///< first missing row
  std::size_t last;   ///< last missing row
};

/// The maximal runs of missing samples.
template <class T>
std::vector<Run> missingRuns(const std::vector<std::optional<T>>& samples) {
  std::vector<Run> runs;
  for (std::size_t r = 0; r < samples.size(); ++r) {
    if (samples[r]) continue;
    if (!runs.empty() && runs.back().last + 1 == r) {
      runs.back().last = r;
    } else {
      runs.push_back({r, r});
    }
  }
  return runs;
}

std::string rowsText(const CsvTable& table, const Run& run) {
  const std::string first = std::to_string(table.rows[run.first]);
  if (run.first == run.last) return "row " + first;
  return "rows " + first + "-" + std::to_string(table.rows[run.last]);
}

/// Throws unless the run has samples on both sides at most kMaxGapSeconds apart.
void requireFillable(const CsvTable& table, const std::string& channel, const Run& run) {
  const bool at_start = run.first == 0;
  if (at_start || run.last + 1 == table.times.size()) {
    throw InputError(table.atRow(run.first),
                     std::string("gap at the ") + (at_start ? "start" : "end") +
                         " of the recording (" + rowsText(table, run) + "): no sample " +
                         (at_start ? "before" : "after") + " it to interpolate from",
                     channel);
  }
  const double span = table.times[run.last + 1] - table.times[run.first - 1];
  if (span > kMaxGapSeconds) {
    std::ostringstream problem;
    problem << "gap too long to fill (" << rowsText(table, run) << "): the samples around it are "
            << span << " s apart, more than " << kMaxGapSeconds << " s";
    throw InputError(table.atRow(run.first), problem.str(), channel);
  }
}

/// Where row r lies between the samples around its run: 0 at the one before, 1 after.
double fraction(const CsvTable& table, const Run& run, std::size_t r) {
  const double before = table.times[run.first - 1];
  return (table.times[r] - before) / (table.times[run.last + 1] - before);
}

FilledGap gapOf(const CsvTable& table, const std::string& channel, const Run& run) {
  FilledGap gap{channel, {}};
  for (std::size_t r = run.first; r <= run.last; ++r) gap.times.push_back(table.times[r]);
  return gap;
}

std::string cellsText(const CsvTable& table, const std::array<std::size_t, 4>& channels,
                      std::size_t r) {
  std::string text;
  for (const std::size_t c : channels) {
    if (!text.empty()) text += ", ";
    if (table.values[c][r]) text += yaml_io::numberText(*table.values[c][r]);
  }
  return text;
}

/// The normalised quaternion of row r, or nullopt when its cells are empty.
std::optional<Eigen::Quaterniond> readQuaternion(const CsvTable& table,
                                                 const std::array<std::size_t, 4>& channels,
                                                 const std::string& entity, std::size_t r) {
  int present = 0;
  for (const std::size_t c : channels) present += table.values[c][r] ? 1 : 0;
  if (present == 0) return std::nullopt;
  const std::string key = entity + ".qw..qz";
  if (present < 4) {
    throw InputError(table.atRow(r), "some but not all cells of a quaternion are empty", key,
                     cellsText(table, channels, r));
  }
  const auto value = [&](int i) { return *table.values[channels[i]][r]; };
  Eigen::Quaterniond q(value(0), value(1), value(2), value(3));
  if (std::abs(q.norm() - 1.0) > kQuaternionNormTolerance) {
    std::ostringstream problem;
    problem << "not a unit quaternion: norm " << q.norm() << " differs from 1 by more than "
            << kQuaternionNormTolerance;
    throw InputError(table.atRow(r), problem.str(), key, cellsText(table, channels, r));
  }
  return q.normalized();
}

}  // namespace

std::vector<double> fillScalars(const CsvTable& table, std::size_t c,
                                std::vector<FilledGap>& gaps) {
  const std::vector<std::optional<double>>& column = table.values[c];
  std::vector<double> samples;
  for (const std::optional<double>& v : column) samples.push_back(v.value_or(0.0));
  for (const Run& run : missingRuns(column)) {
    requireFillable(table, table.channels[c], run);
    const double before = samples[run.first - 1];
    const double after = samples[run.last + 1];
    for (std::size_t r = run.first; r <= run.last; ++r) {
      samples[r] = before + fraction(table, run, r) * (after - before);
    }
    gaps.push_back(gapOf(table, table.channels[c], run));
  }
  return samples;
}

std::vector<Eigen::Quaterniond> fillQuaternions(const CsvTable& table,
                                                const std::array<std::size_t, 4>& channels,
                                                const std::string& entity,
                                                std::vector<FilledGap>& gaps) {
  std::vector<std::optional<Eigen::Quaterniond>> read;
  for (std::size_t r = 0; r < table.times.size(); ++r) {
    read.push_back(readQuaternion(table, channels, entity, r));
  }
  std::vector<Eigen::Quaterniond> samples;
  for (const auto& q : read) samples.push_back(q.value_or(Eigen::Quaterniond::Identity()));
  for (const Run& run : missingRuns(read)) {
    requireFillable(table, entity + ".qw..qz", run);
    const Eigen::Quaterniond before = samples[run.first - 1];
    const Eigen::Quaterniond after = samples[run.last + 1];
    for (std::size_t r = run.first; r <= run.last; ++r) {
      samples[r] = before.slerp(fraction(table, run, r), after).normalized();
    }
    for (const std::size_t c : channels) gaps.push_back(gapOf(table, table.channels[c], run));
  }
  return samples;
}

}  // namespace stratagem::learning::detail
