// `stratagem bench` end to end: a small suite, the table, the JSON, and bad input.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cstdlib>

#include <nlohmann/json.hpp>

#include "cli_test.h"

namespace stratagem::test {
namespace {

const std::string kSource = std::string(STRATAGEM_SOURCE_DIR) + "/";

std::filesystem::path writeSuite(const TempDir& dir) {
  return dir.write("suite.yaml",
                   "experiments:\n  - id: S\n    title: sequential\n"
                   "    strategy: " +
                       kSource +
                       "tests/data/planning/sequential.yaml\n"
                       "    planners: [tdcsp-birrt]\n"
                       "    paper: {tdcsp: {time_s: 2.0, success: 0.9}}\n");
}

TEST(BenchCliTest, PrintsTheTableAndWritesJson) {
  const TempDir dir;
  const std::string json_file = (dir.path() / "bench.json").string();
  const RunResult bench = runStratagem("bench --suite '" + writeSuite(dir).string() +
                                       "' --runs 2 --threads 2 --json '" + json_file + "'");
  ASSERT_EQ(bench.exit_code, 0) << bench.out << bench.err;
  EXPECT_NE(bench.out.find("S sequential"), std::string::npos) << bench.out;
  EXPECT_NE(bench.out.find("2/2 (100%)"), std::string::npos) << bench.out;
  EXPECT_NE(bench.err.find("2/2 runs"), std::string::npos) << bench.err;  // progress, not a tty
  const auto json = nlohmann::json::parse(readFile(json_file));
  EXPECT_EQ(json.at("format"), "stratagem.bench/1");
  EXPECT_EQ(json.at("rows").at(0).at("successes"), 2);
  EXPECT_EQ(json.at("threads"), 2);
}

TEST(BenchCliTest, SigintStopsItAndResumeRunsWhatIsMissing) {
  const TempDir dir;
  const std::string suite = writeSuite(dir).string();
  const std::string json_file = (dir.path() / "bench.json").string();
  // SIGINT a moment after it starts
  const std::string out = (dir.path() / "out").string();
  const int status =
      std::system(("'" + std::string(STRATAGEM_EXE) + "' bench --suite '" + suite +
                   "' --runs 40 --threads 1 --budget 600 --json '" + json_file + "' >'" + out +
                   "' 2>/dev/null & pid=$!; sleep 1; kill -INT $pid; wait $pid")
                      .c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130) << readFile(out);
  EXPECT_NE(readFile(out).find("interrupted"), std::string::npos) << readFile(out);
  EXPECT_NE(readFile(out).find("--resume " + json_file), std::string::npos) << readFile(out);
  const auto partial = nlohmann::json::parse(readFile(json_file));  // a whole file
  const int finished = partial.at("rows").at(0).at("runs").get<int>();
  EXPECT_LT(finished, 40);
  const RunResult resumed =
      runStratagem("bench --suite '" + suite + "' --runs 40 --threads 2 --budget 600 --resume '" +
                   json_file + "'");
  ASSERT_EQ(resumed.exit_code, 0) << resumed.out << resumed.err;
  EXPECT_NE(resumed.out.find("40/40 (100%)"), std::string::npos) << resumed.out;
  const std::string log = readFile(json_file + ".runs.jsonl");
  EXPECT_EQ(std::count(log.begin(), log.end(), '\n'), 40);
  EXPECT_EQ(runStratagem("bench --suite '" + suite + "' --json a.json --resume b.json").exit_code,
            2);
}

TEST(BenchCliTest, BadInputExitsTwoWithAMessage) {
  const TempDir dir;
  const std::string suite = writeSuite(dir).string();
  const RunResult runs = runStratagem("bench --suite '" + suite + "' --runs 0");
  EXPECT_EQ(runs.exit_code, 2);
  EXPECT_NE(runs.err.find("--runs"), std::string::npos) << runs.err;
  const RunResult id = runStratagem("bench --suite '" + suite + "' --experiments S,Q");
  EXPECT_EQ(id.exit_code, 2);
  EXPECT_NE(id.err.find("'Q'"), std::string::npos) << id.err;
  const auto broken = dir.write("broken.yaml", "experiments:\n  - id: S\n    stratgy: x.yaml\n");
  const RunResult key = runStratagem("bench --suite '" + broken.string() + "'");
  EXPECT_EQ(key.exit_code, 2);
  EXPECT_NE(key.err.find("broken.yaml:3"), std::string::npos) << key.err;
  EXPECT_NE(key.err.find("stratgy"), std::string::npos) << key.err;
}

}  // namespace
}  // namespace stratagem::test
