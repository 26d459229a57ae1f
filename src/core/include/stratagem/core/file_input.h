#pragma once
/// @file Reading a whole input file, bounded in size.

#include <cstdint>
#include <filesystem>
#include <string>
#include <string_view>

namespace stratagem {

/// The bytes of `file` (`what` it is, for errors: "trajectory", "mesh of package://..."). Throws
/// InputError naming the file when it cannot be read or is larger than `max_bytes`.
std::string readFileText(const std::filesystem::path& file, std::string_view what,
                         std::uintmax_t max_bytes);

}  // namespace stratagem
