#include "stats/coverage.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_integration.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_roots.h>

#include <chrono>
#include <cmath>
#include <cstdio>
#include <functional>
#include <limits>
#include <memory>

#include "stats/censored_lognormal.hpp"
#include "stats/hash.hpp"
#include "stats/lognormal_gof.hpp"
#include "stats/median_life.hpp"
#include "stats/mixed_resistance_curve.hpp"
#include "stats/random.hpp"

namespace liq::stats {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kEulerGamma = 0.57721566490153286061;

double trampoline(double x, void* p) { return (*static_cast<std::function<double(double)>*>(p))(x); }

// Root of f on [lo, hi] (a sign change) by Brent's method.
double solve(std::function<double(double)> f, double lo, double hi) {
  gsl_function F{&trampoline, &f};
  std::unique_ptr<gsl_root_fsolver, void (*)(gsl_root_fsolver*)> s(gsl_root_fsolver_alloc(gsl_root_fsolver_brent),
                                                                   &gsl_root_fsolver_free);
  gsl_root_fsolver_set(s.get(), &F, lo, hi);
  double r = 0.5 * (lo + hi);
  for (int it = 0; it < 200; ++it) {
    if (gsl_root_fsolver_iterate(s.get())) break;
    r = gsl_root_fsolver_root(s.get());
    if (gsl_root_test_interval(gsl_root_fsolver_x_lower(s.get()), gsl_root_fsolver_x_upper(s.get()), 1e-12, 0) ==
        GSL_SUCCESS)
      break;
  }
  return r;
}

// The packing effect of the Weibull cell: s (G + gamma), G = ln E, E ~ Exp(1) (a min-Gumbel,
// mean -gamma, sd pi/sqrt 6), so exp(u) is Weibull with shape 1/s and sd(u) = tau.
double weibull_scale(const CoverageDesign& d) { return d.tau * std::sqrt(6.0) / M_PI; }

// P(u + e <= t): closed form for the normal cell; for the Weibull cell
// E_E[Phi((t - s (ln E + gamma)) / sigma)], integrated over E with QAGIU.
double effect_cdf(double t, const CoverageDesign& d, bool weibull) {
  if (!weibull) return gsl_cdf_ugaussian_P(t / std::hypot(d.tau, d.sigma));
  const double s = weibull_scale(d);
  std::function<double(double)> f = [&](double e) {
    return std::exp(-e) * gsl_cdf_ugaussian_P((t - s * (std::log(e) + kEulerGamma)) / d.sigma);
  };
  gsl_function F{&trampoline, &f};
  std::unique_ptr<gsl_integration_workspace, void (*)(gsl_integration_workspace*)> w(
      gsl_integration_workspace_alloc(200), &gsl_integration_workspace_free);
  double r = 0, err = 0;
  gsl_integration_qagiu(&F, 0.0, 1e-12, 1e-10, 200, w.get(), &r, &err);
  return r;
}

struct Truth {
  double alpha, beta, offset, ln_limit;  // offset: median of u + e
};

Truth truth_of(const CoverageCell& cell, const CoverageDesign& d) {
  Truth t;
  t.beta = -1.0 / d.b;
  t.alpha = std::log(15.0) - t.beta * std::log(d.crr15);
  t.offset = cell.weibull ? solve([&](double v) { return effect_cdf(v, d, true) - 0.5; }, -10, 10) : 0.0;
  t.ln_limit = kInf;
  if (cell.censored > 0) {
    auto censored = [&](double ln_limit) {
      double p = 0;
      for (double c : d.csr) p += 1 - effect_cdf(ln_limit - (t.alpha + t.beta * std::log(c)), d, cell.weibull);
      return p / double(d.csr.size()) - cell.censored;
    };
    t.ln_limit = solve(censored, -20, 40);
  }
  return t;
}

}  // namespace

void Tally::add(double truth, double lo, double hi) {
  ++n;
  if (lo > truth)
    ++low;
  else if (hi < truth)
    ++high;
  else
    ++covered;
}

void Tally::merge(const Tally& o) {
  n += o.n, covered += o.covered, low += o.low, high += o.high, unbounded += o.unbounded, skipped += o.skipped;
}

std::vector<CoverageCell> coverage_grid() {
  std::vector<CoverageCell> g;
  for (int J : {4, 8, 12})
    for (double c : {0.0, 0.25, 0.5}) g.push_back({J, c, false, false});
  return g;
}

