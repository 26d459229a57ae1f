#include "stratagem/robot/collision.h"

#include <fcl/geometry/bvh/BVH_model.h>
#include <fcl/geometry/shape/box.h>
#include <fcl/geometry/shape/cylinder.h>
#include <fcl/geometry/shape/sphere.h>
#include <fcl/math/bv/OBBRSS.h>
#include <fcl/narrowphase/collision.h>
#include <fcl/narrowphase/distance.h>
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <memory>
#include <set>
#include <thread>

#include "allocation_counter.h"
#include "collision_support.h"
#include "stratagem/core/error.h"
#include "stratagem/robot/frames.h"

namespace stratagem::robot {
namespace {

using test_support::collisionData;
using test_support::randomConfiguration;
using test_support::sourcePath;
using test_support::twoArms;
using test_support::twoArmsScene;
using ::testing::HasSubstr;
using NamePair = std::pair<std::string, std::string>;

/// How far apart two GJK distances of the same pair may be (both run to a tolerance of 1e-9;
/// transforms composed in another order differ in the last bits).
constexpr double kGjkTolerance = 1e-8;

// ---- the oracle: every pair tested with plain FCL, shapes built here ---------------------

using Geometry = std::shared_ptr<fcl::CollisionGeometryd>;

/// A closed box mesh of the given extents, centred on the origin (12 triangles).
Geometry boxMesh(const Eigen::Vector3d& extents) {
  std::vector<fcl::Vector3d> vertices;
  for (int i = 0; i < 8; ++i) {
    vertices.emplace_back(((i & 1) ? 0.5 : -0.5) * extents.x(),
                          ((i & 2) ? 0.5 : -0.5) * extents.y(),
                          ((i & 4) ? 0.5 : -0.5) * extents.z());
  }
  const int faces[12][3] = {{0, 1, 3}, {0, 3, 2}, {4, 6, 7}, {4, 7, 5}, {0, 4, 5}, {0, 5, 1},
                            {2, 3, 7}, {2, 7, 6}, {0, 2, 6}, {0, 6, 4}, {1, 5, 7}, {1, 7, 3}};
  std::vector<fcl::Triangle> triangles;
  for (const auto& f : faces) triangles.emplace_back(f[0], f[1], f[2]);
  auto mesh = std::make_shared<fcl::BVHModel<fcl::OBBRSSd>>();
  mesh->beginModel();
  mesh->addSubModel(vertices, triangles);
  mesh->endModel();
  return mesh;
}

/// The FCL geometry of a shape; the test meshes are boxes of known size.
Geometry oracleGeometry(const CollisionShape& shape) {
  switch (shape.kind) {
    case CollisionShape::Kind::kBox:
      return std::make_shared<fcl::Boxd>(shape.size);
    case CollisionShape::Kind::kSphere:
      return std::make_shared<fcl::Sphered>(shape.size.x());
    case CollisionShape::Kind::kCylinder:
      return std::make_shared<fcl::Cylinderd>(shape.size.x(), shape.size.y());
    case CollisionShape::Kind::kMesh:
      break;
  }
  const std::string file = shape.mesh.filename().string();
  const Eigen::Vector3d raw = file == "unit_box.stl" ? Eigen::Vector3d(1, 1, 1)
                              : file == "box_cm.dae" ? Eigen::Vector3d(0.1, 0.2, 0.3)
                                                     : Eigen::Vector3d::Zero();
  EXPECT_FALSE(raw.isZero()) << "no oracle for mesh " << file;
  return boxMesh(raw.cwiseProduct(shape.mesh_scale));
}

/// A body of the oracle: its shapes in their body frame.
struct OracleBody {
  std::string name;
  std::vector<std::pair<Geometry, Eigen::Isometry3d>> parts;  ///< geometry, pose in body frame
  std::function<Eigen::Isometry3d(const RobotData&)> pose;    ///< body frame in the world
  LinkId link = -1;                                           ///< links only
  std::string holder;                                         ///< held objects only
  bool fixed = false;                                         ///< fixed objects only
};

/// The hand links of the test robot's manipulators, written out: a held object is not checked
/// against them.
std::set<std::string> handOf(const std::string& manipulator) {
  const std::string s = manipulator == "L" ? "l_" : "r_";
  return {s + "link3", s + "flange", s + "tcp", s + "finger"};
}

/// Every pair of bodies, tested one by one with FCL.
class Oracle {
 public:
  Oracle(const RobotModel& robot, const Scene& scene) : robot_(robot) {
    for (LinkId id = 0; id < static_cast<LinkId>(robot.links().size()); ++id) {
      const Link& link = robot.links()[id];
      if (link.collisions.empty()) continue;
      OracleBody body;
      body.name = link.name;
      body.pose = [id](const RobotData& d) { return d.link_poses[id]; };
      body.link = id;
      for (const CollisionShape& shape : link.collisions) {
        body.parts.emplace_back(oracleGeometry(shape), shape.origin);
      }
      bodies_.push_back(std::move(body));
    }
    for (const SceneObject& object : scene.objects) {
      OracleBody body;
      body.name = object.name;
      body.parts.emplace_back(oracleGeometry(object.shape), Eigen::Isometry3d::Identity());
      if (object.held_by) {
        const Manipulator* m = robot.findManipulator(*object.held_by);
        body.pose = [&robot, m, grasp = object.grasp](const RobotData& d) {
          return tcpPose(robot, d, *m) * grasp;
        };
        body.holder = *object.held_by;
      } else {
        body.pose = [pose = object.pose](const RobotData&) { return pose; };
        body.fixed = true;
      }
      bodies_.push_back(std::move(body));
    }
  }

