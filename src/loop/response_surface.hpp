#pragma once
// The response-surface fit of `liq calibrate --method surface` (issue 14, item 4), for a forward
// model whose value at a point is not a smooth function of the parameters: a stiffness enters
// the preparation, so every trial point prepares its own packings (the seed paper's fit: E_c
// 0.03% apart gave a mean peak q of 333 and 291 kPa), and neither a finite difference nor a
// trust-region step then means anything. Instead the model runs once at each point of a fixed
// design, the 3^m factorial about the start (half-span `span` prior widths, shifted inside the
// prior), and each target's log is fitted linear in the parameters by weighted least squares,
// the weights from each point's standard error:
//   ln y_i(p) = b_i0 + sum_j b_ij (p_j - c_j) / w_j        (c the design's centre, w the prior width)
// Scatter between the points beyond their se inflates the coefficients' covariance by chi2/dof
// (when above 1). With common_packings (the DEM: every point starts from the study's seeds) the
// packings' own deviation from the population mean is shared by all points: it moves the
// intercept, not the slopes, and no residual shows it, so the intercept's variance takes the
// points' mean se^2 in full. The targets are then solved for (weighted least squares in the
// parameters when there are more targets than parameters), and the 95% intervals are the
// percentiles of a parametric bootstrap that draws the coefficients and the targets (`draws`
// draws; a draw whose surface cannot be solved, or whose slopes reverse its orientation, the
// sign of det B, counts against the fit: above 2.5% of them it is refused; the sd the rule
// bounds is the draws' interquartile range / 1.349, which a few near-singular draws cannot
// dominate). The ill-posed rule is the
// trust-region fit's (calibration.hpp), on the surface's slopes at the solution. The model is run
// once more at the solution: its predictions there are the fit's check (a linear surface that
// misses them by more than their uncertainty is reported, not hidden).
// `curved` adds a square term along each named direction, + b_ijj x_j^2 (the design's three
// levels hold it), and the targets are then solved for by Gauss-Newton: the seed paper's ln peak
// q is concave in mu over its design (0.20 -> 0.27 -> 0.33: +1.11, +0.59), so a plane through
// the three levels meets 285 kPa at a mu whose check reads 385. Only named directions: a full
// quadric's squares and interactions along a weak direction (E_c moves ln q by ~0.2 across the
// design, against an se of ~0.14 per point) are noise, fold the surface, and leave most draws
// without a solution (unit/response_surface_test).
//
// Not modelled: the correlation between targets measured on the same packings (each target's
// coefficients are drawn independently), and the packings' own structure: the DEM's points at
// one E_c share packings and points at another do not; common_packings (the shipped setting)
// is conservative there, and when the noise is independent its mu intervals are about twice as
// wide as they need be (unit/response_surface_test). Resampling the packings jointly from
// Prediction::samples would take each structure as it is.
#include <cstdint>
#include <vector>

#include "loop/calibration.hpp"

namespace liq::loop {

struct SurfaceOptions {
  double span = 0.25;           // half-span of the design, in prior widths
  std::vector<std::size_t> curved;  // parameters (indices) along which ln y also has a square term
  long draws = 2000;            // bootstrap draws for the intervals
  std::uint64_t seed = 1;       // of the bootstrap
  bool common_packings = true;  // every design point shares its packings (see above)
  double max_sd_in_widths = 0.5;
};

struct SurfaceDetail {
  std::vector<std::vector<double>> design;        // the design points (parameters)
  std::vector<std::vector<double>> coefficients;  // per target: b_i0, b_i1..b_im, then b_i,jj per curved j
  std::vector<std::vector<double>> coefficient_se;
  std::vector<double> chi2_per_dof;               // per target: the points' scatter about the plane
  bool extrapolated = false;                      // the solution lies outside the design's box
  long failed_draws = 0;                          // bootstrap draws without a solution
  long draws_short_of = 0;                        // curved draws whose top is short of the targets (at their top)
};

CalibrationResult fit_response_surface(const std::vector<FreeParameter>& parameters,
                                       const std::vector<Target>& targets, const ForwardModel& model,
                                       const SurfaceOptions& options = {}, SurfaceDetail* detail = nullptr);

}  // namespace liq::loop
