// The loop's judgement (loop/attribution.hpp) on an analytic forward model: nine measured
// conditions (0.5 / 1 / 2.5 Hz x CSR 0.15 / 0.175 / 0.2), the lab's scatter sigma_lnN 0.3, the
// model's ensemble se 0.1 per condition correlated 0.5 between conditions (shared packings).
// Candidates with signatures shaped as the physics says they should be: rate friction and viscous
// drag both rise with ln f (the confusable pair), partial drainage falls as 1/f, Hertz-Mindlin
// (on or off) steepens the CSR dependence, compressibility is a near-uniform shift. Data are
// made with one of them on at a magnitude whose largest signature is >= 5x the noise (0.3), or
// with none, or with an effect outside the library; each case is repeated over noise draws and
// the verdicts counted, so the test states rates with their binomial bounds, not single draws.
#include <gtest/gtest.h>

#include <gsl/gsl_cdf.h>

#include <cmath>
#include <cstdio>
#include <map>
#include <random>
#include <string>
#include <vector>

#include "loop/attribution.hpp"
#include "loop/residuals.hpp"

namespace liq::loop {
namespace {

const std::vector<double> kF{0.5, 1.0, 2.5, 0.5, 1.0, 2.5, 0.5, 1.0, 2.5};
const std::vector<double> kCsr{0.15, 0.15, 0.15, 0.175, 0.175, 0.175, 0.2, 0.2, 0.2};
const long kN = 9;
const double kLab = 0.3, kModelSe = 0.1, kRho = 0.5, kSignatureSe = 0.05;

// Each candidate's change of ln N_L per condition at magnitude m (0: off).
Eigen::VectorXd shape(const std::string& name, double m) {
  Eigen::VectorXd s(kN);
  for (long c = 0; c < kN; ++c) {
    const double lf = std::log(kF[c]), dc = (kCsr[c] - 0.175) / 0.025;
    if (name == "rate_friction") s(c) = m / 0.02 * (2.0 * lf + 0.3);
    else if (name == "fluid_drag") s(c) = m / 1.3e-3 * (1.5 * lf + 0.25 + 0.15 * lf * lf);
    else if (name == "partial_drainage") s(c) = m / 6.5e-9 * (1.5 / kF[c]);
    else if (name == "hertz_mindlin") s(c) = m * (-1.3 * dc + 0.3);
    else if (name == "compressibility") s(c) = -m * 6e8 * (0.8 + 0.05 * dc);
    else s(c) = 0;
  }
  return s;
}

struct Prior {
  std::string name;
  double null_value, lo, hi;
  bool discrete;
  std::vector<double> magnitudes;
};
const std::vector<Prior> kPriors{
    {"rate_friction", 0, -0.01, 0.02, false, {-0.01, 0.01, 0.02}},
    {"fluid_drag", 0, 0, 1.3e-3, false, {0.65e-3, 1.3e-3}},
    {"partial_drainage", 0, 0, 6.5e-9, false, {3.25e-9, 6.5e-9}},
    {"compressibility", 0, 0, 1.0 / 6e8, false, {0.5 / 6e8, 1.0 / 6e8}},
    {"hertz_mindlin", 0, 0, 1, true, {1}},
};

Eigen::MatrixXd covariance() {
  Eigen::MatrixXd V = Eigen::MatrixXd::Constant(kN, kN, kRho * kModelSe * kModelSe);
  V.diagonal().setConstant(kModelSe * kModelSe + kLab * kLab);
  return V;
}

std::vector<Descriptor> descriptors() {
  Descriptor f{"ln_f", Eigen::VectorXd(kN)}, c{"CSR", Eigen::VectorXd(kN)}, dr{"Dr", Eigen::VectorXd::Constant(kN, 0.3)};
  for (long i = 0; i < kN; ++i) f.x(i) = std::log(kF[i]), c.x(i) = kCsr[i];
  return {f, c, dr};
}

// Signatures as measured: the shape plus the paired measurement's noise.
std::vector<Signature> measured_signatures(std::mt19937_64& rng) {
  std::normal_distribution<double> g(0, kSignatureSe);
  std::vector<Signature> out;
  for (const auto& p : kPriors) {
    Signature s{p.name, p.null_value, p.lo, p.hi, p.discrete, p.magnitudes, {}, {}};
    for (double m : p.magnitudes) {
      Eigen::VectorXd c = shape(p.name, m);
      for (long i = 0; i < kN; ++i) c(i) += g(rng);
      s.change.push_back(c);
      s.variance.push_back(Eigen::VectorXd::Constant(kN, kSignatureSe * kSignatureSe));
    }
    out.push_back(s);
  }
  return out;
}

// The residual of a model without the effect against data made with it: the data's ln N_L carries
// the effect's change, so r = -S(m*) + noise ~ N(0, V).
Eigen::VectorXd residual(const Eigen::VectorXd& truth_change, std::mt19937_64& rng) {
  const Eigen::LLT<Eigen::MatrixXd> L(covariance());
  std::normal_distribution<double> g(0, 1);
  Eigen::VectorXd z(kN);
  for (long i = 0; i < kN; ++i) z(i) = g(rng);
  return -truth_change + L.matrixL() * z;
}

struct Tally {
  std::map<std::string, int> kinds, named;
  int draws = 0;
  double magnitude_sum = 0;
  int magnitude_n = 0;
};

Tally run_case(const Eigen::VectorXd& truth_change, int draws, unsigned seed, const std::string& truth = "",
               bool free_level = false) {
  std::mt19937_64 rng(seed);
  Tally t;
  for (int d = 0; d < draws; ++d) {
    const auto sigs = measured_signatures(rng);
    const Verdict v = attribute(Residuals{residual(truth_change, rng), covariance()}, sigs, descriptors(), 2.0, 0.05,
                                free_level);
    ++t.kinds[v.kind];
    ++t.draws;
    if (v.kind == "effect" || v.kind == "ambiguous")
      for (const auto& n : v.names) ++t.named[n];
    if (v.kind == "effect" && v.names.front() == truth) t.magnitude_sum += v.magnitude, ++t.magnitude_n;
  }
  return t;
}

double clopper_pearson_upper(int x, int n) { return x >= n ? 1.0 : gsl_cdf_beta_Pinv(0.975, x + 1, n - x); }
double clopper_pearson_lower(int x, int n) { return x <= 0 ? 0.0 : gsl_cdf_beta_Pinv(0.025, x, n - x + 1); }

TEST(LoopAttribution, SignaturesOfTheCasesAreAtLeastFiveTimesTheNoise) {
  // The acceptance's premise, checked on the model itself: the largest |change| >= 1.5 = 5 x 0.3.
  EXPECT_GE(shape("rate_friction", 0.015).cwiseAbs().maxCoeff(), 1.5);
  EXPECT_GE(shape("partial_drainage", 5e-9).cwiseAbs().maxCoeff(), 1.5);
  EXPECT_GE(shape("hertz_mindlin", 1).cwiseAbs().maxCoeff(), 1.5);
  EXPECT_GE(shape("fluid_drag", 1.3e-3).cwiseAbs().maxCoeff(), 1.5);
}

TEST(LoopAttribution, NoiseOnlyDataAddNoEffectInMoreThanTenPercent) {
  // 500 noise-only draws: the loop may add an effect (verdict `effect`) in at most 10%, with the
  // Clopper-Pearson 95% upper bound at most 12% (issue 16, acceptance 2). Holm at 0.05 over the
  // level and two descriptor slopes bounds the family's false alarms near 5%; an effect needs
  // more than that (a candidate that beats the generic term by 2 in AICc).
  const Tally t = run_case(Eigen::VectorXd::Zero(kN), 500, 11);
  const int added = t.kinds.count("effect") ? t.kinds.at("effect") : 0;
  const int alarmed = t.draws - (t.kinds.count("none") ? t.kinds.at("none") : 0);
  for (const auto& [k, n] : t.kinds) std::printf("noise-only data: %s %d of %d\n", k.c_str(), n, t.draws);
  EXPECT_LE(clopper_pearson_upper(added, t.draws), 0.12) << added << " of " << t.draws;
  // The significance test itself holds its level: the family's rate within what 500 draws allow
  // at a true 5% (binomial upper 99.9% quantile of 500 at 0.05: about 42).
  EXPECT_LE(alarmed, 42) << alarmed << " of " << t.draws << " draws flagged a residual";
}

TEST(LoopAttribution, NoiseOnlyDataThroughTheEstimatesAddNoEffectInMoreThanTenPercent) {
  // The null case with the covariance estimated as the loop does, not given: per packing
  // ln N_L = mu_c + b_p + e, a packing effect b ~ N(0, 0.8^2) shared by every condition (the
  // loop's 8 packings), e ~ N(0, 0.3^2), censored at 30 cycles; the model's estimates, their se
  // and their correlation from loop/residuals; the data each condition's median over 8 packings of
  // its own (as liq synth makes them) times exp(N(0, 0.3^2)), its sigma_ln the noise and that
  // median's se. 500 draws: an effect added in <= 10%, Clopper-Pearson upper bound <= 12%.
  std::mt19937_64 rng(71);
  std::normal_distribution<double> g(0, 1);
  const double limit = std::log(30.0);
  auto ensemble = [&](const Eigen::VectorXd& mu, bool shared) {
    std::vector<std::vector<lab::ReplicaResult>> out(kN);
    std::vector<double> b(8);
    for (auto& x : b) x = 0.8 * g(rng);
    for (long c = 0; c < kN; ++c)
      for (int p = 0; p < 8; ++p) {
        const double bp = shared ? b[p] : 0.8 * g(rng);
        const double y = mu(c) + bp + 0.3 * g(rng);
        lab::ReplicaResult r;
        r.liquefied = y < limit;
        r.censored = !r.liquefied;
        r.N_L = std::exp(std::min(y, limit));
        out[c].push_back(r);
      }
    return out;
  };
  Eigen::VectorXd mu(kN);
  for (long c = 0; c < kN; ++c) mu(c) = std::log(8.0) - 6.0 * (kCsr[c] - 0.175);  // 5-12 cycles
  std::map<std::string, int> kinds;
  const int draws = 500;
  for (int d = 0; d < draws; ++d) {
    const auto model = ensemble(mu, true), data = ensemble(mu, false);
    std::vector<ConditionEstimate> m, y;
    for (long c = 0; c < kN; ++c) m.push_back(estimate_condition(model[c])), y.push_back(estimate_condition(data[c]));
    Residuals R{Eigen::VectorXd(kN), estimate_covariance(m)};
    for (long c = 0; c < kN; ++c) {
      const double sigma = std::sqrt(kLab * kLab + y[c].se * y[c].se);
      R.r(c) = m[c].ln_N - (y[c].ln_N + kLab * g(rng));
      R.V(c, c) += sigma * sigma;
    }
    ++kinds[attribute(R, measured_signatures(rng), descriptors()).kind];
  }
  for (const auto& [k, n] : kinds) std::printf("noise-only data through the estimates: %s %d of %d\n", k.c_str(), n, draws);
  const int added = kinds.count("effect") ? kinds["effect"] : 0;
  EXPECT_LE(added, draws / 10);
  EXPECT_LE(clopper_pearson_upper(added, draws), 0.12) << added << " of " << draws;
  // The residual tests hold their level with the estimated covariance: at most 10% flag anything
  // (their family's level is 5%; without the packings' covariance, 27% of these draws flag one).
  EXPECT_LE(draws - kinds["none"], draws / 10) << "flagged a residual";
}

TEST(LoopAttribution, NamesTheEffectThatMadeTheData) {
  // Data made with one candidate on: the verdict names it (effect, or ambiguous with it named;
  // rate friction's companion in ambiguity is viscous drag, the confusable pair) in >= 60% of
  // draws with the Clopper-Pearson lower bound >= 50%, and names another candidate in <= 5%.
  // The power is bounded by parsimony, not by the signal: a signature linear in one descriptor
  // (rate friction's in ln f, Hertz-Mindlin's in CSR) competes with the generic level-and-slope
  // term, which fits it as well with one parameter more; AICc gives the candidate about 2.4 on
  // average at n = 9 (Hertz, with none: about 4) against a margin of 2, so 70-80% is what 9
  // conditions can give (measured 69%, 75%, 79%). When named as the effect, the fitted
  // magnitude's mean is within 15% of the truth.
  struct Case {
    std::string name;
    double m;
  };
  for (const Case& c : {Case{"rate_friction", 0.015}, Case{"partial_drainage", 5e-9}, Case{"hertz_mindlin", 1.0}}) {
    const std::string companion = c.name == "rate_friction" ? "fluid_drag" : "";  // the confusable pair
    const Tally t = run_case(shape(c.name, c.m), 200, 21, c.name);
    for (const auto& [k, n] : t.kinds) std::printf("%s data: %s %d\n", c.name.c_str(), k.c_str(), n);
    for (const auto& [k, n] : t.named) std::printf("%s data: named %s %d\n", c.name.c_str(), k.c_str(), n);
    const int hit = t.named.count(c.name) ? t.named.at(c.name) : 0;
    EXPECT_GE(clopper_pearson_lower(hit, t.draws), 0.50) << c.name << ": named in " << hit << " of " << t.draws;
    EXPECT_GE(hit, int(0.6 * t.draws)) << c.name;
    for (const auto& [n, k] : t.named) {
      if (n != c.name && n != companion) {
        EXPECT_LE(k, int(0.05 * t.draws)) << c.name << " data named " << n << " in " << k << " draws";
      }
    }
    if (c.name != "hertz_mindlin") {
      ASSERT_GT(t.magnitude_n, 0) << c.name;
      EXPECT_NEAR(t.magnitude_sum / t.magnitude_n, c.m, 0.15 * c.m) << c.name;
    }
  }
}

TEST(LoopAttribution, TheConfusablePairIsNeverAThirdEffect) {
  // Viscous drag and rate friction both rise with ln f: data made with either may come out
  // ambiguous (both named) but never name a third candidate; the one that made them is named in
  // >= half the draws (the power of the test above).
  for (const auto& [name, m] : std::vector<std::pair<std::string, double>>{{"fluid_drag", 1.3e-3}, {"rate_friction", 0.015}}) {
    const Tally t = run_case(shape(name, m), 200, 31, name);
    for (const auto& [k, n] : t.kinds) std::printf("%s data: %s %d\n", name.c_str(), k.c_str(), n);
    for (const auto& [k, n] : t.named) std::printf("%s data: named %s %d\n", name.c_str(), k.c_str(), n);
    for (const auto& [n, k] : t.named) {
      if (n != "fluid_drag" && n != "rate_friction") {
        EXPECT_EQ(k, 0) << name << " data named " << n;
      }
    }
    const int hit = t.named.count(name) ? t.named.at(name) : 0;
    EXPECT_GE(hit, int(0.5 * t.draws)) << name << ": named in " << hit;
  }
}

TEST(LoopAttribution, AnEffectOutsideTheLibraryIsUnexplainedOrNone) {
  // A change the library cannot make (a grading change that flattens the CSR dependence, the
  // opposite of Hertz-Mindlin's sign, with a level shift): the verdict is unexplained or none in
  // >= 95% of draws.
  Eigen::VectorXd outside(kN);
  for (long c = 0; c < kN; ++c) outside(c) = 1.3 * (kCsr[c] - 0.175) / 0.025 + 0.5;
  const Tally t = run_case(outside, 200, 41);
  const int ok = (t.kinds.count("unexplained") ? t.kinds.at("unexplained") : 0) + (t.kinds.count("none") ? t.kinds.at("none") : 0);
  EXPECT_GE(ok, int(0.95 * t.draws)) << ok << " of " << t.draws;
}

TEST(LoopAttribution, ALevelShiftAloneIsNotAnEffect) {
  // A uniform shift of ln N_L (what an error of a base parameter gives) is significant, and the
  // level alone is the generic term's: no candidate can beat it by the margin, so it is never an
  // effect, not even compressibility at its prior's end, whose signature is nearly uniform and
  // fits a shift of -0.8 (the data 0.8 lower, the residual +0.8) as well as the level does.
  for (double shift : {1.5, -0.8}) {
    const Tally t = run_case(Eigen::VectorXd::Constant(kN, shift), 200, 51);
    for (const auto& [k, n] : t.kinds) std::printf("level shift %+.1f: %s %d\n", shift, k.c_str(), n);
    const int effect = t.kinds.count("effect") ? t.kinds.at("effect") : 0;
    EXPECT_LE(effect, int(0.05 * t.draws)) << "shift " << shift << ": " << effect;
  }
}

TEST(LoopAttribution, WithoutRecalibrationALevelIsNeverAnEffectAndShapesStillAre) {
  // What the loop runs today (no calibrated material): every candidate with a free level. A level
  // error of the base (+-0.62, Hertz-Mindlin's own near-uniform shift in bench/loop; -0.8,
  // compressibility's) is never an effect; data made with Hertz-Mindlin (whose CSR slope no
  // level gives) are still named in >= half the draws; noise-only data add an effect in <= 10%
  // (Clopper-Pearson upper <= 12%); a wrong candidate is named in <= 5%.
  for (double level : {0.62, -0.62, -0.8}) {
    const Eigen::VectorXd shift = Eigen::VectorXd::Constant(kN, level);
    const Tally t = run_case(shift, 200, 61, "", true);
    const int effect = t.kinds.count("effect") ? t.kinds.at("effect") : 0;
    EXPECT_LE(effect, int(0.05 * t.draws)) << "level " << shift(0) << ": " << effect;
  }
  const Tally null = run_case(Eigen::VectorXd::Zero(kN), 500, 62, "", true);
  const int added = null.kinds.count("effect") ? null.kinds.at("effect") : 0;
  EXPECT_LE(clopper_pearson_upper(added, null.draws), 0.12) << added;
  for (const auto& [name, m] : std::vector<std::pair<std::string, double>>{
           {"hertz_mindlin", 1.0}, {"partial_drainage", 5e-9}, {"rate_friction", 0.015}}) {
    const Tally t = run_case(shape(name, m), 200, 63, name, true);
    for (const auto& [k, n] : t.kinds) std::printf("free level, %s data: %s %d\n", name.c_str(), k.c_str(), n);
    const int hit = t.named.count(name) ? t.named.at(name) : 0;
    if (name == "hertz_mindlin") {
      EXPECT_GE(hit, t.draws / 2) << name;
    }
    for (const auto& [n, k] : t.named) {
      const bool pair = (name == "rate_friction" && n == "fluid_drag");
      if (n != name && !pair) {
        EXPECT_LE(k, int(0.05 * t.draws)) << name << " data named " << n;
      }
    }
  }
  std::printf("free level, noise-only data: effect %d of %d\n", added, null.draws);
}

TEST(LoopAttribution, HolmAdjustmentAndAiccAreTheTextbookOnes) {
  Residuals R{Eigen::VectorXd::Zero(4), Eigen::MatrixXd::Identity(4, 4)};
  EXPECT_NEAR(aicc(10.0, 2, 9), 10.0 + 4.0 + 12.0 / 6.0, 1e-12);
  EXPECT_TRUE(std::isinf(aicc(1.0, 3, 4)));
  // A residual exactly along a descriptor is found by that descriptor's test, not the level's.
  Descriptor d{"ln_f", Eigen::VectorXd(4)};
  d.x << -1, -0.3, 0.3, 1;
  R.r = 3.0 * d.x;
  R.V *= 0.09;
  const Diagnosis g = diagnose(R, {d});
  ASSERT_EQ(g.tests.size(), 2u);
  EXPECT_FALSE(g.tests[0].rejected);
  EXPECT_NEAR(g.tests[0].estimate, 0.0, 1e-12);
  EXPECT_TRUE(g.tests[1].rejected);
  EXPECT_NEAR(g.tests[1].estimate, 3.0, 1e-12);
  EXPECT_NEAR(g.tests[1].se, 0.3 / std::sqrt(d.x.squaredNorm()), 1e-12);
  // Holm's step-down by hand: p 0.01, 0.04, 0.03 -> 0.03, 0.06, 0.06 (3 x 0.01; 2 x 0.03;
  // 1 x 0.04 raised to the 0.06 before it), and one p of 0.6 in a family of 2 capped at 1.
  const auto h = holm_adjust({0.01, 0.04, 0.03});
  EXPECT_NEAR(h[0], 0.03, 1e-15);
  EXPECT_NEAR(h[1], 0.06, 1e-15);
  EXPECT_NEAR(h[2], 0.06, 1e-15);
  EXPECT_EQ(holm_adjust({0.6, 0.7}), (std::vector<double>{1.0, 1.0}));
}

}  // namespace
}  // namespace liq::loop
