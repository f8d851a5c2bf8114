#include "dem/models/lubrication.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include "dem/error.hpp"
#include "dem/neighbor_list.hpp"

namespace liq::dem {

Lubrication::Lubrication(double viscosity, double h_min, double h_cut)
    : eta_(viscosity), h_min_(h_min), h_cut_(h_cut) {
  if (!(h_min_ < h_cut_))
    throw Error("effect 'lubrication': h_min = " + std::to_string(h_min_) +
                " must be below h_cut = " + std::to_string(h_cut_) + " (both in units of R*)");
}

double Lubrication::pair_reach(const Particles& p) const {
  double rmax = 0;
  for (std::size_t i = 0; i < p.size(); ++i) rmax = std::max(rmax, p.radius(i));
  return h_cut_ * 0.5 * rmax;  // R* <= r_max / 2
}

double Lubrication::coefficient(double h, double rs) const {
  const double hc = h_cut_ * rs;
  if (h >= hc) return 0;
  const double he = std::max(h, h_min_ * rs);
  return 6.0 * std::numbers::pi * eta_ * rs * rs * (1.0 / he - 1.0 / hc);
}

double Lubrication::normal_force(double h, double vn, double rs) const {
  return -coefficient(h, rs) * vn;
}

void Lubrication::add_forces(const Particles& p, const EffectContext& ctx,
                             std::vector<Vec3>& force, std::vector<Vec3>&) {
  affine_power_ = 0;
  if (ctx.clock.quasi_static() || eta_ == 0) return;
  if (!ctx.pairs) throw Error("effect 'lubrication': the engine gave it no near-pair list");
  const ContactList& pl = *ctx.pairs;
  const Vec3 L = ctx.cell ? ctx.cell->L : Vec3::Zero();
  const Vec3 rate = ctx.cell ? ctx.cell->rate_prev : Vec3::Zero();
  const double per_rate = 1.0 / ctx.clock.rate;
  damping_.assign(p.size(), 0.0);
  for (std::size_t k = 0; k < pl.count; ++k) {
    const std::size_t i = pl.i(k), j = pl.j(k);
    const Vec3 l = p.position(j) + pl.image(k).cwiseProduct(L) - p.position(i);
    const double dist = l.norm(), ri = p.radius(i), rj = p.radius(j);
    const double rs = ri * rj / (ri + rj), h = dist - ri - rj;
    if (h >= h_cut_ * rs) continue;
    const Vec3 n = l / dist;
    // The film sees the centres' approach, the cell's affine part included; rotation does not
    // squeeze it.
    const double vn_affine = rate.cwiseProduct(l).dot(n);
    const double vn = (p.velocity(j) - p.velocity(i)).dot(n) + vn_affine;
    const double c = coefficient(h, rs) * per_rate;  // N s/m against the simulated velocity
    const double f = -c * vn;
    force[j] += f * n;
    force[i] -= f * n;
    affine_power_ += f * vn_affine;
    damping_[i] += c;
    damping_[j] += c;
  }
  // Explicit stability of the film's damping: Gershgorin's bound on the largest rate of the
  // coupled velocities, 2 sum_j c_ij / m_i, times dt must stay below 2.
  for (std::size_t i = 0; i < p.size(); ++i)
    if (damping_[i] * ctx.dt * p.inv_m[i] >= 1.0)
      throw Error("effect 'lubrication': the film's damping on a sphere, sum 6 pi eta R*^2 "
                  "(1/h - 1/h_c) / rate = " + std::to_string(damping_[i]) +
                  " N s/m, exceeds m/dt = " + std::to_string(1.0 / (ctx.dt * p.inv_m[i])) +
                  " N s/m: raise h_min or run the loading slower in simulated time");
}

namespace {
const bool registered = [] {
  EffectEntry e{"lubrication", Lubrication::parameters(), [](const LawParams& q) {
                  return std::unique_ptr<Effect>(std::make_unique<Lubrication>(
                      param(q, "eta"), param(q, "h_min"), param(q, "h_cut")));
                }};
  e.reads_clock = true;
  return add_effect(std::move(e));
}();
}  // namespace

}  // namespace liq::dem
