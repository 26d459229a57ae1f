#include "stratagem/learning/grasp_learning.h"

#include <algorithm>
#include <cmath>

#include "demo_measures.h"
#include "stratagem/core/error.h"
#include "stratagem/core/pose.h"
#include "stratagem/learning/constrained_values.h"

namespace stratagem::learning {
namespace {

/// The still thresholds of grasp learning.
StillThresholds stillOf(const GraspLearningOptions& o) {
  return {o.still_distance, o.still_angle_deg};
}

/// Whether `test` holds on segment k of at least half of the demonstrations.
template <typename Test>
bool inMost(const std::vector<Demonstration>& demos,
            const std::vector<std::vector<double>>& keyframes, std::size_t k, Test test) {
  std::size_t count = 0;
  for (std::size_t d = 0; d < demos.size(); ++d)
    if (test(demos[d], segmentOf(demos[d], keyframes[d], k))) ++count;
  return 2 * count >= demos.size();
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

/// A test of one demonstration's segment: `object` still in `frame` (the world: it stands; a
/// hand: it is carried).
auto stillIn(const std::string& object, const std::string& frame, const GraspLearningOptions& o) {
  return [&object, &frame, &o](const Demonstration& demo, SampleRange range) {
    const auto [distance, angle] = drift(demo, object, frame, range);
    return distance <= o.still_distance && angle <= o.still_angle_deg;
  };
}

const std::string kWorld = "world";

/// The grasp of `object` from node k + 1 on, when it stands on segment k and moves with a hand
/// on segment k + 1.
std::optional<LearnedGrasp> graspAt(const std::vector<Demonstration>& demos,
                                    const std::vector<std::vector<double>>& keyframes,
                                    const std::string& object, std::size_t k,
                                    const GraspLearningOptions& o) {
  const auto moves = [&](const Demonstration& demo, SampleRange range) {
    return drift(demo, object, kWorld, range).first > o.move_distance;
  };
  if (!inMost(demos, keyframes, k, stillIn(object, kWorld, o)) ||
      !inMost(demos, keyframes, k + 1, moves))
    return std::nullopt;
  for (const std::string& hand : handsOf(demos.front())) {
    if (!inMost(demos, keyframes, k + 1, stillIn(object, hand, o))) continue;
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
  for (std::size_t k = grasp.node + 1; k < segments; ++k)
    if (inMost(demos, keyframes, k, stillIn(grasp.object, kWorld, o))) return k;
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

/// The fixed scene objects but `object`.
std::vector<std::string> fixedObjects(const Demonstration& demo, const std::string& object,
                                      const StillThresholds& still) {
  std::vector<std::string> out;
  for (const robot::SceneObject& other : demo.scene.objects)
    if (other.name != object && isFixedObject(demo, other.name, still)) out.push_back(other.name);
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
  for (const std::string& object : freeObjects(demos.front(), stillOf(options))) {
    for (std::size_t k = 0; k + 1 < segments; ++k) {
      std::optional<LearnedGrasp> grasp = graspAt(demos, keyframes, object, k, options);
      if (!grasp) continue;
      grasp->release = releaseOf(demos, keyframes, *grasp, options);
      grasp->supports = fixedObjects(demos.front(), object, stillOf(options));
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
