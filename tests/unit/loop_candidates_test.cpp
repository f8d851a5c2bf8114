// The loop's candidates (loop/candidates) and the numbers it takes from replica results
// (loop/residuals): the magnitudes a signature is measured at, the replica keys that switch a
// candidate on, a condition's ln N_L estimate and se, the packings' correlation and a paired
// change.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "io/config_reader.hpp"
#include "loop/candidates.hpp"
#include "loop/residuals.hpp"
#include "stats/intervals.hpp"

namespace liq::loop {
namespace {

const char* kResolved = R"(material:
  contact:
    normal: {law: linear, E_c: 1.5e8}
    tangential: {law: coulomb, kappa: 1.0, mu: 0.5}
    damping: {law: viscous, beta_n: 0.0, beta_s: 0.0}
    rolling: {law: none}
consolidation:
  sigma3: 100000
)";

TEST(LoopCandidates, SignatureMagnitudesStartAtThePriorsFarEnd) {
  const auto& rate = find_candidate("rate_friction", "t");
  EXPECT_EQ(signature_magnitudes(rate, 1), (std::vector<double>{0.02}));
  EXPECT_EQ(signature_magnitudes(rate, 2), (std::vector<double>{0.02, -0.01}));
  const auto three = signature_magnitudes(rate, 3);
  ASSERT_EQ(three.size(), 3u);
  EXPECT_DOUBLE_EQ(three[2], 0.01);  // between the null and the far end
  const auto drain = signature_magnitudes(find_candidate("partial_drainage", "t"), 2);
  EXPECT_DOUBLE_EQ(drain[0], 6.5e-9);
  EXPECT_DOUBLE_EQ(drain[1], 3.25e-9);
  EXPECT_EQ(signature_magnitudes(find_candidate("hertz_mindlin", "t"), 3), (std::vector<double>{1.0}));
}

TEST(LoopCandidates, OverridesSwitchEachOnAndKeepTheBase) {
  const auto r = candidate_overrides(find_candidate("rate_friction", "t"), 0.015, kResolved, "t");
  ASSERT_EQ(r.size(), 1u);
  EXPECT_NE(r[0].find("material.contact.tangential="), std::string::npos);
  EXPECT_NE(r[0].find("law: rate_friction"), std::string::npos) << r[0];
  EXPECT_NE(r[0].find("a: 0.015"), std::string::npos) << r[0];
  EXPECT_NE(r[0].find("mu: 0.5"), std::string::npos) << r[0];  // the base's friction kept
  EXPECT_NE(r[0].find("kappa: 1"), std::string::npos) << r[0];
  const auto k = candidate_overrides(find_candidate("compressibility", "t"), 1.0 / 6e8, kResolved, "t");
  ASSERT_EQ(k.size(), 1u);
  EXPECT_NE(k[0].find("law: compressible, K_f: 600000000"), std::string::npos) << k[0];
  EXPECT_TRUE(candidate_overrides(find_candidate("compressibility", "t"), 0.0, kResolved, "t").empty());  // the null
  const auto d = candidate_overrides(find_candidate("fluid_drag", "t"), 1e-3, kResolved, "t");
  EXPECT_EQ(d, (std::vector<std::string>{"material.effects=[{effect: fluid_drag, eta: 0.001}]"}));
  // Hertz-Mindlin's G at the reference (E_c 1.5e8 Pa, 100 kPa) is bench/effects' 3.5e9 Pa, and
  // scales as E_c^1.5 / sigma'^0.5.
  const auto h = candidate_overrides(find_candidate("hertz_mindlin", "t"), 1, kResolved, "t");
  ASSERT_EQ(h.size(), 1u);
  EXPECT_NE(h[0].find("G: 3.5e+09"), std::string::npos) << h[0];
  std::string stiffer = kResolved;
  stiffer.replace(stiffer.find("1.5e8"), 5, "6.0e8");
  stiffer.replace(stiffer.find("100000"), 6, "400000");
  const auto h2 = candidate_overrides(find_candidate("hertz_mindlin", "t"), 1, stiffer, "t");
  EXPECT_NE(h2[0].find("G: 1.4e+10"), std::string::npos) << h2[0];  // 3.5e9 x 4^1.5 / 4^0.5
  std::string rate_base = kResolved;
  rate_base.replace(rate_base.find("law: coulomb"), 12, "law: rate_friction");
  EXPECT_THROW(candidate_overrides(find_candidate("rate_friction", "t"), 0.01, rate_base, "t"), io::ConfigError);
  EXPECT_THROW(find_candidate("viscosity", "t"), io::ConfigError);
}

lab::ReplicaResult replica(double N, bool liquefied, const std::string& status = "ok") {
  lab::ReplicaResult r;
  r.status = status;
  r.N_L = N;
  r.liquefied = liquefied;
  r.censored = !liquefied && status == "ok";
  return r;
}

TEST(LoopResiduals, EstimateIsTheLogMedianAndItsSeCoversAtFewPackings) {
  const ConditionEstimate e =
      estimate_condition({replica(std::exp(0.0), true), replica(std::exp(1.0), true), replica(std::exp(2.0), true),
                          replica(0, false, "failed")});
  ASSERT_TRUE(e.ok) << e.why;
  EXPECT_EQ(e.failed, 1);
  EXPECT_EQ(e.n, 4);
  EXPECT_NEAR(e.ln_N, 1.0, 1e-12);
  EXPECT_FALSE(estimate_condition({replica(3, true), replica(10, false)}).ok);  // one liquefied: no estimate
  // What the se is for: +-1.96 se must cover the true log-median at its nominal rate even on 3
  // packings (the naive sd / sqrt(n) covers ~77% at n = 3). 4000 samples of 3 from N(0.7, 1):
  // within 3 binomial sd of 95%.
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0.7, 1.0);
  int hits = 0;
  for (int k = 0; k < 4000; ++k) {
    std::vector<lab::ReplicaResult> r;
    for (int i = 0; i < 3; ++i) r.push_back(replica(std::exp(g(rng)), true));
    const ConditionEstimate x = estimate_condition(r);
    hits += std::fabs(x.ln_N - 0.7) <= stats::z_quantile(0.95) * x.se;
  }
  EXPECT_NEAR(hits / 4000.0, 0.95, 3 * std::sqrt(0.95 * 0.05 / 4000)) << hits;
}

TEST(LoopResiduals, PackingsCorrelateAndPairedChangesCancelThem) {
  std::vector<lab::ReplicaResult> a, b, c;
  for (double x : {0.5, 1.0, 2.0, 3.0, 4.5}) {
    a.push_back(replica(std::exp(x), true));
    b.push_back(replica(std::exp(x + 0.3), true));            // every packing 0.3 later
    c.push_back(replica(std::exp(5.0 - x), true));            // the packings' order reversed
  }
  const auto A = estimate_condition(a), B = estimate_condition(b), C = estimate_condition(c);
  EXPECT_NEAR(packing_correlation(A, B), 1.0, 1e-12);
  EXPECT_NEAR(packing_correlation(A, C), -1.0, 1e-12);
  const Change d = paired_change(B, A);
  ASSERT_TRUE(d.ok);
  EXPECT_NEAR(d.value, 0.3, 1e-12);
  EXPECT_NEAR(d.variance, 0.0, 1e-12);  // a shift shared by every packing carries no packing noise
  const Eigen::MatrixXd V = estimate_covariance({A, B, C});
  EXPECT_NEAR(V(0, 1), A.se * B.se, 1e-9);
  EXPECT_NEAR(V(0, 2), -A.se * C.se, 1e-9);
}

}  // namespace
}  // namespace liq::loop
