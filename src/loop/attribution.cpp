#include "loop/attribution.hpp"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <numeric>

namespace liq::loop {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// Generalised least squares of y on the columns of X under covariance V.
struct Gls {
  bool ok = false;
  Eigen::VectorXd beta;
  Eigen::MatrixXd cov;
  double chi2 = kInf;
};

Gls gls(const Eigen::VectorXd& y, const Eigen::MatrixXd& X, const Eigen::MatrixXd& V) {
  Gls g;
  const Eigen::LDLT<Eigen::MatrixXd> v(V);
  if (v.info() != Eigen::Success) return g;
  const Eigen::MatrixXd WX = v.solve(X);
  const Eigen::MatrixXd F = X.transpose() * WX;  // Fisher information
  const Eigen::FullPivLU<Eigen::MatrixXd> f(F);
  if (f.rank() < X.cols()) return g;
  // A column whose information is tiny against the others is collinear in practice.
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> ev(F);
  if (ev.eigenvalues().minCoeff() <= 1e-10 * ev.eigenvalues().maxCoeff()) return g;
  g.cov = f.inverse();
  g.beta = g.cov * (WX.transpose() * y);
  const Eigen::VectorXd e = y - X * g.beta;
  g.chi2 = e.dot(v.solve(e));
  g.ok = true;
  return g;
}

double two_sided_p(double z) { return 2.0 * gsl_cdf_ugaussian_Q(std::fabs(z)); }

// The residual the model predicts with a candidate at magnitude m: e = r + S(m) = ln N_with -
// ln N_measured, under the same V as every other model (the run with the candidate has its own
// packing noise, of the base's size, in place of the base's: adding the signature's variance to V
// would count it twice and let chi2 fall wherever the signature is noisy).
struct AtMagnitude {
  double m = 0, a = 0, chi2 = kInf;
  Eigen::VectorXd after;
  Eigen::MatrixXd V;
};

// With a free level (no re-calibration of the base) the level a is fitted too, in closed form:
// e = r + S(m) - a.
AtMagnitude evaluate(const Residuals& R, const Signature& s, double m, bool free_level) {
  AtMagnitude out;
  out.m = m;
  Eigen::VectorXd S, varS;
  s.at(m, S, varS);
  out.V = R.V;
  out.after = R.r + S;
  if (free_level) {
    const Gls g = gls(out.after, Eigen::MatrixXd::Ones(out.after.size(), 1), out.V);
    if (!g.ok) return out;
    out.a = g.beta(0);
    out.after.array() -= out.a;
    out.chi2 = g.chi2;
    return out;
  }
  const Eigen::LDLT<Eigen::MatrixXd> v(out.V);
  if (v.info() != Eigen::Success) return out;
  out.chi2 = out.after.dot(v.solve(out.after));
  return out;
}

}  // namespace

bool Descriptor::varies() const {
  if (x.size() < 2) return false;
  const double span = x.maxCoeff() - x.minCoeff();
  return span > 1e-12 * std::max(1.0, x.cwiseAbs().maxCoeff());
}

double aicc(double chi2, int k, long n) {
  if (!std::isfinite(chi2)) return kInf;
  if (n - k - 1 <= 0) return kInf;
  return chi2 + 2.0 * k + 2.0 * k * (k + 1) / double(n - k - 1);
}

std::vector<double> holm_adjust(const std::vector<double>& p) {
  std::vector<std::size_t> order(p.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](auto i, auto j) { return p[i] < p[j]; });
  std::vector<double> out(p.size());
  const double m = double(p.size());
  double running = 0;
  for (std::size_t j = 0; j < order.size(); ++j) {
    running = std::max(running, std::min(1.0, (m - double(j)) * p[order[j]]));
    out[order[j]] = running;
  }
  return out;
}

Diagnosis diagnose(const Residuals& R, const std::vector<Descriptor>& descriptors, double alpha, bool test_level) {
  Diagnosis d;
  const long n = R.r.size();
  if (test_level) {
    PatternTest t;
    t.name = "level";
    const Gls g = gls(R.r, Eigen::MatrixXd::Ones(n, 1), R.V);
    if (g.ok) {
      t.estimate = g.beta(0);
      t.se = std::sqrt(g.cov(0, 0));
      t.z = t.estimate / t.se;
      t.p = two_sided_p(t.z);
    }
    d.tests.push_back(t);
  }
  for (const auto& desc : descriptors) {
    if (!desc.varies() || n < 3) continue;
    PatternTest t;
    t.name = desc.name;
    Eigen::MatrixXd X(n, 2);
    X.col(0).setOnes();
    X.col(1) = desc.x.array() - desc.x.mean();
    const Gls g = gls(R.r, X, R.V);
    if (g.ok) {
      t.estimate = g.beta(1);
      t.se = std::sqrt(g.cov(1, 1));
      t.z = t.estimate / t.se;
      t.p = two_sided_p(t.z);
    }
    d.tests.push_back(t);
  }
  // Holm's step-down adjustment over the family.
  std::vector<double> p;
  for (const auto& t : d.tests) p.push_back(t.p);
  const std::vector<double> adjusted = holm_adjust(p);
  for (std::size_t j = 0; j < d.tests.size(); ++j) {
    d.tests[j].p_holm = adjusted[j];
    d.tests[j].rejected = adjusted[j] < alpha;
    d.significant = d.significant || d.tests[j].rejected;
  }
  return d;
}

