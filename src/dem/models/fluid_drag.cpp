#include "dem/models/fluid_drag.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "dem/error.hpp"

namespace liq::dem {

double FluidDrag::coefficient(double r, double eps) const {
  return 3.0 * std::numbers::pi * eta_ * (2.0 * r) * std::pow(eps, 1.0 - kChi);
}

void FluidDrag::add_forces(const Particles& p, const EffectContext& ctx, std::vector<Vec3>& force,
                           std::vector<Vec3>&) {
  if (ctx.clock.quasi_static() || eta_ == 0) return;
  double eps = eps_;
  if (eps == 0 && ctx.cell) {
    double solid = 0;
    for (std::size_t i = 0; i < p.size(); ++i) solid += std::pow(p.radius(i), 3);
    eps = 1.0 - 4.0 / 3.0 * std::numbers::pi * solid / ctx.cell->volume();
  }
  if (!(eps > 0 && eps < 1))
    throw Error("effect 'fluid_drag': no porosity (give `porosity` in a walled specimen; the "
                "periodic cell's came out " + std::to_string(eps) + ")");
  const double per_rate = 1.0 / ctx.clock.rate;
  for (std::size_t i = 0; i < p.size(); ++i)
    force[i] -= (coefficient(p.radius(i), eps) * per_rate) * p.velocity(i);
}

namespace {
const bool registered = [] {
  EffectEntry e{"fluid_drag", FluidDrag::parameters(), [](const LawParams& q) {
                  return std::unique_ptr<Effect>(std::make_unique<FluidDrag>(
                      param(q, "eta"), param(q, "porosity")));
                }};
  e.reads_clock = true;
  return add_effect(std::move(e));
}();
}  // namespace

}  // namespace liq::dem
