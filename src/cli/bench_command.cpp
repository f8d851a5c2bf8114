// `liq bench`: engine throughput on a dense, frictional, periodic packing (issue 2, item 7):
// radii uniform in [1.25, 1.75] mm, 2640 kg/m3, kn = ks = 3e8 N/m, mu = 0.5, a normal dashpot
// giving e = 0.5, no shear dashpot, no local damping, dt = 5e-8 s. The peer decks in
// bench/peers run the same packing file with the same law. `--law` times another shipped
// contact model on the same packing: `rolling` adds PFC rrlinear (mu_r = 0.3), `hertz_mindlin`
// replaces the springs by Hertz-Mindlin (G = 2e10 Pa, nu = 0.25: about kn = 3e8 N/m at this
// packing's overlaps), `rate_friction` the Coulomb limit by the rate law (a = 0.02), and
// `lubrication` adds the squeeze film (eta = 1e-3 Pa s) to the baseline.
#include <chrono>
#include <cmath>
#include <cstdio>
#include <iostream>
#include <numbers>

#include "cli/commands.hpp"
#include "dem/contact_forces.hpp"
#include "dem/effect.hpp"
#include "dem/models/registry.hpp"
#include "dem/system.hpp"
#include "io/packing_file.hpp"
#include "lab/dense_packing.hpp"
#include "stats/hash.hpp"

