#include "stats/mixed_resistance_curve.hpp"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_roots.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <map>
#include <memory>
#include <set>

#include "stats/censored_lognormal.hpp"
#include "stats/censored_mixed.hpp"

namespace liq::stats {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

struct Data {
  std::vector<double> x, y;  // ln CSR, ln N
  std::vector<bool> censored;
  std::vector<long> packing;
};

// Profile fits are warm-started from the last point of the same profile and stop at
// |gradient| < 1e-4: the log-likelihood is then within ~1e-9 of its constrained maximum.
MixedFit constrained_fit(const std::vector<std::vector<double>>& x, const std::vector<double>& y, const Data& d,
                         const MixedFit& warm) {
  MixedOptions o;
  o.start = warm.ok ? &warm : nullptr;
  o.tolerance = 1e-4;
  return fit_censored_mixed(x, y, d.censored, d.packing, o);
}

// max over (alpha, sigma, tau) with beta fixed: the offset beta x moves into the response
// (censoring thresholds move with it).
struct BetaProfile {
  const Data& d;
  MixedFit warm;
  double operator()(double beta) {
    std::vector<double> y(d.y.size());
    for (std::size_t i = 0; i < y.size(); ++i) y[i] = d.y[i] - beta * d.x[i];
    const MixedFit f = constrained_fit(std::vector<std::vector<double>>(y.size(), {1.0}), y, d, warm);
    if (f.ok) warm = f;
    return f.ok ? f.log_likelihood : kNaN;
  }
};

// max over (beta, sigma, tau) with c = ln CSR at N_L = N_t fixed: alpha = ln N_t - beta c, so
// ln N = ln N_t + beta (x - c).
struct CsrProfile {
  const Data& d;
  double ln_target;
  MixedFit warm;
  double operator()(double c) {
    std::vector<std::vector<double>> x(d.y.size(), {0.0});
    std::vector<double> y(d.y.size());
    for (std::size_t i = 0; i < y.size(); ++i) x[i][0] = d.x[i] - c, y[i] = d.y[i] - ln_target;
    const MixedFit f = constrained_fit(x, y, d, warm);
    if (f.ok) warm = f;
    return f.ok ? f.log_likelihood : kNaN;
  }
};

double root_trampoline(double v, void* p) { return (*static_cast<std::function<double(double)>*>(p))(v); }

// Edge of the profile interval {v : 2 (l_hat - l_p(v)) <= T(v)} on side dir (-1, +1) of v_hat
// (T depends on v where the test of each v has its own df): the root deviance is near-linear
// in v, so each trial extrapolates it to sqrt(T); Brent's method finishes on the bracket.
// Unbounded (dir * inf) beyond v_hat +- cap.
double edge(const std::function<double(double)>& lp, double l_hat, double v_hat, double se, int dir,
            const std::function<double(double)>& T, double cap) {
  const double rt = std::sqrt(T(v_hat));
  std::vector<std::pair<double, double>> seen = {{v_hat, -rt}};  // GSL re-evaluates the bracket ends
  double last = kNaN;
  std::function<double(double)> excess = [&](double v) {
    for (const auto& [x, e] : seen)
      if (x == v) return last = e;
    const double l = lp(v);
    // No constrained fit is treated as outside.
    const double e = std::isfinite(l) ? std::sqrt(std::max(0.0, 2 * (l_hat - l))) - std::sqrt(T(v)) : kInf;
    seen.emplace_back(v, e);
    return last = e;
  };
  double inside = v_hat, step = std::min(se * rt, cap), outside = kNaN;
  for (int k = 0; k < 60; ++k) {
    const double v = v_hat + dir * step, e = excess(v);
    if (e >= 0) {
      outside = v;
      break;
    }
    inside = v;
    if (step >= cap) return dir * kInf;  // still inside at the cap
    const double r = e + rt;             // about the root deviance at v, below sqrt(T)
    step = std::min(cap, step * std::clamp(1.1 * rt / std::max(r, 1e-3), 1.5, 4.0));
  }
  if (std::isnan(outside)) return dir * kInf;
  gsl_function f{&root_trampoline, &excess};
  std::unique_ptr<gsl_root_fsolver, void (*)(gsl_root_fsolver*)> s(gsl_root_fsolver_alloc(gsl_root_fsolver_brent),
                                                                   &gsl_root_fsolver_free);
  gsl_root_fsolver_set(s.get(), &f, std::min(inside, outside), std::max(inside, outside));
  double r = 0.5 * (inside + outside);
  // Stop at |root deviance - sqrt(T)| < 1e-3: the deviance then within ~0.01 of T.
  for (int it = 0; it < 50; ++it) {
    if (gsl_root_fsolver_iterate(s.get())) break;
    r = gsl_root_fsolver_root(s.get());  // Brent's latest point, where `last` was evaluated
    if (std::abs(last) < 1e-3 ||
        gsl_root_test_interval(gsl_root_fsolver_x_lower(s.get()), gsl_root_fsolver_x_upper(s.get()), 1e-4 * se, 0) ==
            GSL_SUCCESS)
      break;
  }
  return r;
}

// Satterthwaite df of the fitted mean at ln CSR = c: a between-packing part (tau^2 + sigma^2/m)/J
// on nu_b df and a within-packing slope part (c - x_bar)^2 sigma^2 / S_xx on nu_w df.
double satterthwaite(double c, double x_bar, double sxx, double m_bar, double J, double tau, double sigma, double nu_b,
                     double nu_w) {
  const double vb = (tau * tau + sigma * sigma / m_bar) / J;
  const double vw = sxx > 0 ? (c - x_bar) * (c - x_bar) * sigma * sigma / sxx : 0.0;
  return (vb + vw) * (vb + vw) / (vb * vb / nu_b + vw * vw / nu_w);
}

}  // namespace

