#include "stratagem/core/file_output.h"

#include <gtest/gtest.h>
#include <signal.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <string>
#include <thread>
#include <vector>

#include "stratagem/core/error.h"
#include "temp_dir.h"

namespace stratagem {
namespace {

namespace fs = std::filesystem;

/// The temporary files writeFileAtomically left in `dir`.
int temporaries(const fs::path& dir) {
  int count = 0;
  for (const auto& entry : fs::directory_iterator(dir)) {
    count += entry.path().filename().string().find(".tmp-") != std::string::npos;
  }
  return count;
}

/// Forks a child that writes 400 MB to `file` atomically, kills it once its temporary file
/// holds some of them, and returns after the child is gone.
void killAWriterMidway(const fs::path& file) {
  const pid_t child = fork();
  ASSERT_GE(child, 0);
  if (child == 0) {
    const std::string big(400u << 20, 'x');
    writeFileAtomically(file, big);
    _exit(0);
  }
  bool started = false;
  for (int i = 0; i < 20000 && !started; ++i) {  // at most 20 s
    for (const auto& entry : fs::directory_iterator(file.parent_path())) {
      const std::string name = entry.path().filename().string();
      std::error_code error;
      if (name.find(".tmp-") != std::string::npos && fs::file_size(entry.path(), error) > 0) {
        started = true;
      }
    }
    if (!started) std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  kill(child, SIGKILL);
  int status = 0;
  waitpid(child, &status, 0);
  ASSERT_TRUE(started) << "the writer never began";
  ASSERT_TRUE(WIFSIGNALED(status)) << "the writer finished before it was killed";
}

TEST(FileOutputTest, WritesTheWholeTextAndLeavesNoTemporary) {
  const test::TempDir dir;
  const fs::path file = dir.path() / "out.json";
  writeFileAtomically(file, "first");
  writeFileAtomically(file, "second, longer");
  EXPECT_EQ(test::readFile(file), "second, longer");
  EXPECT_EQ(temporaries(dir.path()), 0);
}

TEST(FileOutputTest, AWriterKilledMidwayLeavesTheOldFile) {
  const test::TempDir dir;
  const fs::path file = dir.path() / "trajectory.json";
  writeFileAtomically(file, "the old trajectory");
  killAWriterMidway(file);
  EXPECT_EQ(test::readFile(file), "the old trajectory");
}

TEST(FileOutputTest, AWriterKilledMidwayLeavesNoFileWhereThereWasNone) {
  const test::TempDir dir;
  const fs::path file = dir.path() / "new.json";
  killAWriterMidway(file);
  EXPECT_FALSE(fs::exists(file));
}

TEST(FileOutputTest, AnUnwritableFolderIsAnInputErrorNamingTheFile) {
  try {
    writeFileAtomically("/nonexistent/folder/out.json", "x");
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("/nonexistent/folder/out.json"), std::string::npos);
  }
}

TEST(FileOutputTest, TemporariesLieBesideTheFileAndDiffer) {
  const fs::path a = temporaryPathBeside("/some/dir/out.svg");
  const fs::path b = temporaryPathBeside("/some/dir/out.svg");
  EXPECT_EQ(a.parent_path(), "/some/dir");
  EXPECT_NE(a, b);
  EXPECT_EQ(a.filename().string().rfind(".out.svg.tmp-", 0), 0u);
}

}  // namespace
}  // namespace stratagem

namespace stratagem {
namespace {

/// Reads `file` as a log of integers, one per line.
std::vector<int> readIntegers(const std::filesystem::path& file) {
  std::vector<int> values;
  readAppendedLines(file, "number log", [&](const std::string& line, const SourceLocation&) {
    std::size_t used = 0;
    const int value = std::stoi(line, &used);
    if (used != line.size()) throw std::invalid_argument("trailing text");
    values.push_back(value);
  });
  return values;
}

TEST(AppendOnlyFileTest, LinesAppendedAreReadBackAndALastLineCutShortIsSkipped) {
  const test::TempDir dir;
  const std::filesystem::path log = dir.path() / "numbers.jsonl";
  {
    AppendOnlyFile file(log, false);
    file.append("1\n");
    file.append("2\n");
  }
  {
    AppendOnlyFile file(log, true);  // kept: appended to
    file.append("3\n");
    file.append("4x");  // a write cut short by a kill: no newline
  }
  EXPECT_EQ(readIntegers(log), (std::vector<int>{1, 2, 3}));
  AppendOnlyFile(log, false).append("5\nbad\n6\n");  // emptied, then a broken middle line
  try {
    readIntegers(log);
    FAIL() << "a broken line that is not the last was read";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 2);
    EXPECT_NE(std::string(e.what()).find("not a line of the number log"), std::string::npos);
  }
  EXPECT_THROW(readIntegers(dir.path() / "none.jsonl"), InputError);
}

}  // namespace
}  // namespace stratagem
