#include "stratagem/learning/grasp_learning.h"

#include <algorithm>
#include <cmath>

#include "demo_measures.h"
#include "stratagem/core/error.h"
#include "stratagem/core/pose.h"
#include "stratagem/learning/constrained_values.h"

namespace stratagem::learning {
namespace {

using Range = std::pair<std::size_t, std::size_t>;

/// Samples of segment k (node k to node k + 1) of demonstration d.
Range segment(const std::vector<Demonstration>& demos,
              const std::vector<std::vector<double>>& keyframes, std::size_t d, std::size_t k) {
  return {nearestSample(demos[d].times, keyframes[d][k]),
          nearestSample(demos[d].times, keyframes[d][k + 1])};
}

/// How far `entity`'s pose in `frame` gets over the range from where it starts: metres, degrees.
std::pair<double, double> drift(const Demonstration& demo, const std::string& entity,
                                const std::string& frame, Range range) {
  const auto relative = [&](std::size_t i) {
    return framePose(demo, frame, i).inverse() * framePose(demo, entity, i);
  };
  const Eigen::Isometry3d first = relative(range.first);
  double distance = 0, angle = 0;
  for (std::size_t i = range.first; i <= range.second; ++i) {
    const Eigen::Isometry3d now = relative(i);
    distance = std::max(distance, (now.translation() - first.translation()).norm());
    const Eigen::AngleAxisd turn(first.linear().transpose() * now.linear());
    angle = std::max(angle, radToDeg(std::abs(turn.angle())));
  }
  return {distance, angle};
}

/// Whether `test` holds on segment k of at least half of the demonstrations.
template <typename Test>
bool inMost(const std::vector<Demonstration>& demos,
            const std::vector<std::vector<double>>& keyframes, std::size_t k, Test test) {
  std::size_t count = 0;
  for (std::size_t d = 0; d < demos.size(); ++d)
    if (test(demos[d], segment(demos, keyframes, d, k))) ++count;
  return 2 * count >= demos.size();
}

/// The free objects: scene objects with pose channels of their own, not held by the scene.
std::vector<std::string> freeObjects(const Demonstration& demo) {
  std::vector<std::string> out;
  for (const robot::SceneObject& object : demo.scene.objects)
    if (!object.held_by && demo.poses.contains(object.name)) out.push_back(object.name);
  return out;
}

/// The hand TCPs H<n> of the pose channels.
std::vector<std::string> handsOf(const Demonstration& demo) {
  std::vector<std::string> out;
  for (const auto& [entity, samples] : demo.poses)
    if (!demo.scene.findObject(entity)) out.push_back(entity);
  return out;
}

/// Whether the hand TCP is within the object's size of it at node k in most demonstrations.
bool handNear(const std::vector<Demonstration>& demos,
              const std::vector<std::vector<double>>& keyframes, const LearnedGrasp& grasp,
              std::size_t k) {
  const double reach = objectSize(*demos.front().scene.findObject(grasp.object));
  std::size_t count = 0;
  for (std::size_t d = 0; d < demos.size(); ++d) {
    const std::size_t i = nearestSample(demos[d].times, keyframes[d][k]);
    const Eigen::Vector3d gap = framePose(demos[d], grasp.hand, i).translation() -
                                framePose(demos[d], grasp.object, i).translation();
    if (gap.norm() <= reach) ++count;
  }
  return 2 * count >= demos.size();
}

/// The grasp of `object` from node k + 1 on, when it stands on segment k and moves with a hand
/// on segment k + 1.
std::optional<LearnedGrasp> graspAt(const std::vector<Demonstration>& demos,
                                    const std::vector<std::vector<double>>& keyframes,
                                    const std::string& object, std::size_t k,
                                    const GraspLearningOptions& o) {
  const auto stands = [&](const Demonstration& demo, Range range) {
    const auto [distance, angle] = drift(demo, object, "world", range);
    return distance <= o.still_distance && angle <= o.still_angle_deg;
  };
  const auto moves = [&](const Demonstration& demo, Range range) {
    return drift(demo, object, "world", range).first > o.move_distance;
  };
  if (!inMost(demos, keyframes, k, stands) || !inMost(demos, keyframes, k + 1, moves))
    return std::nullopt;
  for (const std::string& hand : handsOf(demos.front())) {
    const auto carried = [&](const Demonstration& demo, Range range) {
      const auto [distance, angle] = drift(demo, object, hand, range);
      return distance <= o.still_distance && angle <= o.still_angle_deg;
    };
    if (!inMost(demos, keyframes, k + 1, carried)) continue;
    LearnedGrasp grasp;
    grasp.object = object;
    grasp.hand = hand;
    grasp.node = k + 1;
    return grasp;
  }
  return std::nullopt;
}

/// The grasp's release: the first node after it from which the object stands still.
std::optional<std::size_t> releaseOf(const std::vector<Demonstration>& demos,
                                     const std::vector<std::vector<double>>& keyframes,
                                     const LearnedGrasp& grasp, const GraspLearningOptions& o) {
  const std::size_t segments = keyframes.front().size() - 1;
  for (std::size_t k = grasp.node + 1; k < segments; ++k) {
    const auto stands = [&](const Demonstration& demo, Range range) {
      const auto [distance, angle] = drift(demo, grasp.object, "world", range);
      return distance <= o.still_distance && angle <= o.still_angle_deg;
    };
    if (inMost(demos, keyframes, k, stands)) return k;
  }
  return std::nullopt;
}

void addContact(strategy::Arc& arc, const std::string& a, const std::string& b) {
  const bool known =
      std::any_of(arc.allowed_contacts.begin(), arc.allowed_contacts.end(),
                  [&](const strategy::ContactPair& p) {
                    return (p.first == a && p.second == b) || (p.first == b && p.second == a);
                  });
  if (!known) arc.allowed_contacts.push_back({a, b, {}});
}

/// The object may rest on its supports on the arc.
void letRest(strategy::Arc& arc, const LearnedGrasp& grasp) {
  for (const std::string& support : grasp.supports) addContact(arc, grasp.object, support);
  arc.contact_depth = std::min(arc.contact_depth, kRestingDepth_m);
}

/// The fixed scene objects: not held, and standing still over the whole of `demo` when it
/// records them; `object` left out.
std::vector<std::string> fixedObjects(const Demonstration& demo, const std::string& object,
                                      const GraspLearningOptions& o) {
  std::vector<std::string> out;
  for (const robot::SceneObject& other : demo.scene.objects) {
    if (other.name == object || other.held_by) continue;
    if (demo.poses.contains(other.name)) {
      const auto [distance, angle] = drift(demo, other.name, "world", {0, demo.times.size() - 1});
      if (distance > o.still_distance || angle > o.still_angle_deg) continue;
    }
    out.push_back(other.name);
  }
  return out;
}

}  // namespace

std::vector<LearnedGrasp> learnGrasps(const std::vector<Demonstration>& demos,
                                      const std::vector<std::vector<double>>& keyframes,
                                      const GraspLearningOptions& options) {
  if (demos.empty() || keyframes.size() != demos.size())
    throw UsageError("learnGrasps: one keyframe list per demonstration, at least one");
  std::vector<LearnedGrasp> grasps;
  const std::size_t segments = keyframes.front().size() - 1;
  for (const std::string& object : freeObjects(demos.front())) {
    for (std::size_t k = 0; k + 1 < segments; ++k) {
      std::optional<LearnedGrasp> grasp = graspAt(demos, keyframes, object, k, options);
      if (!grasp) continue;
      grasp->release = releaseOf(demos, keyframes, *grasp, options);
      grasp->supports = fixedObjects(demos.front(), object, options);
      if (const std::string hand = "G" + grasp->hand.substr(1); demos.front().joints.contains(hand))
        grasp->hand_joints = hand;
      grasp->contact_from = grasp->node - 1;
      while (grasp->contact_from > 0 && handNear(demos, keyframes, *grasp, grasp->contact_from))
        --grasp->contact_from;
      grasps.push_back(std::move(*grasp));
      break;  // one grasp per object (a second would follow its release)
    }
  }
  return grasps;
}

void addGrasps(strategy::StrategyGraph& chain, const std::vector<LearnedGrasp>& grasps) {
  for (const LearnedGrasp& grasp : grasps) {
    if (grasp.node == 0 || grasp.node >= chain.nodes.size() ||
        chain.arcs.size() + 1 != chain.nodes.size() ||
        (grasp.release && (*grasp.release <= grasp.node || *grasp.release >= chain.nodes.size())))
      throw UsageError("addGrasps: a grasp or release at a node the chain does not have");
    chain.nodes[grasp.node].attach.push_back({grasp.object, grasp.hand, {}});
    for (std::size_t a = grasp.contact_from; a < grasp.node; ++a) {
      addContact(chain.arcs[a], grasp.hand, grasp.object);
      if (!grasp.hand_joints.empty()) addContact(chain.arcs[a], grasp.hand_joints, grasp.object);
    }
    if (grasp.node < chain.arcs.size()) letRest(chain.arcs[grasp.node], grasp);
    if (grasp.release) {
      chain.nodes[*grasp.release].detach.push_back({grasp.object, {}});
      letRest(chain.arcs[*grasp.release - 1], grasp);
    }
  }
}

}  // namespace stratagem::learning
