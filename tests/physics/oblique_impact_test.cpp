// Oblique impact of a sphere on a rigid wall (Chung & Ooi 2011, tangential tests, linear form),
// beta_n = beta_s = 0 (e = 1), mu = 0.1, incident angles 5..85 degrees from the normal.
// Where the sphere slides throughout the contact (gross sliding), rigid-body impulse theory
// gives the rebound
//   v_t' = v_t - mu*(1+e)*v_n,   omega' = 2.5*mu*(1+e)*v_n/r;
// it holds where tan(angle) > 3.5*mu*(1+e); we check it within 2% beyond 1.2 times that limit
// (about 40 degrees), where the small stick phase at the start of contact no longer matters.
// At every angle, the tangential impulse may never exceed mu times the time integral of the
// normal spring force: the Coulomb cap is applied each step, so only round-off (1e-9) remains.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>

#include "support/dem_fixtures.hpp"

namespace liq::test {
namespace {
using dem::Vec3;

TEST(ObliqueImpact, GrossSlidingReboundAndCoulombImpulseBound) {
  const double r = 2.55e-3, rho = 4000, kn = 1e7, mu = 0.1, v = 3.9, e = 1.0;
  const double m = sphere_mass(r, rho), omega = std::sqrt(kn / m), dt = 0.01 / omega;
  const auto model = linear_model({kn, kn, mu, 0.0, 0.0, "full"});
  std::printf("angle  tan   vt'/v   (rigid)   omega'*r/v (rigid)  |J_t|/(mu*int Fn)\n");
  int checked = 0;
  for (int deg = 5; deg <= 85; deg += 5) {
    const double th = deg * std::numbers::pi / 180;
    const double vn = v * std::cos(th), vt = v * std::sin(th);
    dem::System s(model, model);
    dem::Wall floor;
    floor.shape = dem::PlaneWall{Vec3::Zero(), Vec3::UnitZ()};
    s.add_wall(floor);
    s.add_particle(Vec3(0, 0, r), r, rho, Vec3(vt, 0, -vn));
    s.set_timestep({dt, 0.2});
    Vec3 impulse = Vec3::Zero();
    double fn_integral = 0, worst = 0;
    bool touched = false;
    for (int k = 0; k < 100000; ++k) {
      s.compute_forces();
      const auto& wc = s.wall_contacts()[0];
      if (wc.count && wc.touching(0)) {
        touched = true;
        impulse += Vec3(wc.hist(0, 0), wc.hist(1, 0), wc.hist(2, 0)) * dt;
        fn_integral += wc.kn(0) * wc.overlap(0) * dt;
        worst = std::max(worst, impulse.norm() / (mu * fn_integral));
      } else if (touched) {
        break;
      }
      s.advance();
    }
    ASSERT_TRUE(touched);
    const auto& p = s.particles();
    const double vt_after = p.velocity(0).x(), w_after = p.spin(0).y();
    const double vt_rigid = vt - mu * (1 + e) * vn, w_rigid = 2.5 * mu * (1 + e) * vn / r;
    std::printf("%3d  %5.2f  %7.4f (%7.4f)  %7.4f (%7.4f)   %.12f\n", deg, std::tan(th), vt_after / v,
                vt_rigid / v, w_after * r / v, w_rigid * r / v, worst);
    EXPECT_LE(worst, 1.0 + 1e-9) << "tangential impulse above the Coulomb bound at " << deg;
    if (std::tan(th) > 1.2 * 3.5 * mu * (1 + e)) {
      EXPECT_NEAR(vt_after, vt_rigid, 0.02 * std::abs(vt_rigid)) << deg << " degrees";
      EXPECT_NEAR(w_after, w_rigid, 0.02 * std::abs(w_rigid)) << deg << " degrees";
      ++checked;
    }
  }
  EXPECT_EQ(checked, 9);  // 45..85 degrees (tan 40 = 0.839 falls just below 0.84)
}

}  // namespace
}  // namespace liq::test
