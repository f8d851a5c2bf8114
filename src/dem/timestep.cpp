#include "dem/timestep.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace liq::dem {

double stable_timestep(const Particles& p, const PairList& pl, const std::vector<WallContacts>& wc,
                       const std::vector<Wall>& walls, const Vec3& L, const ContactModel& pm,
                       const ContactModel& wm, double margin) {
  const std::size_t n = p.size();
  std::vector<double> k_trans(n, 0.0), k_rot(n, 0.0);
  // The normal law's tangent stiffness at the overlap plus the margin: a stiffening law (Hertz)
  // may not outgrow the step before the next list build.
  auto kn_at = [&](const ContactModel& m, const PairCoefficients& c, double d) {
    return m.normal->tangent_stiffness(coeff_of(c), d + margin);
  };
  auto ks_at = [&](const ContactModel& m, const PairCoefficients& c, double d) {
    return m.tangential->tangent_stiffness(coeff_of(c), d + margin);
  };
  auto add = [&](std::size_t i, double kn, double ks, double kr) {
    k_trans[i] += kn + ks;
    k_rot[i] += ks * p.radius(i) * p.radius(i) + kr;
  };
  for (std::size_t k = 0; k < pl.count; ++k) {
    const std::uint32_t i = pl.i(k), j = pl.j(k);
    const double rs = p.radius(i) + p.radius(j);
    const double r2 = (p.position(j) + pl.image(k).cwiseProduct(L) - p.position(i)).squaredNorm();
    if (r2 >= rs * rs) continue;
    const PairCoefficients c = pl.coefficients(k);
    const double d = rs - std::sqrt(r2), kn = kn_at(pm, c, d), ks = ks_at(pm, c, d);
    add(i, kn, ks, c.kr);
    add(j, kn, ks, c.kr);
  }
  for (std::size_t w = 0; w < wc.size(); ++w)
    for (std::size_t k = 0; k < wc[w].count; ++k) {
      const std::uint32_t i = wc[w].i(k);
      double d;
      if (const auto* pw = std::get_if<PlaneWall>(&walls[w].shape))
        d = p.radius(i) - (p.position(i) - pw->point).dot(pw->normal);
      else {
        const auto& cy = std::get<CylinderWall>(walls[w].shape);
        d = std::hypot(p.s[i].x.a[0] - cy.centre.x(), p.s[i].x.a[1] - cy.centre.y()) + p.radius(i) -
            cy.radius;
      }
      if (d > 0) {
        const PairCoefficients c = wc[w].coefficients(k);
        add(i, kn_at(wm, c, d), ks_at(wm, c, d), c.kr);
      }
    }
  double dt = std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < n; ++i) {
    if (k_trans[i] == 0.0) {
      const PairCoefficients c = pm.coefficients(p.radius(i), p.radius(i), p.m[i], p.m[i]);
      double kn = kn_at(pm, c, 0.0), ks = ks_at(pm, c, 0.0), kr = c.kr;
      if (!walls.empty()) {
        const PairCoefficients cw = wm.coefficients(p.radius(i), 0.0, p.m[i], 0.0);
        const double knw = kn_at(wm, cw, 0.0), ksw = ks_at(wm, cw, 0.0);
        if (knw + ksw > kn + ks) kn = knw, ks = ksw, kr = cw.kr;
      }
      add(i, kn, ks, kr);
    }
    dt = std::min(dt, std::sqrt(p.m[i] / k_trans[i]));
    if (k_rot[i] > 0) dt = std::min(dt, std::sqrt(1.0 / (p.inv_I[i] * k_rot[i])));
  }
  return dt;
}

}  // namespace liq::dem
