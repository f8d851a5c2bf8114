#pragma once
// Structure-of-arrays particle store for spheres: one array per field, each element a
// 4-double record (lanes.hpp) so that the contact loop loads a whole vector at once; the
// position record carries the radius in its fourth slot, since every contact needs both.
// Velocities are central-difference half-step values (t - dt/2 before a step, t + dt/2 after
// it); in a periodic cell they are the fluctuating velocities, the affine part Ldot*x being
// carried by the cell.
#include <cstdint>
#include <vector>

#include "dem/lanes.hpp"
#include "dem/types.hpp"

namespace liq::dem {

struct Particles {
  std::vector<Rec4> x;  // centre position, m; a[3] = radius, m
  std::vector<Rec4> v;  // translational velocity (half step), m/s
  std::vector<Rec4> w;  // angular velocity (half step), rad/s
  std::vector<Rec4> f;  // force of this step, N
  std::vector<Rec4> t;  // torque of this step, N m
  std::vector<double> m;      // mass, kg
  std::vector<double> inv_m;  // 1/kg
  std::vector<double> inv_I;  // 1/(kg m^2), solid sphere I = 0.4 m r^2
  std::vector<std::uint32_t> id;  // index at insertion; survives re-sorting

  std::size_t size() const { return m.size(); }
  double radius(std::size_t i) const { return x[i].a[3]; }
  Vec3 position(std::size_t i) const { return x[i].vec(); }
  Vec3 velocity(std::size_t i) const { return v[i].vec(); }
  Vec3 spin(std::size_t i) const { return w[i].vec(); }
  Vec3 force(std::size_t i) const { return f[i].vec(); }
  Vec3 torque(std::size_t i) const { return t[i].vec(); }
  double inertia(std::size_t i) const { return 1.0 / inv_I[i]; }
  double density(std::size_t i) const;

  // Adds one sphere; validates radius, density and finiteness (throws dem::Error).
  std::uint32_t add(const Vec3& position, double radius, double density,
                    const Vec3& velocity = Vec3::Zero(), const Vec3& spin = Vec3::Zero());
  // Setters validate finiteness (a NaN must never enter silently).
  void set_position(std::size_t i, const Vec3& x);
  void set_velocity(std::size_t i, const Vec3& v);
  void set_spin(std::size_t i, const Vec3& w);
  // Sets the radius, and mass and inertia at the given density.
  void set_radius(std::size_t i, double radius, double density);
  // Applies a permutation: new index k holds the old particle order[k].
  void permute(const std::vector<std::uint32_t>& order);
};

}  // namespace liq::dem
