#include "loop/synth.hpp"

#include <cmath>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>

#include "ensemble/plan.hpp"
#include "ensemble/replica_store.hpp"
#include "ensemble/study_run.hpp"
#include "io/config_reader.hpp"
#include "io/durable_file.hpp"
#include "io/study_spec.hpp"
#include "liq/version.hpp"
#include "loop/candidates.hpp"
#include "loop/residuals.hpp"
#include "stats/hash.hpp"

namespace liq::loop {
namespace {
namespace fs = std::filesystem;

std::string num(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

std::string stem(const std::string& output) {
  fs::path p(output);
  if (p.extension() == ".yaml" || p.extension() == ".yml") p.replace_extension();
  return p.string();
}

}  // namespace

SynthOutcome run_synth(const SynthRequest& r, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  SynthOutcome out;
  io::StudySpec s = io::read_study_spec(r.study);
  if (s.precision.enabled)
    throw io::ConfigError(r.study + ": key 'precision': a synthetic set runs the same packings at every condition; "
                          "remove the precision target");
  if (r.packings > 0) s.packings = r.packings;
  const long own = s.seed;
  s.seed = long(stats::hash64("liq synth " + std::to_string(own) + " " + std::to_string(r.seed)) >> 2);
  if (s.seed == own) s.seed += 1;
  for (const auto& f : r.fixed) s.common.push_back(f);
  if (!r.effect.empty()) {
    const auto eq = r.effect.find('=');
    if (eq == std::string::npos) throw io::ConfigError("--effect " + r.effect + ": expected NAME=VALUE");
    const Candidate& c = find_candidate(r.effect.substr(0, eq), "--effect " + r.effect);
    double m = 0;
    try {
      m = std::stod(r.effect.substr(eq + 1));
    } catch (const std::exception&) {
      throw io::ConfigError("--effect " + r.effect + ": VALUE must be a number (" + c.magnitude + ")");
    }
    const ensemble::StudyPlan probe = ensemble::make_plan(s);
    for (const auto& o : candidate_overrides(c, m, probe.tasks.front().spec.resolved_yaml, "--effect " + r.effect))
      s.common.push_back(o);
  }
  const ensemble::StudyPlan plan = ensemble::make_plan(s);
  if (plan.tasks.front().spec.loading.test != "cyclic")
    throw io::ConfigError(r.study + ": key 'base': a synthetic set of N_L needs a cyclic test");
  // Each condition its own packings, as each lab test is its own specimen: errors of the data's
  // medians are then independent between conditions, and each N_L's sigma_ln can say them.
  std::vector<ensemble::StudyPlan> plans;
  for (const auto& c : plan.conditions) {
    io::StudySpec one = s;
    one.factors.clear();
    one.parameters.clear();
    one.design.clear();
    one.listed = {c.values};
    one.listed_keys.clear();
    for (const auto& [k, _] : c.values) one.listed_keys.push_back(k);
    one.seed = long(stats::hash64("liq synth condition " + std::to_string(s.seed) + " " + std::to_string(c.index)) >> 2);
    plans.push_back(ensemble::make_plan(one));
  }
  std::vector<std::vector<lab::ReplicaResult>> results;
  for (std::size_t c = 0; c < plans.size(); ++c) {
    ensemble::StudyRunOptions o;
    o.output = stem(r.output) + ".conditions/" + std::to_string(c + 1) + ".h5";
    o.store = stem(r.output) + ".replicas";
    o.resume = r.resume || c > 0;  // the store is this set's (checked at the first condition)
    o.settings.quiet = r.quiet;
    o.settings.watchdog_seconds = r.watchdog;
    if (rank == 0) fs::create_directories(stem(r.output) + ".conditions");
    const ensemble::StudyRun run = ensemble::run_study(plans[c], o, comm);
    if (run.ended == ensemble::StudyRun::Ended::refused) {
      out.ended = SynthOutcome::Ended::refused;
      out.message = run.store_dir + " holds " + std::to_string(run.held) +
                    " finished replicas of an earlier run: pass --resume to reuse them or remove it";
      return out;
    }
    if (run.ended == ensemble::StudyRun::Ended::stopped) {
      out.ended = SynthOutcome::Ended::stopped;
      out.message = "stopped (" + run.report.stopped_by + "): run the same command with --resume to continue";
      return out;
    }
    if (run.ended != ensemble::StudyRun::Ended::finished) {
      out.ended = SynthOutcome::Ended::failed;
      out.message = run.message;
      return out;
    }
    if (rank == 0) results.push_back(run.results.front());
  }
  if (rank != 0) return out;
  std::mt19937_64 rng(std::uint64_t(r.seed) * 0x9E3779B97F4A7C15ull + 12345);
  std::normal_distribution<double> noise(0.0, r.noise);
  std::ostringstream y;
  y << "# A synthetic measured data set made by `liq synth` (liq " << kVersion << ") for proving the loop:\n"
    << "# each N_L is the model's median over its own packings times exp(noise); its sigma_ln holds\n"
    << "# the noise and the median's standard error. What the model ran with\n"
    << "# is not written here.\n"
    << "name: synthetic_" << stats::hash64(std::to_string(s.seed) + r.study) % 1000000 << "\n"
    << "reference: \"liq synth on " << fs::path(r.study).filename().string() << "\"\n"
    << "defaults:\n"
    << "  sigma_lnN: {value: " << num(r.noise) << ", unit: \"-\", source: synthetic, provenance: \"synthetic: the noise added\"}\n"
    << "tests:\n";
  for (std::size_t c = 0; c < plan.conditions.size(); ++c) {
    const ConditionEstimate e = estimate_condition(results[c]);
    const auto& spec = plan.task(long(c), 0).spec;
    const std::string id = "syn_" + std::to_string(c + 1);
    if (!e.ok) {
      out.dropped.push_back(id + ": " + e.why);
      continue;
    }
    const double draw = noise(rng);
    out.noise_rms += draw * draw;
    const double N = std::exp(e.ln_N + draw);
    const double sigma = std::sqrt(r.noise * r.noise + e.se * e.se);  // the noise and the median's own error
    y << "  - id: " << id << "\n"
      << "    test: cyclic\n"
      << "    source: synthetic\n"
      << "    provenance: \"synthetic: liq synth, condition " << c + 1 << "\"\n"
      << "    conditions:\n"
      << "      sigma3c: {value: " << num(spec.consolidation.sigma3 / 1e3) << ", unit: kPa}\n"
      << "      q_s: {value: " << num(spec.static_shear.q / 1e3) << ", unit: kPa}\n"
      << "      sigma_d: {value: " << num(spec.loading.amplitude / 1e3) << ", unit: kPa}\n"
      << "      f: {value: " << num(spec.loading.frequency) << ", unit: Hz}\n"
      << "      Dr: {value: " << num(spec.specimen.relative_density) << ", unit: \"-\"}\n"
      << "      waveform: " << spec.loading.waveform << "\n"
      << "      specimen: " << spec.specimen.geometry << "\n";
    if (spec.specimen.geometry == "periodic")
      y << "      particles: {value: " << spec.specimen.particles << ", unit: \"-\"}\n";
    y << "    outcomes:\n"
      << "      N_L: {value: " << num(N) << ", unit: cycles, sigma_ln: " << num(sigma) << ", criterion: \""
      << spec.criteria.primary << "\"}\n";
    ++out.written;
  }
  if (out.written > 0) out.noise_rms = std::sqrt(out.noise_rms / double(out.written));
  if (out.written == 0) {
    out.ended = SynthOutcome::Ended::failed;
    out.message = "no condition has an estimate of N_L: nothing to write";
    return out;
  }
  const std::string tmp = r.output + ".tmp";
  {
    std::ofstream f(tmp);
    f << y.str();
    if (!f) {
      out.ended = SynthOutcome::Ended::failed;
      out.message = "cannot write " + tmp;
      return out;
    }
  }
  io::commit_file(tmp, r.output);
  return out;
}

}  // namespace liq::loop
