#pragma once
/// @file A benchmark suite (data/experiments.yaml): the experiments of the paper's Table II,
/// each a strategy file, the planners that run it, and the paper's figures to compare with.

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace stratagem::experiments {

/// One column pair of Table II as the paper reports it for an experiment.
struct PaperFigure {
  std::optional<double> time_s;        ///< median planning time, seconds
  std::optional<double> time_above_s;  ///< the paper gives only "> this" (no time measured)
  std::optional<double> success;       ///< success rate in [0, 1]
};

/// One experiment: a strategy planned on its default robot and scene.
struct Experiment {
  std::string id;                     ///< "A", "D2.1", ...
  std::string title;                  ///< a few words ("pour-in")
  std::filesystem::path strategy;     ///< resolved against the suite file's folder
  std::vector<std::string> planners;  ///< planner names (planning::plannerNames())
  PaperFigure paper_tdcsp;            ///< the paper's TDCSP-RRT columns
  PaperFigure paper_rrt;              ///< the paper's plain RRT columns
};

/// A suite file, read.
struct Suite {
  std::string file;                     ///< as given, for messages
  std::vector<Experiment> experiments;  ///< in file order
};

/// Reads a suite file. Throws InputError (file, line, key, value) for malformed YAML, unknown
/// keys, a duplicate experiment id, an unknown planner, a strategy file that does not exist,
/// a negative time or a success rate outside [0, 1].
Suite loadSuite(const std::filesystem::path& file);

/// The paper's figure that a planner's row is compared with: TDCSP-RRT for tdcsp-birrt and
/// tdcsp-rrt, RRT for birrt, none for the others.
const PaperFigure* paperFigureFor(const Experiment& experiment, const std::string& planner);

/// Keeps the experiments whose id is in `ids` (all when empty), in suite order, and within each
/// the planners in `planners` (all when empty). Throws InputError (key `--experiments` /
/// `--planners`) for an id or planner that no experiment has.
Suite selectExperiments(const Suite& suite, const std::vector<std::string>& ids,
                        const std::vector<std::string>& planners);

}  // namespace stratagem::experiments