CellResult run_coverage_cell(const CoverageCell& cell, int draws, std::uint64_t seed, const CoverageDesign& d) {
  const auto t0 = std::chrono::steady_clock::now();
  gsl_set_error_handler_off();
  CellResult r;
  r.cell = cell;
  const Truth t = truth_of(cell, d);
  r.cycle_limit = std::exp(t.ln_limit);
  const double s_weibull = weibull_scale(d), ln15 = std::log(15.0);
  const double crr15_true = std::exp((ln15 - t.alpha - t.offset) / t.beta);
  const std::size_t L = d.csr.size(), J = std::size_t(cell.packings);
  const std::uint64_t cell_key =
      hash64("coverage " + std::to_string(cell.packings) + " " + std::to_string(int(std::lround(100 * cell.censored))) +
             (cell.weibull ? " weibull" : " lognormal"));
  long censored = 0, total = 0;
  for (int k = 0; k < draws; ++k) {
    const std::uint64_t draw_seed = finalise(seed ^ cell_key ^ finalise(std::uint64_t(k) + 1));
    Random rng(draw_seed);
    std::vector<double> csr, N;
    std::vector<bool> cens;
    std::vector<long> packing;
    std::vector<std::vector<double>> y_level(L);
    std::vector<std::vector<bool>> c_level(L);
    for (std::size_t j = 0; j < J; ++j) {
      const double u = cell.weibull ? s_weibull * (std::log(gsl_ran_exponential(rng.get(), 1.0)) + kEulerGamma)
                                    : rng.normal(0, d.tau);
      for (std::size_t l = 0; l < L; ++l) {
        const double y = t.alpha + t.beta * std::log(d.csr[l]) + u + rng.normal(0, d.sigma);
        const bool c = y > t.ln_limit;
        const double obs = c ? t.ln_limit : y;
        csr.push_back(d.csr[l]), N.push_back(std::exp(obs)), cens.push_back(c), packing.push_back(long(j));
        y_level[l].push_back(obs), c_level[l].push_back(c);
        censored += c ? 1 : 0, ++total;
      }
    }
    for (std::size_t l = 0; l < L; ++l) {  // (i) each condition's median N_L
      const MedianLife m = median_life(y_level[l], c_level[l], d.level);
      const double truth = t.alpha + t.beta * std::log(d.csr[l]) + t.offset;
      const bool unbounded = !std::isfinite(m.ln_median.lo) || !std::isfinite(m.ln_median.hi);
      r.median.add(truth, m.ln_median.lo, m.ln_median.hi);
      r.median.unbounded += unbounded ? 1 : 0;
      Tally& part = m.fit.ok ? r.median_fit : r.median_order;
      part.add(truth, m.ln_median.lo, m.ln_median.hi);
      part.unbounded += unbounded ? 1 : 0;
      if (cell.gof) {
        const GoodnessOfFit g = lognormal_gof(y_level[l], c_level[l], finalise(draw_seed + l + 1));
        if (std::isfinite(g.p_value)) ++r.gof_tests, r.gof_rejections += g.p_value < 0.05 ? 1 : 0;
      }
    }
    const MixedCurve c = fit_mixed_resistance_curve(csr, N, cens, packing, d.level, d.band);  // (ii) b, (iii) CRR15
    if (!c.ok) {
      ++r.b.skipped, ++r.crr15.skipped;
      continue;
    }
    r.b.add(d.b, c.b.lo, c.b.hi);
    r.b.unbounded += c.b.lo > 0 && std::isfinite(c.b.hi) ? 0 : 1;
    r.crr15.add(crr15_true, c.crr15.lo, c.crr15.hi);
    r.crr15.unbounded += c.crr15.lo > 0 && std::isfinite(c.crr15.hi) ? 0 : 1;
    for (std::size_t k = 0; k < c.band.size(); ++k) {  // (iv) the band, point by point
      const double truth = std::exp((std::log(c.band_N[k]) - t.alpha - t.offset) / t.beta);
      r.band.add(truth, c.band[k].lo, c.band[k].hi);
      r.band.unbounded += c.band[k].lo > 0 && std::isfinite(c.band[k].hi) ? 0 : 1;
    }
  }
  r.censored = total ? double(censored) / double(total) : 0;
  r.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return r;
}

ConditionCoverage one_condition_coverage(int n, double censored, int draws, std::uint64_t seed) {
  ConditionCoverage r;
  r.n = n, r.censored = censored;
  const double limit = censored > 0 ? gsl_cdf_ugaussian_Qinv(censored) : kInf;
  const std::uint64_t key = hash64("condition " + std::to_string(n) + " " + std::to_string(int(std::lround(100 * censored))));
  std::vector<double> y(static_cast<std::size_t>(n));
  std::vector<bool> c(static_cast<std::size_t>(n));
  for (int k = 0; k < draws; ++k) {
    Random rng(finalise(seed ^ key ^ finalise(std::uint64_t(k) + 1)));
    long d = 0;
    for (int i = 0; i < n; ++i) {
      const double v = rng.normal(0, 1);
      c[i] = v > limit, y[i] = std::min(v, limit), d += c[i] ? 0 : 1;
    }
    if (d < 2) {
      ++r.events_df.skipped, ++r.replicas_df.skipped;
      continue;
    }
    const LogMedianInterval a = censored_lognormal_interval(y, c);
    const LogMedianInterval b = d == n ? a : censored_normal_profile_interval(y, c, double(n - 1));
    if (a.ok) r.events_df.add(0.0, a.mu.lo, a.mu.hi);
    if (b.ok) r.replicas_df.add(0.0, b.mu.lo, b.mu.hi);
  }
  return r;
}

