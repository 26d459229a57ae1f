#include "stratagem/viewer/view_data.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "stratagem/core/error.h"
#include "stratagem/robot/frames.h"
#include "stratagem/robot/kinematics.h"
#include "stratagem/viewer/page.h"

namespace stratagem::viewer {
namespace {

using Json = nlohmann::json;

constexpr double kPoseUnit = 1e-6;    ///< poses are written to the micrometre
constexpr double kJointUnit = 1e-8;   ///< joint values to 10 nanoradians
constexpr double kMarginUnit = 1e-7;  ///< margins to a tenth of a micrometre (microradian)

double rounded(double v, double unit) { return std::round(v / unit) * unit; }

Json poseJson(const Eigen::Isometry3d& pose) {
  const Eigen::Quaterniond q(pose.rotation());
  const Eigen::Vector3d t = pose.translation();
  Json json = Json::array();
  for (const double v : {t.x(), t.y(), t.z(), q.w(), q.x(), q.y(), q.z()})
    json.push_back(rounded(v, kPoseUnit));
  return json;
}

Json bound(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

Json interval(const Interval<double>& i) { return Json::array({bound(i.lo), bound(i.hi)}); }

/// The values, or the one value when all are equal (something that stands still).
Json perSample(Json values) {
  const bool constant =
      std::all_of(values.begin(), values.end(), [&](const Json& v) { return v == values[0]; });
  return constant && !values.empty() ? Json::array({values[0]}) : values;
}

Eigen::Isometry3d interpolated(const Eigen::Isometry3d& a, const Eigen::Isometry3d& b, double s) {
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = (1 - s) * a.translation() + s * b.translation();
  pose.linear() = Eigen::Quaterniond(a.rotation())
                      .slerp(s, Eigen::Quaterniond(b.rotation()))
                      .toRotationMatrix();
  return pose;
}

/// The display samples: a uniform grid, the node times, and the motion's own points unless they
/// are more than the grid's (then the grid cuts the corners between them by less than a step).
std::vector<double> displayTimes(const validation::Trajectory& motion, double rate_hz) {
  std::vector<double> times;
  const double t0 = motion.points.front().t, t1 = motion.points.back().t;
  const auto steps = static_cast<long>(std::ceil((t1 - t0) * rate_hz));
  for (long i = 0; i <= steps; ++i) times.push_back(std::min(t1, t0 + i / rate_hz));
  if (motion.points.size() <= times.size()) {
    for (const auto& point : motion.points) times.push_back(point.t);
  }
  for (const auto& [id, t] : motion.node_times) {
    if (t >= t0 && t <= t1) times.push_back(t);
  }
  std::sort(times.begin(), times.end());
  times.erase(
      std::unique(times.begin(), times.end(), [](double a, double b) { return b - a < 1e-9; }),
      times.end());
  return times;
}

/// The motion's state at any time: q by interpolation, the kinematics, every object's pose and
/// every named frame's pose.
class MotionSampler {
 public:
  MotionSampler(const ViewContext& context, const validation::Trajectory& motion,
                const std::map<std::string, Eigen::Vector3d>& offsets)
      : context_(context), motion_(motion), offsets_(offsets), data_(context.robot) {
    for (const auto& point : motion.points) {
      for (const auto& [name, pose] : point.objects) recorded_[name].emplace_back(point.t, pose);
    }
  }

  /// Moves to time t (clamped into the motion).
  void moveTo(double t) {
    t_ = t;
    q_ = motion_.at(t);
    robot::forwardKinematics(context_.robot, data_, q_);
  }

  /// The configuration at the current time.
  const Eigen::VectorXd& q() const { return q_; }
  /// The robot's kinematics at the current time.
  const robot::RobotData& data() const { return data_; }

  /// The world pose of a scene object now: as recorded, else moving with its holder, else where
  /// the scene (moved by the world's offset) has it.
  Eigen::Isometry3d objectPose(const robot::SceneObject& object) const {
    if (const auto it = recorded_.find(object.name);
        it != recorded_.end() && t_ >= it->second.front().first) {
      return recordedPose(it->second);
    }
    if (object.held_by) return robot::framePose(data_, robot::objectFrame(context_.robot, object));
    Eigen::Isometry3d pose = object.pose;
    if (const auto it = offsets_.find(object.name); it != offsets_.end())
      pose.translation() += it->second;
    return pose;
  }

  /// The world pose of a named frame now: world, an object, OBJECT.FEATURE, or a robot frame.
  /// UsageError for a name that is none of these (the strategy was resolved before).
  Eigen::Isometry3d framePose(const std::string& name) {
    if (name == "world") return Eigen::Isometry3d::Identity();
    const std::size_t dot = name.find('.');
    if (const auto* object = context_.scene.findObject(name.substr(0, dot))) {
      const Eigen::Isometry3d pose = objectPose(*object);
      return dot == std::string::npos ? pose : pose * object->features.at(name.substr(dot + 1));
    }
    auto [it, added] = frames_.try_emplace(name);
    if (added) it->second = robot::findFrame(context_.robot, context_.scene, name);
    if (!it->second) throw UsageError("no frame named '" + name + "'");
    return robot::framePose(data_, *it->second);
  }

 private:
  using Series = std::vector<std::pair<double, Eigen::Isometry3d>>;

  Eigen::Isometry3d recordedPose(const Series& series) const {
    if (t_ >= series.back().first) return series.back().second;
    const auto next = std::upper_bound(series.begin(), series.end(), t_,
                                       [](double t, const auto& entry) { return t < entry.first; });
    const auto& [ta, a] = *(next - 1);
    const auto& [tb, b] = *next;
    return interpolated(a, b, (t_ - ta) / (tb - ta));
  }

  const ViewContext& context_;
  const validation::Trajectory& motion_;
  const std::map<std::string, Eigen::Vector3d>& offsets_;
  robot::RobotData data_;
  std::map<std::string, Series> recorded_;
  std::map<std::string, std::optional<robot::FrameRef>> frames_;
  double t_ = 0;
  Eigen::VectorXd q_;
};

/// A constraint the page draws, and where it applies.
struct DrawnRegion {
  const strategy::DomainConstraint* constraint;
  std::string where, from, to;
  double start, end;
  const validation::ConstraintMargin* margin;  ///< its margins, or null
  long first = -1, last = -1;                  ///< the display samples of its span
  Json poses = Json::array(), anchors = Json::array(), holds = Json::array();

  /// Whether it applies at time t.
  bool activeAt(double t) const { return t >= start - 1e-9 && t <= end + 1e-9; }
};

/// Whether the page can draw the region of `c`: a position region, or a cone over an axis.
bool drawable(const strategy::DomainConstraint& c) {
  const bool axis = c.quantity == Quantity::kAxisX || c.quantity == Quantity::kAxisY ||
                    c.quantity == Quantity::kAxisZ;
  return c.quantity == Quantity::kPosition ||
         (axis && c.region.type == strategy::RegionType::kCone);
}

Json regionParameters(const strategy::Region& region) {
  switch (region.type) {
    case strategy::RegionType::kBox: {
      Json min = Json::array(), max = Json::array();
      for (const double v : region.min) min.push_back(bound(v));
      for (const double v : region.max) max.push_back(bound(v));
      return {{"min", min}, {"max", max}};
    }
    case strategy::RegionType::kSphere:
      return {{"radius", interval(region.radius)}};
    case strategy::RegionType::kCylinder:
      return {{"radius", interval(region.radius)}, {"z", interval(region.z)}};
    case strategy::RegionType::kCone:
      return {{"half_angle", Json::array({region.half_angle_deg.lo * kPi / 180,
                                          region.half_angle_deg.hi * kPi / 180})},
              {"z", interval(region.z)}};
  }
  return {};
}

/// The margin at time t of a series (its nearest sample), nullopt outside its samples.
std::optional<double> marginAt(const validation::ConstraintMargin& margin, double t) {
  if (margin.times.empty() || t < margin.times.front() - 1e-9 || t > margin.times.back() + 1e-9)
    return std::nullopt;
  auto it = std::lower_bound(margin.times.begin(), margin.times.end(), t);
  if (it == margin.times.end() || (it != margin.times.begin() && t - *(it - 1) < *it - t)) --it;
  return margin.values[it - margin.times.begin()];
}

/// Every drawable constraint of the graph's arcs and nodes whose node times the motion has.
std::vector<DrawnRegion> drawnRegions(const strategy::StrategyGraph& graph,
                                      const std::map<std::string, double>& node_times,
                                      const validation::ValidationReport& report) {
  std::map<std::pair<std::string, std::string>, const validation::ConstraintMargin*> margins;
  for (const auto& m : report.margins) margins[{m.where, m.what}] = &m;
  std::vector<DrawnRegion> regions;
  const auto add = [&](const strategy::DomainConstraint& c, const std::string& where,
                       const std::string& from, const std::string& to) {
    const auto start = node_times.find(from), end = node_times.find(to);
    if (!drawable(c) || start == node_times.end() || end == node_times.end()) return;
    const auto margin = margins.find({where, strategy::toShortString(c)});
    regions.push_back({&c, where, from, to, start->second, end->second,
                       margin == margins.end() ? nullptr : margin->second});
  };
  for (const strategy::Arc& arc : graph.arcs) {
    for (const auto& c : arc.constraints) add(c, strategy::nameOf(arc), arc.from, arc.to);
  }
  for (const strategy::Node& node : graph.nodes) {
    for (const auto& c : node.constraints) add(c, strategy::nameOf(node), node.id, node.id);
  }
  return regions;
}

/// Adds region r's pose, anchor and hold flag at display sample `index`, the sampler's time t.
void sampleRegion(DrawnRegion& r, MotionSampler& sampler, long index, double t,
                  double hold_tolerance) {
  if (!r.activeAt(t)) return;
  if (r.first < 0) r.first = index;
  r.last = index;
  const strategy::DomainConstraint& c = *r.constraint;
  r.poses.push_back(poseJson(sampler.framePose(c.region.frame) * c.region.offset.toIsometry()));
  if (c.quantity != Quantity::kPosition) {
    r.anchors.push_back(poseJson(sampler.framePose(c.object)).get<std::vector<double>>());
    r.anchors.back().erase(r.anchors.back().begin() + 3, r.anchors.back().end());
  }
  const std::optional<double> margin = r.margin ? marginAt(*r.margin, t) : std::nullopt;
  r.holds.push_back(margin ? Json(*margin >= -hold_tolerance) : Json(nullptr));
}

Json regionJson(DrawnRegion& r) {
  const strategy::DomainConstraint& c = *r.constraint;
  return {{"where", r.where},
          {"from", r.from},
          {"to", r.to},
          {"start", r.start},
          {"end", r.end},
          {"object", c.object},
          {"quantity", std::string(toString(c.quantity))},
          {"what", strategy::toShortString(c)},
          {"shape", std::string(strategy::toString(c.region.type))},
          {"params", regionParameters(c.region)},
          {"direction", c.quantity != Quantity::kPosition},
          {"samples", Json::array({r.first, r.last})},
          {"poses", perSample(std::move(r.poses))},
          {"anchors", perSample(std::move(r.anchors))},
          {"holds", std::move(r.holds)}};
}

Json marginsJson(const validation::ValidationReport& report,
                 const std::vector<DrawnRegion>& regions) {
  Json margins = Json::array();
  for (const auto& m : report.margins) {
    Json values = Json::array();
    for (const double v : m.values) values.push_back(rounded(v, kMarginUnit));
    const auto drawn = std::find_if(regions.begin(), regions.end(),
                                    [&](const DrawnRegion& r) { return r.margin == &m; });
    margins.push_back(
        {{"where", m.where},
         {"what", m.what},
         {"times", m.times},
         {"values", std::move(values)},
         {"region", drawn == regions.end() ? Json(nullptr) : Json(drawn - regions.begin())}});
  }
  return margins;
}

Json nodesAndArcs(const strategy::StrategyGraph& graph,
                  const std::map<std::string, double>& node_times, Json& arcs) {
  Json nodes = Json::array();
  std::vector<std::pair<double, std::string>> reached;
  for (const auto& node : graph.nodes) {
    if (const auto it = node_times.find(node.id); it != node_times.end())
      reached.emplace_back(it->second, node.id);
  }
  std::stable_sort(reached.begin(), reached.end(),
                   [](const auto& a, const auto& b) { return a.first < b.first; });
  for (const auto& [t, id] : reached) nodes.push_back({{"id", id}, {"time", t}});
  arcs = Json::array();
  for (const strategy::Arc& arc : graph.arcs) {
    const auto from = node_times.find(arc.from), to = node_times.find(arc.to);
    if (from == node_times.end() || to == node_times.end()) continue;
    arcs.push_back({{"from", arc.from},
                    {"to", arc.to},
                    {"start", from->second},
                    {"end", to->second},
                    {"label", arc.from + " -> " + arc.to}});
  }
  return nodes;
}

/// The document both kinds share.
Json motionView(const ViewContext& context, const validation::Trajectory& motion,
                const std::map<std::string, Eigen::Vector3d>& offsets,
                const validation::ValidationReport& report, const ViewOptions& options) {
  checkViewOptions(options);
  MotionSampler sampler(context, motion, offsets);
  std::vector<DrawnRegion> regions = drawnRegions(context.graph, motion.node_times, report);
  Json objects = objectShapes(context.scene);
  std::vector<Json> object_poses(context.scene.objects.size(), Json::array());
  const std::vector<double> times = displayTimes(motion, options.rate_hz);
  Json q = Json::array();
  for (std::size_t k = 0; k < times.size(); ++k) {
    sampler.moveTo(times[k]);
    Json values = Json::array();
    for (const double v : sampler.q()) values.push_back(rounded(v, kJointUnit));
    q.push_back(std::move(values));
    for (std::size_t i = 0; i < context.scene.objects.size(); ++i)
      object_poses[i].push_back(poseJson(sampler.objectPose(context.scene.objects[i])));
    for (DrawnRegion& r : regions)
      sampleRegion(r, sampler, static_cast<long>(k), times[k], options.hold_tolerance);
  }
  for (std::size_t i = 0; i < objects.size(); ++i)
    objects[i]["poses"] = perSample(std::move(object_poses[i]));
  Json arcs;
  Json nodes = nodesAndArcs(context.graph, motion.node_times, arcs);
  std::erase_if(regions, [](const DrawnRegion& r) { return r.first < 0; });  // never active
  Json margins = marginsJson(report, regions);
  Json regions_json = Json::array();
  for (DrawnRegion& r : regions) regions_json.push_back(regionJson(r));
  return {{"format", "stratagem.view/1"},
          {"title", context.title},
          {"strategy", context.graph.name},
          {"robot", robotAssets(context.robot)},
          {"times", times},
          {"q", std::move(q)},
          {"objects", std::move(objects)},
          {"nodes", std::move(nodes)},
          {"arcs", std::move(arcs)},
          {"regions", std::move(regions_json)},
          {"margins", std::move(margins)},
          {"graph_svg", context.graph_svg}};
}

/// Per sensor with force conditions, the thresholds: each bounded axis of a force box.
Json forceThresholds(const strategy::StrategyGraph& graph, const std::string& sensor,
                     std::string& frame) {
  Json thresholds = Json::array();
  for (const strategy::ConditionalArc& arc : graph.conditional_arcs) {
    for (const strategy::DomainConstraint& c : arc.condition) {
      if (c.object != sensor || c.quantity != Quantity::kForce ||
          c.region.type != strategy::RegionType::kBox || c.region.min.size() != 3)
        continue;
      if (thresholds.empty()) frame = c.region.frame;
      if (c.region.frame != frame) continue;  // one frame per plot
      for (int axis = 0; axis < 3; ++axis) {
        const double lo = c.region.min[axis], hi = c.region.max[axis];
        if (std::isfinite(lo) || std::isfinite(hi))
          thresholds.push_back({{"arc", arc.from + " -> " + arc.to},
                                {"axis", axis},
                                {"min", bound(lo)},
                                {"max", bound(hi)}});
      }
    }
  }
  return thresholds;
}

/// The sensed forces and torques per sensor, in the frame of its force conditions (else its own).
Json forcesJson(const ViewContext& context, const ExecutionRecord& record,
                const validation::Trajectory& motion) {
  Json forces = Json::object();
  MotionSampler sampler(context, motion, record.perturbation);
  for (const robot::Sensor& sensor : context.robot.sensors()) {
    std::string frame = sensor.name;
    Json thresholds = forceThresholds(context.graph, sensor.name, frame);
    Json times = Json::array(), force = Json::array(), torque = Json::array();
    for (const RecordedSample& sample : record.samples) {
      const auto reading = sample.sensors.find(sensor.name);
      if (reading == sample.sensors.end()) continue;
      sampler.moveTo(sample.point.t);
      const Eigen::Matrix3d rotation = sampler.framePose(frame).rotation().transpose() *
                                       sampler.framePose(sensor.name).rotation();
      const Eigen::Vector3d f = rotation * reading->second.force,
                            m = rotation * reading->second.torque;
      times.push_back(sample.point.t);
      force.push_back({rounded(f.x(), 1e-4), rounded(f.y(), 1e-4), rounded(f.z(), 1e-4)});
      torque.push_back({rounded(m.x(), 1e-5), rounded(m.y(), 1e-5), rounded(m.z(), 1e-5)});
    }
    if (times.empty()) continue;
    forces[sensor.name] = {{"frame", frame},
                           {"times", std::move(times)},
                           {"force", std::move(force)},
                           {"torque", std::move(torque)},
                           {"thresholds", std::move(thresholds)}};
  }
  return forces;
}

}  // namespace

void checkViewOptions(const ViewOptions& options) {
  if (!(options.rate_hz > 0 && options.rate_hz <= 1000))
    throw UsageError("the display rate must be in (0, 1000] Hz, got " +
                     std::to_string(options.rate_hz));
  if (!(options.hold_tolerance >= 0)) throw UsageError("the hold tolerance must be >= 0");
}

Json planView(const ViewContext& context, const validation::Trajectory& trajectory,
              const validation::ValidationReport& margins, const ViewOptions& options) {
  Json view = motionView(context, trajectory, {}, margins, options);
  view["kind"] = "plan";
  return view;
}

Json executionView(const ViewContext& context, const ExecutionRecord& record,
                   const validation::ValidationReport& margins, const ViewOptions& options) {
  const validation::Trajectory motion = executedTrajectory(record, context.robot.name());
  Json view = motionView(context, motion, record.perturbation, margins, options);
  view["kind"] = "execution";
  view["events"] = record.events;
  view["forces"] = forcesJson(context, record, motion);
  view["outcome"] = {
      {"success", record.success}, {"reached", record.reached}, {"message", record.message}};
  return view;
}

}  // namespace stratagem::viewer
