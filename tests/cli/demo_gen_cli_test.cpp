// `stratagem demo-gen` end to end: files written and readable as demonstrations, keyframes,
// same seed same bytes, exit codes.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>

#include "cli_test.h"
#include "stratagem/learning/demonstration.h"

namespace stratagem::test {
namespace {

const std::string kSource = std::string(STRATAGEM_SOURCE_DIR) + "/";
const std::string kSequential = kSource + "tests/data/planning/sequential.yaml";

std::string demoGen(const std::string& strategy, const std::filesystem::path& out,
                    const std::string& more = "") {
  return "demo-gen '" + strategy + "' -o '" + out.string() + "' " + more;
}

TEST(DemoGenCliTest, WritesDemonstrationsWithKeyframesSameSeedSameBytes) {
  const TempDir dir;
  const RunResult run = runStratagem(demoGen(kSequential, dir.path() / "a", "--n 2 --seed 4"));
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  EXPECT_NE(run.out.find("2 demonstration(s) of sequential"), std::string::npos) << run.out;
  for (const char* stem : {"sequential_01", "sequential_02"}) {
    const auto csv = dir.path() / "a" / (std::string(stem) + ".csv");
    const learning::Demonstration demo = learning::loadDemonstration(csv);
    ASSERT_TRUE(demo.keyframes.has_value()) << stem;
    EXPECT_EQ(demo.keyframes->size(), 3u) << stem;  // start, a, end
    EXPECT_EQ(demo.keyframes->back(), demo.times.back());
    EXPECT_TRUE(demo.poses.count("Bottle") && demo.poses.count("H1") && demo.joints.count("G2"));
  }
  ASSERT_EQ(runStratagem(demoGen(kSequential, dir.path() / "b", "--n 2 --seed 4")).exit_code, 0);
  for (const char* file : {"sequential_01.csv", "sequential_01.yaml", "sequential_02.csv"}) {
    EXPECT_EQ(readFile(dir.path() / "a" / file), readFile(dir.path() / "b" / file)) << file;
  }
  EXPECT_NE(readFile(dir.path() / "a" / "sequential_01.csv"),
            readFile(dir.path() / "a" / "sequential_02.csv"));
}

TEST(DemoGenCliTest, ResumeMakesOnlyTheMissingOnesAndTheSameFiles) {
  const TempDir dir;
  ASSERT_EQ(runStratagem(demoGen(kSequential, dir.path() / "whole", "--n 3 --seed 4")).exit_code,
            0);
  // a run that stopped after its first demonstration: the other two missing
  ASSERT_EQ(runStratagem(demoGen(kSequential, dir.path() / "cut", "--n 3 --seed 4")).exit_code, 0);
  for (const char* stem : {"sequential_02", "sequential_03"}) {
    std::filesystem::remove(dir.path() / "cut" / (std::string(stem) + ".csv"));
  }
  std::filesystem::remove(dir.path() / "cut" / "sequential_03.yaml");  // 02's yaml alone: remade
  const RunResult resumed =
      runStratagem(demoGen(kSequential, dir.path() / "cut", "--n 3 --seed 4 --resume"));
  ASSERT_EQ(resumed.exit_code, 0) << resumed.out << resumed.err;
  EXPECT_NE(resumed.out.find("2 demonstration(s)"), std::string::npos) << resumed.out;
  EXPECT_NE(resumed.out.find("1 kept from an earlier run"), std::string::npos) << resumed.out;
  for (const char* stem : {"sequential_01", "sequential_02", "sequential_03"}) {
    for (const char* ext : {".csv", ".yaml"}) {
      const std::string file = std::string(stem) + ext;
      EXPECT_EQ(readFile(dir.path() / "whole" / file), readFile(dir.path() / "cut" / file)) << file;
    }
  }
}

TEST(DemoGenCliTest, SigintKeepsTheWholeDemonstrationsWritten) {
  const TempDir dir;
  const auto out = dir.path() / "d";
  const std::string log = (dir.path() / "out").string();
  const int status = std::system(("'" + std::string(STRATAGEM_EXE) + "' " +
                                  demoGen(kSequential, out, "--n 40 --seed 4") + " >'" + log +
                                  "' 2>/dev/null & pid=$!; sleep 2; kill -INT $pid; wait $pid")
                                     .c_str());
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 130) << readFile(log);
  EXPECT_NE(readFile(log).find("interrupted"), std::string::npos) << readFile(log);
  int whole = 0;
  for (const auto& entry : std::filesystem::directory_iterator(out)) {
    if (entry.path().extension() != ".csv") continue;
    EXPECT_NO_THROW(learning::loadDemonstration(entry.path())) << entry.path();
    ++whole;
  }
  EXPECT_LT(whole, 40);
}

TEST(DemoGenCliTest, NamesTheFilesAsAsked) {
  const TempDir dir;
  const RunResult run =
      runStratagem(demoGen(kSequential, dir.path(), "--n 1 --name lift --jitter 0 --rate 50"));
  ASSERT_EQ(run.exit_code, 0) << run.out << run.err;
  const learning::Demonstration demo = learning::loadDemonstration(dir.path() / "lift_01.csv");
  EXPECT_NEAR(demo.times[1] - demo.times[0], 0.02, 1e-12);
}

TEST(DemoGenCliTest, BadInputExitsTwo) {
  const TempDir dir;
  const RunResult missing = runStratagem(demoGen(kSource + "no_such.yaml", dir.path()));
  EXPECT_EQ(missing.exit_code, 2) << missing.err;
  const RunResult none = runStratagem(demoGen(kSequential, dir.path(), "--n 0"));
  EXPECT_EQ(none.exit_code, 2) << none.err;
  EXPECT_NE(none.err.find("--n"), std::string::npos) << none.err;
  const RunResult noise = runStratagem(demoGen(kSequential, dir.path(), "--position-noise -1"));
  EXPECT_EQ(noise.exit_code, 2) << noise.err;
  EXPECT_NE(noise.err.find("position noise"), std::string::npos) << noise.err;
  const RunResult pauses =
      runStratagem(demoGen(kSequential, dir.path(), "--pause-min 1 --pause-max 0.5"));
  EXPECT_EQ(pauses.exit_code, 2) << pauses.err;
  EXPECT_TRUE(std::filesystem::is_empty(dir.path()));
}

TEST(DemoGenCliTest, ExitsOneWhenNothingCanBePlanned) {
  const TempDir dir;
  // the target must come within 0.5 s, the only arc lasts at least 1 s
  const auto strategy = dir.write("impossible.yaml",
                                  "strategy: impossible\n"
                                  "robot: " +
                                      kSource +
                                      "data/robots/bimanual_lwr.yaml\n"
                                      "scene: " +
                                      kSource +
                                      "data/scenes/kitchen.yaml\n"
                                      "nodes:\n  - id: start\n  - id: end\n    time: [0, 0.5]\n"
                                      "arcs:\n  - {from: start, to: end, duration: [1, 2]}\n");
  const RunResult run =
      runStratagem(demoGen(strategy.string(), dir.path() / "out", "--n 2 --attempts 1"));
  EXPECT_EQ(run.exit_code, 1) << run.out << run.err;
  EXPECT_NE(run.out.find("no demonstration"), std::string::npos) << run.out;
}

}  // namespace
}  // namespace stratagem::test
