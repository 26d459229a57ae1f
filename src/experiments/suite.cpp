#include "stratagem/experiments/suite.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "stratagem/core/error.h"
#include "stratagem/planning/strategy_planner.h"
#include "stratagem/yaml_io/yaml_reader.h"

namespace stratagem::experiments {
namespace {

using yaml_io::Field;
using yaml_io::MapReader;

double readNonNegative(const Field& field) {
  const double value = yaml_io::readNumber(field);
  if (!(value >= 0) || std::isinf(value)) field.fail("must be a finite number >= 0");
  return value;
}

PaperFigure readPaperFigure(const Field& field) {
  const MapReader map(field, {"time_s", "time_above_s", "success"});
  PaperFigure figure;
  if (const Field* f = map.find("time_s")) figure.time_s = readNonNegative(*f);
  if (const Field* f = map.find("time_above_s")) figure.time_above_s = readNonNegative(*f);
  if (figure.time_s && figure.time_above_s) {
    map.required("time_above_s").fail("give time_s or time_above_s, not both");
  }
  if (const Field* f = map.find("success")) {
    figure.success = yaml_io::readNumber(*f);
    if (!(*figure.success >= 0 && *figure.success <= 1)) f->fail("must be in [0, 1]");
  }
  return figure;
}

std::string readPlanner(const Field& field) {
  std::string name = yaml_io::readString(field);
  const auto& known = planning::plannerNames();
  if (std::find(known.begin(), known.end(), name) == known.end()) {
    field.fail("unknown planner (known: tdcsp-birrt, tdcsp-rrt, birrt, ompl-projected)");
  }
  return name;
}

/// One experiment; `ids` holds the ids read so far (a repeated one is refused).
Experiment readExperiment(const Field& field, std::set<std::string>& ids) {
  const MapReader map(field, {"id", "title", "strategy", "planners", "paper"});
  Experiment experiment;
  experiment.id = yaml_io::readString(map.required("id"));
  if (!ids.insert(experiment.id).second) map.required("id").fail("duplicate experiment id");
  if (const Field* f = map.find("title")) experiment.title = yaml_io::readString(*f);
  const Field& strategy = map.required("strategy");
  experiment.strategy = yaml_io::readPath(strategy);
  if (!std::filesystem::is_regular_file(experiment.strategy)) {
    strategy.fail("no such strategy file");
  }
  experiment.planners =
      yaml_io::readList(map.required("planners"), "a list of planner names", readPlanner);
  if (experiment.planners.empty()) map.required("planners").fail("name at least one planner");
  if (const Field* f = map.find("paper")) {
    const MapReader paper(*f, {"tdcsp", "rrt"});
    if (const Field* t = paper.find("tdcsp")) experiment.paper_tdcsp = readPaperFigure(*t);
    if (const Field* r = paper.find("rrt")) experiment.paper_rrt = readPaperFigure(*r);
  }
  return experiment;
}

}  // namespace

Suite loadSuite(const std::filesystem::path& file) {
  const yaml_io::Document document = yaml_io::parseFile(file, "benchmark suite file");
  const MapReader root(Field::root(document), {"experiments"});
  const Field& list = root.required("experiments");
  Suite suite{document.file, {}};
  std::set<std::string> ids;
  yaml_io::requireSequence(list, "a list of experiments");
  for (std::size_t i = 0; i < list.value.size(); ++i) {
    suite.experiments.push_back(readExperiment(list.element(i), ids));
  }
  if (suite.experiments.empty()) list.fail("the suite lists no experiment");
  return suite;
}

const PaperFigure* paperFigureFor(const Experiment& experiment, const std::string& planner) {
  if (planner == "tdcsp-birrt" || planner == "tdcsp-rrt") return &experiment.paper_tdcsp;
  if (planner == "birrt") return &experiment.paper_rrt;
  return nullptr;
}

Suite selectExperiments(const Suite& suite, const std::vector<std::string>& ids,
                        const std::vector<std::string>& planners) {
  const auto listed = [](const std::vector<std::string>& list, const std::string& name) {
    return list.empty() || std::find(list.begin(), list.end(), name) != list.end();
  };
  for (const std::string& id : ids) {
    if (std::none_of(suite.experiments.begin(), suite.experiments.end(),
                     [&](const Experiment& e) { return e.id == id; })) {
      throw InputError({suite.file}, "no experiment with this id in the suite", "--experiments",
                       id);
    }
  }
  for (const std::string& planner : planners) {
    if (std::none_of(suite.experiments.begin(), suite.experiments.end(), [&](const Experiment& e) {
          return std::find(e.planners.begin(), e.planners.end(), planner) != e.planners.end();
        })) {
      throw InputError({suite.file}, "no experiment of the suite runs this planner", "--planners",
                       planner);
    }
  }
  Suite selected{suite.file, {}};
  for (const Experiment& experiment : suite.experiments) {
    if (!listed(ids, experiment.id)) continue;
    Experiment kept = experiment;
    kept.planners.clear();
    for (const std::string& p : experiment.planners) {
      if (listed(planners, p)) kept.planners.push_back(p);
    }
    if (!kept.planners.empty()) selected.experiments.push_back(std::move(kept));
  }
  if (selected.experiments.empty()) {
    throw InputError({suite.file}, "the selection runs no planner on any experiment", "--planners");
  }
  return selected;
}

}  // namespace stratagem::experiments
