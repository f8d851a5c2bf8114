#pragma once
// The internal consistency of a measured data set (`liq data check`): what its numbers say about
// each other, before any model is compared with them. Each check is generic (labels, the plan,
// the claims a source makes about its own numbers, physical bounds); none knows the seed paper.
#include <string>
#include <vector>

#include "io/measured_spec.hpp"

namespace liq::loop {

struct Finding {
  std::string check;    // the check's name (README, "liq data check")
  // "inconsistent" (the numbers contradict each other), "implausible" (against a physical bound
  // or a measuring error), "not stated" (what a comparison needs is missing), "as rounded"
  // (holds only within the rounding of the published numbers), "holds".
  std::string verdict;
  std::string message;
  std::vector<std::string> where;  // file:line of each entry involved
};

std::vector<Finding> check_measured_set(const io::MeasuredSet& set);

// The radius at which a random packing of equal spheres with linear contacts (kn, ks),
// coordination Z and solid fraction phi has the Young's modulus E, by the affine (Voigt)
// estimate: K = Z phi kn / (6 pi R), G = Z phi (2 kn + 3 ks) / (20 pi R), drained
// E = 3 K (1 - 2 nu) with nu = (kn - ks) / (4 kn + ks), undrained (constant volume) E_u = 3 G.
// Real packings are softer than affine, so the estimate bounds the radius from above.
double affine_radius_for_modulus(double kn, double ks, double Z, double phi, double E, bool undrained);

// The largest ru = du/sigma'_3c a triaxial specimen can reach while a deviator q >= q_min > 0
// is applied at constant cell pressure, if its stress ratio q/p' cannot exceed
// M = 6 sin(phi) / (3 - sin(phi)): ru <= 1 - q_min (1/M - 1/3) / sigma'_3c.
double max_ru_one_way(double q_min, double sigma3c, double phi_deg);

}  // namespace liq::loop
