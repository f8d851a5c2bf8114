#include "stats/resistance_curve.hpp"

#include <algorithm>
#include <cmath>
#include <set>

#include "stats/censored_normal.hpp"

namespace liq::stats {

ResistanceCurve fit_resistance_curve(const std::vector<double>& csr, const std::vector<double>& N,
                                     const std::vector<bool>& censored, double level) {
  ResistanceCurve c;
  std::set<double> levels(csr.begin(), csr.end());
  c.levels = int(levels.size());
  if (c.levels < 2) return c;
  std::vector<std::vector<double>> x;
  std::vector<double> y;
  double n_lo = 1e300, n_hi = -1e300;
  for (std::size_t i = 0; i < csr.size(); ++i) {
    x.push_back({1.0, std::log(csr[i])});
    y.push_back(std::log(N[i]));
    n_hi = std::max(n_hi, N[i]);
    if (!censored[i]) n_lo = std::min(n_lo, N[i]);
  }
  const CensoredFit f = fit_censored_normal(x, y, censored);
  if (!f.ok || f.beta[1] >= 0) return c;  // resistance must fall with CSR for a curve to exist
  const double al = f.beta[0], be = f.beta[1], z = z_quantile(level);
  const double vaa = f.cov[0][0], vbb = f.cov[1][1], vab = f.cov[0][1];
  auto var2 = [&](double ga, double gb) { return ga * ga * vaa + gb * gb * vbb + 2 * ga * gb * vab; };
  // b = -1/beta
  const double b = -1.0 / be, se_b = std::sqrt(var2(0, 1.0 / (be * be)));
  c.b = {b, b - z * se_b, b + z * se_b};
  // ln a = -alpha/beta
  const double la = -al / be, se_la = std::sqrt(var2(-1.0 / be, al / (be * be)));
  c.a = {std::exp(la), std::exp(la - z * se_la), std::exp(la + z * se_la)};
  // ln CRR15 = (ln 15 - alpha)/beta
  const double l15 = std::log(15.0), lc = (l15 - al) / be;
  const double se_lc = std::sqrt(var2(-1.0 / be, -(l15 - al) / (be * be)));
  c.crr15 = {std::exp(lc), std::exp(lc - z * se_lc), std::exp(lc + z * se_lc)};
  c.sigma = f.sigma;
  c.crr15_extrapolated = !(15.0 >= n_lo && 15.0 <= n_hi);
  c.ok = true;
  return c;
}

}  // namespace liq::stats
