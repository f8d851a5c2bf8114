// The CLI's documented exit codes for bad input (README: 2 bad configuration or study file),
// including the errors CLI11 itself raises before a command runs: a missing config or study
// file, an unknown option, an out-of-range option value. Help and version exit 0.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <string>

namespace {

const std::string kLiq = std::string(LIQ_BINARY_DIR) + "/liq";

int exit_code(const std::string& args) {
  const int status = std::system((kLiq + " " + args + " > /dev/null 2>&1").c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

TEST(ExitCodes, BadInputIsTwo) {
  EXPECT_EQ(exit_code("run /nonexistent/quick.yaml"), 2);
  EXPECT_EQ(exit_code("ensemble /nonexistent/study.yaml"), 2);
  EXPECT_EQ(exit_code("summarize /nonexistent/study.h5"), 2);
  EXPECT_EQ(exit_code("run --no-such-option x.yaml"), 2);
  EXPECT_EQ(exit_code("bench --particles 1"), 2);  // below the range [2, 1e8]
  EXPECT_EQ(exit_code("bench --law no_such_law"), 2);
  EXPECT_EQ(exit_code(""), 2);  // a subcommand is required
}

TEST(ExitCodes, HelpAndVersionAreZero) {
  EXPECT_EQ(exit_code("--help"), 0);
  EXPECT_EQ(exit_code("run --help"), 0);
  EXPECT_EQ(exit_code("--version"), 0);
}

}  // namespace