namespace liq::cli {
namespace {

struct BenchOptions {
  std::size_t particles = 10000;
  long steps = 2000;
  std::string packing;
  std::string write_packing;
  std::uint64_t seed = 1;
  double skin = 2.5e-4;
  std::string law = "baseline";
  int threads = 1;
};

// beta for a restitution coefficient e (full dashpot): e = exp(-pi*beta/sqrt(1-beta^2)).
double beta_for_restitution(double e) {
  const double l = std::log(e);
  return -l / std::sqrt(std::numbers::pi * std::numbers::pi + l * l);
}

int run_bench(const BenchOptions& o) {
  io::SpherePacking packing;
  if (!o.packing.empty()) {
    packing = io::read_packing(o.packing);
  } else {
    lab::DensePackingSpec spec;
    spec.particles = o.particles;
    spec.seed = o.seed;
    spec.relax_max_steps = 2000;  // a dense packing is all the benchmark needs
    lab::DensePackingReport rep;
    const auto t0 = std::chrono::steady_clock::now();
    packing = lab::make_dense_packing(spec, &rep);
    const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::printf("packing: generated %zu spheres in %ld steps, %.1f s (Z after preparation %.2f)\n",
                packing.r.size(), rep.steps, secs, rep.coordination);
  }
  if (!o.write_packing.empty()) io::write_packing(o.write_packing, packing);

  dem::ContactModelSpec spec;
  spec.normal.params.values["kn"] = 3e8;
  spec.tangential.params.values["ks"] = 3e8;
  spec.tangential.params.values["mu"] = 0.5;
  spec.damping.params.values["beta_n"] = beta_for_restitution(0.5);
  spec.damping.params.values["beta_s"] = 0.0;
  if (o.law == "rolling") {
    spec.rolling.name = "rrlinear";
    spec.rolling.params.values["mu_r"] = 0.3;
  } else if (o.law == "hertz_mindlin") {
    spec.normal.name = "hertz";
    spec.normal.params.values = {{"G", 2e10}, {"nu", 0.25}};
    spec.tangential.name = "mindlin";
    spec.tangential.params.values = {{"G", 2e10}, {"nu", 0.25}, {"mu", 0.5}};
  } else if (o.law == "rate_friction") {
    spec.tangential.name = "rate_friction";
    spec.tangential.params.values["a"] = 0.02;
  }
  const auto model = dem::make_contact_model(spec);
  dem::System sys(model, model);
  if (o.law == "lubrication")
    sys.add_effect(dem::make_effect("lubrication", {{{"eta", 1e-3}}, {}}));
  sys.set_periodic_cell(packing.size());
  double v_solid = 0;
  for (std::size_t i = 0; i < packing.r.size(); ++i) {
    sys.add_particle(packing.x[i] - packing.lo, packing.r[i], 2640.0);
    v_solid += 4.0 / 3.0 * std::numbers::pi * std::pow(packing.r[i], 3);
  }
  sys.set_skin(o.skin);
  sys.set_timestep({5e-8, 0.2});
  sys.set_threads(o.threads);
  sys.prepare();
  for (int k = 0; k < 10; ++k) sys.step();  // warm-up, outside the timing
  sys.reset_ledger();
  long contacts = 0;
  for (std::size_t k = 0; k < sys.pairs().count; ++k) contacts += sys.pairs().touching(k);
  const std::size_t n = sys.particles().size();
  std::printf("particles: %zu  solid_fraction: %.4f  Z: %.2f  pairs_in_list: %zu\n", n,
              v_solid / sys.cell()->volume(), 2.0 * double(contacts) / double(n),
              sys.pairs().count);
  std::printf("dt: %.3g s  dt_crit: %.3g s  skin: %.3g m  model: %s (%s)\n", sys.dt(),
              sys.critical_timestep(), sys.skin(), model.description.c_str(),
              dem::lane_path_covers(model) ? "lanes" : "one contact at a time");
  const long rebuilds0 = sys.rebuilds();
  const auto t0 = std::chrono::steady_clock::now();
  sys.run(o.steps);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  std::printf("steps: %ld  wall_s: %.3f  rebuilds: %ld  energy_balance_error_J: %.3g\n", o.steps,
              secs, sys.rebuilds() - rebuilds0, sys.ledger().balance_error());
  std::printf("particle_steps_per_s: %.4g\n", double(n) * double(o.steps) / secs);
  // The state's bits, to compare runs at different thread counts (they must agree).
  std::uint64_t h = 1469598103934665603ull;
  for (const auto& st : sys.particles().s) {
    h = stats::hash64(st.x.a, sizeof st.x.a, h);
    h = stats::hash64(st.v.a, sizeof st.v.a, h);
    h = stats::hash64(st.w.a, sizeof st.w.a, h);
  }
  std::printf("threads: %d  state_digest: %016llx\n", o.threads,
              static_cast<unsigned long long>(stats::finalise(h)));
  return 0;
}

}  // namespace

void add_bench_command(CLI::App& app) {
  auto o = std::make_shared<BenchOptions>();
  auto* cmd = app.add_subcommand("bench", "engine throughput on a dense periodic packing");
  cmd->add_option("--particles", o->particles, "particles to generate (ignored with --packing)")
      ->check(CLI::Range(std::size_t(2), std::size_t(100000000)));
  cmd->add_option("--steps", o->steps, "timed steps")->check(CLI::PositiveNumber);
  cmd->add_option("--packing", o->packing, "read the packing (box line, then `x y z r`)")
      ->check(CLI::ExistingFile);
  cmd->add_option("--write-packing", o->write_packing, "write the packing used, for the peers");
  cmd->add_option("--seed", o->seed, "seed of the generated packing");
  cmd->add_option("--skin", o->skin, "Verlet skin, m")->check(CLI::PositiveNumber);
  cmd->add_option("--threads", o->threads,
                  "threads for the pair loop and the integrator (the same bits for any number)")
      ->check(CLI::Range(1, 256));
  cmd->add_option("--law", o->law,
                  "contact model: baseline (PFC linear), rolling (+ rrlinear), hertz_mindlin, "
                  "rate_friction, or lubrication (baseline + the squeeze film)")
      ->check(CLI::IsMember({"baseline", "rolling", "hertz_mindlin", "rate_friction",
                             "lubrication"}));
  cmd->callback([o] {
    const int rc = run_bench(*o);
    if (rc) throw CLI::RuntimeError(rc);
  });
}

}  // namespace liq::cli
