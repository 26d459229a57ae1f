#include "stratagem/robot/robot_model.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <set>

#include "kinematics_support.h"

namespace stratagem::robot {
namespace {

using namespace test_support;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

std::vector<std::string> linkNames(const RobotModel& model) {
  std::vector<std::string> names;
  for (const Link& link : model.links()) names.push_back(link.name);
  return names;
}

std::vector<std::string> jointNamesInTree(const RobotModel& model) {
  std::vector<std::string> names;
  for (const Joint& joint : model.joints()) names.push_back(joint.name);
  return names;
}

const Joint& joint(const RobotModel& model, const std::string& name) {
  return model.joints()[*model.findJoint(name)];
}

LinkId link(const RobotModel& model, const std::string& name) { return *model.findLink(name); }

// ---- the URDF tree ---------------------------------------------------------------------

TEST(RobotModelTest, OrdersTheTreeDepthFirstInDocumentOrder) {
  const RobotModel model = RobotModel::loadUrdf(writeArm());
  EXPECT_EQ(model.name(), "arm3");
  EXPECT_THAT(linkNames(model),
              ElementsAre("base", "l1", "l2", "l3", "tip", "finger_b", "finger_a", "finger_c"));
  EXPECT_THAT(jointNamesInTree(model),
              ElementsAre("j1", "j2", "j3", "tip_joint", "grip_b", "grip_a", "grip_c"));
  for (std::size_t j = 0; j < model.joints().size(); ++j) {
    EXPECT_EQ(model.joints()[j].child, static_cast<LinkId>(j + 1));
    EXPECT_LT(model.joints()[j].parent, model.joints()[j].child);
    EXPECT_EQ(model.links()[j + 1].parent_joint, static_cast<JointId>(j));
  }
  EXPECT_EQ(model.links()[0].parent_joint, -1);
  EXPECT_EQ(model.dof(), 4);
  EXPECT_THAT(model.jointNames(), ElementsAre("j1", "j2", "j3", "grip_b"));
  EXPECT_FALSE(model.findLink("nowhere"));
  EXPECT_FALSE(model.findJoint("nowhere"));
}

TEST(RobotModelTest, ReadsJointTypesAxesAndLimits) {
  const RobotModel model = RobotModel::loadUrdf(writeArm());
  const double inf = std::numeric_limits<double>::infinity();
  EXPECT_EQ(joint(model, "j1").type, JointType::kRevolute);
  EXPECT_EQ(joint(model, "j2").type, JointType::kContinuous);
  EXPECT_EQ(joint(model, "j3").type, JointType::kPrismatic);
  EXPECT_EQ(joint(model, "tip_joint").type, JointType::kFixed);
  EXPECT_TRUE(joint(model, "j2").axis.isApprox(Eigen::Vector3d(0, 1, 1).normalized()));
  EXPECT_EQ(model.lowerLimits(), (Eigen::Vector4d(-2, -inf, 0, 0)));
  EXPECT_EQ(model.upperLimits(), (Eigen::Vector4d(2, inf, 0.2, 1.5)));
  EXPECT_EQ(model.velocityLimits(), (Eigen::Vector4d(1.5, inf, 0.5, 2)));
  EXPECT_EQ(joint(model, "tip_joint").q_index, -1);
  EXPECT_EQ(joint(model, "grip_b").q_index, 3);
  const Eigen::Isometry3d origin = joint(model, "j3").origin;
  EXPECT_TRUE(origin.translation().isApprox(Eigen::Vector3d(0.3, 0, 0)));
  EXPECT_TRUE(origin.linear().isApprox(rotationFromRpy({0.1, 0.2, 0.3}), 1e-12));
}

TEST(RobotModelTest, ResolvesMimicJointsToTheActiveJointTheyFollow) {
  const RobotModel model = RobotModel::loadUrdf(writeArm());
  const Joint& a = joint(model, "grip_a");
  ASSERT_TRUE(a.mimic);
  EXPECT_EQ(a.q_index, -1);
  EXPECT_EQ(model.joints()[a.mimic->joint].name, "grip_b");
  EXPECT_DOUBLE_EQ(a.mimic->multiplier, 0.5);
  EXPECT_DOUBLE_EQ(a.mimic->offset, 0.1);
  const Joint& c = joint(model, "grip_c");  // 2 (0.5 x + 0.1) - 0.1 = x + 0.1
  ASSERT_TRUE(c.mimic);
  EXPECT_EQ(model.joints()[c.mimic->joint].name, "grip_b");
  EXPECT_DOUBLE_EQ(c.mimic->multiplier, 1.0);
  EXPECT_DOUBLE_EQ(c.mimic->offset, 0.1);
}

TEST(RobotModelTest, StartsAtZeroClampedIntoTheLimits) {
  std::string urdf = kArmUrdf;
  urdf.replace(urdf.find(R"(lower="0" upper="0.2")"), 21, R"(lower="0.05" upper="0.2")");
  const fs::path folder = scratchFolder("clamp");
  writeFile(folder, "meshes/part.stl", "solid\n");
  const RobotModel model = RobotModel::loadUrdf(writeFile(folder, "a.urdf", urdf));
  EXPECT_EQ(model.startConfiguration(), (Eigen::Vector4d(0, 0, 0.05, 0)));
}

TEST(RobotModelTest, ReadsCollisionShapesAndResolvesMeshesBesideTheUrdf) {
  const fs::path urdf = writeArm();
  const RobotModel model = RobotModel::loadUrdf(urdf);
  const auto& base = model.links()[link(model, "base")].collisions;
  ASSERT_EQ(base.size(), 1u);
  EXPECT_EQ(base[0].kind, CollisionShape::Kind::kBox);
  EXPECT_EQ(base[0].size, Eigen::Vector3d(0.2, 0.3, 0.1));
  const auto& l1 = model.links()[link(model, "l1")].collisions;
  ASSERT_EQ(l1.size(), 1u);
  EXPECT_EQ(l1[0].kind, CollisionShape::Kind::kCylinder);
  EXPECT_EQ(l1[0].size, Eigen::Vector3d(0.05, 0.4, 0));
  EXPECT_TRUE(l1[0].origin.translation().isApprox(Eigen::Vector3d(0, 0, 0.2)));
  const auto& l2 = model.links()[link(model, "l2")].collisions;
  EXPECT_EQ(l2[0].kind, CollisionShape::Kind::kSphere);
  EXPECT_EQ(l2[0].size, Eigen::Vector3d(0.05, 0, 0));
  const auto& l3 = model.links()[link(model, "l3")].collisions;
  EXPECT_EQ(l3[0].kind, CollisionShape::Kind::kMesh);
  EXPECT_EQ(l3[0].mesh, urdf.parent_path() / "meshes/part.stl");
  EXPECT_EQ(l3[0].mesh_scale, Eigen::Vector3d(2, 2, 2));
  EXPECT_TRUE(model.links()[link(model, "tip")].collisions.empty());
}

TEST(RobotModelTest, DisablesAdjacentLinksThroughLinksWithoutGeometry) {
  const RobotModel model = RobotModel::loadUrdf(writeArm());
  const auto disabled = [&](const char* a, const char* b) {
    return model.collisionDisabled(link(model, a), link(model, b));
  };
  EXPECT_TRUE(disabled("base", "l1"));
  EXPECT_TRUE(disabled("l1", "base"));
  EXPECT_TRUE(disabled("l2", "l3"));
  EXPECT_TRUE(disabled("tip", "finger_b"));
  EXPECT_TRUE(disabled("l3", "finger_b"));  // tip has no geometry: l3 is the nearest
  EXPECT_TRUE(disabled("l3", "finger_a"));
  EXPECT_TRUE(disabled("finger_a", "finger_c"));
  EXPECT_FALSE(disabled("base", "l2"));
  EXPECT_FALSE(disabled("l2", "finger_a"));
  EXPECT_FALSE(disabled("finger_a", "finger_b"));
  const auto& pairs = model.disabledCollisionPairs();
  EXPECT_TRUE(std::is_sorted(pairs.begin(), pairs.end()));
  for (const auto& [a, b] : pairs) EXPECT_LT(a, b);
}

TEST(RobotModelTest, DisablesEveryPairOfOneRigidBody) {
  const fs::path folder = scratchFolder("rigid");
  const RobotModel model = RobotModel::loadUrdf(writeFile(folder, "r.urdf", R"(<robot name="r">
  <link name="a"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <joint name="ab" type="fixed"><parent link="a"/><child link="b"/></joint>
  <link name="b"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <joint name="bc" type="fixed"><parent link="b"/><child link="c"/></joint>
  <link name="c"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <joint name="cd" type="revolute"><parent link="c"/><child link="d"/><axis xyz="0 0 1"/>
    <limit lower="-1" upper="1" velocity="1" effort="1"/></joint>
  <link name="d"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
  <joint name="de" type="fixed"><parent link="d"/><child link="e"/></joint>
  <link name="e"><collision><geometry><sphere radius="0.1"/></geometry></collision></link>
</robot>)"));
  const auto id = [&](const char* name) { return link(model, name); };
  EXPECT_TRUE(model.collisionDisabled(id("a"), id("c")));
  EXPECT_TRUE(model.collisionDisabled(id("d"), id("e")));
  EXPECT_TRUE(model.collisionDisabled(id("c"), id("d")));
  EXPECT_FALSE(model.collisionDisabled(id("a"), id("d")));
  EXPECT_FALSE(model.collisionDisabled(id("b"), id("e")));
}

// ---- meshes and packages ---------------------------------------------------------------

/// A one-link URDF whose collision mesh is `filename`.
std::string meshUrdf(const std::string& filename) {
  return "<robot name=\"m\">\n  <link name=\"a\">\n    <collision><geometry><mesh filename=\"" +
         filename + "\"/></geometry></collision>\n  </link>\n</robot>\n";
}

TEST(RobotModelTest, ResolvesPackageMeshesByNameOrSearchPath) {
  const fs::path folder = scratchFolder("packages");
  const fs::path mesh = writeFile(folder, "search/pkg/meshes/x.stl", "solid\n");
  const fs::path urdf = writeFile(folder, "m.urdf", meshUrdf("package://pkg/meshes/x.stl"));
  LoadOptions by_path;
  by_path.package_paths = {folder / "nothing", folder / "search"};
  EXPECT_EQ(RobotModel::loadUrdf(urdf, by_path).links()[0].collisions[0].mesh, mesh);
  LoadOptions by_name;
  by_name.packages["pkg"] = folder / "search/pkg";
  EXPECT_EQ(RobotModel::loadUrdf(urdf, by_name).links()[0].collisions[0].mesh, mesh);
  writeFile(folder, "setup.yaml", "urdf: m.urdf\npackages: {pkg: search/pkg}\n");
  EXPECT_EQ(RobotModel::load(folder / "setup.yaml").links()[0].collisions[0].mesh, mesh);
  const InputError error = inputErrorOf([&] { RobotModel::loadUrdf(urdf); });
  EXPECT_EQ(error.where().line, 3);
  EXPECT_THAT(error.what(), HasSubstr("m.urdf:3:5: mesh not found: give package 'pkg'"));
  EXPECT_EQ(error.value(), "package://pkg/meshes/x.stl");
}

TEST(RobotModelTest, RefusesAMissingMeshFileAtItsCollisionElement) {
  const fs::path folder = scratchFolder("nomesh");
  const fs::path urdf =
      writeFile(folder, "m.urdf", meshUrdf("file://" + folder.string() + "/x.stl"));
  EXPECT_THAT(inputErrorOf([&] { RobotModel::loadUrdf(urdf); }).what(),
              HasSubstr("m.urdf:3:5: mesh file not found (key 'mesh'"));
  writeFile(folder, "x.stl", "solid\n");
  EXPECT_EQ(RobotModel::loadUrdf(urdf).links()[0].collisions[0].mesh, folder / "x.stl");
}

// ---- URDF errors -------------------------------------------------------------------------

/// The message of loading `urdf_text` as a bare URDF named bad.urdf.
std::string urdfError(const std::string& urdf_text) {
  const fs::path folder = scratchFolder("bad_urdf");
  const fs::path urdf = writeFile(folder, "bad.urdf", urdf_text);
  return inputErrorOf([&] { RobotModel::loadUrdf(urdf); }).what();
}

TEST(RobotModelTest, RefusesMalformedXmlWithItsLine) {
  EXPECT_THAT(urdfError("<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n"),
              HasSubstr("bad.urdf:3:"));
  EXPECT_THAT(urdfError("<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n"),
              HasSubstr("malformed XML"));
}

TEST(RobotModelTest, RefusesAUrdfThatUrdfdomCannotParseNamingTheFile) {
  const std::string message = urdfError(R"(<robot name="x">
  <link name="a"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="missing"/>
    <limit lower="0" upper="1" velocity="1" effort="1"/></joint>
</robot>)");
  EXPECT_THAT(message, HasSubstr("bad.urdf: urdfdom cannot parse this URDF"));
  EXPECT_THAT(message, HasSubstr("missing"));
}

TEST(RobotModelTest, RefusesFloatingAndPlanarJointsAtTheirLine) {
  const char* const text = R"(<robot name="x">
  <link name="world"/>
  <joint name="free" type="%s"><parent link="world"/><child link="body"/></joint>
  <link name="body"/>
</robot>)";
  char buffer[400];
  std::snprintf(buffer, sizeof buffer, text, "floating");
  EXPECT_THAT(urdfError(buffer),
              HasSubstr("bad.urdf:3:3: floating joints are not supported (the root link stays "
                        "at the world origin) (key 'joint', value 'free')"));
  std::snprintf(buffer, sizeof buffer, text, "planar");
  EXPECT_THAT(urdfError(buffer),
              HasSubstr("bad.urdf:3:3: planar joints are not supported (key 'joint'"));
}

TEST(RobotModelTest, RefusesMimicsOfUnknownOrFixedJoints) {
  const char* const text = R"(<robot name="x">
  <link name="a"/>
  <joint name="fixed" type="fixed"><parent link="a"/><child link="b"/></joint>
  <link name="b"/>
  <joint name="m" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="1" velocity="1" effort="1"/><mimic joint="%s"/></joint>
  <link name="c"/>
</robot>)";
  char buffer[600];
  std::snprintf(buffer, sizeof buffer, text, "ghost");
  EXPECT_THAT(urdfError(buffer), HasSubstr("bad.urdf:5:3: mimics unknown joint 'ghost'"));
  std::snprintf(buffer, sizeof buffer, text, "fixed");
  EXPECT_THAT(urdfError(buffer), HasSubstr("bad.urdf:5:3: mimics fixed joint 'fixed'"));
}

TEST(RobotModelTest, RefusesMimicCycles) {
  EXPECT_THAT(urdfError(R"(<robot name="x">
  <link name="a"/>
  <joint name="p" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="1" velocity="1" effort="1"/><mimic joint="q"/></joint>
  <link name="b"/>
  <joint name="q" type="revolute"><parent link="b"/><child link="c"/><axis xyz="0 0 1"/>
    <limit lower="0" upper="1" velocity="1" effort="1"/><mimic joint="p"/></joint>
  <link name="c"/>
</robot>)"),
              HasSubstr("bad.urdf:3:3: mimic cycle (key 'joint', value 'p')"));
}

TEST(RobotModelTest, RefusesReversedLimits) {
  EXPECT_THAT(urdfError(R"(<robot name="x">
  <link name="a"/>
  <joint name="j" type="revolute"><parent link="a"/><child link="b"/><axis xyz="0 0 1"/>
    <limit lower="1" upper="-1" velocity="1" effort="1"/></joint>
  <link name="b"/>
</robot>)"),
              HasSubstr("bad.urdf:3:3: lower limit exceeds upper limit (key 'joint', value 'j')"));
}

TEST(RobotModelTest, RefusesAnUnreadableUrdf) {
  EXPECT_THAT(inputErrorOf([] { RobotModel::loadUrdf("/nonexistent/x.urdf"); }).what(),
              HasSubstr("/nonexistent/x.urdf: cannot read URDF file"));
}

// ---- the setup YAML ----------------------------------------------------------------------

constexpr const char* kSetup = R"(name: test_arm
urdf: arm3.urdf
manipulators:
  A: {base: base, tip: tip, tcp: {xyz: [0, 0, 0.05], rpy_deg: [0, 0, 90]}}
  B: {base: tip, tip: finger_c}
hands:
  G: {joints: [grip_b]}
sensors:
  F: {type: force_torque, link: l3}
start_deg:
  A: [10, -20, 0.1]
  G: [30]
collision:
  disabled_pairs: [[base, l2]]
)";