  const std::vector<OracleBody>& bodies() const { return bodies_; }

  /// Whether the documented rules check the pair.
  bool checked(const OracleBody& a, const OracleBody& b) const {
    if (a.fixed && b.fixed) return false;
    if (a.link >= 0 && b.link >= 0) return !robot_.collisionDisabled(a.link, b.link);
    if (!a.holder.empty() && b.link >= 0) return !handOf(a.holder).count(b.name);
    if (!b.holder.empty() && a.link >= 0) return !handOf(b.holder).count(a.name);
    return true;
  }

  /// Whether the two bodies touch (FCL's own GJK: not the libccd solver under test).
  bool collide(const RobotData& d, const OracleBody& a, const OracleBody& b) const {
    for (const auto& [ga, pa] : a.parts) {
      for (const auto& [gb, pb] : b.parts) {
        fcl::CollisionObjectd oa(ga, a.pose(d) * pa), ob(gb, b.pose(d) * pb);
        fcl::CollisionRequestd request;
        request.gjk_solver_type = fcl::GST_INDEP;
        fcl::CollisionResultd result;
        if (fcl::collide(&oa, &ob, request, result) > 0) return true;
      }
    }
    return false;
  }

  /// The distance between two bodies, 0 when they overlap.
  double distance(const RobotData& d, const OracleBody& a, const OracleBody& b) const {
    double best = std::numeric_limits<double>::infinity();
    for (const auto& [ga, pa] : a.parts) {
      for (const auto& [gb, pb] : b.parts) {
        fcl::CollisionObjectd oa(ga, a.pose(d) * pa), ob(gb, b.pose(d) * pb);
        fcl::DistanceRequestd request;
        request.gjk_solver_type = fcl::GST_INDEP;
        request.distance_tolerance = 1e-9;
        fcl::DistanceResultd result;
        fcl::distance(&oa, &ob, request, result);
        best = std::min(best, std::max(0.0, result.min_distance));
      }
    }
    return best;
  }

  const OracleBody& body(const std::string& name) const {
    return *std::find_if(bodies_.begin(), bodies_.end(),
                         [&](const OracleBody& b) { return b.name == name; });
  }

  /// Colliding checked pairs (in body order) and the minimum distance over checked pairs.
  std::pair<std::vector<NamePair>, double> check(const RobotData& d) const {
    std::vector<NamePair> pairs;
    double min_distance = std::numeric_limits<double>::infinity();
    for (std::size_t i = 0; i < bodies_.size(); ++i) {
      for (std::size_t j = i + 1; j < bodies_.size(); ++j) {
        if (!checked(bodies_[i], bodies_[j])) continue;
        if (collide(d, bodies_[i], bodies_[j]))
          pairs.emplace_back(bodies_[i].name, bodies_[j].name);
        min_distance = std::min(min_distance, distance(d, bodies_[i], bodies_[j]));
      }
    }
    return {pairs, min_distance};
  }

