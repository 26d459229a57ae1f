// The Python face (`import stratagem`): pybind11 over stratagem::api, with numpy arrays for
// configurations, times and poses. It converts and calls; the pipelines are the library's.
#include <pybind11/eigen.h>
#include <pybind11/functional.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>
#include <pybind11/stl/filesystem.h>

#include <signal.h>

#include <atomic>
#include <exception>
#include <filesystem>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <variant>
#include <vector>

#include "stratagem/api/data_directory.h"
#include "stratagem/api/execute.h"
#include "stratagem/api/pipelines.h"
#include "stratagem/api/problem.h"
#include "stratagem/api/view.h"
#include "stratagem/core/error.h"
#include "stratagem/learning/demonstration.h"
#include "stratagem/planning/trajectory_writer.h"
#include "stratagem/robot/collision.h"
#include "stratagem/robot/kinematics.h"
#include "stratagem/strategy/strategy_io.h"

namespace py = pybind11;
using namespace stratagem;

namespace {

using Path = std::filesystem::path;
using Matrix = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::RowMajor>;

/// A loaded robot, shared by the plans made for it.
struct Robot {
  std::shared_ptr<const robot::RobotModel> model;
};

/// A loaded scene.
struct Scene {
  std::shared_ptr<const robot::Scene> scene;
};

/// A loaded strategy (as written; expanded when planned or checked).
struct Strategy {
  std::shared_ptr<const strategy::StrategyGraph> graph;
};

/// A robot, scene or strategy argument: the object itself, or the path of its file.
using RobotArg = std::optional<std::variant<Robot, Path>>;
using SceneArg = std::optional<std::variant<Scene, Path>>;
using StrategyArg = std::variant<Strategy, Path>;

/// A strategy planned, with the problem it was planned for (to save and check it).
struct Plan {
  std::shared_ptr<const api::Problem> problem;
  api::PlanRequest request;
  api::PlannedStrategy planned;
};

/// An execution, with the problem it ran for (to save it).
struct Executed {
  std::shared_ptr<const api::Problem> problem;
  api::ExecuteRequest request;
  api::ExecutedStrategy executed;
};

/// The result of a check.
struct Report {
  validation::ValidationReport report;
};

/// The configuration vector of `q`, checked against the robot's dof (ValueError otherwise).
Eigen::VectorXd configuration(const robot::RobotModel& model, const Eigen::VectorXd& q) {
  if (q.size() != model.dof()) {
    throw py::value_error("q has " + std::to_string(q.size()) + " values, the robot " +
                          model.name() + " has " + std::to_string(model.dof()) + " joints");
  }
  return q;
}

Matrix poseMatrix(const Eigen::Isometry3d& pose) { return pose.matrix(); }

/// The problem of a plan or check: the strategy with the robot and scene given (objects or
/// files) or the strategy's defaults.
std::shared_ptr<const api::Problem> buildProblem(const StrategyArg& strategy, const RobotArg& robot,
                                                 const SceneArg& scene,
                                                 const std::vector<Path>& package_paths) {
  strategy::StrategyGraph graph = std::holds_alternative<Strategy>(strategy)
                                      ? *std::get<Strategy>(strategy).graph
                                      : strategy::loadStrategy(std::get<Path>(strategy));
  std::optional<robot::RobotModel> model;
  if (robot) {
    model = std::holds_alternative<Robot>(*robot)
                ? *std::get<Robot>(*robot).model
                : robot::RobotModel::load(std::get<Path>(*robot), {package_paths});
  }
  std::optional<robot::Scene> world;
  if (scene) {
    world = std::holds_alternative<Scene>(*scene) ? *std::get<Scene>(*scene).scene
                                                  : robot::loadScene(std::get<Path>(*scene));
  }
  return std::make_shared<const api::Problem>(
      api::makeProblem(std::move(graph), std::move(model), std::move(world), package_paths));
}

/// The last problem made from loaded objects alone, with the objects it was made from (held,
/// so their addresses stay theirs): a script that plans the same objects again and again
/// (seeds, parameters) builds the problem once. The objects are immutable.
struct ProblemCache {
  std::shared_ptr<const strategy::StrategyGraph> strategy;
  std::shared_ptr<const robot::RobotModel> robot;
  std::shared_ptr<const robot::Scene> scene;
  std::shared_ptr<const api::Problem> problem;
};

/// buildProblem, through the cache when every argument is a loaded object.
std::shared_ptr<const api::Problem> problemOf(const StrategyArg& strategy, const RobotArg& robot,
                                              const SceneArg& scene,
                                              const std::vector<Path>& package_paths) {
  const bool loaded = std::holds_alternative<Strategy>(strategy) && robot &&
                      std::holds_alternative<Robot>(*robot) && scene &&
                      std::holds_alternative<Scene>(*scene);
  if (!loaded) return buildProblem(strategy, robot, scene, package_paths);
  static ProblemCache cache;  // guarded by the GIL
  const auto& graph = std::get<Strategy>(strategy).graph;
  const auto& model = std::get<Robot>(*robot).model;
  const auto& world = std::get<Scene>(*scene).scene;
  if (cache.strategy != graph || cache.robot != model || cache.scene != world) {
    cache = {graph, model, world, buildProblem(strategy, robot, scene, package_paths)};
  }
  return cache.problem;
}

/// The cancel flag of the long call running on Python's main thread (null when none).
std::atomic<std::atomic<bool>*> running_cancel{nullptr};

/// SIGINT during a long call: cancel it (async-signal-safe: two lock-free atomics).
extern "C" void cancelOnInterrupt(int /*signal*/) {
  if (std::atomic<bool>* cancel = running_cancel.load()) cancel->store(true);
}

/// Whether this is Python's main thread (the one signal handlers run on).
bool onMainThread() {
  const py::module_ threading = py::module_::import("threading");
  return threading.attr("current_thread")().is(threading.attr("main_thread")());
}

/// Runs `work(cancel)` with the GIL released. On Python's main thread, SIGINT (Ctrl-C) sets
/// the cancel flag while it runs (the work stops through its termination condition) and
/// KeyboardInterrupt is raised once it has stopped; Python's handler is back afterwards. On
/// another thread, where Python delivers no signal, it just runs.
template <typename Result, typename Work>
Result cancellable(Work work) {
  std::atomic<bool> cancel{false};
  if (!onMainThread()) {
    py::gil_scoped_release released;
    return work(&cancel);
  }
  if (PyErr_CheckSignals() != 0) throw py::error_already_set();  // a Ctrl-C before the call
  struct sigaction ours {};
  struct sigaction previous {};
  ours.sa_handler = cancelOnInterrupt;
  sigemptyset(&ours.sa_mask);
  running_cancel = &cancel;
  sigaction(SIGINT, &ours, &previous);
  std::optional<Result> result;
  std::exception_ptr error;
  {
    py::gil_scoped_release released;
    try {
      result.emplace(work(&cancel));
    } catch (...) {
      error = std::current_exception();
    }
  }
  sigaction(SIGINT, &previous, nullptr);
  running_cancel = nullptr;
  if (cancel) {
    PyErr_SetNone(PyExc_KeyboardInterrupt);
    throw py::error_already_set();
  }
  if (error) std::rethrow_exception(error);
  return std::move(*result);
}

/// Sets the planner parameter `name` from a Python value (TypeError for an unknown name).
void setParameter(planning::PlannerParameters& p, const std::string& name, const py::handle& v) {
  if (name == "tick_seconds")
    p.tick_seconds = v.cast<double>();
  else if (name == "velocity_scale")
    p.velocity_scale = v.cast<double>();
  else if (name == "max_step")
    p.max_step = v.cast<double>();
  else if (name == "constrained_sample_probability")
    p.constrained_sample_probability = v.cast<double>();
  else if (name == "goal_sample_probability")
    p.goal_sample_probability = v.cast<double>();
  else if (name == "max_extend_steps")
    p.max_extend_steps = v.cast<int>();
  else if (name == "projector")
    p.projector = v.cast<std::string>();
  else if (name == "collision_substeps")
    p.collision_substeps = v.cast<int>();
  else if (name == "goal_test_node_cap")
    p.goal_test_node_cap = v.cast<std::uint64_t>();
  else
    throw py::type_error("plan() got an unexpected keyword argument '" + name + "'");
}

Plan plan(const StrategyArg& strategy, const RobotArg& robot, const SceneArg& scene,
          const std::string& planner, std::uint64_t seed, double budget, bool shortcut, bool retime,
          double acceleration, const std::vector<Path>& package_paths,
          const py::kwargs& parameters) {
  Plan result;
  result.request.planner = planner;
  result.request.parameters.seed = seed;
  result.request.budget_s = budget;
  result.request.shortcut = shortcut;
  result.request.retime = retime;
  result.request.acceleration = acceleration;
  for (const auto& [key, value] : parameters) {
    setParameter(result.request.parameters, key.cast<std::string>(), value);
  }
  try {
    api::checkPlanRequest(result.request);
  } catch (const UsageError& e) {
    throw py::value_error(e.what());
  }
  result.problem = problemOf(strategy, robot, scene, package_paths);
  result.planned = cancellable<api::PlannedStrategy>([&](const std::atomic<bool>* cancel) {
    api::PlanRequest request = result.request;
    request.cancel = cancel;
    return api::planStrategy(*result.problem, request);
  });
  return result;
}

/// A numpy copy of `values`.
py::array_t<double> array(const std::vector<double>& values) {
  return py::array_t<double>(static_cast<py::ssize_t>(values.size()), values.data());
}

/// The times of a plan's path (empty when unsolved).
py::array_t<double> planTimes(const Plan& p) { return array(p.planned.path.times); }

/// The configurations of a plan's path, one row per time.
Matrix planConfigurations(const Plan& p) {
  const auto& path = p.planned.path.configurations;
  Matrix q(static_cast<Eigen::Index>(path.size()), p.problem->robot.dof());
  for (std::size_t k = 0; k < path.size(); ++k) q.row(static_cast<Eigen::Index>(k)) = path[k];
  return q;
}

py::dict planStats(const planning::PlanStats& s) {
  py::dict d;
  d["time_s"] = s.time_s;
  d["iterations"] = s.iterations;
  d["tree_nodes"] = s.tree_nodes;
  d["forward_nodes"] = s.forward_nodes;
  d["backward_nodes"] = s.backward_nodes;
  d["projections"] = s.projections;
  d["projection_failures"] = s.projection_failures;
  d["collision_checks"] = s.collision_checks;
  d["temporal_prunes"] = s.temporal_prunes;
  d["goal_tests"] = s.goal_tests;
  d["goal_samples"] = s.goal_samples;
  d["segments"] = s.segments;
  return d;
}

/// The trajectory to check: a plan's own, or a trajectory file read for the problem's robot.
/// The robot given, else that of the problem a plan or execution was made for (when one is).
RobotArg robotOr(const RobotArg& robot, const std::shared_ptr<const api::Problem>& made_for) {
  if (robot || !made_for) return robot;
  return Robot{std::make_shared<const robot::RobotModel>(made_for->robot)};
}

validation::Trajectory trajectoryArg(const std::variant<Plan, Path>& trajectory,
                                     const api::Problem& problem) {
  if (std::holds_alternative<Plan>(trajectory)) {
    const Plan& p = std::get<Plan>(trajectory);
    if (!p.planned.solved()) throw py::value_error("the plan is not solved: nothing to check");
    return api::trajectoryOf(p.planned, problem);
  }
  return validation::loadTrajectory(std::get<Path>(trajectory), problem.robot);
}

Report check(const StrategyArg& strategy, const std::variant<Plan, Path>& trajectory,
             const RobotArg& robot, const SceneArg& scene, const std::vector<Path>& package_paths) {
  const auto* plan = std::get_if<Plan>(&trajectory);
  const auto problem =
      problemOf(strategy, robotOr(robot, plan ? plan->problem : nullptr), scene, package_paths);
  const validation::Trajectory checked = trajectoryArg(trajectory, *problem);
  validation::ValidationOptions options;
  options.record_margins = true;
  py::gil_scoped_release released;
  return Report{api::checkTrajectory(*problem, checked, options)};
}

Executed execute(const StrategyArg& strategy, const std::variant<Plan, Path>& trajectory,
                 const RobotArg& robot, const SceneArg& scene, const SceneArg& world,
                 std::optional<std::uint64_t> perturb, std::uint64_t seed, bool replan,
                 double replan_budget, const std::vector<Path>& package_paths,
                 const std::string& grip) {
  const auto* plan = std::get_if<Plan>(&trajectory);
  Executed result;
  result.problem =
      problemOf(strategy, robotOr(robot, plan ? plan->problem : nullptr), scene, package_paths);
  const validation::Trajectory planned = trajectoryArg(trajectory, *result.problem);
  result.request.perturb_seed = perturb;
  result.request.options.sim.seed = seed;
  result.request.options.replan = replan;
  result.request.options.replan_budget_s = replan_budget;
  try {
    result.request.options.sim.grip = execution::gripNamed(grip, "grip");
  } catch (const UsageError& e) {
    throw py::value_error(e.what());
  }
  if (world) {
    result.request.world_scene = std::holds_alternative<Scene>(*world)
                                     ? *std::get<Scene>(*world).scene
                                     : robot::loadScene(std::get<Path>(*world));
  }
  try {
    execution::checkExecutionOptions(result.request.options);
  } catch (const UsageError& e) {
    throw py::value_error(e.what());
  }
  result.executed = cancellable<api::ExecutedStrategy>([&](const std::atomic<bool>* cancel) {
    api::ExecuteRequest request = result.request;
    request.options.cancel = cancel;
    return api::executeTrajectory(*result.problem, planned, request);
  });
  return result;
}

std::string view(const StrategyArg& strategy, const std::variant<Plan, Executed, Path>& motion,
                 const std::optional<Path>& output, const RobotArg& robot, const SceneArg& scene,
                 double rate, const std::string& title, const std::vector<Path>& package_paths) {
  api::ViewRequest request;
  request.options.rate_hz = rate;
  request.title = title;
  try {
    viewer::checkViewOptions(request.options);
  } catch (const UsageError& e) {
    throw py::value_error(e.what());
  }
  std::shared_ptr<const api::Problem> motion_problem;
  if (const auto* plan = std::get_if<Plan>(&motion)) motion_problem = plan->problem;
  if (const auto* executed = std::get_if<Executed>(&motion)) motion_problem = executed->problem;
  const auto problem = problemOf(strategy, robotOr(robot, motion_problem), scene, package_paths);
  std::string html;
  if (const auto* executed = std::get_if<Executed>(&motion)) {
    html = api::executionPage(*problem, executed->executed, *executed->problem, executed->request,
                              request);
  } else if (const auto* path = std::get_if<Path>(&motion)) {
    html = api::viewPage(*problem, *path, request);
  } else {
    const Plan& plan = std::get<Plan>(motion);
    if (!plan.planned.solved()) throw py::value_error("the plan is not solved: nothing to view");
    html = api::planPage(*problem, api::trajectoryOf(plan.planned, *problem), request);
  }
  if (output) api::writePage(*output, html);
  return html;
}

/// A demonstration argument: loaded, or its CSV file.
using DemoArg = std::variant<learning::Demonstration, Path>;

py::tuple learn(const std::vector<DemoArg>& demos, const std::optional<Path>& segmenter,
                bool true_keyframes, const std::optional<Path>& robot,
                const std::optional<Path>& scene, const std::string& name, double padding,
                int max_per_arc, int max_per_node, bool grow) {
  std::vector<learning::Demonstration> loaded;
  for (const DemoArg& d : demos) {
    loaded.push_back(std::holds_alternative<Path>(d)
                         ? learning::loadDemonstration(std::get<Path>(d))
                         : std::get<learning::Demonstration>(d));
  }
  if (loaded.empty()) throw py::value_error("learn() needs at least one demonstration");
  api::LearnRequest request;
  request.segmenter = segmenter;
  request.true_keyframes = true_keyframes;
  request.learning.strategy_name = name;
  request.learning.robot = robot.value_or(Path());
  request.learning.scene = scene.value_or(Path());
  request.learning.padding = padding;
  request.learning.max_per_arc = max_per_arc;
  request.learning.max_per_node = max_per_node;
  request.learning.grow = grow;
  learning::LearnedStrategy learned = [&] {
    py::gil_scoped_release released;
    return api::learnStrategy(loaded, request);
  }();
  return py::make_tuple(
      Strategy{std::make_shared<const strategy::StrategyGraph>(std::move(learned.strategy))},
      learning::learnReportJson(learned.report));
}

std::vector<learning::Demonstration> demoGen(const StrategyArg& strategy, int n, std::uint64_t seed,
                                             const RobotArg& robot, const SceneArg& scene,
                                             const std::optional<Path>& output,
                                             const std::optional<std::string>& name,
                                             double task_area, double grasp_yaw_deg,
                                             const std::vector<Path>& package_paths) {
  const auto problem = problemOf(strategy, robot, scene, package_paths);
  demos::DemoGenOptions options;
  options.count = n;
  options.seed = seed;
  options.name = name.value_or(problem->loaded.name.empty() ? "demo" : problem->loaded.name);
  options.task_area_m = task_area;
  options.grasp_yaw_deg = grasp_yaw_deg;
  try {
    demos::checkDemoGenOptions(options);
  } catch (const UsageError& e) {
    throw py::value_error(e.what());
  }
  return cancellable<std::vector<learning::Demonstration>>([&](const std::atomic<bool>* cancel) {
    demos::DemoGenOptions run = options;
    run.cancel = cancel;
    if (!output) return api::generateDemonstrations(*problem, run, {});
    const api::DemoBatch batch = api::makeDemonstrations(*problem, run, *output, false, {});
    std::vector<learning::Demonstration> written;
    for (const Path& csv : batch.written) written.push_back(learning::loadDemonstration(csv));
    return written;
  });
}

/// The pose channels of a demonstration as N x 7 arrays (x, y, z, qw, qx, qy, qz).
std::map<std::string, Matrix> demoPoses(const learning::Demonstration& d) {
  std::map<std::string, Matrix> poses;
  for (const auto& [entity, samples] : d.poses) {
    Matrix m(static_cast<Eigen::Index>(samples.size()), 7);
    for (std::size_t k = 0; k < samples.size(); ++k) {
      const auto& s = samples[k];
      const auto row = static_cast<Eigen::Index>(k);
      m.row(row) << s.position.x(), s.position.y(), s.position.z(), s.orientation.w(),
          s.orientation.x(), s.orientation.y(), s.orientation.z();
    }
    poses.emplace(entity, std::move(m));
  }
  return poses;
}

/// Rows of `samples` (each a vector of the same size) as a matrix.
template <typename Vector>
Matrix rows(const std::vector<Vector>& samples) {
  const Eigen::Index cols = samples.empty() ? 0 : static_cast<Eigen::Index>(samples[0].size());
  Matrix m(static_cast<Eigen::Index>(samples.size()), cols);
  for (std::size_t k = 0; k < samples.size(); ++k) m.row(static_cast<Eigen::Index>(k)) = samples[k];
  return m;
}

/// Raises stratagem.InputError with the error's file, line, column, key and value attributes.
void registerInputError(py::module_& m) {
  static py::exception<InputError> type(m, "InputError", PyExc_Exception);
  type.doc() =
      "Bad input: a malformed or inconsistent file or value. Attributes: file, line, column "
      "(0 when unknown), key, value (empty when unknown), problem (what is wrong).";
  py::register_exception_translator([](std::exception_ptr p) {
    try {
      if (p) std::rethrow_exception(p);
    } catch (const InputError& e) {
      py::object error = py::reinterpret_borrow<py::object>(type.ptr())(e.what());
      error.attr("file") = e.where().file;
      error.attr("line") = e.where().line;
      error.attr("column") = e.where().column;
      error.attr("key") = e.key();
      error.attr("value") = e.value();
      error.attr("problem") = e.problem();
      PyErr_SetObject(type.ptr(), error.ptr());
    } catch (const UsageError& e) {
      PyErr_SetString(PyExc_ValueError, e.what());
    }
  });
}

void bindRobot(py::module_& m) {
  py::class_<Robot>(m, "Robot", "A robot: its URDF with the setup's groups, sensors and start.")
      .def_static(
          "load",
          [](const Path& setup, const std::vector<Path>& package_paths) {
            return Robot{std::make_shared<const robot::RobotModel>(
                robot::RobotModel::load(setup, {package_paths}))};
          },
          py::arg("path"), py::arg("package_paths") = std::vector<Path>{},
          "Loads a robot setup YAML and its URDF; package:// URIs resolve in package_paths.")
      .def_property_readonly("name", [](const Robot& r) { return r.model->name(); })
      .def_property_readonly(
          "dof", [](const Robot& r) { return r.model->dof(); },
          "The size of a configuration vector.")
      .def_property_readonly(
          "joint_names", [](const Robot& r) { return r.model->jointNames(); },
          "The joints of a configuration vector, in order.")
      .def_property_readonly(
          "lower", [](const Robot& r) { return r.model->lowerLimits(); },
          "Lower joint limits, radians (metres for prismatic joints).")
      .def_property_readonly(
          "upper", [](const Robot& r) { return r.model->upperLimits(); },
          "Upper joint limits, radians (metres for prismatic joints).")
      .def_property_readonly(
          "velocity", [](const Robot& r) { return r.model->velocityLimits(); },
          "Joint velocity limits, rad/s (m/s).")
      .def_property_readonly(
          "start", [](const Robot& r) { return r.model->startConfiguration(); },
          "The setup's start configuration.")
      .def_property_readonly(
          "links",
          [](const Robot& r) {
            std::vector<std::string> names;
            for (const auto& link : r.model->links()) names.push_back(link.name);
            return names;
          },
          "Link names, in URDF order.")
      .def_property_readonly(
          "groups",
          [](const Robot& r) {
            std::map<std::string, std::vector<int>> groups;
            for (const auto& mp : r.model->manipulators()) groups[mp.name] = mp.q_indices;
            for (const auto& h : r.model->hands()) groups[h.name] = h.q_indices;
            return groups;
          },
          "Manipulators and hands: group name -> indices into a configuration vector.")
      .def(
          "fk",
          [](const Robot& r, const Eigen::VectorXd& q) {
            robot::RobotData data(*r.model);
            robot::forwardKinematics(*r.model, data, configuration(*r.model, q));
            std::map<std::string, Matrix> poses;
            for (std::size_t i = 0; i < r.model->links().size(); ++i) {
              poses.emplace(r.model->links()[i].name, poseMatrix(data.link_poses[i]));
            }
            return poses;
          },
          py::arg("q"), "World pose (4 x 4) of every link at configuration q, by link name.")
      .def(
          "tcp",
          [](const Robot& r, const Eigen::VectorXd& q, const std::string& manipulator) {
            const robot::Manipulator* found = r.model->findManipulator(manipulator);
            if (found == nullptr) throw py::value_error("no manipulator '" + manipulator + "'");
            robot::RobotData data(*r.model);
            robot::forwardKinematics(*r.model, data, configuration(*r.model, q));
            return poseMatrix(robot::tcpPose(*r.model, data, *found));
          },
          py::arg("q"), py::arg("manipulator"), "World pose (4 x 4) of a manipulator's TCP.")
      .def(
          "check",
          [](const Robot& r, const Eigen::VectorXd& q, const Scene& scene) {
            const robot::CollisionModel collision(*r.model, *scene.scene);
            robot::RobotData data(*r.model);
            robot::forwardKinematics(*r.model, data, configuration(*r.model, q));
            robot::CollisionData buffers(collision);
            const robot::CollisionReport report = robot::checkCollisions(collision, buffers, data);
            py::dict d;
            d["collision"] = report.inCollision();
            std::vector<std::pair<std::string, std::string>> colliding;
            for (const auto& pair : report.colliding)
              colliding.emplace_back(pair.name_a, pair.name_b);
            d["colliding"] = colliding;
            d["min_clearance"] = report.min_distance;
            d["closest"] =
                report.closest.a < 0
                    ? py::object(py::none())
                    : py::object(py::make_tuple(report.closest.name_a, report.closest.name_b));
            return d;
          },
          py::arg("q"), py::arg("scene"),
          "Collision report of configuration q in the scene: {collision, colliding (pairs in "
          "contact), min_clearance (m), closest (the nearest pair)}.")
      .def("__repr__", [](const Robot& r) {
        return "<stratagem.Robot " + r.model->name() + ", " + std::to_string(r.model->dof()) +
               " joints>";
      });
}

void bindScene(py::module_& m) {
  py::class_<Scene>(m, "Scene", "The objects around the robot and its start configuration.")
      .def_static(
          "load",
          [](const Path& path) {
            return Scene{std::make_shared<const robot::Scene>(robot::loadScene(path))};
          },
          py::arg("path"), "Loads a scene YAML.")
      .def_property_readonly(
          "objects",
          [](const Scene& s) {
            std::vector<std::string> names;
            for (const auto& o : s.scene->objects) names.push_back(o.name);
            return names;
          },
          "Object names, in file order.")
      .def(
          "pose",
          [](const Scene& s, const std::string& name) {
            const robot::SceneObject* object = s.scene->findObject(name);
            if (object == nullptr) throw py::value_error("no object '" + name + "' in the scene");
            return poseMatrix(object->pose);
          },
          py::arg("name"), "World pose (4 x 4) of a fixed object.")
      .def(
          "held_by",
          [](const Scene& s, const std::string& name) {
            const robot::SceneObject* object = s.scene->findObject(name);
            if (object == nullptr) throw py::value_error("no object '" + name + "' in the scene");
            return object->held_by;
          },
          py::arg("name"), "The manipulator holding an object, or None.")
      .def(
          "start",
          [](const Scene& s, const Robot& r) {
            return robot::startConfiguration(*r.model, *s.scene);
          },
          py::arg("robot"), "The start configuration of the robot in this scene.");
}

void bindStrategy(py::module_& m) {
  py::class_<Strategy>(m, "Strategy", "A strategy graph: nodes (time points) and arcs.")
      .def_static(
          "load",
          [](const Path& path) {
            return Strategy{
                std::make_shared<const strategy::StrategyGraph>(strategy::loadStrategy(path))};
          },
          py::arg("path"), "Loads a strategy YAML (and the sub-strategies it includes).")
      .def_static(
          "from_text",
          [](const std::string& text, const Path& as_file) {
            return Strategy{std::make_shared<const strategy::StrategyGraph>(
                strategy::parseStrategy(text, as_file))};
          },
          py::arg("text"), py::arg("as_file"),
          "Loads a strategy from YAML (or JSON) text, as if it were the file as_file: errors "
          "name it, and robot, scene and sub-strategy paths resolve against its folder.")
      .def_property_readonly("name", [](const Strategy& s) { return s.graph->name; })
      .def_property_readonly(
          "nodes",
          [](const Strategy& s) {
            std::vector<std::string> ids;
            for (const auto& node : s.graph->nodes) ids.push_back(node.id);
            return ids;
          },
          "Node ids, in file order.")
      .def_property_readonly(
          "arcs",
          [](const Strategy& s) {
            std::vector<std::pair<std::string, std::string>> arcs;
            for (const auto& arc : s.graph->arcs) arcs.emplace_back(arc.from, arc.to);
            return arcs;
          },
          "Arcs as (from, to) node ids, in file order.")
      .def_property_readonly(
          "robot",
          [](const Strategy& s) {
            return s.graph->robot.empty() ? std::optional<Path>() : s.graph->robot;
          },
          "The default robot setup file, or None.")
      .def_property_readonly(
          "scene",
          [](const Strategy& s) {
            return s.graph->scene.empty() ? std::optional<Path>() : s.graph->scene;
          },
          "The default scene file, or None.")
      .def(
          "to_yaml", [](const Strategy& s) { return strategy::strategyYaml(*s.graph); },
          "The strategy file text.")
      .def(
          "save",
          [](const Strategy& s, const Path& path) { strategy::writeStrategy(path, *s.graph); },
          py::arg("path"), "Writes the strategy file (paths relative to its folder).")
      .def("__repr__", [](const Strategy& s) {
        return "<stratagem.Strategy " + s.graph->name + ", " +
               std::to_string(s.graph->nodes.size()) + " nodes, " +
               std::to_string(s.graph->arcs.size()) + " arcs>";
      });
}

void bindPlan(py::module_& m) {
  py::class_<Plan>(m, "Plan", "A planned strategy: the timed path and what the planner did.")
      .def_property_readonly("solved", [](const Plan& p) { return p.planned.solved(); })
      .def_property_readonly(
          "status",
          [](const Plan& p) { return std::string(planning::toString(p.planned.plan.status)); },
          "\"solved\", \"timeout\", \"temporally_inconsistent\", ...")
      .def_property_readonly("message", [](const Plan& p) { return p.planned.plan.message; })
      .def_property_readonly("times", &planTimes, "Seconds of every path point (N).")
      .def_property_readonly("q", &planConfigurations, "Configurations (N x dof), radians.")
      .def_property_readonly(
          "node_times", [](const Plan& p) { return p.planned.path.node_times; },
          "Node id -> seconds.")
      .def_property_readonly(
          "stats", [](const Plan& p) { return planStats(p.planned.plan.stats); },
          "The planner's counters and time_s.")
      .def_property_readonly("joint_names",
                             [](const Plan& p) { return p.problem->robot.jointNames(); })
      .def_property_readonly("within_acceleration_limits",
                             [](const Plan& p) { return p.planned.within_acceleration_limits; })
      .def(
          "save",
          [](const Plan& p, const Path& path) {
            if (!p.planned.solved())
              throw py::value_error("the plan is not solved: nothing to save");
            api::writePlannedStrategy(path, p.planned, *p.problem, p.request);
          },
          py::arg("path"), "Writes the trajectory JSON (as `stratagem plan -o` does).")
      .def("__repr__", [](const Plan& p) {
        return "<stratagem.Plan " + std::string(planning::toString(p.planned.plan.status)) + ", " +
               std::to_string(p.planned.path.times.size()) + " points>";
      });
}

void bindReport(py::module_& m) {
  py::class_<Report>(m, "Report", "The independent check of a trajectory against a strategy.")
      .def_property_readonly("valid", [](const Report& r) { return r.report.valid(); })
      .def_property_readonly(
          "samples", [](const Report& r) { return r.report.samples; }, "Configurations checked.")
      .def_property_readonly(
          "skipped", [](const Report& r) { return r.report.skipped; },
          "Constraints that cannot be checked offline (forces, torques).")
      .def_property_readonly(
          "violation",
          [](const Report& r) -> py::object {
            if (!r.report.violation) return py::none();
            const validation::Violation& v = *r.report.violation;
            py::dict d;
            d["kind"] = validation::toString(v.kind);
            d["time"] = v.time;
            d["where"] = v.where;
            d["what"] = v.what;
            d["amount"] = v.amount;
            return d;
          },
          "The first violation {kind, time, where, what, amount}, or None when valid.")
      .def_property_readonly(
          "margins",
          [](const Report& r) {
            py::list list;
            for (const validation::ConstraintMargin& m : r.report.margins) {
              py::dict d;
              d["where"] = m.where;
              d["what"] = m.what;
              d["min"] = m.minimum();
              d["at"] = m.timeOfMinimum();
              d["times"] = array(m.times);
              d["values"] = array(m.values);
              list.append(d);
            }
            return list;
          },
          "Per constraint of every arc and node: {where, what, min, at, times, values}: how far "
          "inside its region it stayed at each sample (m, rad for orientations; < 0 outside).")
      .def("__bool__", [](const Report& r) { return r.report.valid(); });
}

/// Rows of the samples' `field`.
template <typename Field>
Matrix sampleRows(const execution::Execution& e, Field field) {
  std::vector<Eigen::VectorXd> rows;
  for (const execution::ExecutedSample& s : e.samples) rows.push_back(field(s));
  return ::rows(rows);
}

void bindExecution(py::module_& m) {
  py::class_<Executed>(m, "Execution", "A trajectory executed in MuJoCo.")
      .def_property_readonly("success",
                             [](const Executed& x) { return x.executed.execution.outcome.success; })
      .def_property_readonly("reached",
                             [](const Executed& x) { return x.executed.execution.outcome.reached; })
      .def_property_readonly("message",
                             [](const Executed& x) { return x.executed.execution.outcome.message; })
      .def_property_readonly(
          "times",
          [](const Executed& x) {
            std::vector<double> t;
            for (const auto& s : x.executed.execution.samples) t.push_back(s.t);
            return array(t);
          },
          "Seconds of every sample (N).")
      .def_property_readonly(
          "q",
          [](const Executed& x) {
            return sampleRows(x.executed.execution, [](const auto& s) { return s.q; });
          },
          "Simulated configurations (N x dof).")
      .def_property_readonly(
          "q_ref",
          [](const Executed& x) {
            return sampleRows(x.executed.execution, [](const auto& s) { return s.q_ref; });
          },
          "What the controller tracked (N x dof).")
      .def_property_readonly(
          "forces",
          [](const Executed& x) {
            std::map<std::string, Matrix> out;
            const auto& samples = x.executed.execution.samples;
            if (samples.empty()) return out;
            for (const auto& [name, _] : samples.front().sensors) {
              out[name] = sampleRows(x.executed.execution, [&](const auto& s) -> Eigen::VectorXd {
                return s.sensors.at(name).force;
              });
            }
            return out;
          },
          "Sensor -> N x 3 forces (N, sensor frame; the child's force on the parent).")
      .def_property_readonly(
          "objects",
          [](const Executed& x) {
            std::map<std::string, Matrix> out;
            const auto& samples = x.executed.execution.samples;
            if (samples.empty()) return out;
            for (const auto& [name, _] : samples.front().objects) {
              out[name] = sampleRows(x.executed.execution, [&](const auto& s) -> Eigen::VectorXd {
                const Eigen::Isometry3d& p = s.objects.at(name);
                const Eigen::Quaterniond q(p.rotation());
                Eigen::VectorXd row(7);
                row << p.translation(), q.w(), q.x(), q.y(), q.z();
                return row;
              });
            }
            return out;
          },
          "Moving object -> N x 7 (x, y, z, qw, qx, qy, qz), world frame.")
      .def_property_readonly(
          "events",
          [](const Executed& x) {
            py::list list;
            for (const auto& e : x.executed.execution.events) {
              py::dict d;
              d["t"] = e.t;
              d["kind"] = e.kind;
              d["node"] = e.node;
              if (e.kind == "conditional_arc") {
                d["from"] = e.from;
                d["to"] = e.to;
                d["priority"] = e.priority;
              }
              if (e.kind == "replan") d["planning_s"] = e.planning_s;
              if (!e.object.empty()) d["object"] = e.object;
              if (!e.message.empty()) d["message"] = e.message;
              list.append(d);
            }
            return list;
          },
          "Events in time order: {t, kind, node, ...}.")
      .def_property_readonly(
          "monitor",
          [](const Executed& x) {
            py::list list;
            for (const auto& m : x.executed.execution.monitor) {
              py::dict d;
              d["where"] = m.where;
              d["constraint"] = m.constraint;
              d["what"] = m.what;
              d["min_margin"] = m.min_margin;
              d["violated_s"] = m.violated_s;
              list.append(d);
            }
            return list;
          },
          "Per arc and node constraint: {where, constraint, what, min_margin, violated_s}.")
      .def_property_readonly(
          "node_times", [](const Executed& x) { return x.executed.execution.node_times; },
          "The nodes reached, when.")
      .def(
          "save",
          [](const Executed& x, const Path& path) {
            api::writeExecution(path, x.executed, *x.problem, x.request);
          },
          py::arg("path"), "Writes stratagem.execution/1 JSON (as `stratagem execute -o`).")
      .def(
          "save_trajectory",
          [](const Executed& x, const Path& path) {
            api::writeExecutedTrajectory(path, x.executed, *x.problem);
          },
          py::arg("path"), "Writes the executed motion as a trajectory JSON, for check.")
      .def("__bool__", [](const Executed& x) { return x.executed.execution.outcome.success; });
}

void bindDemonstration(py::module_& m) {
  py::class_<learning::Demonstration>(m, "Demonstration",
                                      "A recorded demonstration: poses, hand joints and forces.")
      .def_static(
          "load", [](const Path& csv) { return learning::loadDemonstration(csv); }, py::arg("csv"),
          "Loads NAME.csv and NAME.yaml beside it.")
      .def_readonly("name", &learning::Demonstration::name)
      .def_property_readonly(
          "times", [](const learning::Demonstration& d) { return array(d.times); },
          "Seconds of every sample (N).")
      .def_property_readonly("poses", &demoPoses,
                             "Entity -> N x 7 (x, y, z, qw, qx, qy, qz), world frame.")
      .def_property_readonly(
          "joints",
          [](const learning::Demonstration& d) {
            std::map<std::string, Matrix> joints;
            for (const auto& [hand, v] : d.joints) joints.emplace(hand, rows(v));
            return joints;
          },
          "Hand -> N x joints, radians.")
      .def_property_readonly(
          "forces",
          [](const learning::Demonstration& d) {
            std::map<std::string, Matrix> forces;
            for (const auto& [s, v] : d.forces) forces.emplace(s, rows(v));
            return forces;
          },
          "Sensor -> N x 3, newtons.")
      .def_readonly("keyframes", &learning::Demonstration::keyframes,
                    "The true keyframes (seconds), or None.")
      .def(
          "save",
          [](const learning::Demonstration& d, const Path& folder) {
            return learning::writeDemonstration(folder, d);
          },
          py::arg("folder"), "Writes FOLDER/NAME.csv and .yaml; returns the CSV path.");
}

}  // namespace

