#pragma once
// Normal lubrication between near neighbours: the squeeze film of the pore water in the gap h
// between two spheres (Reynolds lubrication of two spheres, Jeffrey 1982; Kim & Karrila 1991,
// the leading term), cut off at h_c so that it is continuous there, regularised at h_min:
//   F_n = -6 pi eta R*^2 v_n (1/h_e - 1/h_c) / rate,   h_e = max(h, h_min),   0 for h >= h_c,
// R* = r_i r_j / (r_i + r_j), v_n the normal relative velocity (> 0 apart, with the affine part
// of a deforming cell), h_min and h_c given in units of R*. `rate` is the physical clock's: the
// film meets the physical approach velocity v_n / rate (as the fluid drag, fluid_drag.hpp).
// Off in quasi-static stages (rate 0).
// Physical meaning: the pore water's resistance to two grains closing or opening; the 1/h
// singularity is what makes a wet impact lose its rebound (Stokes number St = m v / (6 pi eta
// R*^2)). h_min stands for the grains' surface roughness, which ends the film (asperities touch
// at ~1e-3 to 1e-2 R*); in contact (h < h_min) the film force stays at its h_min value. Its
// ratio to a contact force at a strain rate gamma_dot is ~ (3 pi/8) (eta gamma_dot / p')
// (d / h_min): ~5e-9 to 5e-6 at the paper's loading (viscous number 1e-11 to 1e-9, h_min 1e-2
// to 1e-3 R*, d/h_min 4e2 to 4e3). Held at h_min in contact, the film adds a damping in parallel
// with the contact's own dashpot (a wet impact's lower restitution).
// Prior eta in [0.8e-3, 1.3e-3] Pa s (water at 10-30 C), h_min in [1e-3, 1e-2] R*.
// Limits: the leading (squeeze) term only, no shear or rotational lubrication; creeping flow;
// the DEM sphere's size, but with the gaps in units of R* its ratio to the contact forces at a
// given strain rate does not depend on the size scale (both grow as d^2); its viscous stress is not part of the contact
// (Love-Weber) stress the servo controls. The ledger books all its dissipation in its channel:
// the work on the spheres' motion relative to the affine field, and the affine part as work of
// the cell's deformation. The explicit step must resolve the films: sum_j c_ij dt / m_i < 1 for
// every sphere (c_ij = 6 pi eta R*^2 (1/h_e - 1/h_c) / rate) is checked, else an error names the
// cure.
#include <vector>

#include "dem/effect.hpp"

namespace liq::dem {

class Lubrication final : public Effect {
 public:
  static std::vector<ParamInfo> parameters() {
    ParamInfo eta{"eta", "Pa s", 0.0, 10.0, 1e-3, false, "pore-fluid dynamic viscosity"};
    eta.prior_lo = 0.8e-3, eta.prior_hi = 1.3e-3;
    ParamInfo h_min{"h_min", "R*", 1e-5, 0.1, 1e-2, false,
                    "roughness: the smallest gap the film sees, in units of R*"};
    h_min.prior_lo = 1e-3, h_min.prior_hi = 1e-2;
    ParamInfo h_cut{"h_cut", "R*", 1e-3, 1.0, 0.1, false,
                    "gap beyond which the film is off, in units of R* (> h_min)"};
    return {eta, h_min, h_cut};
  }
  Lubrication(double viscosity, double h_min, double h_cut);
  std::string name() const override { return "lubrication"; }
  double pair_reach(const Particles& p) const override;
  void add_forces(const Particles& p, const EffectContext& ctx, std::vector<Vec3>& force,
                  std::vector<Vec3>&) override;
  // The film's damping coefficient, N s/m against the physical normal velocity, at gap h and
  // reduced radius R*; and its force on j (along the unit normal from i to j) at velocity vn.
  double coefficient(double h, double reduced_radius) const;
  double normal_force(double h, double vn, double reduced_radius) const;
  double affine_power() const override { return affine_power_; }

 private:
  double eta_, h_min_, h_cut_;
  double affine_power_ = 0;      // W, of the last evaluation
  std::vector<double> damping_;  // N s/m per sphere, summed over its films (stability check)
};

}  // namespace liq::dem
