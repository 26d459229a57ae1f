#pragma once
/// @file Output files that are never left half-written: every file the project writes goes to a
/// temporary file beside it (same folder, so the rename stays on one file system), flushed to
/// disk, then renamed over the destination (atomic on POSIX). A reader, or a process killed
/// midway, finds the old file or the whole new one, never a part of it.

#include <filesystem>
#include <string_view>

namespace stratagem {

/// Writes `text` to `file` atomically (see the file comment). Throws InputError naming `file`
/// when it cannot be written; the temporary file is removed then.
void writeFileAtomically(const std::filesystem::path& file, std::string_view text);

/// A temporary path beside `file`: in its folder, hidden (".NAME.tmp-PID-N"), unique to this
/// process and call. For writers that are other programs (Graphviz): let them write there, then
/// moveIntoPlace.
std::filesystem::path temporaryPathBeside(const std::filesystem::path& file);

/// Renames `temporary` over `file` (atomic on POSIX). Throws InputError naming `file` when that
/// fails; `temporary` is removed then.
void moveIntoPlace(const std::filesystem::path& temporary, const std::filesystem::path& file);

}  // namespace stratagem
