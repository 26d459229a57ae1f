#pragma once
// Runs the real `stratagem` executable and captures what it prints.

#include <filesystem>
#include <string>

#include "temp_dir.h"

namespace stratagem::test {

/// What one run of the executable gave.
struct RunResult {
  int exit_code = -1;  ///< the process exit status
  std::string out;     ///< standard output
  std::string err;     ///< standard error
};

/// Runs `stratagem ARGS` (ARGS as shell words, already quoted as needed).
RunResult runStratagem(const std::string& args);

}  // namespace stratagem::test
