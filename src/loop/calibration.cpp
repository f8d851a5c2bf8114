#include "loop/calibration.hpp"

#include <gsl/gsl_blas.h>
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_errno.h>
#include <gsl/gsl_multifit_nlinear.h>

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <exception>
#include <optional>
#include <sstream>
#include <stdexcept>

namespace liq::loop {
namespace {

std::string fmt(double x) {
  std::ostringstream s;
  s.precision(3);
  s << x;
  return s.str();
}

double width(const FreeParameter& p) { return p.hi - p.lo; }

// p = lo + (hi - lo) (1 + sin u) / 2 keeps every trial inside the prior.
double to_p(const FreeParameter& p, double u) { return p.lo + width(p) * (1 + std::sin(u)) / 2; }
double dp_du(const FreeParameter& p, double u) { return width(p) * std::cos(u) / 2; }
double to_u(const FreeParameter& p, double x) {
  const double z = std::clamp(2 * (x - p.lo) / width(p) - 1, -1 + 1e-6, 1 - 1e-6);  // off the bounds
  return std::asin(z);
}

struct Problem {
  const std::vector<FreeParameter>* parameters;
  const std::vector<Target>* targets;
  const ForwardModel* model;
  const CalibrationOptions* options;
  std::vector<double> s;  // per target: sqrt(sigma^2 + se^2) at the start
  std::vector<Trial>* trials;
  std::exception_ptr failure;  // the forward model's, rethrown once GSL's frames are left

  Prediction evaluate(const std::vector<double>& p) {
    Prediction y = (*model)(p);
    if (y.value.size() != targets->size()) throw std::runtime_error("the model gave the wrong number of predictions");
    if (y.se.empty()) y.se.assign(y.value.size(), 0.0);
    if (y.se.size() != y.value.size()) throw std::runtime_error("the model gave the wrong number of standard errors");
    Trial t{p, y.value, 0};
    for (std::size_t i = 0; i < y.value.size(); ++i) {
      const double r = (y.value[i] - (*targets)[i].value) / (s.empty() ? 1.0 : s[i]);
      t.chi2 += r * r;
    }
    trials->push_back(t);
    return y;
  }

  // Central differences in p over 2h, h = step_fraction prior widths; near a bound the stencil
  // shifts inside ([lo, lo + 2h]) rather than halving, so its baseline never drops below 2h.
  // `sd` gets each slope's noise: from the per-packing slopes where the model gives samples
  // (paired by packing), else from the two points' standard errors, (se_a^2 + se_b^2)^0.5 /
  // (b - a): an upper bound, since common random numbers correlate the two.
  std::vector<std::vector<double>> jacobian(const std::vector<double>& p, std::vector<std::vector<double>>* sd = nullptr) {
    const auto& P = *parameters;
    std::vector<std::vector<double>> J(targets->size(), std::vector<double>(P.size(), 0.0));
    if (sd) *sd = J;
    for (std::size_t j = 0; j < P.size(); ++j) {
      const double h = options->step_fraction * width(P[j]);
      double a = p[j] - h, b = p[j] + h;
      if (a < P[j].lo) a = P[j].lo, b = P[j].lo + 2 * h;
      if (b > P[j].hi) b = P[j].hi, a = P[j].hi - 2 * h;
      auto pa = p, pb = p;
      pa[j] = a, pb[j] = b;
      const Prediction ya = evaluate(pa), yb = evaluate(pb);
      for (std::size_t i = 0; i < targets->size(); ++i) {
        // With paired samples the slope is the mean per-packing slope, over the packings both
        // points ran (a replica failed at one point would add unpaired scatter to the means').
        const auto paired = paired_difference(ya, yb, i);
        J[i][j] = (paired ? paired->first : yb.value[i] - ya.value[i]) / (b - a);
        if (sd) (*sd)[i][j] = (paired ? paired->second : std::hypot(ya.se[i], yb.se[i])) / (b - a);
      }
    }
    return J;
  }

