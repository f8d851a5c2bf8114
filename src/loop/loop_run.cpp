#include "loop/loop_run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <map>
#include <random>

#include <gsl/gsl_cdf.h>

#include "ensemble/plan.hpp"
#include "ensemble/replica_store.hpp"
#include "ensemble/scheduler.hpp"
#include "ensemble/study_run.hpp"
#include "io/config_reader.hpp"
#include "io/durable_file.hpp"
#include "io/hdf5_file.hpp"
#include "io/measured_spec.hpp"
#include "io/study_spec.hpp"
#include "liq/version.hpp"
#include "loop/candidates.hpp"
#include "loop/residuals.hpp"

namespace liq::loop {
namespace {
namespace fs = std::filesystem;

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

std::string stem(const std::string& output) {
  fs::path p(output);
  if (p.extension() == ".h5") p.replace_extension();
  return p.string();
}

std::string num(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.9g", x);
  return b;
}

struct Stopped {
  std::string cause;
};
struct Failed {
  std::string why;
};

// The measured conditions, as replica keys, in the data set's order.
struct Selected {
  std::vector<LoopCondition> conditions;
  std::vector<std::vector<std::pair<std::string, std::string>>> values;
};

Selected select_conditions(const io::MeasuredSet& set, const LoopRequest& r) {
  Selected s;
  const double default_sigma = std::isnan(set.sigma_lnN.value) ? 0.3 : set.sigma_lnN.value;
  const std::string default_source = std::isnan(set.sigma_lnN.value) ? "default 0.3" : "data set sigma_lnN";
  for (const auto& t : set.tests) {
    if (!r.tests.empty() && std::find(r.tests.begin(), r.tests.end(), t.id) == r.tests.end()) continue;
    if (t.test != "cyclic" || !t.outcomes.count("N_L")) continue;
    const bool lab_like = t.source == "lab" || t.source == "synthetic";
    if (r.tests.empty() && (r.source == "lab" ? !lab_like : t.source != r.source)) continue;
    const io::Quantity& N = t.outcomes.at("N_L");
    LoopCondition c;
    c.id = t.id;
    c.N_measured = N.central();
    if (!std::isnan(r.lab_sigma)) {
      c.sigma_ln = r.lab_sigma, c.sigma_source = "--lab-sigma";
    } else if (!std::isnan(N.sigma_ln)) {
      c.sigma_ln = N.sigma_ln, c.sigma_source = "outcome sigma_ln";
    } else if (!std::isnan(N.sd)) {
      c.sigma_ln = N.sd / c.N_measured, c.sigma_source = "outcome sd / value";
    } else {
      c.sigma_ln = default_sigma, c.sigma_source = default_source;
    }
    std::vector<std::pair<std::string, std::string>> v;
    const auto& n = t.conditions.numbers;
    auto put = [&](const char* measured_key, const char* replica_key) {
      if (n.count(measured_key)) v.emplace_back(replica_key, num(n.at(measured_key).central()));
    };
    put("sigma3c", "consolidation.sigma3");
    put("q_s", "static_shear.q");
    put("sigma_d", "loading.amplitude");
    put("f", "loading.frequency");
    put("Dr", "specimen.relative_density");
    if (t.conditions.words.count("waveform")) v.emplace_back("loading.waveform", t.conditions.words.at("waveform"));
    s.conditions.push_back(c);
    s.values.push_back(v);
  }
  for (const auto& id : r.tests)
    if (std::none_of(s.conditions.begin(), s.conditions.end(), [&](const auto& c) { return c.id == id; }))
      throw io::ConfigError(r.measured + ": --test " + id + " is not a cyclic test with an N_L in this data set");
  if (s.conditions.empty()) throw io::ConfigError(r.measured + ": no cyclic test with an N_L of source " + r.source);
  return s;
}

// The study with the data set's conditions listed (and the fixed keys, and a candidate's).
class Runner {
 public:
  Runner(const LoopRequest& r, const Selected& sel, MPI_Comm comm) : r_(r), sel_(sel), comm_(comm) {
    MPI_Comm_rank(comm, &rank_);
    study_ = io::read_study_spec(r.study);
    if (r.packings > 0) study_.packings = r.packings;
    if (!study_.factors.empty() || !study_.listed.empty() || !study_.parameters.empty())
      throw io::ConfigError(r.study + ": a loop study gives the base, the specimen and the packings; the measured data "
                            "set gives the conditions: remove its factors, conditions and sampling");
    if (study_.precision.enabled)
      throw io::ConfigError(r.study + ": key 'precision': the loop runs the same packings at every condition and "
                            "magnitude (common random numbers); remove the precision target");
    for (const auto& v : sel.values) {
      study_.listed.push_back(v);
      for (const auto& [k, _] : v)
        if (std::find(study_.listed_keys.begin(), study_.listed_keys.end(), k) == study_.listed_keys.end())
          study_.listed_keys.push_back(k);
    }
    study_.listed_where = r.measured;
    for (const auto& f : r.fixed) study_.common.push_back(f);
    base_ = plan({});
    if (base_.tasks.front().spec.loading.test != "cyclic")
      throw io::ConfigError(r.study + ": key 'base': the loop compares cycles to liquefaction, so its base is a cyclic "
                            "test, not '" + base_.tasks.front().spec.loading.test + "'");
  }

