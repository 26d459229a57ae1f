#include "channel_layout.h"

#include <algorithm>
#include <map>
#include <string_view>

namespace stratagem::learning::detail {

namespace {

const std::vector<std::string> kPoseFields{"x", "y", "z", "qw", "qx", "qy", "qz"};
const std::vector<std::string> kForceFields{"fx", "fy", "fz"};

/// What a channel's field makes of its entity.
enum class Kind { kPose, kJoint, kForce };

/// The channels of one entity of one kind.
struct Group {
  std::string entity;                           ///< the entity's name
  std::size_t first;                            ///< its first channel, for messages
  std::map<std::string, std::size_t> channels;  ///< field -> channel index
};

/// The channels grouped by kind and entity, in order of first appearance.
struct Groups {
  std::vector<Group> poses, joints, forces;  ///< one list per kind
};

[[noreturn]] void fail(const CsvTable& table, std::size_t c, const std::string& problem) {
  throw InputError(table.atChannel(c), problem, table.channels[c]);
}

bool isJointField(std::string_view field) {
  return field.size() >= 2 && field[0] == 'j' && (field[1] != '0' || field.size() == 2) &&
         std::all_of(field.begin() + 1, field.end(), [](char c) { return c >= '0' && c <= '9'; });
}

Kind fieldKind(const CsvTable& table, std::size_t c, const std::string& field) {
  const auto in = [&](const std::vector<std::string>& fields) {
    return std::find(fields.begin(), fields.end(), field) != fields.end();
  };
  if (in(kPoseFields)) return Kind::kPose;
  if (in(kForceFields)) return Kind::kForce;
  if (isJointField(field)) return Kind::kJoint;
  fail(table, c,
       "unknown field '" + field + "' (poses x y z qw qx qy qz, joints j0..jN, forces fx fy fz)");
}

std::string objectNames(const robot::Scene& scene) {
  std::string names;
  for (const robot::SceneObject& o : scene.objects) names += (names.empty() ? "" : ", ") + o.name;
  return names.empty() ? "none" : names;
}

void checkEntity(const CsvTable& table, std::size_t c, Kind kind, const std::string& entity,
                 const robot::Scene& scene, const std::set<std::string>& sensors) {
  switch (kind) {
    case Kind::kPose:
      if (scene.findObject(entity) || isNumbered(entity, 'H')) return;
      fail(table, c,
           "pose of '" + entity + "', which is neither a scene object (" + objectNames(scene) +
               ") nor a hand H<n>");
    case Kind::kJoint:
      if (isNumbered(entity, 'G')) return;
      fail(table, c, "joints of '" + entity + "': joint channels are for hands G<n>");
    case Kind::kForce:
      if (!isNumbered(entity, 'F')) {
        fail(table, c, "force of '" + entity + "': force channels are for sensors F<n>");
      }
      if (sensors.count(entity)) return;
      fail(table, c, "force of sensor '" + entity + "', which the YAML's sensors do not declare");
  }
}

void addChannel(std::vector<Group>& groups, const std::string& entity, const std::string& field,
                std::size_t c) {
  auto it = std::find_if(groups.begin(), groups.end(),
                         [&](const Group& g) { return g.entity == entity; });
  if (it == groups.end()) it = groups.insert(groups.end(), Group{entity, c, {}});
  it->channels[field] = c;
}

Groups groupChannels(const CsvTable& table, const robot::Scene& scene,
                     const std::set<std::string>& sensors) {
  Groups groups;
  for (std::size_t c = 0; c < table.channels.size(); ++c) {
    const std::string& channel = table.channels[c];
    const std::size_t dot = channel.find('.');
    if (dot == 0 || dot == std::string::npos || dot + 1 == channel.size() ||
        channel.find('.', dot + 1) != std::string::npos) {
      fail(table, c, "a channel is ENTITY.FIELD");
    }
    const std::string entity = channel.substr(0, dot);
    const std::string field = channel.substr(dot + 1);
    const Kind kind = fieldKind(table, c, field);
    checkEntity(table, c, kind, entity, scene, sensors);
    addChannel(kind == Kind::kPose    ? groups.poses
               : kind == Kind::kJoint ? groups.joints
                                      : groups.forces,
               entity, field, c);
  }
  return groups;
}

/// The channels of `fields` in that order; throws when one is missing.
template <std::size_t N>
std::array<std::size_t, N> requireFields(const CsvTable& table, const Group& group,
                                         const std::vector<std::string>& fields,
                                         const std::string& what) {
  std::array<std::size_t, N> columns{};
  std::string missing;
  for (std::size_t i = 0; i < N; ++i) {
    const auto it = group.channels.find(fields[i]);
    if (it == group.channels.end()) {
      missing += (missing.empty() ? "" : ", ") + group.entity + "." + fields[i];
    } else {
      columns[i] = it->second;
    }
  }
  if (!missing.empty()) {
    fail(table, group.first, "incomplete " + what + " of '" + group.entity + "': no " + missing);
  }
  return columns;
}

JointColumns jointColumns(const CsvTable& table, const Group& group) {
  JointColumns hand{group.entity, {}};
  for (std::size_t j = 0; j < group.channels.size(); ++j) {
    const auto it = group.channels.find("j" + std::to_string(j));
    if (it == group.channels.end()) {
      fail(table, group.first,
           "joints of '" + group.entity + "' skip j" + std::to_string(j) + " (expected j0..j" +
               std::to_string(group.channels.size() - 1) + ")");
    }
    hand.columns.push_back(it->second);
  }
  return hand;
}

}  // namespace

bool isNumbered(const std::string& name, char prefix) {
  return name.size() >= 2 && name[0] == prefix &&
         std::all_of(name.begin() + 1, name.end(), [](char c) { return c >= '0' && c <= '9'; });
}

ChannelLayout layoutChannels(const CsvTable& table, const robot::Scene& scene,
                             const std::set<std::string>& sensors) {
  const Groups groups = groupChannels(table, scene, sensors);
  ChannelLayout layout;
  for (const Group& g : groups.poses) {
    const auto c = requireFields<7>(table, g, kPoseFields, "pose");
    layout.poses.push_back({g.entity, {c[0], c[1], c[2]}, {c[3], c[4], c[5], c[6]}});
  }
  for (const Group& g : groups.joints) layout.hands.push_back(jointColumns(table, g));
  for (const Group& g : groups.forces) {
    layout.forces.push_back({g.entity, requireFields<3>(table, g, kForceFields, "force")});
  }
  return layout;
}

}  // namespace stratagem::learning::detail
