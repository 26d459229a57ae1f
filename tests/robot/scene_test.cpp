#include "stratagem/robot/scene.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "collision_support.h"
#include "stratagem/core/pose.h"
#include "stratagem/robot/collision.h"
#include "stratagem/robot/kinematics.h"
#include "stratagem/yaml_io/yaml_reader.h"
#include "temp_dir.h"

namespace stratagem::robot {
namespace {

using test_support::collisionData;
using test_support::sourcePath;
using test_support::testScene;
using test_support::twoArms;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

Eigen::Isometry3d pose(const Eigen::Vector3d& xyz, const Eigen::Vector3d& rpy_deg) {
  return Pose{xyz, rpy_deg}.toIsometry();
}

TEST(SceneTest, LoadsKitchen) {
  const Scene scene = loadScene(sourcePath("data/scenes/kitchen.yaml"));
  EXPECT_THAT(scene.file, HasSubstr("kitchen.yaml"));
  ASSERT_EQ(scene.objects.size(), 5u);
  const SceneObject& table = scene.objects[0];
  EXPECT_EQ(table.name, "Table");
  EXPECT_EQ(table.shape.kind, CollisionShape::Kind::kBox);
  EXPECT_EQ(table.shape.size, Eigen::Vector3d(0.6, 1.2, 0.04));
  EXPECT_TRUE(table.pose.isApprox(pose({0.6, 0, 0.73}, {0, 0, 0})));
  EXPECT_FALSE(table.held_by);
  EXPECT_TRUE(table.features.at("top").isApprox(pose({0, 0, 0.02}, {0, 0, 0})));
  EXPECT_EQ(table.where.line, 6);
  const SceneObject& cup = *scene.findObject("Cup");
  EXPECT_EQ(cup.shape.kind, CollisionShape::Kind::kCylinder);
  EXPECT_EQ(cup.shape.size, Eigen::Vector3d(0.04, 0.10, 0));
  EXPECT_EQ(cup.held_by, "H2");
  EXPECT_GT(cup.held_by_where.line, cup.where.line);
  EXPECT_TRUE(cup.grasp.isApprox(pose({0, 0, 0}, {-90, 0, 0})));
  EXPECT_EQ(scene.findObject("Bottle")->held_by, "H1");
  EXPECT_EQ(scene.findObject("Glass"), nullptr);
  EXPECT_TRUE(scene.start_deg.empty());
}

TEST(SceneTest, AcceptsEveryForm) {
  const Scene scene = loadScene(testScene("accepted_forms.yaml"));
  ASSERT_EQ(scene.objects.size(), 4u);
  const SceneObject& ball = *scene.findObject("Ball");
  EXPECT_EQ(ball.shape.kind, CollisionShape::Kind::kSphere);
  EXPECT_EQ(ball.shape.size.x(), 0.5);
  EXPECT_TRUE(ball.shape.origin.isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_TRUE(ball.pose.isApprox(pose({0, 0, 0}, {0, 0, 90})));
  const SceneObject& stick = *scene.findObject("Stick");
  EXPECT_EQ(stick.shape.size, Eigen::Vector3d(0.02, 0.2, 0));
  EXPECT_EQ(stick.held_by, "L");
  EXPECT_TRUE(stick.grasp.isApprox(Eigen::Isometry3d::Identity()));
  const SceneObject& cup = *scene.findObject("Cup");
  EXPECT_TRUE(cup.features.at("base").isApprox(Eigen::Isometry3d::Identity()));
  EXPECT_TRUE(cup.grasp.isApprox(pose({0, 0, 0.06}, {0, 90, 0})));
  ASSERT_EQ(scene.start_deg.size(), 2u);
  EXPECT_EQ(scene.start_deg[0].group, "GL");
  EXPECT_THAT(scene.start_deg[1].values, ElementsAre(10, -20, 30.5));
  EXPECT_EQ(scene.start_deg[1].where.line, 21);
}

TEST(SceneTest, StartOverridesTheRobotsGroups) {
  const RobotModel robot = twoArms();
  const Scene scene = loadScene(testScene("accepted_forms.yaml"));
  validateScene(scene, robot);
  const Eigen::VectorXd q = startConfiguration(robot, scene);
  Eigen::VectorXd expected = robot.startConfiguration();
  expected[robot.findHand("GL")->q_indices[0]] = degToRad(45);
  const std::vector<int>& right = robot.findManipulator("R")->q_indices;
  expected[right[0]] = degToRad(10);
  expected[right[1]] = degToRad(-20);
  expected[right[2]] = degToRad(30.5);
  EXPECT_TRUE(q.isApprox(expected));
  EXPECT_TRUE(startConfiguration(robot, Scene{}).isApprox(robot.startConfiguration()));
}

TEST(SceneTest, ExampleScenesFitTheirRobots) {
  const RobotModel bimanual = RobotModel::load(sourcePath("data/robots/bimanual_lwr.yaml"));
  for (const char* name : {"kitchen.yaml", "kitchen_demo.yaml"}) {
    EXPECT_NO_THROW(validateScene(loadScene(sourcePath("data/scenes/") / name), bimanual)) << name;
  }
  const Scene demo = loadScene(sourcePath("data/scenes/kitchen_demo.yaml"));
  const Eigen::VectorXd q = startConfiguration(bimanual, demo);
  const std::vector<int>& g2 = bimanual.findHand("G2")->q_indices;
  EXPECT_NEAR(q[g2[5]], degToRad(40), 1e-12);
  const RobotModel arm = RobotModel::load(sourcePath("data/robots/arm6_ft_hand.yaml"));
  EXPECT_NO_THROW(validateScene(loadScene(sourcePath("data/scenes/table_grasp.yaml")), arm));
}

/// A malformed scene file and what its error must say.
struct BadScene {
  const char* file;          ///< under tests/data/scenes/bad/, without ".yaml"
  int line;                  ///< 1-based line of the error
  const char* key;           ///< the key the error names
  const char* problem;       ///< a part of the problem text
  bool needs_robot = false;  ///< found by validateScene (two_arms robot), not by loadScene
};

void PrintTo(const BadScene& bad, std::ostream* out) { *out << bad.file; }

const BadScene kBadScenes[] = {
    {"unknown_top_key", 2, "obstacles", "unknown key"},
    {"unknown_object_key", 4, "colour", "unknown key"},
    {"unknown_shape_key", 3, "height", "unknown key"},
    {"wrong_type_pose", 3, "pose", "expected a mapping"},
    {"wrong_type_radius", 4, "radius", "expected a number"},
    {"wrong_type_objects", 1, "objects", "expected a mapping of object names"},
    {"wrong_type_held_by", 4, "held_by", "expected a string"},
    {"wrong_type_features", 4, "features", "expected a mapping of feature names"},
    {"root_not_mapping", 1, "", "expected a mapping"},
    {"object_without_body", 2, "Cup", "expected a mapping"},
    {"negative_extent", 3, "box", "positive"},
    {"zero_radius", 3, "radius", "positive"},
    {"zero_length", 3, "length", "positive"},
    {"infinite_extent", 3, "box", "finite"},
    {"box_two_extents", 3, "box", "3 extents"},
    {"unknown_shape", 3, "cone", "unknown shape"},
    {"two_shapes", 3, "shape", "a shape is one of"},
    {"missing_shape", 3, "shape", "missing required key"},
    {"missing_radius", 3, "radius", "missing required key"},
    {"grasp_without_held_by", 4, "grasp", "grasp without held_by"},
    {"duplicate_object", 4, "Cup", "duplicate object name"},
    {"duplicate_feature", 6, "top", "duplicate feature name"},
    {"duplicate_key", 5, "pose", "duplicate key"},
    {"feature_with_dot", 5, "rim.left", "may not contain '.'"},
    {"object_with_dot", 2, "Cup.big", "may not contain '.'"},
    {"object_named_world", 2, "world", "reserved"},
    {"bad_pose_length", 4, "xyz", "expected 3 values"},
    {"start_not_list", 2, "L", "expected a list of numbers"},
    {"start_not_number", 2, "L", "expected a number"},
    {"start_infinite", 2, "L", "finite"},
    {"syntax_error", 4, "", "YAML syntax error"},
    {"empty", 1, "", "empty scene file"},
    {"held_by_unknown", 4, "held_by", "names no manipulator", true},
    {"object_named_like_link", 2, "base", "also a link", true},
    {"object_named_like_manipulator", 2, "L", "also a link", true},
    {"start_unknown_group", 3, "Q", "unknown group", true},
    {"start_wrong_length", 2, "R", "expected 3 values", true},
    {"start_outside_limits", 2, "L", "outside its limits", true},
};

class BadSceneTest : public ::testing::TestWithParam<BadScene> {};

TEST_P(BadSceneTest, IsRefusedWithLineAndKey) {
  const BadScene& bad = GetParam();
  const auto file = testScene(std::string("bad/") + bad.file + ".yaml");
  try {
    const Scene scene = loadScene(file);
    ASSERT_TRUE(bad.needs_robot) << "loaded without error";
    validateScene(scene, twoArms());
    FAIL() << "validated without error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, file.string());
    EXPECT_EQ(e.where().line, bad.line) << e.what();
    EXPECT_GT(e.where().column, 0) << e.what();
    EXPECT_EQ(e.key(), bad.key) << e.what();
    EXPECT_THAT(e.problem(), HasSubstr(bad.problem));
  }
}

INSTANTIATE_TEST_SUITE_P(Files, BadSceneTest, ::testing::ValuesIn(kBadScenes),
                         [](const auto& info) { return std::string(info.param.file); });

TEST(SceneTest, EveryBadFileIsTested) {
  std::set<std::string> files, tested;
  for (const auto& entry : std::filesystem::directory_iterator(testScene("bad"))) {
    files.insert(entry.path().stem().string());
  }
  for (const BadScene& bad : kBadScenes) tested.insert(bad.file);
  EXPECT_EQ(files, tested);
}

TEST(SceneTest, MissingFileIsRefused) {
  EXPECT_THROW(loadScene(collisionData("no_such_scene.yaml")), InputError);
}

TEST(SceneTest, HeldByValueIsNamed) {
  try {
    validateScene(loadScene(testScene("bad/held_by_unknown.yaml")), twoArms());
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.value(), "H9");
    EXPECT_THAT(e.problem(), HasSubstr("(L, R)"));
  }
}

/// The scene written inline under `scene:` in a document named demo.yaml.
Scene inlineScene(const std::string& text) {
  const yaml_io::Document doc{"demo.yaml", {}, YAML::Load(text)};
  return readScene(yaml_io::MapReader(yaml_io::Field::root(doc), {"scene"}).required("scene"));
}

TEST(SceneTest, ReadsAnInlineScene) {
  const Scene scene = inlineScene(
      "scene:\n  objects:\n    Cup:\n      shape: {cylinder: {radius: 0.04, length: 0.1}}\n"
      "      held_by: H2\n  start_deg: {H2: [1, 2]}\n");
  EXPECT_EQ(scene.file, "demo.yaml");
  ASSERT_EQ(scene.objects.size(), 1u);
  EXPECT_EQ(scene.objects[0].where.line, 3);
  EXPECT_EQ(scene.objects[0].held_by, "H2");
  EXPECT_THAT(scene.start_deg[0].values, ElementsAre(1, 2));
  try {
    inlineScene("scene:\n  objects:\n    Cup: {shape: {box: [1, 1, 1]}, colour: red}\n");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().file, "demo.yaml");
    EXPECT_EQ(e.where().line, 3);
    EXPECT_EQ(e.key(), "colour");
  }
  EXPECT_THROW(inlineScene("scene: [1, 2]\n"), InputError);
}

void expectSameObject(const SceneObject& a, const SceneObject& b) {
  SCOPED_TRACE(a.name);
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.shape.kind, b.shape.kind);
  EXPECT_EQ(a.shape.size, b.shape.size);
  EXPECT_TRUE(a.pose.isApprox(b.pose, 1e-12));
  ASSERT_EQ(a.features.size(), b.features.size());
  for (const auto& [name, frame] : a.features) {
    EXPECT_TRUE(frame.isApprox(b.features.at(name), 1e-12)) << name;
  }
  EXPECT_EQ(a.held_by, b.held_by);
  EXPECT_TRUE(a.grasp.isApprox(b.grasp, 1e-12));
}

