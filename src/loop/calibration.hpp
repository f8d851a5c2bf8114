#pragma once
// The fitting core of `liq calibrate` (issue 14, item 4): free micro-parameters, each with a
// uniform prior [lo, hi], fitted to measured targets by GSL's trust-region least squares
// (Levenberg-Marquardt) on r_i = (prediction_i - target_i) / s_i, s_i^2 = sigma_i^2 + se_i^2
// (the target's uncertainty and the standard error of the model's ensemble mean). The
// parameters stay inside their priors through p = lo + (hi - lo) (1 + sin u) / 2.
//
// The forward model is an ensemble in practice: noisy, so its Jacobian is taken by central
// differences with steps of a stated fraction (>= 5%) of each prior width, never GSL's own
// tiny steps, which would differentiate the packing noise. s_i takes the model's se at the
// start for the fit and at the solution for the intervals.
//
// The ill-posed rule, applied at the start and at the solution, on the Jacobian scaled by each
// target's s_i and each parameter's prior width, J_ij = dpred_i/dp_j * width_j / s_i: refused,
// naming the parameter, when more parameters are free than targets, when no target responds to
// one beyond the model's noise (every slope within 3 of its standard errors), when the targets
// do not determine one (the rank of J), or when a parameter's standard deviation,
// sqrt((J^T J)^-1_jj) in prior widths, exceeds one half. The marginal test is the issue's
// "a direction's sd exceeds half its prior width": the sd of w.p is at most sum |w_j| sd_j,
// and w spans sum |w_j| widths of the prior box, so the worst direction is an axis.
//
// What sigma must hold: a lab result is one specimen and the ensemble mean predicts the mean of
// specimens, so sigma includes the specimen-to-specimen scatter (not only the lab's reading
// error). Not yet modelled: the correlation between targets measured on the same packings (the
// covariance treats them as independent), and the t quantile of a small ensemble's se.
#include <functional>
#include <string>
#include <vector>

namespace liq::loop {

struct FreeParameter {
  std::string key;      // a replica config key (material.contact.normal.E, ...)
  double lo = 0, hi = 0;  // the prior
  double start = 0;     // first trial point, inside [lo, hi]
};

struct Target {
  std::string name;
  double value = 0, sigma = 0;  // the measured value and its standard uncertainty
};

// The model at one point: a prediction per target, with the standard error of each (0 for an
// exact model).
struct Prediction {
  std::vector<double> value, se;
  // Optional: each target's value per packing (NaN where that replica failed). Two points'
  // samples of the same packings are paired (common random numbers), so a finite-difference
  // slope's noise is the spread of the per-packing slopes, not the means' se combined.
  std::vector<std::vector<double>> samples;
};
using ForwardModel = std::function<Prediction(const std::vector<double>& parameters)>;

struct CalibrationOptions {
  double step_fraction = 0.05;  // finite-difference step, in prior widths (>= 0.05)
  long max_iterations = 30;
  double max_sd_in_widths = 0.5;  // the ill-posed rule's bound
  // Converged when an accepted step moves every parameter by less than this many prior widths:
  // a noisy model's steps far below its finite-difference step only chase noise, each at the
  // cost of a new ensemble.
  double x_tolerance = 1e-3;
};

struct Identifiability {
  bool ok = true;
  std::string reason;                   // names the parameter when not ok
  std::vector<double> sd_in_widths;     // per parameter (inf when not determined)
};

struct Trial {
  std::vector<double> parameters, predictions;
  double chi2 = 0;
};

struct CalibrationResult {
  bool refused = false;    // no intervals: ill-posed, or the minimiser did not converge
  bool ill_posed = false;  // refused by the ill-posed rule (the reason names the parameter)
  std::string reason;
  std::vector<double> value, sd, lo95, hi95;  // per parameter; the interval clipped to the prior
  std::vector<double> before, after;          // predictions at the start and at the solution
  double chi2_before = 0, chi2_after = 0;
  long dof = 0;  // targets - parameters: chi2_after's degrees of freedom (0: no test of fit)
  std::vector<Trial> trials;                  // every forward evaluation, in order
  long iterations = 0;
  bool converged = false;
  double quantile = 1.959964;  // of the 95% intervals: Student's t at the least determined target's dof
};

// The ill-posed rule on a Jacobian (rows: targets, columns: parameters) and the targets' s_i.
// jacobian_sd: each slope's standard error (empty: an exact model).
Identifiability identifiability(const std::vector<std::vector<double>>& jacobian, const std::vector<double>& s,
                                const std::vector<FreeParameter>& parameters, double max_sd_in_widths,
                                const std::vector<std::vector<double>>& jacobian_sd = {});

CalibrationResult calibrate(const std::vector<FreeParameter>& parameters, const std::vector<Target>& targets,
                            const ForwardModel& model, const CalibrationOptions& options = {});

}  // namespace liq::loop