/// kArmUrdf and a setup file `text` beside it; returns the setup's path.
fs::path writeSetup(const std::string& text) {
  const fs::path urdf = writeArm("setup");
  return writeFile(urdf.parent_path(), "setup.yaml", text);
}

TEST(RobotSetupTest, ReadsGroupsSensorsStartAndDisabledPairs) {
  const RobotModel model = RobotModel::load(writeSetup(kSetup));
  EXPECT_EQ(model.name(), "test_arm");
  ASSERT_EQ(model.manipulators().size(), 2u);
  const Manipulator& a = *model.findManipulator("A");
  EXPECT_EQ(a.base, link(model, "base"));
  EXPECT_EQ(a.tip, link(model, "tip"));
  EXPECT_THAT(a.q_indices, ElementsAre(0, 1, 2));
  EXPECT_TRUE(a.tcp.translation().isApprox(Eigen::Vector3d(0, 0, 0.05)));
  EXPECT_TRUE(a.tcp.linear().isApprox(rotationFromRpy({0, 0, kPi / 2})));
  EXPECT_THAT(model.findManipulator("B")->q_indices, ElementsAre(3));  // through the mimics
  ASSERT_TRUE(model.findHand("G"));
  EXPECT_THAT(model.findHand("G")->q_indices, ElementsAre(3));
  EXPECT_EQ(model.findGroup("A"), &a.q_indices);
  EXPECT_EQ(model.findGroup("F"), nullptr);
  ASSERT_TRUE(model.findSensor("F"));
  EXPECT_EQ(model.findSensor("F")->type, "force_torque");
  EXPECT_EQ(model.findSensor("F")->link, link(model, "l3"));
  EXPECT_EQ(model.findHand("A"), nullptr);
  const Eigen::Vector4d start(degToRad(10), degToRad(-20), 0.1, degToRad(30));
  EXPECT_TRUE(model.startConfiguration().isApprox(start, 1e-15));
  EXPECT_TRUE(model.collisionDisabled(link(model, "l2"), link(model, "base")));
  EXPECT_TRUE(model.collisionDisabled(link(model, "base"), link(model, "l1")));
}

