#pragma once
// The candidate effects the loop may add (issue 16, item 1d): each a scalar magnitude with a
// null value (the model without it) and a physical prior, or a discrete alternative, and the
// replica keys that switch it on. Magnitudes, units and priors are those the effects and laws
// declare (src/dem/models, src/lab/drainage_*.cpp; `liq list`):
//   rate_friction     a, d mu / d ln v                  null 0  prior [-0.01, 0.02]
//   fluid_drag        eta, Pa s (pore water's drag)       null 0  prior [0, 1.3e-3]
//   partial_drainage  k, m/s (through the specimen ends)  null 0  prior [0, 6.5e-9]
//   compressibility   1/K_f, 1/Pa (pore fluid)           null 0  prior [0, 1/6e8]
//   hertz_mindlin     on / off (against the linear law; G matched to its stiffness at sigma'_3c)
// The rolling friction mu_r is a candidate only when the calibration left it free; there is no
// calibrated material yet, so it is not in the default list.
#include <string>
#include <vector>

namespace liq::loop {

struct Candidate {
  std::string name;
  std::string magnitude;  // what the magnitude is, with its unit
  double null_value = 0, prior_lo = 0, prior_hi = 0;
  bool discrete = false;
  std::string doc;
};

const std::vector<Candidate>& candidate_library();
// Throws io::ConfigError naming the valid names.
const Candidate& find_candidate(const std::string& name, const std::string& where);

// The replica keys (`key=value`) that switch `c` on at magnitude m on the base whose resolved
// config is `resolved_yaml`. Throws io::ConfigError when the base cannot carry the candidate
// (e.g. rate friction needs a Coulomb tangential law), naming why.
std::vector<std::string> candidate_overrides(const Candidate& c, double m, const std::string& resolved_yaml,
                                             const std::string& where);

// The magnitudes at which a signature is measured, `count` of them other than the null: the
// prior's end farthest from the null first (the in-prior maximum signature), then its other end
// when the null lies inside, then evenly between the null and the far end.
std::vector<double> signature_magnitudes(const Candidate& c, long count);

}  // namespace liq::loop
