#include "validation_fixture.h"

#include <algorithm>

#include "stratagem/constraints/domain_constraint.h"

namespace stratagem::test {
namespace {

const std::string kSource = STRATAGEM_SOURCE_DIR;

/// The Cup's world position at q.
Eigen::Vector3d cupPosition(const robot::RobotModel& robot, const robot::Scene& scene,
                            const Eigen::VectorXd& q) {
  constraints::ConstraintSpec spec;
  spec.object = "Cup";
  spec.region.min = Eigen::Vector3d::Constant(-1e9);
  spec.region.max = Eigen::Vector3d::Constant(1e9);
  return constraints::evaluateAt(constraints::DomainConstraint(robot, scene, spec), robot, q).value;
}

strategy::DomainConstraint cupBox(const Eigen::Vector3d& centre) {
  strategy::DomainConstraint c;
  c.object = "Cup";
  for (int i = 0; i < 3; ++i) {
    c.region.min.push_back(centre[i] - 0.05);
    c.region.max.push_back(centre[i] + 0.05);
  }
  return c;
}

strategy::DomainConstraint cupUpright() {
  strategy::DomainConstraint c;
  c.object = "Cup";
  c.quantity = strategy::Quantity::kAxisZ;
  c.region.type = strategy::RegionType::kCone;
  c.region.half_angle_deg = {0.0, 10.0};
  return c;
}

}  // namespace

ValidationFixture::ValidationFixture()
    : robot_(robot::RobotModel::load(kSource + "/data/robots/bimanual_lwr.yaml")),
      scene_(robot::loadScene(kSource + "/data/scenes/kitchen.yaml")),
      start_(robot::startConfiguration(robot_, scene_)),
      cup_start_(cupPosition(robot_, scene_, start_)) {
  strategy_.name = "test";
  strategy_.nodes = {{"start", {}, {}, {}, {}, {}, {}},
                     {"mid", TimeUnion(0.0, 5.0), {cupUpright()}, {}, {}, {}, {}},
                     {"end", {}, {}, {}, {}, {}, {}}};
  strategy::Arc first;
  first.from = "start";
  first.to = "mid";
  first.duration = TimeUnion(0.0, 10.0);
  first.constraints = {cupBox(cup_start_)};
  strategy::Arc second;
  second.from = "mid";
  second.to = "end";
  second.duration = TimeUnion(0.0, 10.0);
  strategy_.arcs = {first, second};
  trajectory_.joint_names = robot_.jointNames();
  for (int i = 0; i <= 4; ++i) trajectory_.points.push_back({static_cast<double>(i), start_, {}});
  trajectory_.node_times = {{"start", 0.0}, {"mid", 2.0}, {"end", 4.0}};
}

nlohmann::json ValidationFixture::toJson(const validation::Trajectory& trajectory) const {
  nlohmann::json points = nlohmann::json::array();
  for (const auto& p : trajectory.points)
    points.push_back({{"t", p.t}, {"q", std::vector<double>(p.q.data(), p.q.data() + p.q.size())}});
  return {{"format", "stratagem.trajectory/1"},
          {"strategy", "test"},
          {"robot", "bimanual_lwr"},
          {"joint_names", trajectory.joint_names},
          {"points", points},
          {"node_times", trajectory.node_times}};
}

int ValidationFixture::index(const std::string& joint) const {
  const std::vector<std::string> names = robot_.jointNames();
  const auto it = std::find(names.begin(), names.end(), joint);
  if (it != names.end()) return static_cast<int>(it - names.begin());
  ADD_FAILURE() << "no active joint " << joint;
  return 0;
}

}  // namespace stratagem::test
