#pragma once
// Small builders shared by the engine tests.
#include <cmath>
#include <numbers>
#include <string>

#include "dem/models/registry.hpp"
#include "dem/system.hpp"

namespace liq::test {

struct LinearSpec {
  double kn = 1e6, ks = 1e6, mu = 0.5, beta_n = 0, beta_s = 0;
  std::string mode = "full";
  double mu_r = -1;  // >= 0: PFC rrlinear rolling resistance with this mu_r; < 0: none
};

inline dem::ContactModel linear_model(const LinearSpec& s) {
  dem::ContactModelSpec spec;
  spec.normal.params.values["kn"] = s.kn;
  spec.tangential.params.values["ks"] = s.ks;
  spec.tangential.params.values["mu"] = s.mu;
  spec.damping.params.values["beta_n"] = s.beta_n;
  spec.damping.params.values["beta_s"] = s.beta_s;
  spec.damping.params.options["mode"] = s.mode;
  if (s.mu_r >= 0) {
    spec.rolling.name = "rrlinear";
    spec.rolling.params.values["mu_r"] = s.mu_r;
  }
  return dem::make_contact_model(spec);
}

inline double sphere_mass(double r, double rho) {
  return rho * 4.0 / 3.0 * std::numbers::pi * r * r * r;
}

// FNV-1a over bytes: the bits of a state, to compare runs.
struct Hash {
  unsigned long long h = 1469598103934665603ull;
  void add(const void* p, std::size_t n) {
    const auto* b = static_cast<const unsigned char*>(p);
    for (std::size_t i = 0; i < n; ++i) h = (h ^ b[i]) * 1099511628211ull;
  }
};

// Every particle's position, velocity, spin and id, and the ledger, into h.
inline void add_state(Hash& h, const dem::System& s) {
  const auto& p = s.particles();
  for (std::size_t i = 0; i < p.size(); ++i) {
    h.add(p.s[i].x.a, 32);
    h.add(p.s[i].v.a, 32);
    h.add(p.s[i].w.a, 32);
    h.add(&p.id[i], sizeof p.id[i]);
  }
  const auto l = s.ledger();
  for (double x : {l.kinetic, l.strain, l.slip, l.rolling_slip, l.damping_dashpot, l.damping_local,
                   l.boundary_work, s.mean_unbalanced_force()})
    h.add(&x, sizeof x);
}

inline double total_contacts(const dem::System& s) {
  double c = 0;
  for (std::size_t k = 0; k < s.pairs().count; ++k) c += s.pairs().touching(k);
  return c;
}

}  // namespace liq::test