TEST(RobotSetupTest, NamesTheRobotAfterItsUrdfByDefault) {
  EXPECT_EQ(RobotModel::load(writeSetup("urdf: arm3.urdf\n")).name(), "arm3");
}

TEST(RobotSetupTest, ConfigurationFromGroupsOverridesGroupsOfABase) {
  const RobotModel model = RobotModel::load(writeSetup(kSetup));
  const SourceLocation where{"scene.yaml", 7, 3};
  const Eigen::VectorXd q =
      model.configurationFromGroups({{"G", {60}, where}}, model.startConfiguration());
  EXPECT_DOUBLE_EQ(q[3], degToRad(60));
  EXPECT_EQ(q.head<3>(), model.startConfiguration().head<3>());
  const InputError count = inputErrorOf([&] {
    model.configurationFromGroups({{"A", {1, 2}, where}}, model.startConfiguration());
  });
  EXPECT_STREQ(count.what(),
               "scene.yaml:7:3: expected 3 values, one per joint of the group (key 'A', value "
               "'[1, 2]')");
  EXPECT_THAT(inputErrorOf([&] {
                model.configurationFromGroups({{"G", {90}, where}}, model.startConfiguration());
              }).what(),
              HasSubstr("joint 'grip_b' value 90 deg is outside its limits [0, 85.9437] deg"));
  EXPECT_THAT(
      inputErrorOf([&] {
        model.configurationFromGroups({{"A", {0, 0, 0.3}, where}}, model.startConfiguration());
      }).what(),
      HasSubstr("joint 'j3' value 0.3 m is outside its limits [0, 0.2] m"));
  EXPECT_THAT(inputErrorOf([&] {
                model.configurationFromGroups({{"Q", {0}, where}}, model.startConfiguration());
              }).what(),
              HasSubstr("scene.yaml:7:3: unknown group"));
}

