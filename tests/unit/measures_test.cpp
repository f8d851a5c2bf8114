// Measures on hand-built configurations, each against its exact value (issue 3, item 1).
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "measure/coordination.hpp"
#include "measure/fabric.hpp"
#include "measure/force_chains.hpp"
#include "measure/particle_stress.hpp"
#include "dem/stress.hpp"
#include "measure/porosity.hpp"
#include "stats/random.hpp"
#include "support/dem_fixtures.hpp"

namespace liq::test {
namespace {
using dem::Vec3;
using measure::Contact;
constexpr double kR = 1e-3;

// Simple cubic lattice in a periodic cell, every neighbour pair overlapping by 1e-6 m.
dem::System cubic_lattice(int n) {
  const double a = 2 * kR - 1e-6;
  dem::System s(linear_model({}), linear_model({}));
  s.set_periodic_cell(Vec3::Constant(n * a));
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) s.add_particle(Vec3(i + 0.5, j + 0.5, k + 0.5) * a, kR, 2640);
  s.compute_forces();
  return s;
}

TEST(Measures, SimpleCubicLattice) {
  const auto s = cubic_lattice(5);
  const auto contacts = measure::current_contacts(s);
  const auto z = measure::coordination(contacts, s.particles().size());
  EXPECT_EQ(z.contacts, 3 * 125);
  EXPECT_DOUBLE_EQ(z.Z, 6.0);
  EXPECT_DOUBLE_EQ(z.Zm, 6.0);
  const auto f = measure::fabric(contacts);
  for (double ev : f.normals.eigenvalues) EXPECT_NEAR(ev, 1.0 / 3.0, 1e-12);
  EXPECT_NEAR(f.normals.a_c, 0.0, 1e-12);
  EXPECT_NEAR(f.forces.anisotropy, 0.0, 1e-12);
  const auto chains = measure::force_chains(contacts);
  EXPECT_NEAR(chains.mean_fn, 1e6 * 1e-6, 1e-12);  // kn * overlap, the fixture's kn = 1e6
}

// Particle stress on the lattice: six contacts of force f = kn d at r_ic = a/2, V_i = a^3, so
// sigma_i = diag(f/a^2) exactly: the force per face area of the particle's cubic cell.
TEST(Measures, ParticleStressOnTheLattice) {
  const auto s = cubic_lattice(4);
  const double a = 2 * kR - 1e-6, f = 1e6 * 1e-6;
  const auto sigma = measure::particle_stresses(s, measure::current_contacts(s, true), s.cell()->volume());
  ASSERT_EQ(sigma.size(), 64u);
  for (const auto& m : sigma)
    for (int q = 0; q < 3; ++q)
      for (int r = 0; r < 3; ++r) EXPECT_NEAR(m(q, r), q == r ? f / (a * a) : 0.0, 1e-9 * f / (a * a));
}

// Two unequal spheres pressed together along x (kn 1e6, overlap d): each carries f = kn d at its
// own contact-point distance, r_k - d/2, over its volume share V_k = v_k V / (v_A + v_B).
TEST(Measures, ParticleStressOfTwoUnequalSpheres) {
  const double rA = 1e-3, rB = 0.5e-3, d = 2e-6, V = std::pow(10e-3, 3);
  dem::System s(linear_model({}), linear_model({}));
  s.set_periodic_cell(Vec3::Constant(10e-3));
  s.add_particle(Vec3(3e-3, 5e-3, 5e-3), rA, 2640);
  s.add_particle(Vec3(3e-3 + rA + rB - d, 5e-3, 5e-3), rB, 2640);
  s.compute_forces();
  const auto contacts = measure::current_contacts(s, true);
  ASSERT_EQ(contacts.size(), 1u);
  const auto sigma = measure::particle_stresses(s, contacts, V);
  const double vA = measure::sphere_volume(rA), vB = measure::sphere_volume(rB), f = 1e6 * d;
  for (std::size_t i = 0; i < 2; ++i) {
    const double r = s.particles().radius(i), v = measure::sphere_volume(r);
    const double expected = f * (r - 0.5 * d) / (v * V / (vA + vB));
    EXPECT_NEAR(sigma[i](0, 0), expected, 1e-9 * expected) << "radius " << r;
    EXPECT_NEAR(sigma[i](1, 1), 0.0, 1e-9 * expected);
  }
}

// A random packing of unequal spheres strained triaxially in its periodic cell (shear springs
// loaded, some contacts sliding): the particle stresses weighted by their volumes V_i add up to
// the Love-Weber stress of the engine's own virial, component by component. Without the shear
// forces they would not: the test checks that their share is well above its tolerance.
TEST(Measures, ParticleStressesAverageToTheLoveWeberStress) {
  stats::Random rng(11);
  const double L = 12 * kR;
  dem::System s(linear_model({1e6, 1e6, 0.5}), linear_model({1e6, 1e6, 0.5}));
  s.set_periodic_cell(Vec3::Constant(L));
  for (int i = 0; i < 6; ++i)
    for (int j = 0; j < 6; ++j)
      for (int k = 0; k < 6; ++k)  // a loose lattice, jittered, radii 0.9-1.15 R: contacts everywhere
        s.add_particle(Vec3(i + 0.5 + 0.1 * rng.uniform(-1, 1), j + 0.5 + 0.1 * rng.uniform(-1, 1),
                            k + 0.5 + 0.1 * rng.uniform(-1, 1)) * 2 * kR,
                       kR * rng.uniform(0.9, 1.15), 2640);
  s.track_virial(true);
  s.cell()->rate = Vec3(0.5, 0.5, -1.0) * 20;  // 1/s: compress z, extend x and y
  for (int k = 0; k < 3000; ++k) s.step();
  s.compute_forces();
  const auto contacts = measure::current_contacts(s, true);
  const double V = s.cell()->volume();
  const auto sigma = measure::particle_stresses(s, contacts, V);
  double solid = 0;
  for (std::size_t i = 0; i < s.particles().size(); ++i) solid += measure::sphere_volume(s.particles().radius(i));
  dem::Mat3 mean = dem::Mat3::Zero(), normal_only = dem::Mat3::Zero();
  for (std::size_t i = 0; i < sigma.size(); ++i) mean += sigma[i] * measure::sphere_volume(s.particles().radius(i)) * V / solid / V;
  for (const auto& c : contacts) normal_only += c.fn * c.n * c.l.transpose() / V;
  const dem::Mat3 lw = dem::love_weber_stress(s.force_sums(), V);
  const double scale = lw.trace() / 3;
  ASSERT_GT(scale, 0);
  const dem::Mat3 sym = 0.5 * (mean + mean.transpose());
  for (int q = 0; q < 3; ++q)
    for (int r = 0; r < 3; ++r) EXPECT_NEAR(sym(q, r), lw(q, r), 1e-9 * scale) << q << r;
  EXPECT_GT((normal_only - lw).cwiseAbs().maxCoeff(), 1e-3 * scale) << "shear forces too small to test";
}

// A chain of three (ends with one contact), an isolated sphere and a triangle:
// N = 7, C = 5, N0 = 1, N1 = 2, so Z = 10/7 and Zm = (10 - 2)/(7 - 1 - 2) = 2.
TEST(Measures, ThorntonMechanicalCoordination) {
  std::vector<Contact> c;
  auto link = [&](unsigned i, unsigned j) {
    Contact x;
    x.i = i;
    x.j = j;
    x.n = Vec3::UnitX();
    x.fn = 1;
    c.push_back(x);
  };
  link(0, 1), link(1, 2);          // chain
  link(4, 5), link(5, 6), link(6, 4);  // triangle; particle 3 alone
  const auto z = measure::coordination(c, 7);
  EXPECT_EQ(z.n0, 1);
  EXPECT_EQ(z.n1, 2);
  EXPECT_DOUBLE_EQ(z.Z, 10.0 / 7.0);
  EXPECT_DOUBLE_EQ(z.Zm, 2.0);
}

TEST(Measures, StrongAndWeakChains) {
  std::vector<Contact> c(5);
  const double fn[5] = {1, 2, 3, 4, 10};  // mean 4: one strong, four weak (4 is not above)
  for (int k = 0; k < 5; ++k) c[k].fn = fn[k];
  const auto chains = measure::force_chains(c);
  EXPECT_DOUBLE_EQ(chains.mean_fn, 4.0);
  EXPECT_EQ(chains.strong, 1);
  EXPECT_EQ(chains.weak, 4);
}

// Porosity inside a measurement sphere of radius R = 4r at the origin: one particle at the
// centre (wholly inside), one centred on the boundary (the lens of two spheres), one just
// outside (nothing), one straddling with d = R + r/2. Expected: the whole sphere, the d = R
// lens in its reduced form pi r^3 (2/3 - r/(4R)), and the general lens formula written out
// here, V = pi (R+r-d)^2 (d^2 + 2dr - 3r^2 + 2dR + 6rR - 3R^2)/(12d).
TEST(Measures, MeasurementSpherePorosity) {
  const double R = 4 * kR, r = kR;
  dem::System s(linear_model({}), linear_model({}));
  s.add_particle(Vec3::Zero(), r, 2640);
  s.add_particle(Vec3(R, 0, 0), r, 2640);
  s.add_particle(Vec3(0, R + 1.01 * r, 0), r, 2640);
  s.add_particle(Vec3(0, 0, -(R + 0.5 * r)), r, 2640);
  s.compute_forces();
  const auto contacts = measure::current_contacts(s);
  ASSERT_TRUE(contacts.empty());
  const double pi = std::numbers::pi;
  const double whole = 4.0 / 3.0 * pi * r * r * r;
  const double on_boundary = pi * r * r * r * (2.0 / 3.0 - r / (4 * R));
  auto lens = [&](double d) {
    const double t = R + r - d;
    return pi * t * t * (d * d + 2 * d * r - 3 * r * r + 2 * d * R + 6 * r * R - 3 * R * R) / (12 * d);
  };
  EXPECT_NEAR(measure::lens_volume(R, r, R), on_boundary, 1e-12 * whole);
  const double solid = whole + on_boundary + lens(R + 0.5 * r);
  const double expected = 1 - solid / (4.0 / 3.0 * pi * R * R * R);
  EXPECT_NEAR(measure::sphere_porosity(s, contacts, {Vec3::Zero(), R}), expected, 1e-12);
}

// Parts of spheres inside a finite cylinder (a cylinder specimen's core), each against a closed
// form: wholly inside; centred on the bottom plane (half); on the axis and wider than the
// cylinder (the cylinder part plus two caps: with h = sqrt(r^2 - R^2),
// V = 2 pi R^2 h + 2 pi (r - h)^2 (2r + h)/3); Viviani's solid (a cylinder of radius r/2 whose
// surface passes through the sphere's centre: V = (2/9)(3 pi - 4) r^3). The crossing cases come
// from a quadrature asked for 1e-10 relative error, so 1e-9 of the sphere's volume.
TEST(Measures, SphereInsideCylinder) {
  const double pi = std::numbers::pi, r = kR, whole = 4.0 / 3.0 * pi * r * r * r;
  const Vec3 axis(1e-3, -2e-3, 0);
  const measure::MeasurementCylinder core{axis, 4 * r, 0.0, 10 * r};
  EXPECT_NEAR(measure::sphere_cylinder_volume(axis + Vec3(r, r, 5 * r), r, core), whole, 1e-12 * whole);
  EXPECT_NEAR(measure::sphere_cylinder_volume(axis + Vec3(-r, 0, 0), r, core), whole / 2, 1e-12 * whole);
  EXPECT_EQ(measure::sphere_cylinder_volume(axis + Vec3(5.01 * r, 0, 5 * r), r, core), 0.0);

  const measure::MeasurementCylinder thin{axis, 0.6 * r, -5 * r, 5 * r};
  const double h = std::sqrt(r * r - 0.36 * r * r);
  const double bead = 2 * pi * 0.36 * r * r * h + 2 * pi * (r - h) * (r - h) * (2 * r + h) / 3;
  EXPECT_NEAR(measure::sphere_cylinder_volume(axis + Vec3(0, 0, 0.3 * r), r, thin), bead, 1e-9 * whole);

  const measure::MeasurementCylinder viviani{axis, r / 2, -2 * r, 2 * r};
  const double v = 2.0 / 9.0 * (3 * pi - 4) * r * r * r;
  for (const Vec3& c : {Vec3(r / 2, 0, 0), Vec3(0, -r / 2, 0), Vec3(-0.3 * r, 0.4 * r, 0)})
    EXPECT_NEAR(measure::sphere_cylinder_volume(axis + c, r, viviani), v, 1e-9 * whole) << c.transpose();
}

// Porosity of a core cylinder (radius 4r, height 8r) holding one whole sphere, an overlapping
// pair whose contact disc is inside (their lens counted once) and a sphere centred on the bottom
// plane (half inside).
TEST(Measures, CoreCylinderPorosity) {
  const double pi = std::numbers::pi, r = kR, whole = 4.0 / 3.0 * pi * r * r * r, d = 1.9 * r;
  dem::System s(linear_model({}), linear_model({}));
  s.add_particle(Vec3(-2 * r, 0, 4 * r), r, 2640);
  s.add_particle(Vec3(2 * r, 0, 5 * r), r, 2640);
  s.add_particle(Vec3(2 * r, 0, 5 * r - d), r, 2640);
  s.add_particle(Vec3::Zero(), r, 2640);
  s.compute_forces();
  const auto contacts = measure::current_contacts(s);
  ASSERT_EQ(contacts.size(), 1u);
  const double lens = pi * (2 * r - d) * (2 * r - d) * (d + 4 * r) / 12;
  const measure::MeasurementCylinder core{Vec3::Zero(), 4 * r, 0.0, 8 * r};
  const double expected = 1 - (3 * whole - lens + whole / 2) / (pi * 16 * r * r * 8 * r);
  EXPECT_NEAR(measure::cylinder_porosity(s, contacts, core), expected, 1e-12);
  // The core's inside (lens centres; the particle count behind a cylinder's Dr warning).
  EXPECT_TRUE(core.contains(Vec3(2.8 * r, 2.8 * r, 7.9 * r)));    // radius 3.96 r
  EXPECT_FALSE(core.contains(Vec3(2.9 * r, 2.9 * r, 4 * r)));     // radius 4.10 r
  EXPECT_FALSE(core.contains(Vec3(0, 0, 8.1 * r)));
  EXPECT_FALSE(core.contains(Vec3(0, 0, -0.1 * r)));
}

// Contact normals sampled from E(n) = (1/4pi)(1 + (a/2)(3cos^2 theta - 1)), a = 0.3, about z:
// a_c returns a (DESIGN.md section 4). 400,000 normals: the sampling error of a_c is ~0.002,
// so +-0.01 (the bound) is five standard errors; lambda_1 - lambda_3 = a/5.
TEST(Measures, AnisotropyOfAKnownNormalDensity) {
  const double a = 0.3;
  stats::Random rng(2024);
  std::vector<Contact> c;
  while (c.size() < 400000) {
    const double cz = rng.uniform(-1, 1), ph = rng.uniform(0, 2 * std::numbers::pi);
    const double density = 1 + 0.5 * a * (3 * cz * cz - 1);  // max 1 + a
    if (rng.uniform(0, 1 + a) > density) continue;
    const double sz = std::sqrt(1 - cz * cz);
    Contact x;
    x.n = Vec3(sz * std::cos(ph), sz * std::sin(ph), cz);
    x.fn = 1;
    c.push_back(x);
  }
  const auto f = measure::fabric(c);
  EXPECT_NEAR(f.normals.a_c, a, 0.01);
  EXPECT_NEAR(f.normals.anisotropy, a / 5, 0.004);
  EXPECT_NEAR(f.forces.a_c, a, 0.01);  // equal forces: the same tensor
}

}  // namespace
}  // namespace liq::test
