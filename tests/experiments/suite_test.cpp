// The benchmark suite file: the project's own, and every kind of bad input.
#include "stratagem/experiments/suite.h"

#include <gtest/gtest.h>

#include "stratagem/core/error.h"
#include "temp_dir.h"

namespace stratagem::experiments {
namespace {

const std::string kSource = std::string(STRATAGEM_SOURCE_DIR) + "/";

/// A suite of one experiment whose body (indented under `- `) is `body`.
std::string oneExperiment(const std::string& body) {
  return "experiments:\n  - id: S\n    strategy: " + kSource +
         "tests/data/planning/sequential.yaml\n" + body;
}

/// The InputError message of loading `text` as a suite file.
std::string loadError(const std::string& text) {
  const test::TempDir dir;
  try {
    loadSuite(dir.write("suite.yaml", text));
  } catch (const InputError& e) {
    return e.what();
  }
  ADD_FAILURE() << "no error for:\n" << text;
  return {};
}

TEST(SuiteTest, ProjectSuiteHasThePapersExperiments) {
  const Suite suite = loadSuite(kSource + "data/experiments.yaml");
  ASSERT_GE(suite.experiments.size(), 3u);
  const Experiment& a = suite.experiments.front();
  EXPECT_EQ(a.id, "A");
  EXPECT_TRUE(std::filesystem::is_regular_file(a.strategy));
  ASSERT_TRUE(a.paper_tdcsp.time_s.has_value());
  EXPECT_DOUBLE_EQ(*a.paper_tdcsp.time_s, 5.3);
  EXPECT_DOUBLE_EQ(*a.paper_tdcsp.success, 0.90);
  for (const Experiment& e : suite.experiments) {
    EXPECT_FALSE(e.planners.empty()) << e.id;
    // every row is the paper's but our pick and place, which has no figure there
    EXPECT_EQ(e.paper_tdcsp.success.has_value(), e.id != "PP") << e.id;
  }
}

TEST(SuiteTest, ReadsPaperFiguresAndMapsPlannersToColumns) {
  const test::TempDir dir;
  const Suite suite = loadSuite(
      dir.write("suite.yaml", oneExperiment("    planners: [tdcsp-birrt, birrt, ompl-projected]\n"
                                            "    paper: {tdcsp: {time_s: 1.12, success: 0.99},\n"
                                            "            rrt: {time_above_s: 20, success: 0}}\n")));
  const Experiment& e = suite.experiments.at(0);
  EXPECT_EQ(e.planners.size(), 3u);
  EXPECT_EQ(paperFigureFor(e, "tdcsp-birrt"), &e.paper_tdcsp);
  EXPECT_EQ(paperFigureFor(e, "tdcsp-rrt"), &e.paper_tdcsp);
  EXPECT_EQ(paperFigureFor(e, "birrt"), &e.paper_rrt);
  EXPECT_EQ(paperFigureFor(e, "ompl-projected"), nullptr);
  EXPECT_FALSE(e.paper_rrt.time_s.has_value());
  EXPECT_DOUBLE_EQ(*e.paper_rrt.time_above_s, 20);
  EXPECT_DOUBLE_EQ(*e.paper_rrt.success, 0);
}

TEST(SuiteTest, RefusesBadInputNamingLineKeyAndValue) {
  const std::string unknown_key =
      loadError(oneExperiment("    planners: [tdcsp-birrt]\n    runs: 5\n"));
  EXPECT_NE(unknown_key.find("suite.yaml:5"), std::string::npos) << unknown_key;
  EXPECT_NE(unknown_key.find("runs"), std::string::npos) << unknown_key;
  const std::string planner = loadError(oneExperiment("    planners: [tdcsp-birrt, simplex]\n"));
  EXPECT_NE(planner.find("unknown planner"), std::string::npos) << planner;
  EXPECT_NE(planner.find("simplex"), std::string::npos) << planner;
  const std::string missing = loadError(
      "experiments:\n  - id: S\n    strategy: nowhere.yaml\n    planners: [tdcsp-birrt]\n");
  EXPECT_NE(missing.find("no such strategy file"), std::string::npos) << missing;
  EXPECT_NE(missing.find("suite.yaml:3"), std::string::npos) << missing;
  const std::string success =
      loadError(oneExperiment("    planners: [birrt]\n    paper: {rrt: {success: 1.5}}\n"));
  EXPECT_NE(success.find("[0, 1]"), std::string::npos) << success;
  const std::string negative =
      loadError(oneExperiment("    planners: [birrt]\n    paper: {rrt: {time_s: -2}}\n"));
  EXPECT_NE(negative.find(">= 0"), std::string::npos) << negative;
  const std::string both = loadError(
      oneExperiment("    planners: [birrt]\n    paper: {rrt: {time_s: 2, time_above_s: 20}}\n"));
  EXPECT_NE(both.find("not both"), std::string::npos) << both;
  const std::string none = loadError(oneExperiment("    planners: []\n"));
  EXPECT_NE(none.find("at least one planner"), std::string::npos) << none;
  const std::string twice = oneExperiment("    planners: [tdcsp-birrt]\n");
  const std::string duplicate =
      loadError(twice + twice.substr(std::string("experiments:\n").size()));
  EXPECT_NE(duplicate.find("duplicate experiment id"), std::string::npos) << duplicate;
  EXPECT_NE(loadError("experiments: []\n").find("no experiment"), std::string::npos);
}

TEST(SuiteTest, SelectsExperimentsAndPlanners) {
  const Suite suite = loadSuite(kSource + "data/experiments.yaml");
  const Suite some = selectExperiments(suite, {"A"}, {"tdcsp-rrt"});
  ASSERT_EQ(some.experiments.size(), 1u);
  EXPECT_EQ(some.experiments[0].id, "A");
  EXPECT_EQ(some.experiments[0].planners, std::vector<std::string>{"tdcsp-rrt"});
  EXPECT_EQ(selectExperiments(suite, {}, {}).experiments.size(), suite.experiments.size());
  EXPECT_THROW(selectExperiments(suite, {"Z9"}, {}), InputError);
  EXPECT_THROW(selectExperiments(suite, {"A"}, {"birrt"}), InputError);  // A has no baseline
}

}  // namespace
}  // namespace stratagem::experiments
