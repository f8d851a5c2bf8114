#include "lab/snapshots.hpp"

#include <algorithm>
#include <filesystem>

#include "io/vtk_writer.hpp"
#include "measure/contacts.hpp"

namespace liq::lab {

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
  io::VtkContacts vc;
  for (const auto& c : measure::current_contacts(s, true)) {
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