TEST(SceneTest, EmitsWhatItReads) {
  for (const auto& file :
       {sourcePath("data/scenes/kitchen_demo.yaml"), sourcePath("data/scenes/table_grasp.yaml"),
        testScene("accepted_forms.yaml")}) {
    SCOPED_TRACE(file.string());
    const Scene original = loadScene(file);
    YAML::Emitter out;
    out << YAML::BeginMap << YAML::Key << "scene" << YAML::Value;
    emitScene(out, original);
    out << YAML::EndMap;
    const Scene reread = inlineScene(out.c_str());
    ASSERT_EQ(original.objects.size(), reread.objects.size());
    for (std::size_t i = 0; i < original.objects.size(); ++i) {
      expectSameObject(original.objects[i], reread.objects[i]);
    }
    ASSERT_EQ(original.start_deg.size(), reread.start_deg.size());
    for (std::size_t i = 0; i < original.start_deg.size(); ++i) {
      EXPECT_EQ(original.start_deg[i].group, reread.start_deg[i].group);
      EXPECT_EQ(original.start_deg[i].values, reread.start_deg[i].values);
    }
  }
}

TEST(SceneTest, EmitsTheSceneFormat) {
  Scene scene;
  SceneObject ball;
  ball.name = "Ball";
  ball.shape.kind = CollisionShape::Kind::kSphere;
  ball.shape.size.x() = 0.5;
  ball.pose.translation() = Eigen::Vector3d(0, 0, 0.25);
  scene.objects.push_back(ball);
  YAML::Emitter out;
  emitScene(out, scene);
  EXPECT_EQ(std::string(out.c_str()),
            "objects:\n  Ball:\n    pose: {xyz: [0, 0, 0.25]}\n    shape: {sphere: {radius: 0.5}}");
  YAML::Emitter empty;
  emitScene(empty, Scene{});
  EXPECT_EQ(std::string(empty.c_str()), "{}");
  scene.objects[0].shape.kind = CollisionShape::Kind::kMesh;
  YAML::Emitter mesh;
  EXPECT_THROW(emitScene(mesh, scene), UsageError);
}

