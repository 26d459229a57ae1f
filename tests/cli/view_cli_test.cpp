// `stratagem view` and `stratagem report` end to end: a plan and an execution drawn as pages
// that embed what they show and inline the viewer's script; a benchmark as a report page; bad
// input exits 2 and writes nothing.
#include <gtest/gtest.h>

#include <nlohmann/json.hpp>

#include "cli_test.h"

namespace stratagem::test {
namespace {

namespace fs = std::filesystem;
const std::string kData = std::string(STRATAGEM_SOURCE_DIR) + "/data/";

/// The data a page embeds.
nlohmann::json embedded(const std::string& html) {
  const std::string open = "<script id=\"stratagem-data\" type=\"application/json\">";
  const std::size_t start = html.find(open) + open.size();
  return nlohmann::json::parse(html.substr(start, html.find("</script>", start) - start));
}

TEST(ViewCliTest, DrawsAPlanAndAnExecution) {
  const TempDir dir;
  const std::string grasp = kData + "strategies/force_grasp.yaml";
  const std::string plan = (dir.path() / "fg.json").string();
  const std::string exec = (dir.path() / "fg.execution.json").string();
  ASSERT_EQ(runStratagem("plan '" + grasp + "' --seed 1 -o '" + plan + "'").exit_code, 0);
  ASSERT_EQ(runStratagem("execute '" + grasp + "' '" + plan + "' --perturb 3 -o '" + exec + "'")
                .exit_code,
            0);
  for (const auto& [motion, kind] : {std::pair{plan, "plan"}, std::pair{exec, "execution"}}) {
    const std::string page = (dir.path() / (std::string(kind) + ".html")).string();
    const RunResult run = runStratagem("view '" + grasp + "' '" + motion + "' -o '" + page + "'");
    ASSERT_EQ(run.exit_code, 0) << run.err;
    EXPECT_NE(run.out.find("open it in a browser"), std::string::npos) << run.out;
    const std::string html = readFile(page);
    for (const char* fetch : {"<script src", "src=\"http", "href=\"http", "@import"})
      EXPECT_EQ(html.find(fetch), std::string::npos) << fetch << ": a page needs no network";
    const nlohmann::json data = embedded(html);
    EXPECT_EQ(data.at("kind"), kind);
    EXPECT_EQ(data.at("strategy"), "force_grasp");
    EXPECT_NE(data.at("graph_svg").get<std::string>().find("<svg"), std::string::npos);
  }
}

TEST(ViewCliTest, DrawsABenchmarkReport) {
  const TempDir dir;
  const std::string bench = (dir.path() / "bench.json").string();
  ASSERT_EQ(runStratagem("bench --experiments D2.3 --planners tdcsp-birrt --runs 2 --json '" +
                         bench + "'")
                .exit_code,
            0);
  const std::string page = (dir.path() / "bench.html").string();
  const RunResult run = runStratagem("report '" + bench + "' -o '" + page + "'");
  ASSERT_EQ(run.exit_code, 0) << run.err;
  const nlohmann::json data = embedded(readFile(page));
  EXPECT_EQ(data.at("format"), "stratagem.report/1");
  EXPECT_EQ(data.at("bench").at("results").size(), 2u);
}

TEST(ViewCliTest, BadInputExitsTwoAndWritesNothing) {
  const TempDir dir;
  const fs::path page = dir.path() / "page.html";
  const auto wrong = dir.write("wrong.json", R"({"format": "stratagem.trajectory/1",
    "joint_names": ["a"], "points": [{"t": 0, "q": [0]}], "node_times": {}})");
  const RunResult joints = runStratagem("view '" + kData + "strategies/pour_in.yaml' '" +
                                        wrong.string() + "' -o '" + page.string() + "'");
  EXPECT_EQ(joints.exit_code, 2);
  EXPECT_NE(joints.err.find("joint_names"), std::string::npos) << joints.err;
  const RunResult rate = runStratagem("view '" + kData + "strategies/pour_in.yaml' '" +
                                      wrong.string() + "' --rate 0 -o '" + page.string() + "'");
  EXPECT_EQ(rate.exit_code, 2);
  const RunResult report =
      runStratagem("report '" + wrong.string() + "' -o '" + page.string() + "'");
  EXPECT_EQ(report.exit_code, 2);
  EXPECT_NE(report.err.find("stratagem.bench/1"), std::string::npos) << report.err;
  EXPECT_FALSE(fs::exists(page));
}

}  // namespace
}  // namespace stratagem::test
