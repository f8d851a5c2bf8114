#include "ensemble/summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <set>

#include "stats/bootstrap.hpp"
#include "stats/censored_lognormal.hpp"
#include "stats/hash.hpp"
#include "stats/kaplan_meier.hpp"
#include "stats/lognormal_gof.hpp"
#include "stats/median_life.hpp"
#include "stats/mixed_resistance_curve.hpp"

namespace liq::ensemble {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Estimate from(const stats::Interval& i) { return estimate_of(i); }
Estimate exp_of(const stats::Interval& l) {
  Estimate e;
  e.value = std::exp(l.estimate), e.lo = std::exp(l.lo), e.hi = std::exp(l.hi);
  return e;
}
// A t-interval of a sample, or why there is none.
Estimate t_of(const std::vector<double>& x, const std::string& what) {
  if (x.empty()) return Estimate::none("no " + what);
  return from(stats::t_interval(x));
}

// Mean of ln N_L with censoring for a bootstrap resample: the censored log-normal MLE's mu (NaN
// if it has none; the same conditions as the interval's, without its profile).
double censored_mu(const std::vector<double>& y, const std::vector<bool>& c) {
  const auto f = stats::censored_normal_mle(y, c);
  return f.ok && std::isfinite(f.mu) ? f.mu : kNaN;
}

double field_value(const lab::StateRecord& r, const std::string& name) {
  for (const auto& f : lab::state_fields())
    if (name == f.name) return r.*f.member;
  return kNaN;
}

// A record field at `cycle`, sampled at the load peaks (the q_target maxima, so the within-cycle
// oscillation of the fabric does not mix into the life curve): linear in cycle between the
// state at the start of cycling and the peaks that bracket `cycle`; past the last peak before
// liquefaction, that peak.
double at_peaks(const lab::ReplicaResult& r, double cycle, const std::string& name) {
  std::vector<const lab::StateRecord*> pts;
  if (!r.series.empty()) pts.push_back(&r.series.front());
  for (const auto& e : r.extrema)
    if (e.event == 1) pts.push_back(&e);
  if (pts.empty()) return kNaN;
  if (cycle <= pts.front()->cycle) return field_value(*pts.front(), name);
  for (std::size_t k = 1; k < pts.size(); ++k)
    if (pts[k]->cycle >= cycle) {
      const double w = (cycle - pts[k - 1]->cycle) / std::max(pts[k]->cycle - pts[k - 1]->cycle, 1e-300);
      return (1 - w) * field_value(*pts[k - 1], name) + w * field_value(*pts[k], name);
    }
  return field_value(*pts.back(), name);
}

// Rows of the replicas of one condition: the cyclic ones that enter N_L.
struct CyclicSample {
  std::vector<double> y;       // ln N_L
  std::vector<bool> censored;
  std::vector<double> times;   // N_L
  std::vector<bool> event;
};

ConditionSummary summarize_condition(const StudyPlan& plan, const Condition& cond,
                                     const std::vector<lab::ReplicaResult>& rs,
                                     const std::vector<std::string>& ids) {
  ConditionSummary s;
  s.limit = cond.cycle_limit;
  s.n = long(rs.size());
  CyclicSample cs;
  std::vector<double> ru, peak_q;
  for (std::size_t k = 0; k < rs.size(); ++k) {
    const auto& r = rs[k];
    if (r.status != "ok") {
      ++s.failed;
      s.failures.push_back(ids[k] + ": " + r.reason);
      continue;
    }
    ru.push_back(r.ru_peak);
    peak_q.push_back(r.peak_q);
    if (cond.test != "cyclic") continue;
    if (r.flow_first_load) {
      ++s.flow_first_load;
      continue;
    }
    s.liquefied += r.liquefied ? 1 : 0;
    s.censored += r.censored ? 1 : 0;
    cs.y.push_back(std::log(r.N_L));
    cs.censored.push_back(r.censored);
    cs.times.push_back(r.N_L);
    cs.event.push_back(!r.censored);
  }
  s.ru_peak = t_of(ru, "replica that ran");
  s.life.assign(life_fields().size(), std::vector<Estimate>(5));
  const std::string na_monotonic = "monotonic test: no cycles to liquefaction";
  if (cond.test != "cyclic") {
    s.method = "monotonic";
    s.peak_q = t_of(peak_q, "replica that ran");
    for (Estimate* e : {&s.N_L, &s.N_L_boot, &s.km_median, &s.gof_p, &s.liquefied_fraction, &s.flow_fraction})
      *e = Estimate::none(na_monotonic);
    for (auto& row : s.life)
      for (auto& e : row) e = Estimate::none(na_monotonic);
    return s;
  }
  s.peak_q = Estimate::none("cyclic test: the peak q of a monotonic test");
  const long cyclic = s.liquefied + s.censored, ok = cyclic + s.flow_first_load;
  s.liquefied_fraction = cyclic ? from(stats::wilson_interval(s.liquefied, cyclic))
                                : Estimate::none("no cyclic replica (all failed or flowed on first loading)");
  s.flow_fraction = ok ? from(stats::wilson_interval(s.flow_first_load, ok)) : Estimate::none("no replica ran");
  const std::uint64_t seed = stats::hash64("summary " + std::to_string(plan.study.seed) + " condition " +
                                           std::to_string(cond.index));
  if (cyclic == 0) {
    s.method = "no_data";
    const std::string why = "no cyclic replica (all failed or flowed on first loading)";
    for (Estimate* e : {&s.N_L, &s.N_L_boot, &s.km_median, &s.gof_p}) *e = Estimate::none(why);
  } else {
    const auto km = stats::kaplan_meier(cs.times, cs.event);
    // A band edge that never reaches 0.5 leaves that side of the median's interval unbounded.
    const double inf = std::numeric_limits<double>::infinity();
    s.km_median.value = km.median;
    s.km_median.lo = std::isnan(km.median_lo) ? kNaN : km.median_lo;
    s.km_median.hi = std::isnan(km.median_hi) ? inf : km.median_hi;
    if (std::isnan(km.median)) s.km_median.why = "more than half censored: the Kaplan-Meier curve stays above 0.5";
    const stats::MedianLife m = stats::median_life(cs.y, cs.censored);
    s.method = m.method;
    s.N_L = exp_of(m.ln_median);
    if (m.fit.ok) {
      if (s.censored == 0)
        s.N_L_boot = exp_of(stats::bootstrap_mean_interval(cs.y, seed));
      else {
        const stats::Interval b = stats::bootstrap_interval(
            cs.y.size(),
            [&](const std::vector<std::size_t>& idx) {
              std::vector<double> yy;
              std::vector<bool> cc;
              for (std::size_t j : idx) yy.push_back(cs.y[j]), cc.push_back(cs.censored[j]);
              return censored_mu(yy, cc);
            },
            seed, 1000);
        s.N_L_boot.lo = std::exp(b.lo), s.N_L_boot.hi = std::exp(b.hi);
      }
      s.N_L_boot.value = s.N_L.value;  // the same estimator; the bootstrap gives its interval
      if (!std::isfinite(s.N_L_boot.lo))
        s.N_L_boot.why = "more than 10% of the resamples had no estimate (fewer than 2 liquefied)";
      const auto gof = stats::lognormal_gof(cs.y, cs.censored, seed ^ 0x9e3779b97f4a7c15ull);
      s.gof_p.value = gof.p_value;
      if (!std::isfinite(gof.p_value)) s.gof_p.why = "no finite log-normal fit for a goodness-of-fit test";
    } else {
      const std::string why = s.liquefied < 2 ? "fewer than 2 liquefied replicas: no log-normal estimate"
                                              : "no finite log-normal fit (the liquefied replicas are tied)";
      s.N_L_boot = Estimate::none(why);
      s.gof_p = Estimate::none(why);
      if (std::isnan(s.N_L.value))
        s.N_L.why = m.median_above_limit
                        ? "more than half the replicas reached the cycle limit: the sample median is above it"
                        : "half the replicas reached the cycle limit: the sample median is not observed";
    }
  }
  // Fabric and energies at fixed fractions of each liquefied (cyclic) replica's life.
  for (std::size_t f = 0; f < life_fields().size(); ++f)
    for (int j = 0; j < 5; ++j) {
      std::vector<double> v;
      for (const auto& r : rs)
        if (enters_N_L(r) && r.liquefied) v.push_back(at_peaks(r, kLifeFractions[j] * r.N_L, life_fields()[f]));
      s.life[f][j] = t_of(v, "liquefied cyclic replica");
    }
  return s;
}

bool is_csr_key(const std::string& key) {
  return key == "loading.amplitude" || key == "consolidation.sigma3";
}

std::string value_of(const Condition& c, const std::string& key) {
  for (const auto& [k, v] : c.values)
    if (k == key) return v;
  return {};
}

// A paired change of ln N_L over packings: the distinct (base id, level id) replica pairs,
// averaged per packing (a packing recurs in every condition), then a t-interval over packings.
struct Pairs {
  std::set<std::pair<std::string, std::string>> seen;
  std::map<long, std::vector<double>> by_packing;
  long identical = 0, censored = 0, both_censored = 0;
};

void add_pair(Pairs& p, long packing, const std::string& ia, const std::string& ib, const lab::ReplicaResult& ra,
              const lab::ReplicaResult& rb) {
  if (!enters_N_L(ra) || !enters_N_L(rb)) return;
  if (!p.seen.insert({ia, ib}).second) return;  // a pair of replicas counts once
  if (ia == ib) {
    ++p.identical;  // one replica under both levels: its difference is 0 by construction
    return;
  }
  if (ra.censored && rb.censored) {
    ++p.both_censored;  // N_L > limit under both levels: no information on the change
    return;
  }
  // One side censored enters at its limit: a bound on the change, counted beside it.
  p.by_packing[packing].push_back(std::log(rb.N_L) - std::log(ra.N_L));
  p.censored += (ra.censored || rb.censored) ? 1 : 0;
}

void finish_effect(EffectSummary& e, const Pairs& p) {
  std::vector<double> per_packing;
  for (const auto& [k, d] : p.by_packing) {
    double m = 0;
    for (double x : d) m += x;
    per_packing.push_back(m / double(d.size()));
    e.pairs += long(d.size());
  }
  e.packings = long(per_packing.size());
  e.identical = p.identical;
  e.censored_pairs = p.censored + p.both_censored;
  e.identifiable = e.pairs > 0 || p.identical == 0;
  if (!e.identifiable)
    e.change = Estimate::none("not identifiable: every pair is one replica (the factor changes no resolved input)");
  else if (per_packing.empty())
    e.change = Estimate::none(p.both_censored ? "every pair is censored under both levels (N_L > limit)"
                                              : "no pair of cyclic replicas");
  else
    e.change = from(stats::t_interval(per_packing));
}

}  // namespace

