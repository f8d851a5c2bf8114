// Undrained elastic response (issue 3, acceptance 4). At constant volume an isotropic elastic
// skeleton cannot change its mean effective stress (dp' = K deps_v = 0), so a deviator step dq
// raises the pore pressure by du = dq/3: sigma'_a + 2 sigma'_r stays fixed and
// sigma'_a - sigma'_r grows by dq, so sigma'_r falls by dq/3.
// The packing must be dense (Dr >= 0.8, little sliding) and near-isotropic (a_c < 0.02). The
// fabric's sampling noise alone is a_c ~ 3/sqrt(C) for C contacts, so a_c < 0.02 needs
// ~25k contacts: 8000 particles. They are prepared with mu_prep = 0.01, not frictionless (the
// e_min protocol): Dr ~ 0.94 and nearly as many contacts in 247k steps instead of 857k (a
// frictionless packing creeps under the servo for most of its steps).
// The step is dq = 0.01 sigma'_3c, applied undrained by the static-shear stage; 10% on du/dq
// is the tolerance (the residual anisotropy and sliding each shift it by a few %).
// Also reports the paper_pfc variant's du for 30 kPa beside the paper's 9.25-9.30 kPa.
#include <gtest/gtest.h>

#include <cstdio>

#include "lab/density_limits.hpp"
#include "lab/replica_file.hpp"
#include "lab/specimen.hpp"
#include "lab/stages.hpp"
#include "measure/contacts.hpp"
#include "measure/fabric.hpp"
#include "support/lab_fixtures.hpp"

namespace liq::test {
namespace {

constexpr double kPrepFriction = 0.01;

TEST(UndrainedElastic, PorePressureIsOneThirdOfTheDeviatorStep) {
  auto spec = quick_spec({"specimen.particles=8000", "static_shear.q=1.0e3", "static_shear.drainage=undrained"});
  const double s3 = spec.consolidation.sigma3;
  // Dr against the quick specimen's limits (same material, grading and protocol; the limits
  // of 600 and 8000 particles differ by far less than the 0.2 margin to Dr = 0.8).
  auto quick = quick_spec();
  const auto limits = lab::density_limits(quick.material, quick.specimen, s3, test_cache_dir(), nullptr);
  // The first packing of seeds 7-9 that meets the precondition; which one does is
  // decided by the packing alone, before any deviator is applied.
  lab::Specimen sp;
  bool dense_and_isotropic = false;
  for (int seed = 7; seed <= 9 && !dense_and_isotropic; ++seed) {
    sp = lab::prepare_by_friction(spec.material, spec.specimen, 8000, s3, kPrepFriction, seed,
                                  lab::ServoSettings{});
    const double Dr = limits.relative_density(sp.void_ratio);
    const auto fabric = measure::fabric(measure::current_contacts(sp.cell->system()));
    std::printf("packing seed %d: %ld steps, e %.4f, Dr %.3f, a_c %.4f\n", seed, sp.steps, sp.void_ratio, Dr,
                fabric.normals.a_c);
    dense_and_isotropic = Dr >= 0.8 && fabric.normals.a_c < 0.02;
  }
  ASSERT_TRUE(dense_and_isotropic) << "no packing with Dr >= 0.8 and a_c < 0.02";

  lab::Servo servo(*sp.cell, lab::ServoSettings{});
  lab::ReplicaResult res;
  Silent silent;
  lab::LabContext ctx{spec, *sp.cell, servo, sp.d50, silent, res};
  sp.cell->system().set_local_damping(spec.material.local_damping);
  lab::apply_static_shear(ctx);
  const double ratio = res.du_static / spec.static_shear.q;
  std::printf("undrained step dq = %.0f Pa: du = %.2f Pa, du/dq = %.4f (elastic isotropic: 1/3)\n",
              spec.static_shear.q, res.du_static, ratio);
  EXPECT_NEAR(ratio, 1.0 / 3.0, 0.1 / 3.0);
}

TEST(UndrainedElastic, PaperPfcStaticDeviatorIsReported) {
  auto spec = lab_spec("paper_pfc.yaml", {"loading.cycles=1"});
  const auto res = run_quiet(spec);
  ASSERT_EQ(res.status, "ok") << res.reason;
  std::printf("paper_pfc: undrained q_s = 30 kPa gives du = %.2f kPa (paper's PFC samples: 9.25-9.30 kPa; "
              "isotropic elastic skeleton: 10.0 kPa)\n", res.du_static / 1e3);
  EXPECT_GT(res.du_static, 0.0);  // reported, not asserted against the paper: only its sign
}

}  // namespace
}  // namespace liq::test
