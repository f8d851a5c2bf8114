// Pore-fluid drag (models/fluid_drag.hpp): in a deforming periodic cell, with spheres apart (a
// dilute lattice: no contacts), the drag alone relaxes each sphere's motion relative to the
// affine field as exp(-t / (rate tau)), tau = m / (3 pi eta d eps^(1-chi)) the drag law's own
// time constant, eps the cell's porosity, rate the clock's. Run at two clock rates (1 and 10
// physical seconds per simulated second, two time-scale factors) the same spheres relax 10x
// slower in simulated time: the drag meets the physical velocity, v / rate, so the physical
// rate enters through the clock. The effect's ledger channel takes the kinetic energy lost.
// The step is tau/1000 (or tau/10000) of the relaxation: the explicit update's error over one
// e-fold is ~1/(2 * 1000), so 2e-3 on the e-folding time.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "dem/models/fluid_drag.hpp"
#include "support/dem_fixtures.hpp"

namespace liq::test {
namespace {
using dem::Vec3;

TEST(FluidDrag, RelaxesTheFluctuatingVelocityOnThePhysicalClock) {
  const double r = 1e-3, rho = 2650, eta = 1.0, a = 4 * r;  // a: lattice spacing
  const int n = 3;
  const double L = n * a, m = sphere_mass(r, rho);
  const double eps = 1.0 - n * n * n * 4.0 / 3.0 * std::numbers::pi * r * r * r / (L * L * L);
  const double tau = m / (3 * std::numbers::pi * eta * 2 * r * std::pow(eps, 1 - 3.7));
  double efold[2] = {0, 0};
  int c = 0;
  for (double clock : {1.0, 10.0}) {
    const auto model = linear_model({1e6, 1e6, 0.5});
    dem::System s(model, model);
    s.set_periodic_cell(Vec3(L, L, L));
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j)
        for (int k = 0; k < n; ++k) {
          const double u = 1e-4 * std::sin(1.0 + i + 3 * j + 9 * k);
          s.add_particle(Vec3((i + 0.5) * a, (j + 0.5) * a, (k + 0.5) * a), r, rho,
                         Vec3(u, -0.5 * u, 0.3 * u));
        }
    s.add_effect(std::make_unique<dem::FluidDrag>(eta, 0.0));  // porosity from the cell
    s.set_timestep({tau / 1000, 0.2});  // below the contacts' stable step (none touch)
    s.set_physical_clock({0.0, clock});
    s.step();
    s.reset_ledger();
    double ke0 = s.ledger().kinetic, t_sim = 0;
    const double target = std::exp(-2.0) * ke0;  // kinetic energy after one velocity e-fold
    while (s.ledger().kinetic > target) {
      s.cell()->rate = Vec3(-1e-2, 5e-3, 5e-3);  // the cell deforms: the fluid moves with it
      s.step();
      t_sim += s.dt();
    }
    efold[c++] = t_sim;
    const auto l = s.ledger();
    std::printf("clock %.0f: e-fold after %.6g s simulated (rate * tau = %.6g s); drag work "
                "%.4g J, kinetic change %.4g J\n",
                clock, t_sim, clock * tau, l.effects_total(), l.kinetic - l.kinetic0);
    EXPECT_NEAR(t_sim, clock * tau, 2e-3 * clock * tau);
    EXPECT_NEAR(l.effects_total(), l.kinetic - l.kinetic0, 1e-3 * ke0);
    EXPECT_EQ(total_contacts(s), 0.0);
  }
  EXPECT_NEAR(efold[1] / efold[0], 10.0, 2e-2);  // the clock's ratio
}

TEST(FluidDrag, OffInQuasiStaticStages) {
  const auto model = linear_model({1e6, 1e6, 0.5});
  dem::System s(model, model);
  s.set_periodic_cell(Vec3(0.01, 0.01, 0.01));
  s.add_particle(Vec3(0.005, 0.005, 0.005), 1e-3, 2650, Vec3(1e-3, 0, 0));
  s.add_effect(std::make_unique<dem::FluidDrag>(1.0, 0.0));
  s.set_physical_clock({0.0, 0.0});
  for (int k = 0; k < 100; ++k) s.step();
  EXPECT_EQ(s.particles().velocity(0).x(), 1e-3);
}

}  // namespace
}  // namespace liq::test
