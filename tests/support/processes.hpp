#pragma once
// Running the built commands from a test: children in their own session (so a whole mpirun job
// can be killed at once, as a node losing power would), their exit codes, a file's datasets as
// raw bytes (identical bytes = identical results), studies over the quick replica and the
// parts of a study file that must not depend on ranks, order or interruptions.
#include <hdf5.h>
#include <signal.h>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <cstdlib>
#include <functional>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include <gtest/gtest.h>

#include "io/hdf5_file.hpp"
#include "support/lab_fixtures.hpp"

namespace liq::test::processes {
namespace fs = std::filesystem;

// A directory of the build tree for one test executable, emptied when it starts.
inline fs::path fresh_dir(const std::string& name) {
  fs::path p = fs::path(LIQ_BINARY_DIR) / name;
  fs::remove_all(p);
  fs::create_directories(p);
  return p;
}

// A study over the quick replica in `dir`; `body` holds the factors (and anything else).
inline std::string write_study(const fs::path& dir, const std::string& name, const std::string& body, int seed = 7) {
  const fs::path p = dir / (name + ".yaml");
  std::ofstream f(p);
  f << "name: " << name << "\nseed: " << seed << "\nbase: " << test::config_path("quick_uncalibrated.yaml") << "\n"
    << "cache_dir: " << test::test_cache_dir() << "\n" << body;
  return p.string();
}

// `mpirun -np ranks <build>/exe ensemble study -o out extra...` on one node.
inline std::vector<std::string> ensemble_argv(int ranks, const std::string& study, const std::string& out,
                                              const std::vector<std::string>& extra = {},
                                              const std::string& exe = "liq") {
  std::vector<std::string> argv = {"mpirun", "-np", std::to_string(ranks)};
  if (ranks > 2) argv.push_back("--oversubscribe");
  for (const char* a : {"--mca", "btl", "self,vader"}) argv.push_back(a);
  argv.insert(argv.end(), {std::string(LIQ_BINARY_DIR) + "/" + exe, "ensemble", study, "-o", out});
  argv.insert(argv.end(), extra.begin(), extra.end());
  return argv;
}

// One column of a study file's table (replica_table, summary/conditions).
inline std::vector<std::string> strings(const std::string& file, const std::string& group, const std::string& name) {
  return io::H5File::open_read(file).root().open_group(group).read_strings(name);
}
inline std::vector<long> longs(const std::string& file, const std::string& group, const std::string& name) {
  return io::H5File::open_read(file).root().open_group(group).read_longs(name);
}

inline void allow_root() {
  setenv("OMPI_ALLOW_RUN_AS_ROOT", "1", 1);
  setenv("OMPI_ALLOW_RUN_AS_ROOT_CONFIRM", "1", 1);
}

// Starts argv in a new session (so the whole job can be killed at once); output to `log`.
inline pid_t spawn(const std::vector<std::string>& argv, const std::string& log) {
  allow_root();
  const pid_t pid = fork();
  if (pid == 0) {
    setsid();
    const int fd = ::open(log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
    dup2(fd, 1);
    dup2(fd, 2);
    std::vector<char*> a;
    for (const auto& s : argv) a.push_back(const_cast<char*>(s.c_str()));
    a.push_back(nullptr);
    execvp(a[0], a.data());
    _exit(127);
  }
  return pid;
}

inline int wait_exit(pid_t pid) {
  int status = 0;
  waitpid(pid, &status, 0);
  return WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
}

inline int run(const std::vector<std::string>& argv, const std::string& log) { return wait_exit(spawn(argv, log)); }

inline std::string read_file(const std::string& p) {
  std::ifstream f(p);
  std::stringstream s;
  s << f.rdbuf();
  return s.str();
}

// SIGKILL to every process of the session: mpirun and all ranks at the same instant, as a
// node losing power would.
inline void kill_session(pid_t sid) {
  for (const auto& e : fs::directory_iterator("/proc")) {
    const std::string name = e.path().filename().string();
    if (name.find_first_not_of("0123456789") != std::string::npos) continue;
    std::ifstream st(e.path() / "stat");
    std::string line;
    std::getline(st, line);
    const auto close = line.rfind(')');
    if (close == std::string::npos) continue;
    std::istringstream rest(line.substr(close + 2));
    std::string state;
    long ppid, pgrp, session;
    rest >> state >> ppid >> pgrp >> session;
    if (session == sid) kill(std::stol(name), SIGKILL);
  }
}

// Every dataset under the given groups, as raw bytes: identical bytes = identical results.
inline std::map<std::string, std::string> datasets(const std::string& file, const std::vector<std::string>& groups) {
  std::map<std::string, std::string> out;
  const hid_t f = H5Fopen(file.c_str(), H5F_ACC_RDONLY, H5P_DEFAULT);
  EXPECT_GE(f, 0) << file;
  struct Ctx {
    hid_t f;
    std::string base;
    std::map<std::string, std::string>* out;
  };
  for (const auto& g : groups) {
    Ctx ctx{f, g, &out};
    H5Ovisit_by_name2(
        f, g.c_str(), H5_INDEX_NAME, H5_ITER_INC,
        [](hid_t loc, const char* name, const H5O_info_t* info, void* p) -> herr_t {
          auto* c = static_cast<Ctx*>(p);
          if (info->type != H5O_TYPE_DATASET) return 0;
          const hid_t d = H5Dopen2(loc, name, H5P_DEFAULT);
          const hid_t t = H5Dget_type(d);
          const hid_t s = H5Dget_space(d);
          std::string bytes(std::size_t(H5Sget_simple_extent_npoints(s)) * H5Tget_size(t), '\0');
          if (!bytes.empty()) H5Dread(d, t, H5S_ALL, H5S_ALL, H5P_DEFAULT, bytes.data());
          (*c->out)[c->base + "/" + name] = bytes;
          H5Sclose(s), H5Tclose(t), H5Dclose(d);
          return 0;
        },
        &ctx, H5O_INFO_BASIC, H5P_DEFAULT);
  }
  H5Fclose(f);
  return out;
}

// Waits until `ready` while the child `pid` runs; fails if it ends first.
inline void wait_for(pid_t pid, const std::function<bool()>& ready, const std::string& what) {
  while (!ready()) {
    int status = 0;
    ASSERT_NE(waitpid(pid, &status, WNOHANG), pid) << "the child ended before " << what;
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
}

// The parts of a study file that must not depend on ranks, order or interruptions: the
// condition and replica tables, every replica's records, and the summaries (run timing and
// each replica's wall time are the only things left out).
inline std::map<std::string, std::string> outcome(const std::string& file) {
  auto d = datasets(file, {"/conditions", "/replica_table", "/summary"});
  for (auto& [k, v] : datasets(file, {"/replicas"}))
    if (k.find("/series/") != std::string::npos || k.find("/extrema/") != std::string::npos) d[k] = v;
  return d;
}

inline void expect_same(const std::map<std::string, std::string>& a, const std::map<std::string, std::string>& b,
                        const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  for (const auto& [k, v] : a) {
    auto it = b.find(k);
    ASSERT_NE(it, b.end()) << what << ": " << k;
    EXPECT_TRUE(it->second == v) << what << ": " << k << " differs";
  }
}

}  // namespace liq::test::processes
