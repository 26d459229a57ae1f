#pragma once
/// @file learn-eval's results as `stratagem.learn-eval/1` JSON, and the seed log that lets an
/// interrupted multi-seed evaluation resume: one line per finished seed, appended as it ends,
/// read back as the seed's result (without the learned strategies, which the JSON does not hold).

#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "stratagem/demos/learn_eval.h"

namespace stratagem::demos {

/// One evaluation as `stratagem.learn-eval/1` text (the seed's row table with every score).
std::string learnEvalJson(const LearnEvalResult& result, std::uint64_t seed,
                          const std::string& strategy);

/// Every seed's evaluation (as learnEvalJson) and the worst rows, each with its seed.
std::string learnEvalSeedsJson(const LearnEvalSeedsResult& result, const std::string& strategy);

/// The seed log beside the JSON file `json`: JSON.seeds.jsonl.
std::filesystem::path seedLogOf(const std::filesystem::path& json);

/// One finished seed as a line of the seed log (learnEvalJson on one line, then a newline).
std::string seedLogLine(const LearnEvalSeedRun& run, const std::string& strategy);

/// The seeds a seed log holds. InputError at the line for a line of another strategy or format,
/// or a malformed one (a last line cut short is skipped), and when the log cannot be read.
std::vector<LearnEvalSeedRun> readSeedLog(const std::filesystem::path& log,
                                          const std::string& strategy);

}  // namespace stratagem::demos
