#include "measure/particle_stress.hpp"

#include "measure/porosity.hpp"

namespace liq::measure {

std::vector<dem::Mat3> particle_stresses(const dem::System& s, const std::vector<Contact>& contacts, double volume) {
  const auto& p = s.particles();
  std::vector<dem::Mat3> out(p.size(), dem::Mat3::Zero());
  for (const auto& c : contacts) {
    const dem::Vec3 F = c.fn * c.n + c.fs;  // on the second body
    if (c.j < 0) {                         // a wall: l is the centre-to-contact-point vector
      out[c.i] += F * c.l.transpose();
      continue;
    }
    const double ri = p.radius(c.i), rj = p.radius(std::size_t(c.j));
    const double overlap = ri + rj - c.l.norm();
    const dem::Vec3 r_ic = (ri - 0.5 * overlap) * c.n;
    out[c.i] += F * r_ic.transpose();                         // i pushes j with F
    out[std::size_t(c.j)] += (-F) * (r_ic - c.l).transpose();  // j pushes i with -F, at r_jc = r_ic - l
  }
  double solid = 0;
  for (std::size_t i = 0; i < p.size(); ++i) solid += sphere_volume(p.radius(i));
  for (std::size_t i = 0; i < p.size(); ++i) out[i] /= sphere_volume(p.radius(i)) * volume / solid;
  return out;
}

}  // namespace liq::measure