  const ensemble::StudyPlan& base() const { return base_; }

  ensemble::StudyPlan plan(const std::vector<std::string>& extra) const {
    io::StudySpec s = study_;
    for (const auto& o : extra) s.common.push_back(o);
    ensemble::StudyPlan p = ensemble::make_plan(s);
    if (p.conditions.size() != sel_.conditions.size())
      throw io::ConfigError(r_.study + ": the plan has " + std::to_string(p.conditions.size()) + " conditions for " +
                            std::to_string(sel_.conditions.size()) + " measured tests");
    return p;
  }

  // The ensemble with `extra` keys; on rank 0 each condition's estimate (empty elsewhere).
  std::vector<ConditionEstimate> run(const std::string& label, const std::vector<std::string>& extra) {
    const ensemble::StudyPlan p = plan(extra);
    ensemble::StudyRunOptions o;
    o.output = stem(r_.output) + ".runs/" + label + ".h5";
    o.store = r_.store.empty() ? ensemble::store_dir_for(r_.output) : r_.store;
    o.resume = true;  // the store is this loop's (checked once, at the start)
    o.settings.quiet = true;
    o.settings.watchdog_seconds = r_.watchdog;
    if (rank_ == 0) fs::create_directories(stem(r_.output) + ".runs");
    if (rank_ == 0 && !r_.quiet) std::printf("running %s (%zu replicas)\n", label.c_str(), p.tasks.size()), std::fflush(stdout);
    const ensemble::StudyRun run = ensemble::run_study(p, o, comm_);
    if (run.ended == ensemble::StudyRun::Ended::stopped) throw Stopped{run.report.stopped_by};
    if (run.ended != ensemble::StudyRun::Ended::finished) throw Failed{label + ": " + run.message};
    std::vector<ConditionEstimate> out;
    if (rank_ == 0)
      for (const auto& c : run.results) out.push_back(estimate_condition(c));
    return out;
  }

