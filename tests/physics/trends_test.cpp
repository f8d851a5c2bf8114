// Expected physical trends (issue 3, acceptance 7), on the same packings (3 seeds) at both
// levels, with the strain criterion (peak axial strain 2.5%) and censored replicas entered at
// the cycle limit:
//  - under the biased train wave (q_s 30 kPa, drained), a larger sigma_d liquefies sooner: the
//    mean paired ln(N_L(20 kPa) / N_L(10 kPa)) is below 0;
//  - two-way 60 kPa loading liquefies in fewer cycles than the biased 15 kPa train load, seed
//    by seed (the two-way wave unloads through q = 0 and reverses the fabric every cycle).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "support/lab_fixtures.hpp"

namespace liq::test {
namespace {

constexpr long kCycleLimit = 20;

double cycles_to_liquefaction(long seed, const std::string& waveform, double amplitude) {
  std::vector<std::string> o = {"specimen.seed=" + std::to_string(seed),
                                "loading.waveform=" + waveform,
                                "loading.amplitude=" + std::to_string(amplitude),
                                "loading.cycles=" + std::to_string(kCycleLimit),
                                "liquefaction.primary=peak_strain"};
  if (waveform == "biased_sine") {
    o.push_back("static_shear.q=30.0e3");
    o.push_back("static_shear.drainage=drained");
  }
  const auto r = run_quiet(quick_spec(o));
  EXPECT_EQ(r.status, "ok") << r.reason;
  std::printf("seed %ld %s %.0f kPa: N_L %.2f%s (ru_peak %.2f)\n", seed, waveform.c_str(),
              amplitude / 1e3, r.N_L, r.censored ? " censored" : "", r.ru_peak);
  return r.censored ? double(kCycleLimit) : r.N_L;
}

TEST(Trends, LargerTrainLoadLiquefiesSooner) {
  double sum = 0;
  for (long seed = 1; seed <= 3; ++seed)
    sum += std::log(cycles_to_liquefaction(seed, "biased_sine", 20e3) /
                    cycles_to_liquefaction(seed, "biased_sine", 10e3));
  std::printf("mean paired ln(N_L(20)/N_L(10)) = %.3f\n", sum / 3);
  EXPECT_LT(sum / 3, 0.0);
}

TEST(Trends, SeismicLoadLiquefiesSoonerThanTrainLoad) {
  for (long seed = 1; seed <= 3; ++seed)
    EXPECT_LT(cycles_to_liquefaction(seed, "two_way_sine", 60e3),
              cycles_to_liquefaction(seed, "biased_sine", 15e3))
        << "seed " << seed;
}

}  // namespace
}  // namespace liq::test
