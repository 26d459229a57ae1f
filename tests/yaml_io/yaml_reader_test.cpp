#include "stratagem/yaml_io/yaml_reader.h"

#include <gtest/gtest.h>

#include <fstream>

#include "temp_dir.h"

namespace stratagem::yaml_io {
namespace {

/// Writes `text` to a temporary file and parses it.
Document parse(const std::string& name, const std::string& text) {
  const auto file = std::filesystem::temp_directory_path() / name;
  std::ofstream(file) << text;
  return parseFile(file, "test file");
}

/// The InputError that `call` throws.
template <class Call>
InputError errorOf(Call call) {
  try {
    call();
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError thrown";
  return InputError({}, "none");
}

TEST(YamlReaderTest, ReadsTypedValuesWithTheirLocations) {
  const Document doc =
      parse("yr_ok.yaml",
            "name: arm\nlimit: .inf\ncount: 7\nflag: true\n"
            "pose: {xyz: [1, 2, 3], rpy_deg: [0, 90, 0]}\nwindow: [[0, 1], [2, 3]]\n"
            "file: sub/x.yaml\n");
  const MapReader map(Field::root(doc),
                      {"name", "limit", "count", "flag", "pose", "window", "file"});
  EXPECT_EQ(readString(map.required("name")), "arm");
  EXPECT_TRUE(std::isinf(readNumber(map.required("limit"))));
  EXPECT_EQ(readInteger(map.required("count"), 0, 10), 7);
  EXPECT_TRUE(readBool(map.required("flag")));
  EXPECT_DOUBLE_EQ(readPose(map.required("pose")).rpy_deg.y(), 90.0);
  EXPECT_EQ(readIntervals(map.required("window")), (TimeUnion{{0, 1}, {2, 3}}));
  EXPECT_EQ(readPath(map.required("file")), doc.folder / "sub/x.yaml");
  EXPECT_EQ(map.required("count").where().line, 3);
  EXPECT_EQ(map.required("count").where().column, 8);
  EXPECT_EQ(map.find("missing"), nullptr);
}

TEST(YamlReaderTest, RefusesUnknownDuplicateAndMissingKeys) {
  const Document doc = parse("yr_keys.yaml", "a: 1\nb: 2\na: 3\n");
  const InputError unknown = errorOf([&] { MapReader(Field::root(doc), {"a"}); });
  EXPECT_EQ(unknown.key(), "b");
  EXPECT_EQ(unknown.where().line, 2);
  const InputError duplicate = errorOf([&] { MapReader(Field::root(doc), {"a", "b"}); });
  EXPECT_EQ(duplicate.problem(), "duplicate key");
  EXPECT_EQ(duplicate.where().line, 3);
  const Document small = parse("yr_small.yaml", "a: 1\n");
  const InputError missing = errorOf([&] {
    MapReader(Field::root(small), {"a", "c"}).required("c");
  });
  EXPECT_EQ(missing.key(), "c");
}

TEST(YamlReaderTest, RefusesWrongTypes) {
  const Document doc = parse("yr_types.yaml", "n: '3'\nm: [1, 2]\nk: 11\nb: maybe\np: [1, 2]\n");
  const MapReader map(Field::root(doc), {"n", "m", "k", "b", "p"});
  EXPECT_EQ(errorOf([&] { readNumber(map.required("n")); }).problem(), "expected a number");
  EXPECT_EQ(errorOf([&] { readString(map.required("m")); }).problem(), "expected a string");
  EXPECT_EQ(errorOf([&] { readInteger(map.required("k"), 0, 10); }).value(), "11");
  EXPECT_EQ(errorOf([&] { readBool(map.required("b")); }).problem(), "expected true or false");
  EXPECT_EQ(errorOf([&] { readVector3(map.required("p")); }).value(), "[1, 2]");
}

TEST(YamlReaderTest, RefusesEmptyFilesAndSyntaxErrors) {
  EXPECT_EQ(errorOf([] { parse("yr_empty.yaml", ""); }).problem(), "empty test file");
  const InputError syntax = errorOf([] { parse("yr_syntax.yaml", "a: [1, 2\nb: 3\n"); });
  EXPECT_NE(syntax.problem().find("YAML syntax error"), std::string::npos);
  EXPECT_GT(syntax.where().line, 0);
  EXPECT_NE(errorOf([] { parseFile("/nonexistent.yaml", "test file"); }).problem().find("cannot"),
            std::string::npos);
}

// ---- hostile input (fuzzing, bounded work) ------------------------------------------------

/// The InputError that parsing `file` throws.
InputError parseError(const std::filesystem::path& file) {
  try {
    parseFile(file, "test file");
  } catch (const InputError& e) {
    return e;
  }
  ADD_FAILURE() << "no InputError for " << file;
  return InputError({}, "none");
}

TEST(YamlReaderTest, RefusesAnAliasBombBeforeAnyReaderWalksIt) {
  const auto file =
      std::filesystem::path(STRATAGEM_SOURCE_DIR) / "tests/data/fuzz/scene/alias_bomb.yaml";
  const InputError e = parseError(file);
  EXPECT_EQ(e.where().file, file.string());
  EXPECT_GT(e.where().line, 0);
  EXPECT_NE(e.problem().find("at most 1000000 YAML nodes, aliases (*name) expanded"),
            std::string::npos)
      << e.what();
}

TEST(YamlReaderTest, AcceptsAliasesThatStayWithinTheLimit) {
  const test::TempDir dir;
  const Document doc =
      parseFile(dir.write("ok.yaml", "a: &a [1, 2, 3]\nb: *a\nc: [*a, *a]\n"), "test file");
  EXPECT_EQ(doc.root["c"][1][2].as<int>(), 3);
}

TEST(YamlReaderTest, RefusesAFileLargerThanTheLimitBeforeReadingIt) {
  const test::TempDir dir;
  const auto file = dir.write("huge.yaml", "a: 1\n");
  std::filesystem::resize_file(file, kMaxYamlBytes + 1);  // sparse: nothing is written
  const InputError e = parseError(file);
  EXPECT_EQ(e.where().file, file.string());
  EXPECT_NE(e.problem().find("at most 67108864 (64 MiB) are read"), std::string::npos) << e.what();
}

TEST(YamlReaderTest, RefusesAPoseBeyondTheWorkspaceBound) {
  const test::TempDir dir;
  const Document doc = parseFile(dir.write("pose.yaml",
                                           "p: {xyz: [0, 1e308, 0]}\nq: {rpy_deg: [0, 0, 361]}\n"
                                           "r: {xyz: [-1000, 1000, 0], rpy_deg: [-360, 360, 0]}\n"),
                                 "test file");
  const MapReader map(Field::root(doc), {"p", "q", "r"});
  try {
    readPose(map.required("p"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.where().line, 1);
    EXPECT_EQ(e.where().column, 14);
    EXPECT_EQ(e.key(), "xyz");
    EXPECT_EQ(e.value(), "1e308");
    EXPECT_NE(e.problem().find("workspace bound (at most 1000 m"), std::string::npos);
  }
  try {
    readPose(map.required("q"));
    FAIL() << "no error";
  } catch (const InputError& e) {
    EXPECT_EQ(e.key(), "rpy_deg");
    EXPECT_EQ(e.value(), "361");
    EXPECT_NE(e.problem().find("outside [-360, 360] degrees"), std::string::npos);
  }
  EXPECT_EQ(readPose(map.required("r")).xyz.x(), -1000);
}

}  // namespace
}  // namespace stratagem::yaml_io
