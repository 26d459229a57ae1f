#pragma once
/// @file Internal: the samples of a channel with its gaps filled (linear for scalars, slerp for
/// quaternions), within the limits demonstration.h documents.

#include <Eigen/Geometry>
#include <array>
#include <cstddef>
#include <string>
#include <vector>

#include "csv_table.h"
#include "stratagem/learning/demonstration.h"

namespace stratagem::learning::detail {

/// Every sample of channel `c`, missing ones interpolated linearly in time; each filled run is
/// appended to `gaps`. Throws InputError (channel, rows) for a gap at the first or last row or
/// one whose neighbouring samples are more than kMaxGapSeconds apart.
std::vector<double> fillScalars(const CsvTable& table, std::size_t c, std::vector<FilledGap>& gaps);

/// Every orientation of `entity` from its channels (qw, qx, qy, qz), normalised, missing ones
/// interpolated by slerp; each filled run is appended to `gaps` once per channel. Throws
/// InputError as fillScalars does, and at the row for a quaternion with some but not all cells
/// empty or with a norm not within kQuaternionNormTolerance of 1.
std::vector<Eigen::Quaterniond> fillQuaternions(const CsvTable& table,
                                                const std::array<std::size_t, 4>& channels,
                                                const std::string& entity,
                                                std::vector<FilledGap>& gaps);

}  // namespace stratagem::learning::detail
