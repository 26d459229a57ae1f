#pragma once
/// @file Output helpers shared by the subcommands: error reporting and time formatting.

#include <filesystem>
#include <functional>
#include <optional>
#include <string>

#include "stratagem/core/interval_union.h"

namespace stratagem::cli {

/// Runs a subcommand, turning bad input (InputError, files that cannot be read) into a
/// message on stderr and exit code 2, and anything unexpected into exit code 3.
int guarded(const std::function<int()>& command);

/// The option's path, else the strategy's default; InputError at the strategy file when
/// neither is given (`what` is "robot" or "scene", the option's name).
std::filesystem::path chosenFile(const std::optional<std::filesystem::path>& option,
                                 const std::filesystem::path& fallback, const std::string& what,
                                 const std::filesystem::path& strategy);

/// Seconds as the shortest text that reads back to the same double ("0.5", "12", "inf").
std::string formatSeconds(double seconds);

/// A tick count as seconds, given the tick length; exact for ticks of 10^-k seconds.
double ticksToSeconds(Tick ticks, double tick_s);

}  // namespace stratagem::cli
