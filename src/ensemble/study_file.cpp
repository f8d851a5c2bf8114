#include "ensemble/study_file.hpp"

#include <cstdio>
#include <set>
#include <stdexcept>

#include "io/durable_file.hpp"
#include "io/hdf5_file.hpp"
#include "liq/version.hpp"

namespace liq::ensemble {
namespace {

void estimate_columns(const io::H5Group& g, const std::string& name, const std::vector<Estimate>& e,
                      const std::string& unit) {
  std::vector<double> v, lo, hi;
  for (const auto& x : e) v.push_back(x.value), lo.push_back(x.lo), hi.push_back(x.hi);
  g.write(name, v, unit);
  g.write(name + "_lo", lo, unit);
  g.write(name + "_hi", hi, unit);
}

void write_summary(const io::H5Group& root, const StudyPlan& plan, const StudySummary& s) {
  const io::H5Group g = root.create_group("summary");
  {
    const io::H5Group c = g.create_group("conditions");
    std::vector<long> n, liq, cens, failed, limit, curve;
    std::vector<std::string> method;
    std::vector<Estimate> NL, boot, km, pl, ru, pq, crr, b;
    std::vector<std::string> failures;
    for (const auto& x : s.conditions) {
      n.push_back(x.n), liq.push_back(x.liquefied), cens.push_back(x.censored), failed.push_back(x.failed);
      limit.push_back(x.limit), curve.push_back(x.curve), method.push_back(x.method);
      NL.push_back(x.N_L), boot.push_back(x.N_L_boot), km.push_back(x.km_median);
      pl.push_back(x.liquefied_fraction), ru.push_back(x.ru_peak), pq.push_back(x.peak_q);
      Estimate ce, be;
      if (x.curve >= 0 && s.curves[x.curve].fit.ok) {
        ce = estimate_of(s.curves[x.curve].fit.crr15);
        be = estimate_of(s.curves[x.curve].fit.b);
      }
      crr.push_back(ce), b.push_back(be);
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
    c.write("cycle_limit", limit, "cycles");
    c.write("curve", curve, "index into /summary/curves (-1: none)");
    c.write_strings("method", method);
    c.write_strings("failures", failures);
    estimate_columns(c, "N_L", NL, "cycles");
    estimate_columns(c, "N_L_boot", boot, "cycles");
    estimate_columns(c, "km_median", km, "cycles");
    estimate_columns(c, "liquefied_fraction", pl, "1");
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
      for (const auto& x : s.conditions)
        for (const auto& e : x.life[f]) v.push_back(e.value), lo.push_back(e.lo), hi.push_back(e.hi);
      std::string unit;
      for (const auto& sf : lab::state_fields())
        if (life_fields()[f] == sf.name) unit = sf.unit;
      const io::H5Group fg = l.create_group(life_fields()[f]);
      fg.write_matrix("mean", s.conditions.size(), 5, v, unit);
      fg.write_matrix("lo", s.conditions.size(), 5, lo, unit);
      fg.write_matrix("hi", s.conditions.size(), 5, hi, unit);
    }
  }
  {
    const io::H5Group c = g.create_group("curves");
    std::vector<std::string> group, members;
    std::vector<long> levels, replicas, extrapolated, ok;
    std::vector<Estimate> a, b, crr;
    std::vector<double> sigma;
    for (const auto& x : s.curves) {
      group.push_back(x.group);
      std::string m;
      for (long i : x.conditions) {
        if (!m.empty()) m += ' ';
        m += std::to_string(i);
      }
      members.push_back(m);
      levels.push_back(x.fit.levels), replicas.push_back(x.replicas), ok.push_back(x.fit.ok);
      extrapolated.push_back(x.fit.crr15_extrapolated);
      Estimate ea, eb, ec;
      if (x.fit.ok) ea = estimate_of(x.fit.a), eb = estimate_of(x.fit.b), ec = estimate_of(x.fit.crr15);
      a.push_back(ea), b.push_back(eb), crr.push_back(ec), sigma.push_back(x.fit.sigma);
    }
    c.write_strings("group", group);
    c.write_strings("conditions", members);
    c.write("levels", levels, "count");
    c.write("replicas", replicas, "count");
    c.write("fitted", ok, "0/1");
    c.write("CRR15_extrapolated", extrapolated, "0/1");
    estimate_columns(c, "a", a, "1 (CSR)");
    estimate_columns(c, "b", b, "1");
    estimate_columns(c, "CRR15", crr, "1 (CSR)");
    c.write("sigma_lnN", sigma, "1");
  }
  {
    const io::H5Group e = g.create_group("effects");
    std::vector<std::string> factor, level, base;
    std::vector<long> pairs, cens;
    std::vector<Estimate> ch;
    for (const auto& x : s.effects) {
      factor.push_back(x.factor), level.push_back(x.level), base.push_back(x.base);
      pairs.push_back(x.pairs), cens.push_back(x.censored_pairs), ch.push_back(x.change);
    }
    e.write_strings("factor", factor);
    e.write_strings("level", level);
    e.write_strings("base", base);
    e.write("pairs", pairs, "count");
    e.write("censored_pairs", cens, "count");
    estimate_columns(e, "change_lnN", ch, "1 (ln N_L; slope: per unit of the parameter)");
  }
  (void)plan;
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
      std::vector<long> cond, pack, liq, cens;
      std::vector<std::string> id, seed, status, reason, digest;
      std::vector<double> NL, ru;
      for (std::size_t c = 0; c < in_use.size(); ++c)
        for (std::size_t k = 0; k < in_use[c].size(); ++k) {
          const ReplicaTask& task = plan.tasks[in_use[c][k]];
          const lab::ReplicaResult& r = results[c][k];
          cond.push_back(task.condition), pack.push_back(task.packing), id.push_back(task.id);
          seed.push_back(std::to_string(task.seed));
          status.push_back(r.status), reason.push_back(r.reason), digest.push_back(r.packing_digest);
          liq.push_back(r.liquefied), cens.push_back(r.censored), NL.push_back(r.N_L), ru.push_back(r.ru_peak);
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
    write_summary(root, plan, summary);
    file.flush();
  }
  io::commit_file(tmp, path);
}

}  // namespace liq::ensemble
