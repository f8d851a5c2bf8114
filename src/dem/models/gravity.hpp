#pragma once
// Gravity as a body force, F = m*g. Off unless configured; its work has its own ledger channel.
#include "dem/effect.hpp"

namespace liq::dem {

class Gravity final : public Effect {
 public:
  static std::vector<ParamInfo> parameters() {
    return {{"gx", "m/s2", -1e3, 1e3, 0.0, false, "x component of g"},
            {"gy", "m/s2", -1e3, 1e3, 0.0, false, "y component of g"},
            {"gz", "m/s2", -1e3, 1e3, -9.81, false, "z component of g"}};
  }
  explicit Gravity(const Vec3& g) : g_(g) {}
  std::string name() const override { return "gravity"; }
  void add_forces(const Particles& p, const EffectContext&, std::vector<Vec3>& force,
                  std::vector<Vec3>&) override {
    for (std::size_t i = 0; i < p.size(); ++i) force[i] += p.m[i] * g_;
  }

 private:
  Vec3 g_;
};

}  // namespace liq::dem
