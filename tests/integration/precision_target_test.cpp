// `liq ensemble` with a precision target (issue 4): the two-stage Stein rule asks
// for replicas beyond the pilots, and the count and every result are the same on 1, 2 and 3
// ranks. The quick replica at sigma_d 80 kPa, 3-cycle limit; its own directory.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "io/hdf5_file.hpp"
#include "stats/intervals.hpp"
#include "stats/two_stage.hpp"
#include "support/processes.hpp"

namespace liq {
namespace {
namespace fs = std::filesystem;
using namespace test::processes;

fs::path work_dir() {
  static const fs::path d = fresh_dir("test-precision-target");
  return d;
}
std::string out_path(const std::string& name) { return (work_dir() / (name + ".h5")).string(); }

TEST(PrecisionTarget, SameReplicaCountAndResultsOnOneTwoAndThreeRanks) {
  // 80 kPa liquefies every pilot within 3 cycles here; one of them flows on first loading
  // (N_L 0.17), which the rule leaves out, so its pilots are the other two (N_L 1.19 and 2.62,
  // sd of ln N_L 0.56, t 12.7 at 1 degree of freedom). At a half-width of 3.8 on ln N_L the
  // Stein rule asks for ceil((12.7 * 0.56 / 3.8)^2) = 4: more than the pilots and fewer than
  // the cap of 5, so the count is the rule's, not a bound's. It must follow from the pilots
  // alone, so every rank count agrees on it. (The single-friction preparation's packings: their
  // pilots are the ones counted here.)
  const double half_width = 3.8;
  const long pilots = 3, cap = 5;
  const std::string study = write_study(
      work_dir(), "precision",
      "set:\n  loading.cycles: 3\n  specimen.preparation: friction\nfactors:\n  loading.amplitude: [80.0e3]\nprecision:\n  half_width: " +
          std::to_string(half_width) + "\n  pilot: " + std::to_string(pilots) + "\n  max_replicas: " +
          std::to_string(cap) + "\n");
  std::map<std::string, std::string> first;
  for (int ranks : {1, 2, 3}) {
    const std::string out = out_path("precision_np" + std::to_string(ranks));
    ASSERT_EQ(run(ensemble_argv(ranks, study, out), out + ".log"), 0) << read_file(out + ".log");
    const auto n = longs(out, "summary/conditions", "n");
    ASSERT_EQ(n.size(), 1u);
    const io::H5Group table = io::H5File::open_read(out).root().open_group("replica_table");
    const auto NL = table.read_doubles("N_L");
    const auto cens = table.read_longs("censored");
    const auto flow = table.read_longs("flow_first_load");
    ASSERT_GE(NL.size(), std::size_t(pilots));
    std::vector<double> lnN;
    for (long k = 0; k < pilots; ++k) {
      ASSERT_EQ(cens[k], 0) << "pilot " << k << " censored: the expected count below assumes none";
      if (!flow[k]) lnN.push_back(std::log(NL[k]));
    }
    ASSERT_GE(lnN.size(), 2u) << "fewer than two pilots enter N_L: the rule has no spread to use";
    const long expected = stats::stein_replicas(stats::sample_sd(lnN), long(lnN.size()), half_width, cap);
    EXPECT_EQ(n[0], std::max(expected, pilots));
    EXPECT_GT(n[0], pilots) << "the second stage ran";
    EXPECT_LT(n[0], cap) << "the count is the rule's, not the cap's";
    RecordProperty("replicas_np" + std::to_string(ranks), std::to_string(n[0]));
    const auto o = outcome(out);
    if (first.empty())
      first = o;
    else
      expect_same(first, o, "precision study, np " + std::to_string(ranks));
  }
}

}  // namespace
}  // namespace liq
