#include "lab/dense_packing.hpp"

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "dem/models/registry.hpp"
#include "dem/system.hpp"
#include "lab/random_addition.hpp"
#include "stats/random.hpp"

namespace liq::lab {
namespace {
using dem::Vec3;
}  // namespace

io::SpherePacking make_dense_packing(const DensePackingSpec& s, DensePackingReport* report) {
  if (s.particles < 2 || !(s.r_min > 0) || !(s.r_max >= s.r_min) || !(s.solid_fraction > 0) ||
      !(s.solid_fraction < 0.74) || !(s.start_fraction < s.solid_fraction))
    throw std::invalid_argument("dense packing: need >= 2 particles, 0 < r_min <= r_max, "
                                "start_fraction < solid_fraction < 0.74");
  stats::Random rng(s.seed);
  std::vector<double> r(s.particles);
  double v_solid = 0;
  for (auto& x : r) {
    x = rng.uniform(s.r_min, s.r_max);
    v_solid += 4.0 / 3.0 * std::numbers::pi * x * x * x;
  }
  const double L0 = std::cbrt(v_solid / s.start_fraction);
  const auto x = random_addition(r, Region{true, Vec3::Constant(L0)}, rng);

  dem::ContactModelSpec spec;
  spec.normal.params.values["kn"] = s.kn;
  spec.tangential.params.values["ks"] = s.kn;
  spec.tangential.params.values["mu"] = s.mu;
  spec.damping.params.values["beta_n"] = 0.3;
  auto model = dem::make_contact_model(spec);
  dem::System sys(model, model);
  sys.set_periodic_cell(Vec3::Constant(L0));
  for (std::size_t i = 0; i < r.size(); ++i) sys.add_particle(x[i], r[i], s.density);
  sys.set_local_damping(0.7);
  sys.prepare();

  long steps = 0;
  auto fraction = [&] { return v_solid / sys.cell()->volume(); };
  while (fraction() < s.solid_fraction) {
    // Strain increment per step fixed, so the protocol does not depend on the stiffness.
    const double last = std::log(std::cbrt(fraction() / s.solid_fraction));  // < 0
    const double de = std::max(-s.strain_per_step, last);
    sys.cell()->rate = Vec3::Constant(de / sys.dt());
    sys.step();
    ++steps;
  }
  sys.cell()->rate = Vec3::Zero();
  auto unbalanced_ratio = [&] {
    double f = 0;
    long c = 0;
    const auto& pl = sys.pairs();
    for (std::size_t k = 0; k < pl.count; ++k)
      if (pl.touching(k)) f += pl.kn(k) * pl.overlap(k), ++c;
    return c ? sys.mean_unbalanced_force() / (f / double(c)) : 0.0;
  };
  double ratio = 1;
  for (long k = 0; k < s.relax_max_steps; ++k, ++steps) {
    sys.step();
    if (k % 1000 == 999 && (ratio = unbalanced_ratio()) < s.relax_ratio) break;
  }

  io::SpherePacking out;
  const auto& p = sys.particles();
  out.lo = Vec3::Zero();
  out.hi = sys.cell()->L;
  out.x.resize(p.size());
  out.r.resize(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) {  // back to insertion order, wrapped into the box
    Vec3 xi = p.position(i);
    for (int a = 0; a < 3; ++a) xi[a] -= std::floor(xi[a] / out.hi[a]) * out.hi[a];
    out.x[p.id[i]] = xi;
    out.r[p.id[i]] = p.radius(i);
  }
  if (report) {
    long c = 0;
    for (std::size_t k = 0; k < sys.pairs().count; ++k) c += sys.pairs().touching(k);
    report->steps = steps;
    report->coordination = 2.0 * double(c) / double(p.size());
    report->unbalanced_ratio = ratio;
  }
  return out;
}

}  // namespace liq::lab
