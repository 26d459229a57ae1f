#include <algorithm>
#include <cmath>
#include <set>

#include "robot_model_builder.h"
#include "stratagem/yaml_io/yaml_reader.h"

namespace stratagem::robot {

namespace {

namespace fs = std::filesystem;
using yaml_io::Field;
using yaml_io::MapReader;
using yaml_io::readString;

/// An entry of a mapping whose keys are names of the file's choosing (groups, packages).
struct Entry {
  Field name;   ///< the key itself, as a field under the mapping's key
  Field value;  ///< the value, as a field under the name
};

/// The entries of such a mapping, in file order; duplicate names are refused.
std::vector<Entry> namedEntries(const Field& field) {
  if (!field.value.IsMap()) field.fail("expected a mapping from names");
  std::vector<Entry> entries;
  for (auto it = field.value.begin(); it != field.value.end(); ++it) {
    const Field name{field.document, field.key, it->first, it->first.Mark()};
    const std::string key = readString(name);
    if (std::any_of(entries.begin(), entries.end(),
                    [&](const Entry& e) { return e.value.key == key; })) {
      name.fail("duplicate name");
    }
    entries.push_back({name, {field.document, key, it->second, it->first.Mark()}});
  }
  return entries;
}

/// Reads a setup file over the model of its URDF.
class SetupReader {
 public:
  SetupReader(const yaml_io::Document& document, const LoadOptions& options)
      : document_(document), options_(options) {}

  RobotModel read() {
    const Field top = Field::root(document_);
    const MapReader map(top, {"name", "urdf", "packages", "manipulators", "hands", "sensors",
                              "start_deg", "collision", "sim"});
    if (const Field* packages = map.find("packages")) readPackages(*packages);
    model_ = readUrdfModel(readUrdfPath(map.required("urdf")), packages_, options_);
    if (const Field* name = map.find("name")) out_.name() = readString(*name);
    readGroups(map, "manipulators", [&](const Field& f) { readManipulator(f); });
    readGroups(map, "hands", [&](const Field& f) { readHand(f); });
    readGroups(map, "sensors", [&](const Field& f) { readSensor(f); });
    if (const Field* collision = map.find("collision")) readCollision(*collision);
    if (const Field* sim = map.find("sim")) readSim(*sim);
    out_.finish();
    if (const Field* start = map.find("start_deg")) readStart(*start);
    return std::move(model_);
  }

 private:
  void readPackages(const Field& field) {
    for (const Entry& entry : namedEntries(field)) {
      const fs::path folder = yaml_io::readPath(entry.value);
      if (!yaml_io::isDirectory(folder)) entry.value.fail("package folder not found");
      packages_.emplace(entry.value.key, folder);
    }
  }

  static fs::path readUrdfPath(const Field& field) {
    const fs::path urdf = yaml_io::readPath(field);
    if (!yaml_io::isRegularFile(urdf)) field.fail("URDF file not found");
    return urdf;
  }

  /// Reads every entry of the mapping under `key`, if any, after checking its name.
  template <class Read>
  void readGroups(const MapReader& map, std::string_view key, Read read) {
    const Field* field = map.find(key);
    if (!field) return;
    for (const Entry& entry : namedEntries(*field)) {
      const std::string& name = entry.value.key;
      if (name == "world" || name.find('.') != std::string::npos) {
        entry.name.fail("a group or sensor name may not be 'world' or contain '.'");
      }
      if (!names_.insert(name).second) {
        entry.name.fail("name already used by another group or sensor");
      }
      read(entry.value);
    }
  }

  LinkId readLink(const Field& field) const {
    const std::optional<LinkId> link = model_.findLink(readString(field));
    if (!link) field.fail("unknown link in the URDF");
    return *link;
  }

  void readManipulator(const Field& entry) {
    const MapReader map(entry, {"base", "tip", "tcp"});
    Manipulator manipulator;
    manipulator.name = entry.key;
    manipulator.base = readLink(map.required("base"));
    const Field& tip = map.required("tip");
    manipulator.tip = readLink(tip);
    manipulator.q_indices = chainIndices(manipulator.base, manipulator.tip, tip);
    if (const Field* tcp = map.find("tcp")) manipulator.tcp = yaml_io::readPose(*tcp).toIsometry();
    out_.manipulators().push_back(std::move(manipulator));
  }