MixedCurve fit_mixed_resistance_curve(const std::vector<double>& csr, const std::vector<double>& N,
                                      const std::vector<bool>& censored, const std::vector<long>& packing,
                                      double level, bool with_band) {
  MixedCurve c;
  c.method = "none";
  const double nan = kNaN;
  c.a = c.b = c.crr15 = {nan, nan, nan};
  const std::size_t n = csr.size();
  if (N.size() != n || censored.size() != n || packing.size() != n) return c;
  c.levels = int(std::set<double>(csr.begin(), csr.end()).size());
  c.packings = int(std::set<long>(packing.begin(), packing.end()).size());
  if (c.levels < 2) return c;
  gsl_set_error_handler_off();

  Data d;
  d.censored = censored, d.packing = packing;
  double n_lo = 1e300, n_hi = -1e300;
  std::vector<std::vector<double>> X;
  for (std::size_t i = 0; i < n; ++i) {
    d.x.push_back(std::log(csr[i]));
    d.y.push_back(std::log(N[i]));
    X.push_back({1.0, d.x.back()});
    n_hi = std::max(n_hi, N[i]);
    if (!censored[i]) n_lo = std::min(n_lo, N[i]);
  }
  // Degrees of freedom from the uncensored counts (see the header).
  std::map<long, std::vector<std::size_t>> members;
  for (std::size_t i = 0; i < n; ++i) members[packing[i]].push_back(i);
  double events = 0, J_events = 0, sxx = 0, x_bar = 0;
  for (const auto& [id, idx] : members) {
    double xm = 0, e = 0;
    for (std::size_t i : idx) xm += d.x[i], e += censored[i] ? 0 : 1;
    xm /= double(idx.size());
    for (std::size_t i : idx) sxx += (d.x[i] - xm) * (d.x[i] - xm);
    events += e, J_events += e > 0 ? 1 : 0;
  }
  for (double v : d.x) x_bar += v;
  x_bar /= double(n);
  const double J = double(members.size()), m_bar = double(n) / J;
  // Without two liquefied responses in some packing beyond the slope's own, nothing separates
  // sigma from tau: sigma -> 0 fits them exactly (no finite MLE), as for one condition.
  if (events - J_events - 1 < 1) return c;
  const double nu_w = events - J_events - 1, nu_b = std::max(1.0, J_events - 1);
  c.df_within = nu_w;

  MixedOptions o;
  o.covariance = true;
  const MixedFit f = fit_censored_mixed(X, d.y, censored, packing, o);
  if (!f.ok || !(f.beta[1] < 0)) return c;  // resistance must fall with CSR for a curve to exist
  c.alpha = f.beta[0], c.beta = f.beta[1], c.tau = f.tau, c.sigma = f.sigma, c.log_likelihood = f.log_likelihood;
  c.crr15_extrapolated = !(15.0 >= n_lo && 15.0 <= n_hi);
  const double T_beta = profile_threshold(nu_w, level);

  // Wald standard errors only scale the first trial steps.
  const auto& V = f.cov;
  const bool have_cov = !V.empty();
  const double se_beta = have_cov ? std::sqrt(V[1][1]) : 0.1 * std::abs(c.beta);
  auto se_c = [&](double cc) {  // delta method for c = (ln N_t - alpha)/beta
    if (!have_cov) return 0.1;
    const double ga = -1 / c.beta, gb = -cc / c.beta;
    return std::sqrt(std::max(1e-12, ga * ga * V[0][0] + gb * gb * V[1][1] + 2 * ga * gb * V[0][1]));
  };

  // b = -1/beta from beta's profile; beta's upper edge at or above 0 leaves b unbounded above.
  {
    BetaProfile lp{d, f};
    lp.warm.beta = {c.alpha};
    const double cap = 100 * se_beta + 10 * std::abs(c.beta);
    auto T = [&](double) { return T_beta; };
    const double lo = edge(std::ref(lp), f.log_likelihood, c.beta, se_beta, -1, T, cap);
    lp.warm = f, lp.warm.beta = {c.alpha};
    const double l0 = lp(0.0);  // is beta = 0 inside?
    double hi = 0;
    if (!(std::isfinite(l0) && 2 * (f.log_likelihood - l0) <= T_beta)) {
      lp.warm = f, lp.warm.beta = {c.alpha};
      hi = edge(std::ref(lp), f.log_likelihood, c.beta, se_beta, +1, T, -c.beta);
    }
    const double b = -1 / c.beta;
    c.b = {b, std::isfinite(lo) ? -1 / lo : 0.0, hi < 0 ? -1 / hi : kInf};
  }
  // ln CSR at N_L = N_t by its own profile: CRR15 (N_t = 15) and a (N_t = 1). Each c is tested
  // with the df of the fitted mean at ln CSR = c.
  auto csr_interval = [&](double ln_target, double& df) {
    const double chat = (ln_target - c.alpha) / c.beta, se = se_c(chat), cap = 10.0;  // e^10: unbounded
    df = satterthwaite(chat, x_bar, sxx, m_bar, J, c.tau, c.sigma, nu_b, nu_w);
    auto T = [&](double cc) {
      return profile_threshold(satterthwaite(cc, x_bar, sxx, m_bar, J, c.tau, c.sigma, nu_b, nu_w), level);
    };
    CsrProfile lp{d, ln_target, f};
    lp.warm.beta = {c.beta};
    const double lo = edge(std::ref(lp), f.log_likelihood, chat, se, -1, T, cap);
    lp.warm = f, lp.warm.beta = {c.beta};
    const double hi = edge(std::ref(lp), f.log_likelihood, chat, se, +1, T, cap);
    return Interval{std::exp(chat), std::exp(lo), std::exp(hi)};  // exp(-inf) = 0
  };
  c.crr15 = csr_interval(std::log(15.0), c.df_crr15);
  c.a = csr_interval(0.0, c.df_a);
  for (int k = 0; with_band && k < kBandPoints; ++k) {
    const double lo = std::log(0.5 * n_lo), hi = std::log(2 * n_hi);
    const double ln_N = lo + (hi - lo) * double(k) / double(kBandPoints - 1);
    double df = 0;
    c.band_N.push_back(std::exp(ln_N));
    c.band.push_back(csr_interval(ln_N, df));
  }
  c.method = "profile";
  c.ok = true;
  return c;
}

}  // namespace liq::stats
