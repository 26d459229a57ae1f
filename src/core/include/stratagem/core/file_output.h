#pragma once
/// @file Output files that are never left half-written: every file the project writes goes to a
/// temporary file beside it (same folder, so the rename stays on one file system), flushed to
/// disk, then renamed over the destination (atomic on POSIX). A reader, or a process killed
/// midway, finds the old file or the whole new one, never a part of it.

#include <filesystem>
#include <functional>
#include <string>
#include <string_view>

#include "stratagem/core/error.h"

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

/// A log that only grows: each line appended in one write (O_APPEND), so a process killed midway
/// cuts at most the line being written (bench's run log).
class AppendOnlyFile {
 public:
  /// Opens `file`, emptied unless `keep`; InputError naming it when it cannot be opened.
  AppendOnlyFile(const std::filesystem::path& file, bool keep);
  ~AppendOnlyFile();
  AppendOnlyFile(const AppendOnlyFile&) = delete;
  AppendOnlyFile& operator=(const AppendOnlyFile&) = delete;
  /// Appends `line` (with its newline) in one write; InputError when that fails.
  void append(std::string_view line);

 private:
  std::filesystem::path file_;
  int fd_ = -1;
};

/// Reads the lines an AppendOnlyFile wrote, calling `read(line, where)` for each (where: the file
/// and 1-based line). An exception other than InputError from `read` on the last line, when that
/// line has no newline, means a line the writer's end cut short: it is skipped. Any other such
/// exception becomes an InputError at the line ("not a line of the WHAT: ..."). InputError when
/// the file cannot be read. `what` names the log ("run log").
void readAppendedLines(const std::filesystem::path& file, std::string_view what,
                       const std::function<void(const std::string&, const SourceLocation&)>& read);

}  // namespace stratagem