PYBIND11_MODULE(_stratagem, m) {
  m.doc() = "stratagem's compiled core; use the `stratagem` package.";
  registerInputError(m);
  bindRobot(m);
  bindScene(m);
  bindStrategy(m);
  bindPlan(m);
  bindReport(m);
  bindDemonstration(m);
  bindExecution(m);
  m.def("plan", &plan, py::arg("strategy"), py::arg("robot") = py::none(),
        py::arg("scene") = py::none(), py::arg("planner") = "tdcsp-birrt", py::arg("seed") = 1,
        py::arg("budget") = 20.0, py::arg("shortcut") = true, py::arg("retime") = true,
        py::arg("acceleration") = 4.0, py::arg("package_paths") = std::vector<Path>{});
  m.def("check", &check, py::arg("strategy"), py::arg("trajectory"), py::arg("robot") = py::none(),
        py::arg("scene") = py::none(), py::arg("package_paths") = std::vector<Path>{});
  m.def("learn", &learn, py::arg("demos"), py::arg("segmenter") = py::none(),
        py::arg("true_keyframes") = false, py::arg("robot") = py::none(),
        py::arg("scene") = py::none(), py::arg("name") = "learned", py::arg("padding") = 0.001,
        py::arg("max_per_arc") = 3, py::arg("max_per_node") = 2, py::arg("grow") = true);
  m.def("demo_gen", &demoGen, py::arg("strategy"), py::arg("n") = 5, py::arg("seed") = 1,
        py::arg("robot") = py::none(), py::arg("scene") = py::none(),
        py::arg("output") = py::none(), py::arg("name") = py::none(),
        py::arg("task_area") = demos::DemoGenOptions{}.task_area_m,
        py::arg("grasp_yaw_deg") = demos::DemoGenOptions{}.grasp_yaw_deg,
        py::arg("package_paths") = std::vector<Path>{});
  m.def("execute", &execute, py::arg("strategy"), py::arg("trajectory"),
        py::arg("robot") = py::none(), py::arg("scene") = py::none(), py::arg("world") = py::none(),
        py::arg("perturb") = py::none(), py::arg("seed") = 1, py::arg("replan") = true,
        py::arg("replan_budget") = 2.0, py::arg("package_paths") = std::vector<Path>{},
        py::arg("grip") = "weld");
  m.def("view", &view, py::arg("strategy"), py::arg("motion"), py::arg("output") = py::none(),
        py::arg("robot") = py::none(), py::arg("scene") = py::none(), py::arg("rate") = 30.0,
        py::arg("title") = "", py::arg("package_paths") = std::vector<Path>{});
  m.def("data_dir", &api::dataDirectory,
        "The shipped data folder (robots, scenes, strategies, models).");
}
