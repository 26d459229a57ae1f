#include "stratagem/learning/demonstration.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <optional>

#include "stratagem/core/pose.h"
#include "temp_dir.h"

namespace stratagem::learning {
namespace {

namespace fs = std::filesystem;
using ::testing::ElementsAre;
using ::testing::HasSubstr;

/// An inline scene with a fixed Cup (feature `opening`) and a Bottle held by H1; F1 in `frame`.
std::string yamlWithFrame(const std::string& frame) {
  return "scene:\n"
         "  objects:\n"
         "    Cup:\n"
         "      pose: {xyz: [0.5, 0, 0.8]}\n"
         "      shape: {cylinder: {radius: 0.04, length: 0.1}}\n"
         "      features:\n"
         "        opening: {xyz: [0, 0, 0.05]}\n"
         "    Bottle:\n"
         "      shape: {cylinder: {radius: 0.035, length: 0.25}}\n"
         "      held_by: H1\n"
         "sensors:\n"
         "  F1: {frame: " +
         frame + "}\nkeyframes: [0, 0.1, 0.2]\n";
}

/// The scene of yamlWithFrame, F1 in the Bottle frame.
const std::string kYaml = yamlWithFrame("Bottle");

/// An empty scene and nothing else.
const std::string kBareYaml = "scene: {}\n";

/// The pose header of an entity: E.x, ..., E.qz.
std::string poseHeader(const std::string& entity) {
  std::string header;
  for (const char* f : {"x", "y", "z", "qw", "qx", "qy", "qz"}) header += "," + entity + "." + f;
  return header;
}

/// Writes NAME.csv and (unless `yaml` is null) NAME.yaml in `dir`; returns the CSV path.
fs::path writeDemo(const test::TempDir& dir, const std::string& name, const std::string& csv,
                   const std::optional<std::string>& yaml) {
  if (yaml) dir.write(name + ".yaml", *yaml);
  return dir.write(name + ".csv", csv);
}

/// The InputError that loading throws.
InputError loadError(const fs::path& csv) {
  try {
    loadDemonstration(csv);
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for " << csv;
  return InputError({}, "none");
}

/// Angle between two rotations, radians.
double angle(const Eigen::Quaterniond& a, const Eigen::Quaterniond& b) {
  return a.angularDistance(b);
}

TEST(DemonstrationTest, LoadsChannelsOfEveryKind) {
  const test::TempDir dir;
  // A byte-order mark, CRLF line ends and padded cells are accepted.
  const std::string csv =
      "\xEF\xBB\xBFt" + poseHeader("H1") +
      ", G1.j0, G1.j1, F1.fx, F1.fy, F1.fz\r\n"
      "0, 0.1, 0.2, 0.3, 1.005, 0, 0, 0, 0.5, -0.5, 0, 0, 1\r\n"
      "0.1, 0.2, 0.2, 0.3, 0, 0, 0, 1, 0.6, -0.4, 0, 0.5, 2\r\n"
      "0.2, 0.3, 0.2, 0.3, 0.70710678, 0.70710678, 0, 0, 0.7, -0.3, 1, 1, 3\r\n";
  const Demonstration demo = loadDemonstration(writeDemo(dir, "pour_01", csv, kYaml));
  EXPECT_EQ(demo.name, "pour_01");
  EXPECT_THAT(demo.times, ElementsAre(0, 0.1, 0.2));
  ASSERT_EQ(demo.poses.size(), 1u);
  const std::vector<PoseSample>& h1 = demo.poses.at("H1");
  ASSERT_EQ(h1.size(), 3u);
  EXPECT_EQ(h1[0].position, Eigen::Vector3d(0.1, 0.2, 0.3));
  EXPECT_EQ(h1[0].orientation.coeffs(), Eigen::Vector4d(0, 0, 0, 1));  // 1.005 normalised
  EXPECT_EQ(h1[1].orientation.z(), 1.0);
  EXPECT_NEAR(h1[2].orientation.norm(), 1.0, 1e-15);
  EXPECT_NEAR(angle(h1[2].orientation,
                    Eigen::Quaterniond(Eigen::AngleAxisd(kPi / 2, Eigen::Vector3d::UnitX()))),
              0.0, 1e-7);
  const std::vector<Eigen::VectorXd>& g1 = demo.joints.at("G1");
  EXPECT_EQ(g1[1], Eigen::Vector2d(0.6, -0.4));
  EXPECT_EQ(demo.forces.at("F1")[2], Eigen::Vector3d(1, 1, 3));
  EXPECT_EQ(demo.sensor_frames, (std::map<std::string, std::string>{{"F1", "Bottle"}}));
  EXPECT_EQ(demo.keyframes, (std::vector<double>{0, 0.1, 0.2}));
  EXPECT_TRUE(demo.gaps.empty());
  ASSERT_EQ(demo.scene.objects.size(), 2u);
  EXPECT_EQ(demo.scene.findObject("Bottle")->held_by, "H1");
  EXPECT_EQ(demo.scene.file, (dir.path() / "pour_01.yaml").string());
  EXPECT_TRUE(demo.scene_file.empty());
}

TEST(DemonstrationTest, ReadsTheSceneFileRelativeToTheYaml) {
  const test::TempDir dir;
  dir.write("scenes/table.yaml", "objects:\n  Table:\n    shape: {box: [1, 1, 0.1]}\n");
  dir.write("demos/wipe.yaml", "scene: ../scenes/table.yaml\nsensors: {F1: {frame: Table}}\n");
  const fs::path csv =
      dir.write("demos/wipe.csv",
                "t,Table.x,Table.y,Table.z,Table.qw,Table.qx,Table.qy,Table.qz,"
                "F1.fx,F1.fy,F1.fz\n0,0,0,0,1,0,0,0,0,0,0\n1,0,0,0,1,0,0,0,0,0,5\n");
  const Demonstration demo = loadDemonstration(csv);
  EXPECT_EQ(demo.scene_file, dir.path() / "scenes/table.yaml");
  ASSERT_EQ(demo.scene.objects.size(), 1u);
  EXPECT_EQ(demo.scene.objects[0].name, "Table");
  EXPECT_FALSE(demo.keyframes);
  EXPECT_EQ(demo.sensor_frames.at("F1"), "Table");
}

TEST(DemonstrationTest, SensorFramesAreWorldObjectsFeaturesOrRecordedPoses) {
  const test::TempDir dir;
  const std::string csv =
      "t,F1.fx,F1.fy,F1.fz" + poseHeader("H1") + "\n0,0,0,0,0,0,0,1,0,0,0\n1,0,0,0,0,0,0,1,0,0,0\n";
  for (const char* frame : {"world", "Cup", "Cup.opening", "H1"}) {
    const fs::path file = writeDemo(dir, "frames", csv, yamlWithFrame(frame));
    EXPECT_EQ(loadDemonstration(file).sensor_frames.at("F1"), frame);
  }
}

TEST(DemonstrationTest, FillsShortGapsLinearlyAndBySlerp) {
  const test::TempDir dir;
  const double s = std::sqrt(0.5);
  const std::string quarter_turn = std::to_string(s) + ",0,0," + std::to_string(s);
  const std::string csv = "t" + poseHeader("Bottle") + ",G1.j0,F1.fx,F1.fy,F1.fz\n" +
                          "0,    0,0,0,1,0,0,0, 0,0,0,0\n"
                          "0.05,  ,0,0, , , , , 1,0,2,0\n"
                          "0.1,   ,0,0, , , , ,  ,0, ,0\n"
                          "0.2, 0.4,0,0," +
                          quarter_turn + ",3,0,6,0\n";
  const Demonstration demo = loadDemonstration(writeDemo(dir, "gaps", csv, kYaml));
  const std::vector<PoseSample>& bottle = demo.poses.at("Bottle");
  EXPECT_NEAR(bottle[1].position.x(), 0.1, 1e-15);
  EXPECT_NEAR(bottle[2].position.x(), 0.2, 1e-15);
  const Eigen::Quaterniond identity = Eigen::Quaterniond::Identity();
  EXPECT_NEAR(angle(bottle[1].orientation, identity), kPi / 8, 1e-6);
  EXPECT_NEAR(angle(bottle[2].orientation, identity), kPi / 4, 1e-6);
  EXPECT_NEAR(angle(bottle[2].orientation, bottle[3].orientation), kPi / 4, 1e-6);
  EXPECT_NEAR(bottle[1].orientation.norm(), 1.0, 1e-15);
  EXPECT_NEAR(demo.joints.at("G1")[2][0], 1 + 2.0 / 3.0, 1e-12);
  EXPECT_NEAR(demo.forces.at("F1")[2].y(), 2 + 4.0 / 3.0, 1e-12);
  std::vector<std::string> channels;
  for (const FilledGap& gap : demo.gaps) channels.push_back(gap.channel);
  EXPECT_THAT(channels, ElementsAre("Bottle.x", "Bottle.qw", "Bottle.qx", "Bottle.qy", "Bottle.qz",
                                    "G1.j0", "F1.fy"));
  EXPECT_THAT(demo.gaps[0].times, ElementsAre(0.05, 0.1));
  EXPECT_THAT(demo.gaps[4].times, ElementsAre(0.05, 0.1));
  EXPECT_THAT(demo.gaps[5].times, ElementsAre(0.1));
}

TEST(DemonstrationTest, FillsAGapOfExactlyTheLongestSpan) {
  const test::TempDir dir;
  const std::string csv = "t,G1.j0\n0,0\n0.125,\n" + std::to_string(kMaxGapSeconds) + ",1\n";
  const Demonstration demo = loadDemonstration(writeDemo(dir, "edge", csv, kBareYaml));
  EXPECT_DOUBLE_EQ(demo.joints.at("G1")[1][0], 0.5);
  ASSERT_EQ(demo.gaps.size(), 1u);
  EXPECT_EQ(demo.gaps[0].channel, "G1.j0");
}

/// A refused demonstration and what its error must say.
struct BadDemo {
  const char* name;     ///< test name and file stem
  std::string csv;      ///< the CSV text
  std::string yaml;     ///< the YAML text
  bool in_yaml;         ///< whether the error points into the YAML (else the CSV)
  int line;             ///< 1-based line (row) of the error
  const char* key;      ///< the key the error names
  const char* problem;  ///< a part of the problem text
};

void PrintTo(const BadDemo& bad, std::ostream* out) { *out << bad.name; }

/// A pose row of H1 at time t with these quaternion cells.
std::string h1Row(const std::string& t, const std::string& quaternion) {
  return t + ",0,0,0," + quaternion + "\n";
}

const std::string kJ = "t,G1.j0\n";                     // one joint channel
const std::string kH1 = "t" + poseHeader("H1") + "\n";  // one pose entity
const std::string kF1 = "t,F1.fx,F1.fy,F1.fz" + poseHeader("H1") + "\n";

const BadDemo kBadDemos[] = {
    // time
    {"time_repeated", kJ + "0,0\n0.1,1\n0.1,2\n", kBareYaml, false, 4, "t", "does not increase"},
    {"time_decreasing", kJ + "0,0\n0.2,1\n0.1,2\n", kBareYaml, false, 4, "t", "does not increase"},
    {"time_missing", kJ + "0,0\n,1\n", kBareYaml, false, 3, "t", "missing time"},
    {"too_few_rows", kJ + "0,0\n", kBareYaml, false, 2, "", "at least 2 rows"},
    // cells and rows
    {"not_a_number", kJ + "0,0\n0.1,abc\n", kBareYaml, false, 3, "G1.j0", "finite number"},
    {"infinite_cell", kJ + "0,0\n0.1,inf\n", kBareYaml, false, 3, "G1.j0", "finite number"},
    {"ragged_short", "t,G1.j0,G1.j1\n0,0,0\n0.1,0\n", kBareYaml, false, 3, "", "ragged row"},
    {"ragged_long", "t,G1.j0,G1.j1\n0,0,0\n0.1,0,0,0\n", kBareYaml, false, 3, "", "ragged row"},
    {"blank_line", "t,G1.j0,G1.j1\n0,0,0\n\n0.2,0,0\n", kBareYaml, false, 3, "", "ragged row"},
    // header and channels
    {"first_not_t", "time,G1.j0\n0,0\n1,0\n", kBareYaml, false, 1, "t", "first column must be t"},
    {"only_t", "t\n0\n1\n", kBareYaml, false, 1, "t", "no channels"},
    {"duplicate_channel", "t,G1.j0,G1.j0\n0,0,0\n1,0,0\n", kBareYaml, false, 1, "G1.j0",
     "duplicate channel"},
    {"empty_channel", "t,,G1.j0\n0,0,0\n1,0,0\n", kBareYaml, false, 1, "", "empty channel name"},
    {"no_field", "t,G1\n0,0\n1,0\n", kBareYaml, false, 1, "G1", "ENTITY.FIELD"},
    {"two_dots", "t,Cup.opening.x\n0,0\n1,0\n", kYaml, false, 1, "Cup.opening.x", "ENTITY.FIELD"},
    {"unknown_field", "t,Cup.w\n0,0\n1,0\n", kYaml, false, 1, "Cup.w", "unknown field 'w'"},
    {"joint_leading_zero", "t,G1.j01\n0,0\n1,0\n", kBareYaml, false, 1, "G1.j01", "unknown field"},
    {"object_not_in_scene",
     "t" + poseHeader("Glass") + "\n" + h1Row("0", "1,0,0,0") + h1Row("1", "1,0,0,0"), kYaml, false,
     1, "Glass.x", "neither a scene object (Cup, Bottle) nor a hand H<n>"},
    {"joints_of_non_hand", "t,H1.j0\n0,0\n1,0\n", kBareYaml, false, 1, "H1.j0", "hands G<n>"},
    {"force_of_non_sensor", "t,G1.fx,G1.fy,G1.fz\n0,0,0,0\n1,0,0,0\n", kBareYaml, false, 1, "G1.fx",
     "sensors F<n>"},
    {"force_of_undeclared_sensor", "t,F2.fx,F2.fy,F2.fz\n0,0,0,0\n1,0,0,0\n", kBareYaml, false, 1,
     "F2.fx", "sensors do not declare"},
    {"incomplete_pose", "t,H1.x,H1.y,H1.z,H1.qw,H1.qy\n0,0,0,0,1,0\n1,0,0,0,1,0\n", kBareYaml,
     false, 1, "H1.x", "incomplete pose of 'H1': no H1.qx, H1.qz"},
    {"incomplete_force", "t,F1.fz" + poseHeader("H1") + "\n0,0,0,0,0,1,0,0,0\n1,0,0,0,0,1,0,0,0\n",
     kYaml, false, 1, "F1.fz", "incomplete force of 'F1': no F1.fx, F1.fy"},
    {"joints_skip_index", "t,G1.j0,G1.j2\n0,0,0\n1,0,0\n", kBareYaml, false, 1, "G1.j0",
     "skip j1 (expected j0..j1)"},
    // quaternions
    {"quaternion_not_unit", kH1 + h1Row("0", "1,0,0,0") + h1Row("0.1", "1.2,0,0,0"), kBareYaml,
     false, 3, "H1.qw..qz", "not a unit quaternion: norm 1.2"},
    {"quaternion_partial", kH1 + h1Row("0", "1,0,0,0") + h1Row("0.1", "1,,0,0"), kBareYaml, false,
     3, "H1.qw..qz", "some but not all cells"},
    // gaps
    {"gap_at_start", kJ + "0,\n0.1,1\n0.2,2\n", kBareYaml, false, 2, "G1.j0",
     "gap at the start of the recording (row 2)"},
    {"gap_at_end", kJ + "0,0\n0.1,1\n0.2,\n0.3,\n", kBareYaml, false, 4, "G1.j0",
     "gap at the end of the recording (rows 4-5)"},
    {"gap_too_long", kJ + "0,0\n0.1,\n0.2,\n0.3,3\n", kBareYaml, false, 3, "G1.j0",
     "gap too long to fill (rows 3-4): the samples around it are 0.3 s apart, more than 0.25 s"},
    {"quaternion_gap_too_long",
     kH1 + h1Row("0", "1,0,0,0") + h1Row("0.2", ",,,") + h1Row("0.4", "1,0,0,0"), kBareYaml, false,
     3, "H1.qw..qz", "gap too long to fill (row 3)"},
    {"quaternion_gap_at_end", kH1 + h1Row("0", "1,0,0,0") + h1Row("0.1", ",,,"), kBareYaml, false,
     3, "H1.qw..qz", "gap at the end"},
    // the YAML
    {"yaml_syntax_error", kJ + "0,0\n1,0\n", "scene: [\n", true, 2, "", "YAML syntax error"},
    {"yaml_not_mapping", kJ + "0,0\n1,0\n", "- 1\n", true, 1, "", "expected a mapping"},
    {"yaml_unknown_key", kJ + "0,0\n1,0\n", "scene: {}\nrobot: arm.yaml\n", true, 2, "robot",
     "unknown key"},
    {"yaml_no_scene", kJ + "0,0\n1,0\n", "keyframes: [0]\n", true, 1, "scene",
     "missing required key"},
    {"scene_wrong_type", kJ + "0,0\n1,0\n", "scene: [1, 2]\n", true, 1, "scene",
     "a scene file path or an inline scene"},
    {"scene_file_missing", kJ + "0,0\n1,0\n", "scene: no_such_scene.yaml\n", true, 1, "scene",
     "scene file not found"},
    {"inline_scene_error", kJ + "0,0\n1,0\n", "scene:\n  objects:\n    Cup: {shape: {cone: 1}}\n",
     true, 3, "cone", "unknown shape"},
    {"sensors_not_mapping", kJ + "0,0\n1,0\n", "scene: {}\nsensors: [F1]\n", true, 2, "sensors",
     "a mapping of sensor names"},
    {"sensor_name", kJ + "0,0\n1,0\n", "scene: {}\nsensors:\n  S1: {frame: world}\n", true, 3, "S1",
     "a sensor name is F<n>"},
    {"sensor_without_frame", kJ + "0,0\n1,0\n", "scene: {}\nsensors:\n  F1: {}\n", true, 3, "frame",
     "missing required key"},
    {"sensor_unknown_key", kJ + "0,0\n1,0\n", "scene: {}\nsensors:\n  F1: {frame: world, z: 1}\n",
     true, 3, "z", "unknown key"},
    {"sensor_without_channels", kJ + "0,0\n1,0\n", "scene: {}\nsensors:\n  F1: {frame: world}\n",
     true, 3, "F1", "declared sensor without force channels"},
    {"sensor_frame_unknown", "t,F1.fx,F1.fy,F1.fz\n0,0,0,0\n1,0,0,0\n",
     "scene: {}\nsensors:\n  F1: {frame: H1}\n", true, 3, "frame", "unknown frame"},
    {"sensor_frame_unknown_feature", "t,F1.fx,F1.fy,F1.fz\n0,0,0,0\n1,0,0,0\n",
     "scene: {objects: {Cup: {shape: {box: [1, 1, 1]}}}}\nsensors:\n  F1: {frame: Cup.rim}\n", true,
     3, "frame", "unknown frame"},
    {"keyframes_not_increasing", kJ + "0,0\n1,0\n", "scene: {}\nkeyframes: [0, 0.5, 0.5]\n", true,
     2, "keyframes", "keyframes must increase"},
    {"keyframe_outside", kJ + "0,0\n1,0\n", "scene: {}\nkeyframes: [0, 1.5]\n", true, 2,
     "keyframes", "keyframe outside the recording [0, 1] s"},
    {"keyframes_not_numbers", kJ + "0,0\n1,0\n", "scene: {}\nkeyframes: [start]\n", true, 2,
     "keyframes", "expected a number"},
    {"held_object_without_pose", kF1 + "0,0,0,0,0,0,0,1,0,0,0\n1,0,0,0,0,0,0,1,0,0,0\n",
     "scene:\n  objects:\n    Cup:\n      shape: {box: [1, 1, 1]}\n      held_by: H2\n"
     "sensors: {F1: {frame: H1}}\n",
     true, 3, "Cup", "held object without a recorded pose"},
};

class BadDemoTest : public ::testing::TestWithParam<BadDemo> {};

TEST_P(BadDemoTest, IsRefusedWithFileLineKeyAndProblem) {
  const BadDemo& bad = GetParam();
  const test::TempDir dir;
  const fs::path csv = writeDemo(dir, bad.name, bad.csv, bad.yaml);
  const InputError e = loadError(csv);
  const fs::path file = bad.in_yaml ? fs::path(csv).replace_extension(".yaml") : csv;
  EXPECT_EQ(e.where().file, file.string()) << e.what();
  EXPECT_EQ(e.where().line, bad.line) << e.what();
  EXPECT_EQ(e.key(), bad.key) << e.what();
  EXPECT_THAT(e.problem(), HasSubstr(bad.problem)) << e.what();
}

INSTANTIATE_TEST_SUITE_P(Cases, BadDemoTest, ::testing::ValuesIn(kBadDemos),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(DemonstrationTest, ErrorsNameTheCellAndItsColumn) {
  const test::TempDir dir;
  const InputError e = loadError(writeDemo(dir, "cell", "t,G1.j0\n0,0\n0.1,  1.5x\n", kBareYaml));
  EXPECT_EQ(e.value(), "1.5x");
  EXPECT_EQ(e.where().column, 7);
  const InputError q = loadError(writeDemo(
      dir, "norm", kH1 + h1Row("0", "1,0,0,0") + h1Row("0.1", "0.5,0.5,0.5,0.2"), kBareYaml));
  EXPECT_EQ(q.value(), "0.5, 0.5, 0.5, 0.2");
  const InputError t = loadError(writeDemo(dir, "time", kJ + "0,0\n0.5,0\n0.25,0\n", kBareYaml));
  EXPECT_EQ(t.value(), "0.25");
  EXPECT_THAT(t.problem(), HasSubstr("t = 0.5"));
}

TEST(DemonstrationTest, RefusesAMissingYamlOrCsv) {
  const test::TempDir dir;
  const fs::path csv = writeDemo(dir, "lonely", kJ + "0,0\n1,0\n", std::nullopt);
  const InputError e = loadError(csv);
  EXPECT_EQ(e.where().file, csv.string());
  EXPECT_THAT(e.problem(), HasSubstr("no demonstration YAML"));
  EXPECT_EQ(e.value(), (dir.path() / "lonely.yaml").string());
  EXPECT_THAT(loadError(dir.path() / "absent.csv").problem(), HasSubstr("cannot read"));
  EXPECT_THAT(loadError(writeDemo(dir, "empty", "", kBareYaml)).problem(), HasSubstr("empty"));
}

/// Expects the same recorded content (the gaps aside: a written demonstration has none).
void expectSameDemo(const Demonstration& a, const Demonstration& b) {
  EXPECT_EQ(a.name, b.name);
  EXPECT_EQ(a.times, b.times);
  ASSERT_EQ(a.poses.size(), b.poses.size());
  for (const auto& [entity, series] : a.poses) {
    ASSERT_EQ(series.size(), b.poses.at(entity).size());
    for (std::size_t r = 0; r < series.size(); ++r) {
      EXPECT_EQ(series[r].position, b.poses.at(entity)[r].position);
      EXPECT_LT(angle(series[r].orientation, b.poses.at(entity)[r].orientation), 1e-12);
    }
  }
  EXPECT_EQ(a.joints, b.joints);
  EXPECT_EQ(a.forces, b.forces);
  EXPECT_EQ(a.sensor_frames, b.sensor_frames);
  EXPECT_EQ(a.keyframes, b.keyframes);
  ASSERT_EQ(a.scene.objects.size(), b.scene.objects.size());
  for (std::size_t i = 0; i < a.scene.objects.size(); ++i) {
    const robot::SceneObject& x = a.scene.objects[i];
    const robot::SceneObject& y = b.scene.objects[i];
    EXPECT_EQ(x.name, y.name);
    EXPECT_EQ(x.shape.size, y.shape.size);
    EXPECT_TRUE(x.pose.isApprox(y.pose, 1e-12));
    EXPECT_EQ(x.held_by, y.held_by);
    EXPECT_EQ(x.features.size(), y.features.size());
  }
}

TEST(DemonstrationTest, WritesWhatItReads) {
  const test::TempDir dir;
  const std::string csv = "t" + poseHeader("Bottle") + ",G1.j0,G1.j1,F1.fx,F1.fy,F1.fz" +
                          poseHeader("H1") +
                          "\n0,0.25,0.2,0.3,1,0,0,0,0.5,-0.5,0,0,1,0,0,0,1,0,0,0\n"
                          "0.1,,0.2,0.3,,,,,0.6,-0.4,0,0.5,2,0,0,0,0,1,0,0\n"
                          "0.2,0.75,0.2,0.3,0,0,1,0,0.7,-0.3,1,1,3,0,0,0.1,0,0,1,0\n";
  const Demonstration original = loadDemonstration(writeDemo(dir, "pour", csv, kYaml));
  ASSERT_EQ(original.gaps.size(), 5u);
  fs::create_directories(dir.path() / "out");
  const fs::path written = writeDemonstration(dir.path() / "out", original);
  EXPECT_EQ(written, dir.path() / "out/pour.csv");
  const Demonstration reread = loadDemonstration(written);
  expectSameDemo(original, reread);
  EXPECT_TRUE(reread.gaps.empty());
  const std::string text = test::readFile(written);
  EXPECT_EQ(text.substr(0, text.find('\n')),  // poses, joints, forces, each by name
            "t" + poseHeader("Bottle") + poseHeader("H1") + ",G1.j0,G1.j1,F1.fx,F1.fy,F1.fz");
  EXPECT_THAT(text, HasSubstr("\n0.1,0.5,0.2,0.3,"));  // the filled sample, exact
  const std::string yaml = test::readFile(dir.path() / "out/pour.yaml");
  EXPECT_THAT(yaml, HasSubstr("scene:\n  objects:\n    Cup:\n"));
  EXPECT_THAT(yaml, HasSubstr("sensors:\n  F1: {frame: Bottle}\nkeyframes: [0, 0.1, 0.2]\n"));
  writeDemonstration(dir.path(), reread);  // over the original files
  expectSameDemo(original, loadDemonstration(dir.path() / "pour.csv"));
}

TEST(DemonstrationTest, WritesTheSceneFileRelativeToTheFolder) {
  const test::TempDir dir;
  dir.write("scenes/table.yaml", "objects:\n  Table:\n    shape: {box: [1, 1, 0.1]}\n");
  dir.write("wipe.yaml", "scene: scenes/table.yaml\n");
  const Demonstration demo = loadDemonstration(dir.write("wipe.csv", "t,G1.j0\n0,0\n0.5,0.25\n"));
  fs::create_directories(dir.path() / "copies");
  const fs::path copy = writeDemonstration(dir.path() / "copies", demo);
  EXPECT_EQ(test::readFile(dir.path() / "copies/wipe.yaml"), "scene: ../scenes/table.yaml\n");
  EXPECT_EQ(test::readFile(copy), "t,G1.j0\n0,0\n0.5,0.25\n");
  expectSameDemo(demo, loadDemonstration(copy));
}

TEST(DemonstrationTest, WriterRefusesWhatItCannotWrite) {
  const test::TempDir dir;
  Demonstration demo;
  demo.times = {0, 1};
  EXPECT_THROW(writeDemonstration(dir.path(), demo), UsageError);  // no name
  demo.name = "d";
  demo.joints["G1"] = {Eigen::VectorXd::Zero(2)};
  EXPECT_THROW(writeDemonstration(dir.path(), demo), UsageError);  // 1 sample for 2 times
  demo.joints["G1"].push_back(Eigen::VectorXd::Zero(3));
  EXPECT_THROW(writeDemonstration(dir.path(), demo), UsageError);  // lengths differ
  demo.joints["G1"].back() = Eigen::VectorXd::Zero(2);
  EXPECT_THROW(writeDemonstration(dir.path() / "no/such/folder", demo), InputError);
  EXPECT_NO_THROW(writeDemonstration(dir.path(), demo));
}

// ---- hostile input (fuzzing, bounded work) ------------------------------------------------

/// A demonstration of tests/data/fuzz/demonstration/.
fs::path fuzzDemo(const std::string& name) {
  return fs::path(STRATAGEM_SOURCE_DIR) / "tests/data/fuzz/demonstration" / (name + ".csv");
}

TEST(DemonstrationTest, RefusesAFeatureBeyondTheWorkspaceBound) {
  // `stratagem learn` hung in region fitting on a scene with a feature at z = 1e308.
  const fs::path csv = fuzzDemo("far_feature");
  const InputError e = loadError(csv);
  EXPECT_EQ(e.where().file, fs::path(csv).replace_extension(".yaml").string());
  EXPECT_EQ(e.where().line, 9);
  EXPECT_EQ(e.key(), "xyz");
  EXPECT_EQ(e.value(), "1e308");
  EXPECT_THAT(e.problem(), HasSubstr("workspace bound (at most 1000 m"));
}

TEST(DemonstrationTest, RefusesARecordedPositionBeyondTheWorkspaceBound) {
  const fs::path csv = fuzzDemo("far_position");
  const InputError e = loadError(csv);
  EXPECT_EQ(e.where().file, csv.string());
  EXPECT_EQ(e.where().line, 3);
  EXPECT_EQ(e.key(), "Cup.z");
  EXPECT_EQ(e.value(), "1e+300");
  EXPECT_THAT(e.problem(), HasSubstr("workspace bound (at most 1000 m"));
}

TEST(DemonstrationTest, RefusesAGigabyteCsvBeforeReadingIt) {
  const test::TempDir dir;
  const fs::path csv = writeDemo(dir, "huge", kJ + "0,0\n1,0\n", kBareYaml);
  fs::resize_file(csv, std::uintmax_t{1} << 30);  // sparse: nothing is written
  const InputError e = loadError(csv);
  EXPECT_EQ(e.where().file, csv.string());
  EXPECT_THAT(e.problem(), HasSubstr("too large: at most 268435456 bytes (256 MiB) are read"));
}

TEST(DemonstrationTest, RefusesACsvLargerThanTheGivenLimit) {
  const test::TempDir dir;
  const fs::path csv = writeDemo(dir, "long", kJ + "0,0\n1,0\n2,0\n", kBareYaml);
  EXPECT_NO_THROW(loadDemonstration(csv, fs::file_size(csv)));
  try {
    loadDemonstration(csv, fs::file_size(csv) - 1);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.problem(), HasSubstr("too large: at most"));
  }
}

TEST(DemonstrationTest, RefusesAnEndlessCsvAsSoonAsItPassesTheLimit) {
  // /dev/zero has no size and never ends: reading stops at the limit.
  const test::TempDir dir;
  dir.write("zero.yaml", kBareYaml);
  fs::create_symlink("/dev/zero", dir.path() / "zero.csv");
  try {
    loadDemonstration(dir.path() / "zero.csv", 1 << 20);
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_THAT(e.problem(), HasSubstr("too large: at most 1048576 bytes (1 MiB)"));
  }
}

}  // namespace
}  // namespace stratagem::learning
