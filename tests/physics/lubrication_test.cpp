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
#include <set>
#include <utility>

#include "dem/error.hpp"
#include "dem/models/lubrication.hpp"
#include "lab/dense_packing.hpp"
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

// Two spheres (radii kR and beta kR) closing at v0 from gap h0; follows them until they are at
// rest (or touch).
Approach approach(double v0, double h0, double clock, double dt, double beta = 1.0) {
  const auto model = linear_model({1e6, 1e6, 0.5});
  dem::System s(model, model);
  const double r2 = beta * kR, m1 = sphere_mass(kR, kRho), m2 = sphere_mass(r2, kRho);
  // Velocities with zero total momentum, closing at v0.
  s.add_particle(Vec3(0, 0, 0), kR, kRho, Vec3(v0 * m2 / (m1 + m2), 0, 0));
  s.add_particle(Vec3(kR + r2 + h0, 0, 0), r2, kRho, Vec3(-v0 * m1 / (m1 + m2), 0, 0));
  s.add_effect(std::make_unique<dem::Lubrication>(kEta, kHmin, kHcut));
  s.set_skin(1e-3 * kHcut * kRs);  // the list alone would miss the pair until h < skin
  s.set_timestep({dt, 0.2});
  s.set_physical_clock({0.0, clock});
  // Jeffrey's squeeze coefficient of spheres a and beta a: 6 pi eta a^2 beta^2/(1 + beta)^2 / h.
  const double c = 6 * std::numbers::pi * kEta * kR * kR * beta * beta / ((1 + beta) * (1 + beta));
  const double mstar = m1 * m2 / (m1 + m2), K = c / (clock * mstar);
  const double rs = kR * r2 / (kR + r2), hc = kHcut * rs;
  Approach a;
  s.step();
  s.reset_ledger();
  for (long k = 0; k < 10000000; ++k) {
    const auto& p = s.particles();
    const double h_before = (p.position(1) - p.position(0)).norm() - kR - r2;
    s.step();
    const double h = (p.position(1) - p.position(0)).norm() - kR - r2;
    const double v = p.velocity(0).x() - p.velocity(1).x();  // approach speed, half step
    if (h_before >= hc) {
      a.change_outside = std::max(a.change_outside, std::abs(v - v0));  // force taken at h_before
      continue;
    }
    // The half-step speed belongs to the middle of the step's gap change.
    const double hm = 0.5 * (h + h_before);
    const double expected = v0 - K * (std::log(hc / hm) - (hc - hm) / hc);
    a.max_error = std::max(a.max_error, std::abs(v - expected) / v0);
    if (v < 1e-6 * v0 || h <= kHmin * rs) {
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

  // Unequal spheres (radii a and 2a): R* = 2a/3, against Jeffrey's coefficient written in beta.
  const double beta = 2.0, r2 = beta * kR, m2 = sphere_mass(r2, kRho), m1 = sphere_mass(kR, kRho);
  const double rs = kR * r2 / (kR + r2), hc2 = kHcut * rs, mst = m1 * m2 / (m1 + m2);
  const double c2 = 6 * std::numbers::pi * kEta * kR * kR * beta * beta / ((1 + beta) * (1 + beta));
  const double target2 = 0.3 * hc2, K2 = c2 / mst;
  const double v2 = K2 * (std::log(hc2 / target2) - (hc2 - target2) / hc2);
  const Approach b = approach(v2, 1.5 * hc2, 1.0, 1e-3 * mst * target2 / c2, beta);
  std::printf("radii a, 2a: stops at h = %.6g m (closed form %.6g m)\n", b.stop_gap, target2);
  EXPECT_NEAR(b.stop_gap, target2, 5e-3 * target2);
  EXPECT_LT(b.max_error, 5e-3);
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

// Two spheres at rest on either side of a periodic cell's x face, at gap h through the image.
dem::System pair_across_boundary(double h, double dt, double clock) {
  const double L = 10 * kR;
  const auto model = linear_model({1e6, 1e6, 0.5});
  dem::System s(model, model);
  s.set_periodic_cell(Vec3(L, L, L));
  s.add_particle(Vec3(0.5 * (2 * kR + h), 0.5 * L, 0.5 * L), kR, kRho);
  s.add_particle(Vec3(L - 0.5 * (2 * kR + h), 0.5 * L, 0.5 * L), kR, kRho);
  s.add_effect(std::make_unique<dem::Lubrication>(kEta, kHmin, kHcut));
  s.set_timestep({dt, 0.2});
  s.set_physical_clock({0.0, clock});
  return s;
}

TEST(Lubrication, SeesTheAffineApproachAcrossThePeriodicBoundary) {
  // The cell shortens along x, so the pair closes at |rate_x| * l through the image, and the
  // film pushes them apart.
  const double h = 0.5 * kHcut * kRs, rate_x = -10.0, clock = 2.0;
  dem::System s = pair_across_boundary(h, 1e-9, clock);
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

// A dense packing in a cell compressed along x and stretched along y, with a skin far below the
// film's reach and a re-sort at every list build: at every step each pair whose gap is below h_c
// (by brute force over all pairs, minimum image) must be in the engine's near-pair list.
dem::System sheared_packing(bool film, double eta) {
  lab::DensePackingSpec spec;
  spec.particles = 300;
  spec.seed = 5;
  spec.solid_fraction = 0.6;
  const auto pk = lab::make_dense_packing(spec, nullptr);
  const auto model = linear_model({3e8, 3e8, 0.5, 0.3, 0.3});
  dem::System s(model, model);
  s.set_periodic_cell(pk.size());
  for (std::size_t i = 0; i < pk.r.size(); ++i) s.add_particle(pk.x[i] - pk.lo, pk.r[i], 2640);
  if (film) s.add_effect(std::make_unique<dem::Lubrication>(eta, kHmin, kHcut));
  s.set_resort_interval(1);
  s.set_skin(1e-6);
  s.set_physical_clock({0.0, 1.0});
  return s;
}
void strain_step(dem::System& s) {
  s.cell()->rate = Vec3(-20.0, 6.0, 0.0);  // 1/s: ~1e-6 strain per step
  s.step();
}

TEST(Lubrication, NearPairListHoldsEveryPairWithinTheCutOff) {
  dem::System s = sheared_packing(true, 1e-3);
  long checked = 0, rebuilds0 = -1;
  for (int k = 0; k < 1500; ++k) {
    strain_step(s);
    if (rebuilds0 < 0) rebuilds0 = s.rebuilds();
    const auto& p = s.particles();
    const Vec3 L = s.cell()->L;
    std::set<std::pair<std::uint32_t, std::uint32_t>> listed;
    const auto& near = s.near_pairs();
    for (std::size_t q = 0; q < near.count; ++q) {
      const std::uint32_t a = p.id[near.i(q)], b = p.id[near.j(q)];
      listed.insert({std::min(a, b), std::max(a, b)});
    }
    for (std::size_t i = 0; i < p.size(); ++i)
      for (std::size_t j = i + 1; j < p.size(); ++j) {
        Vec3 d = p.position(j) - p.position(i);
        for (int a = 0; a < 3; ++a) d[a] -= L[a] * std::round(d[a] / L[a]);
        const double ri = p.radius(i), rj = p.radius(j), rs = ri * rj / (ri + rj);
        if (d.norm() - ri - rj >= kHcut * rs) continue;
        ++checked;
        const std::uint32_t a = p.id[i], b = p.id[j];
        ASSERT_TRUE(listed.count({std::min(a, b), std::max(a, b)}))
            << "step " << k << ": pair " << a << "-" << b << " within h_c is not in the list";
      }
  }
  std::printf("%ld pair-steps within h_c checked over %ld list builds\n", checked,
              s.rebuilds() - rebuilds0);
  EXPECT_GT(checked, 1000);
  EXPECT_GT(s.rebuilds() - rebuilds0, 5);  // the skin made the list rebuild (and re-sort)
  // The film's channel is a dissipation, its affine part included.
  EXPECT_LT(s.ledger().effect_work[0].second, 0.0);
}

TEST(Lubrication, AtZeroViscosityTheTrajectoryIsBitwiseTheBaselines) {
  // The near-pair list is separate: the contacts' list, builds, steps and sums are unchanged.
  dem::System a = sheared_packing(false, 0.0), b = sheared_packing(true, 0.0);
  dem::System c = sheared_packing(true, 1.0);
  for (int k = 0; k < 500; ++k) strain_step(a), strain_step(b), strain_step(c);
  double differs = 0;
  for (std::size_t i = 0; i < a.particles().size(); ++i) {
    EXPECT_EQ(a.particles().position(i), b.particles().position(i)) << i;
    EXPECT_EQ(a.particles().velocity(i), b.particles().velocity(i)) << i;
    differs += (a.particles().velocity(i) - c.particles().velocity(i)).norm();
  }
  EXPECT_GT(differs, 0.0);  // with a film the same run does change
}

TEST(Lubrication, AnAffineApproachIsDissipated) {
  // Two spheres at rest across the periodic boundary of a shortening cell: the film pushes them
  // apart (their kinetic energy grows), yet its channel books a loss: the cell's deformation
  // does the work, and the ledger balances.
  dem::System s = pair_across_boundary(0.5 * kHcut * kRs, 1e-8, 1.0);
  s.step();
  s.reset_ledger();
  for (int k = 0; k < 200; ++k) {
    s.cell()->rate = Vec3(-1.0, 0, 0);
    s.step();
  }
  const auto l = s.ledger();
  EXPECT_GT(l.kinetic, l.kinetic0);
  EXPECT_LT(l.effect_work[0].second, 0.0);
  EXPECT_LT(std::abs(l.balance_error()), 5e-3 * l.boundary_work_abs);  // the ledger test's bound
}

TEST(Lubrication, AStepTooLongForTheFilmIsAnError) {
  const auto model = linear_model({1e6, 1e6, 0.5});
  dem::System s(model, model);
  s.add_particle(Vec3(0, 0, 0), kR, kRho);
  s.add_particle(Vec3(2 * kR + 1e-3 * kRs, 0, 0), kR, kRho);
  s.add_effect(std::make_unique<dem::Lubrication>(10.0, 1e-5, 0.1));
  s.set_timestep({1e-6, 0.2});
  s.set_physical_clock({0.0, 1.0});
  EXPECT_THROW(s.step(), dem::Error);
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
