#include "loop/response_surface.hpp"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <cstdio>
#include <string>

namespace liq::loop {
namespace {

double width(const FreeParameter& p) { return p.hi - p.lo; }

std::string fmt(double x) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", x);
  return b;
}

// The surface's terms at x (design units): 1, each x_j, and x_j^2 for each curved direction j;
// and their derivatives in x (one column per parameter).
using Curved = std::vector<std::size_t>;
Eigen::VectorXd terms(const Eigen::VectorXd& x, const Curved& curved) {
  const long m = x.size();
  Eigen::VectorXd t(1 + m + long(curved.size()));
  t(0) = 1;
  t.segment(1, m) = x;
  for (std::size_t q = 0; q < curved.size(); ++q) t(1 + m + long(q)) = x(long(curved[q])) * x(long(curved[q]));
  return t;
}

Eigen::MatrixXd term_gradients(const Eigen::VectorXd& x, const Curved& curved) {
  const long m = x.size();
  Eigen::MatrixXd g = Eigen::MatrixXd::Zero(1 + m + long(curved.size()), m);
  g.block(1, 0, m, m).setIdentity();
  for (std::size_t q = 0; q < curved.size(); ++q) g(1 + m + long(q), long(curved[q])) = 2 * x(long(curved[q]));
  return g;
}

// The step dx at which the linearised surface f + J dx meets the targets' logs z, weighted by
// their sd s; false when J does not determine it.
bool step(const Eigen::VectorXd& f, const Eigen::MatrixXd& J, const Eigen::VectorXd& z, const Eigen::VectorXd& s,
          Eigen::VectorXd& dx) {
  const Eigen::MatrixXd Jw = s.cwiseInverse().asDiagonal() * J;
  const Eigen::VectorXd rw = s.cwiseInverse().asDiagonal() * (z - f);
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Jw, Eigen::ComputeThinU | Eigen::ComputeThinV);
  const auto sv = svd.singularValues();
  if (sv.size() == 0 || !(sv(sv.size() - 1) > 1e-12 * std::max(sv(0), 1e-300))) return false;
  dx = svd.solve(rw);
  return dx.allFinite();
}

// The parameters x (design units) at which the surface ln y = Beta terms(x) meets the targets'
// logs z (weighted least squares when there are more targets than parameters), by Gauss-Newton
// from x: one step for a plane; with curvature, halving a step that raises the misfit. False
// when the slopes do not determine x, or when a curved surface, as many targets as parameters,
// does not reach them (a concave one whose top is below a target: its least squares is no
// solution), with x there (`*short_of`, when given, is set instead of returning false).
bool solve(const Eigen::MatrixXd& Beta, const Curved& curved, const Eigen::VectorXd& z, const Eigen::VectorXd& s,
           Eigen::VectorXd& x, bool* short_of = nullptr) {
  auto misfit = [&](const Eigen::VectorXd& at) {
    return (s.cwiseInverse().asDiagonal() * (z - Beta * terms(at, curved))).squaredNorm();
  };
  for (int it = 0; it < 100; ++it) {
    Eigen::VectorXd dx;
    if (!step(Beta * terms(x, curved), Beta * term_gradients(x, curved), z, s, dx)) return false;
    if (curved.empty()) {
      x += dx;
      return x.allFinite();
    }
    const double before = misfit(x);
    double h = 1;
    while (h > 1e-6 && !(misfit(x + h * dx) <= before)) h *= 0.5;
    if (h <= 1e-6) break;
    x += h * dx;
    if (!x.allFinite()) return false;
    if (dx.lpNorm<Eigen::Infinity>() * h < 1e-12) break;
  }
  // Reached when ln y meets every target to 1e-9 (in ln units, whatever the targets' sigma).
  const long m = x.size(), n = z.size();
  const bool reached = n > m || (z - Beta * terms(x, curved)).cwiseAbs().maxCoeff() < 1e-9;
  if (short_of == nullptr) return reached;
  *short_of = !reached;  // the caller keeps x at the surface's top
  return true;
}

double quantile(std::vector<double> v, double q) {
  std::sort(v.begin(), v.end());
  const double h = q * double(v.size() - 1);
  const std::size_t k = std::size_t(h);
  return k + 1 < v.size() ? v[k] + (h - double(k)) * (v[k + 1] - v[k]) : v.back();
}

}  // namespace