void Signature::at(double m, Eigen::VectorXd& c, Eigen::VectorXd& v) const {
  // Knots: the null (change 0, variance 0) and the measured magnitudes, in order.
  std::vector<std::pair<double, std::size_t>> knots;  // magnitude, index+1 (0: the null)
  knots.emplace_back(null_value, 0);
  for (std::size_t j = 0; j < magnitudes.size(); ++j) knots.emplace_back(magnitudes[j], j + 1);
  std::sort(knots.begin(), knots.end());
  const long n = change.empty() ? 0 : change.front().size();
  auto value = [&](std::size_t k, Eigen::VectorXd& cc, Eigen::VectorXd& vv) {
    if (k == 0) {
      cc = Eigen::VectorXd::Zero(n);
      vv = Eigen::VectorXd::Zero(n);
    } else {
      cc = change[k - 1];
      vv = variance[k - 1];
    }
  };
  if (m <= knots.front().first) return value(knots.front().second, c, v);
  if (m >= knots.back().first) return value(knots.back().second, c, v);
  for (std::size_t k = 1; k < knots.size(); ++k) {
    if (m > knots[k].first) continue;
    const double w = (m - knots[k - 1].first) / (knots[k].first - knots[k - 1].first);
    Eigen::VectorXd c0, v0, c1, v1;
    value(knots[k - 1].second, c0, v0);
    value(knots[k].second, c1, v1);
    c = (1 - w) * c0 + w * c1;
    v = (1 - w) * (1 - w) * v0 + w * w * v1;  // the two ends' noise is independent
    return;
  }
}

double Signature::lowest() const {
  double lo = null_value;
  for (double m : magnitudes) lo = std::min(lo, m);
  return lo;
}
double Signature::highest() const {
  double hi = null_value;
  for (double m : magnitudes) hi = std::max(hi, m);
  return hi;
}

CandidateFit fit_candidate(const Residuals& R, const Signature& s, const std::vector<Descriptor>& descriptors,
                           double alpha, bool free_level) {
  CandidateFit f;
  f.name = s.name;
  f.discrete = s.discrete;
  f.prior_lo = s.prior_lo;
  f.prior_hi = s.prior_hi;
  const long n = R.r.size();
  AtMagnitude best;
  if (s.discrete) {
    best = evaluate(R, s, s.magnitudes.empty() ? s.null_value : s.magnitudes.front(), free_level);
    f.parameters = free_level ? 1 : 0;
  } else {
    // A grid over the measured range, then golden-section refinement about its best point
    // (chi2 is piecewise smooth in m: the signature is interpolated linearly).
    const double lo = s.lowest(), hi = s.highest();
    const int grid = 400;
    int kbest = 0;
    for (int k = 0; k <= grid; ++k) {
      const AtMagnitude a = evaluate(R, s, lo + (hi - lo) * k / grid, free_level);
      if (a.chi2 < best.chi2) best = a, kbest = k;
    }
    double a0 = lo + (hi - lo) * std::max(0, kbest - 1) / grid, b0 = lo + (hi - lo) * std::min(grid, kbest + 1) / grid;
    const double phi = 0.5 * (std::sqrt(5.0) - 1);
    for (int it = 0; it < 60 && b0 - a0 > 1e-12 * std::max(1.0, std::fabs(hi - lo)); ++it) {
      const double x1 = b0 - phi * (b0 - a0), x2 = a0 + phi * (b0 - a0);
      const AtMagnitude e1 = evaluate(R, s, x1, free_level), e2 = evaluate(R, s, x2, free_level);
      if (e1.chi2 < best.chi2) best = e1;
      if (e2.chi2 < best.chi2) best = e2;
      if (e1.chi2 < e2.chi2) b0 = x2; else a0 = x1;
    }
    f.parameters = free_level ? 2 : 1;
    const double tol = 1e-6 * (hi - lo);
    f.at_bound = (std::fabs(best.m - lo) < tol && lo != s.null_value) || (std::fabs(best.m - hi) < tol && hi != s.null_value);
  }
  f.magnitude = best.m;
  f.offset = best.a;
  f.chi2 = best.chi2;
  f.aicc = aicc(best.chi2, f.parameters, n);
  f.after = best.after;
  if (best.after.size() == n) {
    f.diagnosis = diagnose(Residuals{best.after, best.V}, descriptors, alpha, !free_level);
    f.explains = !f.diagnosis.significant;
  }
  // The magnitude the signature's slope would need without bounds (its farthest measured point).
  f.needed = kNaN;
  if (!s.discrete && !s.magnitudes.empty()) {
    std::size_t far = 0;
    for (std::size_t j = 1; j < s.magnitudes.size(); ++j)
      if (std::fabs(s.magnitudes[j] - s.null_value) > std::fabs(s.magnitudes[far] - s.null_value)) far = j;
    const double dm = s.magnitudes[far] - s.null_value;
    const Eigen::VectorXd g = s.change[far] / dm;
    Eigen::MatrixXd X(n, free_level ? 2 : 1);
    X.col(0) = g;
    if (free_level) X.col(1).setConstant(-1.0);
    const Gls fit = gls(-R.r, X, R.V);
    if (fit.ok) f.needed = s.null_value + fit.beta(0);
  } else if (s.discrete) {
    f.needed = f.magnitude;
  }
  return f;
}

