#pragma once
/// @file Internal: what the CSV channels are (poses, joints, forces of which entities), checked
/// against the scene and the declared sensors (demonstration.h lists the rules).

#include <array>
#include <cstddef>
#include <set>
#include <string>
#include <vector>

#include "csv_table.h"
#include "stratagem/robot/scene.h"

namespace stratagem::learning::detail {

/// The columns (indices into CsvTable::channels) of one entity's pose.
struct PoseColumns {
  std::string entity;                     ///< scene object or hand H<n>
  std::array<std::size_t, 3> position;    ///< x, y, z
  std::array<std::size_t, 4> quaternion;  ///< qw, qx, qy, qz
};

/// The joint columns of one hand, j0 first.
struct JointColumns {
  std::string hand;                  ///< G<n>
  std::vector<std::size_t> columns;  ///< j0 .. jN
};

/// The force columns of one sensor.
struct ForceColumns {
  std::string sensor;                ///< F<n>
  std::array<std::size_t, 3> force;  ///< fx, fy, fz
};

/// Every channel of the CSV, grouped by entity, each group in order of first appearance.
struct ChannelLayout {
  std::vector<PoseColumns> poses;    ///< pose entities
  std::vector<JointColumns> hands;   ///< hands with joints
  std::vector<ForceColumns> forces;  ///< force sensors
};

/// Whether `name` is `prefix` followed by one or more digits ("H1", "G12").
bool isNumbered(const std::string& name, char prefix);

/// Groups the channels by entity. Throws InputError at the header cell for a channel that is
/// not ENTITY.FIELD, an unknown field, an entity that may not carry the field (a pose of
/// something neither a scene object nor H<n>, joints of something not G<n>, forces of a sensor
/// not in `sensors`), and at the entity's first cell for an incomplete pose or force or joints
/// that skip an index.
ChannelLayout layoutChannels(const CsvTable& table, const robot::Scene& scene,
                             const std::set<std::string>& sensors);

}  // namespace stratagem::learning::detail
