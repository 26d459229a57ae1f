#include <console_bridge/console.h>
#include <tinyxml.h>
#include <urdf_parser/urdf_parser.h>

#include <algorithm>
#include <cmath>
#include <fstream>
#include <limits>
#include <mutex>
#include <sstream>

#include "robot_model_builder.h"
#include "stratagem/core/pose.h"
#include "stratagem/yaml_io/yaml_reader.h"

namespace stratagem::robot {

namespace {

namespace fs = std::filesystem;

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The largest magnitude of a joint limit, radians or metres (a revolute joint turns a few
/// times at most; a prismatic one stays within the workspace bound).
constexpr double kMaxJointLimit = 1e3;

/// "x y z" of a URDF vector, for messages.
std::string vectorText(const urdf::Vector3& v) {
  std::ostringstream text;
  text << v.x << ' ' << v.y << ' ' << v.z;
  return text.str();
}

bool isBounded(double v, double bound) { return std::abs(v) <= bound; }

/// Throws InputError at `where` unless the origin's position is within the workspace bound and
/// its rotation finite; `owner` names the joint or link in the message.
void requireBoundedOrigin(const urdf::Pose& pose, const SourceLocation& where,
                          const std::string& owner) {
  const urdf::Vector3& p = pose.position;
  if (!isBounded(p.x, kWorkspaceBoundMetres) || !isBounded(p.y, kWorkspaceBoundMetres) ||
      !isBounded(p.z, kWorkspaceBoundMetres)) {
    throw InputError(where, owner + ": origin beyond the workspace bound (at most 1000 m per axis)",
                     "origin xyz", vectorText(p));
  }
  const urdf::Rotation& r = pose.rotation;
  if (!std::isfinite(r.x) || !std::isfinite(r.y) || !std::isfinite(r.z) || !std::isfinite(r.w)) {
    throw InputError(where, owner + ": origin rotation is not finite", "origin rpy");
  }
}

// ---- the URDF text: where its elements stand (urdfdom keeps no line numbers) -------------

/// Positions of the top-level elements of a URDF, read with tinyxml (urdfdom's own parser).
struct UrdfText {
  std::string file;                                               ///< display name
  std::map<std::string, SourceLocation> joints;                   ///< each <joint> element by name
  std::map<std::string, int> joint_rank;                          ///< document order of the joints
  std::map<std::string, SourceLocation> links;                    ///< each <link> element by name
  std::map<std::string, std::vector<SourceLocation>> collisions;  ///< <collision>s of each link

  /// Where joint `name` stands (the file alone when unknown).
  SourceLocation joint(const std::string& name) const { return find(joints, name); }
  /// Where link `name` stands.
  SourceLocation link(const std::string& name) const { return find(links, name); }
  /// Where collision element i of link `name` stands.
  SourceLocation collision(const std::string& name, std::size_t i) const {
    const auto it = collisions.find(name);
    return it != collisions.end() && i < it->second.size() ? it->second[i] : link(name);
  }

 private:
  SourceLocation find(const std::map<std::string, SourceLocation>& in,
                      const std::string& name) const {
    const auto it = in.find(name);
    return it == in.end() ? SourceLocation{file} : it->second;
  }
};

std::string readText(const fs::path& file) {
  std::ifstream in(file);
  if (!in || yaml_io::isDirectory(file)) throw InputError({file.string()}, "cannot read URDF file");
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

SourceLocation at(const std::string& file, const TiXmlElement& element) {
  return {file, element.Row(), element.Column()};
}

UrdfText indexText(const std::string& file, const std::string& text) {
  TiXmlDocument document;
  document.Parse(text.c_str());
  if (document.Error()) {
    throw InputError({file, document.ErrorRow(), document.ErrorCol()},
                     std::string("malformed XML: ") + document.ErrorDesc());
  }
  UrdfText index{file, {}, {}, {}, {}};
  const TiXmlElement* robot = document.RootElement();
  if (!robot) throw InputError({file}, "no XML element in the URDF");
  for (const TiXmlElement* e = robot->FirstChildElement(); e; e = e->NextSiblingElement()) {
    const char* name = e->Attribute("name");
    if (!name) continue;
    if (e->ValueStr() == "joint") {
      index.joints.emplace(name, at(file, *e));
      index.joint_rank.emplace(name, static_cast<int>(index.joint_rank.size()));
    } else if (e->ValueStr() == "link") {
      if (index.links.size() == kMaxUrdfLinks) {
        throw InputError(
            at(file, *e),
            "too many links: a URDF may have at most " + std::to_string(kMaxUrdfLinks) + " links",
            "link", name);
      }
      index.links.emplace(name, at(file, *e));
      auto& shapes = index.collisions[name];
      for (const TiXmlElement* c = e->FirstChildElement("collision"); c;
           c = c->NextSiblingElement("collision")) {
        shapes.push_back(at(file, *c));
      }
    }
  }
  return index;
}

// ---- urdfdom -----------------------------------------------------------------------------

/// Collects the errors urdfdom logs through console_bridge while it lives (instead of
/// printing them); one at a time, since console_bridge's handler is global.
class UrdfdomMessages : public console_bridge::OutputHandler {
 public:
  UrdfdomMessages() : lock_(mutex()) { console_bridge::useOutputHandler(this); }
  ~UrdfdomMessages() override { console_bridge::restorePreviousOutputHandler(); }
  UrdfdomMessages(const UrdfdomMessages&) = delete;
  UrdfdomMessages& operator=(const UrdfdomMessages&) = delete;

  void log(const std::string& text, console_bridge::LogLevel level, const char*, int) override {
    if (level < console_bridge::CONSOLE_BRIDGE_LOG_ERROR) return;
    errors_ += (errors_.empty() ? "" : "; ") + text;
  }
  /// The errors logged so far, joined by "; ".
  const std::string& errors() const { return errors_; }

 private:
  static std::mutex& mutex() {
    static std::mutex m;
    return m;
  }
  std::lock_guard<std::mutex> lock_;
  std::string errors_;
};

urdf::ModelInterfaceSharedPtr parseUrdf(const std::string& file, const std::string& text) {
  UrdfdomMessages messages;
  urdf::ModelInterfaceSharedPtr model;
  try {
    model = urdf::parseURDF(text);
  } catch (const std::exception& e) {  // urdfdom lets some of its parse errors escape
    throw InputError({file}, std::string("urdfdom cannot parse this URDF: ") + e.what());
  }
  if (!model) {
    const std::string why = messages.errors().empty() ? "" : ": " + messages.errors();
    throw InputError({file}, "urdfdom cannot parse this URDF" + why);
  }
  return model;
}

Eigen::Isometry3d toIsometry(const urdf::Pose& pose);

/// A link's URDF inertial.
Inertial toInertial(const urdf::Inertial& in) {
  Inertial out;
  out.mass = in.mass;
  out.origin = toIsometry(in.origin);
  out.inertia << in.ixx, in.ixy, in.ixz, in.ixy, in.iyy, in.iyz, in.ixz, in.iyz, in.izz;
  return out;
}

Eigen::Isometry3d toIsometry(const urdf::Pose& pose) {
  const urdf::Rotation& r = pose.rotation;
  Eigen::Isometry3d transform = Eigen::Isometry3d::Identity();
  transform.linear() = Eigen::Quaterniond(r.w, r.x, r.y, r.z).normalized().toRotationMatrix();
  transform.translation() = Eigen::Vector3d(pose.position.x, pose.position.y, pose.position.z);
  return transform;
}

// ---- meshes ------------------------------------------------------------------------------

/// Resolves mesh file names as LoadOptions describes.
class MeshResolver {
 public:
  MeshResolver(fs::path folder, const std::map<std::string, fs::path>& setup_packages,
               const LoadOptions& options)
      : folder_(std::move(folder)), setup_packages_(setup_packages), options_(options) {}

  /// The existing file `uri` names; throws InputError at `where` when there is none.
  fs::path resolve(const std::string& uri, const SourceLocation& where) const {
    constexpr std::string_view kPackage = "package://";
    constexpr std::string_view kFile = "file://";
    if (uri.starts_with(kPackage)) return resolvePackage(uri, uri.substr(kPackage.size()), where);
    fs::path path(uri.starts_with(kFile) ? uri.substr(kFile.size()) : uri);
    if (path.is_relative()) path = folder_ / path;
    if (!yaml_io::isRegularFile(path)) throw InputError(where, "mesh file not found", "mesh", uri);
    return path.lexically_normal();
  }

 private:
  fs::path resolvePackage(const std::string& uri, const std::string& rest,
                          const SourceLocation& where) const {
    const std::size_t slash = rest.find('/');
    const std::string name = rest.substr(0, slash);
    const std::string tail = slash == std::string::npos ? "" : rest.substr(slash + 1);
    std::vector<fs::path> candidates;
    for (const auto* roots : {&setup_packages_, &options_.packages}) {
      if (const auto it = roots->find(name); it != roots->end()) {
        candidates.push_back(it->second / tail);
      }
    }
    for (const fs::path& folder : options_.package_paths)
      candidates.push_back(folder / name / tail);
    for (const fs::path& candidate : candidates) {
      if (yaml_io::isRegularFile(candidate)) return candidate.lexically_normal();
    }
    throw InputError(where,
                     "mesh not found: give package '" + name +
                         "' in the setup's packages or in LoadOptions::packages/package_paths",
                     "mesh", uri);
  }

  fs::path folder_;
  const std::map<std::string, fs::path>& setup_packages_;
  const LoadOptions& options_;
};

/// Throws InputError at `where` unless `size` (key `key` of the geometry) is positive and within
/// the workspace bound.
void requireSize(double size, const std::string& key, const SourceLocation& where,
                 const std::string& link) {
  if (!(size > 0) || size > kWorkspaceBoundMetres) {
    std::ostringstream value;
    value << size;
    throw InputError(where,
                     "link '" + link + "': collision " + key +
                         " must be positive and at most the workspace bound (1000 m)",
                     key, value.str());
  }
}

CollisionShape toShape(const urdf::Collision& collision, const MeshResolver& meshes,
                       const SourceLocation& where, const std::string& link) {
  CollisionShape shape;
  requireBoundedOrigin(collision.origin, where, "link '" + link + "' collision");
  shape.origin = toIsometry(collision.origin);
  if (!collision.geometry)
    throw InputError(where, "link '" + link + "': collision without geometry");
  const urdf::Geometry& geometry = *collision.geometry;
  switch (geometry.type) {
    case urdf::Geometry::BOX: {
      const auto& dim = static_cast<const urdf::Box&>(geometry).dim;
      for (const double d : {dim.x, dim.y, dim.z}) requireSize(d, "box size", where, link);
      shape.kind = CollisionShape::Kind::kBox;
      shape.size = {dim.x, dim.y, dim.z};
      break;
    }
    case urdf::Geometry::SPHERE:
      requireSize(static_cast<const urdf::Sphere&>(geometry).radius, "radius", where, link);
      shape.kind = CollisionShape::Kind::kSphere;
      shape.size = {static_cast<const urdf::Sphere&>(geometry).radius, 0, 0};
      break;
    case urdf::Geometry::CYLINDER: {
      const auto& cylinder = static_cast<const urdf::Cylinder&>(geometry);
      requireSize(cylinder.radius, "radius", where, link);
      requireSize(cylinder.length, "length", where, link);
      shape.kind = CollisionShape::Kind::kCylinder;
      shape.size = {cylinder.radius, cylinder.length, 0};
      break;
    }
    case urdf::Geometry::MESH: {
      const auto& mesh = static_cast<const urdf::Mesh&>(geometry);
      const urdf::Vector3& scale = mesh.scale;
      for (const double f : {scale.x, scale.y, scale.z}) {
        if (!(f != 0) || !isBounded(f, kWorkspaceBoundMetres)) {
          throw InputError(where,
                           "link '" + link + "': mesh scale must be non-zero and within +-1000",
                           "scale", vectorText(scale));
        }
      }
      shape.kind = CollisionShape::Kind::kMesh;
      shape.mesh = meshes.resolve(mesh.filename, where);
      shape.mesh_scale = {scale.x, scale.y, scale.z};
      break;
    }
  }
  return shape;
}

// ---- the tree ----------------------------------------------------------------------------

/// Builds links and joints depth first from the root, children in document order of their
/// joints, so every joint j moves link j + 1 and parents come before children.
class TreeReader {
 public:
  TreeReader(const urdf::ModelInterface& urdf, const UrdfText& text, const MeshResolver& meshes,
             RobotModelBuilder& out)
      : urdf_(urdf), text_(text), meshes_(meshes), out_(out) {}

  /// Records the file a visual's mesh resolves to (none when it resolves to no file: visuals
  /// are for drawing only).
  void addVisualMesh(const urdf::Visual& visual) {
    if (!visual.geometry || visual.geometry->type != urdf::Geometry::MESH) return;
    const std::string& uri = static_cast<const urdf::Mesh&>(*visual.geometry).filename;
    try {
      out_.visualMeshFiles()[uri] = meshes_.resolve(uri, {});
    } catch (const InputError&) {  // left out of visualMeshFiles(): nothing is drawn
    }
  }

  /// Reads the tree from the root, then resolves mimic joints and numbers the active ones.
  void read() {
    addLink(*urdf_.getRoot(), -1);
    resolveMimics();
    numberActiveJoints();
  }

 private:
  /// Adds the link and everything below it, depth first, children in the file's order of their
  /// joints (without recursion: a chain of a thousand links must not exhaust the stack).
  void addLink(const urdf::Link& root, JointId root_joint) {
    struct Pending {
      urdf::JointSharedPtr joint;  ///< the joint into the link to add
      LinkId parent;               ///< the joint's parent link
    };
    std::vector<Pending> stack;
    const auto add = [&](const urdf::Link& link, JointId parent_joint) {
      const LinkId id = static_cast<LinkId>(out_.links().size());
      Link& added = out_.links().emplace_back();
      added.name = link.name;
      added.parent_joint = parent_joint;
      if (link.inertial) added.inertial = toInertial(*link.inertial);
      for (std::size_t i = 0; i < link.collision_array.size(); ++i) {
        added.collisions.push_back(
            toShape(*link.collision_array[i], meshes_, text_.collision(link.name, i), link.name));
      }
      for (const urdf::VisualSharedPtr& visual : link.visual_array) addVisualMesh(*visual);
      std::vector<urdf::JointSharedPtr> children = link.child_joints;
      std::sort(children.begin(), children.end(),
                [&](const auto& a, const auto& b) { return rank(a->name) < rank(b->name); });
      for (auto child = children.rbegin(); child != children.rend(); ++child) {
        stack.push_back({*child, id});
      }
    };
    add(root, root_joint);
    while (!stack.empty()) {
      const Pending next = stack.back();
      stack.pop_back();
      const JointId joint_id = static_cast<JointId>(out_.joints().size());
      out_.joints().push_back(toJoint(*next.joint, next.parent));
      add(*urdf_.getLink(next.joint->child_link_name), joint_id);
    }
  }

  int rank(const std::string& joint) const {
    const auto it = text_.joint_rank.find(joint);
    return it == text_.joint_rank.end() ? std::numeric_limits<int>::max() : it->second;
  }

  [[noreturn]] void fail(const urdf::Joint& joint, const std::string& problem) const {
    throw InputError(text_.joint(joint.name), problem, "joint", joint.name);
  }

  Joint toJoint(const urdf::Joint& in, LinkId parent) const {
    Joint joint;
    joint.name = in.name;
    joint.parent = parent;
    joint.child = static_cast<LinkId>(out_.links().size());
    requireBoundedOrigin(in.parent_to_joint_origin_transform, text_.joint(in.name),
                         "joint '" + in.name + "'");
    joint.origin = toIsometry(in.parent_to_joint_origin_transform);
    joint.type = toType(in);
    if (joint.type == JointType::kFixed) return joint;
    joint.axis = {in.axis.x, in.axis.y, in.axis.z};
    if (!std::isfinite(joint.axis.norm())) {
      fail(in, "joint axis must be finite, of finite length (" + vectorText(in.axis) + ")");
    }
    if (joint.axis.norm() < 1e-12) fail(in, "zero joint axis");
    joint.axis.normalize();
    readLimits(in, joint);
    return joint;
  }

  JointType toType(const urdf::Joint& joint) const {
    switch (joint.type) {
      case urdf::Joint::REVOLUTE:
        return JointType::kRevolute;
      case urdf::Joint::CONTINUOUS:
        return JointType::kContinuous;
      case urdf::Joint::PRISMATIC:
        return JointType::kPrismatic;
      case urdf::Joint::FIXED:
        return JointType::kFixed;
      case urdf::Joint::FLOATING:
        fail(joint, "floating joints are not supported (the root link stays at the world origin)");
      case urdf::Joint::PLANAR:
        fail(joint, "planar joints are not supported");
      default:
        fail(joint, "unknown joint type");
    }
  }

  void readLimits(const urdf::Joint& in, Joint& joint) const {
    const urdf::JointLimits* limits = in.limits.get();
    joint.velocity = limits && limits->velocity > 0 ? limits->velocity : kInf;
    if (joint.type == JointType::kContinuous) {
      joint.lower = -kInf;
      joint.upper = kInf;
      return;
    }
    if (!limits) fail(in, "a revolute or prismatic joint needs <limit>");
    if (!isBounded(limits->lower, kMaxJointLimit) || !isBounded(limits->upper, kMaxJointLimit)) {
      std::ostringstream text;
      text << "limits [" << limits->lower << ", " << limits->upper
           << "] must be finite and within +-1000 (rad or m)";
      fail(in, text.str());
    }
    if (limits->lower > limits->upper) fail(in, "lower limit exceeds upper limit");
    joint.lower = limits->lower;
    joint.upper = limits->upper;
  }

  /// Points every mimic joint at the active joint it finally follows (mimics of mimics are
  /// composed).
  void resolveMimics() {
    std::vector<Joint>& joints = out_.joints();
    std::map<std::string, JointId> by_name;
    for (std::size_t j = 0; j < joints.size(); ++j) {
      by_name.emplace(joints[j].name, static_cast<JointId>(j));
    }
    std::vector<std::optional<Joint::Mimic>> direct(joints.size());
    for (JointId j = 0; j < static_cast<JointId>(joints.size()); ++j) {
      direct[j] = directMimic(j, by_name);
    }
    for (std::size_t j = 0; j < joints.size(); ++j) {
      if (direct[j]) joints[j].mimic = composeMimic(static_cast<JointId>(j), direct);
    }
  }

  std::optional<Joint::Mimic> directMimic(JointId j,
                                          const std::map<std::string, JointId>& by_name) const {
    const Joint& joint = out_.joints()[j];
    const urdf::Joint& in = *urdf_.joints_.at(joint.name);
    if (!in.mimic) return std::nullopt;
    if (joint.type == JointType::kFixed) fail(in, "a fixed joint cannot mimic another joint");
    const auto target = by_name.find(in.mimic->joint_name);
    if (target == by_name.end()) fail(in, "mimics unknown joint '" + in.mimic->joint_name + "'");
    if (out_.joints()[target->second].type == JointType::kFixed) {
      fail(in, "mimics fixed joint '" + in.mimic->joint_name + "'");
    }
    if (!std::isfinite(in.mimic->multiplier) || !std::isfinite(in.mimic->offset)) {
      fail(in, "mimic multiplier and offset must be finite");
    }
    return Joint::Mimic{target->second, in.mimic->multiplier, in.mimic->offset};
  }

  Joint::Mimic composeMimic(JointId j, const std::vector<std::optional<Joint::Mimic>>& direct) {
    Joint::Mimic mimic = *direct[j];
    for (std::size_t steps = 0; direct[mimic.joint]; ++steps) {
      if (steps > direct.size()) fail(*urdf_.joints_.at(out_.joints()[j].name), "mimic cycle");
      const Joint::Mimic& next = *direct[mimic.joint];
      mimic = {next.joint, mimic.multiplier * next.multiplier,
               mimic.multiplier * next.offset + mimic.offset};
    }
    return mimic;
  }

  void numberActiveJoints() {
    for (std::size_t j = 0; j < out_.joints().size(); ++j) {
      Joint& joint = out_.joints()[j];
      if (joint.type == JointType::kFixed || joint.mimic) continue;
      joint.q_index = static_cast<int>(out_.activeJoints().size());
      out_.activeJoints().push_back(static_cast<JointId>(j));
    }
  }

  const urdf::ModelInterface& urdf_;
  const UrdfText& text_;
  const MeshResolver& meshes_;
  RobotModelBuilder& out_;
};

// ---- adjacency ---------------------------------------------------------------------------

/// The top link of the rigid body `link` belongs to (climbing fixed joints).
LinkId rigidRoot(const RobotModel& model, LinkId link) {
  for (JointId j = model.links()[link].parent_joint;
       j >= 0 && model.joints()[j].type == JointType::kFixed;
       j = model.links()[link].parent_joint) {
    link = model.joints()[j].parent;
  }
  return link;
}

/// Pairs of links never checked against each other: each link with its parent, and with
/// every ancestor up to the nearest one that has collision geometry; all links of one rigid
/// body (joined by fixed joints).
std::vector<std::pair<LinkId, LinkId>> adjacentPairs(const RobotModel& model) {
  std::vector<std::pair<LinkId, LinkId>> pairs;
  const auto& links = model.links();
  std::vector<LinkId> roots(links.size());  // rigidRoot of every link, once (parents first)
  for (LinkId link = 0; link < static_cast<LinkId>(links.size()); ++link) {
    roots[link] = rigidRoot(model, link);
  }
  for (LinkId link = 1; link < static_cast<LinkId>(links.size()); ++link) {
    for (JointId j = links[link].parent_joint; j >= 0;) {
      const LinkId ancestor = model.joints()[j].parent;
      pairs.emplace_back(ancestor, link);
      if (!links[ancestor].collisions.empty()) break;
      j = links[ancestor].parent_joint;
    }
    const LinkId root = roots[link];
    for (LinkId other = root; other < link; ++other) {
      if (roots[other] == root) pairs.emplace_back(other, link);
    }
  }
  return pairs;
}

}  // namespace

void RobotModelBuilder::finish() {
  const int dof = static_cast<int>(model_.active_joints_.size());
  model_.lower_.resize(dof);
  model_.upper_.resize(dof);
  model_.velocity_.resize(dof);
  for (int i = 0; i < dof; ++i) {
    const Joint& joint = model_.joints_[model_.active_joints_[i]];
    model_.lower_[i] = joint.lower;
    model_.upper_[i] = joint.upper;
    model_.velocity_[i] = joint.velocity;
  }
  auto& pairs = model_.disabled_pairs_;
  for (auto& [a, b] : pairs) {
    if (a > b) std::swap(a, b);
  }
  std::sort(pairs.begin(), pairs.end());
  pairs.erase(std::unique(pairs.begin(), pairs.end()), pairs.end());
}

RobotModel readUrdfModel(const fs::path& urdf, const std::map<std::string, fs::path>& packages,
                         const LoadOptions& options) {
  const std::string file = urdf.string();
  std::error_code error;
  if (const auto bytes = fs::file_size(urdf, error); !error && bytes > kMaxUrdfBytes) {
    throw InputError({file}, "URDF file too large: " + std::to_string(bytes) + " bytes, at most " +
                                 std::to_string(kMaxUrdfBytes) + " (64 MiB) are read");
  }
  const std::string text = readText(urdf);
  const UrdfText index = indexText(file, text);
  const urdf::ModelInterfaceSharedPtr parsed = parseUrdf(file, text);
  RobotModel model;
  RobotModelBuilder out(model);
  out.name() = parsed->getName();
  out.urdfFile() = urdf;
  const MeshResolver meshes(urdf.parent_path(), packages, options);
  TreeReader(*parsed, index, meshes, out).read();
  out.disabledPairs() = adjacentPairs(model);
  out.finish();
  out.start() = Eigen::VectorXd::Zero(model.dof())
                    .cwiseMax(model.lowerLimits())
                    .cwiseMin(model.upperLimits());
  return model;
}

}  // namespace stratagem::robot
