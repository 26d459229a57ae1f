#include "stratagem/core/file_output.h"

#include <fcntl.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstdio>
#include <cstring>
#include <fstream>
#include <string>

#include "stratagem/core/error.h"

namespace stratagem {
namespace {

[[noreturn]] void failWriting(const std::filesystem::path& file, const std::string& why) {
  throw InputError({file.string()}, "cannot write the file: " + why);
}

/// Writes all of `text` to the open descriptor; false (errno set) on failure.
bool writeAll(int fd, std::string_view text) {
  while (!text.empty()) {
    const ssize_t written = ::write(fd, text.data(), text.size());
    if (written < 0) {
      if (errno == EINTR) continue;
      return false;
    }
    text.remove_prefix(static_cast<std::size_t>(written));
  }
  return true;
}

}  // namespace

std::filesystem::path temporaryPathBeside(const std::filesystem::path& file) {
  static std::atomic<unsigned long> counter{0};
  const std::string name = "." + file.filename().string() + ".tmp-" + std::to_string(::getpid()) +
                           "-" + std::to_string(counter++);
  return file.parent_path() / name;
}

void moveIntoPlace(const std::filesystem::path& temporary, const std::filesystem::path& file) {
  if (std::rename(temporary.c_str(), file.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(temporary.c_str());
    failWriting(file, why);
  }
}

void writeFileAtomically(const std::filesystem::path& file, std::string_view text) {
  const std::filesystem::path temporary = temporaryPathBeside(file);
  const int fd = ::open(temporary.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0644);
  if (fd < 0) failWriting(file, std::strerror(errno));
  const bool written = writeAll(fd, text) && ::fsync(fd) == 0;
  const std::string why = written ? "" : std::strerror(errno);
  if (::close(fd) != 0 && written) {
    std::remove(temporary.c_str());
    failWriting(file, std::strerror(errno));
  }
  if (!written) {
    std::remove(temporary.c_str());
    failWriting(file, why);
  }
  moveIntoPlace(temporary, file);
}

AppendOnlyFile::AppendOnlyFile(const std::filesystem::path& file, bool keep) : file_(file) {
  fd_ =
      ::open(file.c_str(), O_WRONLY | O_CREAT | O_APPEND | O_CLOEXEC | (keep ? 0 : O_TRUNC), 0644);
  if (fd_ < 0) throw InputError({file.string()}, "cannot write the run log");
}

AppendOnlyFile::~AppendOnlyFile() { ::close(fd_); }

void AppendOnlyFile::append(std::string_view line) {
  if (::write(fd_, line.data(), line.size()) != static_cast<ssize_t>(line.size())) {
    throw InputError({file_.string()}, "cannot append to the run log");
  }
}

void readAppendedLines(const std::filesystem::path& file, std::string_view what,
                       const std::function<void(const std::string&, const SourceLocation&)>& read) {
  std::ifstream in(file);
  if (!in) throw InputError({file.string()}, "cannot read the " + std::string(what));
  std::string text;
  int number = 0;
  while (std::getline(in, text)) {
    ++number;
    const SourceLocation where{file.string(), number, 0};
    try {
      read(text, where);
    } catch (const InputError&) {
      throw;
    } catch (const std::exception& e) {
      if (in.eof()) break;  // the last line, without its newline: cut short by an interruption
      throw InputError(where, "not a line of the " + std::string(what) + ": " + e.what());
    }
  }
}

}  // namespace stratagem
