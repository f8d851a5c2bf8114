// Normal lubrication (models/lubrication.hpp) against the closed form of a squeeze film. Two
// equal spheres approach head-on with nothing but the film between them (no contact, no
// damping): with K = 6 pi eta R*^2 / (rate m*),
//   dv/dh = K (1/h - 1/h_c)   =>   v(h) = v0 - K [ln(h0/h) - (h0 - h)/h_c]   (h_min < h < h_c),
// v the approach speed, so the spheres come to rest (exponentially in time) at the gap where the
// bracket reaches v0/K. The
// engine integrates forces, not this formula: the test follows its trajectory. Run at two clock
// rates (1 and 10 physical seconds per simulated second) the same start stops at two different
// gaps, each where its own K says: the film meets the physical velocity v / rate. The spheres
// start beyond h_c (the film is off there: the speed stays v0 exactly) with a Verlet skin far
// below h_c, so the pair is in the list only through the effect's reach. The step is below 1e-3
// of the film's relaxation time m* h / (6 pi eta R*^2) at the stopping gap, so the explicit
// update's error on the stopping gap is ~1e-3; the tolerance 5e-3 allows the half-step offset
// between the central-difference velocity and the gap.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "dem/error.hpp"
#include "dem/models/lubrication.hpp"
#include "support/dem_fixtures.hpp"