TEST(RobotSetupTest, AcceptsStartValuesRoundedAtALimit) {
  const RobotModel model = RobotModel::load(writeSetup(kSetup));
  const double limit_deg = radToDeg(1.5);
  const Eigen::VectorXd q =
      model.configurationFromGroups({{"G", {limit_deg + 1e-5}, {}}}, model.startConfiguration());
  EXPECT_EQ(q[3], 1.5);
}

/// One refused setup: its text, and what the message must contain.
struct BadSetup {
  std::string text;
  std::string message;
};

class RefusedSetupTest : public ::testing::TestWithParam<BadSetup> {};

TEST_P(RefusedSetupTest, NamesFileLineKeyAndValue) {
  const fs::path setup = writeSetup(GetParam().text);
  const InputError error = inputErrorOf([&] { RobotModel::load(setup); });
  EXPECT_THAT(error.what(), HasSubstr(setup.string() + ":" + GetParam().message));
}

INSTANTIATE_TEST_SUITE_P(
    Setups, RefusedSetupTest,
    ::testing::Values(
        BadSetup{"urdf: arm3.urdf\nbogus: 1\n", "2:1: unknown key (key 'bogus', value '1')"},
        BadSetup{"name: x\n", "1:1: missing required key (key 'urdf')"},
        BadSetup{"urdf: none.urdf\n", "1:7: URDF file not found (key 'urdf', value 'none.urdf')"},
        BadSetup{"urdf: arm3.urdf\npackages: {p: nowhere/}\n",
                 "2:15: package folder not found (key 'p', value 'nowhere/')"},
        BadSetup{"urdf: arm3.urdf\nmanipulators:\n  A: {base: base, tip: nowhere}\n",
                 "3:24: unknown link in the URDF (key 'tip', value 'nowhere')"},
        BadSetup{"urdf: arm3.urdf\nmanipulators:\n  A: {base: l3, tip: l1}\n",
                 "3:22: the manipulator's base is not an ancestor of its tip (key 'tip', "
                 "value 'l1')"},
        BadSetup{"urdf: arm3.urdf\nmanipulators:\n  A: {base: l3, tip: tip}\n",
                 "3:22: no moving joint between the manipulator's base and tip"},
        BadSetup{"urdf: arm3.urdf\nmanipulators:\n  A: {base: base, tip: tip, reach: 1}\n",
                 "3:29: unknown key (key 'reach', value '1')"},
        BadSetup{"urdf: arm3.urdf\nmanipulators:\n  A: {base: base}\n",
                 "3:6: missing required key (key 'tip')"},
        BadSetup{"urdf: arm3.urdf\nhands:\n  G: {joints: [grip_b, nope]}\n",
                 "3:24: unknown joint in the URDF (key 'joints', value 'nope')"},
        BadSetup{"urdf: arm3.urdf\nhands:\n  G: {joints: [grip_a]}\n",
                 "3:16: a mimic joint follows 'grip_b': list that joint instead"},
        BadSetup{"urdf: arm3.urdf\nhands:\n  G: {joints: [tip_joint]}\n",
                 "3:16: a fixed joint cannot be in a group"},
        BadSetup{"urdf: arm3.urdf\nhands:\n  G: {joints: [j1, j1]}\n",
                 "3:20: joint listed twice (key 'joints', value 'j1')"},
        BadSetup{"urdf: arm3.urdf\nhands:\n  G: {joints: []}\n",
                 "3:15: a hand needs at least one joint"},
        BadSetup{"urdf: arm3.urdf\nmanipulators:\n  A: {base: base, tip: tip}\n"
                 "hands:\n  A: {joints: [grip_b]}\n",
                 "5:3: name already used by another group or sensor (key 'hands', value 'A')"},
        BadSetup{"urdf: arm3.urdf\nhands:\n  G: {joints: [j1]}\n  G: {joints: [j2]}\n",
                 "4:3: duplicate name (key 'hands', value 'G')"},
        BadSetup{"urdf: arm3.urdf\nhands:\n  world: {joints: [j1]}\n",
                 "3:3: a group or sensor name may not be 'world' or contain '.'"},
        BadSetup{"urdf: arm3.urdf\nsensors:\n  F: {type: camera, link: l3}\n",
                 "3:13: unknown sensor type (known: force_torque) (key 'type', value 'camera')"},
        BadSetup{"urdf: arm3.urdf\nsensors:\n  F: {type: force_torque, link: l9}\n",
                 "3:33: unknown link in the URDF (key 'link', value 'l9')"},
        BadSetup{"urdf: arm3.urdf\nmanipulators:\n  A: {base: base, tip: tip}\n"
                 "start_deg:\n  A: [0, 0]\n",
                 "5:6: expected 3 values, one per joint of the group (key 'A', value '[0, 0]')"},
        BadSetup{"urdf: arm3.urdf\nmanipulators:\n  A: {base: base, tip: tip}\n"
                 "start_deg:\n  A: [150, 0, 0]\n",
                 "5:6: joint 'j1' value 150 deg is outside its limits [-114.592, 114.592] deg"},
        BadSetup{"urdf: arm3.urdf\nstart_deg:\n  Z: [1]\n", "3:6: unknown group"},
        BadSetup{"urdf: arm3.urdf\nmanipulators:\n  A: {base: base, tip: tip}\n"
                 "start_deg:\n  A: [0, x, 0]\n",
                 "5:10: expected a number (key 'A', value 'x')"},
        BadSetup{"urdf: arm3.urdf\ncollision:\n  disabled_pairs: [[base, l9]]\n",
                 "3:27: unknown link in the URDF (key 'disabled_pairs', value 'l9')"},
        BadSetup{"urdf: arm3.urdf\ncollision:\n  disabled_pairs: [[base, base]]\n",
                 "3:20: a link paired with itself"},
        BadSetup{"urdf: arm3.urdf\ncollision:\n  disabled_pairs: [[base]]\n",
                 "3:20: expected [link, link]"},
        BadSetup{"urdf: arm3.urdf\ncollision:\n  ignore: []\n", "3:3: unknown key (key 'ignore'"}));

