// Conservation without damping or friction (issue 2, item 3). A dense periodic packing starts
// with random velocities (kinetic energy 10% of the strain energy); the total energy,
// averaged over 1000-step windows with whole-step velocities, must drift less than 1% over
// 1e5 steps at the default step (0.2 * dt_crit), and halving the step (same physical time)
// must cut the drift at least 4-fold: contacts open and close, so the drift is integration
// error of a second-order scheme and must converge (a plain leapfrog reference: 6.0e-3, then
// 3.7e-4). Linear momentum is conserved to round-off: every contact adds +F and -F.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include "lab/dense_packing.hpp"
#include "stats/random.hpp"
#include "support/dem_fixtures.hpp"

namespace liq::test {
namespace {
using dem::Vec3;

struct Drift {
  double drift = 0;     // |E_last - E_first| / E_first over 1000-step window means
  double momentum = 0;  // |sum m v| / sum m |v| at the end
};

io::SpherePacking packing() {
  lab::DensePackingSpec spec;
  spec.particles = 600;
  spec.seed = 7;
  return lab::make_dense_packing(spec, nullptr);
}

dem::System make_system(const io::SpherePacking& pk) {
  const auto model = linear_model({3e8, 3e8, 0.0, 0.0, 0.0, "full"});
  dem::System s(model, model);
  s.set_periodic_cell(pk.size());
  for (std::size_t i = 0; i < pk.r.size(); ++i) s.add_particle(pk.x[i] - pk.lo, pk.r[i], 2640);
  s.set_skin(2e-4);
  s.prepare();
  // Random velocities, zero net momentum, scaled so that KE = 0.1 * strain energy.
  stats::Random rng(11);
  auto& p = s.particles();
  Vec3 mom = Vec3::Zero();
  double mass = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.set_velocity(i, Vec3(rng.normal(0, 1), rng.normal(0, 1), rng.normal(0, 1)));
    mom += p.m[i] * p.velocity(i);
    mass += p.m[i];
  }
  double ke = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    p.set_velocity(i, p.velocity(i) - mom / mass);
    ke += 0.5 * p.m[i] * p.velocity(i).squaredNorm();
  }
  const double scale = std::sqrt(0.1 * s.strain_energy() / ke);
  for (std::size_t i = 0; i < p.size(); ++i) p.set_velocity(i, scale * p.velocity(i));
  return s;
}

Drift run(const io::SpherePacking& pk, double dt, long steps) {
  auto s = make_system(pk);
  s.set_timestep({dt, 0.2});
  const long window = steps / 100;  // 1000 steps at the default step
  double first = 0, last = 0, sum = 0;
  for (long k = 1; k <= steps; ++k) {
    s.step();
    const auto l = s.ledger();
    sum += l.kinetic + l.strain;
    if (k % window == 0) {
      if (k == window) first = sum / window;
      last = sum / window;
      sum = 0;
    }
  }
  Drift out;
  out.drift = std::abs(last - first) / first;
  const auto& p = s.particles();
  Vec3 mom = Vec3::Zero();
  double scale = 0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    mom += p.m[i] * p.velocity(i);
    scale += p.m[i] * p.velocity(i).norm();
  }
  out.momentum = mom.norm() / scale;
  return out;
}

TEST(EnergyConservation, DriftSmallAndConvergesMomentumExact) {
  const auto pk = packing();
  double dt_default;
  {
    auto s = make_system(pk);
    dt_default = s.dt();  // 0.2 * dt_crit of the packing
  }
  const Drift a = run(pk, dt_default, 100000);
  const Drift b = run(pk, 0.5 * dt_default, 200000);
  std::printf("dt = %.3g s: drift %.3e, momentum %.1e; dt/2: drift %.3e (ratio %.1f)\n",
              dt_default, a.drift, a.momentum, b.drift, a.drift / b.drift);
  EXPECT_LT(a.drift, 0.01);
  EXPECT_GE(a.drift / b.drift, 4.0);
  EXPECT_LT(a.momentum, 1e-12);
  EXPECT_LT(b.momentum, 1e-12);
}

}  // namespace
}  // namespace liq::test
