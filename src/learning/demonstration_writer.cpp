#include <fstream>

#include "stratagem/core/file_output.h"
#include "stratagem/learning/demonstration.h"
#include "stratagem/yaml_io/yaml_writer.h"

namespace stratagem::learning {

namespace {

namespace fs = std::filesystem;
using yaml_io::numberText;

/// Throws UsageError unless every series has one sample per time.
template <class Series>
void requireLengths(const std::map<std::string, Series>& series, std::size_t n) {
  for (const auto& [entity, samples] : series) {
    if (samples.size() != n) {
      throw UsageError("writeDemonstration: '" + entity + "' has " +
                       std::to_string(samples.size()) + " samples for " + std::to_string(n) +
                       " times");
    }
  }
}

void requireWritable(const Demonstration& demo) {
  if (demo.name.empty() || demo.name.find('/') != std::string::npos) {
    throw UsageError("writeDemonstration: the name must be a file stem, not '" + demo.name + "'");
  }
  requireLengths(demo.poses, demo.times.size());
  requireLengths(demo.joints, demo.times.size());
  requireLengths(demo.forces, demo.times.size());
  for (const auto& [hand, series] : demo.joints) {
    for (const Eigen::VectorXd& q : series) {
      if (q.size() == 0 || q.size() != series.front().size()) {
        throw UsageError("writeDemonstration: the joint vectors of '" + hand +
                         "' differ in length or are empty");
      }
    }
  }
}

std::string headerOf(const Demonstration& demo) {
  std::string header = "t";
  for (const auto& [entity, series] : demo.poses) {
    for (const char* field : {"x", "y", "z", "qw", "qx", "qy", "qz"}) {
      header += "," + entity + "." + field;
    }
  }
  for (const auto& [hand, series] : demo.joints) {
    const Eigen::Index n = series.empty() ? 0 : series.front().size();
    for (Eigen::Index j = 0; j < n; ++j) header += "," + hand + ".j" + std::to_string(j);
  }
  for (const auto& [sensor, series] : demo.forces) {
    for (const char* field : {"fx", "fy", "fz"}) header += "," + sensor + "." + field;
  }
  return header;
}

void appendValues(std::string& line, std::initializer_list<double> values) {
  for (const double v : values) line += "," + numberText(v);
}

std::string rowOf(const Demonstration& demo, std::size_t r) {
  std::string line = numberText(demo.times[r]);
  for (const auto& [entity, series] : demo.poses) {
    const Eigen::Vector3d& p = series[r].position;
    const Eigen::Quaterniond& q = series[r].orientation;
    appendValues(line, {p.x(), p.y(), p.z(), q.w(), q.x(), q.y(), q.z()});
  }
  for (const auto& [hand, series] : demo.joints) {
    for (const double v : series[r]) line += "," + numberText(v);
  }
  for (const auto& [sensor, series] : demo.forces) {
    appendValues(line, {series[r].x(), series[r].y(), series[r].z()});
  }
  return line;
}

std::string csvText(const Demonstration& demo) {
  std::string text = headerOf(demo) + "\n";
  for (std::size_t r = 0; r < demo.times.size(); ++r) text += rowOf(demo, r) + "\n";
  return text;
}

std::string yamlText(const Demonstration& demo, const fs::path& folder) {
  YAML::Emitter out;
  out << YAML::BeginMap << YAML::Key << "scene" << YAML::Value;
  if (demo.scene_file.empty()) {
    robot::emitScene(out, demo.scene);
  } else {
    out << yaml_io::pathText(demo.scene_file, folder);
  }
  if (!demo.sensor_frames.empty()) {
    out << YAML::Key << "sensors" << YAML::Value << YAML::BeginMap;
    for (const auto& [sensor, frame] : demo.sensor_frames) {
      out << YAML::Key << sensor << YAML::Value << YAML::Flow << YAML::BeginMap;
      out << YAML::Key << "frame" << YAML::Value << frame << YAML::EndMap;
    }
    out << YAML::EndMap;
  }
  if (demo.keyframes) {
    out << YAML::Key << "keyframes" << YAML::Value;
    yaml_io::emitNumbers(out, *demo.keyframes);
  }
  out << YAML::EndMap;
  return std::string(out.c_str()) + "\n";
}

}  // namespace

std::filesystem::path writeDemonstration(const std::filesystem::path& folder,
                                         const Demonstration& demo) {
  requireWritable(demo);
  const fs::path csv = folder / (demo.name + ".csv");
  writeFileAtomically(csv, csvText(demo));
  writeFileAtomically(folder / (demo.name + ".yaml"), yamlText(demo, folder));
  return csv;
}

}  // namespace stratagem::learning
