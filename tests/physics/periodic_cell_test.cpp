// Periodic cell (issue 2, item 5): contacts across every face, edge and corner are found and
// counted once; a contact whose particles leave through faces keeps its history; the
// Love-Weber stress of a hand-built lattice equals the closed form.
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "dem/stress.hpp"
#include "support/dem_fixtures.hpp"

namespace liq::test {
namespace {
using dem::Vec3;
constexpr double kR = 1e-3, kRho = 2640, kKn = 1e6;

// A pair straddling the cell boundary in every one of the 26 directions (faces, edges,
// corners): exactly one contact, with the closed-form force kn*d along the line of centres.
TEST(PeriodicCell, ContactsAcrossEveryFaceEdgeAndCornerOnce) {
  const Vec3 L(0.011, 0.012, 0.013);
  const double d = 1e-5;  // overlap
  int directions = 0;
  for (int sx = -1; sx <= 1; ++sx)
    for (int sy = -1; sy <= 1; ++sy)
      for (int sz = -1; sz <= 1; ++sz) {
        if (!sx && !sy && !sz) continue;
        const Vec3 s(sx, sy, sz);
        const Vec3 u = s.normalized();
        dem::System sys(linear_model({kKn, kKn, 0.5}), linear_model({kKn, kKn, 0.5}));
        sys.set_periodic_cell(L);
        // A just inside the faces the direction points to, B across them (wrapped into the
        // cell at the opposite side), centre distance 2r - d along u.
        const Vec3 a = 0.5 * L + (0.5 * L - Vec3::Constant(0.3 * kR)).cwiseProduct(s);
        const Vec3 b = a + (2 * kR - d) * u;
        Vec3 bw = b;
        for (int q = 0; q < 3; ++q) bw[q] -= std::floor(bw[q] / L[q]) * L[q];
        sys.add_particle(a, kR, kRho);
        sys.add_particle(bw, kR, kRho);
        sys.compute_forces();
        EXPECT_EQ(total_contacts(sys), 1) << "direction " << s.transpose();
        const auto& p = sys.particles();
        const int ib = p.id[0] == 1 ? 0 : 1;  // index of B
        const Vec3 fb = p.force(ib);
        EXPECT_NEAR(fb.norm(), kKn * d, 1e-9 * kKn * d);
        EXPECT_NEAR(fb.normalized().dot(u), 1.0, 1e-9) << "force on B points away from A";
        EXPECT_NEAR((fb + p.force(1 - ib)).norm(), 0.0, 1e-12);
        ++directions;
      }
  EXPECT_EQ(directions, 26);
}

// Simple lattices nx x ny x nz with spacings a_q = 2r - d_q: every particle touches its six
// neighbours, through the faces of the cell too, so C = 3N exactly, and
//   sigma_qq = kn * d_q * a_q / (a_x a_y a_z)  (= kn d_q/(a_p a_r)),  off-diagonals 0.
TEST(PeriodicCell, LatticeContactCountAndLoveWeberStress) {
  const int n[3] = {4, 5, 6};
  const double dq[3] = {1e-5, 2e-5, 3e-5};
  double a[3];
  for (int q = 0; q < 3; ++q) a[q] = 2 * kR - dq[q];
  dem::System s(linear_model({kKn, kKn, 0.5}), linear_model({kKn, kKn, 0.5}));
  s.set_periodic_cell(Vec3(n[0] * a[0], n[1] * a[1], n[2] * a[2]));
  for (int i = 0; i < n[0]; ++i)
    for (int j = 0; j < n[1]; ++j)
      for (int k = 0; k < n[2]; ++k)
        s.add_particle(Vec3((i + 0.5) * a[0], (j + 0.5) * a[1], (k + 0.5) * a[2]), kR, kRho);
  s.track_virial(true);
  s.compute_forces();
  const double N = n[0] * n[1] * n[2];
  EXPECT_EQ(total_contacts(s), 3 * N);
  const dem::Mat3 sigma = dem::love_weber_stress(s.force_sums(), s.cell()->volume());
  for (int q = 0; q < 3; ++q) {
    const double closed = kKn * dq[q] * a[q] / (a[0] * a[1] * a[2]);
    EXPECT_NEAR(sigma(q, q), closed, 1e-10 * closed) << "axis " << q;
    for (int r = 0; r < 3; ++r) {
      if (r == q) continue;
      EXPECT_NEAR(sigma(q, r), 0.0, 1e-10 * closed);
    }
  }
  // In equilibrium by symmetry: no net force on any particle.
  for (std::size_t i = 0; i < s.particles().size(); ++i)
    EXPECT_LT(s.particles().force(i).norm(), 1e-9 * kKn * dq[0]);
}

// A chain along x, closed through the x faces, whose particles all spin the same way about z
// so that every contact slides and builds shear history. Moving the chain as a whole across the
// y and z faces (many wraps and list rebuilds) must not change any contact's history: it is
// compared, contact by contact (by particle ids), with the same chain at rest in the cell.
TEST(PeriodicCell, HistoryIntactThroughFaces) {
  auto run = [](const Vec3& drift) {
    const int n = 6;
    const double d = 2e-6, a = 2 * kR - d;
    dem::System s(linear_model({kKn, kKn, 0.5}), linear_model({kKn, kKn, 0.5}));
    s.set_periodic_cell(Vec3(n * a, 0.01, 0.01));
    for (int i = 0; i < n; ++i)
      s.add_particle(Vec3((i + 0.5) * a, 0.005, 0.005), kR, kRho, drift,
                     Vec3(0, 0, 2.0));
    s.set_skin(2e-4);
    s.set_timestep({2e-7, 0.2});
    s.run(20000);
    std::map<std::pair<unsigned, unsigned>, Vec3> h;
    const auto& pl = s.pairs();
    const auto& p = s.particles();
    for (std::size_t k = 0; k < pl.count; ++k) {
      if (!pl.touching(k)) continue;
      unsigned i = p.id[pl.i(k)], j = p.id[pl.j(k)];
      Vec3 f(pl.hist(0, k), pl.hist(1, k), pl.hist(2, k));
      if (i > j) {  // orient from the smaller id
        std::swap(i, j);
        f = -f;
      }
      h[{i, j}] = f;
    }
    return std::make_pair(h, s.rebuilds());
  };
  const auto [still, rebuilds_still] = run(Vec3::Zero());
  const auto [moving, rebuilds_moving] = run(Vec3(0, 3.0, 2.0));  // 12 mm in y, 8 in z
  EXPECT_GT(rebuilds_moving, 20);  // the chain wrapped through the faces many times
  ASSERT_EQ(still.size(), 6u);
  ASSERT_EQ(moving.size(), 6u);
  for (const auto& [key, f] : still) {
    ASSERT_TRUE(moving.count(key));
    EXPECT_GT(f.norm(), 0) << "the contacts slid and carry shear history";
    EXPECT_NEAR((moving.at(key) - f).norm(), 0.0, 1e-9 * f.norm());
  }
}

}  // namespace
}  // namespace liq::test
