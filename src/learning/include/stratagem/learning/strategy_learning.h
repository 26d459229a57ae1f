#pragma once
/// @file Learning a simple strategy (a chain of nodes) from aligned demonstrations: equation (2)
/// of the paper's section VI, the smallest region of each candidate enclosing the values of a
/// segment, and a criterion that keeps the informative ones.
///
/// Nodes `start`, `n1`, ..., `end`, one per keyframe of the common chain; arc k joins node k to
/// node k + 1 and holds on samples [keyframe k, keyframe k + 1] of every demonstration (the
/// samples nearest those times).
///
/// Candidates (constrained object x quantity x reference frame x region type):
/// - objects: every pose entity of the demonstrations (constrained_values.h) that moves — not
///   a fixed scene object (not held, and without pose channels or staying within the still
///   thresholds in the demonstration) — with position (box, sphere, cylinder;
///   solid cones only with LearningOptions::position_cones: near its apex a cone is a sliver
///   that few demonstrations fit too tightly), axis_z / axis_x / axis_y (cone), orientation
///   (an rpy box, degrees) and velocity (box, sphere, cylinder, cone; unless
///   LearningOptions::velocity is off); every hand G<n>
///   with joints (box); every sensor F<n> with force (every type);
/// - frames: world and every scene object and feature, moving or standing still (a cup standing
///   at a new place in each demonstration is where only its own frame keeps a region tight),
///   and every free hand TCP that moves in the first demonstration: per rigid body its object's
///   features (name order), then the object, each only when turned unlike the ones before (an
///   offset in position alone gives the same regions); a TCP holding an object is left to the
///   object's frames. Each frame is resolved in each demonstration at its own pose there, recorded
///   or from the scene. With LearningOptions::target_frames, only the objects and features of the
///   scene it will be planned in. Fixed objects are never constrained themselves (nothing moves
///   them). Joints are in the world frame only, forces in every frame;
/// - left out: a hand TCP that holds an object (the object's values say the same and
///   transfer to other grasps), an entity in a frame on its own rigid body, and an entity
///   whose pose in the
///   frame does not vary over the whole demonstrations (moves less than
///   LearningOptions::still_distance and turns less than still_angle_deg).
///
/// Every demonstration is first smoothed (smoothedDemonstration with
/// LearningOptions::smoothing_half_window_s), so that regions enclose the motion, not the noise.
/// Values: the segment's values of all demonstrations together, each in its own frames (a cup
/// moved between demonstrations moves its frame). Each candidate is fitted with fitRegion,
/// padded by LearningOptions::padding / angle_padding_deg, positions without inner bounds (a
/// few demonstrations in a few places would give a ring through them). Candidates are screened
/// on at most 300 of the segment's values (evenly strided); the kept ones are fitted again to
/// every value, so that they hold on every training sample.
///
/// The informativeness criterion. For a fitted region of volume V:
/// - the sweep ratio V / V_all, V_all the volume of the same type fitted to the values of the
///   whole demonstrations in the same frame: how much of what the quantity does over the whole
///   task the segment allows;
/// - the workspace ratio V / W (the normalised volume), W the reference of the quantity:
///   positions the box of the recorded workspace (every pose entity's world positions, grown
///   by workspace_margin on each side), directions (a cone on an axis, velocity or force) the
///   full sphere 4 pi sr, every other region (joints, vectors) V_all of a box.
/// A candidate is informative when V / W <= max_workspace_ratio and either V / V_all <=
/// max_sweep_ratio or, for a direction cone, V / W <= max_invariant_ratio: an orientation held
/// tightly over the whole task (the cup upright) constrains every segment although the segment
/// does not differ from the rest; a position does not (a path in few demonstrations is always
/// thin, and that is no constraint).
/// Per (rigid body, quantity) — two axes of one body that point the same way (within 5 degrees)
/// count as one, and so do a position of body A in a frame on B and one of B in a frame on A — the
/// candidate of smallest V / W is kept, at most max_axes_per_body axes per body (two fix its
/// rotation), and of those at most max_per_arc (max_per_node) per arc (node), the smallest first.
/// Preferences (kFrameRule, stated in the report): for directions the world frame (gravity:
/// "upright") and axis_z (a cylinder's axis) each count as 10% off V / W; for the rest an
/// object frame — a feature (the frames a scene names for tasks: a cup's opening) or a moving
/// body — counts as up to half of V / W (it transfers to other scenes; one
/// demonstration cannot tell a still cup's frame from the world), less with the distance d of a
/// position from the frame's origin (a factor 2 / (1 + d / 1 m), at least 1: among frames that fit
/// alike the nearest object wins), and a feature's position counts as 10% off (the point a task
/// is about, an opening, where its region is as small as the centre's). The frame of a fixed object
/// with no feature named (an obstacle: a new scene need not have it) counts as twice V / W: it must
/// fit clearly better than the world. A round position region (sphere, cylinder) counts as 10% off
/// V / W against a box, whose corners reach where no demonstration went. Where the object moved
/// between demonstrations, its frame's region is the smaller one by far. Each kept constraint in an
/// object frame is reported with the best world-frame alternative and why it lost. So one region in
/// two frames of one rotation, or regions a hair of motion apart, go the preferred way; then the
/// earlier object.
///
/// Growth beyond the demonstrations' hull: every kept region is grown, bound by bound, by how
/// far one demonstration passes that bound of the region fitted to the others (leave-one-out:
/// the growth with which that bound holds LearningOptions::growth_share of the left-out
/// demonstration's values, averaged over the demonstrations; region_growth.h), the expected
/// shortfall of a demonstration not seen. A cylinder whose demonstrations all reach one radius
/// keeps it while its height grows. With one
/// demonstration, which shows no spread, by LearningOptions::prior_growth (prior_growth_deg for
/// cone angles) at every bound. The growth is halved (at most 6 times, then none) until the
/// region is still what kept it: informative, or a node's change. Solid cones on positions
/// keep their fit.
///
/// Orientation boxes: a body's orientation is a candidate only where the body keeps it over the
/// whole demonstrations (every rpy angle within twice the half-angle of a cone of V / W =
/// max_invariant_ratio: a tray kept level, a cup kept at one heading); a body that turns is left
/// to its axes, and an orientation box is never a node's change. A box and the axes of one body
/// are one key (the box fixes every axis); its V / W is ranked as (V / W)^(2/3), per two of its
/// three angles as a direction's, and directions' world preference applies to it.
///
/// The arc from `start` keeps only rotations (direction cones: axes, forces; orientation
/// boxes): the start is wherever the
/// robot stands, and a position or velocity tube through the path from one start need not hold
/// at another, where it would forbid every plan (a cup held a few millimetres otherwise).
///
/// Nodes n1 ... end get constraints likewise from the values at their keyframes, one per
/// demonstration, fitted with a padding of at least min_node_size / min_node_angle_deg when
/// there is one demonstration (it gives a point, which no planner reaches exactly; several
/// spread, and their growth sizes the region); positions not as cones
/// (through a few points a solid cone fits a sliver), no velocities (a node is an instant).
/// A node constrains only what the arc into it moves: a body that arc holds still (a group
/// not in its `moving`) is where the previous node left it, and would only take a slot. A
/// node's region is also informative when it is a change the arc into it makes: none of the
/// previous node's values lie in it and V / W <= max_change_ratio (a bottle tilted at the
/// "tilted" node: the tilt ring is wide, but the bottle was upright before). `start` gets none
/// (the start is where the robot is); `end` is where the task leaves things (the cup slid to
/// its target).
/// Durations: arc k allows [min, max * (1 + m)] of the demonstrated durations of segment k,
/// m = duration_margin, and at least 0.05 s: never faster than the fastest demonstration (the
/// demonstrations may go as fast as the task allows, and a planner reaches a node as soon as it
/// may, so a lower bound it got below would be broken), and some room above the slowest (one
/// demonstration gives one duration; a planner on a tick grid, searching for a path, needs
/// width; little, since a plan slower than that may break the task's own bound).
/// `moving`: the hand TCPs H<n> and hands G<n> that move on the segment in at least half of
/// the demonstrations (TCP more than move_distance or move_angle_deg from where it was at the
/// segment's start, joints more than move_angle_deg); every other group is held still (a hand
/// that only starts early in a few demonstrations, because their node times are a little off,
/// is not one that the task moves).

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "stratagem/core/termination.h"
#include "stratagem/learning/constrained_values.h"
#include "stratagem/learning/demonstration.h"
#include "stratagem/strategy/strategy_graph.h"