namespace {

std::string row(const char* name, const Tally& t) {
  char buf[160];
  std::snprintf(buf, sizeof buf, "  %-7s %6.1f%%  truth below %4.1f%%  above %4.1f%%  unbounded %4ld  skipped %4ld  (n %ld)\n",
                name, 100 * t.coverage(), 100 * t.low_rate(), 100 * t.high_rate(), t.unbounded, t.skipped, t.n);
  return buf;
}

}  // namespace

std::string coverage_report(const std::vector<CellResult>& cells, const CoverageCriteria& k, bool& pass) {
  std::string out;
  char buf[200];
  Tally pooled[3], pooled_band;
  bool cells_ok = true;
  std::string failures;
  for (const auto& c : cells) {
    std::snprintf(buf, sizeof buf, "%s cell: %d packings, %.0f%% censored target (%.1f%% seen), cycle limit %.4g, %.1f s\n",
                  c.cell.weibull ? "Weibull" : "log-normal", c.cell.packings, 100 * c.cell.censored, 100 * c.censored,
                  c.cycle_limit, c.seconds);
    out += buf;
    out += row("median", c.median) + row(" | fit", c.median_fit) + row(" | order", c.median_order) + row("b", c.b) +
           row("CRR15", c.crr15) + (c.band.n ? row("band", c.band) : std::string());
    if (c.gof_tests > 0) {
      std::snprintf(buf, sizeof buf, "  GOF     rejects %.1f%% of %ld conditions at the 5%% level\n",
                    100.0 * double(c.gof_rejections) / double(c.gof_tests), c.gof_tests);
      out += buf;
    }
    if (c.cell.weibull) continue;
    pooled_band.merge(c.band);
    const Tally* t[3] = {&c.median, &c.b, &c.crr15};
    const char* names[3] = {"median", "b", "CRR15"};
    for (int q = 0; q < 3; ++q) {
      pooled[q].merge(*t[q]);
      if (t[q]->n == 0 || t[q]->coverage() < k.cell_min || t[q]->low_rate() > k.cell_tail_max ||
          t[q]->high_rate() > k.cell_tail_max) {
        cells_ok = false;
        std::snprintf(buf, sizeof buf,
                      "  FAIL: %s coverage %.1f%% (min %.0f%%), tails %.1f%%/%.1f%% (max %.1f%%) in the %d-packing %.0f%% cell\n",
                      names[q], 100 * t[q]->coverage(), 100 * k.cell_min, 100 * t[q]->low_rate(),
                      100 * t[q]->high_rate(), 100 * k.cell_tail_max, c.cell.packings, 100 * c.cell.censored);
        failures += buf;
      }
    }
  }
  out += "pooled over the log-normal cells:\n";
  out += row("median", pooled[0]) + row("b", pooled[1]) + row("CRR15", pooled[2]);
  if (pooled_band.n) out += row("band", pooled_band) + "  (band: pointwise over its 13 points per fit; reported, not judged)\n";
  bool pooled_ok = true;
  const char* names[3] = {"median", "b", "CRR15"};
  for (int q = 0; q < 3; ++q) {
    const Tally& t = pooled[q];
    const bool ok = t.n > 0 && t.coverage() >= k.pooled_lo && t.coverage() <= k.pooled_hi && t.low_rate() <= k.tail_max &&
                    t.high_rate() <= k.tail_max;
    if (!ok) {
      std::snprintf(buf, sizeof buf, "  FAIL: pooled %s coverage %.1f%% (window %.0f-%.0f%%), tails %.1f%%/%.1f%% (max %.1f%%)\n",
                    names[q], 100 * t.coverage(), 100 * k.pooled_lo, 100 * k.pooled_hi, 100 * t.low_rate(),
                    100 * t.high_rate(), 100 * k.tail_max);
      failures += buf;
    }
    pooled_ok = pooled_ok && ok;
  }
  pass = cells_ok && pooled_ok;
  std::snprintf(buf, sizeof buf,
                "criteria: pooled coverage %.0f-%.0f%% with each tail <= %.1f%%; every cell >= %.0f%% with each tail <= %.1f%%: %s\n",
                100 * k.pooled_lo, 100 * k.pooled_hi, 100 * k.tail_max, 100 * k.cell_min, 100 * k.cell_tail_max,
                pass ? "PASS" : "FAIL");
  out += failures + buf;
  return out;
}

}  // namespace liq::stats
