#pragma once
// Pore-fluid drag on each particle (Di Felice 1994, Int. J. Multiphase Flow 20, in its creeping-
// flow limit; as CFD-DEM codes apply it):
//   F = -3 pi eta d eps^(1 - chi) w / rate,   chi = 3.7 (Re -> 0),
// w the particle's velocity relative to the pore fluid, which moves with the skeleton's affine
// deformation (undrained: no net flow). In a periodic cell a particle's velocity is already
// its motion relative to the affine field (the cell remaps positions), so w = v; in a walled
// cell the fluid is taken at rest. `rate` is the physical clock's (physical seconds per
// simulated second): the drag is the force the physical velocity w / rate meets, so the
// viscous stress a loading sees is the lab's whatever the time scaling. The simulation's
// inertia is not the lab's (time scaling keeps it negligible, not similar), so a sphere's own
// motion relaxes in rate * m / (3 pi eta d eps^(1-chi)) of simulated time. In quasi-static
// stages (rate 0) it is off.
// eps is the specimen's porosity: the periodic cell's (solid volume of the spheres over the cell
// volume, updated every step), else the `porosity` parameter.
// Physical meaning: the pore water's viscosity. Its viscous number eta gamma_dot / p' is ~1e-11
// at the paper's frequencies (gamma_dot ~ 1e-2 /s, p' ~ 100 kPa), so at water's eta it cannot
// move the skeleton's response much; a fit that needs far more is reported as unexplained.
// Prior eta in [0.8e-3, 1.3e-3] Pa s (water at 10-30 C). Limits: creeping flow (Re < 0.1; Re =
// rho_f eps d |w| / eta ~ 1e-6 here); the sphere's diameter is the DEM's, so a size-scaled
// specimen (size_scale s) has s^2 less drag per unit solid volume than the real grains; no
// rotational drag, no lubrication between near neighbours.
#include "dem/effect.hpp"

namespace liq::dem {

class FluidDrag final : public Effect {
 public:
  static constexpr double kChi = 3.7;
  static std::vector<ParamInfo> parameters() {
    ParamInfo eta{"eta", "Pa s", 0.0, 10.0, 1e-3, false, "pore-fluid dynamic viscosity"};
    eta.prior_lo = 0.8e-3, eta.prior_hi = 1.3e-3;
    ParamInfo eps{"porosity", "1", 0.0, 0.99, 0.0, false,
                  "porosity for the drag (0: the periodic cell's own)"};
    return {eta, eps};
  }
  FluidDrag(double viscosity, double porosity) : eta_(viscosity), eps_(porosity) {}
  std::string name() const override { return "fluid_drag"; }
  void add_forces(const Particles& p, const EffectContext& ctx, std::vector<Vec3>& force,
                  std::vector<Vec3>&) override;
  // The drag coefficient of a sphere of radius r at porosity eps: F = -coefficient * w_phys.
  double coefficient(double r, double eps) const;

 private:
  double eta_, eps_;
};

}  // namespace liq::dem
