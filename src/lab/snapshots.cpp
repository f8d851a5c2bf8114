#include "lab/snapshots.hpp"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <numbers>

#include "io/vtk_writer.hpp"
#include "measure/contacts.hpp"
#include "measure/particle_stress.hpp"

namespace liq::lab {
namespace {
// The periodic cell's volume, or the cylinder's between its platens (walls 0 and 1, wall 2 the
// lateral one, as lab/triaxial_cell builds them).
double specimen_volume(const dem::System& s) {
  if (const auto* c = s.cell()) return c->L.prod();
  const auto& w = s.walls();
  const double R = std::get<dem::CylinderWall>(w[2].shape).radius;
  const double h = std::abs(std::get<dem::PlaneWall>(w[1].shape).point.z() - std::get<dem::PlaneWall>(w[0].shape).point.z());
  return std::numbers::pi * R * R * h;
}
}  // namespace

Snapshots::Snapshots(const io::OutputSpec& out, const dem::System&) : dir_(out.vtk_dir), at_(out.vtk_cycles) {
  std::sort(at_.begin(), at_.end());
  if (!dir_.empty() && !at_.empty()) std::filesystem::create_directories(dir_);
}

void Snapshots::maybe_write(double progress, const dem::System& s) {
  while (!dir_.empty() && next_ < at_.size() && progress >= at_[next_]) write(at_[next_++], s);
}

void Snapshots::checkpoint(dem::StateArchive& a) {
  const dem::StateArchive::Scope scope(a, "snapshots");
  a.value("next", next_);
  for (auto [name, list] : {std::pair{"particles", &particles_}, {"contacts", &contacts_}}) {
    std::vector<double> at;
    std::vector<std::string> file;
    for (const auto& [x, f] : *list) at.push_back(x), file.push_back(f);
    a.values(std::string(name) + "/at", at);
    a.texts(std::string(name) + "/file", file);
    list->clear();
    for (std::size_t k = 0; k < at.size(); ++k) list->emplace_back(at[k], file[k]);
  }
}

void Snapshots::write(double at, const dem::System& s) {
  const auto& p = s.particles();
  io::VtkParticles vp;
  for (std::size_t i = 0; i < p.size(); ++i) {
    vp.x.push_back(p.position(i));
    vp.v.push_back(p.velocity(i));
    vp.r.push_back(p.radius(i));
    vp.id.push_back(long(p.id[i]));
  }
  const auto contacts = measure::current_contacts(s, true);
  vp.stress = measure::particle_stresses(s, contacts, specimen_volume(s));
  io::VtkContacts vc;
  for (const auto& c : contacts) {
    vc.ends.emplace_back(p.position(c.i), p.position(c.i) + c.l);
    vc.force.push_back(c.fn);
  }
  const std::string tag = std::to_string(particles_.size());
  particles_.emplace_back(at, "particles_" + tag + ".vtp");
  contacts_.emplace_back(at, "contacts_" + tag + ".vtp");
  io::write_vtp(dir_ + "/" + particles_.back().second, vp);
  io::write_vtp(dir_ + "/" + contacts_.back().second, vc);
  io::write_pvd(dir_ + "/particles.pvd", particles_);
  io::write_pvd(dir_ + "/contacts.pvd", contacts_);
}

}  // namespace liq::lab
