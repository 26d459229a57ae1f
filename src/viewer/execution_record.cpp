#include "stratagem/viewer/execution_record.h"

#include <limits>

#include "stratagem/core/file_input.h"
#include "stratagem/core/pose.h"
#include "stratagem/validation/json_reading.h"

namespace stratagem::viewer {
namespace {

using validation::JsonFile;
using Json = JsonFile::Json;

Eigen::Vector3d vector3(const Json& value, const std::string& name, const std::string& key,
                        const JsonFile& in) {
  const std::vector<double> v = in.numbers(value, name, 3, key);
  return {v[0], v[1], v[2]};
}

RecordedSample readSample(const Json& value, const std::string& key, int dof, const JsonFile& in) {
  RecordedSample sample{in.point(value, key, dof), {}};
  if (const auto sensors = value.find("sensors"); sensors != value.end()) {
    if (!sensors->is_object()) in.fail("expected an object", key + ".sensors");
    for (const auto& [name, reading] : sensors->items()) {
      const std::string at = key + ".sensors." + name;
      if (!reading.is_object()) in.fail("expected an object with force and torque", at);
      sample.sensors[name] = {vector3(reading, "force", at, in),
                              vector3(reading, "torque", at, in)};
    }
  }
  return sample;
}

std::vector<RecordedSample> readSamples(const Json& root, int dof, const JsonFile& in) {
  const Json& samples = in.member(root, "samples", "", Json::value_t::array);
  if (samples.empty()) in.fail("expected at least one sample", "samples");
  std::vector<RecordedSample> result;
  for (std::size_t i = 0; i < samples.size(); ++i) {
    const std::string key = "samples[" + std::to_string(i) + "]";
    result.push_back(readSample(samples[i], key, dof, in));
    if (i > 0 && !(result[i].point.t > result[i - 1].point.t))
      in.fail("times must strictly increase", key + ".t");
  }
  return result;
}

std::vector<Json> readEvents(const Json& root, const JsonFile& in) {
  const Json& events = in.member(root, "events", "", Json::value_t::array);
  std::vector<Json> result;
  double last = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < events.size(); ++i) {
    const std::string key = "events[" + std::to_string(i) + "]";
    if (!events[i].is_object()) in.fail("expected an object", key);
    const double t =
        in.number(in.member(events[i], "t", key, Json::value_t::number_float), key + ".t");
    in.member(events[i], "kind", key, Json::value_t::string);
    if (t < last) in.fail("events must be in time order", key + ".t");
    last = t;
    result.push_back(events[i]);
  }
  return result;
}

std::map<std::string, Eigen::Vector3d> readPerturbation(const Json& root, const JsonFile& in) {
  std::map<std::string, Eigen::Vector3d> result;
  const auto world = root.find("world");
  if (world == root.end()) return result;
  if (!world->is_object()) in.fail("expected an object", "world");
  const auto perturbation = world->find("perturbation");
  if (perturbation == world->end()) return result;
  if (!perturbation->is_object()) in.fail("expected an object", "world.perturbation");
  for (const auto& [name, offset] : perturbation->items()) {
    const std::string key = "world.perturbation." + name;
    if (!offset.is_object()) in.fail("expected an object with xyz", key);
    result[name] = vector3(offset, "xyz", key, in);
    if (!(result[name].cwiseAbs().maxCoeff() <= kWorkspaceBoundMetres))
      in.fail("offset beyond the workspace bound (1000 m)", key + ".xyz");
  }
  return result;
}

}  // namespace

ExecutionRecord parseExecution(const std::string& text, const std::string& file,
                               const robot::RobotModel& robot) {
  const JsonFile in(file);
  const Json root = in.parse(text, "stratagem.execution/1");
  ExecutionRecord record;
  record.strategy = in.optionalString(root, "strategy");
  record.joint_names = in.jointNames(root, robot);
  record.samples = readSamples(root, robot.dof(), in);
  record.events = readEvents(root, in);
  record.node_times = in.nodeTimes(root);
  record.perturbation = readPerturbation(root, in);
  const Json& outcome = in.member(root, "outcome", "", Json::value_t::object);
  record.success = in.member(outcome, "success", "outcome", Json::value_t::boolean).get<bool>();
  record.reached =
      in.member(outcome, "reached", "outcome", Json::value_t::string).get<std::string>();
  record.message =
      in.member(outcome, "message", "outcome", Json::value_t::string).get<std::string>();
  return record;
}

ExecutionRecord loadExecution(const std::filesystem::path& file, const robot::RobotModel& robot) {
  return parseExecution(readFileText(file, "execution file", kMaxExecutionBytes), file.string(),
                        robot);
}

validation::Trajectory executedTrajectory(const ExecutionRecord& record, const std::string& robot) {
  validation::Trajectory trajectory;
  trajectory.strategy = record.strategy;
  trajectory.robot = robot;
  trajectory.joint_names = record.joint_names;
  for (const RecordedSample& sample : record.samples) trajectory.points.push_back(sample.point);
  trajectory.node_times = record.node_times;
  return trajectory;
}

}  // namespace stratagem::viewer