// ---- hostile input (fuzzing) --------------------------------------------------------------

/// A scene of tests/data/fuzz/scene/ and what its error must say.
struct FuzzScene {
  const char* file;     ///< without ".yaml"
  int line;             ///< 1-based line of the error
  const char* key;      ///< the key the error names
  const char* value;    ///< the value the error names
  const char* problem;  ///< a part of the problem text
};

void PrintTo(const FuzzScene& bad, std::ostream* out) { *out << bad.file; }

const FuzzScene kFuzzScenes[] = {
    // `robot check` segfaulted in FCL's broad phase (bounding volumes overflow) for this box
    {"far_box", 12, "xyz", "1e308", "workspace bound (at most 1000 m"},
    {"far_feature", 7, "xyz", "1e308", "workspace bound (at most 1000 m"},
    {"huge_box", 4, "box", "1e300", "beyond the workspace bound (at most 1000 m)"},
    {"infinite_rpy", 4, "rpy_deg", ".inf", "outside [-360, 360] degrees"},
    {"alias_bomb", 2, "", "", "at most 1000000 YAML nodes"},
};

class FuzzSceneTest : public ::testing::TestWithParam<FuzzScene> {};

TEST_P(FuzzSceneTest, IsRefusedWithLineKeyAndValue) {
  const FuzzScene& bad = GetParam();
  const auto file = sourcePath(std::string("tests/data/fuzz/scene/") + bad.file + ".yaml");
  try {
    loadScene(file);
    FAIL() << "loaded without error";
  } catch (const InputError& e) {
    SCOPED_TRACE(e.what());
    EXPECT_EQ(e.where().file, file.string());
    EXPECT_EQ(e.where().line, bad.line);
    EXPECT_GT(e.where().column, 0);
    EXPECT_EQ(e.key(), bad.key);
    EXPECT_EQ(e.value(), bad.value);
    EXPECT_THAT(e.problem(), HasSubstr(bad.problem));
  }
}

