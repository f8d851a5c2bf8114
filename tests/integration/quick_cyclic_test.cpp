// `liq run` on the quick config, end to end through the CLI and the HDF5 file (issue 3,
// acceptance 3, 5, 6, 8 (fidelity), 12). One run, several checks on what it wrote.
#include <gtest/gtest.h>

#include <algorithm>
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
  for (const char* k : {"N_L", "ru_peak", "liquefied", "censored", "flow_first_load", "N_ru",
                        "N_double_amplitude", "N_single_amplitude", "N_peak_strain"})
    ASSERT_TRUE(kv.count(k)) << k << " missing in: " << r.last_line;
  EXPECT_NEAR(std::stod(kv.at("N_L")), r.result.N_L, 0.01);
  EXPECT_EQ(kv.at("liquefied"), r.result.liquefied ? "1" : "0");
  // The file and the line agree, and seed 1 liquefies after its load has reversed (at cycle
  // 0.25): a cyclic count, not flow on first loading.
  EXPECT_EQ(kv.at("flow_first_load"), r.result.flow_first_load ? "1" : "0");
  EXPECT_EQ(kv.at("flow_first_load"), "0");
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

// Acceptance 6: the quick specimen (DEM Dr 0.6, standing for the lab's loose Dr 0.3) liquefies under two-way loading: ru passes 0.95, the
// result names the cycle, and every criterion's count agrees with the recorded series.
TEST(QuickCyclic, LiquefiesAndTheCountsMatchTheSeries) {
  const auto& res = quick_run().result;
  ASSERT_EQ(res.status, "ok") << res.reason;
  ASSERT_TRUE(res.liquefied);
  EXPECT_FALSE(res.censored);
  EXPECT_FALSE(res.flow_first_load);  // the first reversal is at cycle 0.25, N_L is 3.51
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
  ASSERT_GE(res.extrema.size(), 2u);
  const double second_reversal = res.extrema[1].cycle;
  for (const auto& row : all) {
    if (res.N_ru < 0 || row.cycle < res.N_ru) {
      EXPECT_LT(row.ru, 0.95) << "cycle " << row.cycle;
    }
    // Single amplitude is measured about the last load cycle's mean strain, which is 0 (the
    // strain at the start of cycling) until the second load reversal: there |eps_a| itself.
    if ((res.N_single_amplitude < 0 || row.cycle < res.N_single_amplitude) && row.cycle < second_reversal) {
      EXPECT_LT(std::abs(row.eps_a), 0.025) << "cycle " << row.cycle;
    }
  }
  // The count is the crossing, interpolated between the step before and the step that met it
  // (the closing record), and a step advances the phase by at most 1/steps_per_cycle.
  const auto& last = res.series.back();
  ASSERT_EQ(last.event, 3);
  EXPECT_LE(res.N_L, last.cycle);
  EXPECT_GE(res.N_L, last.cycle - 1.0 / res.steps_per_cycle);
  if (res.N_L == res.N_ru) {
    EXPECT_GE(last.ru, 0.95);
    EXPECT_NEAR(last.ru, res.ru_peak, 1e-12);  // all earlier states were below 0.95
  }
  // (Double amplitude over any half cycle is checked on closed-form signals in
  // unit/criteria_test: this replica reaches ru 0.95 with at most 2.4% between two extrema,
  // so a check of the rule here could not fail.)
}

