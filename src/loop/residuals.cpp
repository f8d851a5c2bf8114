#include "loop/residuals.hpp"

#include <cmath>

#include "stats/censored_lognormal.hpp"
#include "stats/intervals.hpp"

namespace liq::loop {

ConditionEstimate estimate_condition(const std::vector<lab::ReplicaResult>& replicas) {
  ConditionEstimate e;
  std::vector<double> y;
  std::vector<bool> cens;
  for (const auto& r : replicas) {
    ++e.n;
    const bool usable = r.status == "ok" && (r.liquefied || r.censored) && r.N_L > 0;
    if (!usable) {
      ++e.failed;
      e.y.push_back(std::nan(""));
      e.censored_at.push_back(false);
      continue;
    }
    e.liquefied += r.liquefied ? 1 : 0;
    e.censored += r.censored ? 1 : 0;
    e.flow_first_load += r.flow_first_load ? 1 : 0;
    e.y.push_back(std::log(r.N_L));
    e.censored_at.push_back(r.censored);
    y.push_back(std::log(r.N_L));
    cens.push_back(r.censored);
  }
  if (e.liquefied < 2) {
    e.why = std::to_string(e.liquefied) + " of " + std::to_string(e.n) + " replicas liquefied (2 needed for an estimate)";
    return e;
  }
  const stats::LogMedianInterval i = stats::censored_lognormal_interval(y, cens);
  if (!i.ok || !std::isfinite(i.mu.lo) || !std::isfinite(i.mu.hi)) {
    e.why = "no finite censored log-normal estimate";
    return e;
  }
  e.ok = true;
  e.method = i.method;
  e.ln_N = i.mu.estimate;
  e.lo = i.mu.lo;
  e.hi = i.mu.hi;
  // The se of a normal interval as wide as the estimate's own (t or profile): a spread measured on
  // a few packings is uncertain itself, and a test that took it as known would reject too often.
  e.se = 0.5 * (i.mu.hi - i.mu.lo) / stats::z_quantile(0.95);
  return e;
}

double packing_correlation(const ConditionEstimate& a, const ConditionEstimate& b) {
  std::vector<double> x, z;
  for (std::size_t p = 0; p < a.y.size() && p < b.y.size(); ++p) {
    if (std::isnan(a.y[p]) || std::isnan(b.y[p]) || a.censored_at[p] || b.censored_at[p]) continue;
    x.push_back(a.y[p]);
    z.push_back(b.y[p]);
  }
  if (x.size() < 4) return 0;
  const double mx = stats::mean(x), mz = stats::mean(z);
  double sxz = 0, sxx = 0, szz = 0;
  for (std::size_t k = 0; k < x.size(); ++k) {
    sxz += (x[k] - mx) * (z[k] - mz);
    sxx += (x[k] - mx) * (x[k] - mx);
    szz += (z[k] - mz) * (z[k] - mz);
  }
  if (sxx <= 0 || szz <= 0) return sxx <= 0 && szz <= 0 ? 1.0 : 0.0;  // identical packings' outcomes
  return sxz / std::sqrt(sxx * szz);
}

Eigen::MatrixXd estimate_covariance(const std::vector<ConditionEstimate>& e) {
  const long n = long(e.size());
  Eigen::MatrixXd V(n, n);
  for (long i = 0; i < n; ++i)
    for (long j = 0; j <= i; ++j) {
      const double rho = i == j ? 1.0 : packing_correlation(e[i], e[j]);
      V(i, j) = V(j, i) = rho * e[i].se * e[j].se;
    }
  // Pairwise correlations need not make a valid matrix: clip negative eigenvalues.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ev(V);
  const Eigen::VectorXd l = ev.eigenvalues().cwiseMax(0.0);
  return ev.eigenvectors() * l.asDiagonal() * ev.eigenvectors().transpose();
}

Change paired_change(const ConditionEstimate& with, const ConditionEstimate& without) {
  Change c;
  if (!with.ok || !without.ok) return c;
  const double rho = packing_correlation(with, without);
  c.ok = true;
  c.value = with.ln_N - without.ln_N;
  c.variance = std::max(0.0, with.se * with.se + without.se * without.se - 2 * rho * with.se * without.se);
  return c;
}

}  // namespace liq::loop
