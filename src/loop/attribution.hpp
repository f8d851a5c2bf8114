#pragma once
// The loop's judgement (issue 16, items 1c-1e; DESIGN.md section 6): given the residuals
// r_c = ln N_model,c - ln N_measured,c over the measured conditions with their covariance V,
// and each candidate effect's measured signature (the change of ln N_L it makes per condition,
// at magnitudes inside its prior, on common packings), say whether the residual is significant,
// which candidate explains it, and at what magnitude.
//
// Significance: generalised least squares on V, one test of the level (the weighted mean of r)
// and one of the slope against each condition descriptor that varies in the data (ln f, CSR,
// q_s/sigma'_3c, Dr, waveform), each z-tested, Holm-corrected over the family at alpha (0.05):
// the residual is significant when any test rejects.
//
// Candidates: the model with a candidate at magnitude m predicts the residual r + S(m), with S
// the signature, interpolated piecewise linearly in m through the null (S = 0) and the measured
// magnitudes, and chi2 on the same V as every other model. No level is free: the base parameters
// are re-calibrated to the CU targets at every magnitude (so no effect can win by redoing the
// calibration's job), and a level left over is the generic term's, which a candidate must beat.
// m is fitted inside the measured range (which spans the prior); a discrete alternative
// (Hertz-Mindlin against the linear law) has no parameter. Score: AICc = chi2 + 2k +
// 2k(k+1)/(n-k-1). Reference: the generic discrepancy, a level and slopes in the varying
// descriptors, the best subset of any size (the level alone included), at most n-2 parameters.
// A candidate beats it only with a shape no linear term of as few parameters gives as well: a
// signature linear in one descriptor competes with a level and one slope (2 parameters against
// its 1), which it beats by about 2.4 in AICc on average at n = 9 (the margin is 2).
//
// Without a re-calibrated base (free_level, what the loop runs today: there is no calibrated
// material), a level left in the residual may be the base's error (its parameters, its size), and
// a candidate whose signature is nearly a level (Hertz-Mindlin, compressibility) would fit it: so
// every candidate gets a free level (one parameter more), and is judged by the shape it gives the
// residual; a signature linear in one descriptor then ties the generic level-and-slope term and
// cannot win. That is the price of judging without the calibration.
//
// Verdict, margin 2 in AICc:
//   none         the residual is not significant (nothing is added);
//   effect       the best candidate beats the discrepancy term by the margin, beats every other
//                candidate by it, leaves no significant residual (level or slope), and is not
//                held at a bound of its prior beyond which its fit would go;
//   ambiguous    as effect, but another candidate is within the margin (both named);
//   unexplained  otherwise: significant, and no in-prior magnitude of any candidate explains
//                it better than the generic term (each candidate's needed magnitude, from its
//                signature's slope extended beyond the prior, is reported against the prior).
#include <string>
#include <vector>

#include <Eigen/Dense>

namespace liq::loop {

struct Residuals {
  Eigen::VectorXd r;  // ln N_model - ln N_measured, per condition
  Eigen::MatrixXd V;  // its covariance: the lab's scatter, the model's, systematics
};

// A condition descriptor over the measured conditions (ln_f, CSR, static_ratio, Dr, waveform as
// 0 / 1, ...). Only those that vary enter (varies()).
struct Descriptor {
  std::string name;
  Eigen::VectorXd x;
  bool varies() const;
};

struct PatternTest {
  std::string name;  // "level" or a descriptor's name
  double estimate = 0, se = 0, z = 0, p = 1, p_holm = 1;
  bool rejected = false;
};

struct Diagnosis {
  std::vector<PatternTest> tests;  // the level first, then each varying descriptor
  bool significant = false;
};

Diagnosis diagnose(const Residuals& residuals, const std::vector<Descriptor>& descriptors, double alpha = 0.05,
                   bool test_level = true);
// Holm's step-down adjusted p-values, in the order given.
std::vector<double> holm_adjust(const std::vector<double>& p);

// A candidate's signature: measured on common packings at magnitudes other than its null.
struct Signature {
  std::string name;
  double null_value = 0;                  // the magnitude at which the candidate is off
  double prior_lo = 0, prior_hi = 0;      // its physical prior (or the wider one given to the loop)
  bool discrete = false;                  // on or off, no magnitude (Hertz-Mindlin)
  std::vector<double> magnitudes;         // measured, other than the null
  std::vector<Eigen::VectorXd> change;    // per magnitude: ln N_L with minus without, per condition
  std::vector<Eigen::VectorXd> variance;  // per magnitude: the variance of each change
  // The change and its variance at m, interpolated linearly between the null and the measured
  // magnitudes (held at the nearest end outside them).
  void at(double m, Eigen::VectorXd& change_at, Eigen::VectorXd& variance_at) const;
  double lowest() const;   // the measured range, null included
  double highest() const;
};

struct CandidateFit {
  std::string name;
  double magnitude = 0;
  double offset = 0;        // the fitted level, with a free level (else 0)
  double chi2 = 0, aicc = 0;
  int parameters = 0;
  bool discrete = false;    // on or off: no magnitude to fit or extend
  bool explains = false;    // no significant residual after (level or slope)
  bool at_bound = false;    // the fit sits at an end of the measured range
  double needed = 0;        // the magnitude a fit of the signature's slope without bounds needs
  double prior_lo = 0, prior_hi = 0;
  Eigen::VectorXd after;    // the residual it predicts after: r + S(m) (- the level, when free)
  Diagnosis diagnosis;      // of `after`
};

CandidateFit fit_candidate(const Residuals& residuals, const Signature& signature,
                           const std::vector<Descriptor>& descriptors, double alpha = 0.05, bool free_level = false);

struct DiscrepancyFit {
  std::vector<std::string> terms;  // "level" and the descriptors of the best subset
  Eigen::VectorXd coefficients;
  double chi2 = 0, aicc = 0;
  int parameters = 0;
};

DiscrepancyFit fit_discrepancy(const Residuals& residuals, const std::vector<Descriptor>& descriptors);

struct Verdict {
  std::string kind;                // effect | ambiguous | unexplained | none
  std::vector<std::string> names;  // effect: one; ambiguous: the candidates within the margin
  double magnitude = 0;            // effect: the fitted magnitude; unexplained: the best candidate's need
  std::string reason;
  Diagnosis diagnosis;             // of the residual before
  std::vector<CandidateFit> candidates;  // in the order given
  DiscrepancyFit discrepancy;
};

Verdict attribute(const Residuals& residuals, const std::vector<Signature>& signatures,
                  const std::vector<Descriptor>& descriptors, double margin = 2.0, double alpha = 0.05,
                  bool free_level = false);

double aicc(double chi2, int parameters, long conditions);

}  // namespace liq::loop
