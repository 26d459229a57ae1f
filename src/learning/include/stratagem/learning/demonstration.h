#pragma once
/// @file Recorded demonstrations (FORMATS.md "Demonstration"): NAME.csv, a time series of world
/// poses, hand joint values and sensor forces, and NAME.yaml beside it with the scene, the
/// sensor frames and optional true keyframes.
///
/// How the files are read (the decisions the format leaves open):
/// - Channels are `ENTITY.FIELD`, in any column order after `t`. The field says what the
///   entity is, and which entities may carry it:
///   - poses `x y z qw qx qy qz` (all seven required): a scene object, or a hand `H<n>` (n
///     digits: the TCP of a demonstrator's hand, the entity that `held_by: H1` names);
///   - joints `j0 ... jN` (contiguous from j0, at least one): a hand `G<n>`;
///   - forces `fx fy fz` (all three required): a sensor `F<n>` that the YAML's `sensors:`
///     declares.
///   Any other field or entity, a duplicate channel and an incomplete group are refused.
/// - Rows are counted as lines of the file: the header is row 1. Cells may be padded with
///   spaces; a UTF-8 byte-order mark is skipped; the file may end with one newline.
/// - `t` is in seconds, never empty, strictly increasing; at least kMinSamples rows.
/// - The CSV is at most kMaxCsvBytes long. Pose positions (x, y, z) lie within the workspace
///   bound (kWorkspaceBoundMetres, 1000 m per axis), as do the poses of the YAML's scene.
/// - Quaternions are (qw, qx, qy, qz). One whose norm is not within kQuaternionNormTolerance of
///   1 is refused; the others are normalised. The four cells of a quaternion are empty together
///   or not at all.
/// - An empty cell is a missing sample. A run of missing samples in a channel is a gap; it is
///   filled when the samples on both sides of it are at most kMaxGapSeconds apart: linearly
///   for positions, joints and forces, by slerp (shortest arc) for quaternions. The fill is
///   reported in Demonstration::gaps. A gap at the first or last row, or a longer one, is
///   refused with the channel and its rows.
/// - YAML: `scene:` (required) is a scene file path (relative to the YAML) or an inline scene;
///   `sensors:` maps each `F<n>` to `{frame: F}` where F is `world`, a scene object or feature
///   (`Cup.opening`) or a pose entity of the CSV, and each declared sensor needs force channels;
///   `keyframes:` are finite, strictly increasing and within [first t, last t].
/// - Every object the scene holds (`held_by`) has a recorded pose: its own pose channels or
///   those of its holder.
/// Every problem throws InputError: in the CSV with file, row (and column when one cell is at
/// fault), the channel as key and the cells as value; in the YAML with file, line, column, key
/// and value.

#include <Eigen/Core>
#include <Eigen/Geometry>
#include <cstddef>
#include <cstdint>
#include <filesystem>
#include <map>
#include <optional>
#include <string>
#include <vector>

#include "stratagem/robot/scene.h"

namespace stratagem::learning {

/// Largest accepted deviation of a recorded quaternion's norm from 1 (a relative 1%, far above
/// the rounding of printed data, far below a wrong or missing component).
inline constexpr double kQuaternionNormTolerance = 0.01;

/// Longest gap filled, seconds: the time between the samples on either side of the missing
/// run (0.25 s is a few frames of motion capture; a hand moves a few centimetres in it).
inline constexpr double kMaxGapSeconds = 0.25;

/// Fewest rows a demonstration has.
inline constexpr std::size_t kMinSamples = 2;

/// The largest demonstration CSV read, bytes (256 MiB: over an hour of 60 channels at 100 Hz).
/// A larger file is refused before it is read; a file without a size (a pipe) as soon as the
/// bytes read pass this.
inline constexpr std::uintmax_t kMaxCsvBytes = 256u << 20;

/// A world pose at one time.
struct PoseSample {
  Eigen::Vector3d position = Eigen::Vector3d::Zero();               ///< metres, world frame
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();  ///< unit, world frame
};

/// Missing samples of one channel that were filled by interpolation.
struct FilledGap {
  std::string channel;        ///< the CSV channel, e.g. "Bottle.qx" or "G1.j3"
  std::vector<double> times;  ///< the times of the filled samples, seconds, increasing
};

/// A demonstration: every series has one sample per entry of `times`.
struct Demonstration {
  std::string name;              ///< the file stem ("pour_01" for pour_01.csv)
  std::filesystem::path source;  ///< the CSV it was loaded from; empty when made in memory
  std::vector<double> times;     ///< seconds, strictly increasing
  std::map<std::string, std::vector<PoseSample>> poses;        ///< by entity (object or H<n>)
  std::map<std::string, std::vector<Eigen::VectorXd>> joints;  ///< by hand G<n>: j0..jN, radians
  std::map<std::string, std::vector<Eigen::Vector3d>> forces;  ///< by sensor F<n>, newtons
  robot::Scene scene;                                          ///< the demonstration's scene
  /// The scene file the YAML names (resolved), or empty for an inline scene.
  std::filesystem::path scene_file;
  std::map<std::string, std::string> sensor_frames;  ///< sensor -> frame its forces are in
  std::optional<std::vector<double>> keyframes;      ///< true segment boundaries, seconds
  /// What was interpolated: poses, joints, forces, each by entity in CSV order, then by field.
  std::vector<FilledGap> gaps;
};

/// Loads NAME.csv and NAME.yaml beside it (the same path with extension .yaml), as the file
/// comment says. Throws InputError for every problem it lists, for an unreadable CSV or one
/// larger than `max_csv_bytes` (the error says what is allowed), and for a missing or malformed
/// YAML.
Demonstration loadDemonstration(const std::filesystem::path& csv,
                                std::uintmax_t max_csv_bytes = kMaxCsvBytes);

/// Writes `folder`/NAME.csv and `folder`/NAME.yaml (NAME = demo.name) and returns the CSV path.
/// Every sample is written (filled gaps included, so `gaps` is not); numbers are exact; the
/// columns are t, then the poses, joints and forces by entity name. The scene is written as a
/// path relative to `folder` when `scene_file` is set, inline otherwise. Throws UsageError when
/// `name` is empty or a series does not have one sample per time, InputError when a file
/// cannot be written.
std::filesystem::path writeDemonstration(const std::filesystem::path& folder,
                                         const Demonstration& demo);

}  // namespace stratagem::learning