// Acceptance 8 (first half): the delivered q at every peak and trough is within 2% of sigma_d
// of its target; there is one peak and one trough per cycle run.
TEST(QuickCyclic, DeliveredLoadFollowsTheTarget) {
  const auto& res = quick_run().result;
  const double sigma_d = lab_spec("quick.yaml").loading.amplitude;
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

// Acceptance 12: the resolution and cost of the quick config, and a physical check that the
// loading it buys is quasi-static: at every peak and trough before liquefaction the kinetic
// energy of the particles (fluctuating velocities, the ledger's) is too small to hide a stress
// error the fidelity check would notice. The contacts are linear springs, so the energy they
// store at a given contact network is quadratic in the forces, E_strain ~ sigma^2: were the
// kinetic energy E_kin all stored in them, the stress would move by
//   d_sigma = p' E_kin / (2 E_strain),
// which must stay below the delivery tolerance, 2% of sigma_d (1000 Pa). The two energies come
// from the particles' velocities and the springs' forces, not from the servo, the clock or the
// stress read-out that set the loading rate. A loading that is too fast for the specimen (the
// waveform clock on T_1 instead of T_sim, no slow-down) breaks it: d_sigma 1108 Pa at cycle 3.75
// and more after, where this run (160 T_1) has at most 76 Pa, at cycle 3.25. The unbalanced-force ratio
// and the inertial number are printed beside it.
TEST(QuickCyclic, CostBreakdownCoversEveryStageAndItsSteps) {
  const auto& run = quick_run();
  const auto& cost = run.result.cost;
  const std::vector<std::string> stages = {"density limits", "preparation", "consolidation", "static shear",
                                           "time scaling", "cyclic loading"};
  ASSERT_EQ(cost.size(), stages.size());
  double wall = 0;
  for (std::size_t k = 0; k < stages.size(); ++k) {
    EXPECT_EQ(cost[k].stage, stages[k]);
    EXPECT_GE(cost[k].wall_seconds, 0.0);
    wall += cost[k].wall_seconds;
  }
  // The loading stage ran cycles_run cycles: the phase advances by dt clock / T_sim per step with
  // clock in [clock_min, 1], so the stage's simulated time (its final record's sim_time, the sum
  // of its steps' dt) lies in [cycles_run T_sim, cycles_run T_sim / clock_min]. Its steps are
  // that time over their mean dt. dt is not constant: it is recomputed from the contacts present
  // at every neighbour-list rebuild (dem/system.cpp) and grows as the softening specimen loses
  // contacts (here by 2.3% on average at 160 T_1, which is why steps can fall short of
  // cycles_run * steps_per_cycle, a figure taken at the stage's start). So the steps are checked
  // against the time at the starting dt with 10% either way: a count of another order (the
  // steps per cycle, a stage counted twice or cut short) fails it; the preparation's steps added
  // (70-130k at 600 spheres, 4-13% of a cyclic stage) might not, which the stderr line below and
  // the preparation's own check cover.
  const auto& r = run.result;
  ASSERT_FALSE(r.series.empty());
  const double t_stage = r.series.back().sim_time;  // the state the outcome was decided on
  EXPECT_GE(t_stage, r.cycles_run * r.T_sim * (1 - 1e-9));
  EXPECT_LE(t_stage, r.cycles_run * r.T_sim / r.clock_min * (1 + 1e-9));
  const double mean_dt = t_stage / double(cost.back().steps);
  EXPECT_GT(mean_dt, 0.9 * r.dt) << "more steps than the stage's time holds";
  EXPECT_LT(mean_dt, 1.1 * r.dt) << "fewer steps than the stage's time holds";
  // The preparation's steps are the preparation stage's of /stages, every attempt included; a
  // specimen restored from the cache (another test prepared it first) cost none and no attempt.
  if (cost[1].attempts == 0) {
    EXPECT_EQ(cost[1].steps, 0);
    EXPECT_NE(run.stdout_text.find("specimen restored from"), std::string::npos) << run.stdout_text;
  } else {
    EXPECT_EQ(cost[1].steps, r.stages.front().steps);
    EXPECT_EQ(run.stdout_text.find("specimen restored from"), std::string::npos) << run.stdout_text;
  }
  EXPECT_GT(r.stages.front().steps, 0);
  EXPECT_GT(cost[2].steps, 0) << "consolidation";
  EXPECT_GT(cost[4].steps, 0) << "time scaling";
  EXPECT_NEAR(wall, r.wall_seconds, 1e-9 * r.wall_seconds);
  // The same figures on stderr.
  // The quick config gives its density limits (the calibration's frozen table): its line shows
  // 0 steps and no measurement, and a config that measures them would show both.
  EXPECT_NE(run.stdout_text.find("cost: density limits " + std::to_string(cost[0].steps) + " steps"), std::string::npos)
      << run.stdout_text;
  EXPECT_EQ(cost[0].steps, 0) << "limits given in the config are not measured";
  EXPECT_EQ(cost[0].source, "given") << "given by the config, not restored from the cache";
  {
    const std::size_t at = run.stdout_text.find("cost: density limits");
    ASSERT_NE(at, std::string::npos) << run.stdout_text;
    const std::string item = run.stdout_text.substr(at, run.stdout_text.find(',', at) - at);
    EXPECT_NE(item.find(" (given)"), std::string::npos) << item;
  }
  EXPECT_EQ(cost[0].steps == 0, run.stdout_text.find("density limits: mu_prep") == std::string::npos)
      << "measured now exactly when the log shows the measurement";
  EXPECT_NE(run.stdout_text.find("cyclic loading " + std::to_string(cost.back().steps) + " steps"), std::string::npos)
      << run.stdout_text;
}

TEST(QuickCyclic, ReportsResolutionAndCost) {
  const auto& res = quick_run().result;
  const double sigma_d = lab_spec("quick.yaml").loading.amplitude;
  std::printf("quick: %ld particles, d50 %.3g mm, Dr %.3f, wall %.1f s (%.2f s/cycle), %.0f steps/cycle, "
              "dt/dt_crit %.2f, inertial number max %.2e (bound %.0e, clock min %.2f), N_L %.2f\n",
              res.particles, 1e3 * res.d50, res.Dr_reached, res.wall_seconds, res.seconds_per_cycle,
              res.steps_per_cycle, res.dt / res.dt_crit, res.inertial_max, res.inertial_bound,
              res.clock_min, res.N_L);
  int checked = 0;
  double worst = 0;
  for (const auto& row : res.extrema) {
    if (row.cycle >= res.N_L) continue;  // before liquefaction
    ASSERT_GT(row.e_strain, 0.0);
    const double d_sigma = row.p * row.e_kinetic / (2 * row.e_strain);
    std::printf("  cycle %.2f: p' %.1f kPa, E_kin/E_strain %.2e: d_sigma %.0f Pa (tolerance %.0f Pa); "
                "unbalanced %.2e, I %.2e\n", row.cycle, row.p / 1e3, row.e_kinetic / row.e_strain, d_sigma,
                0.02 * sigma_d, row.unbalanced, row.inertial);
    EXPECT_LT(d_sigma, 0.02 * sigma_d) << "cycle " << row.cycle << ": not quasi-static";
    worst = std::max(worst, d_sigma);
    ++checked;
  }
  std::printf("quasi-static: max d_sigma %.0f Pa over %d peaks and troughs before N_L (tolerance %.0f Pa)\n",
              worst, checked, 0.02 * sigma_d);
  EXPECT_GE(checked, 3);  // the check covered the loading, not one state
}

}  // namespace
}  // namespace liq::test
