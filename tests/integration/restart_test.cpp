// Checkpoint and restart of one replica through `liq run` (issue 13, acceptance 1 and the
// replica faults of item 5). The quick replica at sigma_d 25 kPa liquefies at cycle 7 (~1 s per
// cycle here). A run stopped in any of these ways and resumed must give the result line and
// every record of the run never stopped, bit for bit: SIGKILL right after the checkpoint of
// cycle 1 and again after that of cycle 5; a checkpoint that cannot be written (a full disk:
// the run goes on); SIGTERM in mid-cycle; a checkpoint cut short (moved aside, the replica
// starts again); a result that cannot be written (exit 4, the checkpoint kept for --resume).
// Write faults come from the durable-file layer's test hook (LIQ_FAIL_WRITE, io/durable_file.hpp).
#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <functional>
#include <filesystem>
#include <thread>

#include "io/hdf5_file.hpp"
#include "support/lab_fixtures.hpp"
#include "support/processes.hpp"

namespace liq {
namespace {
namespace fs = std::filesystem;
using namespace test::processes;

fs::path work_dir() {
  static const fs::path d = [] {
    fs::path p = fs::path(LIQ_BINARY_DIR) / "test-restart";
    fs::remove_all(p);
    fs::create_directories(p);
    return p;
  }();
  return d;
}

std::vector<std::string> liq_run(const std::string& out, std::vector<std::string> extra) {
  std::vector<std::string> argv = {std::string(LIQ_BINARY_DIR) + "/liq", "run", test::config_path("quick.yaml"),
                                   "-o", out, "--set", "loading.amplitude=25e3", "--set",
                                   "cache_dir=" + test::test_cache_dir()};
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

std::string last_line(const std::string& text) {
  const auto end = text.find_last_not_of('\n');
  if (end == std::string::npos) return "";
  const auto start = text.rfind('\n', end);
  return text.substr(start == std::string::npos ? 0 : start + 1, end - (start == std::string::npos ? 0 : start + 1) + 1);
}

struct Finished {
  std::string line;                           // the result line
  std::map<std::string, std::string> records; // every series and extrema dataset, as bytes
};

Finished finished(const std::string& out, const std::string& log) {
  return {last_line(read_file(log)), datasets(out, {"/series", "/extrema"})};
}

// The run never stopped, without checkpoints: today's results.
const Finished& reference() {
  static const Finished r = [] {
    const std::string out = (work_dir() / "reference.h5").string();
    EXPECT_EQ(run(liq_run(out, {"-q"}), out + ".log"), 0) << read_file(out + ".log");
    return finished(out, out + ".log");
  }();
  return r;
}

void expect_same_as_reference(const Finished& f, const std::string& what) {
  const Finished& ref = reference();
  ASSERT_NE(ref.line.find("N_L=7.00"), std::string::npos) << ref.line;
  EXPECT_EQ(f.line, ref.line) << what;
  ASSERT_EQ(f.records.size(), ref.records.size()) << what;
  ASSERT_GT(ref.records.size(), 50u);
  for (const auto& [k, v] : ref.records) {
    const auto it = f.records.find(k);
    ASSERT_NE(it, f.records.end()) << what << ": " << k;
    EXPECT_TRUE(it->second == v) << what << ": " << k << " differs";
  }
}

void wait_for(const std::function<bool()>& ready, const std::string& what) {
  const auto t0 = std::chrono::steady_clock::now();
  while (!ready()) {
    ASSERT_LT(std::chrono::steady_clock::now() - t0, std::chrono::minutes(5)) << "waiting for " << what;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

double checkpoint_cycle(const std::string& path) {
  return io::H5File::open_read(path).root().attr_double("cycle");
}

TEST(Restart, KilledAfterTheCheckpointsOfCycleOneAndFiveGivesTheSameBits) {
  const std::string out = (work_dir() / "killed.h5").string(), ckpt = out + ".checkpoint";
  // Killed right after the checkpoint of cycle 1 appears (it is renamed into place whole).
  const pid_t first = spawn(liq_run(out, {"-q", "--checkpoint-every", "1"}), out + ".1.log");
  wait_for([&] { return fs::exists(ckpt); }, ckpt);
  kill(first, SIGKILL);
  EXPECT_EQ(wait_exit(first), 128 + SIGKILL);
  // Taken at the first step past cycle 1.
  EXPECT_GE(checkpoint_cycle(ckpt), 1.0);
  EXPECT_LT(checkpoint_cycle(ckpt), 1.001);
  // Resumed, and killed again right after the checkpoint of cycle 5.
  const pid_t second = spawn(liq_run(out, {"--checkpoint-every", "1", "--resume"}), out + ".2.log");
  wait_for([&] { return fs::exists(ckpt) && checkpoint_cycle(ckpt) >= 5.0; }, "the checkpoint of cycle 5");
  kill(second, SIGKILL);
  wait_exit(second);
  EXPECT_NE(read_file(out + ".2.log").find("resumed from checkpoint " + ckpt + " at cycle 1.000"), std::string::npos)
      << read_file(out + ".2.log");
  // Resumed again with the disk full at its first write, the checkpoint of cycle 6: a warning,
  // and the run goes on.
  setenv("LIQ_FAIL_WRITE", "1:ENOSPC", 1);
  const int rc = run(liq_run(out, {"--checkpoint-every", "1", "--resume"}), out + ".3.log");
  unsetenv("LIQ_FAIL_WRITE");
  const std::string log = read_file(out + ".3.log");
  ASSERT_EQ(rc, 0) << log;
  EXPECT_NE(log.find("at cycle 5.000"), std::string::npos) << log;
  EXPECT_NE(log.find("warning: the checkpoint at cycle 6.000 could not be written (" + ckpt +
                     ": cannot write: No space left on device"),
            std::string::npos)
      << log;
  expect_same_as_reference(finished(out, out + ".3.log"), "killed at cycles 1 and 5, resumed");
  EXPECT_FALSE(fs::exists(ckpt)) << "a finished replica's checkpoint is removed";
}

TEST(Restart, SigtermInMidCycleCheckpointsAndResumesToTheSameBitsPastAResultThatCannotBeWritten) {
  const std::string out = (work_dir() / "sigterm.h5").string(), ckpt = out + ".checkpoint";
  const pid_t pid = spawn(liq_run(out, {}), out + ".1.log");  // no periodic checkpoints
  // The time-scaling line comes just before loading; 3.5 s later the loading is in cycle 2-5
  // (~1 s per cycle, slower when the machine is busy), short of liquefaction at 7.
  wait_for([&] { return read_file(out + ".1.log").find("steps/cycle") != std::string::npos; }, "loading");
  std::this_thread::sleep_for(std::chrono::milliseconds(3500));
  kill(pid, SIGTERM);
  ASSERT_EQ(wait_exit(pid), 6) << read_file(out + ".1.log");
  EXPECT_NE(read_file(out + ".1.log").find("stopped by SIGTERM"), std::string::npos) << read_file(out + ".1.log");
  EXPECT_NE(read_file(out + ".1.log").find("run the same command with --resume"), std::string::npos);
  ASSERT_TRUE(fs::exists(ckpt));
  EXPECT_FALSE(fs::exists(out)) << "an interrupted replica writes no result";
  const double at = checkpoint_cycle(ckpt);
  EXPECT_GT(at, 0.0);
  EXPECT_LT(at, 7.0);
  EXPECT_NE(at, std::floor(at)) << "mid-cycle";

  // The checkpoint cut short (a copy cut short, a disk that lost its tail): moved aside, the
  // replica starts from the beginning (stopped once that is seen; the whole rerun is a plain run).
  fs::copy_file(ckpt, ckpt + ".kept");
  fs::resize_file(ckpt, fs::file_size(ckpt) / 2);
  const pid_t again = spawn(liq_run(out, {"--resume"}), out + ".2.log");
  wait_for([&] { return read_file(out + ".2.log").find("starts from the beginning") != std::string::npos; },
           "the damaged checkpoint's line");
  kill(again, SIGKILL);
  wait_exit(again);
  EXPECT_NE(read_file(out + ".2.log").find("checkpoint " + ckpt + " is damaged (cut short"), std::string::npos)
      << read_file(out + ".2.log");
  EXPECT_TRUE(fs::exists(ckpt + ".corrupt"));
  fs::rename(ckpt + ".kept", ckpt);

  // Resumed, with the result's write failing (a device error): exit 4 naming the file, and
  // the checkpoint is kept, so nothing is lost.
  setenv("LIQ_FAIL_WRITE", "1:EIO", 1);
  const int rc = run(liq_run(out, {"--resume"}), out + ".3.log");
  unsetenv("LIQ_FAIL_WRITE");
  EXPECT_EQ(rc, 4) << read_file(out + ".3.log");
  EXPECT_NE(read_file(out + ".3.log").find("cannot write " + out + ": " + out + ": cannot write: Input/output error"),
            std::string::npos)
      << read_file(out + ".3.log");
  ASSERT_TRUE(fs::exists(ckpt));
  EXPECT_FALSE(fs::exists(out));
  ASSERT_EQ(run(liq_run(out, {"--resume"}), out + ".4.log"), 0) << read_file(out + ".4.log");
  EXPECT_NE(read_file(out + ".4.log").find("resumed from checkpoint"), std::string::npos);
  expect_same_as_reference(finished(out, out + ".4.log"), "SIGTERM at cycle " + std::to_string(at));
}

}  // namespace
}  // namespace liq
