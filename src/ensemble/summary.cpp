#include "ensemble/summary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>

#include "stats/bootstrap.hpp"
#include "stats/censored_normal.hpp"
#include "stats/hash.hpp"
#include "stats/intervals.hpp"
#include "stats/kaplan_meier.hpp"

namespace liq::ensemble {
namespace {
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

Estimate from(const stats::Interval& i) { return estimate_of(i); }
Estimate exp_of(const Estimate& l) {
  Estimate e;
  e.value = std::exp(l.value), e.lo = std::exp(l.lo), e.hi = std::exp(l.hi);
  return e;
}

// Mean of ln N_L with censoring: the censored log-normal MLE's mu (NaN if it has none).
double censored_mu(const std::vector<double>& y, const std::vector<bool>& c, double* se = nullptr) {
  const auto f = stats::fit_censored_normal(std::vector<std::vector<double>>(y.size(), {1.0}), y, c);
  if (!f.ok) return kNaN;
  if (se) *se = std::sqrt(f.cov[0][0]);
  return f.beta[0];
}

// Percentile bootstrap of the censored MLE's mu, resampling replicas (1000 refits).
Estimate bootstrap_censored(const std::vector<double>& y, const std::vector<bool>& c, std::uint64_t seed) {
  const stats::Interval i = stats::bootstrap_interval(
      y.size(),
      [&](const std::vector<std::size_t>& idx) {
        std::vector<double> yy;
        std::vector<bool> cc;
        for (std::size_t j : idx) yy.push_back(y[j]), cc.push_back(c[j]);
        return censored_mu(yy, cc);
      },
      seed, 1000);
  Estimate e;
  e.lo = std::exp(i.lo), e.hi = std::exp(i.hi);
  return e;
}

double field_value(const lab::StateRecord& r, const std::string& name) {
  for (const auto& f : lab::state_fields())
    if (name == f.name) return r.*f.member;
  return kNaN;
}

// A record field at `cycle`, linear in cycle between the interval records.
double at_cycle(const std::vector<lab::StateRecord>& s, double cycle, const std::string& name) {
  if (s.empty()) return kNaN;
  if (cycle <= s.front().cycle) return field_value(s.front(), name);
  for (std::size_t k = 1; k < s.size(); ++k)
    if (s[k].cycle >= cycle) {
      const double w = (cycle - s[k - 1].cycle) / std::max(s[k].cycle - s[k - 1].cycle, 1e-300);
      return (1 - w) * field_value(s[k - 1], name) + w * field_value(s[k], name);
    }
  return field_value(s.back(), name);
}

ConditionSummary summarize_condition(const StudyPlan& plan, const Condition& cond,
                                     const std::vector<lab::ReplicaResult>& rs,
                                     const std::vector<std::string>& ids) {
  ConditionSummary s;
  s.limit = cond.cycle_limit;
  s.n = long(rs.size());
  std::vector<double> y, times, ru, peak_q;
  std::vector<bool> cens, event;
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
    s.liquefied += r.liquefied ? 1 : 0;
    s.censored += r.censored ? 1 : 0;
    y.push_back(std::log(r.N_L));
    cens.push_back(r.censored);
    times.push_back(r.N_L);
    event.push_back(!r.censored);
  }
  s.ru_peak = from(stats::t_interval(ru));
  s.life.assign(life_fields().size(), std::vector<Estimate>(5));
  if (cond.test != "cyclic") {
    s.method = "monotonic";
    s.peak_q = from(stats::t_interval(peak_q));
    return s;
  }
  const long ok = s.liquefied + s.censored;
  s.liquefied_fraction = from(stats::wilson_interval(s.liquefied, ok));
  const std::uint64_t seed = stats::hash64("summary " + std::to_string(plan.study.seed) + " condition " +
                                           std::to_string(cond.index));
  const double z = stats::z_quantile(0.95);
  if (ok == 0) {
    s.method = "no_data";
  } else if (s.censored == 0) {
    s.method = "t";
    s.N_L = exp_of(from(stats::t_interval(y)));
    if (y.size() >= 2) s.N_L_boot = exp_of(from(stats::bootstrap_mean_interval(y, seed)));
  } else {
    const auto km = stats::kaplan_meier(times, event);
    s.km_median.value = km.median, s.km_median.lo = km.median_lo, s.km_median.hi = km.median_hi;
    double se = 0;
    const double mu = censored_mu(y, cens, &se);
    if (std::isfinite(mu)) {
      s.method = "censored_mle";
      s.N_L.value = std::exp(mu), s.N_L.lo = std::exp(mu - z * se), s.N_L.hi = std::exp(mu + z * se);
      s.N_L_boot = bootstrap_censored(y, cens, seed);
    } else if (std::isfinite(km.median)) {
      s.method = "kaplan_meier";
      s.N_L = s.km_median;
    } else {
      s.method = "above_limit";  // the median lies beyond the cycle limit: "N_L > limit"
      s.N_L.lo = double(s.limit);
    }
  }
  // Fabric and energies at fixed fractions of each liquefied replica's life.
  for (std::size_t f = 0; f < life_fields().size(); ++f)
    for (int j = 0; j < 5; ++j) {
      std::vector<double> v;
      for (const auto& r : rs)
        if (r.status == "ok" && r.liquefied) v.push_back(at_cycle(r.series, kLifeFractions[j] * r.N_L, life_fields()[f]));
      s.life[f][j] = from(stats::t_interval(v));
    }
  return s;
}

bool is_csr_key(const std::string& key) {
  return key == "loading.amplitude" || key == "consolidation.sigma3";
}

}  // namespace

