// The CLI's documented exit codes for bad input (README: 2 bad configuration or study file),
// including the errors CLI11 itself raises before a command runs: a missing config or study
// file, an unknown option, an out-of-range option value; 3 a replica that failed. Help and
// version exit 0. (4, output that cannot be written, and 6, stopped on request, are tested
// where they happen: integration/restart_test and interruption_test.)
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdio>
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
  const std::string quick = std::string(LIQ_SOURCE_DIR) + "/configs/quick_uncalibrated.yaml";
  const std::string study = std::string(LIQ_SOURCE_DIR) + "/ensembles/quickstart.yaml";
  EXPECT_EQ(exit_code("run " + quick + " --checkpoint-every -1"), 2);
  EXPECT_EQ(exit_code("ensemble " + study + " --wall-time 2x"), 2);  // not a unit of time
  EXPECT_EQ(exit_code("ensemble " + study + " --wall-time -5"), 2);
  EXPECT_EQ(exit_code("ensemble " + study + " --watchdog -1m"), 2);
  EXPECT_EQ(exit_code("ensemble " + study + " --checkpoint-every -0.5"), 2);
}

TEST(ExitCodes, AFailedReplicaIsThree) {
  // dt = 1 s is far above the stable step: the replica fails once its specimen exists.
  const std::string out = std::string(LIQ_BINARY_DIR) + "/test-exit-codes-failed.h5";
  EXPECT_EQ(exit_code("run " + std::string(LIQ_SOURCE_DIR) + "/configs/quick_uncalibrated.yaml --set timestep.dt=1.0 -o " + out +
                      " --set cache_dir=" + std::string(LIQ_BINARY_DIR) + "/test-cache"),
            3);
}

TEST(ExitCodes, AReplicaWhoseInputsChangedSincePlanningIsTwo) {
  // A study's replica process seals its file under the id the plan resolved; a config that now
  // resolves to another id (a file edited mid-study) is refused before anything runs, so no
  // file is stored under the wrong inputs' id. (The ensemble tests pass only while the ids of
  // unchanged inputs agree.)
  const std::string out = std::string(LIQ_BINARY_DIR) + "/test-exit-codes-stale.h5";
  std::remove(out.c_str());
  EXPECT_EQ(exit_code("run " + std::string(LIQ_SOURCE_DIR) + "/configs/quick_uncalibrated.yaml --seal-id 0123456789abcdef -o " +
                      out + " --set cache_dir=" + std::string(LIQ_BINARY_DIR) + "/test-cache"),
            2);
  EXPECT_NE(std::system(("test -e " + out).c_str()), 0) << out << " was written";
}

TEST(ExitCodes, HelpAndVersionAreZero) {
  EXPECT_EQ(exit_code("--help"), 0);
  EXPECT_EQ(exit_code("run --help"), 0);
  EXPECT_EQ(exit_code("--version"), 0);
}

}  // namespace
