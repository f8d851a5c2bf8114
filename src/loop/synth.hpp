#pragma once
// `liq synth` (issue 16, item 2): a measured data set made by the model, with an effect on that
// the file does not declare, for proving the loop. The study gives the conditions (its factors),
// the specimen and its size, the packings' number; the effect is a loop candidate at a magnitude
// (NAME=VALUE) and/or any replica keys (`--set`: a change outside the candidate library, such as
// another grading, or base parameters perturbed). Each condition's N_L is its ensemble's median
// (the censored log-normal estimate of loop/residuals) times exp(noise), noise ~ N(0, sigma^2)
// from the given seed; a condition without an estimate is left out, and said so.
//
// Packings: each condition has its own (as each lab test has its own specimen), so the errors of
// the data's medians are independent between conditions; its seed is hash("liq synth", the
// study's seed, K, the condition), never a study's own, so no packing of a loop is shared
// except by a 2^-63 chance.
//
// The file: source `synthetic`, provenance "synthetic: liq synth, condition k", and as each
// N_L's sigma_ln the noise and the median's standard error together; neither the effect nor the
// keys are written.
#include <mpi.h>

#include <string>
#include <vector>

namespace liq::loop {

struct SynthRequest {
  std::string study, output = "synthetic.yaml";
  std::string effect;               // NAME=VALUE ("" = none)
  std::vector<std::string> fixed;   // `key=value` for every replica
  double noise = 0.3;               // sigma of ln N_L
  long seed = 1;                    // K: the noise and the packings
  long packings = 0;                // per condition (0: the study's)
  bool resume = false, quiet = false;
  double watchdog = 1800;
};

struct SynthOutcome {
  enum class Ended { finished, refused, stopped, failed } ended = Ended::finished;
  std::string message;
  long written = 0;
  double noise_rms = 0;  // the realised noise, sqrt(mean draw^2): the floor of a loop's RMSE
  std::vector<std::string> dropped;  // conditions without an estimate, with why
};

SynthOutcome run_synth(const SynthRequest& request, MPI_Comm comm);

}  // namespace liq::loop
