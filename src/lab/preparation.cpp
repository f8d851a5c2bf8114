#include <cmath>
#include <optional>
#include <string>
#include <vector>

#include "lab/density_limits.hpp"
#include "lab/friction_descent.hpp"
#include "lab/specimen.hpp"
#include "lab/specimen_cache.hpp"
#include "lab/stage_cost.hpp"
#include "lab/stages.hpp"

namespace liq::lab {
namespace {

Progress* g_log = nullptr;  // density_limits logs through a plain function pointer
void log_line(const std::string& s) {
  if (g_log) g_log->info(s);
}

// The table e(mu_prep) is one reference packing's; another seed's packing at the same friction
// comes out a few hundredths looser or denser (a Dr error of up to ~0.2 at 600 particles). So
// the friction is corrected, each attempt from the same initial packing: once two attempts
// bracket the target, by interpolating between the closest bracketing pair (this seed's own
// e(mu)); before that, by aiming at the table's void ratio shifted by the last error. Stops
// when Dr is within kDrTolerance or after kAttempts preparations; the closest is kept.
constexpr double kDrTolerance = 0.015;
constexpr int kAttempts = 5;
// A cylinder's Dr comes from its core (3 d50 inside every wall). With several hundred particle
// centres there (D/d50 = 12) the core's Dr scatters by ~0.05 (sd) between packings at one
// friction; at D/d50 = 8 (26 centres) its reference table is not even monotone in friction.
constexpr long kCoreParticlesMin = 100;

Specimen prepare_at_void_ratio(const io::MaterialSpec& m, const io::SpecimenSpec& sp, long n,
                               double s3, const DensityLimits& limits, double e_target,
                               Progress& progress) {
  const double tolerance = kDrTolerance * (limits.e_max - limits.e_min);
  struct Attempt {
    double mu, error;
  };
  std::vector<Attempt> tried;
  double aim = e_target;
  long steps = 0;
  Specimen best;
  for (int k = 0; k < kAttempts; ++k) {
    double mu = limits.mu_for_void_ratio(aim);
    // The closest attempts on either side of the target (e rises with mu), if any.
    const Attempt* below = nullptr;
    const Attempt* above = nullptr;
    for (const auto& a : tried) {
      if (a.error < 0 && (!below || a.error > below->error)) below = &a;
      if (a.error > 0 && (!above || a.error < above->error)) above = &a;
    }
    if (below && above)
      mu = below->mu + (above->mu - below->mu) * (-below->error) / (above->error - below->error);
    if (!tried.empty() && mu == tried.back().mu) break;  // clamped at a table end
    Specimen s = compact_by_friction(m, sp, n, s3, mu, std::uint64_t(sp.seed), ServoSettings{});
    steps += s.steps;
    const double error = s.void_ratio - e_target;
    progress.info("preparation attempt " + std::to_string(k + 1) + ": mu_prep " + std::to_string(mu) +
                  ", Dr " + std::to_string(limits.relative_density(s.void_ratio)));
    tried.push_back({mu, error});
    if (!best.cell || std::abs(error) < std::abs(best.void_ratio - e_target)) best = std::move(s);
    if (std::abs(error) <= tolerance) break;
    aim -= error;
  }
  best.steps = steps;
  best.attempts = int(tried.size());
  return best;
}

// One compression at the friction the table gives for the target, the descent's first to the
// bit; the void ratio is this packing's own. Every packing then shares one history (and so,
// nearly, one fabric) instead of one void ratio: the descent's spread of mu_prep at fixed e
// sets the fabric and with it ln N_L (README, specimen size), as a lab's fixed protocol keeps
// its specimens' structure alike while their density scatters a little.
Specimen prepare_at_fixed_friction(const io::MaterialSpec& m, const io::SpecimenSpec& sp, long n, double s3,
                                   const DensityLimits& limits, double e_target, Progress& progress) {
  Specimen s = first_compression(m, sp, n, s3, limits, e_target);
  progress.info("preparation at fixed friction: mu_prep " + std::to_string(s.mu_prep) + ", Dr " +
                std::to_string(limits.relative_density(s.void_ratio)) + " (" + std::to_string(s.steps) + " steps)");
  s.attempts = 1;
  return s;
}

bool same_law(const dem::LawSpec& a, const dem::LawSpec& b) {
  return a.name == b.name && a.params.values == b.params.values && a.params.options == b.params.options;
}

// The walls a material without its own wall_contact gets: its particles' springs, frictionless.
dem::ContactModelSpec frictionless(dem::ContactModelSpec c) {
  c.tangential.params.values["mu"] = 0.0;
  return c;
}

// The material the packing is made with: the replica's, or its contact replaced by
// specimen.preparation_contact. Walls the material derives from its contact follow the
// preparation's; walls of its own (material.wall_contact) stay as they are.
io::MaterialSpec preparation_material(const io::ReplicaSpec& spec) {
  io::MaterialSpec m = spec.material;
  if (spec.specimen.preparation_contact) {
    const dem::ContactModelSpec derived = frictionless(m.contact);
    const dem::ContactModelSpec& w = m.wall_contact;
    const bool walls_derived = same_law(w.normal, derived.normal) && same_law(w.damping, derived.damping) &&
                               same_law(w.tangential, derived.tangential) && same_law(w.rolling, derived.rolling);
    m.contact = *spec.specimen.preparation_contact;
    if (walls_derived) m.wall_contact = frictionless(m.contact);
  }
  return m;
}

}  // namespace

Specimen prepare_specimen(const io::ReplicaSpec& spec, Progress& progress, ReplicaResult& res) {
  const io::MaterialSpec m = preparation_material(spec);
  const auto& sp = spec.specimen;
  const double s3 = spec.consolidation.sigma3;

  // Relative density against the DEM material's own limits (cached).
  res.stage = "density limits";
  const auto t0 = CostClock::now();
  DensityLimits limits;
  if (!sp.density_limits.empty()) {  // frozen by the config (a calibration's trial points)
    limits.key = "frozen";
    limits.table = sp.density_limits;
    limits.e_min = limits.table.front().second;
    limits.e_max = limits.table.back().second;
  } else {
    g_log = &progress;
    limits = density_limits(m, sp, s3, spec.cache_dir, &log_line);
    g_log = nullptr;
  }
  res.cost.push_back({"density limits", limits.measured_steps, seconds_since(t0), 1, 0,
                      limits.key == "frozen" ? "given" : limits.measured_steps == 0 ? "cached" : ""});
  res.e_min_dem = limits.e_min;
  res.e_max_dem = limits.e_max;
  res.e_min_lab = m.lab_e_min;
  res.e_max_lab = m.lab_e_max;
  res.Dr_target = sp.relative_density;
  const double e_target = limits.void_ratio(sp.relative_density);
  res.particles = particle_count(m, sp, e_target);

  res.stage = "preparation";
  // radius_expansion aims at no Dr, fixed_friction takes the one its friction gives.
  res.Dr_tolerance = sp.preparation == "radius_expansion" || sp.preparation == "fixed_friction" ? 0.0 : kDrTolerance;
  const auto t1 = CostClock::now();
  const std::string key = specimen_key(spec, limits);
  std::optional<Specimen> cached = load_specimen(spec, m, key, progress);
  Specimen specimen;
  if (cached) {
    specimen = std::move(*cached);
  } else {
    specimen =
        sp.preparation == "friction"
            ? prepare_at_void_ratio(m, sp, res.particles, s3, limits, e_target, progress)
        : sp.preparation == "friction_descent"
            ? prepare_by_friction_descent(m, sp, res.particles, s3, limits, e_target,
                                          kDrTolerance * (limits.e_max - limits.e_min), progress)
        : sp.preparation == "fixed_friction"
            ? prepare_at_fixed_friction(m, sp, res.particles, s3, limits, e_target, progress)
            : prepare_by_radius_expansion(m, sp, res.particles, s3, e_target,
                                          std::uint64_t(sp.seed), ServoSettings{});
  }
  // The state a preparation ends in, before its friction gives way to the material's: between
  // two steps, as a cached one must be.
  if (!cached) store_specimen(spec, key, specimen, progress);
  if (sp.preparation != "radius_expansion") restore_material_friction(m, *specimen.cell);
  // Restored: no steps and no attempt spent now (the specimen's own steps are in /stages).
  res.cost.push_back({"preparation", cached ? 0 : specimen.steps, seconds_since(t1),
                      cached ? 0 : specimen.attempts, 0, cached ? "cached" : ""});
  res.d50 = specimen.d50;
  res.mu_prep = specimen.mu_prep;
  res.e_reached = specimen.void_ratio;
  res.Dr_reached = limits.relative_density(specimen.void_ratio);
  if (sp.geometry == "cylinder")
    if (const long n = core_particles(*specimen.cell, specimen.d50); n < kCoreParticlesMin)
      progress.info("warning: the core that sets this cylinder's Dr (3 d50 inside the walls) holds " +
                    std::to_string(n) + " particles (D/d50 = " +
                    std::to_string(int(std::lround(sp.diameter / specimen.d50))) + "); below " +
                    std::to_string(kCoreParticlesMin) +
                    " its void ratio scatters too widely between packings for Dr to mean much: "
                    "lower specimen.size_scale");
  if (sp.preparation_contact)  // consolidation and loading with the material's own law
    specimen.cell->system().set_contact_models(dem::make_contact_model(spec.material.contact),
                                               dem::make_contact_model(spec.material.wall_contact));
  res.stages.push_back({"preparation", specimen.steps, specimen.equilibrium});
  return specimen;
}

}  // namespace liq::lab
