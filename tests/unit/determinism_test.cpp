// Same input, same binary: bitwise identical final state (issue 2, item 6). The runs happen in
// separate processes (this test executable re-runs itself), so that any dependence on memory
// layout (address-space randomisation, stale stack values) shows up as a difference.
#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <string>

#include <unistd.h>

#include "lab/dense_packing.hpp"
#include "support/dem_fixtures.hpp"

namespace liq::test {
namespace {
using dem::Vec3;

unsigned long long state_hash(const dem::System& s) {
  Hash h;
  add_state(h, s);
  return h.h;
}

// A periodic packing sheared with friction and dashpots, and the same packing in a box whose
// lid moves: rebuilds, re-sorting, sliding and history carrying all take part.
unsigned long long scenario() {
  lab::DensePackingSpec spec;
  spec.particles = 400;
  spec.seed = 5;
  const auto pk = lab::make_dense_packing(spec, nullptr);
  const auto model = linear_model({3e8, 3e8, 0.5, 0.2, 0.1, "no_tension"});
  Hash all;
  {
    dem::System s(model, model);
    s.set_periodic_cell(pk.size());
    for (std::size_t i = 0; i < pk.r.size(); ++i) s.add_particle(pk.x[i] - pk.lo, pk.r[i], 2640);
    s.set_local_damping(0.3);
    s.set_resort_interval(500);
    s.prepare();
    for (int k = 0; k < 6000; ++k) {
      s.cell()->rate = Vec3(-200.0, 100.0, 100.0);
      s.step();
    }
    const auto h = state_hash(s);
    all.add(&h, sizeof h);
  }
  {
    dem::System s(model, model);
    const Vec3 L = pk.size();
    for (int a = 0; a < 3; ++a)
      for (int side = 0; side < 2; ++side) {
        Vec3 point = Vec3::Zero(), normal = Vec3::Zero();
        point[a] = side ? L[a] : 0.0;
        normal[a] = side ? -1.0 : 1.0;
        dem::Wall w;
        w.shape = dem::PlaneWall{point, normal, a == 2 && side ? Vec3(0, 0, -1.0) : Vec3::Zero()};
        s.add_wall(w);
      }
    for (std::size_t i = 0; i < pk.r.size(); ++i) {
      const Vec3 x = pk.x[i] - pk.lo;
      if ((x.array() > pk.r[i]).all() && (x.array() < L.array() - pk.r[i]).all())
        s.add_particle(x, pk.r[i], 2640);
    }
    s.run(6000);
    const auto h = state_hash(s);
    all.add(&h, sizeof h);
  }
  return all.h;
}

TEST(Determinism, BitwiseIdenticalAcrossProcesses) {
  if (std::getenv("LIQ_DETERMINISM_CHILD")) {
    std::printf("state-hash %016llx\n", scenario());
    return;
  }
  const unsigned long long here = scenario();
  char exe[4096] = {0};
  ASSERT_GT(readlink("/proc/self/exe", exe, sizeof exe - 1), 0);
  const std::string cmd =
      std::string("LIQ_DETERMINISM_CHILD=1 '") + exe + "' --gtest_filter=Determinism.* 2>&1";
  for (int run = 0; run < 2; ++run) {
    FILE* child = popen(cmd.c_str(), "r");
    ASSERT_NE(child, nullptr);
    char line[256];
    unsigned long long there = 0;
    while (std::fgets(line, sizeof line, child))
      if (std::strncmp(line, "state-hash ", 11) == 0) there = std::strtoull(line + 11, nullptr, 16);
    pclose(child);
    EXPECT_EQ(there, here) << "run " << run << " in a new process differs";
  }
}

}  // namespace
}  // namespace liq::test
