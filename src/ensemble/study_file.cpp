#include "ensemble/study_file.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <set>
#include <stdexcept>

#include "io/durable_file.hpp"
#include "io/hdf5_file.hpp"
#include "liq/version.hpp"
#include "stats/mixed_resistance_curve.hpp"

namespace liq::ensemble {
namespace {

// The nan_reason attribute of a column: each reason once, with the rows it explains. Written
// only when every NaN of the column has a reason, so a NaN nobody explained stays visible as
// a column without the attribute (the study-file test fails on it).
void nan_reasons(const io::H5Group& g, const std::string& name, const std::vector<double>& v,
                 const std::vector<std::string>& why, const std::string& row_name = "row") {
  std::vector<std::pair<std::string, std::string>> reasons;  // reason -> rows, in first-seen order
  for (std::size_t k = 0; k < v.size(); ++k) {
    if (!std::isnan(v[k])) continue;
    if (why[k].empty()) return;
    auto it = std::find_if(reasons.begin(), reasons.end(), [&](auto& r) { return r.first == why[k]; });
    if (it == reasons.end()) it = reasons.insert(reasons.end(), {why[k], ""});
    it->second += (it->second.empty() ? "" : ", ") + std::to_string(k);
  }
  std::string text;
  for (const auto& [r, rows] : reasons) text += (text.empty() ? "" : "; ") + r + " (" + row_name + "s " + rows + ")";
  if (!text.empty()) g.dataset_attr(name, "nan_reason", text);
}

void estimate_columns(const io::H5Group& g, const std::string& name, const std::vector<Estimate>& e,
                      const std::string& unit, const std::string& row_name = "condition") {
  std::vector<double> v, lo, hi;
  std::vector<std::string> why;
  for (const auto& x : e) v.push_back(x.value), lo.push_back(x.lo), hi.push_back(x.hi), why.push_back(x.why);
  g.write(name, v, unit);
  g.write(name + "_lo", lo, unit);
  g.write(name + "_hi", hi, unit);
  nan_reasons(g, name, v, why, row_name);
  nan_reasons(g, name + "_lo", lo, why, row_name);
  nan_reasons(g, name + "_hi", hi, why, row_name);
}

void write_summary(const io::H5Group& root, const StudySummary& s) {
  const io::H5Group g = root.create_group("summary");
  {
    const io::H5Group c = g.create_group("conditions");
    std::vector<long> n, liq, cens, failed, flow, limit, curve;
    std::vector<std::string> method;
    std::vector<Estimate> NL, boot, km, gof, pl, pf, ru, pq, crr, b;
    std::vector<std::string> failures;
    for (const auto& x : s.conditions) {
      n.push_back(x.n), liq.push_back(x.liquefied), cens.push_back(x.censored), failed.push_back(x.failed);
      flow.push_back(x.flow_first_load);
      limit.push_back(x.limit), curve.push_back(x.curve), method.push_back(x.method);
      NL.push_back(x.N_L), boot.push_back(x.N_L_boot), km.push_back(x.km_median), gof.push_back(x.gof_p);
      pl.push_back(x.liquefied_fraction), pf.push_back(x.flow_fraction), ru.push_back(x.ru_peak);
      pq.push_back(x.peak_q);
      if (x.curve >= 0) {
        crr.push_back(s.curves[x.curve].crr15), b.push_back(s.curves[x.curve].b);
      } else {
        const Estimate none = Estimate::none(x.method == "monotonic"
                                                 ? "monotonic test: no resistance curve"
                                                 : "no resistance curve: its group has fewer than 3 CSR levels");
        crr.push_back(none), b.push_back(none);
      }
      std::string all;
      for (const auto& r : x.failures) {
        if (!all.empty()) all += '\n';
        all += r;
      }
      failures.push_back(all);
    }
    c.write("n", n, "count");
    c.write("liquefied", liq, "count");
    c.write("censored", cens, "count");
    c.write("failed", failed, "count");
    c.write("flow_first_load", flow, "count");
    c.write("cycle_limit", limit, "cycles");
    c.write("curve", curve, "index into /summary/curves (-1: none)");
    c.write_strings("method", method);
    c.write_strings("failures", failures);
    estimate_columns(c, "N_L", NL, "cycles");
    estimate_columns(c, "N_L_boot", boot, "cycles");
    estimate_columns(c, "km_median", km, "cycles");
    std::vector<double> p;
    std::vector<std::string> pw;
    for (const auto& x : gof) p.push_back(x.value), pw.push_back(x.why);
    c.write("lognormal_gof_p", p, "1 (p-value)");
    nan_reasons(c, "lognormal_gof_p", p, pw, "condition");
    estimate_columns(c, "liquefied_fraction", pl, "1");
    estimate_columns(c, "flow_fraction", pf, "1");
    estimate_columns(c, "ru_peak", ru, "1");
    estimate_columns(c, "peak_q", pq, "Pa");
    estimate_columns(c, "CRR15", crr, "1 (CSR)");
    estimate_columns(c, "b", b, "1");
  }
  {
    const io::H5Group l = g.create_group("life");
    l.write("fractions", std::vector<double>(std::begin(kLifeFractions), std::end(kLifeFractions)), "1 (N/N_L)");
    for (std::size_t f = 0; f < life_fields().size(); ++f) {
      std::vector<double> v, lo, hi;
      std::vector<std::string> why;
      for (const auto& x : s.conditions)
        for (const auto& e : x.life[f]) v.push_back(e.value), lo.push_back(e.lo), hi.push_back(e.hi), why.push_back(e.why);
      std::string unit;
      for (const auto& sf : lab::state_fields())
        if (life_fields()[f] == sf.name) unit = sf.unit;
      if (unit.empty()) throw std::logic_error("life field " + life_fields()[f] + " is not a record field");
      const io::H5Group fg = l.create_group(life_fields()[f]);
      fg.write_matrix("mean", s.conditions.size(), 5, v, unit);
      fg.write_matrix("lo", s.conditions.size(), 5, lo, unit);
      fg.write_matrix("hi", s.conditions.size(), 5, hi, unit);
      // Row-major: element k is condition k / 5, fraction k % 5.
      nan_reasons(fg, "mean", v, why, "element");
      nan_reasons(fg, "lo", lo, why, "element");
      nan_reasons(fg, "hi", hi, why, "element");
    }
  }
  {
    const io::H5Group c = g.create_group("curves");
    std::vector<std::string> group, members;
    std::vector<long> levels, replicas, packings, flow, extrapolated, ok;
    std::vector<Estimate> a, b, crr;
    std::vector<double> sigma, tau;
    std::vector<std::string> why;
    for (const auto& x : s.curves) {
      group.push_back(x.group);
      std::string m;
      for (long i : x.conditions) {
        if (!m.empty()) m += ' ';
        m += std::to_string(i);
      }
      members.push_back(m);
      levels.push_back(x.levels), replicas.push_back(x.replicas), packings.push_back(x.packings);
      flow.push_back(x.flow_first_load), ok.push_back(x.fitted), extrapolated.push_back(x.crr15_extrapolated);
      a.push_back(x.a), b.push_back(x.b), crr.push_back(x.crr15);
      sigma.push_back(x.sigma), tau.push_back(x.tau), why.push_back(x.why);
    }
    c.write_strings("group", group);
    c.write_strings("conditions", members);
    c.write("levels", levels, "count");
    c.write("replicas", replicas, "count");
    c.write("packings", packings, "count");
    c.write("flow_first_load", flow, "count (kept out of the fit)");
    c.write("fitted", ok, "0/1");
    c.write("CRR15_extrapolated", extrapolated, "0/1");
    estimate_columns(c, "a", a, "1 (CSR)", "curve");
    estimate_columns(c, "b", b, "1", "curve");
    estimate_columns(c, "CRR15", crr, "1 (CSR)", "curve");
    c.write("sigma_lnN", sigma, "1 (ln N_L, within a packing)");
    nan_reasons(c, "sigma_lnN", sigma, why, "curve");
    c.write("tau_packing", tau, "1 (ln N_L, between packings)");
    nan_reasons(c, "tau_packing", tau, why, "curve");
    // The band: curves x kBandPoints matrices (row-major), NaN for a curve not fitted.
    const io::H5Group band = c.create_group("band");
    const std::size_t K = stats::kBandPoints;
    const double nan = std::numeric_limits<double>::quiet_NaN();
    std::vector<double> bn, bv, blo, bhi;
    std::vector<std::string> bwhy;
    for (const auto& x : s.curves)
      for (std::size_t k = 0; k < K; ++k) {
        const bool have = k < x.band.size();
        bn.push_back(have ? x.band_N[k] : nan);
        bv.push_back(have ? x.band[k].value : nan);
        blo.push_back(have ? x.band[k].lo : nan);
        bhi.push_back(have ? x.band[k].hi : nan);
        bwhy.push_back(have ? std::string() : x.why);
      }
    auto column = [&](const char* name, const std::vector<double>& v, const char* unit) {
      band.write_matrix(name, s.curves.size(), K, v, unit);
      nan_reasons(band, name, v, bwhy, "element");
    };
    column("N", bn, "cycles");
    column("CSR", bv, "1 (CSR)");
    column("CSR_lo", blo, "1 (CSR)");
    column("CSR_hi", bhi, "1 (CSR)");
  }
  {
    const io::H5Group e = g.create_group("effects");
    std::vector<std::string> factor, level, base;
    std::vector<long> pairs, cens, packings, identical, identifiable;
    std::vector<Estimate> ch;
    for (const auto& x : s.effects) {
      factor.push_back(x.factor), level.push_back(x.level), base.push_back(x.base);
      pairs.push_back(x.pairs), cens.push_back(x.censored_pairs), ch.push_back(x.change);
      packings.push_back(x.packings), identical.push_back(x.identical), identifiable.push_back(x.identifiable);
    }
    e.write_strings("factor", factor);
    e.write_strings("level", level);
    e.write_strings("base", base);
    e.write("pairs", pairs, "count (distinct replica pairs)");
    e.write("packings", packings, "count");
    e.write("identical_pairs", identical, "count (one replica under both levels)");
    e.write("identifiable", identifiable, "0/1");
    e.write("censored_pairs", cens, "count");
    estimate_columns(e, "change_lnN", ch, "1 (ln N_L; slope: per unit of the parameter)", "effect");
  }
}

void write_conditions(const io::H5Group& root, const StudyPlan& plan) {
  const io::H5Group c = root.create_group("conditions");
  std::vector<long> index, limit;
  std::vector<double> csr, ratio, Dr, f, s3, amp;
  std::vector<std::string> test, wave;
  for (const auto& x : plan.conditions) {
    index.push_back(x.index), limit.push_back(x.cycle_limit);
    csr.push_back(x.csr), ratio.push_back(x.static_ratio), Dr.push_back(x.Dr), f.push_back(x.frequency);
    s3.push_back(x.sigma3), amp.push_back(x.amplitude), test.push_back(x.test), wave.push_back(x.waveform);
  }
  c.write("index", index, "index");
  c.write("cycle_limit", limit, "cycles");
  c.write("CSR", csr, "1 (sigma_d / 2 sigma'_3c)");
  c.write("static_ratio", ratio, "1 (q_s / sigma'_3c)");
  c.write("Dr", Dr, "1");
  c.write("frequency", f, "Hz");
  c.write("sigma3", s3, "Pa");
  c.write("amplitude", amp, "Pa");
  c.write_strings("test", test);
  c.write_strings("waveform", wave);
  // Each factor's and sampled parameter's value per condition, as written in the study.
  const io::H5Group v = c.create_group("values");
  if (!plan.conditions.empty())
    for (std::size_t j = 0; j < plan.conditions[0].values.size(); ++j) {
      std::vector<std::string> col;
      for (const auto& x : plan.conditions) col.push_back(x.values[j].second);
      v.write_strings(plan.conditions[0].values[j].first, col);
    }
}

}  // namespace

void write_study_file(const std::string& path, const StudyPlan& plan, const ReplicaStore& store,
                      const std::vector<std::vector<long>>& in_use,
                      const std::vector<std::vector<lab::ReplicaResult>>& results, const StudySummary& summary,
                      const EnsembleReport& report, int ranks) {
  const std::string tmp = path + ".partial";
  {
    const io::H5File file = io::H5File::create(tmp);
    const io::H5Group root = file.root();
    root.write_text("study", plan.study.source_yaml);
    root.attr("liq_version", std::string(kVersion));
    root.attr("name", plan.study.name);
    root.attr("seed", plan.study.seed);
    root.attr("base", plan.study.base);
    root.attr("replica_store", store.dir());
    {
      const io::H5Group r = root.create_group("run");  // differs between runs; the rest does not
      r.attr("ranks", long(ranks));
      r.attr("replicas_needed", report.needed);
      r.attr("replicas_distinct", report.distinct);
      r.attr("replicas_reused", report.reused);
      r.attr("replicas_computed", report.computed);
      r.attr("wall_seconds", report.wall_seconds);
    }
    write_conditions(root, plan);
    {
      const io::H5Group t = root.create_group("replica_table");
      std::vector<long> cond, pack, liq, cens, flow;
      std::vector<std::string> id, seed, status, reason, digest;
      std::vector<double> NL, ru;
      for (std::size_t c = 0; c < in_use.size(); ++c)
        for (std::size_t k = 0; k < in_use[c].size(); ++k) {
          const ReplicaTask& task = plan.tasks[in_use[c][k]];
          const lab::ReplicaResult& r = results[c][k];
          cond.push_back(task.condition), pack.push_back(task.packing), id.push_back(task.id);
          seed.push_back(std::to_string(task.seed));
          status.push_back(r.status), reason.push_back(r.reason), digest.push_back(r.packing_digest);
          liq.push_back(r.liquefied), cens.push_back(r.censored), flow.push_back(r.flow_first_load);
          NL.push_back(r.N_L), ru.push_back(r.ru_peak);
        }
      t.write("condition", cond, "index into /conditions");
      t.write("packing", pack, "index");
      t.write_strings("id", id);
      t.write_strings("seed", seed);
      t.write_strings("status", status);
      t.write_strings("reason", reason);
      t.write_strings("packing_digest", digest);
      t.write("liquefied", liq, "0/1");
      t.write("censored", cens, "0/1");
      t.write("flow_first_load", flow, "0/1 (liquefied before the first load reversal)");
      t.write("N_L", NL, "cycles (the limit when censored)");
      t.write("ru_peak", ru, "1");
    }
    {
      const io::H5Group reps = root.create_group("replicas");
      std::set<std::string> copied;
      for (const auto& c : in_use)
        for (long ti : c) {
          const std::string& id = plan.tasks[ti].id;
          if (!store.has(id) || !copied.insert(id).second) continue;
          const io::H5File src = io::H5File::open_read(store.path(id));
          reps.copy_from(src.root(), ".", id);
        }
    }
    write_summary(root, summary);
    file.flush();
  }
  io::commit_file(tmp, path);
}

}  // namespace liq::ensemble
