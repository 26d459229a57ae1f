#include "stratagem/learning/demonstration.h"

#include <algorithm>
#include <cmath>

#include "channel_layout.h"
#include "csv_table.h"
#include "gap_filling.h"
#include "stratagem/core/pose.h"
#include "stratagem/yaml_io/yaml_reader.h"
#include "stratagem/yaml_io/yaml_writer.h"

namespace stratagem::learning {

namespace {

namespace fs = std::filesystem;
using detail::ChannelLayout;
using detail::CsvTable;
using yaml_io::Field;
using yaml_io::MapReader;

// ---- the YAML -----------------------------------------------------------------------------

/// A declared sensor: the fields of its name and of its frame (for messages).
struct SensorEntry {
  Field name;   ///< the key (F<n>)
  Field frame;  ///< the `frame` value
};

/// What the YAML says, with the fields that later checks against the CSV point at.
struct Metadata {
  robot::Scene scene;                ///< inline or loaded
  fs::path scene_file;               ///< empty for an inline scene
  std::vector<SensorEntry> sensors;  ///< in file order
  std::optional<Field> keyframes;    ///< the `keyframes` field, if given
};

void readSceneField(const Field& field, Metadata& meta) {
  if (field.value.IsMap()) {
    meta.scene = robot::readScene(field);
    return;
  }
  if (!field.value.IsScalar()) field.fail("expected a scene file path or an inline scene");
  meta.scene_file = yaml_io::readPath(field);
  if (!yaml_io::isRegularFile(meta.scene_file)) field.fail("scene file not found");
  meta.scene = robot::loadScene(meta.scene_file);
}

SensorEntry readSensor(const Field& name, const Field& body) {
  if (!name.value.IsScalar() || !detail::isNumbered(name.value.Scalar(), 'F')) {
    name.fail("a sensor name is F<n>");
  }
  const MapReader map(body, {"frame"});
  const Field& frame = map.required("frame");
  yaml_io::readString(frame);
  return {name, frame};
}

std::vector<SensorEntry> readSensors(const Field& field) {
  if (!field.value.IsMap()) field.fail("expected a mapping of sensor names");
  std::vector<SensorEntry> sensors;
  for (auto it = field.value.begin(); it != field.value.end(); ++it) {
    const std::string key = it->first.IsScalar() ? it->first.Scalar() : field.key;
    const Field name{field.document, key, it->first, it->first.Mark()};
    const Field body{field.document, key, it->second, it->first.Mark()};
    if (std::any_of(sensors.begin(), sensors.end(),
                    [&](const SensorEntry& s) { return s.name.key == key; })) {
      name.fail("duplicate sensor");
    }
    sensors.push_back(readSensor(name, body));
  }
  return sensors;
}

Metadata readMetadata(const yaml_io::Document& document) {
  const MapReader map(Field::root(document), {"scene", "sensors", "keyframes"});
  Metadata meta;
  readSceneField(map.required("scene"), meta);
  if (const Field* sensors = map.find("sensors")) meta.sensors = readSensors(*sensors);
  if (const Field* keyframes = map.find("keyframes")) meta.keyframes = *keyframes;
  return meta;
}

// ---- checks of the YAML against the CSV ---------------------------------------------------

bool hasPose(const ChannelLayout& layout, const std::string& entity) {
  return std::any_of(layout.poses.begin(), layout.poses.end(),
                     [&](const detail::PoseColumns& p) { return p.entity == entity; });
}

/// Whether `frame` names world, a scene object or feature, or a recorded pose.
bool isKnownFrame(const std::string& frame, const robot::Scene& scene,
                  const ChannelLayout& layout) {
  if (frame == "world" || scene.findObject(frame) || hasPose(layout, frame)) return true;
  const std::size_t dot = frame.find('.');
  if (dot == std::string::npos) return false;
  const robot::SceneObject* object = scene.findObject(frame.substr(0, dot));
  return object && object->features.count(frame.substr(dot + 1));
}

void checkSensors(const Metadata& meta, const ChannelLayout& layout) {
  for (const SensorEntry& sensor : meta.sensors) {
    const std::string& name = sensor.name.key;
    if (std::none_of(layout.forces.begin(), layout.forces.end(),
                     [&](const detail::ForceColumns& f) { return f.sensor == name; })) {
      sensor.name.fail("declared sensor without force channels (" + name + ".fx, .fy, .fz)");
    }
    if (!isKnownFrame(sensor.frame.value.Scalar(), meta.scene, layout)) {
      sensor.frame.fail(
          "unknown frame (world, a scene object or feature, or an entity with a recorded pose)");
    }
  }
}

void checkHeldObjects(const robot::Scene& scene, const ChannelLayout& layout) {
  for (const robot::SceneObject& object : scene.objects) {
    if (!object.held_by || hasPose(layout, object.name) || hasPose(layout, *object.held_by)) {
      continue;
    }
    throw InputError(object.where,
                     "held object without a recorded pose: the CSV has pose channels of neither "
                     "it nor its holder " +
                         *object.held_by,
                     object.name);
  }
}

std::set<std::string> sensorNames(const Metadata& meta) {
  std::set<std::string> names;
  for (const SensorEntry& sensor : meta.sensors) names.insert(sensor.name.key);
  return names;
}

std::vector<double> readKeyframes(const Field& field, const std::vector<double>& times) {
  const std::vector<double> keyframes = yaml_io::readNumbers(field);
  for (std::size_t i = 0; i < keyframes.size(); ++i) {
    const Field element = field.element(i);
    if (keyframes[i] < times.front() || keyframes[i] > times.back()) {
      element.fail("keyframe outside the recording [" + yaml_io::numberText(times.front()) + ", " +
                   yaml_io::numberText(times.back()) + "] s");
    }
    if (i > 0 && keyframes[i] <= keyframes[i - 1]) element.fail("keyframes must increase");
  }
  return keyframes;
}

// ---- the series ---------------------------------------------------------------------------

/// The filled samples of the channels, [channel][row].
std::vector<std::vector<double>> filledColumns(const CsvTable& table,
                                               const std::vector<std::size_t>& channels,
                                               std::vector<FilledGap>& gaps) {
  std::vector<std::vector<double>> columns;
  for (const std::size_t c : channels) columns.push_back(detail::fillScalars(table, c, gaps));
  return columns;
}

/// Row r of the columns.
Eigen::VectorXd rowOf(const std::vector<std::vector<double>>& columns, std::size_t r) {
  Eigen::VectorXd row(static_cast<Eigen::Index>(columns.size()));
  for (std::size_t c = 0; c < columns.size(); ++c) {
    row[static_cast<Eigen::Index>(c)] = columns[c][r];
  }
  return row;
}

/// Throws InputError at the first recorded position of `pose` beyond the workspace bound.
void requireBoundedPositions(const CsvTable& table, const detail::PoseColumns& pose) {
  for (const std::size_t c : pose.position) {
    for (std::size_t r = 0; r < table.times.size(); ++r) {
      const std::optional<double>& v = table.values[c][r];
      if (v && !(std::abs(*v) <= kWorkspaceBoundMetres)) {
        throw InputError(table.atRow(r),
                         "position beyond the workspace bound (at most 1000 m from the origin "
                         "per axis)",
                         table.channels[c], yaml_io::numberText(*v));
      }
    }
  }
}

std::vector<PoseSample> poseSeries(const CsvTable& table, const detail::PoseColumns& pose,
                                   std::vector<FilledGap>& gaps) {
  requireBoundedPositions(table, pose);
  const auto& p = pose.position;
  const auto positions = filledColumns(table, {p.begin(), p.end()}, gaps);
  const auto orientations = detail::fillQuaternions(table, pose.quaternion, pose.entity, gaps);
  std::vector<PoseSample> series;
  for (std::size_t r = 0; r < table.times.size(); ++r) {
    series.push_back({rowOf(positions, r), orientations[r]});
  }
  return series;
}

template <class Vector>
std::vector<Vector> vectorSeries(const CsvTable& table, const std::vector<std::size_t>& channels,
                                 std::vector<FilledGap>& gaps) {
  const auto columns = filledColumns(table, channels, gaps);
  std::vector<Vector> series;
  for (std::size_t r = 0; r < table.times.size(); ++r) series.emplace_back(rowOf(columns, r));
  return series;
}

Demonstration seriesOf(const CsvTable& table, const ChannelLayout& layout) {
  Demonstration demo;
  demo.times = table.times;
  for (const detail::PoseColumns& pose : layout.poses) {
    demo.poses[pose.entity] = poseSeries(table, pose, demo.gaps);
  }
  for (const detail::JointColumns& hand : layout.hands) {
    demo.joints[hand.hand] = vectorSeries<Eigen::VectorXd>(table, hand.columns, demo.gaps);
  }
  for (const detail::ForceColumns& sensor : layout.forces) {
    const auto& f = sensor.force;
    demo.forces[sensor.sensor] =
        vectorSeries<Eigen::Vector3d>(table, {f.begin(), f.end()}, demo.gaps);
  }
  return demo;
}

}  // namespace

Demonstration loadDemonstration(const std::filesystem::path& csv, std::uintmax_t max_csv_bytes) {
  const CsvTable table = detail::readCsvTable(csv, max_csv_bytes);
  const fs::path yaml = fs::path(csv).replace_extension(".yaml");
  if (!yaml_io::isRegularFile(yaml)) {
    throw InputError({csv.string()}, "no demonstration YAML beside the CSV (same stem)", "",
                     yaml.string());
  }
  const yaml_io::Document document = yaml_io::parseFile(yaml, "demonstration file");
  const Metadata meta = readMetadata(document);
  const ChannelLayout layout = detail::layoutChannels(table, meta.scene, sensorNames(meta));
  checkSensors(meta, layout);
  checkHeldObjects(meta.scene, layout);
  Demonstration demo = seriesOf(table, layout);
  demo.name = csv.stem().string();
  demo.source = csv;
  demo.scene = meta.scene;
  demo.scene_file = meta.scene_file;
  for (const SensorEntry& s : meta.sensors) demo.sensor_frames[s.name.key] = s.frame.value.Scalar();
  if (meta.keyframes) demo.keyframes = readKeyframes(*meta.keyframes, demo.times);
  return demo;
}

}  // namespace stratagem::learning
