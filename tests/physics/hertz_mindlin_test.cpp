// Hertz-Mindlin contact (models/normal_hertz.hpp, models/tangential_mindlin.hpp) against the
// closed forms of Hertz theory (Johnson 1985, Contact Mechanics; the benchmarks of Chung & Ooi
// 2011, Granular Matter 13, tests 1-2):
//  - an elastic normal impact lasts t_c = 2.87 (m*^2/(R* E*^2 v))^(1/5), reaches the overlap
//    d_max = (15 m* v^2 / (16 E* sqrt(R*)))^(2/5), and rebounds at the impact speed; for a
//    sphere on a rigid wall (E* = E/(1-nu^2)) and for two like spheres (E* = E/(2(1-nu^2)),
//    R* = r/2, m* = m/2, through the four-lane loop);
//  - Mindlin's tangential stiffness k_t = 8 G* a (G* = G/(2-nu) against a rigid wall,
//    a = sqrt(R* d)): a sphere resting on a wall under gravity, nudged sideways, rocks with its
//    contact point oscillating at w = sqrt(k_t (1/m + r^2/I)) = sqrt(3.5 k_t/m) (translation
//    and rotation of a free sphere both follow the contact force), far below the Coulomb limit.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "dem/models/gravity.hpp"
#include "dem/models/tangential_mindlin.hpp"
#include "support/dem_fixtures.hpp"

