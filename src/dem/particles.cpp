#include "dem/particles.hpp"

#include <cmath>
#include <numbers>
#include <string>

#include "dem/error.hpp"

namespace liq::dem {
namespace {
double sphere_mass(double r, double density) {
  return density * 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

void check_size(double r, double density) {
  if (!(r > 0.0) || !std::isfinite(r))
    throw Error("particle radius must be finite and > 0 m, got " + std::to_string(r));
  if (!(density > 0.0) || !std::isfinite(density))
    throw Error("particle density must be finite and > 0 kg/m3, got " + std::to_string(density));
}

void check_finite(const Vec3& a, const char* what) {
  if (!a.allFinite()) throw Error(std::string("particle ") + what + " must be finite");
}

template <class T>
void apply_order(std::vector<T>& a, const std::vector<std::uint32_t>& order) {
  std::vector<T> out(a.size());
  for (std::size_t k = 0; k < order.size(); ++k) out[k] = a[order[k]];
  a.swap(out);
}
}  // namespace

std::uint32_t Particles::add(const Vec3& position, double radius, double rho,
                             const Vec3& velocity, const Vec3& spin) {
  check_size(radius, rho);
  check_finite(position, "position");
  check_finite(velocity, "velocity");
  check_finite(spin, "angular velocity");
  s.emplace_back();
  m.push_back(0);
  inv_m.push_back(0);
  inv_I.push_back(0);
  const std::size_t i = m.size() - 1;
  s[i].x.set(position);
  s[i].v.set(velocity);
  s[i].w.set(spin);
  set_radius(i, radius, rho);
  const auto k = static_cast<std::uint32_t>(id.size());
  id.push_back(k);
  return k;
}

void Particles::set_position(std::size_t i, const Vec3& p) {
  check_finite(p, "position");
  s[i].x.set(p);
}
void Particles::set_velocity(std::size_t i, const Vec3& u) {
  check_finite(u, "velocity");
  s[i].v.set(u);
}
void Particles::set_spin(std::size_t i, const Vec3& spin) {
  check_finite(spin, "angular velocity");
  s[i].w.set(spin);
}

void Particles::set_radius(std::size_t i, double radius, double rho) {
  check_size(radius, rho);
  s[i].x.a[3] = radius;
  m[i] = sphere_mass(radius, rho);
  inv_m[i] = 1.0 / m[i];
  inv_I[i] = 1.0 / (0.4 * m[i] * radius * radius);
}

double Particles::density(std::size_t i) const { return m[i] / sphere_mass(radius(i), 1.0); }

void Particles::permute(const std::vector<std::uint32_t>& order) {
  apply_order(s, order);
  apply_order(m, order);
  apply_order(inv_m, order);
  apply_order(inv_I, order);
  apply_order(id, order);
}

}  // namespace liq::dem
