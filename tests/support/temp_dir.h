#pragma once
// Scratch files for tests: a temporary directory that removes itself, and reading a file back.

#include <filesystem>
#include <string>

namespace stratagem::test {

/// A fresh empty directory for one test, removed when the object dies.
class TempDir {
 public:
  TempDir();
  ~TempDir();
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  /// The directory.
  const std::filesystem::path& path() const { return path_; }
  /// Writes `text` to NAME inside the directory and returns its path.
  std::filesystem::path write(const std::string& name, const std::string& text) const;

 private:
  std::filesystem::path path_;
};

/// The text of a file.
std::string readFile(const std::filesystem::path& file);

}  // namespace stratagem::test
