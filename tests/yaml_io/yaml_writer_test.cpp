#include "stratagem/yaml_io/yaml_writer.h"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "stratagem/yaml_io/yaml_reader.h"

namespace stratagem::yaml_io {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// The number the reader reads from `text`.
double readBack(const std::string& text) {
  const Document doc{"<test>", {}, YAML::Load("v: " + text)};
  return readNumber(MapReader(Field::root(doc), {"v"}).required("v"));
}

TEST(YamlWriterTest, NumbersAreShortAndExact) {
  EXPECT_EQ(numberText(0.1), "0.1");
  EXPECT_EQ(numberText(5), "5");
  EXPECT_EQ(numberText(-0.25), "-0.25");
  EXPECT_EQ(numberText(kInf), ".inf");
  EXPECT_EQ(numberText(-kInf), "-.inf");
  for (const double v : {0.1, 1.0 / 3.0, 1e-300, -5.0, 5e22, 0.1 + 0.2, kInf, -kInf}) {
    EXPECT_EQ(readBack(numberText(v)), v) << numberText(v);
  }
  EXPECT_THROW(numberText(std::nan("")), UsageError);
}

TEST(YamlWriterTest, ListsPairsAndPosesAreFlowStyle) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "list" << YAML::Value;
  emitNumbers(out, {0, 0.5, kInf});
  out << YAML::Key << "pair" << YAML::Value;
  emitPair(out, {-kInf, 2});
  out << YAML::Key << "pose" << YAML::Value;
  emitPose(out, Pose{{0, 0, 0.1}, {0, 90, 0}});
  out << YAML::Key << "only_rpy" << YAML::Value;
  emitPose(out, Pose{{0, 0, 0}, {180, 0, 0}});
  out << YAML::Key << "identity" << YAML::Value;
  emitPose(out, Pose{});
  out << YAML::EndMap;
  EXPECT_EQ(std::string(out.c_str()),
            "list: [0, 0.5, .inf]\npair: [-.inf, 2]\npose: {xyz: [0, 0, 0.1], rpy_deg: [0, 90, "
            "0]}\nonly_rpy: {rpy_deg: [180, 0, 0]}\nidentity: {}");
  const Document doc{"<test>", {}, YAML::Load(out.c_str())};
  const MapReader map(Field::root(doc), {"list", "pair", "pose", "only_rpy", "identity"});
  EXPECT_EQ(readNumbers(map.required("list")), (std::vector<double>{0, 0.5, kInf}));
  EXPECT_EQ(readPair(map.required("pair")), (Interval<double>{-kInf, 2}));
  const Pose pose = readPose(map.required("pose"));
  EXPECT_EQ(pose.xyz, Eigen::Vector3d(0, 0, 0.1));
  EXPECT_EQ(pose.rpy_deg, Eigen::Vector3d(0, 90, 0));
  EXPECT_TRUE(readPose(map.required("identity")).isIdentity());
}

TEST(YamlWriterTest, PathsAreRelativeToTheFolderOfTheFile) {
  EXPECT_EQ(pathText("/data/robots/arm.yaml", "/data/strategies"), "../robots/arm.yaml");
  EXPECT_EQ(pathText("/data/robots/arm.yaml", "/data/strategies/"), "../robots/arm.yaml");
  EXPECT_EQ(pathText("/data/x/../robots/arm.yaml", "/data"), "robots/arm.yaml");
  EXPECT_EQ(pathText("/abs/robot.yaml", "/"), "abs/robot.yaml");
  EXPECT_EQ(pathText("robots/arm.yaml", ""), "robots/arm.yaml");
  const auto cwd = std::filesystem::current_path();
  EXPECT_EQ(pathText("robots/arm.yaml", cwd / "strategies"), "../robots/arm.yaml");
}

}  // namespace
}  // namespace stratagem::yaml_io