 private:
  const LoopRequest& r_;
  const Selected& sel_;
  MPI_Comm comm_;
  int rank_ = 0;
  io::StudySpec study_;
  ensemble::StudyPlan base_;
};

struct CandidateRun {
  Candidate candidate;
  std::vector<std::string> skipped;  // magnitudes left out, with why
  Signature signature;
};

std::vector<Descriptor> descriptors_of(const std::vector<LoopCondition>& c, const std::vector<long>& used) {
  const long n = long(used.size());
  Descriptor f{"ln_f", Eigen::VectorXd(n)}, csr{"CSR", Eigen::VectorXd(n)}, qs{"static_ratio", Eigen::VectorXd(n)},
      dr{"Dr", Eigen::VectorXd(n)}, w{"waveform", Eigen::VectorXd(n)};
  for (long i = 0; i < n; ++i) {
    const auto& k = c[std::size_t(used[i])];
    f.x(i) = k.ln_f, csr.x(i) = k.csr, qs.x(i) = k.static_ratio, dr.x(i) = k.Dr, w.x(i) = k.waveform;
  }
  return {f, csr, qs, dr, w};
}

Residuals residuals_of(const std::vector<LoopCondition>& conds, const std::vector<ConditionEstimate>& e,
                       const std::vector<long>& used, const LoopRequest& r, double lab_sigma_override = kNaN) {
  const long n = long(used.size());
  Residuals R{Eigen::VectorXd(n), Eigen::MatrixXd(n, n)};
  std::vector<ConditionEstimate> sub;
  for (long i = 0; i < n; ++i) {
    const auto& c = conds[std::size_t(used[i])];
    const auto& est = e[std::size_t(used[i])];
    R.r(i) = est.ln_N + r.offset - std::log(c.N_measured);
    sub.push_back(est);
  }
  R.V = estimate_covariance(sub);
  R.V.array() += r.offset_sd * r.offset_sd;
  for (long i = 0; i < n; ++i) {
    // The sensitivity run replaces the default scatter only: a sigma the data give stays.
    const auto& c = conds[std::size_t(used[i])];
    const bool defaulted = c.sigma_source == "default 0.3" || c.sigma_source == "data set sigma_lnN";
    const double s = std::isnan(lab_sigma_override) || !defaulted ? c.sigma_ln : lab_sigma_override;
    R.V(i, i) += s * s;
  }
  return R;
}

Residuals subset(const Residuals& R, long drop) {
  const long n = R.r.size();
  Residuals S{Eigen::VectorXd(n - 1), Eigen::MatrixXd(n - 1, n - 1)};
  for (long i = 0, a = 0; i < n; ++i) {
    if (i == drop) continue;
    S.r(a) = R.r(i);
    for (long j = 0, b = 0; j < n; ++j) {
      if (j == drop) continue;
      S.V(a, b++) = R.V(i, j);
    }
    ++a;
  }
  return S;
}

Signature subset(const Signature& s, long drop) {
  Signature out = s;
  for (std::size_t j = 0; j < s.change.size(); ++j) {
    const long n = s.change[j].size();
    Eigen::VectorXd c(n - 1), v(n - 1);
    for (long i = 0, a = 0; i < n; ++i)
      if (i != drop) c(a) = s.change[j](i), v(a++) = s.variance[j](i);
    out.change[j] = c, out.variance[j] = v;
  }
  return out;
}

std::vector<Descriptor> subset(const std::vector<Descriptor>& d, long drop) {
  std::vector<Descriptor> out;
  for (const auto& x : d) {
    Descriptor y{x.name, Eigen::VectorXd(x.x.size() - 1)};
    for (long i = 0, a = 0; i < x.x.size(); ++i)
      if (i != drop) y.x(a++) = x.x(i);
    out.push_back(y);
  }
  return out;
}

double rmse(const Eigen::VectorXd& r) { return r.size() ? std::sqrt(r.squaredNorm() / double(r.size())) : kNaN; }
double mre(const Eigen::VectorXd& r) {
  if (!r.size()) return kNaN;
  double s = 0;
  for (long i = 0; i < r.size(); ++i) s += std::fabs(std::exp(r(i)) - 1);
  return s / double(r.size());
}

void write_verdict(const io::H5Group& g, const Verdict& v) {
  g.attr("verdict", v.kind);
  std::string names;
  for (const auto& n : v.names) names += (names.empty() ? "" : ",") + n;
  g.attr("names", names);
  g.attr("magnitude", v.magnitude);
  g.attr("reason", v.reason);
  const io::H5Group d = g.create_group("diagnosis");
  std::vector<std::string> name;
  std::vector<double> est, se, z, p, ph;
  std::vector<long> rej;
  for (const auto& t : v.diagnosis.tests) {
    name.push_back(t.name), est.push_back(t.estimate), se.push_back(t.se), z.push_back(t.z), p.push_back(t.p);
    ph.push_back(t.p_holm), rej.push_back(t.rejected);
  }
  d.write_strings("name", name);
  d.write("estimate", est, "ln N_L per descriptor unit (level: ln N_L)");
  d.write("se", se, "same as estimate");
  d.write("z", z, "1");
  d.write("p", p, "1");
  d.write("p_holm", ph, "1");
  d.write("rejected", rej, "1");
  const io::H5Group c = g.create_group("candidates");
  std::vector<std::string> cn;
  std::vector<double> m, lo, hi, chi2, score, need;
  std::vector<long> k, ex, bound;
  for (const auto& f : v.candidates) {
    cn.push_back(f.name), m.push_back(f.magnitude), lo.push_back(f.prior_lo), hi.push_back(f.prior_hi);
    chi2.push_back(f.chi2), score.push_back(f.aicc), need.push_back(f.needed), k.push_back(f.parameters);
    ex.push_back(f.explains), bound.push_back(f.at_bound);
  }
  c.write_strings("name", cn);
  c.write("magnitude", m, "the candidate's magnitude unit (loop/candidates.hpp)");
  c.write("prior_lo", lo, "magnitude unit");
  c.write("prior_hi", hi, "magnitude unit");
  c.write("chi2", chi2, "1");
  c.write("aicc", score, "1");
  c.write("needed", need, "magnitude unit");
  c.write("parameters", k, "1");
  c.write("explains", ex, "1");
  c.write("at_bound", bound, "1");
  const io::H5Group q = g.create_group("discrepancy");
  q.write_strings("terms", v.discrepancy.terms);
  q.write("coefficients",
          std::vector<double>(v.discrepancy.coefficients.data(),
                              v.discrepancy.coefficients.data() + v.discrepancy.coefficients.size()),
          "ln N_L per descriptor unit");
  q.attr("chi2", v.discrepancy.chi2);
  q.attr("aicc", v.discrepancy.aicc);
}

void write_record(const LoopRequest& r, const LoopOutcome& out, const Residuals& R, const std::vector<CandidateRun>& runs) {
  const std::string tmp = r.output + ".tmp";
  {
    const io::H5File f = io::H5File::create(tmp);
    const io::H5Group root = f.root();
    root.attr("kind", std::string("loop"));
    root.attr("code_version", std::string(kVersion));
    root.attr("command", r.command_line);
    root.attr("measured", r.measured);
    root.attr("study", r.study);
    root.attr("recalibrated", 0L);
    root.attr("calibration_uncertainty", std::string("not propagated: no calibrated material"));
    root.attr("offset", r.offset);
    root.attr("offset_sd", r.offset_sd);
    root.attr("margin", r.margin);
    root.attr("alpha", r.alpha);
    root.attr("rmse_log_before", out.rmse_before);
    root.attr("rmse_log_after", out.rmse_after);
    root.attr("loco_rmse_log", out.loco_rmse);
    root.attr("mre_before", out.mre_before);
    root.attr("mre_after", out.mre_after);
    root.attr("last_line", out.last_line);
    write_verdict(root, out.verdict);
    const io::H5Group sens = root.create_group("sensitivity");
    sens.attr("sigma_lnN", r.sensitivity_sigma);
    write_verdict(sens, out.sensitivity);
    if (r.null_draws > 0) {
      const io::H5Group nd = root.create_group("null_draws");
      nd.attr("draws", r.null_draws);
      nd.attr("seed", r.null_seed);
      for (const char* k : {"effect", "ambiguous", "unexplained", "none"})
        nd.attr(k, out.null_verdicts.count(k) ? out.null_verdicts.at(k) : 0L);
      nd.attr("effect_upper95", out.null_effect_upper);
    }
    const io::H5Group c = root.create_group("conditions");
    std::vector<std::string> id, why, src;
    std::vector<double> Nm, sig, lf, csr, qs, dr, wf, b, blo, bhi, a, alo, ahi, rb, ra;
    std::vector<long> use;
    for (const auto& k : out.conditions) {
      id.push_back(k.id), why.push_back(k.why), src.push_back(k.sigma_source);
      Nm.push_back(k.N_measured), sig.push_back(k.sigma_ln), lf.push_back(k.ln_f), csr.push_back(k.csr);
      qs.push_back(k.static_ratio), dr.push_back(k.Dr), wf.push_back(k.waveform);
      b.push_back(k.before), blo.push_back(k.before_lo), bhi.push_back(k.before_hi);
      a.push_back(k.after), alo.push_back(k.after_lo), ahi.push_back(k.after_hi);
      rb.push_back(k.used ? std::log(k.before) + r.offset - std::log(k.N_measured) : kNaN);
      ra.push_back(k.used && k.after > 0 ? std::log(k.after) + r.offset - std::log(k.N_measured) : kNaN);
      use.push_back(k.used);
    }
    c.write_strings("id", id);
    c.write_strings("why", why);
    c.write_strings("sigma_source", src);
    c.write("N_measured", Nm, "cycles");
    c.write("sigma_ln", sig, "ln N_L");
    c.write("ln_f", lf, "ln Hz");
    c.write("CSR", csr, "1");
    c.write("static_ratio", qs, "1");
    c.write("Dr", dr, "1");
    c.write("waveform", wf, "1 (biased_sine 1, two_way_sine 0)");
    c.write("model_before", b, "cycles");
    c.write("before_lo95", blo, "cycles");
    c.write("before_hi95", bhi, "cycles");
    c.write("model_after", a, "cycles");
    c.write("after_lo95", alo, "cycles");
    c.write("after_hi95", ahi, "cycles");
    c.write("residual_before", rb, "ln N_L");
    c.write("residual_after", ra, "ln N_L");
    c.write("used", use, "1");
    const long n = R.r.size();
    root.write_matrix("covariance", std::size_t(n), std::size_t(n),
                      std::vector<double>(R.V.data(), R.V.data() + R.V.size()), "ln N_L^2 (the used conditions)");
    const io::H5Group s = root.create_group("signatures");
    for (const auto& cr : runs) {
      const io::H5Group g = s.create_group(cr.candidate.name);
      g.attr("magnitude_unit", cr.candidate.magnitude);
      g.attr("null", cr.candidate.null_value);
      g.attr("prior_lo", cr.signature.prior_lo);
      g.attr("prior_hi", cr.signature.prior_hi);
      std::string skipped;
      for (const auto& k : cr.skipped) skipped += (skipped.empty() ? "" : "; ") + k;
      g.attr("skipped", skipped);
      g.write("magnitudes", cr.signature.magnitudes, "magnitude unit");
      std::vector<double> ch, va;
      for (std::size_t j = 0; j < cr.signature.change.size(); ++j)
        for (long i = 0; i < n; ++i) ch.push_back(cr.signature.change[j](i)), va.push_back(cr.signature.variance[j](i));
      g.write_matrix("change", cr.signature.change.size(), std::size_t(n), ch, "ln N_L (magnitudes x used conditions)");
      g.write_matrix("variance", cr.signature.change.size(), std::size_t(n), va, "ln N_L^2");
    }
  }
  io::commit_file(tmp, r.output);
}

}  // namespace

LoopOutcome run_loop(const LoopRequest& r, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  LoopOutcome out;
  // Every rank reads and plans alike (deterministic), so a bad input is refused everywhere.
  const io::MeasuredSet set = io::read_measured_set(r.measured);
  const Selected sel = select_conditions(set, r);
  Runner runner(r, sel, comm);
  std::vector<Candidate> cands;
  {
    std::map<std::string, std::pair<double, double>> wider;
    for (const auto& p : r.priors) {
      const auto eq = p.find('='), colon = p.find(':');
      if (eq == std::string::npos || colon == std::string::npos || colon < eq)
        throw io::ConfigError("--prior " + p + ": expected NAME=LO:HI");
      const std::string name = p.substr(0, eq);
      find_candidate(name, "--prior " + p);
      try {
        wider[name] = {std::stod(p.substr(eq + 1, colon - eq - 1)), std::stod(p.substr(colon + 1))};
      } catch (const std::exception&) {
        throw io::ConfigError("--prior " + p + ": LO and HI must be numbers");
      }
      if (!(wider[name].first < wider[name].second)) throw io::ConfigError("--prior " + p + ": LO must be below HI");
    }
    const std::string resolved = runner.base().tasks.front().spec.resolved_yaml;
    const auto& names = r.candidates;
    for (const auto& c : candidate_library()) {
      const bool asked = std::find(names.begin(), names.end(), c.name) != names.end();
      if (!names.empty() && !asked) continue;
      Candidate k = c;
      if (wider.count(c.name)) {
        k.prior_lo = wider[c.name].first, k.prior_hi = wider[c.name].second;
        if (k.null_value < k.prior_lo || k.null_value > k.prior_hi)
          throw io::ConfigError("--prior " + c.name + ": the range must hold the null value " + num(k.null_value));
      }
      try {
        candidate_overrides(k, signature_magnitudes(k, 1).front(), resolved, r.study);
      } catch (const io::ConfigError& e) {
        if (asked) throw;
        continue;  // the base cannot carry it: not a candidate here
      }
      cands.push_back(k);
    }
    for (const auto& n : names) find_candidate(n, "--candidate " + n);
  }
  long held = 0;
  const std::string store = r.store.empty() ? ensemble::store_dir_for(r.output) : r.store;
  if (rank == 0) held = long(ensemble::ReplicaStore(store).finished().size());
  MPI_Bcast(&held, 1, MPI_LONG, 0, comm);
  if (held > 0 && !r.resume) {
    out.ended = LoopOutcome::Ended::refused;
    out.message = store + " holds " + std::to_string(held) +
                  " finished replicas of an earlier run: pass --resume to reuse them or remove it";
    return out;
  }
  try {
    out.conditions = sel.conditions;
    const auto& plan = runner.base();
    for (std::size_t c = 0; c < out.conditions.size(); ++c) {
      const auto& pc = plan.conditions[c];
      auto& k = out.conditions[c];
      k.ln_f = std::log(pc.frequency);
      k.csr = pc.csr;
      k.static_ratio = pc.static_ratio;
      k.Dr = pc.Dr;
      k.waveform = pc.waveform == "biased_sine" ? 1 : 0;
    }
    const std::vector<ConditionEstimate> base = runner.run("base", {});
    // (d) each candidate's signature, paired with the base on the same packings.
    std::vector<CandidateRun> runs;
    const std::string resolved = plan.tasks.front().spec.resolved_yaml;
    std::vector<std::vector<std::vector<ConditionEstimate>>> with(cands.size());
    for (std::size_t k = 0; k < cands.size(); ++k) {
      const auto mags = signature_magnitudes(cands[k], r.magnitudes);
      for (std::size_t j = 0; j < mags.size(); ++j)
        with[k].push_back(runner.run(cands[k].name + "_" + std::to_string(j),
                                     candidate_overrides(cands[k], mags[j], resolved, r.study)));
    }
    // Rank 0 judges; the others learn what to run after.
    long winner = -1;
    double magnitude = 0;
    std::vector<long> used;
    Residuals R;
    std::string failure;
    if (rank == 0) try {
      for (std::size_t c = 0; c < base.size(); ++c) {
        auto& k = out.conditions[c];
        if (base[c].ok) {
          k.used = true;
          k.before = std::exp(base[c].ln_N), k.before_lo = std::exp(base[c].lo), k.before_hi = std::exp(base[c].hi);
          used.push_back(long(c));
        } else {
          k.why = "model: " + base[c].why;
          k.before = k.before_lo = k.before_hi = kNaN;
        }
      }
      if (used.size() < 3) throw Failed{"fewer than 3 conditions with a model estimate (" + std::to_string(used.size()) + ")"};
      R = residuals_of(out.conditions, base, used, r);
      const auto desc = descriptors_of(out.conditions, used);
      std::vector<Signature> sigs;
      for (std::size_t k = 0; k < cands.size(); ++k) {
        CandidateRun cr;
        cr.candidate = cands[k];
        Signature& s = cr.signature;
        s.name = cands[k].name;
        s.null_value = cands[k].null_value;
        s.prior_lo = cands[k].prior_lo;
        s.prior_hi = cands[k].prior_hi;
        s.discrete = cands[k].discrete;
        const auto mags = signature_magnitudes(cands[k], r.magnitudes);
        for (std::size_t j = 0; j < mags.size(); ++j) {
          Eigen::VectorXd ch(long(used.size())), va(long(used.size()));
          std::string missing;
          for (std::size_t i = 0; i < used.size(); ++i) {
            const Change d = paired_change(with[k][j][std::size_t(used[i])], base[std::size_t(used[i])]);
            if (!d.ok) missing = out.conditions[std::size_t(used[i])].id;
            ch(long(i)) = d.value, va(long(i)) = d.variance;
          }
          if (!missing.empty()) {
            cr.skipped.push_back("magnitude " + num(mags[j]) + ": no estimate at " + missing);
            continue;
          }
          s.magnitudes.push_back(mags[j]);
          s.change.push_back(ch);
          s.variance.push_back(va);
        }
        if (!s.magnitudes.empty()) sigs.push_back(s);
        runs.push_back(cr);
      }
      const bool free_level = true;  // no re-calibration yet: a level is the base's as much as an effect's
      out.verdict = attribute(R, sigs, desc, r.margin, r.alpha, free_level);
      out.sensitivity = attribute(residuals_of(out.conditions, base, used, r, r.sensitivity_sigma), sigs, desc,
                                  r.margin, r.alpha, free_level);
      if (out.verdict.kind == "effect")
        for (std::size_t k = 0; k < cands.size(); ++k)
          if (cands[k].name == out.verdict.names.front()) winner = long(k), magnitude = out.verdict.magnitude;
      if (r.null_draws > 0) {
        // The null case by parametric bootstrap: residuals drawn from N(0, V) (no effect, the
        // residual's own covariance), signatures redrawn from N(S, their variance), each draw
        // judged as the data were.
        std::mt19937_64 rng(std::uint64_t(r.null_seed) * 0x9E3779B97F4A7C15ull + 99);
        std::normal_distribution<double> g(0.0, 1.0);
        const Eigen::LLT<Eigen::MatrixXd> L(R.V);
        for (long d = 0; d < r.null_draws; ++d) {
          Residuals Rd = R;
          Eigen::VectorXd z(R.r.size());
          for (long i = 0; i < z.size(); ++i) z(i) = g(rng);
          Rd.r = L.matrixL() * z;
          std::vector<Signature> sd = sigs;
          for (auto& s : sd)
            for (std::size_t j = 0; j < s.change.size(); ++j)
              for (long i = 0; i < s.change[j].size(); ++i) s.change[j](i) += std::sqrt(s.variance[j](i)) * g(rng);
          ++out.null_verdicts[attribute(Rd, sd, desc, r.margin, r.alpha, free_level).kind];
        }
        const long x = out.null_verdicts.count("effect") ? out.null_verdicts["effect"] : 0;
        out.null_effect_upper = x >= r.null_draws ? 1.0 : gsl_cdf_beta_Pinv(0.975, double(x + 1), double(r.null_draws - x));
      }
      out.rmse_before = rmse(R.r);
      out.mre_before = mre(R.r);
      // Leave one condition out: the winner's magnitude fitted without it predicts it.
      out.loco_rmse = out.rmse_before;
      if (winner >= 0) {
        const Signature* s = nullptr;
        for (const auto& g : sigs)
          if (g.name == cands[std::size_t(winner)].name) s = &g;
        Eigen::VectorXd pred(R.r.size());
        for (long i = 0; i < R.r.size(); ++i) {
          const CandidateFit f = fit_candidate(subset(R, i), subset(*s, i), subset(desc, i), r.alpha, free_level);
          Eigen::VectorXd S, V;
          s->at(f.magnitude, S, V);
          pred(i) = R.r(i) + S(i) - f.offset;
        }
        out.loco_rmse = rmse(pred);
      }
      if (!r.quiet) {
        std::printf("signatures (change of ln N_L per condition, with - without, on the same packings):\n");
        for (const auto& cr : runs) {
          for (std::size_t j = 0; j < cr.signature.magnitudes.size(); ++j) {
            std::printf("  %-17s %-12s", cr.candidate.name.c_str(), num(cr.signature.magnitudes[j]).c_str());
            for (long i = 0; i < cr.signature.change[j].size(); ++i)
              std::printf(" %+.3f", cr.signature.change[j](i));
            std::printf("\n");
          }
          for (const auto& s : cr.skipped) std::printf("  %-17s skipped %s\n", cr.candidate.name.c_str(), s.c_str());
        }
      }
    } catch (const Failed& f) {
      failure = f.why.empty() ? "failed" : f.why;
    }
    long failed = failure.empty() ? 0 : 1;
    MPI_Bcast(&failed, 1, MPI_LONG, 0, comm);
    if (failed) throw Failed{failure};
    MPI_Bcast(&winner, 1, MPI_LONG, 0, comm);
    MPI_Bcast(&magnitude, 1, MPI_DOUBLE, 0, comm);
    // (f) the winner added at its fitted magnitude, run again.
    std::vector<ConditionEstimate> after;
    if (winner >= 0)
      after = runner.run("after", candidate_overrides(cands[std::size_t(winner)], magnitude, resolved, r.study));
    if (rank == 0) {
      Eigen::VectorXd ra(long(used.size()));
      long m = 0;
      for (std::size_t i = 0; i < used.size(); ++i) {
        auto& k = out.conditions[std::size_t(used[i])];
        const ConditionEstimate& e = winner >= 0 ? after[std::size_t(used[i])] : base[std::size_t(used[i])];
        if (!e.ok) {
          k.after = k.after_lo = k.after_hi = kNaN;
          k.why = "after: " + e.why;
          continue;
        }
        k.after = std::exp(e.ln_N), k.after_lo = std::exp(e.lo), k.after_hi = std::exp(e.hi);
        ra(m++) = e.ln_N + r.offset - std::log(k.N_measured);
      }
      ra.conservativeResize(m);
      out.rmse_after = rmse(ra);
      out.mre_after = mre(ra);
      char b[512];
      const std::string kind = out.verdict.kind == "effect" ? out.verdict.names.front() : out.verdict.kind;
      std::snprintf(b, sizeof b, "effect=%s magnitude=%.6g rmse_log_before=%.4f rmse_log_after=%.4f loco_rmse_log=%.4f",
                    kind.c_str(), winner >= 0 ? magnitude : out.verdict.kind == "unexplained" ? out.verdict.magnitude : 0.0,
                    out.rmse_before, out.rmse_after, out.loco_rmse);
      out.last_line = b;
      try {
        write_record(r, out, R, runs);
      } catch (const std::exception& e) {
        out.ended = LoopOutcome::Ended::failed;
        out.message = std::string("writing ") + r.output + ": " + e.what();
      }
    }
  } catch (const Stopped& s) {
    out.ended = LoopOutcome::Ended::stopped;
    out.message = "stopped (" + s.cause + "): run the same command with --resume to continue";
  } catch (const Failed& f) {
    out.ended = LoopOutcome::Ended::failed;
    out.message = f.why;
  }
  // Rank 0 alone may have failed while judging: every rank learns the outcome.
  long ended = long(out.ended);
  MPI_Bcast(&ended, 1, MPI_LONG, 0, comm);
  out.ended = LoopOutcome::Ended(ended);
  return out;
}

}  // namespace liq::loop
