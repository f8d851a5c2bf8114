// The response-surface fit of `liq calibrate --method surface` (loop/response_surface.hpp) on
// analytic forward models shaped like the seed paper's CU targets (peak q and initial modulus
// against a contact modulus E_c and the friction mu: d ln q/d mu ~ 6, d ln E_i/d mu ~ 1,
// d ln q/d E_c and d ln E_i/d E_c ~ 0.5 per 6e8 Pa): an exact one, recovered exactly; noisy
// ones whose noise is fresh at every evaluation (no two points smooth together, as when E_c
// re-prepares the packings), whose 95% intervals must cover the truth at their nominal rate
// (shown by simulation), with the noise independent between points and shared by them (common
// packings: the intercept then carries it, and leaving that out under-covers); and the requests
// it must refuse.
#include <gtest/gtest.h>

#include <cmath>
#include <array>
#include <cstdio>
#include <random>
#include <utility>

#include "loop/response_surface.hpp"

namespace liq::loop {
namespace {

const double kEc = 6e8, kMu = 0.6;
// ln y exactly linear in the parameters, so a plane is the model and only noise is estimated.
std::vector<double> truth_of(const std::vector<double>& p) {
  const double e = (p[0] - kEc) / kEc, f = p[1] - kMu;
  return {285e3 * std::exp(0.5 * e + 6.0 * f), 98e6 * std::exp(0.5 * e + 0.95 * f)};
}

// ln q concave in mu, as the DEM's is under one preparation friction (at E_c 3.45e8 over mu
// 0.20 -> 0.27 -> 0.33: +1.11, +0.59), ln E_i still linear; exactly a plane plus a square in mu.
// -d2 ln q / d mu2 / 2: the DEM's ~56 against its slope ~12.6 puts the top of ln q 0.7 above the
// target; here 8 against 6 puts it 0.65 above (along the modulus's constraint), and a plane
// through the design's three levels (0.175 apart) is 0.16 low in ln q at their centre.
const double kCurvature = 8.0;
std::vector<double> curved_of(const std::vector<double>& p) {
  const double e = (p[0] - kEc) / kEc, f = p[1] - kMu;
  return {285e3 * std::exp(0.5 * e + 6.0 * f - kCurvature * f * f), 98e6 * std::exp(0.5 * e + 0.95 * f)};
}

std::vector<FreeParameter> priors() { return {{"E_c", 2e8, 1.2e9, 6e8}, {"mu", 0.3, 1.0, 0.55}}; }

std::vector<Target> targets_at(const std::vector<double>& p, double cv, std::mt19937_64* rng = nullptr,
                               bool curved = false) {
  auto y = curved ? curved_of(p) : truth_of(p);
  std::normal_distribution<double> g(0, 1);
  if (rng)
    for (auto& v : y) v *= std::exp(cv * g(*rng));
  return {{"peak_q", y[0], cv * y[0]}, {"initial_modulus", y[1], cv * y[1]}};
}

TEST(ResponseSurface, ExactLogLinearModelIsRecoveredExactly) {
  const std::vector<double> p_true{7.2e8, 0.63};
  const auto model = [](const std::vector<double>& p) { return Prediction{truth_of(p), {0.0, 0.0}, {}}; };
  SurfaceDetail d;
  const CalibrationResult r = fit_response_surface(priors(), targets_at(p_true, 0.1), model, {}, &d);
  ASSERT_FALSE(r.refused) << r.reason;
  EXPECT_NEAR(r.value[0], p_true[0], 1e-6 * p_true[0]);
  EXPECT_NEAR(r.value[1], p_true[1], 1e-9);
  EXPECT_EQ(d.design.size(), 9u);
  EXPECT_EQ(r.trials.size(), 10u);  // the design and the check at the solution
  EXPECT_FALSE(d.extrapolated);
  EXPECT_NEAR(d.coefficients[0][2], 6.0 * 0.7, 1e-9);  // d ln q per design unit: 6 per unit mu times its prior width 0.7
  EXPECT_LT(r.chi2_after, 1e-12);
  // The intervals are the targets' 10% carried through the slopes: mu's sd from ln q's 0.1 and
  // ln E_i's 0.1 through the 2x2 inverse, about 0.02.
  EXPECT_GT(r.sd[1], 0.01);
  EXPECT_LT(r.sd[1], 0.04);
  EXPECT_LT(r.lo95[1], p_true[1]);
  EXPECT_GT(r.hi95[1], p_true[1]);
}

// A plane through a curved surface's three levels meets the targets where the model misses
// them; a square term along mu is the model and meets them exactly.
TEST(ResponseSurface, ASquareTermMeetsTargetsOnACurvedSurfaceWhereAPlaneMisses) {
  const std::vector<double> p_true{7.2e8, 0.63};
  const auto model = [](const std::vector<double>& p) { return Prediction{curved_of(p), {0.0, 0.0}, {}}; };
  const auto t = targets_at(p_true, 0.1, nullptr, true);
  const CalibrationResult plane = fit_response_surface(priors(), t, model);
  SurfaceOptions o;
  o.curved = {1};  // mu
  SurfaceDetail d;
  const CalibrationResult curved = fit_response_surface(priors(), t, model, o, &d);
  ASSERT_FALSE(plane.refused) << plane.reason;
  ASSERT_FALSE(curved.refused) << curved.reason;
  std::printf("plane: mu %.4f, check peak q %.1f kPa; curved: mu %.5f, check %.3f kPa (target %.3f)\n",
              plane.value[1], plane.after[0] / 1e3, curved.value[1], curved.after[0] / 1e3, t[0].value / 1e3);
  EXPECT_GT(std::abs(plane.after[0] / t[0].value - 1), 0.05) << "the curvature must matter for the test to mean anything";
  EXPECT_NEAR(curved.value[0], p_true[0], 1e-6 * p_true[0]);
  EXPECT_NEAR(curved.value[1], p_true[1], 1e-8);
  EXPECT_NEAR(curved.after[0], t[0].value, 1e-8 * t[0].value);
  ASSERT_EQ(d.coefficients[0].size(), 4u);  // 1, x1, x2, x2^2
  EXPECT_NEAR(d.coefficients[0][3], -kCurvature * 0.7 * 0.7, 1e-8);  // per design unit squared (prior width 0.7)
  EXPECT_NEAR(d.coefficients[1][3], 0.0, 1e-9);  // ln E_i is not curved
  EXPECT_GT(curved.sd[1], 0.0);
  EXPECT_LT(curved.lo95[1], p_true[1]);
  EXPECT_GT(curved.hi95[1], p_true[1]);
}

// A concave surface whose top is below the target does not reach it: refused, not its
// least-squares point.
TEST(ResponseSurface, ACurvedSurfaceBelowATargetIsRefused) {
  const auto model = [](const std::vector<double>& p) { return Prediction{curved_of(p), {0.0, 0.0}, {}}; };
  auto t = targets_at({7.2e8, 0.63}, 0.1, nullptr, true);
  t[0].value *= 3.0;  // above the top of ln q along the modulus's constraint (1.9x, at mu 0.92)
  t[0].sigma *= 3.0;
  SurfaceOptions o;
  o.curved = {1};
  const CalibrationResult r = fit_response_surface(priors(), t, model, o);
  EXPECT_TRUE(r.refused);
  EXPECT_NE(r.reason.find("does not reach the targets"), std::string::npos) << r.reason;
}

// Coverage over fits: each fit draws its targets (10% lab scatter) and its model noise.
// shared: the model's noise is one draw per fit, common to every design point (common
// packings), plus a small independent part; else independent at every point.
struct Coverage {
  int covered[2] = {0, 0}, fits = 0, refused = 0;
};
enum class Noise { independent, shared, blocks };  // blocks: shared by the points at one E_c (the DEM's)
Coverage coverage(Noise noise, bool common_packings, int fits, std::uint64_t seed, bool curved = false) {
  // curved: the model concave in mu, fitted with a square term along mu
  const bool shared = noise == Noise::shared;
  std::mt19937_64 rng(seed);
  std::normal_distribution<double> g(0, 1);
  const std::vector<double> p_true{6.6e8, 0.62};
  // ln-scale se of a point's ensemble mean, the DEM's on 8 packings of 600 spheres: 0.3-0.7 for
  // peak q, 0.07 for the initial modulus.
  // Under one preparation friction (the curved's case) 0.14 and 0.025.
  const double se[2] = {curved ? 0.14 : 0.35, curved ? 0.025 : 0.07};
  Coverage c;
  SurfaceOptions o;
  o.common_packings = common_packings;
  o.draws = 1000;
  if (curved) o.curved = {1};
  for (int k = 0; k < fits; ++k) {
    const auto t = targets_at(p_true, 0.1, &rng, curved);
    double delta[2] = {se[0] * g(rng), se[1] * g(rng)};  // this fit's packings, for each target
    std::vector<std::pair<double, std::array<double, 2>>> blocks;  // E_c -> its packings' deviations
    const auto model = [&](const std::vector<double>& p) {
      auto y = curved ? curved_of(p) : truth_of(p);
      double s[2];
      std::array<double, 2>* b = nullptr;
      if (noise == Noise::blocks) {
        for (auto& [ec, dev] : blocks)
          if (ec == p[0]) b = &dev;
        if (!b) blocks.push_back({p[0], {se[0] * g(rng), se[1] * g(rng)}}), b = &blocks.back().second;
      }
      for (int i = 0; i < 2; ++i) {
        // shared: the packings' deviation common to every point, and a fifth of it fresh at each;
        // blocks: the same, shared only by the points at this E_c
        const double common = shared ? delta[i] : b ? (*b)[std::size_t(i)] : 0.0;
        y[i] *= std::exp(noise == Noise::independent ? se[i] * g(rng) : common + 0.2 * se[i] * g(rng));
        s[i] = (noise == Noise::independent ? 1.0 : std::hypot(1.0, 0.2)) * se[i];
      }
      return Prediction{y, {s[0] * y[0], s[1] * y[1]}, {}};
    };
    o.seed = seed + std::uint64_t(k);
    const CalibrationResult r = fit_response_surface(priors(), t, model, o);
    if (r.refused) {
      if (c.refused == 0) std::printf("first refusal: %s\n", r.reason.c_str());
      ++c.refused;
      continue;
    }
    ++c.fits;
    for (int j = 0; j < 2; ++j) c.covered[j] += r.lo95[j] <= p_true[j] && p_true[j] <= r.hi95[j];
  }
  return c;
}

// 300 fits: a 95% interval's coverage has a Monte Carlo sd of 1.3%, so [90%, 99%] is nominal
// within about 3.5 sd below and 3 above.
double rate(const Coverage& c, int j) { return double(c.covered[j]) / std::max(1, c.fits); }
void print(const char* what, const Coverage& c) {
  std::printf("%s: %d fitted, %d refused; coverage E_c %.1f%%, mu %.1f%%\n", what, c.fits, c.refused,
              100 * rate(c, 0), 100 * rate(c, 1));
}

// 300 fits: a 95% interval's coverage has a Monte Carlo sd of 1.3%, so [90%, 99%] is nominal
// within about 3.5 sd below and 3 above; a conservative setting is held to >= 90% only.
// Independent noise (every point its own packings) with the intercept term off: nominal.
TEST(ResponseSurface, IntervalsCoverAtTheirNominalRateWithIndependentNoise) {
  const Coverage c = coverage(Noise::independent, false, 300, 11);
  print("independent noise, no intercept term", c);
  ASSERT_GE(c.fits, 270) << c.refused << " refused";
  for (int j = 0; j < 2; ++j) {
    EXPECT_GE(rate(c, j), 0.90) << "parameter " << j;
    EXPECT_LE(rate(c, j), 0.99) << "parameter " << j;
  }
}

// Noise shared by every point (common packings, a fifth fresh): the intercept term is needed.
TEST(ResponseSurface, CommonPackingsEnterTheInterceptOrTheIntervalsUnderCover) {
  const Coverage with = coverage(Noise::shared, true, 300, 12);
  const Coverage without = coverage(Noise::shared, false, 300, 12);
  print("shared noise", with);
  print("shared noise without the intercept term", without);
  ASSERT_GE(with.fits, 280) << with.refused << " refused";
  for (int j = 0; j < 2; ++j) {
    EXPECT_GE(rate(with, j), 0.90) << "parameter " << j;
    EXPECT_LE(rate(with, j), 0.995) << "parameter " << j;
  }
  EXPECT_LT(std::min(rate(without, 0), rate(without, 1)), 0.85) << "the shared noise must matter for the test to mean anything";
}

// The shipped setting (the intercept term on) on the DEM's own structure, where the points at
// one E_c share packings and the others do not, and on independent noise: conservative, never
// below nominal.
TEST(ResponseSurface, TheShippedSettingIsConservativeOnTheDemsStructure) {
  const Coverage blocks = coverage(Noise::blocks, true, 300, 13);
  const Coverage independent = coverage(Noise::independent, true, 300, 14);
  print("blocks of E_c, shipped setting", blocks);
  print("independent noise, shipped setting", independent);
  for (const Coverage* c : {&blocks, &independent}) {
    ASSERT_GE(c->fits, 270) << c->refused << " refused";
    for (int j = 0; j < 2; ++j) EXPECT_GE(rate(*c, j), 0.90) << "parameter " << j;
  }
}

// A square term's intervals on the curved model, with the shipped setting: four coefficients
// per target from nine noisy points, carried through Gauss-Newton per draw.
// With the intercept term off and independent noise (where the plane's intervals are nominal)
// both sides are held: an interval that the draws at the top made too wide, or too short, fails.
TEST(ResponseSurface, ACurvedSurfacesIntervalsCoverOnACurvedModel) {
  const Coverage nominal = coverage(Noise::independent, false, 300, 17, true);
  const Coverage independent = coverage(Noise::independent, true, 300, 15, true);
  const Coverage blocks = coverage(Noise::blocks, true, 300, 16, true);
  print("curved in mu, independent noise, no intercept term", nominal);
  print("curved in mu, independent noise, shipped setting", independent);
  print("curved in mu, blocks of E_c, shipped setting", blocks);
  for (const Coverage* c : {&nominal, &independent, &blocks}) {
    ASSERT_GE(c->fits, 270) << c->refused << " refused";
    for (int j = 0; j < 2; ++j) EXPECT_GE(rate(*c, j), 0.90) << "parameter " << j;
  }
  for (int j = 0; j < 2; ++j) EXPECT_LE(rate(nominal, j), 0.99) << "parameter " << j;
}

TEST(ResponseSurface, RefusesAParameterNoTargetRespondsTo) {
  const auto model = [](const std::vector<double>& p) {
    auto y = truth_of({p[0], kMu});  // mu does nothing
    return Prediction{y, {0.35 * y[0], 0.07 * y[1]}, {}};
  };
  std::mt19937_64 rng(3);
  std::normal_distribution<double> g(0, 1);
  const auto noisy = [&](const std::vector<double>& p) {
    Prediction y = model(p);
    y.value[0] *= std::exp(0.35 * g(rng));
    y.value[1] *= std::exp(0.07 * g(rng));
    return y;
  };
  const CalibrationResult r = fit_response_surface(priors(), targets_at({6e8, 0.6}, 0.1), noisy);
  EXPECT_TRUE(r.refused);
  EXPECT_TRUE(r.ill_posed);
  EXPECT_NE(r.reason.find("'mu'"), std::string::npos) << r.reason;
}

TEST(ResponseSurface, RefusesMoreParametersThanTargets) {
  const auto model = [](const std::vector<double>& p) { return Prediction{{truth_of(p)[0]}, {0.0}, {}}; };
  const auto t = targets_at({6e8, 0.6}, 0.1);
  const CalibrationResult r = fit_response_surface(priors(), {t[0]}, model);
  EXPECT_TRUE(r.refused);
  EXPECT_NE(r.reason.find("2 parameters are free but only 1"), std::string::npos) << r.reason;
}

TEST(ResponseSurface, TargetsBeyondThePriorAreReportedAtTheBestPointInside) {
  const auto model = [](const std::vector<double>& p) { return Prediction{truth_of(p), {0.0, 0.0}, {}}; };
  const CalibrationResult r = fit_response_surface(priors(), targets_at({6e8, 1.3}, 0.1), model);
  EXPECT_TRUE(r.refused);
  EXPECT_FALSE(r.ill_posed);
  EXPECT_NE(r.reason.find("outside the prior: mu = 1.3"), std::string::npos) << r.reason;
  EXPECT_DOUBLE_EQ(r.value[1], 1.0);  // clipped to the prior's edge, where the model was checked
}

}  // namespace
}  // namespace liq::loop
