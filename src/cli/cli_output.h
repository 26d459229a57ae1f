#pragma once
/// @file Output helpers shared by the subcommands: error reporting and time formatting.

#include <atomic>
#include <filesystem>
#include <functional>
#include <string>

#include "stratagem/core/interval_union.h"

namespace stratagem::cli {

/// While it lives, SIGINT and SIGTERM set a flag instead of ending the process, so that a long
/// command (bench, demo-gen) stops starting work, abandons what runs and keeps what finished;
/// the previous handlers come back when it dies. One at a time.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
  /// The flag: true once a signal came.
  const std::atomic<bool>* flag() const;
  /// Whether a signal came.
  bool interrupted() const { return flag()->load(); }

 private:
  void (*previous_int_)(int);
  void (*previous_term_)(int);
};

/// Runs a subcommand, turning bad input (InputError, files that cannot be read) into a
/// message on stderr and exit code 2, and anything unexpected into exit code 3.
int guarded(const std::function<int()>& command);

/// Runs a library's check of options (one that throws UsageError), turning its complaint into
/// bad input named `key` (InputError, exit 2): options out of range on the command line are
/// the user's input, not a programming error.
void checkAsInput(const std::function<void()>& check, const std::string& key);

/// Shows `text` as the progress of long work on stderr: on a terminal it replaces the line shown
/// before, otherwise it is printed as a line of its own (a log keeps every step).
void showProgressLine(const std::string& text);

/// Clears the progress line on a terminal (nothing otherwise), before the results are printed.
void clearProgressLine();

/// Seconds as the shortest text that reads back to the same double ("0.5", "12", "inf").
std::string formatSeconds(double seconds);

/// A tick count as seconds, given the tick length; exact for ticks of 10^-k seconds.
double ticksToSeconds(Tick ticks, double tick_s);

}  // namespace stratagem::cli