Estimate::Estimate() : value(kNaN), lo(kNaN), hi(kNaN) {}

Estimate Estimate::none(std::string why) {
  Estimate e;
  e.why = std::move(why);
  return e;
}

Estimate estimate_of(const stats::Interval& i) {
  Estimate e;
  e.value = i.estimate, e.lo = i.lo, e.hi = i.hi;
  return e;
}

bool enters_N_L(const lab::ReplicaResult& r) { return r.status == "ok" && !r.flow_first_load; }

const std::vector<std::string>& life_fields() {
  static const std::vector<std::string> f = {
      "ru", "eps_a", "p", "q", "Z", "Zm", "porosity", "porosity_spheres", "strong_chains", "weak_chains",
      "fabric_anisotropy", "fabric_ac", "force_fabric_anisotropy", "force_fabric_ac", "normal_force_an",
      "energy_strain", "energy_kinetic", "energy_slip", "energy_damping_dashpot", "energy_damping_local",
      "energy_boundary"};
  return f;
}

StudySummary summarize(const StudyPlan& plan, const std::vector<std::vector<lab::ReplicaResult>>& results,
                       const std::vector<std::vector<std::string>>& ids) {
  StudySummary out;
  for (const Condition& c : plan.conditions)
    out.conditions.push_back(summarize_condition(plan, c, results[c.index], ids[c.index]));

  // Resistance curves: cyclic conditions grouped by everything but the CSR.
  std::map<std::string, std::vector<long>> groups;
  for (const Condition& c : plan.conditions) {
    if (c.test != "cyclic" || c.waveform == "csv") continue;
    char key[256];
    std::snprintf(key, sizeof key, "waveform=%s q_s/sigma3=%.4g Dr=%.4g f=%.4g", c.waveform.c_str(),
                  c.static_ratio, c.Dr, c.frequency);
    std::string g = key;
    for (const auto& [k, v] : c.values)
      if (!is_csr_key(k) && k != "specimen.relative_density" && k != "loading.frequency") g += " " + k + "=" + v;
    groups[g].push_back(c.index);
  }
  for (const auto& [g, conds] : groups) {
    std::vector<double> csr, N;
    std::vector<bool> cens;
    std::vector<long> packing;
    std::set<double> levels;
    CurveSummary cs;
    cs.group = g;
    cs.conditions = conds;
    for (long c : conds) levels.insert(plan.conditions[c].csr);
    cs.levels = long(levels.size());
    if (cs.levels < 3) continue;  // a curve needs at least 3 CSR levels
    std::set<long> packings;
    for (long c : conds)
      for (std::size_t k = 0; k < results[c].size(); ++k) {
        const auto& r = results[c][k];
        if (r.status == "ok" && r.flow_first_load) ++cs.flow_first_load;
        if (!enters_N_L(r)) continue;
        csr.push_back(plan.conditions[c].csr);
        N.push_back(r.N_L);
        cens.push_back(r.censored);
        packing.push_back(long(k));
        packings.insert(long(k));
      }
    cs.replicas = long(N.size());
    cs.packings = long(packings.size());
    const stats::MixedCurve fit = stats::fit_mixed_resistance_curve(csr, N, cens, packing, 0.95, true);
    cs.fitted = fit.ok;
    if (fit.ok) {
      cs.a = from(fit.a), cs.b = from(fit.b), cs.crr15 = from(fit.crr15);
      cs.tau = fit.tau, cs.sigma = fit.sigma;
      cs.crr15_extrapolated = fit.crr15_extrapolated;
      cs.band_N = fit.band_N;
      for (const auto& x : fit.band) cs.band.push_back(from(x));
    } else {
      cs.why = "no curve: too few liquefied replicas for the censored mixed model, or N_L does not fall with CSR";
      cs.a = cs.b = cs.crr15 = Estimate::none(cs.why);
      cs.tau = cs.sigma = kNaN;
    }
    for (long c : conds) out.conditions[c].curve = long(out.curves.size());
    out.curves.push_back(cs);
  }

  // Main effects, paired by packing: each grid factor's level against its first level among
  // conditions equal in everything else; a sampled parameter's slope of ln N_L per unit.
  // Censored replicas enter at the limit here (the count of such pairs is reported beside).
  auto key_of = [&](const Condition& c, const std::string& except) {
    std::string k;
    for (const auto& [key, v] : c.values)
      if (key != except) k += key + "=" + v + ";";
    return k;
  };
  for (const auto& f : plan.study.factors) {
    for (std::size_t l = 1; l < f.levels.size(); ++l) {
      EffectSummary e;
      e.factor = f.key, e.level = f.levels[l], e.base = f.levels[0];
      Pairs p;
      for (const Condition& a : plan.conditions) {
        if (a.test != "cyclic" || value_of(a, f.key) != e.base) continue;
        for (const Condition& b : plan.conditions) {
          if (value_of(b, f.key) != e.level || key_of(a, f.key) != key_of(b, f.key)) continue;
          const std::size_t n = std::min(results[a.index].size(), results[b.index].size());
          for (std::size_t k = 0; k < n; ++k)
            add_pair(p, long(k), ids[a.index][k], ids[b.index][k], results[a.index][k], results[b.index][k]);
        }
      }
      finish_effect(e, p);
      out.effects.push_back(e);
    }
  }
  for (std::size_t j = 0; j < plan.study.parameters.size(); ++j) {
    EffectSummary e;
    e.factor = plan.study.parameters[j].key, e.level = "slope", e.base = "per unit";
    // Within-packing regression: both ln N_L and the parameter centred per packing index, on
    // distinct replicas.
    std::map<long, std::vector<std::pair<double, double>>> by_packing;
    std::set<std::string> seen;
    for (const Condition& c : plan.conditions) {
      if (c.test != "cyclic") continue;
      const double x = std::stod(c.values[plan.study.listed_keys.size() + plan.study.factors.size() + j].second);
      for (std::size_t k = 0; k < results[c.index].size(); ++k) {
        const auto& r = results[c.index][k];
        if (!enters_N_L(r) || !seen.insert(ids[c.index][k]).second) continue;
        by_packing[long(k)].emplace_back(x, std::log(r.N_L));
        e.censored_pairs += r.censored ? 1 : 0;
      }
    }
    double sxx = 0, sxy = 0, syy = 0;
    long n = 0, groups_used = 0;
    for (auto& [k, v] : by_packing) {
      if (v.size() < 2) continue;
      double mx = 0, my = 0;
      for (auto& [x, y] : v) mx += x, my += y;
      mx /= double(v.size()), my /= double(v.size());
      for (auto& [x, y] : v) sxx += (x - mx) * (x - mx), sxy += (x - mx) * (y - my), syy += (y - my) * (y - my);
      n += long(v.size());
      ++groups_used;
    }
    e.pairs = n;
    e.packings = groups_used;
    const long dof = n - groups_used - 1;
    if (sxx > 0 && dof > 0) {
      const double slope = sxy / sxx, resid = std::max(syy - slope * sxy, 0.0) / double(dof);
      const double h = stats::t_quantile(0.95, double(dof)) * std::sqrt(resid / sxx);
      e.change.value = slope, e.change.lo = slope - h, e.change.hi = slope + h;
    } else {
      e.change = Estimate::none("too few distinct replicas per packing for a within-packing slope");
    }
    out.effects.push_back(e);
  }
  return out;
}

}  // namespace liq::ensemble