Estimate::Estimate() : value(kNaN), lo(kNaN), hi(kNaN) {}

Estimate estimate_of(const stats::Interval& i) {
  Estimate e;
  e.value = i.estimate, e.lo = i.lo, e.hi = i.hi;
  return e;
}

const std::vector<std::string>& life_fields() {
  static const std::vector<std::string> f = {
      "ru", "eps_a", "p", "q", "Z", "Zm", "porosity", "porosity_spheres", "strong", "weak",
      "fabric_anisotropy", "fabric_ac", "force_anisotropy", "force_ac", "e_strain", "e_kinetic", "e_slip",
      "e_damping_dashpot", "e_damping_local", "e_boundary"};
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
    for (long c : conds)
      for (const auto& r : results[c])
        if (r.status == "ok") {
          csr.push_back(plan.conditions[c].csr);
          N.push_back(r.N_L);
          cens.push_back(r.censored);
        }
    CurveSummary cs;
    cs.group = g;
    cs.conditions = conds;
    cs.replicas = long(N.size());
    cs.fit = stats::fit_resistance_curve(csr, N, cens);
    if (cs.fit.levels < 3) continue;  // a curve needs at least 3 CSR levels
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
      std::vector<double> d;
      for (const Condition& a : plan.conditions) {
        if (a.test != "cyclic") continue;
        auto va = std::find_if(a.values.begin(), a.values.end(), [&](auto& p) { return p.first == f.key; });
        if (va == a.values.end() || va->second != e.base) continue;
        for (const Condition& b : plan.conditions) {
          auto vb = std::find_if(b.values.begin(), b.values.end(), [&](auto& p) { return p.first == f.key; });
          if (vb == b.values.end() || vb->second != e.level || key_of(a, f.key) != key_of(b, f.key)) continue;
          const std::size_t n = std::min(results[a.index].size(), results[b.index].size());
          for (std::size_t k = 0; k < n; ++k) {
            const auto &ra = results[a.index][k], &rb = results[b.index][k];
            if (ra.status != "ok" || rb.status != "ok") continue;
            d.push_back(std::log(rb.N_L) - std::log(ra.N_L));
            e.censored_pairs += (ra.censored || rb.censored) ? 1 : 0;
          }
        }
      }
      e.pairs = long(d.size());
      if (!d.empty()) e.change = from(stats::t_interval(d));
      out.effects.push_back(e);
    }
  }
  for (std::size_t j = 0; j < plan.study.parameters.size(); ++j) {
    EffectSummary e;
    e.factor = plan.study.parameters[j].key, e.level = "slope", e.base = "per unit";
    // Within-packing regression: both ln N_L and the parameter centred per packing index.
    std::map<long, std::vector<std::pair<double, double>>> by_packing;
    for (const Condition& c : plan.conditions) {
      if (c.test != "cyclic") continue;
      const double x = std::stod(c.values[plan.study.listed_keys.size() + plan.study.factors.size() + j].second);
      for (std::size_t k = 0; k < results[c.index].size(); ++k) {
        const auto& r = results[c.index][k];
        if (r.status != "ok") continue;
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
    const long dof = n - groups_used - 1;
    if (sxx > 0 && dof > 0) {
      const double slope = sxy / sxx, resid = std::max(syy - slope * sxy, 0.0) / double(dof);
      const double h = stats::t_quantile(0.95, double(dof)) * std::sqrt(resid / sxx);
      e.change.value = slope, e.change.lo = slope - h, e.change.hi = slope + h;
    }
    out.effects.push_back(e);
  }
  return out;
}

}  // namespace liq::ensemble