namespace liq::test {
namespace {
using dem::Vec3;

constexpr double kR = 1e-3, kRho = 2650, kEta = 1.0;
constexpr double kRs = kR / 2;                      // R* of two equal spheres
constexpr double kHmin = 1e-3, kHcut = 0.1;         // in units of R*
const double kC = 6 * std::numbers::pi * kEta * kRs * kRs;

struct Approach {
  double stop_gap = 0, max_error = 0, change_outside = 0, work = 0, kinetic_change = 0;
};

// Two spheres closing at v0 from gap h0; follows them until they are at rest (or touch).
Approach approach(double v0, double h0, double clock, double dt) {
  const auto model = linear_model({1e6, 1e6, 0.5});
  dem::System s(model, model);
  s.add_particle(Vec3(0, 0, 0), kR, kRho, Vec3(0.5 * v0, 0, 0));
  s.add_particle(Vec3(2 * kR + h0, 0, 0), kR, kRho, Vec3(-0.5 * v0, 0, 0));
  s.add_effect(std::make_unique<dem::Lubrication>(kEta, kHmin, kHcut));
  s.set_skin(1e-3 * kHcut * kRs);  // the list alone would miss the pair until h < skin
  s.set_timestep({dt, 0.2});
  s.set_physical_clock({0.0, clock});
  const double mstar = 0.5 * sphere_mass(kR, kRho), K = kC / (clock * mstar);
  const double hc = kHcut * kRs;
  Approach a;
  s.step();
  s.reset_ledger();
  for (long k = 0; k < 10000000; ++k) {
    const auto& p = s.particles();
    const double h_before = (p.position(1) - p.position(0)).norm() - 2 * kR;
    s.step();
    const double h = (p.position(1) - p.position(0)).norm() - 2 * kR;
    const double v = p.velocity(0).x() - p.velocity(1).x();  // approach speed, half step
    if (h_before >= hc) {
      a.change_outside = std::max(a.change_outside, std::abs(v - v0));  // force taken at h_before
      continue;
    }
    // The half-step speed belongs to the middle of the step's gap change.
    const double hm = 0.5 * (h + h_before);
    const double expected = v0 - K * (std::log(hc / hm) - (hc - hm) / hc);
    a.max_error = std::max(a.max_error, std::abs(v - expected) / v0);
    if (v < 1e-6 * v0 || h <= kHmin * kRs) {
      a.stop_gap = h;
      break;
    }
  }
  const auto l = s.ledger();
  a.work = l.effects_total();
  a.kinetic_change = l.kinetic - l.kinetic0;
  return a;
}

TEST(Lubrication, SqueezeFilmStopsTheApproachWhereTheClosedFormSays) {
  const double mstar = 0.5 * sphere_mass(kR, kRho), hc = kHcut * kRs;
  // v0 such that at clock rate 1 the spheres stop at h = 0.5 h_c (entering the film at h_c);
  // at rate 10 they then stop at 0.056 h_c, still far above h_min.
  const double K1 = kC / mstar, target = 0.5 * hc;
  const double v0 = K1 * (std::log(hc / target) - (hc - target) / hc);
  double stops[2];
  int c = 0;
  for (double clock : {1.0, 10.0}) {
    const double K = K1 / clock;
    // The stopping gap of this clock: ln(h_c/h) - (h_c - h)/h_c = v0/K, by bisection.
    double lo = kHmin * kRs, hi = hc;
    for (int it = 0; it < 200; ++it) {
      const double h = 0.5 * (lo + hi);
      (std::log(hc / h) - (hc - h) / hc > v0 / K ? lo : hi) = h;
    }
    const double expected_stop = 0.5 * (lo + hi);
    const double relax = mstar * expected_stop / (kC / clock);
    const Approach a = approach(v0, 1.5 * hc, clock, 1e-3 * relax);
    std::printf("clock %.0f: stops at h = %.6g m (closed form %.6g m), max |v - v(h)| / v0 = "
                "%.2g; film work %.4g J, kinetic change %.4g J\n",
                clock, a.stop_gap, expected_stop, a.max_error, a.work, a.kinetic_change);
    EXPECT_NEAR(a.stop_gap, expected_stop, 5e-3 * expected_stop);
    EXPECT_LT(a.max_error, 5e-3);
    EXPECT_EQ(a.change_outside, 0.0);  // beyond h_c: no force at all
    // The effect's channel takes the kinetic energy the film removes.
    EXPECT_NEAR(a.work, a.kinetic_change, 1e-3 * 0.5 * mstar * v0 * v0);
    EXPECT_LT(a.work, 0.0);
    stops[c++] = a.stop_gap;
  }
  EXPECT_GT(stops[0], 5 * stops[1]);  // ten times less film at clock 10 stops far closer
}

TEST(Lubrication, InsideTheRoughnessTheFilmHoldsItsValueAtHmin) {
  const dem::Lubrication film(kEta, kHmin, kHcut);
  const double at_min = film.normal_force(kHmin * kRs, -1.0, kRs);
  EXPECT_DOUBLE_EQ(film.normal_force(0.1 * kHmin * kRs, -1.0, kRs), at_min);
  EXPECT_DOUBLE_EQ(film.normal_force(-1e-6, -1.0, kRs), at_min);  // in contact
  EXPECT_GT(at_min, 0.0);  // closing: pushes the partner away
  EXPECT_EQ(film.normal_force(kHcut * kRs, -1.0, kRs), 0.0);
  EXPECT_THROW(dem::Lubrication(kEta, 0.02, 0.01), dem::Error);
}

TEST(Lubrication, SeesTheAffineApproachAcrossThePeriodicBoundary) {
  // Two spheres at rest on either side of the cell's x face; the cell shortens along x, so the
  // pair closes at |rate_x| * l through the image, and the film pushes them apart.
  const double L = 10 * kR, h = 0.5 * kHcut * kRs, rate_x = -10.0, clock = 2.0;
  const auto model = linear_model({1e6, 1e6, 0.5});
  dem::System s(model, model);
  s.set_periodic_cell(Vec3(L, L, L));
  s.add_particle(Vec3(0.5 * (2 * kR + h), 0.5 * L, 0.5 * L), kR, kRho);
  s.add_particle(Vec3(L - 0.5 * (2 * kR + h), 0.5 * L, 0.5 * L), kR, kRho);
  s.add_effect(std::make_unique<dem::Lubrication>(kEta, kHmin, kHcut));
  s.set_timestep({1e-9, 0.2});
  s.set_physical_clock({0.0, clock});
  s.cell()->rate = Vec3(rate_x, 0, 0);
  s.step();  // the cell moves; the next forces see its rate
  s.cell()->rate = Vec3(rate_x, 0, 0);
  s.compute_forces();
  const auto& p = s.particles();
  const double l = 2 * kR + h;
  const double closing = -rate_x * l / clock;  // physical approach speed
  const double f = kC * closing * (1 / h - 1 / (kHcut * kRs));
  // Particle 0 sits right of its partner's image: pushed in +x; particle 1 in -x.
  // The first step moved the gap by |rate| dt l ~ 2e-11 m, ~1e-6 of h.
  EXPECT_NEAR(p.force(0).x(), f, 1e-5 * f);
  EXPECT_NEAR(p.force(1).x(), -f, 1e-5 * f);
}

TEST(Lubrication, OffInQuasiStaticStages) {
  const auto model = linear_model({1e6, 1e6, 0.5});
  dem::System s(model, model);
  s.add_particle(Vec3(0, 0, 0), kR, kRho, Vec3(1e-3, 0, 0));
  s.add_particle(Vec3(2 * kR + 1e-6, 0, 0), kR, kRho);
  s.add_effect(std::make_unique<dem::Lubrication>(kEta, kHmin, kHcut));
  s.set_timestep({1e-9, 0.2});
  s.set_physical_clock({0.0, 0.0});
  s.step();
  EXPECT_EQ(s.particles().velocity(0).x(), 1e-3);
}

}  // namespace
}  // namespace liq::test
