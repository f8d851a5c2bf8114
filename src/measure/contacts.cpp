#include "measure/contacts.hpp"

#include <cmath>

namespace liq::measure {

std::vector<Contact> current_contacts(const dem::System& s, bool with_walls) {
  std::vector<Contact> out;
  const auto& p = s.particles();
  const auto& pl = s.pairs();
  const dem::Vec3 L = s.cell() ? s.cell()->L : dem::Vec3::Zero();
  const auto& normal = *s.particle_model().normal;
  double h[dem::kMaxHistory];
  auto shear = [&h](const dem::ContactList& c, const dem::ContactModel& m, std::size_t k) {
    for (int q = 0; q < c.stride; ++q) h[q] = c.hist(q, k);
    const auto f = m.tangential->shear_force(h);
    return dem::Vec3(f.x, f.y, f.z);
  };
  for (std::size_t k = 0; k < pl.count; ++k) {
    if (!pl.touching(k)) continue;
    Contact c;
    c.i = pl.i(k);
    c.j = pl.j(k);
    c.l = p.position(pl.j(k)) + pl.image(k).cwiseProduct(L) - p.position(c.i);
    c.n = c.l.normalized();
    c.fn = normal.spring_force(dem::coeff_of(pl.coefficients(k)), pl.overlap(k));
    c.fs = shear(pl, s.particle_model(), k);
    out.push_back(c);
  }
  if (!with_walls) return out;
  const auto& wnormal = *s.wall_model().normal;
  for (std::size_t w = 0; w < s.walls().size(); ++w) {
    const auto& wc = s.wall_contacts()[w];
    for (std::size_t k = 0; k < wc.count; ++k) {
      if (!wc.touching(k)) continue;
      Contact c;
      c.i = wc.i(k);
      const dem::Vec3 x = p.position(c.i);
      if (const auto* pw = std::get_if<dem::PlaneWall>(&s.walls()[w].shape)) {
        c.n = -pw->normal;
      } else {
        const auto& cy = std::get<dem::CylinderWall>(s.walls()[w].shape);
        c.n = dem::Vec3(x.x() - cy.centre.x(), x.y() - cy.centre.y(), 0).normalized();
      }
      c.l = (p.radius(c.i) - 0.5 * wc.overlap(k)) * c.n;
      c.fn = wnormal.spring_force(dem::coeff_of(wc.coefficients(k)), wc.overlap(k));
      c.fs = shear(wc, s.wall_model(), k);
      out.push_back(c);
    }
  }
  return out;
}

}  // namespace liq::measure
