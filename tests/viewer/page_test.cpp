// A page's parts: base64, the HTML wrapper that no embedded text can close early, the strategy
// graph drawn by Graphviz with the titles the page matches, and the robot's meshes embedded.
#include "stratagem/viewer/page.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "stratagem/api/problem.h"
#include "temp_dir.h"

namespace stratagem::viewer {
namespace {

namespace fs = std::filesystem;
using ::testing::HasSubstr;
using ::testing::Not;

const std::string kData = std::string(STRATAGEM_SOURCE_DIR) + "/data/";
const fs::path kWamUrdf = "/usr/share/doc/dart/data/urdf/wam/wam.urdf";

std::size_t count(const std::string& text, const std::string& part) {
  std::size_t n = 0;
  for (std::size_t at = text.find(part); at != std::string::npos; at = text.find(part, at + 1)) ++n;
  return n;
}

TEST(PageTest, EncodesBase64AsRfc4648Does) {
  EXPECT_EQ(base64(""), "");
  EXPECT_EQ(base64("f"), "Zg==");
  EXPECT_EQ(base64("fo"), "Zm8=");
  EXPECT_EQ(base64("foo"), "Zm9v");
  EXPECT_EQ(base64("foob"), "Zm9vYg==");
  EXPECT_EQ(base64("fooba"), "Zm9vYmE=");
  EXPECT_EQ(base64("foobar"), "Zm9vYmFy");
  EXPECT_EQ(base64(std::string("\xff\x00\x80", 3)), "/wCA");
}

TEST(PageTest, NoEmbeddedTextClosesItsScriptEarly) {
  const nlohmann::json data{{"name", "</script><script>alert(1)</script>"}};
  const std::string html = pageHtml(data, "a <b> & c", "var s = '</script>';");
  EXPECT_EQ(count(html, "</script>"), 2u);  // the data's and the script's own ends
  EXPECT_THAT(html, HasSubstr("<title>a &lt;b&gt; &amp; c</title>"));
  const std::size_t start = html.find("application/json\">") + 18;
  const std::string embedded = html.substr(start, html.find("</script>") - start);
  EXPECT_EQ(embedded.find('<'), std::string::npos);
  EXPECT_EQ(nlohmann::json::parse(embedded), data);
  EXPECT_EQ(pageHtml({}, "", "a = '<!-- <script>';").find("<!--"), std::string::npos);
}

TEST(PageTest, DrawsTheGraphWithTheTitlesThePageMatches) {
  const api::Problem problem = api::loadProblem(kData + "strategies/pour_in.yaml", {}, {}, {});
  const std::string svg = graphSvg(problem.expanded);
  EXPECT_EQ(svg.rfind("<svg", 0), 0u);
  EXPECT_THAT(svg, HasSubstr("<title>cup_placed</title>"));
  EXPECT_THAT(svg, HasSubstr("<title>start&#45;&gt;cup_placed</title>"));
}

TEST(PageTest, EmbedsTheVisualMeshesOfAThirdPartyRobot) {
  if (!fs::exists(kWamUrdf)) GTEST_SKIP() << kWamUrdf << " not installed (dart-doc)";
  const test::TempDir dir;
  const fs::path setup = dir.write(
      "wam.yaml", "urdf: " + kWamUrdf.string() +
                      "\npackages: {herb_description: " + kWamUrdf.parent_path().string() +
                      "}\nmanipulators:\n  H1: {base: /wam_base, tip: /wam7}\n");
  const nlohmann::json assets = robotAssets(robot::RobotModel::load(setup));
  const auto& meshes = assets["meshes"];
  std::size_t dae = 0;
  for (const auto& [key, mesh] : meshes.items()) dae += mesh["format"] == "dae" ? 1 : 0;
  EXPECT_EQ(dae, 8u);  // wam_base and wam1..wam7, visuals only
  const std::string uri = "package://herb_description/meshes/wam/wam1.dae";
  ASSERT_TRUE(meshes.contains(uri));
  EXPECT_EQ(meshes[uri]["format"], "dae");
  const auto bytes = fs::file_size(kWamUrdf.parent_path() / "meshes/wam/wam1.dae");
  EXPECT_EQ(meshes[uri]["base64"].get<std::string>().size(), 4 * ((bytes + 2) / 3));
  EXPECT_THAT(assets["urdf"].get<std::string>(), HasSubstr("<robot"));
  EXPECT_THAT(meshes.dump(), Not(HasSubstr("collision.STL")));
  // the textures its DAE files name, at the URI their relative paths give
  const std::string texture = "package://herb_description/meshes/images/shoulder_256x.jpg";
  ASSERT_TRUE(meshes.contains(texture)) << meshes.size();
  EXPECT_EQ(meshes[texture]["format"], "jpg");
}

}  // namespace
}  // namespace stratagem::viewer
