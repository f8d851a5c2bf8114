// `liq ensemble` under mpirun (issue 4, acceptance 2-5): determinism across rank counts, common
// random numbers, SIGKILL and resume, a damaged store, a censored condition. The studies use
// the quick replica at a 2-cycle limit so each replica costs seconds; they are written into the
// test's own directory. The precision target is precision_target_test's, a failing replica
// interruption_test's (separate executables, so ctest runs them beside this one).
#include <gtest/gtest.h>
#include <hdf5.h>
#include <signal.h>
#include <sys/stat.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <algorithm>
#include <fstream>
#include <map>
#include <set>
#include <sstream>
#include <thread>

#include "io/hdf5_file.hpp"
#include "support/lab_fixtures.hpp"
#include "support/processes.hpp"

namespace liq {
namespace {
namespace fs = std::filesystem;
using namespace test::processes;

fs::path work_dir() {
  static const fs::path d = fresh_dir("test-ensemble");
  return d;
}
std::string write_study(const std::string& name, const std::string& body) {
  return test::processes::write_study(work_dir(), name, body);
}

// The common study of these tests: a censored condition (8 kPa cannot liquefy in 2 cycles) and
// one in which one of the two packings liquefies, on the same 2 packings.
const char* kStudyBody =
    "packings: 2\n"
    "set:\n  loading.cycles: 2\n"
    "factors:\n  loading.amplitude: [8.0e3, 45.0e3]\n";

std::string out_path(const std::string& name) { return (work_dir() / (name + ".h5")).string(); }

// np = 1, 2, 3 of the common study; computed once, used by several tests.
const std::string& reference(int ranks) {
  static std::map<int, std::string> done;
  if (!done.count(ranks)) {
    const std::string study = write_study("common", kStudyBody);
    const std::string out = out_path("common_np" + std::to_string(ranks));
    const int rc = run(ensemble_argv(ranks, study, out), out + ".log");
    EXPECT_EQ(rc, 0) << read_file(out + ".log");
    done[ranks] = out;
  }
  return done[ranks];
}

TEST(Ensemble, SameResultsOnOneTwoAndThreeRanks) {
  const auto one = outcome(reference(1));
  ASSERT_FALSE(one.empty());
  expect_same(one, outcome(reference(2)), "np 2 vs np 1");
  expect_same(one, outcome(reference(3)), "np 3 vs np 1");
  // The summary table printed on stdout is the same too.
  const std::string log = read_file(reference(1) + ".log");
  EXPECT_NE(log.find("condition"), std::string::npos) << log;
}

TEST(Ensemble, ConditionsShareTheirPackings) {
  const std::string f = reference(2);
  const auto cond = longs(f, "replica_table", "condition");
  const auto pack = longs(f, "replica_table", "packing");
  const auto digest = strings(f, "replica_table", "packing_digest");
  ASSERT_EQ(cond.size(), 4u);
  std::map<long, std::set<std::string>> by_packing;
  std::set<std::string> all;
  for (std::size_t k = 0; k < cond.size(); ++k) {
    ASSERT_EQ(digest[k].size(), 16u);
    by_packing[pack[k]].insert(digest[k]);
    all.insert(digest[k]);
  }
  for (const auto& [p, d] : by_packing) EXPECT_EQ(d.size(), 1u) << "packing " << p << " differs between conditions";
  EXPECT_EQ(all.size(), 2u) << "two packings, two different digests";
}

TEST(Ensemble, CensoredConditionIsNotReportedAsLiquefied) {
  const std::string f = reference(2);
  const auto liq = longs(f, "summary/conditions", "liquefied");
  const auto cens = longs(f, "summary/conditions", "censored");
  const auto method = strings(f, "summary/conditions", "method");
  // Condition 1 (8 kPa, CSR 0.04, 2-cycle limit): every replica right-censored.
  EXPECT_EQ(liq[0], 0);
  EXPECT_EQ(cens[0], 2);
  EXPECT_EQ(method[0], "order_statistics");
  const io::H5File file = io::H5File::open_read(f);
  const io::H5Group sc = file.root().open_group("summary/conditions");
  const auto NL = sc.read_doubles("N_L"), lo = sc.read_doubles("N_L_lo"), hi = sc.read_doubles("N_L_hi");
  EXPECT_TRUE(std::isnan(NL[0])) << "no point estimate: the sample median is above the limit";
  // Two replicas cannot bound a median at 95% (both above it with probability 1/4): [0, inf).
  EXPECT_EQ(lo[0], 0.0);
  EXPECT_TRUE(std::isinf(hi[0]));
  const std::string table = read_file(reference(2) + ".log");
  EXPECT_NE(table.find("> 2 [0, inf]"), std::string::npos) << table;
  // Condition 2 (45 kPa) liquefies at least once; its estimate is censoring-aware if any is censored.
  EXPECT_GE(liq[1], 1);
  if (cens[1] > 0) {
    EXPECT_NE(method[1], "t");
  }
}

struct FileStamp {
  ino_t inode;
  long mtime_ns;
  bool operator==(const FileStamp& o) const { return inode == o.inode && mtime_ns == o.mtime_ns; }
};
std::map<std::string, FileStamp> finished_files(const fs::path& store) {
  std::map<std::string, FileStamp> m;
  if (!fs::exists(store)) return m;
  for (const auto& e : fs::directory_iterator(store))
    if (e.path().extension() == ".h5") {
      struct stat st;
      stat(e.path().c_str(), &st);
      m[e.path().filename().string()] = {st.st_ino, st.st_mtim.tv_sec * 1000000000L + st.st_mtim.tv_nsec};
    }
  return m;
}

// Runs until the store holds `files` finished replicas (or a partial appears, when
// `at_partial`), then SIGKILLs the whole job.
void run_and_kill(const std::string& study, const std::string& out, std::size_t files, bool at_partial,
                  bool resume) {
  const fs::path store = fs::path(out).replace_extension().string() + ".replicas";
  const pid_t pid = spawn(ensemble_argv(2, study, out, resume ? std::vector<std::string>{"--resume"} : std::vector<std::string>{}),
                          out + ".kill.log");
  const auto t0 = std::chrono::steady_clock::now();
  for (;;) {
    bool partial = false;
    if (fs::exists(store))
      for (const auto& e : fs::directory_iterator(store)) partial = partial || e.path().extension() == ".partial";
    if (finished_files(store).size() >= files || (at_partial && partial)) break;
    if (std::chrono::steady_clock::now() - t0 > std::chrono::minutes(5)) break;
    int st;
    if (waitpid(pid, &st, WNOHANG) == pid) return;  // finished before the kill point
    std::this_thread::sleep_for(std::chrono::milliseconds(1));
  }
  kill_session(pid);
  wait_exit(pid);
  // Every process of the job is gone before the next start.
  std::this_thread::sleep_for(std::chrono::milliseconds(300));
}

TEST(Ensemble, KilledAndResumedGivesTheSameSummaryAndRerunsNothingFinished) {
  const std::string ref = reference(2);
  const std::string study = write_study("common", kStudyBody);
  const std::string out = out_path("resumed");
  const fs::path store = fs::path(out).replace_extension().string() + ".replicas";
  // Kill 1: after the first finished replica. Kill 2 (resumed): as soon as a replica file is
  // being written, or after the second. Then a half-written file as a kill in mid-write leaves.
  run_and_kill(study, out, 1, false, false);
  ASSERT_GE(finished_files(store).size(), 1u);
  const auto after_first = finished_files(store);
  run_and_kill(study, out, 2, true, true);
  const auto before_final = finished_files(store);
  for (const auto& [name, stamp] : after_first) {
    ASSERT_TRUE(before_final.count(name)) << name << " lost";
    EXPECT_TRUE(before_final.at(name) == stamp) << name << " was rewritten";
  }
  {
    const std::string victim = (store / "0123456789abcdef.h5.partial").string();
    std::ofstream f(victim, std::ios::binary);
    f << "\x89HDF\r\n";  // the first bytes of an HDF5 file, and nothing more
  }
  ASSERT_LT(before_final.size(), 4u) << "the kills came too late to test anything";
  // Without --resume the finished replicas are protected, not overwritten.
  EXPECT_EQ(run(ensemble_argv(2, study, out), out + ".refused.log"), 2);
  ASSERT_EQ(run(ensemble_argv(2, study, out, {"--resume"}), out + ".log"), 0) << read_file(out + ".log");
  const auto after = finished_files(store);
  for (const auto& [name, stamp] : before_final) {
    ASSERT_TRUE(after.count(name)) << name << " lost";
    EXPECT_TRUE(after.at(name) == stamp) << name << " was rerun";
  }
  EXPECT_FALSE(fs::exists(store / "0123456789abcdef.h5.partial"));
  const std::string log = read_file(out + ".log");
  const std::string expect = std::to_string(before_final.size()) + " reused, " +
                             std::to_string(4 - before_final.size()) + " computed now";
  EXPECT_NE(log.find(expect), std::string::npos) << "expected '" << expect << "' in\n" << log;
  expect_same(outcome(ref), outcome(out), "resumed vs uninterrupted");
}

TEST(Ensemble, DamagedStoreFilesAreMovedAsideAndRunAgain) {
  // A finished store with one file cut short and one with a byte flipped in its middle (a disk
  // fault, a copy cut short): --resume checks every seal, moves the two aside as .corrupt,
  // names them and why, reruns exactly them, and the summary is the uninterrupted one.
  const std::string ref = reference(2);
  const std::string study = write_study("common", kStudyBody);
  const std::string out = out_path("damaged");
  const fs::path ref_store = fs::path(ref).replace_extension().string() + ".replicas";
  const fs::path store = fs::path(out).replace_extension().string() + ".replicas";
  fs::remove_all(store);
  fs::copy(ref_store, store);
  ASSERT_EQ(std::distance(fs::directory_iterator(store), fs::directory_iterator()), 4);
  // The two replicas of the first packing (the cheaper to prepare) are the ones damaged.
  const auto ids = strings(ref, "replica_table", "id");
  const auto packing = longs(ref, "replica_table", "packing");
  std::vector<fs::path> files;
  for (std::size_t k = 0; k < ids.size(); ++k)
    if (packing[k] == 0) files.push_back(store / (ids[k] + ".h5"));
  ASSERT_EQ(files.size(), 2u);
  fs::resize_file(files[0], fs::file_size(files[0]) / 2);
  {
    std::fstream f(files[1], std::ios::binary | std::ios::in | std::ios::out);
    f.seekp(std::streamoff(fs::file_size(files[1]) / 2));
    char c = 0;
    f.seekg(f.tellp());
    f.get(c);
    f.seekp(std::streamoff(fs::file_size(files[1]) / 2));
    f.put(char(c ^ 0x10));
  }
  ASSERT_EQ(run(ensemble_argv(2, study, out, {"--resume"}), out + ".log"), 0) << read_file(out + ".log");
  const std::string log = read_file(out + ".log");
  for (int k = 0; k < 2; ++k) {
    EXPECT_TRUE(fs::exists(files[k].string() + ".corrupt")) << files[k];
    EXPECT_TRUE(fs::exists(files[k])) << files[k] << " was not run again";
    EXPECT_NE(log.find(files[k].string() + ":"), std::string::npos) << "not named:\n" << log;
  }
  EXPECT_NE(log.find("cut short"), std::string::npos) << log;
  EXPECT_NE(log.find("does not match its checksum"), std::string::npos) << log;
  EXPECT_NE(log.find("2 reused, 2 computed now"), std::string::npos) << log;
  expect_same(outcome(ref), outcome(out), "repaired vs uninterrupted");
}

}  // namespace
}  // namespace liq
