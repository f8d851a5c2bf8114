// Wall read-outs: the force of the particles on each wall and its contact count, for planes
// and the inner cylinder, against kn*d of a hand-placed overlap.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "support/dem_fixtures.hpp"

namespace liq::test {
namespace {
using dem::Vec3;
constexpr double kR = 1e-3, kKn = 1e6, kD = 1e-6;

TEST(Walls, PlaneForceAndContactCount) {
  const auto m = linear_model({kKn, kKn});
  dem::System s(m, m);
  dem::Wall floor;
  floor.shape = dem::PlaneWall{Vec3::Zero(), Vec3::UnitZ()};
  s.add_wall(floor);
  for (int i = 0; i < 3; ++i) s.add_particle(Vec3(3 * kR * i, 0, kR - kD), kR, 2640);
  s.add_particle(Vec3(0, 3 * kR, 2 * kR), kR, 2640);  // not touching
  s.compute_forces();
  const auto& w = s.walls()[0];
  EXPECT_EQ(w.contacts, 3);
  EXPECT_NEAR(w.force.z(), -3 * kKn * kD, 1e-9 * kKn * kD);  // pushed down by the particles
  EXPECT_NEAR(w.force.head<2>().norm(), 0.0, 1e-15);
}

TEST(Walls, CylinderRadialForce) {
  const auto m = linear_model({kKn, kKn});
  dem::System s(m, m);
  const double R = 0.01;
  dem::Wall cyl;
  cyl.shape = dem::CylinderWall{Vec3(0.02, 0.03, 0), R};
  s.add_wall(cyl);
  const int n = 8;
  for (int i = 0; i < n; ++i) {  // a ring of spheres pressing outward with overlap kD
    const double a = 2 * std::numbers::pi * i / n, rho = R - kR + kD;
    s.add_particle(Vec3(0.02 + rho * std::cos(a), 0.03 + rho * std::sin(a), 0.5 * i * kR), kR, 2640);
  }
  s.compute_forces();
  const auto& w = s.walls()[0];
  EXPECT_EQ(w.contacts, n);
  EXPECT_NEAR(w.radial_force, n * kKn * kD, 1e-9 * n * kKn * kD);
  EXPECT_NEAR(w.force.norm(), 0.0, 1e-9 * kKn * kD);  // the ring is balanced
  for (std::size_t i = 0; i < s.particles().size(); ++i)
    EXPECT_NEAR(s.particles().force(i).norm(), kKn * kD, 1e-9 * kKn * kD);
}

}  // namespace
}  // namespace liq::test
