#include "dem/contact_forces.hpp"

#include <algorithm>
#include <cmath>
#include <string>
#include <utility>

#include <omp.h>

#include "dem/error.hpp"
#include "dem/models/erased.hpp"
#include "dem/models/lane_laws.hpp"

namespace liq::dem {
namespace {

// Runs `body` with the dashpot switches of the model as compile-time constants.
template <class F>
void with_dashpots(const ContactModel& m, F&& body) {
  const bool nd = m.normal_dashpot(), sd = m.shear_dashpot();
  if (nd && sd) body(std::true_type{}, std::true_type{});
  else if (nd) body(std::true_type{}, std::false_type{});
  else if (sd) body(std::false_type{}, std::true_type{});
  else body(std::false_type{}, std::false_type{});
}

// Calls body(law) with the compiled law behind `slot` when it is one of the list's, and says
// whether it was.
template <class... Ls, class Base, class F>
bool visit_law(LawList<Ls...>, const Base* slot, F&& body) {
  return ([&] {
    const auto* law = compiled_law<Ls>(slot);
    if (law) body(*law);
    return law != nullptr;
  }() || ...);
}

// Calls body(laws) with the model's four laws as one compiled Laws<...> when every slot holds a
// law of its lane list (the product of the lists, expanded here); false otherwise.
template <class F>
bool visit_lane_laws(const ContactModel& m, F&& body) {
  bool ran = false;
  visit_law(LaneNormalLaws{}, m.normal.get(), [&](const auto& n) {
    visit_law(LaneDampingLaws{}, m.damping.get(), [&](const auto& d) {
      visit_law(LaneTangentialLaws{}, m.tangential.get(), [&](const auto& t) {
        visit_law(LaneRollingLaws{}, m.rolling.get(), [&](const auto& r) {
          using L = Laws<std::decay_t<decltype(n)>, std::decay_t<decltype(d)>,
                         std::decay_t<decltype(t)>, std::decay_t<decltype(r)>>;
          body(L{n, d, t, r});
          ran = true;
        });
      });
    });
  });
  return ran;
}

auto any_laws(const ContactModel& m) {
  return Laws<AnyNormal, AnyDamping, AnyTangential, AnyRolling>{
      {m.normal.get()}, {m.damping.get()}, {m.tangential.get()}, {m.rolling.get()}};
}

template <bool kND, bool kSD, class L>
void wall_loop(const L& laws, const KernelContext& ctx, Wall& wall, WallContacts& wc,
               Particles& p, ForceSums& sums) {
  wall.force = Vec3::Zero();
  wall.radial_force = 0;
  wall.dashpot_force = Vec3::Zero();
  wall.dashpot_radial_force = 0;
  wall.contacts = 0;
  const auto* plane = std::get_if<PlaneWall>(&wall.shape);
  const auto* cyl = std::get_if<CylinderWall>(&wall.shape);
  const int H = wc.stride;
  for (std::size_t k = 0; k < wc.count; ++k) {
    const std::uint32_t i = wc.i(k);
    const Vec3 xi = p.position(i);
    const double ri = p.radius(i);
    Vec3 n, vwall;
    double d;
    if (plane) {
      d = ri - (xi - plane->point).dot(plane->normal);
      n = -plane->normal;
      vwall = plane->velocity_prev;
    } else {
      const Vec3 rho(xi.x() - cyl->centre.x(), xi.y() - cyl->centre.y(), 0.0);
      const double len = rho.norm();
      d = len + ri - cyl->radius;
      n = len > 0 ? Vec3(rho / len) : Vec3::UnitX();
      vwall = cyl->radial_velocity_prev * n;
    }
    if (d <= 0) {
      if (wc.touching(k)) {
        wc.set_overlap(k, 0);
        wc.fn[k] = 0;
        for (int s = 0; s < H; ++s) wc.history[wc.hist_index(s, k)] = 0;
      }
      continue;
    }
    const V3<double> nn{n.x(), n.y(), n.z()};
    ParticleState& st = p.s[i];
    const V3<double> wi{st.w.a[0], st.w.a[1], st.w.a[2]};
    const V3<double> vi{st.v.a[0], st.v.a[1], st.v.a[2]};
    const V3<double> vrel = V3<double>{vwall.x(), vwall.y(), vwall.z()} - vi - ri * cross(wi, nn);
    double h[kMaxHistory];
    for (int s = 0; s < H; ++s) h[s] = wc.history[wc.hist_index(s, k)];
    const Coeff<double> c = coeff_of(wc.coefficients(k));
    const auto o =
        contact_response<kND, kSD>(laws, c, d, wc.overlap(k), nn, vrel, wi, -wi, ctx.dt,
                                   ctx.phys_rate, h, H, true);
    for (int s = 0; s < H; ++s) wc.history[wc.hist_index(s, k)] = h[s];
    wc.fn[k] = o.fn;  // few wall contacts: always kept
    wc.set_overlap(k, d);
    sums.slip += o.slip;
    sums.rolling_slip += o.rolling_slip;
    const Vec3 F = to_vec3(o.force);
    st.f.set(st.f.vec() - F);
    st.t.set(st.t.vec() - ri * to_vec3(cross(nn, o.tangent)) - to_vec3(o.moment));
    wall.force += F;
    wall.radial_force += o.fn;
    ++wall.contacts;
    if constexpr (kND || kSD) {
      add_record(st.fd, -o.dash);
      wall.dashpot_force += to_vec3(o.dash);
      wall.dashpot_radial_force += dot(o.dash, nn);
    }
    if constexpr (kSD) add_record(ctx.td[i], -(ri * cross(nn, o.dash_shear)));
    if (ctx.virial) sums.virial.noalias() += F * (ri * n).transpose();
  }
  if (plane) wall.radial_force = 0;
}

}  // namespace

bool lane_path_covers(const ContactModel& m) {
  return visit_lane_laws(m, [](const auto&) {});
}

void compute_pair_forces(const ContactModel& m, const KernelContext& ctx, PairList& pl,
                         Particles& p, ForceSums& sums, ThreadPartition* threads) {
  // Per chunk of contacts its own sums, added in chunk order: the same bits for any split.
  const std::size_t chunk = chunk_size(pl.count, kOneChunkContacts);
  const std::size_t chunks = (pl.count + chunk - 1) / chunk;
  thread_local std::vector<ForceSums> calling_threads_part;
  std::vector<ForceSums>& part = calling_threads_part;  // the workers reach it through this
  part.assign(chunks, ForceSums{});
  auto range = [&](std::size_t c) {
    return std::pair{c * chunk, std::min(pl.count, (c + 1) * chunk)};
  };
  const bool dashpots = m.has_dashpots();
  auto run = [&](auto&& kernel) {  // kernel(k_begin, k_end, sums, seam)
    if (!threads || threads->threads() == 1 || chunks < 2) {
      for (std::size_t c = 0; c < chunks; ++c) kernel(range(c).first, range(c).second, part[c], Seam{});
    } else {
      // A list changed without a new partition would race: every writer of the list must mark it.
      if (threads->contacts() != pl.count)
        throw Error("thread partition built for " + std::to_string(threads->contacts()) +
                    " contacts, list has " + std::to_string(pl.count));
      const Seam seam = threads->seam();
      const int T = threads->threads();
      const long seam_n = long(threads->seam_particles());
#pragma omp parallel num_threads(T)
      {
        // Each run of chunks by one thread, whichever (fewer threads than runs is still exact).
        for (int t = omp_get_thread_num(); t < T; t += omp_get_num_threads())
          for (std::size_t c = threads->first_chunk(t); c < threads->first_chunk(t + 1); ++c)
            kernel(range(c).first, range(c).second, part[c], seam);
#pragma omp barrier
#pragma omp for schedule(static)
        for (long s = 0; s < seam_n; s += 64)
          threads->gather(std::size_t(s), std::size_t(std::min(s + 64, seam_n)), p, ctx.td, dashpots);
      }
    }
  };
  // In lanes for every combination of the lane lists; any other law, one contact at a time
  // through its slot interface.
  with_dashpots(m, [&](auto nd, auto sd) {
    if (!visit_lane_laws(m, [&](const auto& laws) {
          run([&](std::size_t k0, std::size_t k1, ForceSums& ps, const Seam& seam) {
            pair_kernel<Pack, nd(), sd()>(laws, ctx, pl, p, ps, k0, k1, seam);
          });
        }))
      run([&, laws = any_laws(m)](std::size_t k0, std::size_t k1, ForceSums& ps, const Seam& seam) {
        pair_kernel<double, nd(), sd()>(laws, ctx, pl, p, ps, k0, k1, seam);
      });
  });
  for (const ForceSums& ps : part) {
    sums.slip += ps.slip;
    sums.rolling_slip += ps.rolling_slip;
    sums.virial += ps.virial;
    sums.dashpot_virial += ps.dashpot_virial;
  }
}

void compute_wall_forces(const ContactModel& m, const KernelContext& ctx,
                         std::vector<Wall>& walls, std::vector<WallContacts>& contacts,
                         Particles& p, ForceSums& sums) {
  const auto laws = any_laws(m);
  with_dashpots(m, [&](auto nd, auto sd) {
    for (std::size_t w = 0; w < walls.size(); ++w)
      wall_loop<nd(), sd()>(laws, ctx, walls[w], contacts[w], p, sums);
  });
}

}  // namespace liq::dem