TEST(RobotSetupTest, ReportsUrdfProblemsInTheUrdfFile) {
  const fs::path folder = scratchFolder("setup_urdf");
  writeFile(folder, "broken.urdf", "<robot name=\"x\">\n  <link name=\"a\">\n</robot>\n");
  const fs::path setup = writeFile(folder, "setup.yaml", "urdf: broken.urdf\n");
  EXPECT_THAT(inputErrorOf([&] { RobotModel::load(setup); }).what(),
              HasSubstr((folder / "broken.urdf").string() + ":3:"));
}

// ---- robots that are not ours, and ours ------------------------------------------------

TEST(ThirdPartyRobotTest, LoadsTheBarrettWamWithItsPackage) {
  if (!fs::exists(kWamUrdf)) GTEST_SKIP() << kWamUrdf << " not installed (dart-doc)";
  EXPECT_THAT(inputErrorOf([] { RobotModel::loadUrdf(kWamUrdf); }).what(),
              HasSubstr("mesh not found: give package 'herb_description'"));
  const RobotModel wam = RobotModel::loadUrdf(kWamUrdf, wamOptions());
  EXPECT_EQ(wam.name(), "wam");
  EXPECT_EQ(wam.dof(), 7);
  EXPECT_EQ(wam.jointNames().front(), "/j1");
  for (const Link& link : wam.links()) {
    for (const CollisionShape& shape : link.collisions) {
      EXPECT_EQ(shape.kind, CollisionShape::Kind::kMesh);
      EXPECT_TRUE(fs::is_regular_file(shape.mesh)) << shape.mesh;
    }
  }
  EXPECT_DOUBLE_EQ(wam.lowerLimits()[0], -2.6);
  EXPECT_DOUBLE_EQ(wam.velocityLimits()[0], 0.75);
}