 private:
  const RobotModel& robot_;
  std::vector<OracleBody> bodies_;
};

std::vector<NamePair> namesOf(const std::vector<BodyPair>& pairs) {
  std::vector<NamePair> names;
  for (const BodyPair& p : pairs) names.emplace_back(p.name_a, p.name_b);
  return names;
}

// ---- fixtures ----------------------------------------------------------------------------

class CollisionTest : public ::testing::Test {
 protected:
  const RobotModel robot_ = twoArms();
  const Scene scene_ = twoArmsScene();
  const CollisionModel model_{robot_, scene_};
  CollisionData data_{model_};
  RobotData robot_data_{robot_};
  const Oracle oracle_{robot_, scene_};

  /// Forward kinematics at q.
  const RobotData& at(const Eigen::VectorXd& q) {
    forwardKinematics(robot_, robot_data_, q);
    return robot_data_;
  }
};

TEST_F(CollisionTest, BodiesAreLinksWithGeometryThenObjects) {
  std::vector<std::string> names;
  for (const CollisionBody& body : model_.bodies()) names.push_back(body.name);
  EXPECT_THAT(
      names, ::testing::ElementsAre("base", "l_link1", "l_link2", "l_link3", "l_flange", "l_finger",
                                    "r_link1", "r_link2", "r_link3", "r_flange", "r_finger",
                                    "Table", "Pillar", "Ball", "Stick", "Block"));
  const CollisionBody& stick = model_.bodies()[*model_.findBody("Stick")];
  EXPECT_EQ(stick.kind, CollisionBody::Kind::kHeldObject);
  EXPECT_EQ(stick.link, *robot_.findLink("l_tcp"));
  EXPECT_EQ(stick.holder, 0);
  EXPECT_EQ(stick.object, 3);
  EXPECT_EQ(model_.bodies()[*model_.findBody("Ball")].kind, CollisionBody::Kind::kFixedObject);
  EXPECT_EQ(model_.bodies()[*model_.findBody("l_flange")].shape_count, 1);
  EXPECT_FALSE(model_.findBody("l_tcp"));  // no geometry
}

TEST_F(CollisionTest, ChecksThePairsTheRulesSay) {
  int checked = 0;
  const auto& bodies = oracle_.bodies();
  for (std::size_t a = 0; a < bodies.size(); ++a) {
    for (std::size_t b = 0; b < bodies.size(); ++b) {
      if (a == b) continue;
      const bool expected = oracle_.checked(bodies[a], bodies[b]);
      EXPECT_EQ(model_.pairChecked(a, b), expected) << bodies[a].name << " " << bodies[b].name;
      checked += expected && a < b;
    }
  }
  EXPECT_EQ(model_.checkedPairCount(), checked);
  const auto pair = [&](const char* a, const char* b) {
    return model_.pairChecked(*model_.findBody(a), *model_.findBody(b));
  };
  EXPECT_FALSE(pair("base", "l_link1"));       // adjacent
  EXPECT_FALSE(pair("l_flange", "l_finger"));  // adjacent
  EXPECT_TRUE(pair("l_link3", "l_finger"));    // the flange between them has geometry
  EXPECT_FALSE(pair("l_link3", "r_link3"));    // disabled in the setup
  EXPECT_TRUE(pair("l_link1", "r_link1"));
  EXPECT_FALSE(pair("Stick", "l_finger"));  // the holder's hand
  EXPECT_FALSE(pair("Stick", "l_link3"));
  EXPECT_TRUE(pair("Stick", "l_link2"));
  EXPECT_TRUE(pair("Stick", "r_finger"));
  EXPECT_TRUE(pair("Stick", "Block"));
  EXPECT_TRUE(pair("Stick", "Table"));
  EXPECT_FALSE(pair("Table", "Pillar"));  // both fixed
}

TEST_F(CollisionTest, AgreesWithPlainFclAtRandomConfigurations) {
  Rng rng(7);
  int colliding = 0;
  for (int i = 0; i < 300; ++i) {
    const RobotData& d = at(randomConfiguration(robot_, rng));
    const auto [pairs, min_distance] = oracle_.check(d);
    const CollisionReport report = checkCollisions(model_, data_, d);
    ASSERT_EQ(namesOf(report.colliding), pairs) << "configuration " << i;
    ASSERT_EQ(inCollision(model_, data_, d), !pairs.empty()) << "configuration " << i;
    ASSERT_NEAR(report.min_distance, min_distance, kGjkTolerance) << "configuration " << i;
    const DistanceResult closest = minimumDistance(model_, data_, d);
    ASSERT_EQ(closest.distance, report.min_distance);  // pairs are measured in one order
    EXPECT_NEAR(distance(model_, data_, d, closest.a, closest.b), closest.distance, 1e-12);
    if (closest.distance > 0) {  // in contact, any touching pair may be named
      EXPECT_EQ(closest.a, report.closest.a);
      EXPECT_EQ(closest.b, report.closest.b);
    }
    colliding += !pairs.empty();
  }
  EXPECT_GT(colliding, 60);  // both outcomes are well represented
  EXPECT_LT(colliding, 240);
}

TEST_F(CollisionTest, PairDistancesAgreeWithPlainFcl) {
  Rng rng(8);
  const std::vector<NamePair> pairs = {
      {"Stick", "Ball"},   {"Block", "Pillar"},   {"l_flange", "Table"}, {"r_flange", "l_link2"},
      {"base", "l_link1"}, {"Stick", "l_finger"}, {"Table", "Ball"}};
  for (int i = 0; i < 100; ++i) {
    const RobotData& d = at(randomConfiguration(robot_, rng));
    for (const auto& [a, b] : pairs) {
      ASSERT_NEAR(distance(model_, data_, d, a, b),
                  oracle_.distance(d, oracle_.body(a), oracle_.body(b)), kGjkTolerance)
          << a << " " << b << " at configuration " << i;
    }
  }
}

TEST_F(CollisionTest, SkipsAdjacentLinksAndTheHoldersHand) {
  const RobotData& d = at(robot_.startConfiguration());
  const auto touches = [&](const char* a, const char* b) {
    return oracle_.collide(d, oracle_.body(a), oracle_.body(b));
  };
  // These pairs touch by construction at every configuration ...
  ASSERT_TRUE(touches("base", "l_link1"));
  ASSERT_TRUE(touches("l_link1", "l_link2"));
  ASSERT_TRUE(touches("Stick", "l_flange"));
  ASSERT_TRUE(touches("Block", "r_flange"));
  // ... and are never reported.
  EXPECT_FALSE(inCollision(model_, data_, d));
  EXPECT_TRUE(checkCollisions(model_, data_, d).colliding.empty());
  EXPECT_EQ(distance(model_, data_, d, "base", "l_link1"), 0);
  EXPECT_GT(minimumDistance(model_, data_, d).distance, 0);
}

TEST_F(CollisionTest, SkipsTheSetupsDisabledPairs) {
  const RobotModel all_pairs_robot = twoArms("two_arms_all_pairs.yaml");
  const CollisionModel all_pairs(all_pairs_robot, scene_);
  CollisionData all_pairs_data(all_pairs);
  EXPECT_EQ(all_pairs.checkedPairCount(), model_.checkedPairCount() + 1);
  const NamePair disabled{"l_link3", "r_link3"};
  Rng rng(9);
  int seen = 0;
  for (int i = 0; i < 3000 && seen < 5; ++i) {
    const RobotData& d = at(randomConfiguration(robot_, rng));
    std::vector<NamePair> expected =
        namesOf(checkCollisions(all_pairs, all_pairs_data, d).colliding);
    const auto it = std::find(expected.begin(), expected.end(), disabled);
    if (it == expected.end()) continue;
    ++seen;
    expected.erase(it);
    EXPECT_EQ(namesOf(checkCollisions(model_, data_, d).colliding), expected);
  }
  EXPECT_EQ(seen, 5);
}

TEST_F(CollisionTest, HeldObjectsMoveWithTheirTcp) {
  // Put the left TCP inside the Ball: the Stick (and nothing else of the arm) then touches it.
  Rng rng(10);
  const OracleBody& stick = oracle_.body("Stick");
  const FrameRef stick_frame = *findFrame(robot_, scene_, "Stick");
  const BodyId stick_id = *model_.findBody("Stick");
  const BodyId ball = *model_.findBody("Ball");
  int touching = 0;
  for (int i = 0; i < 2000; ++i) {
    const RobotData& d = at(randomConfiguration(robot_, rng));
    ASSERT_TRUE(framePose(d, stick_frame).isApprox(stick.pose(d), 1e-12));
    const CollisionReport report = checkCollisions(model_, data_, d);
    const bool reported =
        std::any_of(report.colliding.begin(), report.colliding.end(),
                    [&](const BodyPair& p) { return p.a == ball && p.b == stick_id; });
    ASSERT_EQ(reported, oracle_.collide(d, stick, oracle_.body("Ball")));
    touching += reported;
  }
  EXPECT_GT(touching, 5);
}

TEST_F(CollisionTest, DistancesOfSimpleShapesAreExact) {
  Scene scene;
  const auto add = [&](const char* name, CollisionShape::Kind kind, Eigen::Vector3d size,
                       Eigen::Vector3d at) {
    SceneObject object;
    object.name = name;
    object.shape.kind = kind;
    object.shape.size = size;
    object.pose.translation() = at;
    scene.objects.push_back(object);
  };
  add("A", CollisionShape::Kind::kSphere, {0.1, 0, 0}, {2, 0, 0});
  add("B", CollisionShape::Kind::kSphere, {0.2, 0, 0}, {2, 1, 0});
  add("C", CollisionShape::Kind::kBox, {0.2, 0.2, 0.2}, {2, -1, 0});
  add("D", CollisionShape::Kind::kCylinder, {0.1, 1.0, 0}, {3, 0, 0});
  add("E", CollisionShape::Kind::kSphere, {0.5, 0, 0}, {2.3, 0, 0});
  const CollisionModel model(robot_, scene);
  CollisionData data(model);
  const RobotData& d = at(robot_.startConfiguration());
  EXPECT_NEAR(distance(model, data, d, "A", "B"), 0.7, 1e-12);  // closed-form sphere pairs
  EXPECT_NEAR(distance(model, data, d, "A", "C"), 0.8, 1e-12);
  EXPECT_NEAR(distance(model, data, d, "A", "D"), 0.8, 1e-12);
  // GJK
  EXPECT_NEAR(distance(model, data, d, "C", "D"), std::hypot(0.9, 0.9) - 0.1, 1e-8);
  EXPECT_EQ(distance(model, data, d, "A", "E"), 0);  // overlapping: 0, not negative
  // fixed objects are checked against the 11 links only
  EXPECT_EQ(model.checkedPairCount(), CollisionModel(robot_).checkedPairCount() + 5 * 11);
}

TEST_F(CollisionTest, AllowedContactsInterpenetrateUpToTheirDepthOnly) {
  // Block (a 6 cm cube held by R) and a fixed 10 cm cube placed 3 mm into it along world x.
  const RobotData& d = at(robot_.startConfiguration());
  const Eigen::Isometry3d block = d.link_poses[robot_.findManipulator("R")->tip] *
                                  robot_.findManipulator("R")->tcp *
                                  scene_.findObject("Block")->grasp;
  Scene scene = scene_;
  SceneObject wall;
  wall.name = "Wall";
  wall.shape.kind = CollisionShape::Kind::kBox;
  wall.shape.size = {0.1, 0.1, 0.1};
  wall.pose.linear() = block.linear();
  wall.pose.translation() = block * Eigen::Vector3d(0.03 + 0.05 - 0.003, 0, 0);
  scene.objects.push_back(wall);
  const auto collides = [&](const std::vector<AllowedContact>& allowed) {
    const CollisionModel model(robot_, scene, allowed);
    CollisionData data(model);
    const CollisionReport report = checkCollisions(model, data, d);
    const bool any = inCollision(model, data, d);
    EXPECT_EQ(any, report.inCollision());
    const auto names = namesOf(report.colliding);
    return std::find(names.begin(), names.end(), NamePair{"Block", "Wall"}) != names.end() ||
           std::find(names.begin(), names.end(), NamePair{"Wall", "Block"}) != names.end();
  };
  EXPECT_TRUE(collides({}));
  {
    const CollisionModel model(robot_, scene);
    CollisionData data(model);
    EXPECT_NEAR(penetrationDepth(model, data, d, *model.findBody("Block"), *model.findBody("Wall")),
                0.003, 1e-6);
    EXPECT_EQ(penetrationDepth(model, data, d, *model.findBody("Ball"), *model.findBody("Wall")),
              0);
  }
  EXPECT_FALSE(collides({{"Block", "Wall", 0.005}}));
  EXPECT_FALSE(collides({{"Wall", "Block", 0.005}}));  // either order
  EXPECT_TRUE(collides({{"Block", "Wall", 0.001}}));   // 3 mm is deeper than 1 mm
  EXPECT_TRUE(collides({{"Stick", "Wall", 0.005}}));   // another pair
  // a group names the links its joints move; the model reports what is allowed
  const CollisionModel grouped(robot_, scene, {{"R", "Wall", 0.002}});
  const BodyId wall_id = *grouped.findBody("Wall");
  EXPECT_DOUBLE_EQ(grouped.allowedDepth(*grouped.findBody("r_link2"), wall_id), 0.002);
  EXPECT_LT(grouped.allowedDepth(*grouped.findBody("l_link2"), wall_id), 0);
  EXPECT_LT(grouped.allowedDepth(*grouped.findBody("Block"), wall_id), 0);
  EXPECT_TRUE(namesContactSide(robot_, scene, "GL"));
  EXPECT_TRUE(namesContactSide(robot_, scene, "Wall"));
  EXPECT_FALSE(namesContactSide(robot_, scene, "Nothing"));
  EXPECT_THROW(CollisionModel(robot_, scene, {{"Nothing", "Wall", 0.01}}), UsageError);
}

TEST_F(CollisionTest, MeshesKeepTheirScaleUnitsAndUpAxis) {
  // The right flange is box_cm.dae (10 x 20 x 30 cm, Z up) scaled by (0.8, 0.4, 0.1) in the
  // URDF: 8 x 8 x 3 cm. Probe spheres of radius 1 cm, 10 cm from its centre along y and z.
  const RobotData& d = at(robot_.startConfiguration());
  const Eigen::Isometry3d centre =
      d.link_poses[*robot_.findLink("r_flange")] * Eigen::Translation3d(0, 0, 0.01);
  Scene scene;
  for (int axis : {1, 2}) {
    SceneObject probe;
    probe.name = axis == 1 ? "ProbeY" : "ProbeZ";
    probe.shape.kind = CollisionShape::Kind::kSphere;
    probe.shape.size.x() = 0.01;
    probe.pose = centre * Eigen::Translation3d(0.1 * Eigen::Vector3d::Unit(axis));
    scene.objects.push_back(probe);
  }
  const CollisionModel model(robot_, scene);
  CollisionData data(model);
  EXPECT_NEAR(distance(model, data, d, "r_flange", "ProbeY"), 0.1 - 0.04 - 0.01, 1e-6);
  EXPECT_NEAR(distance(model, data, d, "r_flange", "ProbeZ"), 0.1 - 0.015 - 0.01, 1e-6);
}

TEST_F(CollisionTest, RobotAloneChecksSelfCollision) {
  const CollisionModel model(robot_);
  CollisionData data(model);
  EXPECT_EQ(model.bodies().size(), 11u);
  Rng rng(11);
  for (int i = 0; i < 100; ++i) {
    const RobotData& d = at(randomConfiguration(robot_, rng));
    std::vector<NamePair> expected;
    for (const NamePair& pair : oracle_.check(d).first) {
      if (model.findBody(pair.first) && model.findBody(pair.second)) expected.push_back(pair);
    }
    ASSERT_EQ(namesOf(checkCollisions(model, data, d).colliding), expected);
  }
}

TEST_F(CollisionTest, ThreadsShareTheModel) {
  Rng rng(12);
  std::vector<Eigen::VectorXd> qs;
  std::vector<char> expected;
  for (int i = 0; i < 200; ++i) {
    qs.push_back(randomConfiguration(robot_, rng));
    expected.push_back(inCollision(model_, data_, at(qs.back())));
  }
  std::vector<std::vector<char>> results(2);
  std::vector<std::thread> threads;
  for (auto& result : results) {
    threads.emplace_back([&] {
      CollisionData data(model_);
      RobotData robot_data(robot_);
      for (const Eigen::VectorXd& q : qs) {
        forwardKinematics(robot_, robot_data, q);
        result.push_back(inCollision(model_, data, robot_data));
      }
    });
  }
  for (std::thread& t : threads) t.join();
  EXPECT_EQ(results[0], expected);
  EXPECT_EQ(results[1], expected);
}

TEST_F(CollisionTest, RefusesMisuse) {
  const RobotData& d = at(robot_.startConfiguration());
  const CollisionModel other(robot_);
  EXPECT_THROW(inCollision(other, data_, d), UsageError);
  EXPECT_THROW(distance(model_, data_, d, "Stick", "Nothing"), UsageError);
  EXPECT_THROW(distance(model_, data_, d, 0, 99), UsageError);
  const RobotModel bimanual = RobotModel::load(sourcePath("data/robots/bimanual_lwr.yaml"));
  EXPECT_THROW(inCollision(model_, data_, RobotData(bimanual)), UsageError);
}

TEST(CollisionModelTest, ValidatesTheScene) {
  const RobotModel robot = twoArms();
  try {
    CollisionModel(robot, loadScene(test_support::testScene("bad/held_by_unknown.yaml")));
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 4);
    EXPECT_EQ(e.key(), "held_by");
  }
}

TEST(CollisionModelTest, RefusesAnUnreadableMesh) {
  const RobotModel robot = RobotModel::loadUrdf(collisionData("bad_mesh.urdf"));
  try {
    CollisionModel{robot};
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.where().file, HasSubstr("not_a_mesh.stl"));
    EXPECT_THAT(e.problem(), HasSubstr("cannot read mesh"));
  }
}