CalibrationResult fit_response_surface(const std::vector<FreeParameter>& parameters,
                                       const std::vector<Target>& targets, const ForwardModel& model,
                                       const SurfaceOptions& o, SurfaceDetail* detail) {
  if (parameters.empty()) throw std::invalid_argument("no free parameter");
  if (!(o.span > 0 && o.span <= 0.5)) throw std::invalid_argument("the design's half-span must be in (0, 0.5] prior widths");
  for (std::size_t j : o.curved)
    if (j >= parameters.size()) throw std::invalid_argument("a curved direction names no free parameter");
  for (const auto& p : parameters)
    if (!(p.hi > p.lo) || p.start < p.lo || p.start > p.hi)
      throw std::invalid_argument("parameter '" + p.key + "': the prior needs lo < hi and the start inside it");
  for (const auto& t : targets)
    if (!(t.value > 0) || !(t.sigma > 0))
      throw std::invalid_argument("target '" + t.name + "': the surface fits logs, so it needs a value > 0 and a sigma > 0");
  const std::size_t m = parameters.size(), n = targets.size();
  CalibrationResult out;
  SurfaceDetail d;
  if (m > n) {  // the ill-posed rule's first clause
    out.refused = out.ill_posed = true;
    out.reason = identifiability(std::vector<std::vector<double>>(n, std::vector<double>(m, 0)),
                                 std::vector<double>(n, 1.0), parameters, o.max_sd_in_widths)
                     .reason;
    return out;
  }

  // The design: 3^m points about the start, the box shifted inside the prior; the centre first.
  std::vector<double> c(m), w(m);
  for (std::size_t j = 0; j < m; ++j) {
    w[j] = width(parameters[j]);
    c[j] = std::clamp(parameters[j].start, parameters[j].lo + o.span * w[j], parameters[j].hi - o.span * w[j]);
  }
  std::size_t K = 1;
  for (std::size_t j = 0; j < m; ++j) K *= 3;
  std::vector<std::vector<double>> X;  // design units, -span, 0, +span
  for (std::size_t k = 0; k < K; ++k) {
    std::vector<double> x(m);
    std::size_t code = (k + K / 2) % K;  // k = 0 is the centre (code K/2: every digit 1)
    for (std::size_t j = 0; j < m; ++j, code /= 3) x[j] = (double(code % 3) - 1.0) * o.span;
    X.push_back(x);
  }
  auto at = [&](const std::vector<double>& x) {
    std::vector<double> p(m);
    for (std::size_t j = 0; j < m; ++j) p[j] = c[j] + x[j] * w[j];
    return p;
  };
  auto chi2_of = [&](const Prediction& y) {
    double s = 0;
    for (std::size_t i = 0; i < n; ++i) s += std::pow((y.value[i] - targets[i].value) / std::hypot(targets[i].sigma, y.se[i]), 2);
    return s;
  };
  std::vector<Prediction> Y;
  for (const auto& x : X) {
    const std::vector<double> p = at(x);
    Prediction y = model(p);
    if (y.value.size() != n || y.se.size() != n) throw std::runtime_error("the forward model returned the wrong number of targets");
    for (std::size_t i = 0; i < n; ++i)
      if (!(y.value[i] > 0))
        throw std::runtime_error("target '" + targets[i].name + "' predicted " + fmt(y.value[i]) +
                                 " at a design point: the surface fits logs and needs positive predictions");
    out.trials.push_back({p, y.value, chi2_of(y)});
    d.design.push_back(p);
    Y.push_back(std::move(y));
  }
  out.before = Y.front().value;
  out.chi2_before = out.trials.front().chi2;

  // Each target's surface by weighted least squares on ln y.
  Curved curved = o.curved;  // each direction once, in order
  std::sort(curved.begin(), curved.end());
  curved.erase(std::unique(curved.begin(), curved.end()), curved.end());
  const long P = terms(Eigen::VectorXd::Zero(long(m)), curved).size();
  Eigen::MatrixXd A(K, P);
  for (std::size_t k = 0; k < K; ++k) A.row(long(k)) = terms(Eigen::Map<const Eigen::VectorXd>(X[k].data(), long(m)), curved);
  const long dof = long(K) - P;
  Eigen::VectorXd se_mean(n);
  Eigen::MatrixXd Beta(n, P);
  std::vector<Eigen::MatrixXd> cov(n);
  for (std::size_t i = 0; i < n; ++i) {
    Eigen::VectorXd y(K), wgt(K);
    double se2 = 0;
    bool exact = true;
    for (std::size_t k = 0; k < K; ++k) {
      y(k) = std::log(Y[k].value[i]);
      const double s = Y[k].se[i] / Y[k].value[i];
      exact = exact && !(s > 0);
      wgt(k) = s > 0 ? 1 / (s * s) : 1;
      se2 += s * s;
    }
    if (exact) wgt.setOnes();
    for (std::size_t k = 0; k < K && !exact; ++k)
      if (!(Y[k].se[i] > 0))
        throw std::runtime_error("target '" + targets[i].name + "' has no standard error at a design point while "
                                 "others have one: a point without its ensemble's se cannot be weighed");
    se_mean(i) = std::sqrt(se2 / double(K));
    const Eigen::MatrixXd AtW = A.transpose() * wgt.asDiagonal();
    const Eigen::MatrixXd info = AtW * A;
    const Eigen::VectorXd beta = info.ldlt().solve(AtW * y);
    const Eigen::VectorXd r = y - A * beta;
    const double chi2 = r.dot(wgt.asDiagonal() * r);
    Eigen::MatrixXd C = info.inverse();
    const double per_dof = dof > 0 ? chi2 / double(dof) : 1.0;
    // An exact model's scale is its residual variance; a noisy one's, its se unless the points
    // scatter more about the surface than their se say.
    C *= exact ? per_dof : std::max(1.0, per_dof);
    if (o.common_packings && !exact) C(0, 0) += se2 / double(K);
    Beta.row(long(i)) = beta.transpose();
    cov[i] = C;
    d.coefficients.push_back(std::vector<double>(beta.data(), beta.data() + beta.size()));
    std::vector<double> se(static_cast<std::size_t>(P));
    for (long q = 0; q < P; ++q) se[std::size_t(q)] = std::sqrt(C(q, q));
    d.coefficient_se.push_back(se);
    d.chi2_per_dof.push_back(per_dof);
  }
  Eigen::VectorXd z(n), s(n);
  for (std::size_t i = 0; i < n; ++i) z(i) = std::log(targets[i].value), s(i) = targets[i].sigma / targets[i].value;

  Eigen::VectorXd x_hat = Eigen::VectorXd::Zero(long(m));
  if (!solve(Beta, curved, z, s, x_hat)) {
    out.refused = out.ill_posed = true;
    out.reason = curved.empty() ? "the surface's slopes do not determine the parameters (its slope matrix is singular)"
                               : "the curved surface does not reach the targets, or its slopes do not determine the parameters";
    if (detail) *detail = d;
    return out;
  }
  std::vector<double> p_hat(m);
  std::string outside;
  for (std::size_t j = 0; j < m; ++j) {
    const double p = c[j] + x_hat(j) * w[j];
    d.extrapolated = d.extrapolated || std::abs(x_hat(j)) > o.span * (1 + 1e-9);
    if (p < parameters[j].lo || p > parameters[j].hi)
      outside += (outside.empty() ? "" : "; ") + parameters[j].key + " = " + fmt(p) + " (prior " +
                 fmt(parameters[j].lo) + " to " + fmt(parameters[j].hi) + ")";
    p_hat[j] = std::clamp(p, parameters[j].lo, parameters[j].hi);
  }

  // Parametric bootstrap: the coefficients from their covariance, the targets from their sigma.
  std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
  gsl_rng_set(rng.get(), o.seed);
  std::vector<Eigen::MatrixXd> L(n);
  for (std::size_t i = 0; i < n; ++i) {  // a square root of each covariance (zero for an exact model)
    const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> es(cov[i]);
    L[i] = es.eigenvectors() * es.eigenvalues().cwiseMax(0.0).cwiseSqrt().asDiagonal();
  }
  std::vector<std::vector<double>> draws(m);
  const double det_hat = n == m ? (Beta * term_gradients(x_hat, curved)).determinant() : 0.0;
  for (long k = 0; k < o.draws; ++k) {
    Eigen::VectorXd zd(n);
    Eigen::MatrixXd Bd(n, P);
    for (std::size_t i = 0; i < n; ++i) {
      Eigen::VectorXd e(P);
      for (long q = 0; q < P; ++q) e(q) = gsl_ran_ugaussian(rng.get());
      Bd.row(long(i)) = (Beta.row(long(i)).transpose() + L[i] * e).transpose();
      zd(i) = z(i) + s(i) * gsl_ran_ugaussian(rng.get());
    }
    Eigen::VectorXd xd = x_hat;  // from the fit's solution, so a curved draw keeps its branch
    // A draw whose slopes reverse the surface's orientation (the sign of det J at its solution,
    // for as many targets as parameters) solves to the far side of the box: the slopes do not
    // determine it.
    // A curved draw that does not reach its targets stands at the point closest to them (the
    // top of a concave surface): the targets' sd and the curvature's allow it, and dropping it
    // would narrow the interval on that side.
    bool short_of = false;
    const bool solved = solve(Bd, curved, zd, s, xd, curved.empty() ? nullptr : &short_of);
    const bool flipped =
        solved && !short_of && n == m && ((Bd * term_gradients(xd, curved)).determinant() > 0) != (det_hat > 0);
    if (!solved || flipped) {
      ++d.failed_draws;
      continue;
    }
    d.draws_short_of += short_of;
    for (std::size_t j = 0; j < m; ++j) draws[j].push_back(c[j] + xd(j) * w[j]);
  }

  // The model at the solution: the fit's check, and the se of the ill-posed rule.
  const Prediction y = model(p_hat);
  out.trials.push_back({p_hat, y.value, chi2_of(y)});
  out.value = p_hat;
  out.after = y.value;
  out.chi2_after = out.trials.back().chi2;
  out.dof = long(n) - long(m);
  out.iterations = long(K);
  std::vector<std::vector<double>> J(n, std::vector<double>(m)), J_sd(n, std::vector<double>(m));
  std::vector<double> s_rule(n);
  Eigen::VectorXd x_at(m);
  for (std::size_t j = 0; j < m; ++j) x_at(j) = (p_hat[j] - c[j]) / w[j];
  const Eigen::VectorXd t_at = terms(x_at, curved);
  const Eigen::MatrixXd G = term_gradients(x_at, curved);  // d terms / d x at the solution
  for (std::size_t i = 0; i < n; ++i) {
    const double yi = std::exp(Beta.row(long(i)).dot(t_at));
    s_rule[i] = std::hypot(targets[i].sigma, yi * se_mean(i));
    for (std::size_t j = 0; j < m; ++j) {
      // The slope there and its sd (linear in the coefficients: g' C g).
      const Eigen::VectorXd g = G.col(long(j));
      J[i][j] = yi * Beta.row(long(i)).dot(g) / w[j];
      J_sd[i][j] = yi * std::sqrt(std::max(0.0, g.dot(cov[i] * g))) / w[j];
    }
  }
  const Identifiability rule = identifiability(J, s_rule, parameters, o.max_sd_in_widths, J_sd);
  for (std::size_t j = 0; j < m; ++j) {
    const auto& v = draws[j];
    // The sd the ill-posed rule bounds: robust (interquartile range / 1.349), as a few draws
    // near a singular surface would dominate a plain sd.
    out.sd.push_back(v.size() > 3 ? (quantile(v, 0.75) - quantile(v, 0.25)) / 1.349
                                  : std::numeric_limits<double>::infinity());
    const double lo = v.empty() ? parameters[j].lo : quantile(v, 0.025);
    const double hi = v.empty() ? parameters[j].hi : quantile(v, 0.975);
    out.lo95.push_back(std::clamp(lo, parameters[j].lo, parameters[j].hi));
    out.hi95.push_back(std::clamp(hi, parameters[j].lo, parameters[j].hi));
  }
  out.quantile = 1.959964;  // unused: the intervals are the bootstrap's percentiles
  std::string wide;
  for (std::size_t j = 0; j < m; ++j)
    if (out.sd[j] > o.max_sd_in_widths * w[j])
      wide += (wide.empty() ? "'" : ", '") + parameters[j].key + "' to " + fmt(out.sd[j] / w[j]);
  if (!rule.ok) {
    out.refused = out.ill_posed = true;
    out.reason = "at the solution: " + rule.reason;
  } else if (double(d.failed_draws) > 0.025 * double(o.draws)) {
    out.refused = out.ill_posed = true;
    out.reason = "the surface has no solution, or one beyond a reversal of its slopes, in " +
                 std::to_string(d.failed_draws) + " of " + std::to_string(o.draws) +
                 " bootstrap draws (the bound is 2.5%): its slopes are not determined";
  } else if (!wide.empty()) {
    out.refused = out.ill_posed = true;
    out.reason = "determined only " + wide + " of its prior width (bootstrap interquartile sd; the bound is " +
                 fmt(o.max_sd_in_widths) + ")";
  } else if (!outside.empty()) {
    out.refused = true;
    out.reason = "the surface meets the targets outside the prior: " + outside + "; the best point inside is reported";
  }
  if (d.extrapolated && !out.refused)
    out.reason = "the solution lies outside the design's box (the surface extrapolated): the check at the solution "
                 "is what vouches for it";
  if (d.draws_short_of > 0 && !out.refused) {
    char b[200];
    std::snprintf(b, sizeof b, "%ld of %ld bootstrap draws do not reach the targets and stand at their surface's "
                  "top: where they set an interval's end, that end is the top, not the data's",
                  d.draws_short_of, o.draws);
    out.reason += (out.reason.empty() ? "" : "; ") + std::string(b);
  }
  out.converged = !out.refused;
  if (detail) *detail = d;
  return out;
}

}  // namespace liq::loop
