// `liq run` on the quick config, end to end through the CLI and the HDF5 file (issue 3,
// acceptance 3, 5, 6, 8 (fidelity), 12). One run, several checks on what it wrote.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <memory>
#include <sstream>

#include "io/hdf5_file.hpp"
#include "lab/replica_file.hpp"
#include "support/lab_fixtures.hpp"

namespace liq::test {
namespace {

struct CliRun {
  std::string stdout_text, last_line;
  int status = -1;
  lab::ReplicaResult result;
  std::string file;
};

std::string vtk_dir() { return std::string(LIQ_BINARY_DIR) + "/test-quick-vtk"; }

std::string read_all(const std::string& path) {
  std::ifstream in(path);
  std::stringstream ss;
  ss << in.rdbuf();
  return ss.str();
}

// The command of the README, in a scratch directory of the build tree.
const CliRun& quick_run() {
  static const CliRun run = [] {
    CliRun r;
    r.file = std::string(LIQ_BINARY_DIR) + "/test-quick-replica.h5";
    std::remove(r.file.c_str());
    std::filesystem::remove_all(vtk_dir());
    const std::string cmd = std::string(LIQ_BINARY_DIR) + "/liq run " + config_path("quick.yaml") +
                            " -o " + r.file + " --set cache_dir=" + test_cache_dir() +
                            " --set output.vtk_cycles=[0,1] --set output.vtk_dir=" + vtk_dir() + " 2>&1";
    std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
    std::array<char, 4096> buf;
    while (fgets(buf.data(), int(buf.size()), pipe.get())) r.stdout_text += buf.data();
    r.status = pclose(pipe.release());
    std::istringstream in(r.stdout_text);
    for (std::string line; std::getline(in, line);)
      if (!line.empty()) r.last_line = line;
    r.result = lab::read_replica_file(r.file);
    return r;
  }();
  return run;
}

std::map<std::string, std::string> key_values(const std::string& line) {
  std::map<std::string, std::string> kv;
  std::istringstream in(line);
  for (std::string tok; in >> tok;) {
    const auto eq = tok.find('=');
    if (eq != std::string::npos) kv[tok.substr(0, eq)] = tok.substr(eq + 1);
  }
  return kv;
}

TEST(QuickCyclic, CommandPrintsTheSetupAndAOneLineResult) {
  const CliRun& r = quick_run();
  ASSERT_EQ(r.status, 0) << r.stdout_text;
  for (const char* s : {"dt/dt_crit", "inertial-number bound", "T_1", "steps/cycle", "est. wall time/cycle"})
    EXPECT_NE(r.stdout_text.find(s), std::string::npos) << s;
  const auto kv = key_values(r.last_line);
  for (const char* k : {"N_L", "ru_peak", "liquefied", "censored", "N_ru", "N_double_amplitude",
                        "N_single_amplitude", "N_peak_strain"})
    EXPECT_TRUE(kv.count(k)) << k << " missing in: " << r.last_line;
  EXPECT_NEAR(std::stod(kv.at("N_L")), r.result.N_L, 0.01);
  EXPECT_EQ(kv.at("liquefied"), r.result.liquefied ? "1" : "0");
}

TEST(QuickCyclic, FileHoldsConfigResolvedSeriesWithUnits) {
  const CliRun& r = quick_run();
  const io::H5File f = io::H5File::open_read(r.file);
  const io::H5Group root = f.root();
  std::ifstream in(config_path("quick.yaml"));
  const std::string given((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(root.read_text("config"), given);
  EXPECT_NE(root.read_text("resolved").find("inertial_bound"), std::string::npos);  // a default
  const io::H5Group series = root.open_group("series");
  for (const lab::Field& fld : lab::state_fields()) {
    ASSERT_TRUE(series.has(fld.name)) << fld.name;
    EXPECT_EQ(series.dataset_unit(fld.name), fld.unit) << fld.name;
  }
  EXPECT_GT(r.result.series.size(), 20u);
  // Every peak and trough passed (at cycle 0.25, 0.75, ...) is in the file.
  EXPECT_EQ(r.result.extrema.size(), std::size_t(std::floor((r.result.cycles_run - 0.25) / 0.5)) + 1);
}

// Acceptance 3: the constant-volume boundary keeps |eps_v| < 1e-5 throughout (every step, as
// the result's maximum, and in every record).
TEST(QuickCyclic, VolumeIsConstant) {
  const auto& res = quick_run().result;
  EXPECT_LT(res.eps_v_max, 1e-5);
  for (const auto* rows : {&res.series, &res.extrema})
    for (const auto& row : *rows) ASSERT_LT(std::abs(row.eps_v), 1e-5) << "cycle " << row.cycle;
}

// Acceptance 5: the ledger, restarted after preparation, balances to 1% of the summed
// |boundary-work increments| over consolidation, static shear and the whole cyclic test.
TEST(QuickCyclic, EnergyLedgerBalances) {
  const auto& res = quick_run().result;
  EXPECT_LT(res.ledger_error, 0.01);
  EXPECT_NE(res.series.back().e_boundary, 0.0);  // the boundary did work: the check is not 0/0
}

// Acceptance 6: the loose quick specimen liquefies under two-way loading: ru passes 0.95, the
// result names the cycle, and every criterion's count agrees with the recorded series.
TEST(QuickCyclic, LiquefiesAndTheCountsMatchTheSeries) {
  const auto& res = quick_run().result;
  ASSERT_EQ(res.status, "ok") << res.reason;
  ASSERT_TRUE(res.liquefied);
  EXPECT_FALSE(res.censored);
  EXPECT_EQ(res.primary, "ru_or_double_amplitude");
  EXPECT_GE(res.ru_peak, 0.95);
  ASSERT_GT(res.N_ru, 0);
  EXPECT_DOUBLE_EQ(res.N_L, res.N_ru < 0 ? res.N_double_amplitude
                                         : (res.N_double_amplitude < 0 ? res.N_ru
                                                                       : std::min(res.N_ru, res.N_double_amplitude)));
  // Every record is a state the criteria saw: before a criterion's count it is unmet, and the
  // closing record (event 3) is the state that decided the outcome.
  std::vector<lab::StateRecord> all = res.series;
  all.insert(all.end(), res.extrema.begin(), res.extrema.end());
  for (const auto& row : all) {
    if (res.N_ru < 0 || row.cycle < res.N_ru) {
      EXPECT_LT(row.ru, 0.95) << "cycle " << row.cycle;
    }
    if (res.N_single_amplitude < 0 || row.cycle < res.N_single_amplitude) {
      EXPECT_LT(std::abs(row.eps_a), 0.025) << "cycle " << row.cycle;
    }
  }
  const auto& last = res.series.back();
  ASSERT_EQ(last.event, 3);
  EXPECT_NEAR(last.cycle, res.N_L, 1e-9);
  if (res.N_L == res.N_ru) {
    EXPECT_GE(last.ru, 0.95);
    EXPECT_NEAR(last.ru, res.ru_peak, 1e-12);  // all earlier states were below 0.95
  }
  // Double amplitude in each whole cycle of the records stays below 5% before N_DA.
  std::map<long, std::pair<double, double>> range;
  for (const auto& row : all) {
    if (res.N_double_amplitude >= 0 && row.cycle >= res.N_double_amplitude) continue;
    auto [it, fresh] = range.try_emplace(long(std::floor(row.cycle)), row.eps_a, row.eps_a);
    it->second.first = std::min(it->second.first, row.eps_a);
    it->second.second = std::max(it->second.second, row.eps_a);
  }
  for (const auto& [k, mm] : range) EXPECT_LT(mm.second - mm.first, 0.05) << "cycle " << k;
}

// Acceptance 8 (first half): the delivered q at every peak and trough is within 2% of sigma_d
// of its target; there is one peak and one trough per cycle run.
TEST(QuickCyclic, DeliveredLoadFollowsTheTarget) {
  const auto& res = quick_run().result;
  const double sigma_d = quick_spec().loading.amplitude;
  int peaks = 0, troughs = 0;
  for (const auto& row : res.extrema) {
    EXPECT_LT(std::abs(row.q - row.q_target), 0.02 * sigma_d) << "cycle " << row.cycle;
    EXPECT_NEAR(std::abs(row.q_target), sigma_d, 1e-3 * sigma_d);
    (row.event == 1 ? peaks : troughs)++;
  }
  EXPECT_EQ(peaks, int(std::floor(res.cycles_run - 0.25)) + 1);
  EXPECT_LT(res.q_error_max, 0.02);
}

// VTK snapshots at the requested cycles: particles (with radius) and contacts (with force),
// each series listed in a .pvd that ParaView opens without plugins.
TEST(QuickCyclic, WritesVtkSnapshotsAndSeries) {
  const auto& r = quick_run();
  const std::string pvd = read_all(vtk_dir() + "/particles.pvd");
  EXPECT_NE(pvd.find("<VTKFile type=\"Collection\""), std::string::npos);
  EXPECT_NE(pvd.find("particles_1.vtp"), std::string::npos);
  const std::string particles = read_all(vtk_dir() + "/particles_0.vtp");
  EXPECT_NE(particles.find("NumberOfPoints=\"" + std::to_string(r.result.particles) + "\""), std::string::npos);
  EXPECT_NE(particles.find("Name=\"radius\""), std::string::npos);
  const std::string contacts = read_all(vtk_dir() + "/contacts_1.vtp");
  EXPECT_NE(contacts.find("Name=\"normal_force\""), std::string::npos);
  EXPECT_EQ(contacts.find("NumberOfLines=\"0\""), std::string::npos);  // a contact network
  EXPECT_NE(read_all(vtk_dir() + "/contacts.pvd").find("contacts_1.vtp"), std::string::npos);
}

// Acceptance 12: the resolution and cost of the quick config, for the closing note.
TEST(QuickCyclic, ReportsResolutionAndCost) {
  const auto& res = quick_run().result;
  std::printf("quick: %ld particles, d50 %.3g mm, Dr %.3f, wall %.1f s (%.2f s/cycle), %.0f steps/cycle, "
              "dt/dt_crit %.2f, inertial number max %.2e (bound %.0e, clock min %.2f), N_L %.2f\n",
              res.particles, 1e3 * res.d50, res.Dr_reached, res.wall_seconds, res.seconds_per_cycle,
              res.steps_per_cycle, res.dt / res.dt_crit, res.inertial_max, res.inertial_bound,
              res.clock_min, res.N_L);
  EXPECT_GT(res.steps_per_cycle, 20 * res.T1 / res.dt * 0.999);  // T_sim >= 20 T_1
}

}  // namespace
}  // namespace liq::test
