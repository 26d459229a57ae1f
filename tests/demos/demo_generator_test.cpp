#include "stratagem/demos/demo_generator.h"

#include <gtest/gtest.h>

#include <cmath>

#include "stratagem/core/error.h"
#include "stratagem/learning/demonstration.h"
#include "stratagem/planning/strategy_planner.h"
#include "stratagem/robot/kinematics.h"
#include "stratagem/strategy/hierarchy.h"
#include "stratagem/strategy/strategy_io.h"
#include "stratagem/validation/validator.h"
#include "temp_dir.h"

namespace stratagem::demos {
namespace {

const std::string kData = std::string(STRATAGEM_SOURCE_DIR) + "/data/";

/// A strategy of data/strategies on the bimanual robot in a scene of data/scenes.
struct Task {
  robot::RobotModel robot;
  robot::Scene scene;
  strategy::StrategyGraph expanded;
};

Task loadTask(const std::string& strategy, const std::string& scene,
              const std::string& robot = "bimanual_lwr.yaml") {
  const std::string file = strategy.find('/') == std::string::npos
                               ? kData + "strategies/" + strategy
                               : std::string(STRATAGEM_SOURCE_DIR) + "/" + strategy;
  return {robot::RobotModel::load(kData + "robots/" + robot),
          robot::loadScene(kData + "scenes/" + scene),
          strategy::expandHierarchy(strategy::loadStrategy(file))};
}

DemoGenOptions fewDemos(int count, std::uint64_t seed) {
  DemoGenOptions options;
  options.count = count;
  options.seed = seed;
  options.name = "demo";
  options.budget_s = 3600;  // the cap decides: the same files however slow the build
  options.max_iterations = 1'000'000;
  return options;
}

/// The motion as a trajectory whose every sample the validator checks (and nothing between).
validation::Trajectory asTrajectory(const Task& task, const HumanMotion& motion) {
  validation::Trajectory trajectory;
  trajectory.joint_names = task.robot.jointNames();
  for (std::size_t k = 0; k < motion.times.size(); ++k)
    trajectory.points.push_back({motion.times[k], motion.configurations[k], {}});
  trajectory.node_times = motion.node_times;
  return trajectory;
}

validation::ValidationOptions samplesOnly() {
  validation::ValidationOptions options;
  options.max_revolute_step_rad = 1e9;
  options.max_prismatic_step_m = 1e9;
  options.max_cartesian_step_m = 1e9;
  return options;
}

/// Speed of the manipulator's TCP (m/s) at sample k, by central differences.
double tcpSpeed(const Task& task, const HumanMotion& motion, std::size_t k,
                const robot::Manipulator& m) {
  robot::RobotData data(task.robot);
  robot::forwardKinematics(task.robot, data, motion.configurations[k - 1]);
  const Eigen::Vector3d before = robot::tcpPose(task.robot, data, m).translation();
  robot::forwardKinematics(task.robot, data, motion.configurations[k + 1]);
  const Eigen::Vector3d after = robot::tcpPose(task.robot, data, m).translation();
  return (after - before).norm() / (motion.times[k + 1] - motion.times[k - 1]);
}

void expectValidDemonstration(const Task& task, const GeneratedDemonstration& made) {
  const auto report = validation::validate(task.expanded, task.robot, made.scene,
                                           asTrajectory(task, made.motion), samplesOnly());
  EXPECT_TRUE(report.valid()) << validation::toString(report.violation->kind) << " at "
                              << report.violation->time << " " << report.violation->where << " "
                              << report.violation->what << " " << report.violation->amount;
  EXPECT_GE(report.samples, static_cast<int>(made.motion.times.size()));
  const auto& demo = made.demo;
  ASSERT_TRUE(demo.keyframes.has_value());
  EXPECT_EQ(*demo.keyframes, made.motion.keyframes());
  EXPECT_EQ(demo.keyframes->front(), 0.0);
  EXPECT_EQ(demo.keyframes->back(), demo.times.back());
  EXPECT_EQ(demo.times, made.motion.times);
  for (const auto& m : task.robot.manipulators()) {
    if (m.name.front() == 'H') {
      EXPECT_EQ(demo.poses.at(m.name).size(), demo.times.size());
    }
  }
  for (const auto& object : made.scene.objects) EXPECT_TRUE(demo.poses.count(object.name));
  for (const auto& hand : task.robot.hands())
    EXPECT_EQ(demo.joints.at(hand.name).size(), demo.times.size());
}

TEST(MinimumJerkTest, RisesSmoothlyFromRestToRest) {
  EXPECT_EQ(minimumJerk(0), 0);
  EXPECT_EQ(minimumJerk(1), 1);
  EXPECT_NEAR(minimumJerk(0.5), 0.5, 1e-15);
  EXPECT_EQ(minimumJerk(-1), 0);
  EXPECT_EQ(minimumJerk(2), 1);
  const double h = 1e-6;
  EXPECT_NEAR((minimumJerk(h) - minimumJerk(0)) / h, 0, 1e-6);
  EXPECT_NEAR((minimumJerk(1) - minimumJerk(1 - h)) / h, 0, 1e-6);
  EXPECT_NEAR((minimumJerk(0.5 + h) - minimumJerk(0.5 - h)) / (2 * h), 1.875, 1e-6);
  for (double u = 0; u < 1; u += 0.01) EXPECT_LT(minimumJerk(u), minimumJerk(u + 0.01));
}

TEST(TemporalConstraintsTest, RefusesABrokenWindowOrDuration) {
  const Task task = loadTask("d2_1_slide.yaml", "kitchen.yaml");
  std::map<std::string, double> times{{"start", 0}, {"down", 1}, {"via", 2}, {"end", 3}};
  EXPECT_TRUE(keepsTemporalConstraints(task.expanded, times));
  times["down"] = 0.2;  // start -> down lasts at least 0.5 s
  EXPECT_FALSE(keepsTemporalConstraints(task.expanded, times));
  times = {{"start", 0}, {"down", 9}, {"via", 18}, {"end", 41}};  // end within [0, 40]
  EXPECT_FALSE(keepsTemporalConstraints(task.expanded, times));
  times["end"] = 20;
  times.erase("via");
  EXPECT_THROW(keepsTemporalConstraints(task.expanded, times), UsageError);
}

TEST(PlacedSceneTest, MovesTheObjectsOnTheTableWithinTheJitter) {
  const Task task = loadTask("pour_in.yaml", "kitchen_demo.yaml");
  Rng rng(7);
  const robot::Scene placed = placedScene(task.scene, 0.05, rng, 10, &task.robot);
  Rng again(7);
  const robot::Scene same = placedScene(task.scene, 0.05, again, 10, &task.robot);
  ASSERT_EQ(placed.objects.size(), task.scene.objects.size());
  int moved = 0;
  for (std::size_t i = 0; i < placed.objects.size(); ++i) {
    const auto& before = task.scene.objects[i];
    const auto& after = placed.objects[i];
    EXPECT_TRUE(after.pose.isApprox(same.objects[i].pose, 0)) << after.name;
    const Eigen::Vector3d shift = after.pose.translation() - before.pose.translation();
    EXPECT_LE(shift.head<2>().cwiseAbs().maxCoeff(), 0.05) << after.name;
    EXPECT_EQ(shift.z(), 0) << after.name;
    const Eigen::Vector3d up = after.pose.linear().col(2);
    EXPECT_NEAR(up.dot(before.pose.linear().col(2)), 1, 1e-12) << after.name;
    const double turn =
        Eigen::AngleAxisd(after.pose.linear() * before.pose.linear().transpose()).angle();
    EXPECT_LE(turn, 10 * M_PI / 180 + 1e-12) << after.name;
    if (before.name == "Table" || before.held_by) {
      EXPECT_TRUE(after.pose.isApprox(before.pose, 0)) << after.name;
    } else {
      moved += after.pose.isApprox(before.pose, 0) ? 0 : 1;
    }
  }
  EXPECT_EQ(moved, 2);  // the Vase and the Book
  const auto& vase = *placed.findObject("Vase");
  const auto& book = *placed.findObject("Book");
  EXPECT_GE((vase.pose.translation() - book.pose.translation()).head<2>().norm(),
            0.05 + std::hypot(0.2, 0.14) / 2 - 1e-9);
  Rng zero(7);
  const robot::Scene unmoved = placedScene(task.scene, 0, zero, 0);
  for (std::size_t i = 0; i < unmoved.objects.size(); ++i)
    EXPECT_TRUE(unmoved.objects[i].pose.isApprox(task.scene.objects[i].pose, 1e-15));
  EXPECT_THROW(placedScene(task.scene, -0.01, zero), UsageError);
}

TEST(PlacedSceneTest, TheStrategysOwnObjectsAreOfTheTaskArea) {
  const Task pour = loadTask("pour_standing.yaml", "kitchen_standing_demo.yaml");
  EXPECT_EQ(taskObjects(pour.expanded, pour.scene), std::vector<std::string>{"Cup"});
  const Task grasp = loadTask("force_grasp.yaml", "table_grasp.yaml", "arm6_ft_hand.yaml");
  // The table is named too (the fingertips above its top), but it is a support: it stays.
  EXPECT_EQ(taskObjects(grasp.expanded, grasp.scene), (std::vector<std::string>{"Table", "Block"}));
  // pour_in names only held objects.
  const Task held = loadTask("pour_in.yaml", "kitchen_demo.yaml");
  EXPECT_TRUE(taskObjects(held.expanded, held.scene).empty());
}

TEST(PlacedSceneTest, PlacesTheTaskObjectsAnywhereInTheirArea) {
  const Task task = loadTask("pour_standing.yaml", "kitchen_standing_demo.yaml");
  const TaskArea area{{"Cup"}, 0.15};
  const Eigen::Vector3d home = task.scene.findObject("Cup")->pose.translation();
  double farthest = 0;
  for (std::uint64_t seed = 1; seed <= 12; ++seed) {
    Rng rng(seed);
    const robot::Scene placed = placedScene(task.scene, 0.02, rng, 10, &task.robot, area);
    const Eigen::Vector3d shift = placed.findObject("Cup")->pose.translation() - home;
    EXPECT_LE(shift.head<2>().cwiseAbs().maxCoeff(), 0.15 + 1e-12) << seed;
    EXPECT_EQ(shift.z(), 0) << seed;
    farthest = std::max(farthest, shift.head<2>().cwiseAbs().maxCoeff());
    const Eigen::Vector3d vase = placed.findObject("Vase")->pose.translation() -
                                 task.scene.findObject("Vase")->pose.translation();
    EXPECT_LE(vase.head<2>().cwiseAbs().maxCoeff(), 0.02 + 1e-12) << seed;  // the jitter
  }
  EXPECT_GT(farthest, 0.05);  // beyond the jitter
  Rng rng(1);
  EXPECT_THROW(placedScene(task.scene, 0.02, rng, 10, nullptr, TaskArea{{"Cup"}, -0.1}),
               UsageError);
}

TEST(PlacedSceneTest, TurnsHeldObjectsAboutTheirOwnAxis) {
  const Task task = loadTask("pour_standing.yaml", "kitchen_standing_demo.yaml");
  Rng rng(3);
  const robot::Scene turned = turnedGrasps(task.scene, 180, rng);
  const auto& before = *task.scene.findObject("Bottle");
  const auto& after = *turned.findObject("Bottle");
  // The object's axis and its opening (on the axis) stay where they were in the hand.
  EXPECT_TRUE(after.grasp.linear().col(2).isApprox(before.grasp.linear().col(2), 1e-12));
  EXPECT_TRUE(after.grasp.translation().isApprox(before.grasp.translation(), 1e-12));
  EXPECT_FALSE(after.grasp.linear().col(0).isApprox(before.grasp.linear().col(0), 1e-3));
  // Fixed objects keep their pose; no turn draws nothing.
  EXPECT_TRUE(turned.findObject("Cup")->pose.isApprox(task.scene.findObject("Cup")->pose, 0));
  Rng none(3);
  EXPECT_TRUE(
      turnedGrasps(task.scene, 0, none).findObject("Bottle")->grasp.isApprox(before.grasp, 0));
  EXPECT_THROW(turnedGrasps(task.scene, 190, none), UsageError);
}

TEST(DemoGeneratorTest, StandingPourDemonstrationsShowTheCupAtNewPlaces) {
  const Task task = loadTask("pour_standing.yaml", "kitchen_standing_demo.yaml");
  DemoGenOptions options = fewDemos(2, 5);
  options.grasp_yaw_deg = 180;
  std::vector<GeneratedDemonstration> made;
  for (int index = 0; index < 2; ++index) {
    auto demo = generateDemonstration(task.robot, task.scene, task.expanded, options, index);
    ASSERT_TRUE(demo.has_value()) << index;
    expectValidDemonstration(task, *demo);
    made.push_back(std::move(*demo));
  }
  const auto cup = [](const GeneratedDemonstration& d) {
    return d.scene.findObject("Cup")->pose.translation();
  };
  const auto turn = [](const GeneratedDemonstration& d) {
    return d.scene.findObject("Bottle")->grasp.linear();
  };
  EXPECT_GT((cup(made[0]) - cup(made[1])).norm(), 1e-3);
  EXPECT_FALSE(turn(made[0]).isApprox(turn(made[1]), 1e-3));
}

TEST(HumanTimingTest, SampleTimesStrictlyIncreaseToTheEnd) {
  // 18.56 s at 100 Hz: 1856 * 0.01 and 18.56 differ by a rounding; one sample of them is kept.
  for (const double end : {18.56, 18.565, 0.0, 1.0}) {
    const std::vector<double> times = sampleTimes(end, 0.01);
    EXPECT_EQ(times.front(), 0.0) << end;
    EXPECT_EQ(times.back(), end) << end;
    for (std::size_t k = 1; k < times.size(); ++k) {
      ASSERT_GE(times[k] - times[k - 1], 0.005 - 1e-12) << end << " " << k;
      ASSERT_LE(times[k] - times[k - 1], 0.015 + 1e-12) << end << " " << k;
    }
  }
  EXPECT_EQ(sampleTimes(18.56, 0.01).size(), 1857u);
  EXPECT_EQ(sampleTimes(0.0, 0.01).size(), 1u);
}

TEST(HumanTimingTest, DurationsNoHumanTimingKeepsAreKeptAllTheSame) {
  // Every arc of the slide is held to exactly the planned duration: pauses and time warping
  // cannot keep that, so the timing falls back (blended fully to the plan's durations, or the
  // plan's tick timing), and the motion still keeps the durations and the velocity limits.
  Task task = loadTask("d2_1_slide.yaml", "kitchen.yaml");
  planning::StrategyPlanOptions options;
  options.parameters.seed = 4;
  const planning::Plan plan = planning::planStrategy(
      task.robot, task.scene, task.expanded, robot::startConfiguration(task.robot, task.scene),
      options, Termination::iterationCap(1'000'000));
  ASSERT_TRUE(plan.solved());
  for (auto& arc : task.expanded.arcs) {
    const double d =
        static_cast<double>(plan.node_ticks.at(arc.to) - plan.node_ticks.at(arc.from)) *
        plan.tick_seconds;
    arc.duration = TimeUnion(d, d);
  }
  Rng rng(1);
  const HumanMotion motion = humanLikeMotion(task.robot, task.expanded, plan, {}, rng);
  EXPECT_EQ(motion.human_share, 0.0);
  // Sampled at 100 Hz on the plan's 0.01 s ticks: every time a new one, the last the end's.
  for (std::size_t k = 1; k < motion.times.size(); ++k) {
    ASSERT_GT(motion.times[k], motion.times[k - 1]) << k;
    ASSERT_LE(motion.times[k] - motion.times[k - 1], 0.01 + 1e-12) << k;
  }
  EXPECT_EQ(motion.times.back(), motion.node_times.at(task.expanded.target().id));
  EXPECT_TRUE(keepsTemporalConstraints(task.expanded, motion.node_times, 1e-6));
  const auto report = validation::validate(task.expanded, task.robot, task.scene,
                                           asTrajectory(task, motion), samplesOnly());
  EXPECT_TRUE(report.valid()) << validation::toString(report.violation->kind) << " "
                              << report.violation->what;
}

TEST(DemoGeneratorTest, SlideDemonstrationKeepsTheStrategyAtEverySample) {
  const Task task = loadTask("d2_1_slide.yaml", "kitchen.yaml");
  const auto made = generateDemonstration(task.robot, task.scene, task.expanded, fewDemos(1, 3), 0);
  ASSERT_TRUE(made.has_value());
  EXPECT_EQ(made->demo.name, "demo_01");
  EXPECT_GT(made->motion.human_share, 0.0);  // human timing, blended towards the plan's or not
  expectValidDemonstration(task, *made);
  // 100 Hz, and at rest at every keyframe: the TCP of H2 is slower there than at any sample
  // half-way between two keyframes
  const auto& times = made->motion.times;
  for (std::size_t k = 1; k < times.size(); ++k) EXPECT_NEAR(times[k] - times[k - 1], 0.01, 1e-9);
  const auto& h2 = *task.robot.findManipulator("H2");
  const auto keyframes = made->motion.keyframes();
  for (std::size_t i = 1; i + 1 < keyframes.size(); ++i) {
    const auto at = [&](double t) { return static_cast<std::size_t>(std::lround(t / 0.01)); };
    const double still = tcpSpeed(task, made->motion, at(keyframes[i]), h2);
    EXPECT_LT(still, 1e-9) << keyframes[i];
    EXPECT_GT(tcpSpeed(task, made->motion, at((keyframes[i] + keyframes[i + 1]) / 2), h2), 0.01);
  }
}

/// The joint-space length of a motion's path.
double jointPathLength(const HumanMotion& motion) {
  return cumulativeLength(motion.configurations).back();
}

TEST(DemoGeneratorTest, OfSeveralPlansTheShortestIsKept) {
  // The first plan is the one a single plan would give; of three, none longer is kept (the
  // re-timed motion samples the same path; its chords may differ by a hair).
  const Task task = loadTask("pour_in.yaml", "kitchen_demo.yaml");
  DemoGenOptions one = fewDemos(1, 4);
  one.plans = 1;
  DemoGenOptions three = one;
  three.plans = 3;
  const auto single = generateDemonstration(task.robot, task.scene, task.expanded, one, 0);
  const auto best = generateDemonstration(task.robot, task.scene, task.expanded, three, 0);
  ASSERT_TRUE(single.has_value() && best.has_value());
  EXPECT_LE(jointPathLength(best->motion), jointPathLength(single->motion) * 1.001);
  expectValidDemonstration(task, *best);
}

TEST(DemoGeneratorTest, PourInDemonstrationKeepsTheStrategyAtEverySample) {
  const Task task = loadTask("pour_in.yaml", "kitchen_demo.yaml");
  const auto made = generateDemonstration(task.robot, task.scene, task.expanded, fewDemos(1, 4), 0);
  ASSERT_TRUE(made.has_value());
  EXPECT_EQ(made->motion.human_share, 1.0);
  expectValidDemonstration(task, *made);
  EXPECT_EQ(made->motion.keyframes().size(), task.expanded.nodes.size());
}

TEST(DemoGeneratorTest, ParallelArcsDemonstrationKeepsTheStrategyAtEverySample) {
  const Task task = loadTask("tests/data/planning/parallel.yaml", "kitchen.yaml");
  const auto made = generateDemonstration(task.robot, task.scene, task.expanded, fewDemos(1, 2), 0);
  ASSERT_TRUE(made.has_value());
  expectValidDemonstration(task, *made);
}

TEST(DemoGeneratorTest, RecordsTheForceSensorAsNoiseAndOnlyHandChannels) {
  const Task task =
      loadTask("tests/data/planning/arm6_sequential.yaml", "table_grasp.yaml", "arm6_ft_hand.yaml");
  const auto made = generateDemonstration(task.robot, task.scene, task.expanded, fewDemos(1, 2), 0);
  ASSERT_TRUE(made.has_value());
  expectValidDemonstration(task, *made);
  const auto& demo = made->demo;
  EXPECT_EQ(demo.sensor_frames.at("F1"), "world");
  const auto& forces = demo.forces.at("F1");
  ASSERT_EQ(forces.size(), demo.times.size());
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (const auto& f : forces) mean += f / static_cast<double>(forces.size());
  EXPECT_LT(mean.norm(), 0.1);  // 0.2 N noise around zero
  EXPECT_GT(forces.front().norm(), 0);
  EXPECT_TRUE(demo.poses.count("H1"));
  EXPECT_FALSE(demo.poses.count("Tip1"));  // fingertip manipulators are no demonstration channel
}

TEST(DemoGeneratorTest, SameSeedSameFilesOtherSeedOtherFiles) {
  const Task task = loadTask("d2_1_slide.yaml", "kitchen.yaml");
  const test::TempDir dir;
  auto writeAll = [&](std::uint64_t seed, const std::string& folder) {
    std::vector<std::string> texts;
    for (const auto& demo :
         generateDemonstrations(task.robot, task.scene, task.expanded, fewDemos(2, seed))) {
      const auto csv = learning::writeDemonstration(dir.path() / folder, demo);
      texts.push_back(test::readFile(csv));
      texts.push_back(test::readFile(std::filesystem::path(csv).replace_extension(".yaml")));
    }
    return texts;
  };
  std::filesystem::create_directories(dir.path() / "a");
  std::filesystem::create_directories(dir.path() / "b");
  std::filesystem::create_directories(dir.path() / "c");
  const auto first = writeAll(11, "a");
  ASSERT_EQ(first.size(), 4u);
  EXPECT_EQ(first, writeAll(11, "b"));
  const auto other = writeAll(12, "c");
  ASSERT_EQ(other.size(), 4u);
  EXPECT_NE(first[0], other[0]);
  EXPECT_NE(first[0], first[2]);  // two demonstrations of one run differ
  const learning::Demonstration read =
      learning::loadDemonstration(dir.path() / "a" / "demo_02.csv");
  ASSERT_TRUE(read.keyframes.has_value());
  EXPECT_GE(read.keyframes->size(), 4u);
  EXPECT_TRUE(read.scene_file.empty());
}

TEST(RecordingTest, WithoutNoiseRecordsTheForwardKinematics) {
  const Task task = loadTask("d2_1_slide.yaml", "kitchen.yaml");
  HumanMotion motion;
  const Eigen::VectorXd start = robot::startConfiguration(task.robot, task.scene);
  Eigen::VectorXd moved = start;
  moved[task.robot.findManipulator("H2")->q_indices[0]] += 0.1;
  motion.times = {0, 0.5};
  motion.configurations = {start, moved};
  motion.node_times = {{"start", 0}, {"end", 0.5}};
  Rng rng(1);
  const auto demo =
      recordDemonstration(task.robot, task.scene, motion, NoiseOptions{0, 0, 0, 0}, "still", rng);
  robot::RobotData data(task.robot);
  robot::forwardKinematics(task.robot, data, moved);
  const Eigen::Isometry3d h2 = robot::tcpPose(task.robot, data, *task.robot.findManipulator("H2"));
  EXPECT_TRUE(demo.poses.at("H2")[1].position.isApprox(h2.translation(), 1e-12));
  const auto& cup = *task.scene.findObject("Cup");
  EXPECT_TRUE(demo.poses.at("Cup")[1].position.isApprox((h2 * cup.grasp).translation(), 1e-12));
  EXPECT_TRUE(demo.poses.at("Table")[1].position.isApprox(
      task.scene.findObject("Table")->pose.translation(), 1e-12));
  EXPECT_EQ(demo.joints.at("G1")[0].size(), 13);
  EXPECT_EQ(*demo.keyframes, (std::vector<double>{0, 0.5}));
  NoiseOptions noisy;
  const auto with_noise = recordDemonstration(task.robot, task.scene, motion, noisy, "n", rng);
  const double error = (with_noise.poses.at("H2")[1].position - h2.translation()).norm();
  EXPECT_GT(error, 0);
  EXPECT_LT(error, 0.01);
  EXPECT_THROW(
      recordDemonstration(task.robot, task.scene, motion, NoiseOptions{-1, 0, 0, 0}, "x", rng),
      UsageError);
}

TEST(DemoGeneratorTest, RefusesOptionsOutOfRange) {
  DemoGenOptions options;
  EXPECT_NO_THROW(checkDemoGenOptions(options));
  options.count = 0;
  EXPECT_THROW(checkDemoGenOptions(options), UsageError);
  options = {};
  options.timing.pause_max_s = options.timing.pause_min_s / 2;
  EXPECT_THROW(checkDemoGenOptions(options), UsageError);
  options = {};
  options.noise.angle_deg = -1;
  EXPECT_THROW(checkDemoGenOptions(options), UsageError);
  options = {};
  options.planner = "nope";
  EXPECT_THROW(checkDemoGenOptions(options), UsageError);
  options = {};
  options.shortcut_attempts = -1;
  EXPECT_THROW(checkDemoGenOptions(options), UsageError);
  options = {};
  options.plans = 0;
  EXPECT_THROW(checkDemoGenOptions(options), UsageError);
  EXPECT_NE(demoSeed(1, 0, 0), demoSeed(1, 1, 0));
  EXPECT_NE(demoSeed(1, 0, 0), demoSeed(1, 0, 1));
  EXPECT_EQ(demoSeed(1, 2, 3), demoSeed(1, 2, 3));
}

}  // namespace
}  // namespace stratagem::demos
