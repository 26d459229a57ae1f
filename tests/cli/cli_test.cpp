#include "cli_test.h"

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdio>

namespace stratagem::test {

RunResult runStratagem(const std::string& args) {
  TempDir dir;
  const auto out_file = dir.path() / "out", err_file = dir.path() / "err";
  const std::string command = std::string("'") + STRATAGEM_EXE + "' " + args + " >'" +
                              out_file.string() + "' 2>'" + err_file.string() + "'";
  const int status = std::system(command.c_str());
  RunResult result;
  result.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  result.out = readFile(out_file);
  result.err = readFile(err_file);
  return result;
}

namespace {

TEST(CliTest, HelpAndVersion) {
  const RunResult help = runStratagem("--help");
  EXPECT_EQ(help.exit_code, 0);
  EXPECT_NE(help.out.find("consistent"), std::string::npos);
  EXPECT_NE(help.out.find("dot"), std::string::npos);
  const RunResult version = runStratagem("--version");
  EXPECT_EQ(version.exit_code, 0);
  EXPECT_NE(version.out.find("stratagem "), std::string::npos);
}

TEST(CliTest, EverySubcommandHelpShowsAnExample) {
  for (const char* command : {"consistent", "dot", "robot info", "robot check"}) {
    const RunResult help = runStratagem(std::string(command) + " --help");
    EXPECT_EQ(help.exit_code, 0) << command;
    EXPECT_NE(help.out.find("Example"), std::string::npos) << command << "\n" << help.out;
  }
}

TEST(CliTest, BadArgumentsExitWithTwo) {
  EXPECT_EQ(runStratagem("").exit_code, 2);
  EXPECT_EQ(runStratagem("no-such-command").exit_code, 2);
  EXPECT_EQ(runStratagem("consistent").exit_code, 2);
  EXPECT_EQ(runStratagem("consistent a.yaml --tick -1").exit_code, 2);
  const RunResult missing = runStratagem("consistent /nonexistent/strategy.yaml");
  EXPECT_EQ(missing.exit_code, 2);
  EXPECT_NE(missing.err.find("/nonexistent/strategy.yaml"), std::string::npos) << missing.err;
}

}  // namespace
}  // namespace stratagem::test
