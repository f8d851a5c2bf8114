// A study under the faults of a cluster (issue 13, acceptance 2-4): stopped by its wall time
// and by SIGUSR1 (Slurm's warning before the limit), each time resumed; a replica that fails
// with a reason (an unstable time step); replicas that segfault, abort and hang (a test-only
// effect compiled into liq_faults, support/fault_effect.cpp); one whose fault went away, run
// again by --retry-failed; a disk that is full when the replicas are stored. After each the
// study completes with the uninterrupted summary, or fails with a clear message and loses
// nothing. The study: the quick replica at sigma_d 25 kPa on 1 packing, 2-cycle limit (which
// rank runs what is the ensemble test's; here each case costs about one replica). Its
// uninterrupted reference is the disk-full case's resume: the first run stored nothing and left
// no checkpoint, so the resume computes the replica from the start.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <functional>
#include <thread>

#include "io/hdf5_file.hpp"
#include "support/lab_fixtures.hpp"
#include "support/processes.hpp"

namespace liq {
namespace {
namespace fs = std::filesystem;
using namespace test::processes;

fs::path work_dir() {
  static const fs::path d = fresh_dir("test-interruption");
  return d;
}
// Study seed 3: its first packing prepares in 161k steps (seeds 1-6: 161k-395k), ~6 s a replica.
std::string write_study(const std::string& name, const std::string& body) {
  return test::processes::write_study(work_dir(), name, body, 3);
}

// The single-friction preparation: its packing lasts the 2 cycles (the descent's liquefies
// within 0.3 cycle, before the first checkpoint the SIGUSR1 case waits for).
const char* kStudy =
    "packings: 1\nset:\n  loading.cycles: 2\n  specimen.preparation: friction\nfactors:\n  loading.amplitude: [25.0e3]\n";

std::string out_path(const std::string& name) { return (work_dir() / (name + ".h5")).string(); }
fs::path store_of(const std::string& out) { return fs::path(out).replace_extension().string() + ".replicas"; }

long count(const fs::path& dir, const std::string& ending) {
  long n = 0;
  if (fs::exists(dir))
    for (const auto& e : fs::directory_iterator(dir)) {
      const std::string s = e.path().string();
      n += s.size() >= ending.size() && s.compare(s.size() - ending.size(), ending.size(), ending) == 0;
    }
  return n;
}

// A full disk when the replicas are stored: every process's first durable write fails (the
// replicas' files, then the study file). The study fails with the file and the reason, stores
// nothing, and the resume completes: the uninterrupted reference of the tests below.
struct DiskFull {
  int rc = -1;
  std::string log;
  long stored = -1;
  std::map<std::string, std::string> resumed;
};
const DiskFull& disk_full() {
  static const DiskFull d = [] {
    DiskFull r;
    const std::string study = write_study("small", kStudy), out = out_path("diskfull");
    setenv("LIQ_FAIL_WRITE", "1:ENOSPC", 1);
    r.rc = run(ensemble_argv(2, study, out), out + ".1.log");
    unsetenv("LIQ_FAIL_WRITE");
    r.log = read_file(out + ".1.log");
    r.stored = count(store_of(out), ".h5");
    EXPECT_EQ(run(ensemble_argv(2, study, out, {"--resume"}), out + ".2.log"), 0) << read_file(out + ".2.log");
    EXPECT_NE(read_file(out + ".2.log").find("0 reused, 1 computed now"), std::string::npos)
        << read_file(out + ".2.log");
    r.resumed = outcome(out);
    return r;
  }();
  return d;
}
const std::map<std::string, std::string>& reference() { return disk_full().resumed; }

TEST(Interruption, ADiskFullWhenStoringFailsClearlyAndTheResumeCompletes) {
  const DiskFull& d = disk_full();
  const std::string out = out_path("diskfull");
  EXPECT_EQ(d.rc, 4) << d.log;
  EXPECT_NE(d.log.find("cannot store its result in " + store_of(out).string() + "/"), std::string::npos) << d.log;
  EXPECT_NE(d.log.find("No space left on device"), std::string::npos) << d.log;
  EXPECT_NE(d.log.find("cannot write " + out), std::string::npos) << d.log;
  EXPECT_EQ(d.stored, 0);
  ASSERT_GT(d.resumed.size(), 10u);
}

TEST(Interruption, WallTimeAndSigusr1StopCleanlyAndResumeGivesTheUninterruptedSummary) {
  const auto& ref = reference();
  const std::string study = write_study("small", kStudy), out = out_path("stopped");
  // The wall time ends the first run during preparation (a replica takes seconds).
  ASSERT_EQ(run(ensemble_argv(2, study, out, {"--wall-time", "1s", "--checkpoint-every", "0.5"}), out + ".1.log"), 6)
      << read_file(out + ".1.log");
  std::string log = read_file(out + ".1.log");
  EXPECT_NE(log.find("stopped by the wall-time limit"), std::string::npos) << log;
  EXPECT_NE(log.find("run the same command with --resume"), std::string::npos) << log;
  EXPECT_FALSE(fs::exists(out)) << "an unfinished study writes no study file";

  // Resumed; SIGUSR1 once a replica has written a checkpoint: it reaches mpirun, which passes it
  // to the ranks, which pass a SIGTERM to their replicas' processes.
  const auto spawned = fs::file_time_type::clock::now();
  const pid_t pid = spawn(ensemble_argv(2, study, out, {"--resume", "--checkpoint-every", "0.5"}), out + ".2.log");
  auto fresh_checkpoints = [&] {  // written by this run
    long n = 0;
    for (const auto& e : fs::directory_iterator(store_of(out)))
      n += e.path().extension() == ".checkpoint" && fs::last_write_time(e.path()) > spawned;
    return n;
  };
  wait_for(pid, [&] { return fs::exists(store_of(out)) && fresh_checkpoints() > 0; }, "a checkpoint");
  kill(pid, SIGUSR1);
  ASSERT_EQ(wait_exit(pid), 6) << read_file(out + ".2.log");
  log = read_file(out + ".2.log");
  EXPECT_NE(log.find("stopped by SIGUSR1"), std::string::npos) << log;
  EXPECT_GE(fresh_checkpoints(), 1) << "the running replicas checkpointed";

  ASSERT_EQ(run(ensemble_argv(2, study, out, {"--resume", "--checkpoint-every", "0.5"}), out + ".3.log"), 0)
      << read_file(out + ".3.log");
  EXPECT_EQ(count(store_of(out), ".checkpoint"), 0) << "finished replicas leave no checkpoint";
  expect_same(ref, outcome(out), "stopped twice and resumed vs uninterrupted");
}

TEST(Interruption, CrashingAndHangingReplicasFailWithTheirSignalAndTheStudyCompletes) {
  const std::string study = write_study(
      "faults", "packings: 1\nset:\n  loading.cycles: 1\nfactors:\n  material.effects: ["
                "\"[{effect: fault, kind: 11}]\", \"[{effect: fault, kind: 6}]\", \"[{effect: fault, kind: 0}]\"]\n");
  const std::string out = out_path("faults");
  ASSERT_EQ(run(ensemble_argv(2, study, out, {"--watchdog", "8s"}, "liq_faults"), out + ".log"), 0)
      << read_file(out + ".log");
  const auto status = strings(out, "replica_table", "status");
  const auto reason = strings(out, "replica_table", "reason");
  ASSERT_EQ(status.size(), 3u);
  for (const auto& s : status) EXPECT_EQ(s, "failed");
  EXPECT_NE(reason[0].find("crashed: signal 11 (Segmentation fault)"), std::string::npos) << reason[0];
  EXPECT_NE(reason[1].find("crashed: signal 6 (Aborted)"), std::string::npos) << reason[1];
  EXPECT_NE(reason[2].find("hung: no sign of progress for 8 s"), std::string::npos) << reason[2];
  EXPECT_NE(reason[0].find(".h5.log"), std::string::npos) << "names the replica's log: " << reason[0];
  EXPECT_NE(read_file(out + ".log").find("3 failed"), std::string::npos) << "the study completed";
}

TEST(Interruption, FailingReplicaIsRecordedAndTheStudyCompletes) {
  // dt = 1 s is far above the stable step: known only once the specimen exists, so the
  // replica fails at run time with its reason; the other condition runs normally.
  const std::string study = write_study(
      "failing", "packings: 1\nset:\n  loading.cycles: 1\nfactors:\n  timestep.dt: [0.0, 1.0]\n");
  const std::string out = out_path("failing");
  ASSERT_EQ(run(ensemble_argv(2, study, out), out + ".log"), 0) << read_file(out + ".log");
  const auto status = strings(out, "replica_table", "status");
  const auto reason = strings(out, "replica_table", "reason");
  ASSERT_EQ(status.size(), 2u);
  EXPECT_EQ(status[0], "ok");
  EXPECT_EQ(status[1], "failed");
  EXPECT_NE(reason[1].find("stable step"), std::string::npos) << reason[1];
  EXPECT_EQ(longs(out, "summary/conditions", "failed")[1], 1);
  EXPECT_EQ(longs(out, "summary/conditions", "censored")[1], 0) << "failed is not censored";
}


TEST(Interruption, RetryFailedRunsTheFailedReplicasAgain) {
  // A segfault that goes away (LIQ_FAULT_OFF): --resume keeps the failed replica, --resume
  // --retry-failed runs it again, and it finishes.
  const std::string study = write_study(
      "retry", "packings: 1\nset:\n  loading.cycles: 1\n  material.effects: \"[{effect: fault, kind: 11}]\"\n");
  const std::string out = out_path("retry");
  ASSERT_EQ(run(ensemble_argv(1, study, out, {}, "liq_faults"), out + ".1.log"), 0) << read_file(out + ".1.log");
  EXPECT_EQ(strings(out, "replica_table", "status")[0], "failed");
  setenv("LIQ_FAULT_OFF", "1", 1);
  ASSERT_EQ(run(ensemble_argv(1, study, out, {"--resume"}, "liq_faults"), out + ".2.log"), 0);
  EXPECT_NE(read_file(out + ".2.log").find("1 reused, 0 computed now, 1 failed"), std::string::npos)
      << read_file(out + ".2.log");
  ASSERT_EQ(run(ensemble_argv(1, study, out, {"--resume", "--retry-failed"}, "liq_faults"), out + ".3.log"), 0);
  unsetenv("LIQ_FAULT_OFF");
  EXPECT_NE(read_file(out + ".3.log").find("0 reused, 1 computed now, 0 failed"), std::string::npos)
      << read_file(out + ".3.log");
  EXPECT_EQ(strings(out, "replica_table", "status")[0], "ok");
}

}  // namespace
}  // namespace liq
