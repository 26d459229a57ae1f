// Whole input files read with a size bound: the bytes as they are, and a missing or too large
// file refused naming it.
#include "stratagem/core/file_input.h"

#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include "stratagem/core/error.h"
#include "temp_dir.h"

namespace stratagem {
namespace {

using ::testing::HasSubstr;

TEST(FileInputTest, ReadsTheBytesAsTheyAre) {
  const test::TempDir dir;
  const std::string bytes("a\0b\r\nc", 6);
  EXPECT_EQ(readFileText(dir.write("x.bin", bytes), "mesh", 100), bytes);
}

TEST(FileInputTest, RefusesAMissingOrTooLargeFileNamingIt) {
  const test::TempDir dir;
  try {
    readFileText(dir.path() / "none.json", "trajectory file", 100);
    FAIL() << "a missing file was read";
  } catch (const InputError& e) {
    EXPECT_THAT(e.where().file, HasSubstr("none.json"));
    EXPECT_THAT(e.problem(), HasSubstr("cannot read the trajectory file"));
  }
  try {
    readFileText(dir.write("big.json", std::string(101, 'x')), "trajectory file", 100);
    FAIL() << "a file over the bound was read";
  } catch (const InputError& e) {
    EXPECT_THAT(e.problem(), HasSubstr("too large: 101 bytes, at most 100"));
  }
}

}  // namespace
}  // namespace stratagem
