#include "stratagem/robot/scene.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "stratagem/yaml_io/yaml_reader.h"

namespace stratagem::robot {

namespace {

using yaml_io::Field;
using yaml_io::MapReader;

// ---- reading ----------------------------------------------------------------------------

/// A key of a mapping whose keys are names (objects, features, groups), with its value.
struct NamedField {
  Field key;    ///< the key itself (for messages about the name)
  Field value;  ///< the value under it
};

/// The entries of a mapping from names to values; names are plain, non-empty and unique.
std::vector<NamedField> readNamedMap(const Field& field, const std::string& what) {
  if (!field.value.IsMap()) field.fail("expected a mapping of " + what + " names");
  std::vector<NamedField> entries;
  std::set<std::string> names;
  for (auto it = field.value.begin(); it != field.value.end(); ++it) {
    const bool named = it->first.IsScalar() && !it->first.Scalar().empty();
    const std::string name = named ? it->first.Scalar() : field.key;
    const Field key{field.document, name, it->first, it->first.Mark()};
    if (!named) key.fail("expected a " + what + " name");
    if (!names.insert(name).second) key.fail("duplicate " + what + " name");
    entries.push_back({key, Field{field.document, name, it->second, it->first.Mark()}});
  }
  return entries;
}

/// A name usable in "OBJECT.FEATURE" frame names; `what` is "an object" or "a feature".
void requireNoDot(const Field& key, const std::string& what) {
  if (key.value.Scalar().find('.') != std::string::npos) {
    key.fail(what + " name may not contain '.' (it separates object and feature)");
  }
}

/// A positive size within the workspace bound (kWorkspaceBoundMetres, 1000 m).
double readSize(const Field& field, const std::string& what) {
  const double v = yaml_io::readNumber(field);
  if (!(v > 0) || !std::isfinite(v)) field.fail(what + " must be positive and finite");
  if (v > kWorkspaceBoundMetres) {
    field.fail(what + " beyond the workspace bound (at most 1000 m)");
  }
  return v;
}

CollisionShape readBox(const Field& field) {
  const std::vector<double> extents = yaml_io::readNumbers(field);
  if (extents.size() != 3) field.fail("a box needs 3 extents [x, y, z]");
  CollisionShape shape;
  shape.kind = CollisionShape::Kind::kBox;
  for (int i = 0; i < 3; ++i) shape.size[i] = readSize(field.element(i), "a box extent");
  return shape;
}

CollisionShape readSphere(const Field& field) {
  const MapReader map(field, {"radius"});
  CollisionShape shape;
  shape.kind = CollisionShape::Kind::kSphere;
  shape.size.x() = readSize(map.required("radius"), "a radius");
  return shape;
}

CollisionShape readCylinder(const Field& field) {
  const MapReader map(field, {"radius", "length"});
  CollisionShape shape;
  shape.kind = CollisionShape::Kind::kCylinder;
  shape.size.x() = readSize(map.required("radius"), "a radius");
  shape.size.y() = readSize(map.required("length"), "a length");
  return shape;
}

CollisionShape readShape(const Field& field) {
  if (!field.value.IsMap() || field.value.size() != 1) {
    field.fail(
        "a shape is one of {box: [x, y, z]}, {sphere: {radius}}, {cylinder: {radius, length}}");
  }
  const auto entry = field.value.begin();
  const Field kind{field.document, entry->first.Scalar(), entry->second, entry->first.Mark()};
  if (kind.key == "box") return readBox(kind);
  if (kind.key == "sphere") return readSphere(kind);
  if (kind.key == "cylinder") return readCylinder(kind);
  throw InputError(Field{field.document, "", entry->first, entry->first.Mark()}.where(),
                   "unknown shape (box, sphere, cylinder)", kind.key, kind.text());
}

std::map<std::string, Eigen::Isometry3d> readFeatures(const Field& field) {
  std::map<std::string, Eigen::Isometry3d> features;
  for (const NamedField& entry : readNamedMap(field, "feature")) {
    requireNoDot(entry.key, "a feature");
    features[entry.value.key] = yaml_io::readPose(entry.value).toIsometry();
  }
  return features;
}

SceneObject readObject(const NamedField& entry) {
  requireNoDot(entry.key, "an object");
  if (entry.value.key == "world") entry.key.fail("'world' is reserved for the world frame");
  const MapReader map(entry.value, {"pose", "shape", "features", "held_by", "grasp"});
  SceneObject object;
  object.name = entry.value.key;
  object.where = entry.key.where();
  object.shape = readShape(map.required("shape"));
  if (const Field* pose = map.find("pose")) object.pose = yaml_io::readPose(*pose).toIsometry();
  if (const Field* features = map.find("features")) object.features = readFeatures(*features);
  if (const Field* held_by = map.find("held_by")) {
    object.held_by = yaml_io::readString(*held_by);
    object.held_by_where = held_by->where();
  }
  if (const Field* grasp = map.find("grasp")) {
    if (!object.held_by) grasp->fail("grasp without held_by (only a held object has a grasp)");
    object.grasp = yaml_io::readPose(*grasp).toIsometry();
  }
  return object;
}

std::vector<GroupValues> readStart(const Field& field) {
  std::vector<GroupValues> start;
  for (const NamedField& entry : readNamedMap(field, "group")) {
    const std::vector<double> values = yaml_io::readNumbers(entry.value);
    for (std::size_t i = 0; i < values.size(); ++i) {
      if (!std::isfinite(values[i])) entry.value.element(i).fail("expected a finite value");
    }
    start.push_back({entry.value.key, values, entry.value.where()});
  }
  return start;
}

// ---- validation against a robot ---------------------------------------------------------

std::string listNames(const std::vector<std::string>& names) {
  std::string text;
  for (const std::string& name : names) text += (text.empty() ? "" : ", ") + name;
  return text.empty() ? "none" : text;
}

template <class Named>
std::vector<std::string> namesOf(const std::vector<Named>& items) {
  std::vector<std::string> names;
  for (const Named& item : items) names.push_back(item.name);
  return names;
}

void validateObject(const SceneObject& object, const RobotModel& robot) {
  const bool clashes = robot.findLink(object.name) || robot.findManipulator(object.name) ||
                       robot.findHand(object.name) || robot.findSensor(object.name);
  if (clashes) {
    throw InputError(
        object.where,
        "object name is also a link, manipulator, hand or sensor of robot '" + robot.name() + "'",
        object.name);
  }
  if (object.held_by && !robot.findManipulator(*object.held_by)) {
    throw InputError(object.held_by_where,
                     "held_by names no manipulator of robot '" + robot.name() + "' (" +
                         listNames(namesOf(robot.manipulators())) + ")",
                     "held_by", *object.held_by);
  }
}

}  // namespace

const SceneObject* Scene::findObject(std::string_view name) const {
  const auto it = std::find_if(objects.begin(), objects.end(),
                               [&](const SceneObject& o) { return o.name == name; });
  return it == objects.end() ? nullptr : &*it;
}

Scene loadScene(const std::filesystem::path& file) {
  const yaml_io::Document document = yaml_io::parseFile(file, "scene file");
  return readScene(Field::root(document));
}

Scene readScene(const yaml_io::Field& field) {
  const MapReader map(field, {"objects", "start_deg"});
  Scene scene;
  scene.file = field.document->file;
  if (const Field* objects = map.find("objects")) {
    for (const NamedField& entry : readNamedMap(*objects, "object")) {
      scene.objects.push_back(readObject(entry));
    }
  }
  if (const Field* start = map.find("start_deg")) scene.start_deg = readStart(*start);
  return scene;
}

void validateScene(const Scene& scene, const RobotModel& robot) {
  for (const SceneObject& object : scene.objects) validateObject(object, robot);
  startConfiguration(robot, scene);
}

Eigen::VectorXd startConfiguration(const RobotModel& robot, const Scene& scene) {
  return robot.configurationFromGroups(scene.start_deg, robot.startConfiguration());
}

void changeHeight(robot::SceneObject& object, double dz) {
  robot::CollisionShape& shape = object.shape;
  double* height = nullptr;
  if (shape.kind == robot::CollisionShape::Kind::kBox) height = &shape.size.z();
  if (shape.kind == robot::CollisionShape::Kind::kCylinder) height = &shape.size.y();
  if (height == nullptr || !(*height + dz > 0)) {
    throw UsageError("changeHeight: " + object.name +
                     " is no box or cylinder taller than the change");
  }
  const double scale = (*height + dz) / *height;
  *height += dz;
  object.pose.translation() += object.pose.rotation().col(2) * (dz / 2);  // the bottom stays
  for (auto& [name, feature] : object.features) feature.translation().z() *= scale;
}

}  // namespace stratagem::robot
