#pragma once
/// @file CLI11 checks of option values that say, in words, what is allowed (CLI11's own range
/// checks print the limits of a double: a 309-digit number).

#include <CLI/CLI.hpp>

#include <charconv>
#include <cmath>
#include <string>

namespace stratagem::cli {

/// The longest time budget an option takes, seconds (1,000,000 s, about 11.6 days).
inline constexpr double kMaxBudgetSeconds = 1e6;

/// Whether `text` is a whole number text (no trailing characters) that parses to `value`.
inline bool parseNumber(const std::string& text, double& value) {
  const char* end = text.data() + text.size();
  const auto [ptr, error] = std::from_chars(text.data(), end, value);
  return error == std::errc() && ptr == end;
}

/// A check for a time budget: a number of seconds greater than 0 and at most
/// kMaxBudgetSeconds; NaN, infinities and 1e308 are refused like -1.
inline CLI::Validator budgetSeconds() {
  return CLI::Validator(
      [](std::string& text) -> std::string {
        double value = 0;
        if (parseNumber(text, value) && value > 0 && value <= kMaxBudgetSeconds) return {};
        return "expected a number of seconds greater than 0 and at most 1000000 (about 11 "
               "days), got '" +
               text + "'";
      },
      "SECONDS in (0, 1000000]");
}

/// A check for a quantity that must be a finite number greater than 0 (`what` names it in the
/// message, e.g. "an acceleration in rad/s^2").
inline CLI::Validator positiveFinite(const std::string& what) {
  return CLI::Validator(
      [what](std::string& text) -> std::string {
        double value = 0;
        if (parseNumber(text, value) && value > 0 && std::isfinite(value)) return {};
        return "expected " + what + ": a finite number greater than 0, got '" + text + "'";
      },
      "POSITIVE");
}

}  // namespace stratagem::cli
