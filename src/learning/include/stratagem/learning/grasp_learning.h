#pragma once
/// @file Grasps and releases learned from demonstrations: a free object (a scene object with
/// pose channels of its own, not held by the scene) that stands still on one segment and then
/// moves with a hand TCP is grasped by that hand at the node between; it is released at the
/// first later node after which it stands still again. Each counts when it holds in at least
/// half of the demonstrations.
///
/// A grasp touches what it grasps, and an object put down touches what it rests on: the arcs
/// whose end node has the hand TCP within the object's size of it (the way down to the object
/// and the closing, up to the grasp) let the hand's groups (H<n> and G<n>) touch the object, by
/// the format's default depth; the arc after the grasp and the arc into the release let the
/// object touch the fixed scene objects (not held; standing still over the demonstration when
/// recorded), by kRestingDepth_m (it leaves, or comes to rest on, the table).

#include <optional>
#include <string>
#include <vector>

#include "stratagem/learning/demonstration.h"
#include "stratagem/strategy/strategy_graph.h"

namespace stratagem::learning {

/// How far an object resting on or leaving a fixed object may sink into it, m.
inline constexpr double kRestingDepth_m = 0.002;

/// Thresholds of grasp learning (metres, degrees).
struct GraspLearningOptions {
  double still_distance = 0.01;  ///< an object moving less on a segment stands still
  double still_angle_deg = 5.0;  ///< ... and turning less
  double move_distance = 0.03;   ///< an object moving more on a segment moves
};

/// A learned grasp: `object` moves with `hand` from node `node` on, until node `release`.
struct LearnedGrasp {
  std::string object;                  ///< the scene object grasped
  std::string hand;                    ///< the hand TCP H<n> that carries it
  std::size_t node = 0;                ///< index of the node of the grasp (attach)
  std::optional<std::size_t> release;  ///< index of the node of the release (detach), if any
  std::size_t contact_from = 0;        ///< first arc on which the hand may touch the object
  std::string hand_joints;             ///< the hand G<n> of the TCP, when recorded
  std::vector<std::string> supports;   ///< the fixed scene objects it may rest on
};

/// The grasps of the file comment. keyframes[d]: demos[d]'s node times (as learnStrategy takes
/// them).
std::vector<LearnedGrasp> learnGrasps(const std::vector<Demonstration>& demos,
                                      const std::vector<std::vector<double>>& keyframes,
                                      const GraspLearningOptions& options = {});

/// Writes the grasps into a chain learned from the same demonstrations (node k = nodes[k], arc
/// k from node k to node k + 1): attach and detach at their nodes, the allowed contacts of the
/// file comment on their arcs. Throws UsageError for a grasp the chain has no node for.
void addGrasps(strategy::StrategyGraph& chain, const std::vector<LearnedGrasp>& grasps);

}  // namespace stratagem::learning
