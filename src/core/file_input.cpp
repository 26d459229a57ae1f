#include "stratagem/core/file_input.h"

#include <fstream>
#include <sstream>

#include "stratagem/core/error.h"

namespace stratagem {

std::string readFileText(const std::filesystem::path& file, std::string_view what,
                         std::uintmax_t max_bytes) {
  std::ifstream in(file, std::ios::binary);
  if (!in) throw InputError({file.string()}, "cannot read the " + std::string(what));
  std::error_code error;
  if (const auto bytes = std::filesystem::file_size(file, error); !error && bytes > max_bytes) {
    throw InputError({file.string()}, std::string(what) + " too large: " + std::to_string(bytes) +
                                          " bytes, at most " + std::to_string(max_bytes) +
                                          " are read");
  }
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

}  // namespace stratagem
