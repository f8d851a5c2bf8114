#include "ensemble/plan.hpp"

#include <cmath>
#include <cstdio>
#include <exception>

#include "ensemble/identity.hpp"
#include "ensemble/sampling.hpp"
#include "io/config_reader.hpp"
#include "io/replica_spec.hpp"
#include "lab/grading.hpp"
#include "stats/hash.hpp"

namespace liq::ensemble {
namespace {

// Sampled values are rounded to 6 significant digits before use, so the value a table shows
// is exactly the value the replica ran with.
std::string num(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

io::ReplicaSpec resolve(const io::StudySpec& s, const std::vector<std::string>& overrides,
                        const std::string& where, const std::string& what) {
  try {
    return io::read_replica_spec(s.base, overrides);
  } catch (const io::ConfigError& e) {
    throw io::ConfigError(where + (what.empty() ? "" : " " + what) + ": " + e.what());
  }
}

// Relative cost for longest-first scheduling: particles x expected cycles. The cycle guess
// is a deliberately rough resistance prior, N ~ (0.25/CSR)^4 capped by the limit; pilots'
// measured times replace it once a condition has any.
double expected_cost(const io::ReplicaSpec& r) {
  double particles = double(r.specimen.particles);
  if (r.specimen.geometry == "cylinder") {
    const double d50 = lab::GradingCurve(r.material.grading, r.specimen.size_scale).d50();
    particles = 0.6 * (M_PI / 4 * r.specimen.diameter * r.specimen.diameter * r.specimen.height) /
                (M_PI / 6 * d50 * d50 * d50);
  }
  double cycles = 1;
  if (r.loading.test == "cyclic") {
    const double csr = std::max(r.loading.amplitude / (2 * r.consolidation.sigma3), 1e-3);
    cycles = std::min(double(r.loading.cycles), std::pow(0.25 / csr, 4) + 1);
  }
  return particles * std::pow(particles, 1.0 / 3.0) * cycles;  // steps/cycle grow with size
}

}  // namespace

StudyPlan make_plan(const io::StudySpec& s) {
  StudyPlan plan;
  plan.study = s;
  std::vector<std::vector<double>> samples;
  if (!s.design.empty())
    samples = draw_samples(s.design, s.samples, s.parameters, stats::hash64("sampling " + std::to_string(s.sampling_seed)));
  // Each factor level and the common keys alone first: an error then names its own line. A
  // common key that is whole only with a factor's (a law set for every replica whose parameter
  // is a factor) is checked with the first level of every factor, sample and listed item, and
  // each level then with the others' first ones.
  std::vector<std::string> firsts;
  for (const auto& f : s.factors) firsts.push_back(f.key + "=" + f.levels.front());
  for (std::size_t j = 0; j < s.parameters.size(); ++j) firsts.push_back(s.parameters[j].key + "=" + num(samples[0][j]));
  const std::size_t unlisted = firsts.size();
  if (!s.listed.empty())
    for (const auto& [k, v] : s.listed.front()) firsts.push_back(k + "=" + v);
  bool common_alone = true;
  try {
    resolve(s, s.common, s.common_where, "");
  } catch (const io::ConfigError&) {
    if (firsts.empty()) throw;
    const std::exception_ptr own = std::current_exception();  // the common keys' own error
    auto o = s.common;
    o.insert(o.end(), firsts.begin(), firsts.end());
    try {
      io::read_replica_spec(s.base, o);
    } catch (const io::ConfigError&) {
      std::rethrow_exception(own);
    }
    common_alone = false;
  }
  // The common keys, with the other varied keys' first values when they need them, and one more.
  auto with = [&](const std::string& key, const std::string& value) {
    auto o = s.common;
    if (!common_alone)
      for (const auto& kv : firsts)
        if (kv.rfind(key + "=", 0) != 0) o.push_back(kv);
    o.push_back(key + "=" + value);
    return o;
  };
  for (const auto& f : s.factors)
    for (const auto& level : f.levels) resolve(s, with(f.key, level), f.where, "level '" + level + "'");
  for (std::size_t j = 0; j < s.parameters.size(); ++j)
    resolve(s, with(s.parameters[j].key, num(samples[0][j])), s.parameters[j].where, "sample 1 = " + num(samples[0][j]));

  for (std::size_t i = 0; i < s.listed.size(); ++i) {
    auto o = s.common;
    if (!common_alone) o.insert(o.end(), firsts.begin(), firsts.begin() + long(unlisted));
    for (const auto& [k, v] : s.listed[i]) o.push_back(k + "=" + v);
    resolve(s, o, s.listed_where, "item " + std::to_string(i + 1));
  }

  // Conditions: the listed ones (or just the base), crossed with the full grid (last factor
  // fastest), crossed with the design's samples.
  long grid = 1;
  for (const auto& f : s.factors) grid *= long(f.levels.size());
  const long nsamples = s.design.empty() ? 1 : s.samples;
  const long nlisted = s.listed.empty() ? 1 : long(s.listed.size());
  for (long n = 0; n < nlisted * grid * nsamples; ++n) {
    const long l = n / (grid * nsamples), g = (n / nsamples) % grid, k = n % nsamples;
    {
      Condition c;
      c.index = long(plan.conditions.size());
      c.overrides = s.common;
      if (!s.listed.empty())
        for (const auto& key : s.listed_keys) {
          std::string v = "-";
          for (const auto& [lk, lv] : s.listed[l])
            if (lk == key) v = lv, c.overrides.push_back(key + "=" + lv);
          c.values.emplace_back(key, v);
        }
      long rest = g;
      std::vector<std::pair<std::string, std::string>> values(s.factors.size());
      for (long j = long(s.factors.size()) - 1; j >= 0; --j) {
        const auto& f = s.factors[j];
        values[j] = {f.key, f.levels[rest % long(f.levels.size())]};
        rest /= long(f.levels.size());
      }
      for (const auto& v : values) c.values.push_back(v);
      if (!s.design.empty())
        for (std::size_t j = 0; j < s.parameters.size(); ++j) c.values.emplace_back(s.parameters[j].key, num(samples[k][j]));
      for (std::size_t j = s.listed_keys.size(); j < c.values.size(); ++j)
        c.overrides.push_back(c.values[j].first + "=" + c.values[j].second);
      plan.conditions.push_back(std::move(c));
    }
  }

  plan.per_condition = s.precision.enabled ? s.precision.max_replicas : s.packings;
  plan.first_stage = s.precision.enabled ? s.precision.pilot : s.packings;
  for (Condition& c : plan.conditions) {
    // The packing seeds hash the condition's generation inputs: one resolution per condition.
    const io::ReplicaSpec unseeded = resolve(s, c.overrides, s.file, "condition " + std::to_string(c.index + 1));
    const std::string generation = generation_inputs(unseeded);
    for (long p = 0; p < plan.per_condition; ++p) {
      ReplicaTask t;
      t.index = long(plan.tasks.size());
      t.condition = c.index;
      t.packing = p;
      t.seed = packing_seed(s.seed, p, generation);
      t.overrides = c.overrides;
      t.overrides.push_back("specimen.seed=" + std::to_string(t.seed));
      t.spec = resolve(s, t.overrides, s.file, "condition " + std::to_string(c.index + 1));
      const io::ReplicaSpec& spec = t.spec;
      t.id = replica_id(spec);
      t.expected_cost = expected_cost(spec);
      if (p == 0) {
        c.test = spec.loading.test;
        c.waveform = spec.loading.test == "cyclic" ? spec.loading.waveform : "monotonic";
        c.sigma3 = spec.consolidation.sigma3;
        c.amplitude = spec.loading.amplitude;
        c.csr = spec.loading.amplitude / (2 * c.sigma3);
        c.static_ratio = spec.static_shear.q / c.sigma3;
        c.Dr = spec.specimen.relative_density;
        c.frequency = spec.loading.frequency;
        c.cycle_limit = spec.loading.cycles;
      }
      plan.tasks.push_back(std::move(t));
    }
  }
  return plan;
}

}  // namespace liq::ensemble
