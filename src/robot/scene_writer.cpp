#include "stratagem/robot/scene.h"
#include "stratagem/yaml_io/yaml_writer.h"

namespace stratagem::robot {

namespace {

/// Writes `key: ` (the value comes next).
void key(YAML::Emitter& out, const std::string& name) { out << YAML::Key << name << YAML::Value; }

void emitShape(YAML::Emitter& out, const CollisionShape& shape) {
  const Eigen::Vector3d& size = shape.size;
  out << YAML::Flow << YAML::BeginMap;
  switch (shape.kind) {
    case CollisionShape::Kind::kBox:
      key(out, "box");
      yaml_io::emitNumbers(out, {size.x(), size.y(), size.z()});
      break;
    case CollisionShape::Kind::kSphere:
      key(out, "sphere");
      out << YAML::BeginMap << YAML::Key << "radius" << YAML::Value;
      yaml_io::emitNumber(out, size.x());
      out << YAML::EndMap;
      break;
    case CollisionShape::Kind::kCylinder:
      key(out, "cylinder");
      out << YAML::BeginMap << YAML::Key << "radius" << YAML::Value;
      yaml_io::emitNumber(out, size.x());
      out << YAML::Key << "length" << YAML::Value;
      yaml_io::emitNumber(out, size.y());
      out << YAML::EndMap;
      break;
    case CollisionShape::Kind::kMesh:
      throw UsageError("emitScene: a scene object cannot have a mesh shape");
  }
  out << YAML::EndMap;
}

/// Writes `name: pose` unless the transform is the identity.
void emitTransform(YAML::Emitter& out, const std::string& name,
                   const Eigen::Isometry3d& transform) {
  if (transform.matrix() == Eigen::Matrix4d::Identity()) return;
  key(out, name);
  yaml_io::emitPose(out, Pose::fromIsometry(transform));
}

void emitObject(YAML::Emitter& out, const SceneObject& object) {
  key(out, object.name);
  out << YAML::BeginMap;
  emitTransform(out, "pose", object.pose);
  key(out, "shape");
  emitShape(out, object.shape);
  if (!object.features.empty()) {
    key(out, "features");
    out << YAML::BeginMap;
    for (const auto& [name, frame] : object.features) {
      key(out, name);
      yaml_io::emitPose(out, Pose::fromIsometry(frame));
    }
    out << YAML::EndMap;
  }
  if (object.held_by) {
    key(out, "held_by");
    out << *object.held_by;
    emitTransform(out, "grasp", object.grasp);
  }
  out << YAML::EndMap;
}

}  // namespace

void emitScene(YAML::Emitter& out, const Scene& scene) {
  out << YAML::BeginMap;
  if (!scene.objects.empty()) {
    key(out, "objects");
    out << YAML::BeginMap;
    for (const SceneObject& object : scene.objects) emitObject(out, object);
    out << YAML::EndMap;
  }
  if (!scene.start_deg.empty()) {
    key(out, "start_deg");
    out << YAML::BeginMap;
    for (const GroupValues& group : scene.start_deg) {
      key(out, group.group);
      yaml_io::emitNumbers(out, group.values);
    }
    out << YAML::EndMap;
  }
  out << YAML::EndMap;
}

}  // namespace stratagem::robot