namespace stratagem::learning {

/// How learnStrategy learns. Lengths in metres, angles in degrees, times in seconds.
struct LearningOptions {
  std::string strategy_name = "learned";  ///< the `strategy:` name written
  std::filesystem::path robot;            ///< default robot setup written (may be empty)
  std::filesystem::path scene;            ///< default scene written (may be empty)
  double padding = 0.001;                 ///< added to every region's outer bounds (m, m/s, N, rad)
  double angle_padding_deg = 0.5;         ///< added to every cone's and angle box's bounds
  double min_node_size = 0.003;           ///< least padding of node regions from one demonstration
  double min_node_angle_deg = 1.0;        ///< least angle padding of those (degrees)
  double workspace_margin = 0.1;          ///< grows the workspace box on each side
  double max_workspace_ratio = 0.1;       ///< largest V / W of an informative region
  double max_sweep_ratio = 0.33;          ///< largest V / V_all of an informative region
  double max_invariant_ratio = 0.01;      ///< largest V / W of a direction cone held throughout
  double max_change_ratio = 0.75;         ///< largest V / W of a node's change (file comment)
  int max_per_arc = 3;                    ///< constraints kept per arc, >= 0
  int max_per_node = 2;                   ///< constraints kept per node, >= 0
  int max_axes_per_body = 2;              ///< axis constraints kept per body and arc or node, >= 0
  bool position_cones = false;            ///< fit solid cones to positions too
  bool velocity = true;                   ///< learn velocity constraints
  double duration_margin = 0.15;          ///< relative widening of the duration upper bounds, >= 0
  /// Growth of a region learned from one demonstration, which shows no spread (m, m/s, N, rad)
  double prior_growth = 0.01;
  /// When not empty, the scene objects and features (`Cup`, `Cup.opening`) that may be frames:
  /// those of the scene the strategy will be planned in (targetFrames), since an obstacle or
  /// feature of the demonstrations that it lacks is no frame there.
  std::vector<std::string> target_frames;
  double prior_growth_deg = 5.0;  ///< and of its cone half angles, degrees, in [0, 180]
  bool grow = true;               ///< grow kept regions by the demonstrations' spread
  /// Share of a left-out demonstration's values the others' region is grown to hold, (0, 1]
  double growth_share = 0.95;
  double still_distance = 0.01;    ///< a TCP or pose moving less is still
  double still_angle_deg = 5.0;    ///< a TCP, pose or joint turning less is still
  double move_distance = 0.03;     ///< a TCP moving more moves
  double move_angle_deg = 10.0;    ///< a TCP or joint turning more moves
  ConstrainedValueOptions values;  ///< velocity window
  /// Half-window of the moving average that filters sensor noise out of every demonstration
  /// before any value is measured (smoothing.h), seconds, >= 0 (0: none).
  double smoothing_half_window_s = 0.1;
  std::uint64_t seed = 1;  ///< seed of the region fits
};

/// The node times that learning used for one demonstration.
struct DemoNodes {
  std::string name;                ///< the demonstration's file stem
  std::vector<std::string> nodes;  ///< node ids, in chain order
  std::vector<double> keyframes;   ///< the time of each node in that demonstration, seconds
};

/// The best world-frame candidate of a constraint kept in an object frame, and why it lost.
struct WorldAlternative {
  std::string summary;         ///< strategy::toShortString of the world-frame constraint
  double workspace_ratio = 0;  ///< its V / W
  double sweep_ratio = 0;      ///< its V / V_all
  std::string refused;         ///< "not informative: ...", or "ranked below FRAME: ..."
};

/// One constraint learning kept, with its figures.
struct KeptConstraint {
  std::string summary;         ///< strategy::toShortString of the constraint
  double volume = 0;           ///< V of the region (grown)
  double workspace_ratio = 0;  ///< V / W
  double sweep_ratio = 0;      ///< V / V_all
  double growth = 0;  ///< beyond the padding: the quantity's units, degrees for direction cones
  /// When the constraint is in an object frame: the world-frame alternative it beat.
  std::optional<WorldAlternative> world_alternative;
};

/// How learning chooses a constraint's frame, as the learning report states it.
inline constexpr const char* kFrameRule =
    "Every scene object and feature (standing or moving) and every free hand is a candidate "
    "frame, with the world. Per body and quantity the region of least V/W is kept; directions "
    "prefer the world (gravity) by 10%; every other quantity prefers a feature's frame or a "
    "moving body's by up to 2x, less with the distance from it (log 2 - log(1 + d / 1 m)); the "
    "frame of a fixed object without features (an obstacle a new scene need not have) must be "
    "2x smaller than the world's. Where world and object fit alike the object wins; where the "
    "object moved between demonstrations its region is the smaller one. An orientation box is "
    "a candidate only for a body that keeps its orientation throughout, and is ranked per two "
    "of its three angles.";

/// What learning found on one arc (or, with from == to, one node).
struct ArcReport {
  std::string from;                         ///< node id
  std::string to;                           ///< node id (== from for a node's constraints)
  int candidates = 0;                       ///< regions fitted
  int kept = 0;                             ///< constraints kept
  std::vector<KeptConstraint> constraints;  ///< the kept ones, in the order written
};

/// The learning report (FORMATS.md "Learning report").
struct LearnReport {
  std::vector<DemoNodes> demos;  ///< per demonstration, the node times
  std::vector<ArcReport> arcs;   ///< per arc, in chain order
  std::vector<ArcReport> nodes;  ///< per interior node, in chain order (from == to)
  double seconds = 0;            ///< wall-clock time of learning
};

/// A learned strategy and how it was learned.
struct LearnedStrategy {
  strategy::StrategyGraph strategy;  ///< the chain start, n1, ..., end
  LearnReport report;                ///< what learning found
};

/// Learns a chain strategy from demonstrations as the file comment says. keyframes[d]: the
/// node times of demos[d], all of one length K >= 2, strictly increasing, the first and last
/// the demonstration's first and last time (within 1e-6 s). Every demonstration must have the
/// entities, hands and sensors of the first. Throws InputError (file: the demonstration's
/// name) for keyframes that break this or demonstrations that differ, UsageError for no
/// demonstration or options out of range. `termination` is passed to every region fit.
LearnedStrategy learnStrategy(const std::vector<Demonstration>& demos,
                              const std::vector<std::vector<double>>& keyframes,
                              const LearningOptions& options = {},
                              const Termination& termination = {});

/// Every object and feature of `scene` (`Cup`, `Cup.opening`, ...): LearningOptions::target_frames
/// for a strategy that will be planned in it.
std::vector<std::string> targetFrames(const robot::Scene& scene);

/// The learning report as JSON (FORMATS.md "Learning report", format
/// `stratagem.learn-report/1`), with the optional extras `nodes`, `constraints` per arc and
/// node, and `seconds`.
std::string learnReportJson(const LearnReport& report);

}  // namespace stratagem::learning
