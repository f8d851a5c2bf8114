#include "stats/censored_normal.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_linalg.h>
#include <gsl/gsl_multimin.h>
#include <gsl/gsl_multifit.h>
#include <gsl/gsl_sf_erf.h>

#include <cmath>
#include <stdexcept>

namespace liq::stats {
namespace {

struct Data {
  const std::vector<std::vector<double>>* x;
  const std::vector<double>* y;
  const std::vector<bool>* censored;
  std::size_t p;
};

constexpr double kLogSqrt2Pi = 0.91893853320467274178;

// ln Q(z) = ln P(Z > z), accurate far in the tail (a censored point well above the fit).
double log_upper_tail(double z) { return gsl_sf_log_erfc(z / M_SQRT2) - M_LN2; }

// Negative log-likelihood and its gradient in theta = (beta, ln sigma).
double nll(const gsl_vector* th, void* params, gsl_vector* grad) {
  const Data& d = *static_cast<Data*>(params);
  const double ls = gsl_vector_get(th, d.p), s = std::exp(ls);
  double f = 0;
  if (grad) gsl_vector_set_zero(grad);
  for (std::size_t i = 0; i < d.y->size(); ++i) {
    const auto& xi = (*d.x)[i];
    double mu = 0;
    for (std::size_t j = 0; j < d.p; ++j) mu += xi[j] * gsl_vector_get(th, j);
    const double z = ((*d.y)[i] - mu) / s;
    double dfdz;
    if ((*d.censored)[i]) {  // f_i = -ln Q(z)
      const double lq = log_upper_tail(z);
      f -= lq;
      dfdz = std::exp(-0.5 * z * z - kLogSqrt2Pi - lq);  // hazard phi(z)/Q(z)
    } else {  // f_i = ln sigma + z^2/2 + ln sqrt(2 pi)
      f += ls + 0.5 * z * z + kLogSqrt2Pi;
      dfdz = z;
    }
    if (grad) {  // z = (y - x.beta)/sigma: dz/dbeta_j = -x_j/sigma, dz/d ln sigma = -z
      for (std::size_t j = 0; j < d.p; ++j) *gsl_vector_ptr(grad, j) -= dfdz * xi[j] / s;
      *gsl_vector_ptr(grad, d.p) += -dfdz * z + ((*d.censored)[i] ? 0.0 : 1.0);
    }
  }
  return f;
}
double nll_f(const gsl_vector* th, void* p) { return nll(th, p, nullptr); }
void nll_df(const gsl_vector* th, void* p, gsl_vector* g) { nll(th, p, g); }
void nll_fdf(const gsl_vector* th, void* p, double* f, gsl_vector* g) { *f = nll(th, p, g); }

}  // namespace

CensoredFit fit_censored_normal(const std::vector<std::vector<double>>& x, const std::vector<double>& y,
                                const std::vector<bool>& censored) {
  CensoredFit fit;
  const std::size_t n = y.size();
  if (n == 0 || x.size() != n || censored.size() != n) return fit;
  const std::size_t p = x[0].size();
  std::size_t uncensored = 0;
  for (std::size_t i = 0; i < n; ++i) {
    if (x[i].size() != p) throw std::invalid_argument("fit_censored_normal: ragged covariates");
    uncensored += censored[i] ? 0 : 1;
  }
  if (uncensored < p + 1) return fit;  // the likelihood has no finite maximum
  {  // identical uncensored responses with no censoring spread: sigma -> 0
    double lo = 1e300, hi = -1e300;
    for (std::size_t i = 0; i < n; ++i)
      if (!censored[i]) lo = std::min(lo, y[i]), hi = std::max(hi, y[i]);
    if (!(hi > lo)) return fit;
  }

  // Start from least squares on every response as if uncensored.
  gsl_matrix* X = gsl_matrix_alloc(n, p);
  gsl_vector* Y = gsl_vector_alloc(n);
  for (std::size_t i = 0; i < n; ++i) {
    for (std::size_t j = 0; j < p; ++j) gsl_matrix_set(X, i, j, x[i][j]);
    gsl_vector_set(Y, i, y[i]);
  }
  gsl_vector* b0 = gsl_vector_alloc(p);
  gsl_matrix* c0 = gsl_matrix_alloc(p, p);
  double chisq = 0;
  gsl_multifit_linear_workspace* w = gsl_multifit_linear_alloc(n, p);
  gsl_multifit_linear(X, Y, b0, c0, &chisq, w);
  gsl_multifit_linear_free(w);

  Data data{&x, &y, &censored, p};
  gsl_vector* th = gsl_vector_alloc(p + 1);
  for (std::size_t j = 0; j < p; ++j) gsl_vector_set(th, j, gsl_vector_get(b0, j));
  gsl_vector_set(th, p, std::log(std::max(std::sqrt(chisq / double(n)), 1e-3)));

  gsl_multimin_function_fdf fn{&nll_f, &nll_df, &nll_fdf, p + 1, &data};
  gsl_multimin_fdfminimizer* m = gsl_multimin_fdfminimizer_alloc(gsl_multimin_fdfminimizer_vector_bfgs2, p + 1);
  gsl_multimin_fdfminimizer_set(m, &fn, th, 0.1, 0.1);
  int status = GSL_CONTINUE, it = 0;
  for (; it < 500 && status == GSL_CONTINUE; ++it) {
    if (gsl_multimin_fdfminimizer_iterate(m)) break;  // no further progress: at the optimum
    status = gsl_multimin_test_gradient(m->gradient, 1e-9);
  }
  fit.iterations = it;
  gsl_vector_memcpy(th, m->x);
  fit.log_likelihood = -m->f;

  // Observed information by central differences of the analytic gradient.
  const std::size_t q = p + 1;
  gsl_matrix* H = gsl_matrix_alloc(q, q);
  gsl_vector* g1 = gsl_vector_alloc(q);
  gsl_vector* g2 = gsl_vector_alloc(q);
  gsl_vector* t = gsl_vector_alloc(q);
  for (std::size_t j = 0; j < q; ++j) {
    const double h = 1e-5 * std::max(1.0, std::abs(gsl_vector_get(th, j)));
    gsl_vector_memcpy(t, th);
    gsl_vector_set(t, j, gsl_vector_get(th, j) + h);
    nll(t, &data, g1);
    gsl_vector_set(t, j, gsl_vector_get(th, j) - h);
    nll(t, &data, g2);
    for (std::size_t k = 0; k < q; ++k) gsl_matrix_set(H, k, j, (gsl_vector_get(g1, k) - gsl_vector_get(g2, k)) / (2 * h));
  }
  for (std::size_t j = 0; j < q; ++j)  // symmetrise the differenced Hessian
    for (std::size_t k = j + 1; k < q; ++k) {
      const double a = 0.5 * (gsl_matrix_get(H, j, k) + gsl_matrix_get(H, k, j));
      gsl_matrix_set(H, j, k, a);
      gsl_matrix_set(H, k, j, a);
    }
  gsl_set_error_handler_off();
  const bool pd = gsl_linalg_cholesky_decomp1(H) == GSL_SUCCESS;
  if (pd && gsl_linalg_cholesky_invert(H) == GSL_SUCCESS) {
    fit.ok = std::isfinite(gsl_vector_get(th, p));
    fit.beta.resize(p);
    for (std::size_t j = 0; j < p; ++j) fit.beta[j] = gsl_vector_get(th, j);
    fit.sigma = std::exp(gsl_vector_get(th, p));
    fit.cov.assign(q, std::vector<double>(q));
    for (std::size_t j = 0; j < q; ++j)
      for (std::size_t k = 0; k < q; ++k) fit.cov[j][k] = gsl_matrix_get(H, j, k);
  }
  for (auto* v : {Y, b0, th, g1, g2, t}) gsl_vector_free(v);
  for (auto* a : {X, c0, H}) gsl_matrix_free(a);
  gsl_multimin_fdfminimizer_free(m);
  return fit;
}

}  // namespace liq::stats
