#include "cli_output.h"

#include <fmt/format.h>

#include <cmath>
#include <csignal>
#include <filesystem>
#include <iostream>

#include <unistd.h>

#include "commands.h"
#include "stratagem/core/error.h"

namespace stratagem::cli {

int guarded(const std::function<int()>& command) {
  try {
    return command();
  } catch (const InputError& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::filesystem::filesystem_error& e) {
    std::cerr << "error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const std::exception& e) {
    std::cerr << "internal error: " << e.what() << " (please report this)\n";
    return 3;
  }
}

void checkAsInput(const std::function<void()>& check, const std::string& key) {
  try {
    check();
  } catch (const UsageError& e) {
    throw InputError({}, e.what(), key);
  }
}

void showProgressLine(const std::string& text) {
  if (isatty(STDERR_FILENO) != 0) {
    std::cerr << "\r" << text << "\033[K" << std::flush;  // the rest of the old line erased
  } else {
    std::cerr << text << "\n";
  }
}

void clearProgressLine() {
  if (isatty(STDERR_FILENO) != 0) std::cerr << "\r\033[K" << std::flush;
}

std::string formatSeconds(double seconds) {
  if (std::isinf(seconds)) return seconds > 0 ? "inf" : "-inf";
  return fmt::format("{}", seconds);
}

double ticksToSeconds(Tick ticks, double tick_s) {
  if (ticks >= kTickInfinity) return std::numeric_limits<double>::infinity();
  if (ticks <= -kTickInfinity) return -std::numeric_limits<double>::infinity();
  const double per_second = std::round(1.0 / tick_s);
  if (std::abs(per_second * tick_s - 1.0) < 1e-12) {
    return static_cast<double>(ticks) / per_second;  // correctly rounded: 300000 / 1e6 = 0.3
  }
  return static_cast<double>(ticks) * tick_s;
}

namespace {

std::atomic<bool> interrupt_flag{false};

extern "C" void onInterrupt(int) { interrupt_flag = true; }

}  // namespace

InterruptGuard::InterruptGuard() {
  interrupt_flag = false;
  previous_int_ = std::signal(SIGINT, onInterrupt);
  previous_term_ = std::signal(SIGTERM, onInterrupt);
}

InterruptGuard::~InterruptGuard() {
  std::signal(SIGINT, previous_int_);
  std::signal(SIGTERM, previous_term_);
}

const std::atomic<bool>* InterruptGuard::flag() const { return &interrupt_flag; }

}  // namespace stratagem::cli