  // The mean paired difference yb - ya of target i and its se, over the packings both points
  // ran (>= 2), when the model gives per-packing samples.
  static std::optional<std::pair<double, double>> paired_difference(const Prediction& ya, const Prediction& yb,
                                                                    std::size_t i) {
    if (ya.samples.size() <= i || yb.samples.size() <= i || ya.samples[i].size() != yb.samples[i].size())
      return std::nullopt;
    std::vector<double> d;
    for (std::size_t k = 0; k < ya.samples[i].size(); ++k)
      if (std::isfinite(ya.samples[i][k]) && std::isfinite(yb.samples[i][k])) d.push_back(yb.samples[i][k] - ya.samples[i][k]);
    if (d.size() < 2) return std::nullopt;
    double m = 0, ss = 0;
    for (double x : d) m += x / double(d.size());
    for (double x : d) ss += (x - m) * (x - m);
    return std::pair{m, std::sqrt(ss / double(d.size() - 1) / double(d.size()))};
  }

  std::vector<double> params_of(const gsl_vector* u) const {
    std::vector<double> p(parameters->size());
    for (std::size_t j = 0; j < p.size(); ++j) p[j] = to_p((*parameters)[j], gsl_vector_get(u, j));
    return p;
  }
};

int residual_f(const gsl_vector* u, void* data, gsl_vector* f) {
  auto* pr = static_cast<Problem*>(data);
  try {
    const Prediction y = pr->evaluate(pr->params_of(u));
    for (std::size_t i = 0; i < y.value.size(); ++i)
      gsl_vector_set(f, i, (y.value[i] - (*pr->targets)[i].value) / pr->s[i]);
    return GSL_SUCCESS;
  } catch (...) {
    pr->failure = std::current_exception();
    return GSL_EBADFUNC;
  }
}

int residual_df(const gsl_vector* u, void* data, gsl_matrix* J) {
  auto* pr = static_cast<Problem*>(data);
  try {
    const auto p = pr->params_of(u);
    const auto Jp = pr->jacobian(p);
    for (std::size_t i = 0; i < Jp.size(); ++i)
      for (std::size_t j = 0; j < p.size(); ++j)
        gsl_matrix_set(J, i, j, Jp[i][j] / pr->s[i] * dp_du((*pr->parameters)[j], gsl_vector_get(u, j)));
    return GSL_SUCCESS;
  } catch (...) {
    pr->failure = std::current_exception();
    return GSL_EBADFUNC;
  }
}

double chi2_of(const Prediction& y, const std::vector<Target>& t, const std::vector<double>& s) {
  double c = 0;
  for (std::size_t i = 0; i < t.size(); ++i) c += std::pow((y.value[i] - t[i].value) / s[i], 2);
  return c;
}

}  // namespace

Identifiability identifiability(const std::vector<std::vector<double>>& jacobian, const std::vector<double>& s,
                                const std::vector<FreeParameter>& parameters, double max_sd_in_widths,
                                const std::vector<std::vector<double>>& jacobian_sd) {
  Identifiability out;
  const long n = long(jacobian.size()), m = long(parameters.size());
  out.sd_in_widths.assign(m, std::numeric_limits<double>::infinity());
  if (m > n) {
    std::string names;
    for (const auto& p : parameters) names += (names.empty() ? "'" : ", '") + p.key + "'";
    out.ok = false;
    out.reason = std::to_string(m) + " parameters are free but only " + std::to_string(n) +
                 " targets constrain them: fix " + std::to_string(m - n) + " of " + names + " or add targets";
    return out;
  }
  // A parameter whose every slope is within 3 sd of the model's noise is fitted to noise.
  if (!jacobian_sd.empty())
    for (long j = 0; j < m; ++j) {
      bool significant = false;
      for (long i = 0; i < n; ++i) significant = significant || std::abs(jacobian[i][j]) > 3 * jacobian_sd[i][j];
      if (!significant) {
        bool noisy = false;
        for (long i = 0; i < n; ++i) noisy = noisy || jacobian_sd[i][j] > 0;
        out.ok = false;
        out.reason = "no target responds to '" + parameters[j].key + "'" +
                     (noisy ? " beyond the model's own noise (every slope within 3 standard errors)" : "");
        return out;
      }
    }
  Eigen::MatrixXd Js(n, m);
  for (long i = 0; i < n; ++i)
    for (long j = 0; j < m; ++j) Js(i, j) = jacobian[i][j] * width(parameters[j]) / s[i];
  const Eigen::JacobiSVD<Eigen::MatrixXd> svd(Js, Eigen::ComputeFullV);
  const Eigen::VectorXd sv = svd.singularValues();
  const double tol = 1e-9 * std::max(sv.size() ? sv(0) : 0.0, 1e-300);
  if (sv.size() == 0 || sv(sv.size() - 1) <= tol) {
    // The parameter with the largest share of the undetermined direction.
    Eigen::Index j = 0;
    svd.matrixV().col(m - 1).cwiseAbs().maxCoeff(&j);
    out.ok = false;
    out.reason = "the targets do not determine '" + parameters[j].key +
                 "' (the scaled Jacobian has rank below the " + std::to_string(m) + " free parameters)";
    return out;
  }
  // Covariance in prior widths: V S^-2 V^T.
  const Eigen::MatrixXd V = svd.matrixV();
  const Eigen::MatrixXd C = V * sv.cwiseInverse().cwiseAbs2().asDiagonal() * V.transpose();
  std::string over;
  for (long j = 0; j < m; ++j) {
    out.sd_in_widths[j] = std::sqrt(C(j, j));
    if (out.sd_in_widths[j] > max_sd_in_widths)
      over += (over.empty() ? "'" : ", '") + parameters[j].key + "' to " + fmt(out.sd_in_widths[j]);
  }
  if (!over.empty()) {
    out.ok = false;
    out.reason = "determined only " + over + " of its prior width (standard deviation; the bound is " +
                 fmt(max_sd_in_widths) + "): the targets cannot fix it, so fix it or add a target";
  }
  return out;
}

CalibrationResult calibrate(const std::vector<FreeParameter>& parameters, const std::vector<Target>& targets,
                            const ForwardModel& model, const CalibrationOptions& options) {
  if (options.step_fraction < 0.05) throw std::invalid_argument("finite-difference steps below 5% of a prior width");
  for (const auto& p : parameters)
    if (!(p.hi > p.lo) || p.start < p.lo || p.start > p.hi)
      throw std::invalid_argument("parameter '" + p.key + "': the prior needs lo < hi and the start inside it");
  CalibrationResult out;
  Problem pr{&parameters, &targets, &model, &options, {}, &out.trials, nullptr};
  std::vector<double> p0;
  for (const auto& p : parameters) p0.push_back(p.start);
  const Prediction y0 = pr.evaluate(p0);
  for (std::size_t i = 0; i < targets.size(); ++i) {
    pr.s.push_back(std::hypot(targets[i].sigma, y0.se[i]));
    if (!(pr.s.back() > 0)) throw std::invalid_argument("target '" + targets[i].name + "' has no uncertainty (sigma 0)");
  }
  out.before = y0.value;
  out.chi2_before = out.trials.front().chi2 = chi2_of(y0, targets, pr.s);

  if (parameters.empty()) throw std::invalid_argument("no free parameter");
  std::vector<std::vector<double>> J0_sd;
  const auto J0 = pr.jacobian(p0, &J0_sd);
  const Identifiability at_start = identifiability(J0, pr.s, parameters, options.max_sd_in_widths, J0_sd);
  if (!at_start.ok) {
    out.refused = out.ill_posed = true;
    out.reason = "at the start point: " + at_start.reason;
    return out;
  }

  const std::size_t n = targets.size(), m = parameters.size();
  gsl_multifit_nlinear_fdf fdf{};
  fdf.f = residual_f;
  fdf.df = residual_df;
  fdf.n = n;
  fdf.p = m;
  fdf.params = &pr;
  gsl_multifit_nlinear_parameters gp = gsl_multifit_nlinear_default_parameters();
  gp.trs = gsl_multifit_nlinear_trs_lm;
  gsl_multifit_nlinear_workspace* w = gsl_multifit_nlinear_alloc(gsl_multifit_nlinear_trust, &gp, n, m);
  gsl_vector* u = gsl_vector_alloc(m);
  for (std::size_t j = 0; j < m; ++j) gsl_vector_set(u, j, to_u(parameters[j], p0[j]));
  // Iterated here rather than by gsl_multifit_nlinear_driver, whose step test is relative to
  // |u| (about xtol^2 near the prior's middle): converged when an accepted step moves every
  // parameter by less than x_tolerance of its prior width.
  int status = gsl_multifit_nlinear_init(u, &fdf, w);
  for (long k = 0; status == GSL_SUCCESS && k < options.max_iterations; ++k) {
    const std::vector<double> before = pr.params_of(gsl_multifit_nlinear_position(w));
    status = gsl_multifit_nlinear_iterate(w);
    if (status != GSL_SUCCESS) break;
    const std::vector<double> after = pr.params_of(gsl_multifit_nlinear_position(w));
    double moved = 0;
    for (std::size_t j = 0; j < m; ++j) moved = std::max(moved, std::abs(after[j] - before[j]) / width(parameters[j]));
    if (moved < options.x_tolerance) {
      out.converged = true;
      break;
    }
  }
  out.iterations = long(gsl_multifit_nlinear_niter(w));
  const std::vector<double> p = pr.params_of(gsl_multifit_nlinear_position(w));
  gsl_vector_free(u);
  gsl_multifit_nlinear_free(w);
  if (pr.failure) std::rethrow_exception(pr.failure);

  const Prediction y = pr.evaluate(p);
  out.value = p;
  out.after = y.value;
  out.chi2_after = out.trials.back().chi2 = chi2_of(y, targets, pr.s);
  out.dof = long(n) - long(m);
  // The intervals use the model's standard errors at the solution, where they were measured.
  for (std::size_t i = 0; i < n; ++i) pr.s[i] = std::hypot(targets[i].sigma, y.se[i]);
  std::vector<std::vector<double>> J_sd;
  const auto J = pr.jacobian(p, &J_sd);
  const Identifiability at_end = identifiability(J, pr.s, parameters, options.max_sd_in_widths, J_sd);
  // GSL may stop on "no progress" or the iteration cap at a point that is already the optimum
  // (a start on it, say): the fit counts as converged where the scaled gradient J^T r vanishes.
  if (!out.converged) {
    double g_max = 0;
    for (std::size_t j = 0; j < m; ++j) {
      double g = 0;
      for (std::size_t i = 0; i < n; ++i) g += J[i][j] * width(parameters[j]) / pr.s[i] * (y.value[i] - targets[i].value) / pr.s[i];
      g_max = std::max(g_max, std::abs(g));
    }
    out.converged = g_max <= 1e-6 * (1 + out.chi2_after);
  }
  if (!out.converged) {
    out.refused = true;
    out.reason = std::string("the minimiser did not converge (") + gsl_strerror(status) + " after " +
                 std::to_string(out.iterations) + " iterations): no intervals";
  } else if (!at_end.ok) {
    out.refused = out.ill_posed = true;
    out.reason = "at the solution: " + at_end.reason;
  }
  // A small ensemble's se is itself uncertain: the quantile is Student's t at the
  // Welch-Satterthwaite degrees of freedom of the least determined target,
  // nu_i = s_i^4 / (se_i^4 / (K_i - 1)) (the target's sigma taken as known), 1.96 without samples.
  double nu = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n && i < y.samples.size(); ++i) {
    long K = 0;
    for (double x : y.samples[i]) K += std::isfinite(x);
    if (K >= 2 && y.se[i] > 0) nu = std::min(nu, std::pow(pr.s[i], 4) / (std::pow(y.se[i], 4) / double(K - 1)));
  }
  out.quantile = std::isfinite(nu) ? gsl_cdf_tdist_Pinv(0.975, nu) : 1.959964;
  for (std::size_t j = 0; j < m; ++j) {
    const double sd = at_end.sd_in_widths[j] * width(parameters[j]);
    out.sd.push_back(sd);
    out.lo95.push_back(std::max(parameters[j].lo, p[j] - out.quantile * sd));
    out.hi95.push_back(std::min(parameters[j].hi, p[j] + out.quantile * sd));
  }
  return out;
}

}  // namespace liq::loop