namespace liq::test {
namespace {
using dem::Vec3;

dem::ContactModel hertz_mindlin(double G, double nu, double mu) {
  dem::ContactModelSpec spec;
  spec.normal.name = "hertz";
  spec.normal.params.values = {{"G", G}, {"nu", nu}};
  spec.tangential.name = "mindlin";
  spec.tangential.params.values = {{"G", G}, {"nu", nu}, {"mu", mu}};
  return dem::make_contact_model(spec);
}

struct Impact {
  double duration, max_overlap, rebound;
};

// Steps of t_c/4000: the duration is read to one step (2.5e-4 of t_c).
Impact impact(bool on_wall, double r, double rho, double G, double nu, double v, double tc) {
  const auto model = hertz_mindlin(G, nu, 0.5);
  dem::System s(model, model);
  const double dt = tc / 4000;
  if (on_wall) {
    dem::Wall floor;
    floor.shape = dem::PlaneWall{Vec3::Zero(), Vec3::UnitZ()};
    s.add_wall(floor);
    s.add_particle(Vec3(0, 0, r + 0.5 * v * dt), r, rho, Vec3(0, 0, -v));
  } else {  // closing at v, each at v/2
    s.set_periodic_cell(Vec3(10 * r, 10 * r, 10 * r));
    s.add_particle(Vec3(5 * r, 5 * r, 4 * r - 0.25 * v * dt), r, rho, Vec3(0, 0, 0.5 * v));
    s.add_particle(Vec3(5 * r, 5 * r, 6 * r + 0.25 * v * dt), r, rho, Vec3(0, 0, -0.5 * v));
  }
  s.set_timestep({dt, 0.2});
  s.set_skin(1e-3 * r);
  Impact out{0, 0, 0};
  bool touched = false;
  long steps = 0;
  for (long k = 0; k < 100000; ++k) {
    s.step();
    const auto& list = on_wall ? s.wall_contacts()[0] : s.pairs();
    const bool touching = list.count > 0 && list.touching(0);
    if (touching) {
      touched = true;
      ++steps;
      out.max_overlap = std::max(out.max_overlap, list.overlap(0));
    } else if (touched) {
      break;
    }
  }
  out.duration = steps * dt;
  const auto& p = s.particles();
  out.rebound = on_wall ? p.velocity(0).z() : p.velocity(1).z() - p.velocity(0).z();
  return out;
}

TEST(HertzMindlin, NormalImpactDurationOverlapAndRebound) {
  const double r = 0.01, rho = 2500, G = 2.5e10, nu = 0.25, v = 0.5;
  const double m = sphere_mass(r, rho), E = 2 * G * (1 + nu);
  for (bool wall : {true, false}) {
    const double Es = wall ? E / (1 - nu * nu) : E / (2 * (1 - nu * nu));
    const double Rs = wall ? r : 0.5 * r, ms = wall ? m : 0.5 * m;
    // 2.87 is 2.9432 * (15/16)^(2/5) = 2.8683 rounded (t_c = 2.9432 d_max / v); the exact
    // prefactor lets the test hold the duration to the step it is read at.
    const double tc = 2.9432 * std::pow(15.0 / 16.0, 0.4) *
                      std::pow(ms * ms / (Rs * Es * Es * v), 0.2);
    const double dmax = std::pow(15 * ms * v * v / (16 * Es * std::sqrt(Rs)), 0.4);
    const Impact got = impact(wall, r, rho, G, nu, v, tc);
    std::printf("%s: t_c %.6g s (closed form %.6g), d_max %.6g m (%.6g), rebound %.6g m/s (%.3g)\n",
                wall ? "sphere on a rigid wall" : "two like spheres", got.duration, tc,
                got.max_overlap, dmax, got.rebound, v);
    // Read to one step (2.5e-4 of t_c) at each end; 2.9432 itself is known to 5 digits.
    EXPECT_NEAR(got.duration, tc, 6e-4 * tc);
    EXPECT_NEAR(got.max_overlap, dmax, 1e-4 * dmax);  // step error (v dt/2)^2-order
    EXPECT_NEAR(got.rebound, v, 1e-4 * v);            // elastic: no energy lost
  }
}

TEST(HertzMindlin, MindlinTangentialStiffnessFromTheRockingFrequency) {
  const double r = 0.005, rho = 2650, G = 1e9, nu = 0.3, g = 9.81, mu = 0.5;
  const double m = sphere_mass(r, rho), E = 2 * G * (1 + nu), Es = E / (1 - nu * nu);
  const double K = 4.0 / 3.0 * Es * std::sqrt(r);
  const double d0 = std::pow(m * g / K, 2.0 / 3.0);  // static Hertz overlap
  const double a = std::sqrt(r * d0), kt = 8 * G / (2 - nu) * a;
  const double w = std::sqrt(3.5 * kt / m), period = 2 * std::numbers::pi / w;
  const double v0 = 1e-3 * mu * m * g / kt * w;  // contact force amplitude 1e-3 of mu m g
  const auto model = hertz_mindlin(G, nu, mu);
  dem::System s(model, model);
  dem::Wall floor;
  floor.shape = dem::PlaneWall{Vec3::Zero(), Vec3::UnitZ()};
  s.add_wall(floor);
  s.add_particle(Vec3(0, 0, r - d0), r, rho, Vec3(v0, 0, 0));
  s.add_effect(std::make_unique<dem::Gravity>(Vec3(0, 0, -g)));
  const double dt = period / 2000;
  s.set_timestep({dt, 0.2});
  s.set_skin(1e-3 * r);
  // Zero crossings of the tangential contact force over 10 periods.
  double prev = 0, first = -1, last = -1, t = 0;
  int crossings = 0;
  for (long k = 0; k < 20000; ++k) {
    s.step();
    t += dt;
    const double fx = s.wall_contacts()[0].hist(0, 0);
    if (k > 0 && (fx > 0) != (prev > 0)) {
      const double tc = t - dt * fx / (fx - prev);  // interpolated crossing
      if (first < 0) first = tc;
      last = tc;
      ++crossings;
    }
    prev = fx;
  }
  const double measured = 2 * (last - first) / (crossings - 1);
  std::printf("rocking period %.6g s, closed form 2 pi / sqrt(3.5 * 8 G* a / m) = %.6g s "
              "(k_t %.5g N/m, a %.4g m, %d crossings)\n",
              measured, period, kt, a, crossings);
  ASSERT_GE(crossings, 19);
  // 2000 steps per period: the central-difference frequency error (w dt)^2/24 ~ 4e-7; the
  // normal overlap stays at d0 (no normal motion), so 1e-3 covers only round-off and the
  // crossing interpolation.
  EXPECT_NEAR(measured, period, 1e-3 * period);
}

TEST(HertzMindlin, AnUnloadingContactGivesBackNoMoreThanItStored) {
  // A sheared contact whose normal overlap then cycles down and up with the tangential
  // displacement held: without the rescale on unloading, 0.5 |Fs|^2 / k_t would grow as k_t
  // falls (energy from nothing); with it, the law's booked dissipation is >= 0 at every step.
  const dem::MindlinTangential law(1e9, 0.25, 0.5);
  dem::PairCoefficients pc;
  pc.rbar = 1e-3;
  law.fill(pc);
  dem::ContactState<double> s{};
  s.c = dem::coeff_of(pc);
  s.n = {0, 0, 1};
  s.fn_spring = 10.0;  // far from the Coulomb limit throughout
  double h[3] = {0, 0, 0};
  auto step = [&](double d, double dus) {
    s.overlap_prev = s.overlap;
    s.overlap = d;
    s.ks_tangent = law.tangent_stiffness(s.c, d);
    s.dus = {dus, 0, 0};
    return law.compute(s, h).slip;
  };
  s.overlap = 1e-6;
  step(1e-6, 1e-8);  // shear it
  double worst = 0, total = 0;
  for (int cycle = 0; cycle < 5; ++cycle)
    for (int k = 0; k <= 100; ++k) {
      const double d = 1e-6 * (1.0 - 0.5 * std::sin(std::numbers::pi * k / 100.0));
      const double w = step(d, 0.0);
      worst = std::min(worst, w);
      total += w;
    }
  const double stored = law.energy(s.c, s.overlap, h);
  std::printf("normal unload-reload, shear held: worst step %.3g J, total booked %.3g J, stored "
              "%.3g J\n", worst, total, stored);
  EXPECT_GE(worst, -1e-24);  // round-off of J-scale 1e-13 energies
  EXPECT_GT(total, 0.0);     // each unloading lets some of the stored energy go
}

}  // namespace
}  // namespace liq::test