TEST(ThirdPartyRobotTest, LoadsTheKukaKr5WithRelativeMeshes) {
  if (!fs::exists(kKr5Urdf)) GTEST_SKIP() << kKr5Urdf << " not installed (dart-doc)";
  const RobotModel kr5 = RobotModel::loadUrdf(kKr5Urdf);
  EXPECT_EQ(kr5.dof(), 6);
  std::size_t meshes = 0;
  for (const Link& link : kr5.links()) meshes += link.collisions.size();
  EXPECT_GT(meshes, 0u);
  EXPECT_TRUE(fs::is_regular_file(kr5.links()[1].collisions.at(0).mesh));
}

TEST(PaperRobotTest, LoadTheirSetupsWithStartsInsideTheLimits) {
  for (const TestRobot& robot : thirdPartyAndPaperRobots()) {
    if (!robot.present() || robot.file.extension() != ".yaml") continue;
    SCOPED_TRACE(robot.name);
    const RobotModel model = loadRobot(robot);
    EXPECT_FALSE(model.manipulators().empty());
    EXPECT_FALSE(model.hands().empty());
    const Eigen::VectorXd& start = model.startConfiguration();
    EXPECT_TRUE((start.array() >= model.lowerLimits().array()).all());
    EXPECT_TRUE((start.array() <= model.upperLimits().array()).all());
    for (const Manipulator& m : model.manipulators()) EXPECT_GE(m.q_indices.size(), 6u);
  }
}

