#include "stratagem/demos/learn_eval_report.h"

#include <limits>
#include <nlohmann/json.hpp>

#include "stratagem/core/error.h"
#include "stratagem/core/file_output.h"

namespace stratagem::demos {
namespace {

using Json = nlohmann::ordered_json;

constexpr const char* kFormat = "stratagem.learn-eval/1";

/// The number under `key`; JSON writes an infinite one (a volume ratio) as null.
double number(const Json& json, const char* key) {
  const Json& value = json.at(key);
  return value.is_null() ? std::numeric_limits<double>::infinity() : value.get<double>();
}

Json matchJson(const ConstraintMatch& match) {
  Json json{{"where", match.where}, {"truth", match.truth}, {"allowance", match.allowance}};
  if (match.learned.empty()) {
    json["learned"] = nullptr;
    return json;
  }
  json["learned"] = match.learned;
  json["iou"] = match.overlap.iou;
  json["volume_ratio"] = match.overlap.volume_ratio;
  json["learned_volume"] = match.overlap.learned_volume;
  json["true_volume"] = match.overlap.true_volume;
  return json;
}

ConstraintMatch matchOf(const Json& json) {
  ConstraintMatch match;
  match.where = json.at("where").get<std::string>();
  match.truth = json.at("truth").get<std::string>();
  match.allowance = number(json, "allowance");
  if (json.at("learned").is_null()) return match;
  match.learned = json.at("learned").get<std::string>();
  match.overlap.iou = number(json, "iou");
  match.overlap.volume_ratio = number(json, "volume_ratio");
  match.overlap.learned_volume = number(json, "learned_volume");
  match.overlap.true_volume = number(json, "true_volume");
  return match;
}

Json segmentsJson(const std::vector<learning::SegmentCoverage>& segments) {
  Json json = Json::array();
  for (const learning::SegmentCoverage& segment : segments)
    json.push_back({{"from", segment.from},
                    {"to", segment.to},
                    {"samples", segment.samples},
                    {"inside", segment.inside}});
  return json;
}

Json rowJson(const LearnEvalRow& row) {
  Json matches = Json::array();
  for (const ConstraintMatch& match : row.matches) matches.push_back(matchJson(match));
  return Json{{"train", row.train},
              {"nodes", row.nodes},
              {"true_nodes", row.true_nodes},
              {"node_map", row.node_map},
              {"keyframes",
               {{"f1", row.keyframes.f1},
                {"precision", row.keyframes.precision},
                {"recall", row.keyframes.recall},
                {"matched", row.keyframes.matched},
                {"detected", row.detected},
                {"true", row.true_keyframes},
                {"timing_error_s", row.timing_error_s}}},
              {"regions",
               {{"matched", row.matched},
                {"true_constraints", row.matches.size()},
                {"mean_iou", row.mean_iou},
                {"volume_ratio", row.volume_ratio},
                {"mean_allowance", row.mean_allowance},
                {"constraints", matches}}},
              {"coverage",
               {{"share", row.coverage},
                {"samples", row.coverage_samples},
                {"inside", row.coverage_inside},
                {"skipped_demos", row.coverage_skipped},
                {"segments", segmentsJson(row.coverage_segments)}}},
              {"planning",
               {{"scenes", row.scenes},
                {"planned", row.planned},
                {"satisfied", row.satisfied},
                {"planned_lower95", row.planned_lower95},
                {"satisfied_lower95", row.satisfied_lower95},
                {"note", row.plan_note},
                {"outcomes", row.plan_outcomes}}},
              {"learning_s", row.learning_s},
              {"learned_strategy", row.learned_yaml}};
}

LearnEvalRow rowOf(const Json& json) {
  LearnEvalRow row;
  row.train = json.at("train").get<int>();
  row.nodes = json.at("nodes").get<int>();
  row.true_nodes = json.at("true_nodes").get<int>();
  row.node_map = json.at("node_map").get<std::vector<int>>();
  const Json& keyframes = json.at("keyframes");
  row.keyframes.f1 = number(keyframes, "f1");
  row.keyframes.precision = number(keyframes, "precision");
  row.keyframes.recall = number(keyframes, "recall");
  row.keyframes.matched = keyframes.at("matched").get<int>();
  row.detected = keyframes.at("detected").get<int>();
  row.true_keyframes = keyframes.at("true").get<int>();
  row.timing_error_s = number(keyframes, "timing_error_s");
  const Json& regions = json.at("regions");
  row.matched = regions.at("matched").get<int>();
  row.mean_iou = number(regions, "mean_iou");
  row.volume_ratio = number(regions, "volume_ratio");
  row.mean_allowance = number(regions, "mean_allowance");
  for (const Json& match : regions.at("constraints")) row.matches.push_back(matchOf(match));
  const Json& coverage = json.at("coverage");
  row.coverage = number(coverage, "share");
  row.coverage_samples = coverage.at("samples").get<int>();
  row.coverage_inside = coverage.at("inside").get<int>();
  row.coverage_skipped = coverage.at("skipped_demos").get<int>();
  if (const auto segments = coverage.find("segments"); segments != coverage.end())
    for (const Json& segment : *segments)
      row.coverage_segments.push_back(
          {segment.at("from").get<std::string>(), segment.at("to").get<std::string>(),
           segment.at("samples").get<int>(), segment.at("inside").get<int>()});
  const Json& planning = json.at("planning");
  row.scenes = planning.at("scenes").get<int>();
  row.planned = planning.at("planned").get<int>();
  row.satisfied = planning.at("satisfied").get<int>();
  row.planned_lower95 = number(planning, "planned_lower95");
  row.satisfied_lower95 = number(planning, "satisfied_lower95");
  row.plan_note = planning.at("note").get<std::string>();
  row.plan_outcomes = planning.at("outcomes").get<std::vector<std::string>>();
  row.learning_s = number(json, "learning_s");
  if (json.contains("learned_strategy"))  // optional: older files lack it
    row.learned_yaml = json.at("learned_strategy").get<std::string>();
  return row;
}

Json resultJson(const LearnEvalResult& result, std::uint64_t seed, const std::string& strategy) {
  Json rows = Json::array();
  for (const LearnEvalRow& row : result.rows) rows.push_back(rowJson(row));
  return Json{{"format", kFormat},
              {"strategy", strategy},
              {"seed", seed},
              {"generated", result.generated},
              {"held_out", result.held_out},
              {"generation_s", result.generation_s},
              {"rows", rows}};
}

}  // namespace

std::string learnEvalJson(const LearnEvalResult& result, std::uint64_t seed,
                          const std::string& strategy) {
  return resultJson(result, seed, strategy).dump(2) + "\n";
}

std::string learnEvalSeedsJson(const LearnEvalSeedsResult& result, const std::string& strategy) {
  Json seeds = Json::array();
  for (const LearnEvalSeedRun& run : result.runs) {
    seeds.push_back(resultJson(run.result, run.seed, strategy));
  }
  Json worst = Json::array();
  for (const LearnEvalWorstRow& row : result.worst) {
    Json json{{"seed", row.seed}};
    json.update(rowJson(row.row));
    worst.push_back(json);
  }
  return Json{{"format", kFormat}, {"strategy", strategy}, {"seeds", seeds}, {"worst", worst}}.dump(
             2) +
         "\n";
}

std::filesystem::path seedLogOf(const std::filesystem::path& json) {
  return json.string() + ".seeds.jsonl";
}

std::string seedLogLine(const LearnEvalSeedRun& run, const std::string& strategy) {
  return resultJson(run.result, run.seed, strategy).dump() + "\n";
}

std::vector<LearnEvalSeedRun> readSeedLog(const std::filesystem::path& log,
                                          const std::string& strategy) {
  std::vector<LearnEvalSeedRun> runs;
  readAppendedLines(log, "seed log", [&](const std::string& text, const SourceLocation& where) {
    const Json line = Json::parse(text);
    if (line.at("format") != kFormat || line.at("strategy") != strategy) {
      throw InputError(where, "a seed of another evaluation (format " + line.at("format").dump() +
                                  ", strategy " + line.at("strategy").dump() + ")");
    }
    LearnEvalSeedRun run;
    run.seed = line.at("seed").get<std::uint64_t>();
    run.result.generated = line.at("generated").get<int>();
    run.result.held_out = line.at("held_out").get<int>();
    run.result.generation_s = number(line, "generation_s");
    for (const Json& row : line.at("rows")) run.result.rows.push_back(rowOf(row));
    runs.push_back(std::move(run));
  });
  return runs;
}

}  // namespace stratagem::demos
