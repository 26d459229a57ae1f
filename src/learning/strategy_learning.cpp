#include "stratagem/learning/strategy_learning.h"

#include "stratagem/constraints/constrained_object.h"

#include <fmt/format.h>
#include <algorithm>
#include <cmath>
#include <map>
#include <nlohmann/json.hpp>
#include <optional>
#include <tuple>

#include "demo_measures.h"
#include "stratagem/core/error.h"
#include "stratagem/core/pose.h"
#include "stratagem/learning/grasp_learning.h"
#include "stratagem/learning/learning_metrics.h"
#include "stratagem/learning/region_fit.h"
#include "stratagem/learning/region_growth.h"
#include "stratagem/learning/smoothing.h"

namespace stratagem::learning {
namespace {

using strategy::RegionType;

/// Most values a reference fit (V_all) takes from the whole demonstrations: every k-th sample
/// beyond it (the reference is a normaliser, its exact size matters little).
constexpr std::size_t kMaxReferenceValues = 600;
/// Most values a candidate is screened on (every k-th sample of the segment beyond it); the
/// kept ones are fitted again to every value.
constexpr std::size_t kMaxScreenValues = 300;
/// Two axes of one body whose directions differ less than this are one direction.
constexpr double kSameDirectionCos = 0.996;  // 5 degrees: each entity has its own noise
/// Keyframes may miss the demonstration's ends by this much, seconds.
constexpr double kEndTolerance = 1e-6;

/// Samples first..last (inclusive) of each demonstration.
using SampleRanges = std::vector<std::pair<std::size_t, std::size_t>>;

/// What a reference frame is to rank: the world; a feature or a moving body (the frames a task
/// is about: preferred, it transfers); a fixed object without a feature named (an obstacle: a
/// new scene need not have it, so it must fit clearly better than the world).
enum class FrameKind { kWorld, kNamed, kObstacle };

/// A candidate constraint: what, in which frame, with which region type.
struct Candidate {
  CandidateObject object;
  std::string frame;
  RegionType type = RegionType::kBox;
  std::string body;        ///< the rigid body carrying the object
  std::string frame_body;  ///< the rigid body carrying the frame ("world" for the world)
  FrameKind frame_kind = FrameKind::kWorld;  ///< how rank treats the frame
};

/// A fitted, informative candidate.
struct Scored {
  const Candidate* candidate = nullptr;
  FittedRegion fit;
  double workspace_ratio = 0;
  double sweep_ratio = 0;
  double distance = 0;  ///< positions: the values' mean distance from the frame's origin, m
  double growth = 0;    ///< the largest bound's growth (units of the quantity, degrees for cones)
  bool held_throughout = false;  ///< orientations: the body keeps it over the whole demonstrations
};

/// What every arc and node fit shares: the demonstrations, the candidates, the references.
struct Learner {
  const std::vector<Demonstration>& demos;
  const LearningOptions& options;
  const Termination& termination;
  std::vector<Candidate> candidates;
  double workspace_volume = 0;
  std::map<std::tuple<std::string, Quantity, std::string, RegionType>, double> references;
  std::map<std::pair<std::string, std::string>, bool> held;  ///< isHeldThroughout per entity, frame
};

/// The learner's still thresholds.
StillThresholds stillOf(const LearningOptions& options) {
  return {options.still_distance, options.still_angle_deg};
}

/// The rigid body of a pose entity, fixed objects being the world's.
std::string bodyOf(const Demonstration& demo, std::string_view entity,
                   const LearningOptions& options) {
  return isFixedObject(demo, entity, stillOf(options)) ? "world" : rigidBodyOf(demo, entity);
}

/// Whether a hand TCP holds a scene object (whose own values then say the same and transfer to
/// other grasps).
bool holdsAnObject(const Demonstration& demo, const std::string& entity) {
  return std::any_of(demo.scene.objects.begin(), demo.scene.objects.end(),
                     [&](const robot::SceneObject& o) { return o.held_by == entity; });
}

/// Whether `entity` turns like an earlier frame of the same body (its rotation relative to it
/// is the identity within 1e-9): such frames give the same regions.
bool turnsLike(const Demonstration& demo, const std::string& entity,
               const std::vector<std::string>& frames) {
  const Eigen::Matrix3d rotation = framePose(demo, entity, 0).linear();
  return std::any_of(frames.begin(), frames.end(), [&](const std::string& frame) {
    return rigidBodyOf(demo, frame) == rigidBodyOf(demo, entity) &&
           (framePose(demo, frame, 0).linear().transpose() * rotation - Eigen::Matrix3d::Identity())
                   .norm() < 1e-9;
  });
}

/// Every scene object and feature, moving or standing still, and every free hand TCP that moves
/// (a hand that only waits turns a frame's axes anywhere and says nothing), as a reference
/// frame (of the scene objects and features only those of LearningOptions::target_frames, when
/// given):
/// per rigid body its object's features (name order), then the object, each
/// only when it is turned unlike the ones before (a feature offset only in position gives the
/// same regions as its object); a TCP that holds an object is left to the object's frames.
/// World last, for the tie-breaking of the file comment.
std::vector<std::string> referenceFrames(const Demonstration& demo,
                                         const LearningOptions& options) {
  std::vector<std::string> frames;
  const auto take = [&](const std::string& entity) {
    if (!turnsLike(demo, entity, frames)) frames.push_back(entity);
  };
  const std::vector<std::string>& target = options.target_frames;
  const auto takeListed = [&](const std::string& entity) {
    // Not one the scene it will be planned in lacks.
    if (target.empty() || std::find(target.begin(), target.end(), entity) != target.end())
      take(entity);
  };
  for (const robot::SceneObject& object : demo.scene.objects) {
    for (const auto& [feature, offset] : object.features) takeListed(object.name + "." + feature);
    takeListed(object.name);
  }
  for (const std::string& entity : poseEntities(demo)) {
    const bool hand = !demo.scene.findObject(entity.substr(0, entity.find('.')));
    if (hand && !holdsAnObject(demo, entity) && !staysPut(demo, entity, stillOf(options)))
      take(entity);
  }
  frames.push_back("world");
  return frames;
}

/// Whether the entity's pose in `frame` changes over some demonstration.
bool varies(const std::vector<Demonstration>& demos, const std::string& entity,
            const std::string& frame, const LearningOptions& options) {
  return std::any_of(demos.begin(), demos.end(), [&](const Demonstration& demo) {
    const auto [distance, angle] = drift(demo, entity, frame, {0, demo.times.size() - 1});
    return distance > options.still_distance || angle > options.still_angle_deg;
  });
}

std::vector<RegionType> typesOf(Quantity quantity, const LearningOptions& options) {
  using enum RegionType;
  if (quantity == Quantity::kJoints) return {kBox};
  if (constraints::axisOf(quantity)) return {kCone};
  if (quantity == Quantity::kOrientation) return {kBox};
  if (quantity == Quantity::kPosition && !options.position_cones) return {kBox, kSphere, kCylinder};
  return {kBox, kSphere, kCylinder, kCone};
}

/// Whether a candidate is fitted at nodes: no velocities (a node is an instant), and positions
/// not as cones (through one point per demonstration a solid cone fits a sliver).
bool fitsNodes(const Candidate& c) {
  if (c.object.quantity == Quantity::kVelocity) return false;
  return c.object.quantity != Quantity::kPosition || c.type != RegionType::kCone;
}

FrameKind frameKind(const Demonstration& demo, const std::string& frame,
                    const LearningOptions& options) {
  if (frame == "world") return FrameKind::kWorld;
  const bool obstacle =
      frame.find('.') == std::string::npos && isFixedObject(demo, frame, stillOf(options));
  return obstacle ? FrameKind::kObstacle : FrameKind::kNamed;
}

void addCandidates(std::vector<Candidate>& out, const CandidateObject& object,
                   const std::string& frame, const std::string& body, const std::string& frame_body,
                   const Demonstration& demo, const LearningOptions& options) {
  const FrameKind kind = frameKind(demo, frame, options);
  for (const RegionType type : typesOf(object.quantity, options)) {
    out.push_back({object, frame, type, body, frame_body, kind});
  }
}

/// Every candidate of the file comment, frames outer (world last), then objects.
std::vector<Candidate> allCandidates(const std::vector<Demonstration>& demos,
                                     const LearningOptions& options) {
  const Demonstration& demo = demos.front();
  std::vector<Candidate> out;
  constexpr Quantity kPoseQuantities[] = {Quantity::kPosition,    Quantity::kAxisZ,
                                          Quantity::kAxisX,       Quantity::kAxisY,
                                          Quantity::kOrientation, Quantity::kVelocity};
  for (const std::string& frame : referenceFrames(demo, options)) {
    const std::string frame_body = rigidBodyOf(demo, frame);
    for (const std::string& entity : poseEntities(demo)) {
      const std::string body = bodyOf(demo, entity, options);
      if (body == "world" || body == frame_body || holdsAnObject(demo, entity) ||
          !varies(demos, entity, frame, options)) {
        continue;
      }
      for (const Quantity quantity : kPoseQuantities) {
        if (quantity == Quantity::kVelocity && !options.velocity) continue;
        addCandidates(out, {entity, quantity}, frame, body, frame_body, demo, options);
      }
    }
    for (const auto& [sensor, readings] : demo.forces) {
      addCandidates(out, {sensor, Quantity::kForce}, frame, sensor, frame_body, demo, options);
    }
  }
  for (const auto& [hand, values] : demo.joints) {
    addCandidates(out, {hand, Quantity::kJoints}, "world", hand, "world", demo, options);
  }
  return out;
}

/// The samples of the whole of each demonstration, at most kMaxReferenceValues in all.
std::vector<Eigen::VectorXd> wholeValues(const std::vector<Demonstration>& demos,
                                         const Candidate& c, const LearningOptions& options) {
  std::size_t total = 0;
  for (const Demonstration& demo : demos) total += demo.times.size();
  const std::size_t stride = std::max<std::size_t>(1, total / kMaxReferenceValues);
  std::vector<Eigen::VectorXd> values;
  for (const Demonstration& demo : demos) {
    const auto all =
        constrainedValues(demo, c.object, c.frame, 0, demo.times.size() - 1, options.values);
    for (std::size_t i = 0; i < all.size(); i += stride) values.push_back(all[i]);
  }
  return values;
}

std::vector<Eigen::VectorXd> rangeValues(const std::vector<Demonstration>& demos,
                                         const Candidate& c, const SampleRanges& ranges,
                                         const LearningOptions& options) {
  std::vector<Eigen::VectorXd> values;
  for (std::size_t d = 0; d < demos.size(); ++d) {
    const auto part = constrainedValues(demos[d], c.object, c.frame, ranges[d].first,
                                        ranges[d].second, options.values);
    values.insert(values.end(), part.begin(), part.end());
  }
  return values;
}

/// The fit's options: node or arc padding (at nodes at least min_node_size when one
/// demonstration gives one point: several spread, and their growth sizes the region); at nodes
/// the frame's own axes but for axis cones; no inner
/// bounds on positions (few demonstrations in a few places would make a ring of them), inner
/// bounds on directions (a tilt is a ring), at nodes only about the frame's z axis.
RegionFitOptions fitOptions(const Learner& learner, Quantity quantity, bool node) {
  const LearningOptions& options = learner.options;
  const bool one_point = node && learner.demos.size() < 2;
  RegionFitOptions fit;
  if (quantity == Quantity::kPosition) fit.min_inner_fraction = 1.0;
  fit.inner_off_axis = !node;  // one direction per demonstration: three lie on a circle
  fit.padding = one_point ? std::max(options.padding, options.min_node_size) : options.padding;
  fit.angle_padding_deg = one_point
                              ? std::max(options.angle_padding_deg, options.min_node_angle_deg)
                              : options.angle_padding_deg;
  // A node has one value per demonstration: a box or cylinder turned to fit a handful of points
  // finds a sliver (five points nearly in a plane), so it keeps its frame's own axes. A cap
  // about a few directions is round, and keeps its fitted axis (a tilted bottle's).
  if (node && !constraints::axisOf(quantity)) fit.axis_aligned_slack = infinityOf<double>();
  fit.seed = options.seed;
  return fit;
}

/// V_all of a candidate, fitted once.
double referenceVolume(Learner& learner, const Candidate& c) {
  const auto key = std::make_tuple(c.object.object, c.object.quantity, c.frame, c.type);
  if (const auto found = learner.references.find(key); found != learner.references.end()) {
    return found->second;
  }
  const auto values = wholeValues(learner.demos, c, learner.options);
  const double volume =
      fitRegion(c.type, c.object.quantity, std::span<const Eigen::VectorXd>(values),
                fitOptions(learner, c.object.quantity, false), learner.termination)
          .volume;
  learner.references.emplace(key, volume);
  return volume;
}

bool isDirectionCone(const Candidate& c) {
  return c.type == RegionType::kCone && c.object.quantity != Quantity::kPosition;
}

/// Whether the candidate constrains a rotation: a direction cone or an orientation box.
bool isRotational(const Candidate& c) {
  return isDirectionCone(c) || c.object.quantity == Quantity::kOrientation;
}

/// The volume of every orientation, rad^3: roll and yaw over 2 pi, pitch over pi.
constexpr double kOrientationVolume = 4 * kPi * kPi * kPi;

/// V / W of an orientation box taken per two of its three dimensions, as a direction cone's
/// (V / W)^(2/3), so that a box and a cone of one body compare alike; other ratios as they are.
double comparableRatio(const Candidate& c, double workspace_ratio) {
  return c.object.quantity == Quantity::kOrientation ? std::pow(workspace_ratio, 2.0 / 3.0)
                                                     : workspace_ratio;
}

/// W of the file comment.
double workspaceVolume(Learner& learner, const Candidate& c) {
  if (c.object.quantity == Quantity::kPosition) return learner.workspace_volume;
  if (isDirectionCone(c)) return 4 * kPi;
  if (c.object.quantity == Quantity::kOrientation) return kOrientationVolume;
  Candidate box = c;
  box.type = RegionType::kBox;
  return referenceVolume(learner, box);
}

/// The box of every pose entity's world positions, grown by the margin.
double recordedWorkspaceVolume(const std::vector<Demonstration>& demos, double margin) {
  Eigen::AlignedBox3d box;
  for (const Demonstration& demo : demos) {
    for (const std::string& entity : poseEntities(demo)) {
      for (std::size_t i = 0; i < demo.times.size(); ++i) {
        box.extend(framePose(demo, entity, i).translation());
      }
    }
  }
  return (box.sizes().array() + 2 * margin).prod();
}

/// The mean norm of the values (0 for none).
double meanNorm(const std::vector<Eigen::VectorXd>& values) {
  double sum = 0;
  for (const Eigen::VectorXd& v : values) sum += v.norm();
  return values.empty() ? 0.0 : sum / static_cast<double>(values.size());
}

/// Whether the candidate's body keeps its orientation over the whole demonstrations within
/// what a direction held throughout may take (every rpy angle over at most twice the half-angle
/// of a cone with V / W = max_invariant_ratio: 23 degrees at 0.01): then its orientation box
/// says what its axis cones say, without their round overreach past the corners of what was
/// shown. A body that turns is left to its axes (a box about a tilted bottle's rpy would forbid
/// the same tilt towards another cup). Fitted once per candidate.
bool isHeldThroughout(Learner& learner, const Candidate& c) {
  const auto key = std::make_pair(c.object.object, c.frame);
  if (const auto found = learner.held.find(key); found != learner.held.end()) return found->second;
  const auto values = wholeValues(learner.demos, c, learner.options);
  const strategy::Region whole =
      fitRegion(c.type, c.object.quantity, std::span<const Eigen::VectorXd>(values),
                fitOptions(learner, c.object.quantity, false), learner.termination)
          .region;
  const double widest_deg =
      2 * radToDeg(std::acos(1 - 2 * std::min(learner.options.max_invariant_ratio, 1.0)));
  bool held = true;
  for (std::size_t k = 0; k < whole.min.size(); ++k)
    held = held && whole.max[k] - whole.min[k] <= widest_deg;
  learner.held.emplace(key, held);
  return held;
}

/// V / W and V / V_all of `s`'s region.
void scoreRatios(Learner& learner, Scored& s) {
  const double reference = referenceVolume(learner, *s.candidate);
  s.workspace_ratio = s.fit.volume / workspaceVolume(learner, *s.candidate);
  s.sweep_ratio = reference > 0 ? s.fit.volume / reference : 1.0;
}

/// The candidate fitted to `values`, with its ratios.
Scored fitted(Learner& learner, const Candidate& c, const std::vector<Eigen::VectorXd>& values,
              bool node) {
  Scored s{&c, fitRegion(c.type, c.object.quantity, std::span<const Eigen::VectorXd>(values),
                         fitOptions(learner, c.object.quantity, node), learner.termination)};
  scoreRatios(learner, s);
  if (c.object.quantity == Quantity::kPosition) s.distance = meanNorm(values);
  if (c.object.quantity == Quantity::kOrientation) s.held_throughout = isHeldThroughout(learner, c);
  return s;
}

/// The criterion of the file comment.
bool isInformative(const Learner& learner, const Scored& s) {
  const LearningOptions& o = learner.options;
  if (!std::isfinite(s.fit.volume) || s.workspace_ratio > o.max_workspace_ratio) return false;
  if (s.candidate->object.quantity == Quantity::kOrientation) return s.held_throughout;
  const bool invariant =
      isDirectionCone(*s.candidate) && s.workspace_ratio <= o.max_invariant_ratio;
  return s.sweep_ratio <= o.max_sweep_ratio || invariant;
}

/// Every k-th value, at most kMaxScreenValues of them, and the last.
std::vector<Eigen::VectorXd> thinned(const std::vector<Eigen::VectorXd>& values) {
  if (values.size() <= kMaxScreenValues) return values;
  const std::size_t stride = (values.size() + kMaxScreenValues - 1) / kMaxScreenValues;
  std::vector<Eigen::VectorXd> out;
  for (std::size_t i = 0; i < values.size(); i += stride) out.push_back(values[i]);
  if ((values.size() - 1) % stride != 0) out.push_back(values.back());
  return out;
}

/// The world direction of an axis candidate at the first sample.
Eigen::Vector3d axisDirection(const Demonstration& demo, const Candidate& c) {
  return framePose(demo, c.object.object, 0).linear().col(*constraints::axisOf(c.object.quantity));
}

/// Whether two kept candidates constrain the same thing (the file comment's keys).
bool sameKey(const Demonstration& demo, const Candidate& a, const Candidate& b) {
  if (a.object.quantity == Quantity::kPosition && b.object.quantity == Quantity::kPosition &&
      a.body == b.frame_body && a.frame_body == b.body) {
    return true;  // the same relative position seen from the other body
  }
  if (a.body != b.body) return false;
  const auto rotation = [](const Candidate& c) {
    return c.object.quantity == Quantity::kOrientation || constraints::axisOf(c.object.quantity);
  };
  const bool orientation =
      a.object.quantity == Quantity::kOrientation || b.object.quantity == Quantity::kOrientation;
  if (orientation) return rotation(a) && rotation(b);  // a box fixes every axis
  if (constraints::axisOf(a.object.quantity) && constraints::axisOf(b.object.quantity)) {
    return std::abs(axisDirection(demo, a).dot(axisDirection(demo, b))) > kSameDirectionCos;
  }
  return a.object.quantity == b.object.quantity;
}

/// An arm's reach, m: an object frame this far from a position is no better than the world.
constexpr double kReach_m = 1.0;

/// The order of kept candidates, smallest first: log(V / W) (an orientation box's per two of its
/// angles, comparableRatio), less log(1.1) for a rotation in
/// the world frame (gravity) and again for axis_z (a cylinder's axis: the one "upright" speaks
/// of), less log(2) for anything else in an object frame (it transfers to other scenes: where
/// the demonstrations cannot tell, as one demonstration cannot, the object frame wins; a
/// FrameKind::kNamed frame: an obstacle's frame instead counts as twice its V / W, so that
/// it wins only when it fits clearly better than the world), less log(1.1) for the position of
/// a feature (the point a task is about, where its region is as small as the centre's: an
/// upright bottle's opening; a cup tilting a little keeps its centre in the tighter place). A
/// position's object-frame preference fades with its distance d from the frame's origin, log(2) -
/// log(1 + d / kReach_m) (never below 0), so that among frames that fit alike the nearest object
/// wins (the cup poured into, not the table under it). A round position region (sphere, cylinder)
/// counts as 10% off V / W against a box: a box reaches out at its corners, where no demonstration
/// went. So one region in two frames of one rotation, or regions a hair of motion apart, go the
/// preferred way.
double rank(const Scored& s) {
  const bool world = s.candidate->frame == "world";
  const double nearness = std::max(0.0, std::log(2.0) - std::log1p(s.distance / kReach_m));
  const FrameKind kind = s.candidate->frame_kind;
  const double object_preference = kind == FrameKind::kNamed      ? nearness
                                   : kind == FrameKind::kObstacle ? -std::log(2.0)
                                                                  : 0.0;
  const double preference =
      isRotational(*s.candidate) ? (world ? std::log(1.1) : 0.0) : object_preference;
  const double upright = s.candidate->object.quantity == Quantity::kAxisZ ? std::log(1.1) : 0.0;
  const bool position = s.candidate->object.quantity == Quantity::kPosition;
  const bool feature_position =
      position && s.candidate->object.object.find('.') != std::string::npos;
  const bool round = position && (s.candidate->type == RegionType::kCylinder ||
                                  s.candidate->type == RegionType::kSphere);
  return std::log(std::max(comparableRatio(*s.candidate, s.workspace_ratio), 1e-300)) - preference -
         upright - (feature_position ? std::log(1.1) : 0.0) - (round ? std::log(1.1) : 0.0);
}

/// The world direction of a cone's axis at the first sample.
Eigen::Vector3d coneAxis(const Demonstration& demo, const Scored& s) {
  const Eigen::Matrix3d frame =
      s.candidate->frame == "world"
          ? Eigen::Matrix3d::Identity()
          : Eigen::Matrix3d(framePose(demo, s.candidate->frame, 0).linear());
  return frame * s.fit.region.offset.toIsometry().linear().col(2);
}

bool isAxisCone(const Scored& s) {
  return constraints::axisOf(s.candidate->object.quantity) &&
         s.candidate->type == RegionType::kCone;
}

/// Whether `s` is a ring on one axis of a body about a direction about which an informative
/// cap holds another of its axes (a bottle kept upright: its x and y axes then ring the
/// vertical too). The cap is what a person names; the rings say it again in another form.
bool ringOfAnUprightBody(const Demonstration& demo, const Scored& s,
                         const std::vector<Scored>& informative) {
  if (!isAxisCone(s) || s.fit.region.half_angle_deg.lo <= 0) return false;
  const Eigen::Vector3d axis = coneAxis(demo, s);
  return std::any_of(informative.begin(), informative.end(), [&](const Scored& cap) {
    return isAxisCone(cap) && cap.candidate->body == s.candidate->body &&
           cap.candidate->object.quantity != s.candidate->object.quantity &&
           cap.fit.region.half_angle_deg.lo <= 0 &&
           std::abs(coneAxis(demo, cap).dot(axis)) > kSameDirectionCos;
  });
}

/// The informative ones, smallest V / W first, one per key, no ring of an upright body, at most
/// max_axes_per_body axes of a body (two fix its rotation), at most `limit`.
std::vector<Scored> keepInformative(const Demonstration& demo, std::vector<Scored> scored,
                                    int limit, int max_axes_per_body) {
  std::stable_sort(scored.begin(), scored.end(),
                   [](const Scored& a, const Scored& b) { return rank(a) < rank(b); });
  std::vector<Scored> kept;
  for (const Scored& s : scored) {
    if (static_cast<int>(kept.size()) >= limit) break;
    if (ringOfAnUprightBody(demo, s, scored)) continue;
    const bool duplicate = std::any_of(kept.begin(), kept.end(), [&](const Scored& k) {
      return sameKey(demo, *k.candidate, *s.candidate);
    });
    const auto axes = std::count_if(kept.begin(), kept.end(), [&](const Scored& k) {
      return k.candidate->body == s.candidate->body &&
             constraints::axisOf(k.candidate->object.quantity);
    });
    const bool axis = constraints::axisOf(s.candidate->object.quantity).has_value();
    if (!duplicate && !(axis && axes >= max_axes_per_body)) kept.push_back(s);
  }
  return kept;
}

strategy::DomainConstraint constraintOf(const Scored& s) {
  strategy::DomainConstraint constraint;
  constraint.object = s.candidate->object.object;
  constraint.quantity = s.candidate->object.quantity;
  constraint.region = s.fit.region;
  constraint.region.frame = s.candidate->frame;
  return constraint;
}

/// Whether a node's region is a change the arc into it makes (the file comment): small enough
/// and holding none of the previous node's values.
bool isChange(const Learner& learner, const Scored& s, const SampleRanges& previous) {
  if (s.candidate->object.quantity == Quantity::kOrientation) return false;  // its axes say it
  if (!std::isfinite(s.fit.volume) || s.workspace_ratio > learner.options.max_change_ratio)
    return false;
  const std::vector<char> holds =
      holdsOn(constraintOf(s), rangeValues(learner.demos, *s.candidate, previous, learner.options));
  return std::none_of(holds.begin(), holds.end(), [](char inside) { return inside != 0; });
}

/// Where learnConstraints fits: an arc's samples, or a node's with the previous node's.
struct Span {
  SampleRanges ranges;                   ///< per demonstration
  std::optional<SampleRanges> previous;  ///< a node's: the previous node's samples
  bool from_start = false;               ///< an arc from the start node
  bool end = false;                      ///< the end node
  /// Object and hand pairs a grasp holds together here: their relation is the grasp's.
  std::vector<std::pair<std::string, std::string>> grasped;
};

/// Whether the candidate relates two bodies a grasp holds together on the span (a block's grip
/// in the hand's frame while it is carried): the attach fixes that relation where the plan
/// grasps, and a region learned for it could only forbid another grasp.
bool relatesGrasped(const Candidate& c, const Span& span) {
  return std::any_of(span.grasped.begin(), span.grasped.end(), [&](const auto& pair) {
    return (c.body == pair.first && c.frame_body == pair.second) ||
           (c.body == pair.second && c.frame_body == pair.first);
  });
}

/// The largest extent of the entity's object, or kHandSize_m for a hand TCP.
double entitySize(const Demonstration& demo, const std::string& entity) {
  const robot::SceneObject* object = demo.scene.findObject(entity.substr(0, entity.find('.')));
  return object ? objectSize(*object) : kHandSize_m;
}

/// The largest extent of a position region, m (infinite for a cone).
double largestExtent(const strategy::Region& r) {
  switch (r.type) {
    case RegionType::kBox: {
      double widest = 0;
      for (std::size_t k = 0; k < r.min.size(); ++k) widest = std::max(widest, r.max[k] - r.min[k]);
      return widest;
    }
    case RegionType::kSphere:
      return 2 * r.radius.hi;
    case RegionType::kCylinder:
      return std::max(2 * r.radius.hi, r.z.hi - r.z.lo);
    case RegionType::kCone:
      return infinityOf<double>();
  }
  return infinityOf<double>();
}

/// Whether a position at the end node is a place the demonstrations agree on: within the
/// object's own size. A demonstration's end is where the person stopped; it is a goal (the cup
/// slid to its target) only when they all stopped there, not when a bottle brought back was
/// left anywhere along half a metre.
bool isAPlace(const Learner& learner, const Scored& s) {
  return s.candidate->object.quantity != Quantity::kPosition ||
         largestExtent(s.fit.region) <=
             entitySize(learner.demos.front(), s.candidate->object.object);
}

/// Whether an arc from the start node takes the candidate: rotations only (directions and
/// orientation boxes). The start is wherever the robot stands; a region that the path from one
/// start passes through (a position or velocity tube) need not hold another start, where it would
/// forbid every plan.
bool fitsFromStart(const Candidate& c) {
  return isRotational(c) && c.object.quantity != Quantity::kVelocity;
}

/// The values of `c` on demonstration d's range.
std::vector<Eigen::VectorXd> demoValues(const Learner& learner, const Candidate& c,
                                        const SampleRanges& ranges, std::size_t d) {
  return constrainedValues(learner.demos[d], c.object, c.frame, ranges[d].first, ranges[d].second,
                           learner.options.values);
}

/// The growth of the kept region `s`, bound by bound: leaveOneOutGrowth of region_growth.h in
/// its frame over the demonstrations' values (at most kMaxScreenValues of each), holding
/// LearningOptions::growth_share of each; one demonstration: the prior at every bound.
std::vector<double> spreadGrowth(const Learner& learner, const Scored& s, const Span& span) {
  const LearningOptions& o = learner.options;
  const strategy::DomainConstraint constraint = constraintOf(s);
  if (learner.demos.size() < 2)
    return std::vector<double>(growingBounds(constraint),
                               isRotational(*s.candidate) ? o.prior_growth_deg : o.prior_growth);
  std::vector<std::vector<Eigen::VectorXd>> values;
  for (std::size_t d = 0; d < learner.demos.size(); ++d)
    values.push_back(thinned(demoValues(learner, *s.candidate, span.ranges, d)));
  return leaveOneOutGrowth(constraint, values, o.growth_share);
}

/// Halvings of a growth tried before a region is left as fitted.
constexpr int kGrowthHalvings = 6;

/// The kept region `s` grown bound by bound by the spread between the demonstrations
/// (spreadGrowth), as far as it stays what kept it: informative, or a node's change. The
/// growth is halved until it does; `s` itself when no growth does.
Scored grown(Learner& learner, const Scored& s, const Span& span) {
  if (!learner.options.grow || growingBounds(constraintOf(s)) == 0) return s;
  std::vector<double> growth = spreadGrowth(learner, s, span);
  if (*std::max_element(growth.begin(), growth.end()) == 0) return s;
  const bool node = span.previous.has_value();
  for (int halving = 0; halving < kGrowthHalvings; ++halving) {
    Scored g = s;
    g.fit.region = inflated(s.fit.region, s.candidate->object.quantity, growth);
    g.fit.volume = regionVolume(constraintOf(g));
    scoreRatios(learner, g);
    g.growth = *std::max_element(growth.begin(), growth.end());
    if (isInformative(learner, g) || (node && isChange(learner, g, *span.previous))) return g;
    for (double& bound : growth) bound /= 2;
  }
  return s;
}

/// Why a fitted candidate was not kept by the criterion alone (empty when it passes it).
std::string refusal(const Learner& learner, const Scored& s) {
  const LearningOptions& o = learner.options;
  if (!std::isfinite(s.fit.volume)) return "unbounded";
  if (s.workspace_ratio > o.max_workspace_ratio)
    return fmt::format("not informative: V/W {:.3g} > {:.3g}", s.workspace_ratio,
                       o.max_workspace_ratio);
  if (s.candidate->object.quantity == Quantity::kOrientation && !s.held_throughout)
    return "not held throughout: the body turns over the demonstrations";
  if (!isInformative(learner, s))
    return fmt::format("not informative: V/V_all {:.3g} > {:.3g}", s.sweep_ratio,
                       o.max_sweep_ratio);
  return {};
}

/// The world-frame alternative of a kept constraint: the best-ranked world candidate of the
/// same object and quantity, and why it was refused. Empty when `kept` is in the world.
std::optional<WorldAlternative> worldAlternative(const Learner& learner, const Scored& kept,
                                                 const std::vector<Scored>& fitted_all) {
  if (kept.candidate->frame == "world") return std::nullopt;
  const Scored* best = nullptr;
  for (const Scored& s : fitted_all)
    if (s.candidate->frame == "world" && s.candidate->object == kept.candidate->object &&
        (!best || rank(s) < rank(*best)))
      best = &s;
  if (!best) return std::nullopt;
  std::string why = refusal(learner, *best);
  if (why.empty())
    why = fmt::format("ranked below {}: V/W {:.3g} against {:.3g}", kept.candidate->frame,
                      best->workspace_ratio, kept.workspace_ratio);
  return WorldAlternative{strategy::toShortString(constraintOf(*best)), best->workspace_ratio,
                          best->sweep_ratio, std::move(why)};
}

/// Learns the constraints of one arc or node; `still` bodies are left to `moving` (an arc's)
/// or to the previous node (a node's: the arc into it held them still).
std::vector<strategy::DomainConstraint> learnConstraints(Learner& learner, const Span& span,
                                                         const std::vector<std::string>& still,
                                                         ArcReport& report) {
  const bool node = span.previous.has_value();
  std::vector<Scored> fitted_all;
  std::vector<Scored> scored;
  for (const Candidate& c : learner.candidates) {
    if ((node && !fitsNodes(c)) || (span.from_start && !fitsFromStart(c))) continue;
    if (std::find(still.begin(), still.end(), c.body) != still.end()) continue;
    if (relatesGrasped(c, span)) continue;
    ++report.candidates;
    Scored s = fitted(learner, c,
                      thinned(rangeValues(learner.demos, c, span.ranges, learner.options)), node);
    const bool kept = isInformative(learner, s) || (node && isChange(learner, s, *span.previous));
    if (kept && (!span.end || isAPlace(learner, s))) scored.push_back(s);
    fitted_all.push_back(std::move(s));
  }
  const int limit = node ? learner.options.max_per_node : learner.options.max_per_arc;
  std::vector<strategy::DomainConstraint> constraints;
  for (const Scored& kept : keepInformative(learner.demos.front(), std::move(scored), limit,
                                            learner.options.max_axes_per_body)) {
    // Screened on a thinned sample; written as fitted to every value, then grown.
    const Scored s = grown(
        learner,
        fitted(learner, *kept.candidate,
               rangeValues(learner.demos, *kept.candidate, span.ranges, learner.options), node),
        span);
    constraints.push_back(constraintOf(s));
    report.constraints.push_back({strategy::toShortString(constraints.back()), s.fit.volume,
                                  s.workspace_ratio, s.sweep_ratio, s.growth,
                                  worldAlternative(learner, kept, fitted_all)});
  }
  report.kept = static_cast<int>(constraints.size());
  return constraints;
}

// ---- keyframes, durations, moving groups ------------------------------------------------------

[[noreturn]] void refuse(const Demonstration& demo, const std::string& problem,
                         const std::string& key, const std::string& value) {
  throw InputError(SourceLocation{demo.name, 0, 0}, problem, key, value);
}

void checkKeyframes(const Demonstration& demo, const std::vector<double>& keyframes,
                    std::size_t count) {
  const std::string text = nlohmann::json(keyframes).dump();
  if (keyframes.size() != count || count < 2) {
    refuse(demo, "every demonstration needs one keyframe per node of the common chain (>= 2)",
           "keyframes", text);
  }
  if (std::abs(keyframes.front() - demo.times.front()) > kEndTolerance ||
      std::abs(keyframes.back() - demo.times.back()) > kEndTolerance) {
    refuse(demo, "the first and last keyframes must be the demonstration's first and last time",
           "keyframes", text);
  }
  for (std::size_t k = 1; k < keyframes.size(); ++k) {
    if (!(keyframes[k] > keyframes[k - 1])) {
      refuse(demo, "keyframes must be strictly increasing", "keyframes", text);
    }
  }
}

/// Samples of segment k (node k to node k + 1) of every demonstration.
SampleRanges segmentRanges(const std::vector<Demonstration>& demos,
                           const std::vector<std::vector<double>>& keyframes, std::size_t k) {
  SampleRanges ranges;
  for (std::size_t d = 0; d < demos.size(); ++d)
    ranges.push_back(segmentOf(demos[d], keyframes[d], k));
  return ranges;
}

/// The sample of node k of every demonstration, as one-sample ranges.
SampleRanges nodeRanges(const std::vector<Demonstration>& demos,
                        const std::vector<std::vector<double>>& keyframes, std::size_t k) {
  SampleRanges ranges;
  for (std::size_t d = 0; d < demos.size(); ++d) {
    const std::size_t i = nearestSample(demos[d].times, keyframes[d][k]);
    ranges.emplace_back(i, i);
  }
  return ranges;
}

/// The least width of a learned duration, seconds (a few ticks of a planner).
constexpr double kMinDurationWidthSeconds = 0.05;

TimeUnion durationOf(const std::vector<std::vector<double>>& keyframes, std::size_t k,
                     double margin) {
  double lo = infinityOf<double>();
  double hi = 0;
  for (const std::vector<double>& times : keyframes) {
    lo = std::min(lo, times[k + 1] - times[k]);
    hi = std::max(hi, times[k + 1] - times[k]);
  }
  // One demonstration gives one duration: a planner on a tick grid needs some width.
  return TimeUnion(lo, std::max(hi * (1 + margin), lo + kMinDurationWidthSeconds));
}

/// How far a group gets from where it was at the segment's start: metres and degrees.
std::pair<double, double> excursion(const Demonstration& demo, const std::string& group,
                                    std::pair<std::size_t, std::size_t> range) {
  if (const auto hand = demo.joints.find(group); hand != demo.joints.end()) {
    double angle = 0;
    for (std::size_t i = range.first; i <= range.second; ++i) {
      const Eigen::VectorXd change = hand->second[i] - hand->second[range.first];
      angle = std::max(angle, radToDeg(change.cwiseAbs().maxCoeff()));
    }
    return {0.0, angle};
  }
  return drift(demo, group, "world", range);
}

/// Whether `group` moves on the segment (more than move_distance or move_angle_deg from where
/// it was at the segment's start) in at least half of the demonstrations.
bool movesInMost(const std::vector<Demonstration>& demos, const std::string& group,
                 const SampleRanges& ranges, const LearningOptions& options) {
  std::size_t moving = 0;
  for (std::size_t d = 0; d < demos.size(); ++d) {
    const auto [distance, angle] = excursion(demos[d], group, ranges[d]);
    if (distance > options.move_distance || angle > options.move_angle_deg) ++moving;
  }
  return 2 * moving >= demos.size();
}

/// The hand TCPs H<n> and hands G<n> of the demonstrations.
std::vector<std::string> groupsOf(const Demonstration& demo) {
  std::vector<std::string> groups;
  for (const std::string& entity : poseEntities(demo)) {
    if (!demo.scene.findObject(entity.substr(0, entity.find('.')))) groups.push_back(entity);
  }
  for (const auto& [hand, values] : demo.joints) groups.push_back(hand);
  return groups;
}

/// The groups that move on a segment; nullopt when the demonstrations have no group.
std::optional<std::vector<std::string>> movingGroups(const std::vector<Demonstration>& demos,
                                                     const SampleRanges& ranges,
                                                     const LearningOptions& options) {
  const std::vector<std::string> groups = groupsOf(demos.front());
  if (groups.empty()) return std::nullopt;
  std::vector<std::string> moving;
  for (const std::string& group : groups)
    if (movesInMost(demos, group, ranges, options)) moving.push_back(group);
  return moving;
}

/// What a segment holds still: every group of the demonstrations not in the arc's `moving`, and
/// every free object that does not move on it in most demonstrations (a block standing while
/// the hand comes down to it: the robot cannot act on it, and where it stands is the scene's).
std::vector<std::string> heldStill(const std::vector<Demonstration>& demos,
                                   const strategy::Arc& arc, const SampleRanges& ranges,
                                   const LearningOptions& options) {
  std::vector<std::string> still;
  if (arc.moving)
    for (const std::string& group : groupsOf(demos.front()))
      if (std::find(arc.moving->begin(), arc.moving->end(), group) == arc.moving->end())
        still.push_back(group);
  for (const std::string& object : freeObjects(demos.front(), stillOf(options)))
    if (!movesInMost(demos, object, ranges, options)) still.push_back(object);
  return still;
}

/// The object and hand pairs the grasps hold together on arc k (arc) or at node k: from the
/// arc after the grasp's node to its release node, inclusive.
std::vector<std::pair<std::string, std::string>> heldTogether(
    const std::vector<LearnedGrasp>& grasps, std::size_t k, bool arc) {
  std::vector<std::pair<std::string, std::string>> pairs;
  for (const LearnedGrasp& g : grasps) {
    const bool after = arc ? k >= g.node : k > g.node;
    const bool before = !g.release || (arc ? k < *g.release : k <= *g.release);
    if (after && before) pairs.emplace_back(g.object, g.hand);
  }
  return pairs;
}

/// Grasp learning's thresholds: the learner's still and move thresholds.
GraspLearningOptions graspOptions(const LearningOptions& o) {
  return {o.still_distance, o.still_angle_deg, o.move_distance};
}

// ---- checks --------------------------------------------------------------------------------

void checkOptions(const LearningOptions& o) {
  const bool ok = o.padding >= 0 && o.angle_padding_deg >= 0 && o.angle_padding_deg < 45 &&
                  o.min_node_size >= 0 && o.min_node_angle_deg >= 0 && o.min_node_angle_deg < 45 &&
                  o.workspace_margin >= 0 && o.max_workspace_ratio >= 0 && o.max_sweep_ratio >= 0 &&
                  o.max_invariant_ratio >= 0 && o.max_change_ratio >= 0 && o.max_per_arc >= 0 &&
                  o.max_per_node >= 0 && o.max_axes_per_body >= 0 && o.duration_margin >= 0 &&
                  o.still_distance >= 0 && o.still_angle_deg >= 0 &&
                  o.move_distance >= o.still_distance && o.move_angle_deg >= o.still_angle_deg &&
                  o.smoothing_half_window_s >= 0 && std::isfinite(o.smoothing_half_window_s) &&
                  o.prior_growth >= 0 && std::isfinite(o.prior_growth) && o.prior_growth_deg >= 0 &&
                  o.prior_growth_deg <= 180 && o.growth_share > 0 && o.growth_share <= 1;
  if (!ok) throw UsageError("learnStrategy: options out of range");
}

/// Every demonstration has the first one's entities, hands and sensors.
void checkSameEntities(const std::vector<Demonstration>& demos) {
  const Demonstration& first = demos.front();
  const std::vector<std::string> entities = poseEntities(first);
  for (const Demonstration& demo : demos) {
    for (const std::string& entity : entities) {
      if (!hasFrame(demo, entity)) {
        refuse(demo, "the demonstration lacks an entity of " + first.name, "entity", entity);
      }
      if (rigidBodyOf(demo, entity) != rigidBodyOf(first, entity)) {
        refuse(demo, "the entity is held differently than in " + first.name, "entity", entity);
      }
    }
    for (const auto& [hand, values] : first.joints) {
      if (!demo.joints.contains(hand)) {
        refuse(demo, "the demonstration lacks a hand of " + first.name, "hand", hand);
      }
    }
    for (const auto& [sensor, values] : first.forces) {
      if (!demo.forces.contains(sensor)) {
        refuse(demo, "the demonstration lacks a sensor of " + first.name, "sensor", sensor);
      }
    }
  }
}

std::vector<std::string> nodeIds(std::size_t count) {
  std::vector<std::string> ids{"start"};
  for (std::size_t k = 1; k + 1 < count; ++k) ids.push_back("n" + std::to_string(k));
  ids.push_back("end");
  return ids;
}

}  // namespace

LearnedStrategy learnStrategy(const std::vector<Demonstration>& demos,
                              const std::vector<std::vector<double>>& keyframes,
                              const LearningOptions& options, const Termination& termination) {
  if (demos.empty()) throw UsageError("learnStrategy: no demonstration");
  if (keyframes.size() != demos.size()) {
    throw UsageError("learnStrategy: one keyframe list per demonstration");
  }
  checkOptions(options);
  const std::size_t count = keyframes.front().size();
  for (std::size_t d = 0; d < demos.size(); ++d) checkKeyframes(demos[d], keyframes[d], count);
  checkSameEntities(demos);
  std::vector<Demonstration> smoothed;
  for (const Demonstration& demo : demos)
    smoothed.push_back(smoothedDemonstration(demo, options.smoothing_half_window_s));

  Learner learner{smoothed,
                  options,
                  termination,
                  allCandidates(smoothed, options),
                  recordedWorkspaceVolume(smoothed, options.workspace_margin),
                  {},
                  {}};
  LearnedStrategy learned;
  strategy::StrategyGraph& graph = learned.strategy;
  graph.name = options.strategy_name;
  graph.robot = options.robot;
  graph.scene = options.scene;
  const std::vector<std::string> ids = nodeIds(count);
  for (std::size_t d = 0; d < demos.size(); ++d) {
    learned.report.demos.push_back({demos[d].name, ids, keyframes[d]});
  }
  std::vector<strategy::Arc> arcs;
  for (std::size_t k = 0; k + 1 < count; ++k) {
    strategy::Arc& arc = arcs.emplace_back();
    arc.from = ids[k];
    arc.to = ids[k + 1];
    arc.duration = durationOf(keyframes, k, options.duration_margin);
    arc.moving = movingGroups(smoothed, segmentRanges(demos, keyframes, k), options);
  }
  const std::vector<LearnedGrasp> grasps = learnGrasps(smoothed, keyframes, graspOptions(options));
  for (std::size_t k = 0; k < count; ++k) {
    strategy::Node node;
    node.id = ids[k];
    if (k > 0) {
      // What the arc into the node held still is where the previous node left it.
      ArcReport& report = learned.report.nodes.emplace_back(ArcReport{ids[k], ids[k], 0, 0, {}});
      const Span span{nodeRanges(demos, keyframes, k), nodeRanges(demos, keyframes, k - 1), false,
                      k + 1 == count, heldTogether(grasps, k, false)};
      node.constraints = learnConstraints(
          learner, span,
          heldStill(smoothed, arcs[k - 1], segmentRanges(demos, keyframes, k - 1), options),
          report);
    }
    graph.nodes.push_back(std::move(node));
  }
  for (std::size_t k = 0; k + 1 < count; ++k) {
    strategy::Arc& arc = arcs[k];
    ArcReport& report = learned.report.arcs.emplace_back(ArcReport{arc.from, arc.to, 0, 0, {}});
    arc.constraints = learnConstraints(
        learner,
        {segmentRanges(demos, keyframes, k), {}, k == 0, false, heldTogether(grasps, k, true)},
        heldStill(smoothed, arc, segmentRanges(demos, keyframes, k), options), report);
    graph.arcs.push_back(std::move(arc));
  }
  addGrasps(graph, grasps);
  strategy::checkStructure(graph);
  learned.report.seconds = termination.elapsedSeconds();
  return learned;
}

namespace {

nlohmann::json arcJson(const ArcReport& arc) {
  nlohmann::json constraints = nlohmann::json::array();
  for (const KeptConstraint& c : arc.constraints) {
    nlohmann::json entry = {{"constraint", c.summary},
                            {"volume", c.volume},
                            {"workspace_ratio", c.workspace_ratio},
                            {"sweep_ratio", c.sweep_ratio},
                            {"growth", c.growth}};
    if (c.world_alternative)
      entry["world_alternative"] = {{"constraint", c.world_alternative->summary},
                                    {"workspace_ratio", c.world_alternative->workspace_ratio},
                                    {"sweep_ratio", c.world_alternative->sweep_ratio},
                                    {"refused", c.world_alternative->refused}};
    constraints.push_back(std::move(entry));
  }
  return {{"from", arc.from},
          {"to", arc.to},
          {"candidates", arc.candidates},
          {"kept", arc.kept},
          {"constraints", constraints}};
}

}  // namespace

std::vector<std::string> targetFrames(const robot::Scene& scene) {
  std::vector<std::string> frames;
  for (const robot::SceneObject& object : scene.objects) {
    frames.push_back(object.name);
    for (const auto& [feature, offset] : object.features)
      frames.push_back(object.name + "." + feature);
  }
  return frames;
}

std::string learnReportJson(const LearnReport& report) {
  nlohmann::json demos = nlohmann::json::array();
  for (const DemoNodes& demo : report.demos) {
    demos.push_back({{"name", demo.name}, {"nodes", demo.nodes}, {"keyframes", demo.keyframes}});
  }
  nlohmann::json arcs = nlohmann::json::array();
  for (const ArcReport& arc : report.arcs) arcs.push_back(arcJson(arc));
  nlohmann::json nodes = nlohmann::json::array();
  for (const ArcReport& node : report.nodes) {
    nlohmann::json entry = arcJson(node);
    entry.erase("from");
    entry.erase("to");
    entry["node"] = node.from;
    nodes.push_back(std::move(entry));
  }
  const nlohmann::json json = {{"format", "stratagem.learn-report/1"},
                               {"frame_rule", kFrameRule},
                               {"demos", demos},
                               {"arcs", arcs},
                               {"nodes", nodes},
                               {"seconds", report.seconds}};
  return json.dump(2) + "\n";
}

}  // namespace stratagem::learning