TEST(PaperRobotTest, BimanualArmsHaveSevenJointsAndHandsThirteen) {
  const fs::path file = sourcePath("data/robots/bimanual_lwr.yaml");
  if (!fs::exists(file)) GTEST_SKIP() << file << " not written yet";
  const RobotModel model = RobotModel::load(file);
  for (const char* arm : {"H1", "H2"}) EXPECT_EQ(model.findManipulator(arm)->q_indices.size(), 7u);
  for (const char* hand : {"G1", "G2"}) EXPECT_EQ(model.findHand(hand)->q_indices.size(), 13u);
}

// ---- hostile input (fuzzing, bounded work) ------------------------------------------------

/// A URDF of tests/data/fuzz/urdf/ and what its error must say.
struct FuzzUrdf {
  const char* file;     ///< the file name
  const char* message;  ///< what() must contain this after "FILE:"
};

void PrintTo(const FuzzUrdf& bad, std::ostream* out) { *out << bad.file; }

const FuzzUrdf kFuzzUrdfs[] = {
    {"far_origin.urdf",
     "5:3: joint 'j1': origin beyond the workspace bound (at most 1000 m per axis) (key 'origin "
     "xyz', value '0 1e+308 0')"},
    {"huge_limit.urdf", "5:3: limits [-1e+300, 1] must be finite and within +-1000 (rad or m)"},
    {"huge_cylinder.urdf",
     "5:5: link 'base': collision length must be positive and at most the workspace bound "
     "(1000 m) (key 'length', value '1e+300')"},
    {"huge_axis.urdf",
     "5:3: joint axis must be finite, of finite length (1e+308 1e+308 0) (key 'joint', value "
     "'j1')"},
};

