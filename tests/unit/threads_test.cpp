// Threads within a replica (issue 15, item 4): the same bits for any thread count. A jittered
// lattice of 18^3 spheres periodic, 20^3 in the box (~17,500 pairs each: above the one-chunk
// limits, so the loops are cut into chunks and the seam between the threads' runs is non-empty) runs with both
// dashpots, rolling resistance and friction, once in a deforming periodic cell (the virial) and
// once in a box of walls (wall forces added after the gather); the final state, the ledger and
// the virial must equal the one-thread run's bit for bit at 2 and 3 threads.
#include <gtest/gtest.h>

#include <random>

#include <omp.h>

#include "dem/thread_partition.hpp"
#include "support/dem_fixtures.hpp"

namespace liq::test {
namespace {
using dem::Vec3;

constexpr int kSide = 18;
constexpr double kR = 1e-3, kSpacing = 1.92e-3;  // overlapping neighbours along each axis

struct Outcome {
  unsigned long long hash = 0;
  std::size_t pairs = 0, particles = 0;
};

Outcome run(int threads, bool walls) {
  const auto model = linear_model({3e6, 3e6, 0.5, 0.2, 0.1, "full", 0.1});
  dem::System s(model, model);
  s.set_threads(threads);
  const int side_n = walls ? kSide + 2 : kSide;
  const double L = side_n * kSpacing;
  if (walls) {
    for (int a = 0; a < 3; ++a)
      for (int side = 0; side < 2; ++side) {
        Vec3 point = Vec3::Zero(), normal = Vec3::Zero();
        point[a] = side ? L + kSpacing : -kSpacing;
        normal[a] = side ? -1.0 : 1.0;
        dem::Wall w;
        w.shape = dem::PlaneWall{point, normal, a == 2 && side ? Vec3(0, 0, -0.05) : Vec3::Zero()};
        s.add_wall(w);
      }
  } else {
    s.set_periodic_cell(Vec3(L, L, L));
  }
  std::mt19937_64 rng(7);
  std::uniform_real_distribution<double> u(-1, 1);
  for (int i = 0; i < side_n; ++i)
    for (int j = 0; j < side_n; ++j)
      for (int k = 0; k < side_n; ++k) {
        const Vec3 x = (Vec3(i, j, k) + Vec3::Constant(0.5)) * kSpacing +
                       0.02 * kSpacing * Vec3(u(rng), u(rng), u(rng));
        s.add_particle(x, kR * (1 + 0.05 * u(rng)), 2640, 0.05 * Vec3(u(rng), u(rng), u(rng)),
                       50.0 * Vec3(u(rng), u(rng), u(rng)));
      }
  s.set_local_damping(0.1);
  s.set_resort_interval(300);
  s.track_virial(true);
  s.track_contact_forces(true);
  for (int step = 0; step < 1200; ++step) {
    if (s.cell()) s.cell()->rate = Vec3(-20.0, 10.0, 10.0);
    s.step();
  }
  Outcome o;
  Hash h;
  add_state(h, s);
  const dem::Mat3 vir = s.force_sums().virial;
  h.add(vir.data(), 9 * sizeof(double));
  for (const auto& w : s.walls()) h.add(w.force.data(), 3 * sizeof(double));
  h.add(s.pairs().fn.data(), s.pairs().fn.size() * sizeof(double));
  o.hash = h.h;
  o.pairs = s.pairs().count;
  o.particles = s.particles().size();
  return o;
}

void expect_thread_independent(bool walls) {
  // Real teams of 2 and 3 (an OMP_THREAD_LIMIT would make the comparison trivial).
  ASSERT_GE(omp_get_thread_limit(), 3);
  const Outcome one = run(1, walls);
  // Chunked loops (not the one-chunk case, where threads would do nothing).
  ASSERT_GT(one.pairs, dem::kOneChunkContacts);
  ASSERT_GT(one.particles, dem::kOneChunkParticles);
  for (int t : {2, 3}) EXPECT_EQ(run(t, walls).hash, one.hash) << t << " threads differ from one";
}

TEST(Threads, PeriodicCellSameBitsForAnyThreadCount) { expect_thread_independent(false); }
TEST(Threads, WallsSameBitsForAnyThreadCount) { expect_thread_independent(true); }

// The seam is where threads could race or reorder: it must exist in this test, or the test
// would pass with any gather.
TEST(Threads, SeamIsNotEmptyOnTwoThreads) {
  const auto model = linear_model({3e6, 3e6, 0.5});
  dem::System s(model, model);
  const double L = kSide * kSpacing;
  s.set_periodic_cell(Vec3(L, L, L));
  for (int i = 0; i < kSide; ++i)
    for (int j = 0; j < kSide; ++j)
      for (int k = 0; k < kSide; ++k)
        s.add_particle((Vec3(i, j, k) + Vec3::Constant(0.5)) * kSpacing, kR, 2640);
  s.prepare();
  dem::ThreadPartition tp;
  tp.build(s.pairs(), s.particles().size(), 2);
  EXPECT_GT(tp.seam_particles(), 0u);
  EXPECT_LT(tp.seam_particles(), s.particles().size());
  EXPECT_GE(tp.chunks(), 2u);
}

}  // namespace
}  // namespace liq::test
