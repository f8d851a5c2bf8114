#include "lab/specimen.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <cstdio>
#include <cstdlib>
#include <stdexcept>

#include "dem/effect.hpp"
#include "lab/grading.hpp"
#include "lab/random_addition.hpp"
#include "lab/stop_request.hpp"
#include "measure/contacts.hpp"
#include "stats/random.hpp"

namespace liq::lab {
namespace {
using dem::Vec3;
constexpr double kStartFraction = 0.30;   // solid fraction of the random addition
constexpr double kPrepDamping = 0.7;      // local damping during preparation (the paper's)

double solid_volume(const std::vector<double>& r) {
  double v = 0;
  for (double x : r) v += measure::sphere_volume(x);
  return v;
}

}  // namespace

std::vector<measure::MeasurementSphere> measurement_spheres(const TriaxialCell& cell, long n,
                                                            double d50) {
  std::vector<measure::MeasurementSphere> out;
  const auto& s = cell.system();
  if (const auto* c = s.cell()) {
    // Periodic: spheres of a quarter of the smallest side at the centre and on a diagonal.
    const double R = 0.25 * c->L.minCoeff();
    for (long k = 0; k < n; ++k) {
      const double f = double(k + 1) / double(n + 1);
      out.push_back({Vec3(f * c->L.x(), (0.5 + 0.25 * (f - 0.5)) * c->L.y(), 0.5 * c->L.z()), R});
    }
    return out;
  }
  // Cylinder: spheres on the axis inside the core (at least 3 d50 from the lateral wall and the
  // plates), as large as it allows (they may overlap). Dr comes from the whole core instead: at
  // D/d50 = 12 one sphere's void ratio scatters 1.6-3x more between packings than the core's.
  const auto core = core_cylinder(cell, d50);
  const double h = core.z_hi - core.z_lo;
  const double R = std::min(core.radius, 0.5 * h), span = h - 2 * R;
  for (long k = 0; k < n; ++k) {
    const double z = core.z_lo + R + (n > 1 ? span * double(k) / double(n - 1) : 0.5 * span);
    out.push_back({Vec3(core.axis.x(), core.axis.y(), z), R});
  }
  return out;
}

measure::MeasurementCylinder core_cylinder(const TriaxialCell& cell, double d50) {
  const auto& w = cell.system().walls();
  const auto& cyl = std::get<dem::CylinderWall>(w[2].shape);
  const double z0 = std::get<dem::PlaneWall>(w[0].shape).point.z();
  measure::MeasurementCylinder m{cyl.centre, cyl.radius - 3 * d50, z0 + 3 * d50,
                                 z0 + cell.height() - 3 * d50};
  if (m.radius < d50 || m.z_hi - m.z_lo < 2 * d50)
    throw std::runtime_error("specimen too small for a core (and measurement spheres) 3 d50 from the walls");
  return m;
}

long core_particles(const TriaxialCell& cell, double d50) {
  const auto core = core_cylinder(cell, d50);
  const auto& p = cell.system().particles();
  long n = 0;
  for (std::size_t i = 0; i < p.size(); ++i) n += core.contains(p.position(i));
  return n;
}

namespace {
// The material's system with friction mu and its effects, no particles yet.
std::unique_ptr<dem::System> material_system(const io::MaterialSpec& m, double mu) {
  auto system = std::make_unique<dem::System>(with_friction(m.contact, mu),
                                              dem::make_contact_model(m.wall_contact));
  system->set_local_damping(kPrepDamping);
  // Preparation and consolidation have no physical duration: rate effects act at their
  // quasi-static limit until the loading stage sets the lab's clock.
  system->set_physical_clock({0.0, 0.0});
  for (const auto& e : m.effects) system->add_effect(dem::make_effect(e.name, e.params));
  return system;
}

struct Built {
  std::unique_ptr<TriaxialCell> cell;
  double d50 = 0;
};

// Particles placed in a region of solid fraction `fraction`, radii shrunk by `shrink`.
Built build(const io::MaterialSpec& m, const io::SpecimenSpec& s, long particles, double fraction,
            double shrink, double mu, std::uint64_t seed, const Vec3* cell_box) {
  const GradingCurve grading(m.grading, s.size_scale);
  stats::Random rng(seed);
  std::vector<double> r = grading.sample_radii(std::size_t(particles), rng);
  for (auto& x : r) x *= shrink;
  const double vs = solid_volume(r);
  auto system = material_system(m, mu);
  Built b;
  b.d50 = grading.d50();
  if (s.geometry == "periodic") {
    const Vec3 box = cell_box ? *cell_box : Vec3::Constant(std::cbrt(vs / fraction));
    const auto x = random_addition(r, Region{true, box, 0, 0}, rng);
    system->set_periodic_cell(box);
    for (std::size_t i = 0; i < r.size(); ++i) system->add_particle(x[i], r[i], m.particle_density);
    b.cell = make_periodic_cell(std::move(system));
  } else {
    // The specimen's aspect ratio; a larger cylinder of the same shape holding `fraction`.
    const double aspect = s.height / s.diameter;
    double R = std::cbrt(vs / (fraction * std::numbers::pi * 2 * aspect));
    if (cell_box) R = cell_box->x();
    const double H = cell_box ? cell_box->z() : 2 * aspect * R;
    const auto x = random_addition(r, Region{false, Vec3::Zero(), R, H}, rng);
    for (std::size_t i = 0; i < r.size(); ++i) system->add_particle(x[i], r[i], m.particle_density);
    b.cell = make_cylinder_cell(std::move(system), R, R, R, H);
  }
  return b;
}

double material_mu(const io::MaterialSpec& m) {
  const auto it = m.contact.tangential.params.values.find("mu");
  return it != m.contact.tangential.params.values.end() ? it->second : 0.5;
}
}  // namespace

dem::ContactModel with_friction(const dem::ContactModelSpec& spec, double mu) {
  dem::ContactModelSpec s = spec;
  s.tangential.params.values["mu"] = mu;
  return dem::make_contact_model(s);
}

std::unique_ptr<TriaxialCell> empty_cell(const io::MaterialSpec& m, const io::SpecimenSpec& s) {
  return empty_cell(m, s, material_mu(m));
}

std::unique_ptr<TriaxialCell> empty_cell(const io::MaterialSpec& m, const io::SpecimenSpec& s, double mu) {
  auto system = material_system(m, mu);
  if (s.geometry == "periodic") {
    system->set_periodic_cell(Vec3::Ones());
    return make_periodic_cell(std::move(system));
  }
  return make_cylinder_cell(std::move(system), 0, 0, 1, 1);
}

long particle_count(const io::MaterialSpec& m, const io::SpecimenSpec& s, double e_target) {
  if (s.geometry == "periodic") return s.particles;
  const GradingCurve grading(m.grading, s.size_scale);
  const double v = std::numbers::pi * 0.25 * s.diameter * s.diameter * s.height;
  return std::max(50L, long(std::lround(v / (1 + e_target) / grading.mean_volume())));
}

double measured_void_ratio(const TriaxialCell& cell, double d50) {
  const auto& s = cell.system();
  const auto contacts = measure::current_contacts(s);
  if (s.cell()) return measure::void_ratio(1.0 - measure::solid_volume(s, contacts) / cell.volume());
  return measure::void_ratio(measure::cylinder_porosity(s, contacts, core_cylinder(cell, d50)));
}

long hold_until_equilibrium(TriaxialCell& cell, Servo& servo, AxisControl axial,
                            AxisControl lateral, double tolerance, long max_steps,
                            Equilibrium* out) {
  auto& s = cell.system();
  long good = 0, k = 0;
  double error = 1, ratio = 1;
  for (; k < max_steps; ++k) {
    if (k % 1000 == 0) stop_if_requested("a servo-held stage");
    s.compute_forces();
    const Stresses st = cell.stresses();
    error = 0;
    if (axial.mode == AxisControl::Mode::stress)
      error = std::max(error, std::abs(st.axial - axial.value) / axial.value);
    if (lateral.mode == AxisControl::Mode::stress)
      error = std::max({error, std::abs(st.lateral_x - lateral.value) / lateral.value,
                        std::abs(st.lateral_y - lateral.value) / lateral.value});
    if (cell.geometry() == "cylinder" && axial.mode == AxisControl::Mode::stress)
      error = std::max({error, std::abs(st.top - axial.value) / axial.value,
                        std::abs(st.bottom - axial.value) / axial.value});
    servo.apply(st, axial, lateral);
    s.advance();
    if (k % 100 == 0) ratio = unbalanced_ratio(s);
    good = (error < tolerance && ratio < 1e-3) ? good + 1 : 0;
    if (good >= 500) break;
  }
  if (out) {
    out->stress_error = error;
    out->unbalanced_ratio = ratio;
    out->kinetic = s.ledger().kinetic;
  }
  if (good < 500)
    throw std::runtime_error("servo did not reach equilibrium in " + std::to_string(max_steps) +
                             " steps (stress error " + std::to_string(error) +
                             ", unbalanced-force ratio " + std::to_string(ratio) + ")");
  return k + 1;
}

Specimen compact_by_friction(const io::MaterialSpec& m, const io::SpecimenSpec& spec,
                             long particles, double sigma3, double mu_prep, std::uint64_t seed,
                             const ServoSettings& servo_settings) {
  Built b = build(m, spec, particles, kStartFraction, 1.0, mu_prep, seed, nullptr);
  Specimen out;
  out.d50 = b.d50;
  out.mu_prep = mu_prep;
  Servo servo(*b.cell, servo_settings);
  out.steps = hold_until_equilibrium(*b.cell, servo, AxisControl::stress(sigma3),
                                     AxisControl::stress(sigma3), 0.01, kMaxPrepSteps,
                                     &out.equilibrium);
  out.spheres = measurement_spheres(*b.cell, spec.measurement_spheres, out.d50);
  out.void_ratio = measured_void_ratio(*b.cell, out.d50);
  out.cell = std::move(b.cell);
  return out;
}

void restore_material_friction(const io::MaterialSpec& m, TriaxialCell& cell) {
  cell.system().set_contact_models(with_friction(m.contact, material_mu(m)),
                                   dem::make_contact_model(m.wall_contact));
}

Specimen prepare_by_friction(const io::MaterialSpec& m, const io::SpecimenSpec& spec,
                             long particles, double sigma3, double mu_prep, std::uint64_t seed,
                             const ServoSettings& servo_settings) {
  Specimen out = compact_by_friction(m, spec, particles, sigma3, mu_prep, seed, servo_settings);
  restore_material_friction(m, *out.cell);
  return out;
}

Specimen prepare_by_radius_expansion(const io::MaterialSpec& m, const io::SpecimenSpec& spec,
                                     long particles, double sigma3, double e_target,
                                     std::uint64_t seed, const ServoSettings& servo_settings) {
  // The final boundary for the target void ratio, radii placed at 80% and grown in steps.
  const GradingCurve grading(m.grading, spec.size_scale);
  stats::Random probe(seed);
  const auto r_full = grading.sample_radii(std::size_t(particles), probe);
  const double vs = solid_volume(r_full), v_target = vs * (1 + e_target);
  Vec3 box;
  if (spec.geometry == "periodic") {
    box = Vec3::Constant(std::cbrt(v_target));
  } else {
    const double aspect = spec.height / spec.diameter;
    const double R = std::cbrt(v_target / (std::numbers::pi * 2 * aspect));
    box = Vec3(R, R, 2 * aspect * R);
  }
  const double shrink = 0.8;
  Built b = build(m, spec, particles, 0, shrink, material_mu(m), seed, &box);
  auto& s = b.cell->system();
  b.cell->set_rates(0, 0);
  long steps = 0;
  for (double f = shrink; f < 1.0;) {
    const double g = std::min(1.002, 1.0 / f);  // 0.2% per increment, then 200 steps to settle
    f *= g;
    for (std::size_t i = 0; i < s.particles().size(); ++i)
      s.set_radius(i, s.particles().radius(i) * g);
    stop_if_requested("preparation");
    for (int k = 0; k < 200; ++k, ++steps) s.step();
  }
  Specimen out;
  out.d50 = b.d50;
  out.mu_prep = material_mu(m);
  Servo servo(*b.cell, servo_settings);
  out.steps = steps + hold_until_equilibrium(*b.cell, servo, AxisControl::stress(sigma3),
                                             AxisControl::stress(sigma3), 0.01, kMaxPrepSteps,
                                             &out.equilibrium);
  out.spheres = measurement_spheres(*b.cell, spec.measurement_spheres, out.d50);
  out.void_ratio = measured_void_ratio(*b.cell, out.d50);
  out.cell = std::move(b.cell);
  return out;
}

}  // namespace liq::lab