DiscrepancyFit fit_discrepancy(const Residuals& R, const std::vector<Descriptor>& descriptors) {
  const long n = R.r.size();
  std::vector<const Descriptor*> vary;
  for (const auto& d : descriptors)
    if (d.varies()) vary.push_back(&d);
  // The generic term: a level and slopes in the varying descriptors, the subset (of any size,
  // the level alone included) that scores best, with at most n - 2 parameters (DESIGN.md
  // section 6). The level alone is what an error of a base parameter gives; a candidate must
  // beat it too.
  DiscrepancyFit best;
  best.aicc = kInf;
  const std::size_t subsets = std::size_t(1) << vary.size();
  for (std::size_t mask = 0; mask < subsets; ++mask) {
    const int size = __builtin_popcountll(mask);
    if (1 + size > n - 2) continue;
    const int k = 1 + size;
    Eigen::MatrixXd X(n, k);
    X.col(0).setOnes();
    std::vector<std::string> terms{"level"};
    int c = 1;
    for (std::size_t j = 0; j < vary.size(); ++j)
      if (mask >> j & 1) {
        X.col(c++) = vary[j]->x.array() - vary[j]->x.mean();
        terms.push_back(vary[j]->name);
      }
    const Gls g = gls(R.r, X, R.V);
    if (!g.ok) continue;
    const double score = aicc(g.chi2, k, n);
    if (score < best.aicc) {
      best.aicc = score;
      best.chi2 = g.chi2;
      best.parameters = k;
      best.terms = terms;
      best.coefficients = g.beta;
    }
  }
  return best;
}

Verdict attribute(const Residuals& R, const std::vector<Signature>& signatures,
                  const std::vector<Descriptor>& descriptors, double margin, double alpha, bool free_level) {
  Verdict v;
  v.diagnosis = diagnose(R, descriptors, alpha, true);
  v.discrepancy = fit_discrepancy(R, descriptors);
  for (const auto& s : signatures) v.candidates.push_back(fit_candidate(R, s, descriptors, alpha, free_level));
  if (!v.diagnosis.significant) {
    v.kind = "none";
    v.reason = "no residual pattern is significant (Holm, alpha " + std::to_string(alpha).substr(0, 4) + ")";
    return v;
  }
  std::vector<std::size_t> order(v.candidates.size());
  std::iota(order.begin(), order.end(), 0);
  std::sort(order.begin(), order.end(), [&](auto i, auto j) { return v.candidates[i].aicc < v.candidates[j].aicc; });
  auto unexplained = [&](const std::string& why) {
    v.kind = "unexplained";
    v.reason = why;
    // The magnitude a fit would need: that of the best-scoring candidate with a magnitude (a
    // discrete one has none to extend), to set against its prior.
    for (std::size_t j : order) {
      const auto& b = v.candidates[j];
      if (b.discrete || std::isnan(b.needed)) continue;
      v.names = {b.name};
      v.magnitude = b.needed;
      v.reason += "; " + b.name + " would need " + std::to_string(b.needed) + " (prior " + std::to_string(b.prior_lo) +
                  " to " + std::to_string(b.prior_hi) + ")";
      break;
    }
  };
  if (order.empty()) {
    unexplained("no candidate signatures");
    return v;
  }
  const CandidateFit& best = v.candidates[order.front()];
  if (!(best.aicc <= v.discrepancy.aicc - margin)) {
    unexplained("no candidate beats the generic term by the margin (best " + best.name + ")");
    return v;
  }
  if (!best.explains) {
    unexplained("the best candidate (" + best.name + ") leaves a significant residual");
    return v;
  }
  if (best.at_bound && !(best.needed >= best.prior_lo && best.needed <= best.prior_hi)) {
    unexplained("the best candidate (" + best.name + ") sits at its prior's bound and would need " +
                std::to_string(best.needed) + ", outside it");
    return v;
  }
  v.names = {best.name};
  v.magnitude = best.magnitude;
  for (std::size_t j = 1; j < order.size(); ++j) {
    const auto& c = v.candidates[order[j]];
    if (c.aicc < best.aicc + margin) v.names.push_back(c.name);  // any rival within the margin
  }
  v.kind = v.names.size() > 1 ? "ambiguous" : "effect";
  v.reason = v.kind == "effect" ? "beats every other candidate and the generic term by the margin"
                                : "candidates within the margin of each other";
  return v;
}

}  // namespace liq::loop