class FuzzUrdfTest : public ::testing::TestWithParam<FuzzUrdf> {};

TEST_P(FuzzUrdfTest, IsRefusedAtItsElement) {
  const fs::path urdf = sourcePath("tests/data/fuzz/urdf/") / GetParam().file;
  EXPECT_THAT(inputErrorOf([&] { RobotModel::loadUrdf(urdf); }).what(),
              HasSubstr(urdf.string() + ":" + GetParam().message));
}

INSTANTIATE_TEST_SUITE_P(Files, FuzzUrdfTest, ::testing::ValuesIn(kFuzzUrdfs),
                         [](const auto& info) {
                           std::string name = info.param.file;
                           return name.substr(0, name.find('.'));
                         });

TEST(RobotModelTest, EveryUrdfFuzzFindingIsTested) {
  std::set<std::string> files, tested;
  for (const auto& entry : fs::directory_iterator(sourcePath("tests/data/fuzz/urdf"))) {
    files.insert(entry.path().filename().string());
  }
  for (const FuzzUrdf& bad : kFuzzUrdfs) tested.insert(bad.file);
  EXPECT_EQ(files, tested);
}

/// A chain of `links` links joined by joints of `type` ("revolute" or "fixed"), one link a line
/// after the <robot> line (link i on line i + 2).
std::string chainUrdf(int links, const std::string& type) {
  std::string text = "<robot name=\"chain\">\n";
  for (int i = 0; i < links; ++i) text += "<link name=\"l" + std::to_string(i) + "\"/>\n";
  for (int i = 0; i + 1 < links; ++i) {
    text +=
        "<joint name=\"j" + std::to_string(i) + "\" type=\"" + type + "\"><parent link=\"l" +
        std::to_string(i) + "\"/><child link=\"l" + std::to_string(i + 1) + "\"/>" +
        (type == "fixed" ? "" : "<limit lower=\"-1\" upper=\"1\" effort=\"1\" velocity=\"1\"/>") +
        "</joint>\n";
  }
  return text + "</robot>\n";
}

TEST(RobotModelTest, RefusesFiveThousandLinksWithTheLimit) {
  const fs::path urdf =
      writeFile(scratchFolder("many_links"), "many.urdf", chainUrdf(5000, "revolute"));
  const InputError error = inputErrorOf([&] { RobotModel::loadUrdf(urdf); });
  EXPECT_EQ(error.where().file, urdf.string());
  EXPECT_EQ(error.where().line, 1002);  // link 1000, the 1001st
  EXPECT_EQ(error.key(), "link");
  EXPECT_EQ(error.value(), "l1000");
  EXPECT_THAT(error.problem(), HasSubstr("at most 1000 links"));
}

TEST(RobotModelTest, LoadsTheMostLinksOfOneRigidBodyQuickly) {
  // 1000 links joined by fixed joints: every pair of them is disabled (one rigid body). Finding
  // the body of each link once keeps this quadratic; it was cubic (minutes at 5000 links).
  const fs::path urdf =
      writeFile(scratchFolder("rigid_links"), "rigid.urdf", chainUrdf(1000, "fixed"));
  const RobotModel model = RobotModel::loadUrdf(urdf);
  EXPECT_EQ(model.links().size(), 1000u);
  EXPECT_TRUE(model.collisionDisabled(0, 999));
}

TEST(RobotSetupTest, RefusesAUrdfNameTheSystemRefuses) {
  // fuzz finding: std::filesystem::is_regular_file threw filesystem_error (File name too long)
  const fs::path setup = sourcePath("tests/data/fuzz/robot_setup/long_urdf_name.yaml");
  const InputError error = inputErrorOf([&] { RobotModel::load(setup); });
  EXPECT_EQ(error.where().file, setup.string());
  EXPECT_EQ(error.where().line, 2);
  EXPECT_EQ(error.key(), "urdf");
  EXPECT_THAT(error.problem(), HasSubstr("URDF file not found"));
}

}  // namespace
}  // namespace stratagem::robot