INSTANTIATE_TEST_SUITE_P(Files, FuzzSceneTest, ::testing::ValuesIn(kFuzzScenes),
                         [](const auto& info) { return std::string(info.param.file); });

TEST(SceneTest, EveryFuzzFindingIsTested) {
  std::set<std::string> files, tested;
  for (const auto& entry :
       std::filesystem::directory_iterator(sourcePath("tests/data/fuzz/scene"))) {
    files.insert(entry.path().stem().string());
  }
  for (const FuzzScene& bad : kFuzzScenes) tested.insert(bad.file);
  EXPECT_EQ(files, tested);
}

TEST(SceneTest, AnObjectAtTheWorkspaceBoundIsCheckedForCollisions) {
  // far_box.yaml with the box at the bound instead: loads, and `robot check` builds it.
  std::string text = test::readFile(sourcePath("tests/data/fuzz/scene/far_box.yaml"));
  text.replace(text.find("1e308"), 5, "-1000");
  const test::TempDir dir;
  const RobotModel robot = RobotModel::load(sourcePath("data/robots/bimanual_lwr.yaml"));
  const Scene scene = loadScene(dir.write("kitchen.yaml", text));
  validateScene(scene, robot);
  const CollisionModel collision(robot, scene);
  RobotData data(robot);
  forwardKinematics(robot, data, startConfiguration(robot, scene));
  CollisionData collision_data(collision);
  EXPECT_FALSE(checkCollisions(collision, collision_data, data).inCollision());
}

}  // namespace
}  // namespace stratagem::robot