  /// The configuration indices moving the chain from base to tip, base first (a mimic joint
  /// contributes the joint it follows).
  std::vector<int> chainIndices(LinkId base, LinkId tip, const Field& tip_field) const {
    std::vector<JointId> chain;
    LinkId link = tip;
    while (link != base) {
      const JointId j = model_.links()[link].parent_joint;
      if (j < 0) tip_field.fail("the manipulator's base is not an ancestor of its tip");
      chain.push_back(j);
      link = model_.joints()[j].parent;
    }
    std::vector<int> indices;
    for (auto it = chain.rbegin(); it != chain.rend(); ++it) {
      const Joint& joint = model_.joints()[*it];
      const int index = joint.mimic ? model_.joints()[joint.mimic->joint].q_index : joint.q_index;
      if (index >= 0 && std::find(indices.begin(), indices.end(), index) == indices.end()) {
        indices.push_back(index);
      }
    }
    if (indices.empty()) tip_field.fail("no moving joint between the manipulator's base and tip");
    return indices;
  }

  void readHand(const Field& entry) {
    const MapReader map(entry, {"joints"});
    const Field& joints = map.required("joints");
    Hand hand;
    hand.name = entry.key;
    hand.q_indices = yaml_io::readList(joints, "a list of joint names",
                                       [&](const Field& f) { return readHandJoint(f); });
    if (hand.q_indices.empty()) joints.fail("a hand needs at least one joint");
    for (auto it = hand.q_indices.begin(); it != hand.q_indices.end(); ++it) {
      if (std::find(hand.q_indices.begin(), it, *it) != it) {
        joints.element(static_cast<std::size_t>(it - hand.q_indices.begin()))
            .fail("joint listed twice");
      }
    }
    out_.hands().push_back(std::move(hand));
  }

  int readHandJoint(const Field& field) const {
    const std::optional<JointId> id = model_.findJoint(readString(field));
    if (!id) field.fail("unknown joint in the URDF");
    const Joint& joint = model_.joints()[*id];
    if (joint.type == JointType::kFixed) field.fail("a fixed joint cannot be in a group");
    if (joint.mimic) {
      field.fail("a mimic joint follows '" + model_.joints()[joint.mimic->joint].name +
                 "': list that joint instead");
    }
    return joint.q_index;
  }

  void readSensor(const Field& entry) {
    const MapReader map(entry, {"type", "link"});
    Sensor sensor;
    sensor.name = entry.key;
    const Field& type = map.required("type");
    sensor.type = readString(type);
    if (sensor.type != "force_torque") type.fail("unknown sensor type (known: force_torque)");
    sensor.link = readLink(map.required("link"));
    out_.sensors().push_back(std::move(sensor));
  }

  void readCollision(const Field& field) {
    const MapReader map(field, {"disabled_pairs"});
    const Field* pairs = map.find("disabled_pairs");
    if (!pairs) return;
    for (const auto& pair : yaml_io::readList(*pairs, "a list of [link, link] pairs",
                                              [&](const Field& f) { return readPair(f); })) {
      out_.disabledPairs().push_back(pair);
    }
  }

  /// `sim: {gains: {JOINT: kp}}`: each an active joint, each kp a positive finite number.
  void readSim(const Field& field) {
    const MapReader map(field, {"gains"});
    const Field* gains = map.find("gains");
    if (!gains) return;
    for (const Entry& entry : namedEntries(*gains)) {
      const auto joint = model_.findJoint(entry.value.key);
      if (!joint || model_.joints()[static_cast<std::size_t>(*joint)].q_index < 0) {
        entry.value.fail("not an active joint of the URDF");
      }
      const double kp = yaml_io::readNumber(entry.value);
      if (!(kp > 0 && std::isfinite(kp))) entry.value.fail("a gain must be a positive number");
      out_.simGains()[entry.value.key] = kp;
    }
  }

  std::pair<LinkId, LinkId> readPair(const Field& field) const {
    yaml_io::requireSequence(field, "[link, link]");
    if (field.value.size() != 2) field.fail("expected [link, link]");
    const LinkId a = readLink(field.element(0));
    const LinkId b = readLink(field.element(1));
    if (a == b) field.fail("a link paired with itself");
    return {a, b};
  }

  void readStart(const Field& field) {
    std::vector<GroupValues> groups;
    for (const Entry& entry : namedEntries(field)) {
      groups.push_back({entry.value.key, yaml_io::readNumbers(entry.value), entry.value.where()});
    }
    out_.start() = model_.configurationFromGroups(groups, model_.startConfiguration());
  }

  const yaml_io::Document& document_;
  const LoadOptions& options_;
  std::map<std::string, fs::path> packages_;
  std::set<std::string> names_;
  RobotModel model_;
  RobotModelBuilder out_{model_};
};

}  // namespace

RobotModel readSetup(const fs::path& setup, const LoadOptions& options) {
  const yaml_io::Document document = yaml_io::parseFile(setup, "robot setup file");
  return SetupReader(document, options).read();
}

}  // namespace stratagem::robot
