#pragma once
// Isotropic consolidation over 5 packing seeds (issue 3, acceptance 2): sigma'_3c = 100 kPa
// within 1% on every boundary; the reached Dr (after consolidation, with the material's
// friction back) within 0.03 of the target on average and within 0.06 for each seed. Dr is
// measured against the DEM's own limits of the same specimen type; in a cylinder the void
// ratio is that of the measurement spheres, at least 3 d50 from every wall.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "lab/specimen.hpp"
#include "lab/stages.hpp"
#include "support/lab_fixtures.hpp"

namespace liq::test {

struct Consolidated {
  lab::Stresses stress;
  double Dr = 0;
  long particles = 0;
};

inline Consolidated consolidate(const io::ReplicaSpec& spec) {
  Silent silent;
  lab::ReplicaResult res;
  lab::Specimen sp = lab::prepare_specimen(spec, silent, res);
  sp.cell->system().set_local_damping(spec.material.local_damping);
  lab::Servo servo(*sp.cell, lab::ServoSettings{});
  lab::LabContext ctx{spec, *sp.cell, servo, sp.d50, silent, res};
  lab::consolidate(ctx);
  return {sp.cell->stresses(), res.Dr_reached, res.particles};
}

inline void check_seeds(const std::string& config, std::vector<std::string> overrides) {
  const double s3 = 100e3, target = 0.4;
  overrides.push_back("specimen.relative_density=0.4");
  overrides.push_back("consolidation.sigma3=100.0e3");
  double sum = 0;
  const int seeds = 5;
  for (int seed = 1; seed <= seeds; ++seed) {
    auto o = overrides;
    o.push_back("specimen.seed=" + std::to_string(seed));
    const auto c = consolidate(lab_spec(config, o));
    const auto& st = c.stress;
    std::printf("%s seed %d (%ld particles): top %.2f bottom %.2f lateral %.2f/%.2f kPa, Dr %.3f\n",
                config.c_str(), seed, c.particles, st.top / 1e3, st.bottom / 1e3, st.lateral_x / 1e3,
                st.lateral_y / 1e3, c.Dr);
    for (double s : {st.top, st.bottom, st.lateral_x, st.lateral_y}) EXPECT_NEAR(s, s3, 0.01 * s3);
    EXPECT_NEAR(c.Dr, target, 0.06) << "seed " << seed;
    sum += c.Dr;
  }
  std::printf("%s: mean Dr %.3f (target %.2f)\n", config.c_str(), sum / seeds, target);
  EXPECT_NEAR(sum / seeds, target, 0.03);
}

}  // namespace liq::test
