#pragma once
/// @file Shared by the libFuzzer harnesses of fuzz/: a scratch folder for the files a loader
/// reads, the split of one fuzz input into several files, and the rule of every harness — an
/// InputError is the expected rejection of bad input, anything else that escapes is a finding.

#include <unistd.h>

#include <cstdint>
#include <cstdio>
#include <cstdlib>
#include <exception>
#include <filesystem>
#include <fstream>
#include <string>
#include <string_view>
#include <typeinfo>
#include <vector>

#include "stratagem/core/error.h"

namespace stratagem::fuzz {

/// The project's source folder (data/ and tests/data/ are read from there).
inline std::filesystem::path sourceDir() { return STRATAGEM_SOURCE_DIR; }

/// A folder of this process's own (made once under $TMPDIR or /tmp, never removed while the
/// process runs) where a harness writes the files it hands to a loader.
inline const std::filesystem::path& scratchDir() {
  static const std::filesystem::path dir = [] {
    const char* tmp = std::getenv("TMPDIR");
    std::string pattern = std::string(tmp && *tmp ? tmp : "/tmp") + "/stratagem-fuzz-XXXXXX";
    if (!mkdtemp(pattern.data())) {
      std::perror("mkdtemp");
      std::abort();
    }
    return std::filesystem::path(pattern);
  }();
  return dir;
}

/// Writes `bytes` to `file` (replacing it).
inline void writeFile(const std::filesystem::path& file, std::string_view bytes) {
  std::ofstream out(file, std::ios::binary | std::ios::trunc);
  out.write(bytes.data(), static_cast<std::streamsize>(bytes.size()));
}

/// The fuzz input as text.
inline std::string_view asText(const uint8_t* data, size_t size) {
  return {reinterpret_cast<const char*>(data), size};
}

/// The parts of `text` between occurrences of `separator` (one part when it does not occur).
inline std::vector<std::string_view> splitParts(std::string_view text, std::string_view separator) {
  std::vector<std::string_view> parts;
  for (std::size_t start = 0;;) {
    const std::size_t at = text.find(separator, start);
    if (at == std::string_view::npos) {
      parts.push_back(text.substr(start));
      return parts;
    }
    parts.push_back(text.substr(start, at - start));
    start = at + separator.size();
  }
}

/// Runs `load`: an InputError is the expected answer to bad input and is swallowed; any other
/// exception is a finding, printed with its type and message before abort() so that libFuzzer
/// keeps the input.
template <class Load>
int expectOnlyInputErrors(Load&& load) {
  try {
    load();
  } catch (const InputError&) {
    // expected: bad input refused with file, line, key and value
  } catch (const std::exception& e) {
    std::fprintf(stderr, "FINDING: uncaught %s: %s\n", typeid(e).name(), e.what());
    std::abort();
  } catch (...) {
    std::fprintf(stderr, "FINDING: uncaught exception of unknown type\n");
    std::abort();
  }
  return 0;
}

}  // namespace stratagem::fuzz