TEST(CollisionModelTest, BimanualRobotIsFreeAtItsKitchenStart) {
  const RobotModel robot = RobotModel::load(sourcePath("data/robots/bimanual_lwr.yaml"));
  for (const char* name : {"kitchen.yaml", "kitchen_demo.yaml"}) {
    const Scene scene = loadScene(sourcePath("data/scenes/") / name);
    const CollisionModel model(robot, scene);
    CollisionData data(model);
    RobotData robot_data(robot);
    forwardKinematics(robot, robot_data, startConfiguration(robot, scene));
    const CollisionReport report = checkCollisions(model, data, robot_data);
    EXPECT_TRUE(report.colliding.empty()) << name << ": " << report.colliding.front().name_a
                                          << " / " << report.colliding.front().name_b;
    EXPECT_GT(report.min_distance, 0) << name;
    EXPECT_FALSE(model.pairChecked(*model.findBody("Bottle"), *model.findBody("left_palm")));
    EXPECT_TRUE(model.pairChecked(*model.findBody("Bottle"), *model.findBody("right_palm")));
    EXPECT_TRUE(model.pairChecked(*model.findBody("Bottle"), *model.findBody("left_link_6")));
  }
}

TEST(CollisionModelTest, RepeatedDistanceQueriesOnPrimitivesAllocateNothing) {
  const RobotModel robot = RobotModel::load(sourcePath("data/robots/bimanual_lwr.yaml"));
  const Scene scene = loadScene(sourcePath("data/scenes/kitchen.yaml"));
  const CollisionModel model(robot, scene);
  CollisionData data(model);
  RobotData robot_data(robot);
  forwardKinematics(robot, robot_data, startConfiguration(robot, scene));
  minimumDistance(model, data, robot_data);
  const std::size_t before = stratagem::testing::allocationCount();
  for (int i = 0; i < 10; ++i) minimumDistance(model, data, robot_data);
  EXPECT_EQ(stratagem::testing::allocationCount(), before);
}

}  // namespace
}  // namespace stratagem::robot
