// The energy ledger balances (issue 2, item 4): with damping and friction on, a packing
// deformed by its boundary satisfies
//   boundary work = d(kinetic + strain) + slip + damping
// within 0.5% of the sum of |increments| of the boundary work. Dashpot work is booked against
// whole-step velocities (exact for the central-difference update) and slip as the elastic energy
// removed by the Coulomb cap, so what remains is the integrator's own O(dt^2) error; 0.5% is
// the bound. Cases: a periodic cell under unequal strain rates (dashpots, friction; then
// local damping too; then rolling resistance, whose moment-limit work is its own channel; then
// Hertz-Mindlin, whose incremental shear spring books its non-conservative part as slip; then
// rate-dependent friction; then the pore fluid's drag and lubrication, whose work is their own
// channels) and
// walls (a box with a moving plate; a cylinder whose radius shrinks).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>

#include "dem/models/fluid_drag.hpp"
#include "dem/models/lubrication.hpp"
#include "lab/dense_packing.hpp"
#include "support/dem_fixtures.hpp"

namespace liq::test {
namespace {
using dem::Vec3;

io::SpherePacking packing(double fraction) {
  lab::DensePackingSpec spec;
  spec.particles = 500;
  spec.seed = 3;
  spec.solid_fraction = fraction;
  return lab::make_dense_packing(spec, nullptr);
}

void expect_balanced(const dem::System& s, const char* what) {
  const auto l = s.ledger();
  const double rel = std::abs(l.balance_error()) / l.boundary_work_abs;
  std::printf(
      "%-34s W=%.4g |dW|=%.4g dKE=%.3g dU=%.4g slip=%.4g roll=%.4g dash=%.4g local=%.4g "
      "err=%.2e\n",
      what, l.boundary_work, l.boundary_work_abs, l.kinetic - l.kinetic0, l.strain - l.strain0,
      l.slip, l.rolling_slip, l.damping_dashpot, l.damping_local, rel);
  EXPECT_GT(l.boundary_work_abs, 0);
  EXPECT_LT(rel, 0.005) << what;
}

void periodic_case(double alpha, const char* what, double mu_r = -1, bool hertz = false,
                   bool rate = false, bool fluid = false) {
  const auto pk = packing(0.62);
  auto model = linear_model({3e8, 3e8, 0.5, 0.3, 0.3, "full", mu_r});
  if (hertz) {  // the stiffness of kn = 3e8 N/m at an overlap of ~1e-6 m
    dem::ContactModelSpec spec;
    spec.normal.name = "hertz";
    spec.normal.params.values = {{"G", 2e10}, {"nu", 0.25}};
    spec.tangential.name = "mindlin";
    spec.tangential.params.values = {{"G", 2e10}, {"nu", 0.25}, {"mu", 0.5}};
    spec.damping.params.values = {{"beta_n", 0.3}, {"beta_s", 0.3}};
    model = dem::make_contact_model(spec);
  }
  if (rate) {  // slip rates of ~1e-3 m/s here (the engine's clock: simulated time is physical)
    dem::ContactModelSpec spec;
    spec.normal.params.values["kn"] = 3e8;
    spec.tangential.name = "rate_friction";
    spec.tangential.params.values = {{"ks", 3e8}, {"mu", 0.5}, {"a", 0.02}};
    spec.damping.params.values = {{"beta_n", 0.3}, {"beta_s", 0.3}};
    model = dem::make_contact_model(spec);
  }
  dem::System s(model, model);
  s.set_periodic_cell(pk.size());
  for (std::size_t i = 0; i < pk.r.size(); ++i) s.add_particle(pk.x[i] - pk.lo, pk.r[i], 2640);
  s.set_local_damping(alpha);
  if (fluid) {  // viscous fluids (drag 1000 Pa s, film 1200 Pa s, inside the film's explicit
                // stability): their work is a share of the ledger above the tolerance
    s.add_effect(std::make_unique<dem::FluidDrag>(1000.0, 0.0));
    s.add_effect(std::make_unique<dem::Lubrication>(1200.0, 0.1, 1.0));
  }
  s.step();
  s.reset_ledger();  // the ledger starts after preparation
  const long steps = 20000;
  const double strain = 0.02;  // compress x, extend y a little, hold z
  for (long k = 0; k < steps; ++k) {
    const double rate = strain / (steps * s.dt());
    s.cell()->rate = Vec3(-rate, 0.3 * rate, 0.0);
    s.step();
  }
  expect_balanced(s, what);
  EXPECT_GT(s.ledger().slip, 0);
  EXPECT_GT(s.ledger().damping_dashpot, 0);
  if (mu_r >= 0) {
    EXPECT_GT(s.ledger().rolling_slip, 0) << "no contact reached its moment limit";
  }
  if (fluid) {
    const auto& e = s.ledger().effect_work;
    std::printf("  fluid work: drag %.4g J, lubrication %.4g J\n", e[0].second, e[1].second);
    for (const auto& w : e) EXPECT_LT(w.second, -0.005 * s.ledger().boundary_work_abs) << w.first;
  }
}

TEST(EnergyLedger, PeriodicCellDashpotsAndFriction) { periodic_case(0.0, "periodic, dashpots+friction"); }
TEST(EnergyLedger, PeriodicCellAllDamping) { periodic_case(0.7, "periodic, dashpots+local+friction"); }
TEST(EnergyLedger, PeriodicCellHertzMindlin) {
  periodic_case(0.0, "periodic, hertz+mindlin, dashpots", -1, true);
}
TEST(EnergyLedger, PeriodicCellRateFriction) {
  periodic_case(0.0, "periodic, rate_friction, dashpots", -1, false, true);
}
TEST(EnergyLedger, PeriodicCellPoreFluid) {
  periodic_case(0.0, "periodic, dashpots+friction+fluid", -1, false, false, true);
}
TEST(EnergyLedger, PeriodicCellRollingResistance) {
  periodic_case(0.0, "periodic, dashpots+friction+rrlinear", 0.1);
}

TEST(EnergyLedger, WallsBoxAndCylinder) {
  const auto pk = packing(0.30);  // loose: the walls squeeze it into a loaded specimen
  const auto model = linear_model({3e8, 3e8, 0.5, 0.3, 0.3, "full"});
  const auto wall_model = linear_model({3e8, 3e8, 0.3, 0.3, 0.3, "full"});
  for (int geometry = 0; geometry < 2; ++geometry) {
    dem::System s(model, wall_model);
    const Vec3 L = pk.size();
    const Vec3 c = 0.5 * L;
    // geometry 0: a box of six planes; 1: a cylinder (radius L/2) between two plates.
    if (geometry == 0) {
      for (int a = 0; a < 3; ++a)
        for (int side = 0; side < 2; ++side) {
          dem::Wall w;
          Vec3 point = Vec3::Zero(), normal = Vec3::Zero();
          point[a] = side ? L[a] : 0.0;
          normal[a] = side ? -1.0 : 1.0;
          w.shape = dem::PlaneWall{point, normal};
          s.add_wall(w);
        }
    } else {
      dem::Wall cyl;
      cyl.shape = dem::CylinderWall{Vec3(c.x(), c.y(), 0), 0.5 * L.x()};
      s.add_wall(cyl);
      for (int side = 0; side < 2; ++side) {
        dem::Wall w;
        w.shape = dem::PlaneWall{Vec3(0, 0, side ? L.z() : 0.0), Vec3(0, 0, side ? -1.0 : 1.0)};
        s.add_wall(w);
      }
    }
    for (std::size_t i = 0; i < pk.r.size(); ++i) {
      const Vec3 x = pk.x[i] - pk.lo;
      const double r = pk.r[i];
      const bool inside = geometry == 0
                              ? (x.array() > r).all() && (x.array() < (L.array() - r)).all()
                              : std::hypot(x.x() - c.x(), x.y() - c.y()) < 0.5 * L.x() - r &&
                                    x.z() > r && x.z() < L.z() - r;
      if (inside) s.add_particle(x, r, 2640);  // no particle starts inside a wall
    }
    // Every wall moves toward the centre at `rate` (strain per step, relative to the size).
    auto squeeze = [&](double rate) {
      for (auto& w : s.walls()) {
        if (auto* p = std::get_if<dem::PlaneWall>(&w.shape)) {
          const int a = std::abs(p->normal.x()) > 0.5 ? 0 : std::abs(p->normal.y()) > 0.5 ? 1 : 2;
          p->velocity = p->normal * (0.5 * L[a] * rate / s.dt());
        } else {
          auto& cy = std::get<dem::CylinderWall>(w.shape);
          cy.radial_velocity = -cy.radius * rate / s.dt();
        }
      }
    };
    // Preparation, with local damping: squeeze 25% (box) or 30% (cylinder, which cuts a looser
    // specimen) so that it jams under load, then hold the walls and let it settle.
    s.set_local_damping(0.7);
    s.prepare();
    for (int k = 0; k < (geometry == 0 ? 25000 : 30000); ++k) {
      squeeze(1e-5);
      s.step();
    }
    squeeze(0.0);
    for (int k = 0; k < 3000; ++k) s.step();
    double load = 0;
    for (const auto& w : s.walls()) load += w.contacts;
    ASSERT_GT(load, 20) << "the walls do not hold the specimen";
    s.set_local_damping(0.0);
    s.reset_ledger();  // the ledger starts after preparation
    const double ke_start = s.ledger().kinetic;
    for (long k = 0; k < 20000; ++k) {  // 1% more, dashpots and friction only
      squeeze(5e-7);
      s.step();
    }
    std::printf("kinetic energy at the start of the ledger: %.3g J\n", ke_start);
    expect_balanced(s, geometry == 0 ? "box of six planes squeezing" : "cylinder and plates squeezing");
  }
}

}  // namespace
}  // namespace liq::test
