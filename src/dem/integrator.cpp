#include "dem/integrator.hpp"

#include <algorithm>
#include <cmath>

#include "dem/lanes.hpp"
#include "dem/thread_partition.hpp"

namespace liq::dem {
namespace {
// Records are 4 doubles (x, y, z, spare); the spare lane of velocities and forces is zero, so
// whole-record arithmetic is exact for the three components.
inline Pack load(const Rec4& r) {
  Pack p;
  std::memcpy(&p, r.a, sizeof p);
  return p;
}
inline void store(Rec4& r, const Pack& p) { std::memcpy(r.a, &p, sizeof p); }
inline double dot3(const Pack& a, const Pack& b) {  // spare lanes are zero
  const Pack c = a * b;
  return (c[0] + c[1]) + c[2];
}
inline Pack local_damping(const Pack& f, const Pack& v, double alpha) {
  const Pack zero{0, 0, 0, 0};
  const Pack mag = alpha * (f < zero ? -f : f);
  return v > zero ? -mag : (v < zero ? mag : zero);
}
}  // namespace

namespace {
struct ChunkSums {
  double ke = 0, local = 0, dash = 0, max2 = 0, unbalanced = 0;
};

void integrate_range(Particles& p, const IntegratorInput& in, std::vector<Rec4>& disp,
                     std::size_t begin, std::size_t end, ChunkSums& out) {
  const double dt = in.dt;
  const Pack ratio{in.ratio.x(), in.ratio.y(), in.ratio.z(), 1.0};  // radius keeps its value
  const Pack zero{0, 0, 0, 0};
  double ke = 0, local = 0, dash = 0, max2 = 0, unbalanced = 0;
  for (std::size_t i = begin; i < end; ++i) {
    ParticleState& st = p.s[i];
    const Pack f = load(st.f), t = load(st.t), v = load(st.v), w = load(st.w);
    Pack fl = zero, tl = zero;
    if (in.alpha > 0) {
      fl = local_damping(f, v, in.alpha);
      tl = local_damping(t, w, in.alpha);
    }
    const Pack v_new = v + (f + fl) * (p.inv_m[i] * dt);
    const Pack w_new = w + (t + tl) * (p.inv_I[i] * dt);
    const Pack vbar = 0.5 * (v + v_new);
    const Pack wbar = 0.5 * (w + w_new);
    ke += 0.5 * (p.m[i] * dot3(vbar, vbar) + dot3(wbar, wbar) / p.inv_I[i]);
    local -= (dot3(fl, vbar) + dot3(tl, wbar)) * dt;
    if (in.dashpots) {
      dash += dot3(load(st.fd), vbar);
      st.fd = Rec4{};
    }
    if (in.td) {
      dash += dot3(load(in.td[i]), wbar);
      in.td[i] = Rec4{};
    }
    unbalanced += std::sqrt(dot3(f, f));
    st.f = Rec4{};  // consumed: the next force evaluation adds into zeroed records
    st.t = Rec4{};
    if (in.vbar) {
      store(in.vbar[i], vbar);
      store(in.wbar[i], wbar);
    }
    store(st.v, v_new);
    store(st.w, w_new);
    const Pack dx = v_new * dt;
    store(st.x, load(st.x) * ratio + dx);
    const Pack di = load(disp[i]) + dx;
    store(disp[i], di);
    max2 = std::max(max2, dot3(di, di));
  }
  out = {ke, local, dash, max2, unbalanced};
}
}  // namespace

void integrate(Particles& p, const IntegratorInput& in, std::vector<Rec4>& disp,
               IntegratorSums& out) {
  const std::size_t n = p.size();
  const std::size_t chunk = chunk_size(n, kOneChunkParticles);
  const std::size_t chunks = (n + chunk - 1) / chunk;
  thread_local std::vector<ChunkSums> calling_threads_part;
  std::vector<ChunkSums>& part = calling_threads_part;  // the workers reach it through this
  part.assign(chunks, ChunkSums{});
  auto run_chunk = [&](std::size_t c) {
    integrate_range(p, in, disp, c * chunk, std::min(n, (c + 1) * chunk), part[c]);
  };
  if (in.threads > 1 && chunks > 1) {
#pragma omp parallel for schedule(static) num_threads(in.threads)
    for (long c = 0; c < long(chunks); ++c) run_chunk(std::size_t(c));
  } else {
    for (std::size_t c = 0; c < chunks; ++c) run_chunk(c);
  }
  double ke = 0, local = 0, dash = 0, max2 = 0, unbalanced = 0;
  for (const ChunkSums& c : part) {  // in chunk order
    ke += c.ke;
    local += c.local;
    dash += c.dash;
    max2 = std::max(max2, c.max2);
    unbalanced += c.unbalanced;
  }
  out.kinetic = ke;
  out.local_absorbed = local;
  out.dashpot_power = dash;
  out.max_disp2 = max2;
  out.mean_unbalanced_force = n ? unbalanced / double(n) : 0.0;
}

}  // namespace liq::dem
