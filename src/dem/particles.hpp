#pragma once
// Particle store for spheres. The state the contact loop touches per particle (position with
// the radius in its fourth slot, velocity, spin, force, torque, dashpot force) sits in one
// 192-byte record of 4-double fields (lanes.hpp), three cache lines: a partner's whole
// state then costs three lines instead of six, which is what keeps 100,000-particle runs
// near the speed of cache-resident ones. Masses and ids, used elsewhere, are separate arrays.
// Velocities are central-difference half-step values (t - dt/2 before a step, t + dt/2 after
// it); in a periodic cell they are the fluctuating velocities, the affine part Ldot*x being
// carried by the cell.
#include <cstdint>
#include <vector>

#include "dem/lanes.hpp"
#include "dem/types.hpp"

namespace liq::dem {

struct alignas(64) ParticleState {
  Rec4 x;   // centre position, m; a[3] = radius, m
  Rec4 v;   // translational velocity (half step), m/s
  Rec4 w;   // angular velocity (half step), rad/s
  Rec4 f;   // force of this step, N
  Rec4 t;   // torque of this step, N m
  Rec4 fd;  // dashpot part of the force (energy ledger), N
};
// Stride between consecutive particles' fields, in Rec4 units, for the lane loads.
inline constexpr std::size_t kStateStride = sizeof(ParticleState) / sizeof(Rec4);

struct Particles {
  std::vector<ParticleState> s;
  std::vector<double> m;      // mass, kg
  std::vector<double> inv_m;  // 1/kg
  std::vector<double> inv_I;  // 1/(kg m^2), solid sphere I = 0.4 m r^2
  std::vector<std::uint32_t> id;  // index at insertion; survives re-sorting

  std::size_t size() const { return m.size(); }
  double radius(std::size_t i) const { return s[i].x.a[3]; }
  Vec3 position(std::size_t i) const { return s[i].x.vec(); }
  Vec3 velocity(std::size_t i) const { return s[i].v.vec(); }
  Vec3 spin(std::size_t i) const { return s[i].w.vec(); }
  Vec3 force(std::size_t i) const { return s[i].f.vec(); }
  Vec3 torque(std::size_t i) const { return s[i].t.vec(); }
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
