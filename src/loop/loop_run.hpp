#pragma once
// `liq loop` (issue 16, item 1; DESIGN.md section 6): the model run on a measured data set's
// cyclic conditions as an ensemble, its residuals r_c = ln N_model,c - ln N_measured,c with their
// covariance, each candidate effect's signature measured on the same packings at magnitudes
// inside its prior, the verdict of loop/attribution, the winner added at its fitted magnitude
// and run again, and the errors before and after.
//
// The residual's covariance: the lab's scatter (the outcome's sigma_ln, else the data set's
// sigma_lnN, else 0.3) on the diagonal; the model's estimates (stats of the packings, correlated
// between conditions through the shared packings: loop/residuals); and a systematic offset
// between the model's specimen and the lab's (a periodic cell against a cylinder), given as
// MEAN:SD in ln N_L and carried fully correlated. Not yet in it: the calibration's uncertainty
// (there is no calibrated material; the loop says so), and the signatures are measured without
// re-calibrating the base parameters at each magnitude (recorded as `recalibrated 0`).
//
// Collective over comm: the ensembles spread over every rank; rank 0 judges, writes and prints.
#include <mpi.h>

#include <limits>
#include <map>
#include <string>
#include <vector>

#include "loop/attribution.hpp"

namespace liq::loop {

struct LoopRequest {
  std::string measured, study, output = "loop.h5";
  std::string store;                    // "" = <output stem>.replicas/; loops on one study may share one
  std::vector<std::string> fixed;       // `key=value` for every replica
  std::vector<std::string> candidates;  // names ("" = every candidate the base can carry)
  std::vector<std::string> priors;      // NAME=LO:HI: a wider prior given to the loop
  std::vector<std::string> tests;       // measured test ids ("" = every cyclic N_L of `source`)
  std::string source = "lab";           // lab (and synthetic) | model
  long magnitudes = 3;                  // per candidate, other than the null
  long packings = 0;                    // per condition (0: the study's)
  double lab_sigma = std::numeric_limits<double>::quiet_NaN();  // overrides every sigma_ln
  double sensitivity_sigma = 0.5;       // the verdict again with this lab scatter where it was the default
  double offset = 0, offset_sd = 0;     // model specimen -> lab specimen, ln N_L
  double margin = 2.0, alpha = 0.05;
  // > 0: the null case by parametric bootstrap, this many draws: residuals from N(0, V) (no
  // effect), the measured signatures redrawn from N(S, their variance), each judged as the data
  // were: the false-alarm rate of this loop's conditions, covariance and candidates.
  long null_draws = 0;
  long null_seed = 1;
  bool resume = false, quiet = false;
  double watchdog = 1800;
  std::string command_line;
};

struct LoopCondition {
  std::string id, why;  // why: empty when the condition enters the comparison
  double N_measured = 0, sigma_ln = 0;
  std::string sigma_source;
  double ln_f = 0, csr = 0, static_ratio = 0, Dr = 0, waveform = 0;  // waveform: 1 biased_sine, 0 two-way
  double before = 0, before_lo = 0, before_hi = 0;  // model, cycles (median and 95%)
  double after = 0, after_lo = 0, after_hi = 0;
  bool used = false;
};

struct LoopOutcome {
  enum class Ended { finished, refused, stopped, failed } ended = Ended::finished;
  std::string message, last_line;
  Verdict verdict, sensitivity;
  std::vector<LoopCondition> conditions;
  double rmse_before = 0, rmse_after = 0, loco_rmse = 0, mre_before = 0, mre_after = 0;
  std::map<std::string, long> null_verdicts;  // verdict kind -> draws
  double null_effect_upper = 0;               // Clopper-Pearson 95% upper bound of P(effect)
};

LoopOutcome run_loop(const LoopRequest& request, MPI_Comm comm);

}  // namespace liq::loop
