// `liq report FILE.h5 -o DIR [--measured M.yaml]` (issue 17): a study (or loop) file's figures and tables
// as one self-contained page, DIR/index.html. The figures are analysis/'s Python (Debian's
// /usr/bin/python3 with numpy, h5py and matplotlib), which reads only the documented HDF5
// layout; this command finds it, turns a measured data set (read and validated here, by the one
// reader of those files) into the points the resistance curve overlays, and runs it.
#include <sys/wait.h>
#include <unistd.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include "cli/commands.hpp"
#include "io/config_reader.hpp"
#include "io/measured_spec.hpp"

namespace liq::cli {
namespace {
namespace fs = std::filesystem;

// analysis/ beside the source tree: $LIQ_ANALYSIS_DIR, else ../analysis from the executable
// (build/liq), else the source directory it was built from.
std::string analysis_dir() {
  if (const char* d = std::getenv("LIQ_ANALYSIS_DIR")) return d;
  std::error_code ec;
  const fs::path exe = fs::read_symlink("/proc/self/exe", ec);
  if (!ec)
    for (const fs::path& p : {exe.parent_path().parent_path() / "analysis", exe.parent_path() / "analysis"})
      if (fs::exists(p / "report.py")) return p.string();
  return LIQ_ANALYSIS_DIR;
}

std::string json_text(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) out += c;
  }
  return out + "\"";
}

// The measured set's cyclic tests with an N_L, sigma_d and sigma'_3c, as {CSR, N_L, source, id,
// loading}:
// CSR = sigma_d / (2 sigma'_3c), as the study's conditions define it.
std::string write_measured_points(const std::string& file, const std::string& out_dir) {
  const io::MeasuredSet set = io::read_measured_set(file);
  const fs::path path = fs::path(out_dir) / "measured_points.json";
  std::ofstream f(path);
  f << "[";
  bool first = true;
  for (const auto& t : set.tests) {
    if (t.test != "cyclic") continue;
    const auto n = t.outcomes.find("N_L");
    const auto d = t.conditions.numbers.find("sigma_d");
    const auto s = t.conditions.numbers.find("sigma3c");
    if (n == t.outcomes.end() || d == t.conditions.numbers.end() || s == t.conditions.numbers.end()) continue;
    const double N = n->second.central(), csr = d->second.central() / (2 * s->second.central());
    if (!std::isfinite(N) || !std::isfinite(csr)) continue;
    // How it was loaded, for the legend: a point under another loading than the study's says so.
    std::string loading;
    if (const auto w = t.conditions.words.find("waveform"); w != t.conditions.words.end()) loading = w->second;
    char buf[96];
    if (const auto q = t.conditions.numbers.find("q_s"); q != t.conditions.numbers.end()) {
      std::snprintf(buf, sizeof buf, "%sq_s/sigma'_3c %.3g", loading.empty() ? "" : ", ", q->second.central() / s->second.central());
      loading += buf;
    }
    if (const auto fr = t.conditions.numbers.find("f"); fr != t.conditions.numbers.end()) {
      std::snprintf(buf, sizeof buf, "%s%.3g Hz", loading.empty() ? "" : ", ", fr->second.central());
      loading += buf;
    }
    f << (first ? "" : ",") << "\n {\"CSR\": " << csr << ", \"N_L\": " << N << ", \"source\": "
      << json_text(t.source) << ", \"id\": " << json_text(t.id) << ", \"loading\": " << json_text(loading) << "}";
    first = false;
  }
  f << "\n]\n";
  return path.string();
}

int report(const std::string& file, const std::string& out_dir, const std::string& measured) {
  const std::string python = std::getenv("LIQ_PYTHON") ? std::getenv("LIQ_PYTHON") : "/usr/bin/python3";
  const std::string script = analysis_dir() + "/report.py";
  if (!fs::exists(script)) {
    std::fprintf(stderr, "liq report: %s not found (set LIQ_ANALYSIS_DIR to the source tree's analysis/)\n",
                 script.c_str());
    return 2;
  }
  if (::access(python.c_str(), X_OK) != 0) {
    std::fprintf(stderr, "liq report: %s not found: the figures need Debian's python3 with python3-numpy, "
                 "python3-h5py and python3-matplotlib (bash scripts/setup.sh installs them)\n", python.c_str());
    return 2;
  }
  std::error_code ec;
  fs::create_directories(out_dir, ec);
  std::vector<std::string> args = {python, script, file, "-o", out_dir};
  if (!measured.empty()) {
    try {
      args.push_back("--measured");
      args.push_back(write_measured_points(measured, out_dir));
    } catch (const io::ConfigError& e) {
      std::fprintf(stderr, "liq report: %s\n", e.what());
      return 2;
    }
  }
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  std::fflush(nullptr);
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::execv(python.c_str(), argv.data());
    std::perror("liq report: exec");
    ::_exit(127);
  }
  int status = 0;
  if (pid < 0 || ::waitpid(pid, &status, 0) < 0) {
    std::perror("liq report");
    return 1;
  }
  return WIFEXITED(status) ? WEXITSTATUS(status) : 1;
}

}  // namespace

void add_report_command(CLI::App& app) {
  struct Options {
    std::string file, output = "report", measured;
  };
  auto o = std::make_shared<Options>();
  auto* cmd = app.add_subcommand("report", "figures and tables of a study file as report/index.html");
  cmd->add_option("file", o->file, "study file (liq ensemble -o FILE.h5) or loop file (liq loop -o FILE.h5)")->required()->check(CLI::ExistingFile);
  cmd->add_option("-o,--output", o->output, "directory for index.html and the figures [report]");
  cmd->add_option("--measured", o->measured, "measured data set to overlay on the resistance curve")
      ->check(CLI::ExistingFile);
  cmd->callback([o] {
    const int rc = report(o->file, o->output, o->measured);
    if (rc != 0) throw CLI::RuntimeError(rc);
  });
}

}  // namespace liq::cli
