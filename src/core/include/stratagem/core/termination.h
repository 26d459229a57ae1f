#pragma once
/// @file When a long call must stop: a time budget, an iteration cap, a cancel flag.

#include <atomic>
#include <chrono>
#include <cstdint>
#include <limits>
#include <string_view>

namespace stratagem {

/// Why a long call stopped (or kNone while it may go on).
enum class StopReason { kNone, kTimeBudget, kIterationCap, kCancelled };

/// The name of a stop reason ("none", "time budget", "iteration cap", "cancelled").
std::string_view toString(StopReason reason);

/// A termination condition, taken by every long call. The clock starts at construction.
/// Copyable; the cancel flag, if any, is shared and must outlive every copy.
class Termination {
 public:
  /// No limit at all (combine with the with* calls).
  Termination() : start_(Clock::now()) {}
  /// Stop after `seconds` of wall-clock time.
  static Termination timeBudget(double seconds) { return Termination().withTimeBudget(seconds); }
  /// Stop after `iterations` iterations.
  static Termination iterationCap(std::uint64_t iterations) {
    return Termination().withIterationCap(iterations);
  }

  /// This condition with a time budget in seconds (>= 0) added.
  Termination withTimeBudget(double seconds) const;
  /// This condition with an iteration cap added.
  Termination withIterationCap(std::uint64_t iterations) const;
  /// This condition, also stopping once *flag becomes true.
  Termination withCancelFlag(const std::atomic<bool>* flag) const;

  /// Why the call must stop after `iterations` iterations, or kNone if it may go on.
  StopReason check(std::uint64_t iterations) const;
  /// Whether the call must stop after `iterations` iterations.
  bool shouldStop(std::uint64_t iterations) const { return check(iterations) != StopReason::kNone; }
  /// Seconds since this condition was made.
  double elapsedSeconds() const;
  /// The time budget in seconds (infinity when none).
  double budgetSeconds() const { return budget_s_; }
  /// The iteration cap (the largest std::uint64_t when none).
  std::uint64_t maxIterations() const { return max_iterations_; }
  /// The cancel flag (nullptr when none), for the conditions of the parts of a long call.
  const std::atomic<bool>* cancelFlag() const { return cancel_; }

 private:
  using Clock = std::chrono::steady_clock;
  Clock::time_point start_;
  double budget_s_ = std::numeric_limits<double>::infinity();
  std::uint64_t max_iterations_ = std::numeric_limits<std::uint64_t>::max();
  const std::atomic<bool>* cancel_ = nullptr;
};

}  // namespace stratagem
