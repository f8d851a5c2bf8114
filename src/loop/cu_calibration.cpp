#include "loop/cu_calibration.hpp"

#include <yaml-cpp/yaml.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <stdexcept>

#include <Eigen/Dense>

#include "ensemble/plan.hpp"
#include "ensemble/replica_store.hpp"
#include "ensemble/scheduler.hpp"
#include "ensemble/study_run.hpp"
#include "io/config_reader.hpp"
#include "io/hdf5_file.hpp"
#include "io/measured_spec.hpp"
#include "io/study_spec.hpp"
#include "lab/density_limits.hpp"
#include "liq/version.hpp"
#include "stats/intervals.hpp"

namespace liq::loop {
namespace {
namespace fs = std::filesystem;

// cal.h5 -> cal: the trials go to cal.trials/, the replicas to cal.replicas/ (as a study's).
std::string stem(const std::string& output) {
  fs::path p(output);
  if (p.extension() == ".h5") p.replace_extension();
  return p.string();
}

std::string g6(double x) {
  char b[40];
  std::snprintf(b, sizeof b, "%.6g", x);
  return b;
}

// The CU outcomes a calibration can fit, as the replica computes them (README, "Calibration").
struct OutcomeDef {
  const char* name;
  double lab::ReplicaResult::*field;
  const char* unit;  // SI
  const char* show;  // display unit
  double scale;      // SI per display unit
};
const OutcomeDef kOutcomes[] = {
    {"peak_q", &lab::ReplicaResult::peak_q, "Pa", "kPa", 1e3},
    {"initial_modulus", &lab::ReplicaResult::initial_modulus, "Pa", "MPa", 1e6},
};
const OutcomeDef* outcome_def(const std::string& name) {
  for (const auto& d : kOutcomes)
    if (name == d.name) return &d;
  return nullptr;
}

// The lab's density as the outputs name it (a test may give none).
std::string lab_dr_text(double dr) { return dr >= 0 ? "Dr " + g6(dr) : "state (the test gives no Dr)"; }

struct Stopped {
  std::string cause;
};
struct Failed {
  std::string why;
};

// The prepared specimen and shearing the trial points share: the study, the measured test's
// state, the fixed keys, the frozen limits.
class Runner {
 public:
  Runner(const CuCalibrationRequest& r, MPI_Comm comm) : r_(r), comm_(comm) {
    MPI_Comm_rank(comm, &rank_);
    study_ = io::read_study_spec(r.study);
  }

  std::vector<std::string>& state() { return state_; }
  const std::vector<const OutcomeDef*>& outcomes() const { return outcomes_; }
  void set_outcomes(std::vector<const OutcomeDef*> o) { outcomes_ = std::move(o); }
  void freeze(const std::vector<std::pair<double, double>>& table, std::string contact) {
    frozen_ = table;
    contact_ = std::move(contact);
  }

  // What of the contact law at p the preparation keeps (specimen.preparation_contact, as a YAML
  // flow map): each free parameter that governs sliding or rolling, never a stiffness. A
  // stiffness changed after preparation would unload the consolidated packing (the stress jumps
  // with the springs and the servo lets it out, shedding contacts), which biases the moduli; so
  // a free stiffness prepares its own packings and its slopes carry their packing noise.
  std::string contact_at(const std::vector<double>& p) const {
    static const char* stiffness[] = {"kn", "ks", "E_c", "kappa", "G", "nu"};
    const ensemble::StudyPlan plan = plan_at(p, false);
    const YAML::Node contact = YAML::Load(plan.tasks.front().spec.resolved_yaml)["material"]["contact"];
    YAML::Node overlay(YAML::NodeType::Map);
    for (std::size_t j = 0; j < r_.free.size(); ++j) {
      const std::string& k = r_.free[j].key;
      if (k.rfind("material.contact.", 0) != 0) continue;
      const std::string rest = k.substr(17);
      const auto dot = rest.find('.');
      if (dot == std::string::npos) continue;
      const std::string slot = rest.substr(0, dot), param = rest.substr(dot + 1);
      bool is_stiffness = false;
      for (const char* s : stiffness) is_stiffness = is_stiffness || param == s;
      if (is_stiffness || !contact[slot]) continue;
      overlay[slot]["law"] = contact[slot]["law"];
      overlay[slot][param] = contact[slot][param];
    }
    if (overlay.size() == 0) return "";
    YAML::Emitter e;
    e << YAML::Flow << overlay;
    return e.c_str();
  }

  // The study at a parameter point (with the frozen limits unless `measuring`).
  io::StudySpec study_at(const std::vector<double>& p, bool frozen = true, long particles = 0) const {
    io::StudySpec s = study_;
    for (const auto& o : state_) s.common.push_back(o);
    for (const auto& o : r_.fixed) s.common.push_back(o);
    for (std::size_t j = 0; j < p.size(); ++j) s.common.push_back(r_.free[j].key + "=" + g6(p[j]));
    if (particles > 0) s.common.push_back("specimen.particles=" + std::to_string(particles));
    if (frozen && !contact_.empty()) s.common.push_back("specimen.preparation_contact=" + contact_);
    if (frozen && !frozen_.empty()) {
      std::string t = "specimen.density_limits=[";
      for (std::size_t k = 0; k < frozen_.size(); ++k)
        t += (k ? ", [" : "[") + g6(frozen_[k].first) + ", " + num17(frozen_[k].second) + "]";
      s.common.push_back(t + "]");
    }
    return s;
  }

  ensemble::StudyPlan plan_at(const std::vector<double>& p, bool frozen = true, long particles = 0) const {
    ensemble::StudyPlan plan = ensemble::make_plan(study_at(p, frozen, particles));
    if (plan.conditions.size() != 1)
      throw io::ConfigError(r_.study + ": a calibration study has one condition (its specimen, size and packings); "
                            "the measured test gives the state: remove its factors, conditions and sampling");
    if (plan.study.precision.enabled)
      throw io::ConfigError(r_.study + ": key 'precision': a calibration runs the same packings at every trial "
                            "point (common random numbers); remove the precision target");
    if (plan.tasks.front().spec.loading.test != "monotonic")
      throw io::ConfigError(r_.study + ": key 'base': a calibration to CU outcomes needs a monotonic test "
                            "(loading.test: monotonic), not '" + plan.tasks.front().spec.loading.test + "'");
    return plan;
  }

  // The density limits with the parameters at p, measured on rank 0 (cached) and shared.
  LimitsRound measure_limits(const std::vector<double>& p, void (*log)(const std::string&)) const {
    LimitsRound out;
    out.parameters = p;
    const ensemble::StudyPlan plan = plan_at(p, false);
    const io::ReplicaSpec& spec = plan.tasks.front().spec;
    std::vector<double> flat;
    std::string failure;
    if (!spec.specimen.density_limits.empty()) {  // the config gives them: nothing to measure
      for (const auto& [mu, e] : spec.specimen.density_limits) flat.insert(flat.end(), {mu, e});
    } else if (rank_ == 0) {
      try {
        const lab::DensityLimits l =
            lab::density_limits(spec.material, spec.specimen, spec.consolidation.sigma3, spec.cache_dir, log);
        for (const auto& [mu, e] : l.table) flat.insert(flat.end(), {mu, e});
      } catch (const std::exception& e) {
        failure = std::string("measuring the density limits: ") + e.what();
      }
    }
    ensemble::sleeping_barrier(comm_);
    if (const std::string why = shared(failure); !why.empty()) throw Failed{why};  // on every rank
    long n = long(flat.size());
    MPI_Bcast(&n, 1, MPI_LONG, 0, comm_);
    flat.resize(std::size_t(n));
    MPI_Bcast(flat.data(), int(n), MPI_DOUBLE, 0, comm_);
    for (long k = 0; k + 1 < n; k += 2) out.table.emplace_back(flat[k], flat[k + 1]);
    const double e_min = out.table.front().second, e_max = out.table.back().second;
    out.e_target = e_max - spec.specimen.relative_density * (e_max - e_min);
    return out;
  }

  // The ensemble at p: each outcome's mean over the finished replicas and its standard error.
  Prediction evaluate(const std::vector<double>& p, const std::string& label, long particles = 0,
                      long* replicas = nullptr, bool frozen = true) {
    const auto t0 = std::chrono::steady_clock::now();
    const ensemble::StudyPlan plan = plan_at(p, frozen && particles == 0, particles);
    std::string failure;
    if (rank_ == 0) try {
        fs::create_directories(stem(r_.output) + ".trials");
      } catch (const std::exception& e) {
        failure = e.what();
      }
    if (const std::string why = shared(failure); !why.empty()) throw Failed{label + ": " + why};
    ensemble::StudyRunOptions o;
    o.output = stem(r_.output) + ".trials/" + label + ".h5";
    o.store = ensemble::store_dir_for(r_.output);
    o.resume = true;  // the store's replicas are this calibration's (checked once, at the start)
    o.settings.quiet = true;
    o.settings.watchdog_seconds = r_.watchdog;
    const ensemble::StudyRun run = ensemble::run_study(plan, o, comm_);
    if (run.ended == ensemble::StudyRun::Ended::stopped) throw Stopped{run.report.stopped_by};
    if (run.ended != ensemble::StudyRun::Ended::finished) throw Failed{label + ": " + run.message};
    // Layout: mean and se per outcome, the count of finished replicas, then per outcome its
    // value per packing (NaN: failed), so every rank sees the same paired samples.
    const std::size_t T = outcomes_.size(), K = plan.tasks.size();
    std::vector<double> flat(2 * T + 1 + T * K, NAN);
    if (rank_ == 0) {
      std::vector<std::vector<double>> x(T);
      std::string failures;
      const auto& results = run.results.front();
      for (std::size_t k = 0; k < results.size() && k < K; ++k) {
        const auto& r = results[k];
        if (r.status != "ok") {
          failures += " " + r.reason;
          continue;
        }
        for (std::size_t i = 0; i < T; ++i) {
          x[i].push_back(r.*(outcomes_[i]->field));
          flat[2 * T + 1 + i * K + k] = x[i].back();
        }
      }
      flat[2 * T] = double(x.front().size());
      for (std::size_t i = 0; i < T; ++i) {
        const auto& v = x[i];
        const double n = double(v.size());
        double m = 0, ss = 0;
        for (double y : v) m += y / n;
        for (double y : v) ss += (y - m) * (y - m);
        flat[2 * i] = m;
        flat[2 * i + 1] = v.size() > 1 ? std::sqrt(ss / (n - 1) / n) : INFINITY;
      }
      if (x.front().size() < 2) flat[2 * T] = -double(x.front().size());  // too few replicas finished
      if (!failures.empty() && !r_.quiet) std::fprintf(stderr, "  %s: failed replicas:%s\n", label.c_str(), failures.c_str());
    }
    MPI_Bcast(flat.data(), int(flat.size()), MPI_DOUBLE, 0, comm_);
    if (flat[2 * T] < 0) throw Failed{label + ": fewer than 2 of " + std::to_string(K) + " replicas finished"};
    if (replicas) *replicas = long(flat[2 * T]);
    Prediction y;
    for (std::size_t i = 0; i < T; ++i) {
      y.value.push_back(flat[2 * i]);
      y.se.push_back(flat[2 * i + 1]);
      y.samples.emplace_back(flat.begin() + long(2 * T + 1 + i * K), flat.begin() + long(2 * T + 1 + (i + 1) * K));
    }
    if (rank_ == 0 && !r_.quiet) {
      std::printf("%-9s", label.c_str());
      for (std::size_t j = 0; j < p.size(); ++j) std::printf(" %s=%s", r_.free[j].key.c_str(), g6(p[j]).c_str());
      std::printf("  ->");
      for (std::size_t i = 0; i < outcomes_.size(); ++i)
        std::printf(" %s %.4g +- %.2g %s", outcomes_[i]->name, y.value[i] / outcomes_[i]->scale,
                    y.se[i] / outcomes_[i]->scale, outcomes_[i]->show);
      std::printf("  [%ld replicas, %.0f s]\n", long(flat[2 * T]),
                  std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
      std::fflush(stdout);
    }
    return y;
  }

  // Rank 0's message on every rank ("" when none), so that all ranks throw together.
  std::string shared(const std::string& message) const {
    long n = rank_ == 0 ? long(message.size()) : 0;
    MPI_Bcast(&n, 1, MPI_LONG, 0, comm_);
    std::string out = rank_ == 0 ? message : std::string(std::size_t(n), ' ');
    if (n > 0) MPI_Bcast(out.data(), int(n), MPI_CHAR, 0, comm_);
    return out;
  }

  static std::string num17(double x) {
    char b[40];
    std::snprintf(b, sizeof b, "%.17g", x);
    return b;
  }

 private:
  const CuCalibrationRequest& r_;
  MPI_Comm comm_;
  int rank_ = 0;
  io::StudySpec study_;
  std::vector<std::string> state_;
  std::vector<std::pair<double, double>> frozen_;
  std::string contact_;
  std::vector<const OutcomeDef*> outcomes_;
};

bool g_quiet = false;
void log_line(const std::string& s) {
  if (!g_quiet) std::fprintf(stderr, "  %s\n", s.c_str());
}

const io::MeasuredTest& pick_test(const io::MeasuredSet& m, const std::string& id) {
  if (!id.empty()) {
    const io::MeasuredTest* t = m.find(id);
    if (!t) throw io::ConfigError(m.file + ": no test with id '" + id + "'");
    if (t->test != "monotonic_cu") throw io::ConfigError(t->where + ": test '" + id + "' is not a monotonic_cu test");
    return *t;
  }
  const io::MeasuredTest* found = nullptr;
  for (const auto& t : m.tests)
    if (t.test == "monotonic_cu" && t.source == "lab") {
      if (found) throw io::ConfigError(m.file + ": more than one lab monotonic_cu test: name one with --test");
      found = &t;
    }
  if (!found) throw io::ConfigError(m.file + ": no lab monotonic_cu test to calibrate to");
  return *found;
}

// Departure of a scan from a quadratic in the parameter, against the ensemble's noise.
double roughness(const std::vector<double>& x, const std::vector<double>& y, const std::vector<double>& se) {
  const long n = long(x.size());
  Eigen::MatrixXd A(n, 3);
  Eigen::VectorXd b(n);
  double se2 = 0;
  for (long k = 0; k < n; ++k) {
    A(k, 0) = 1, A(k, 1) = x[k] - x[n / 2], A(k, 2) = (x[k] - x[n / 2]) * (x[k] - x[n / 2]);
    b(k) = y[k];
    se2 += se[k] * se[k] / double(n);
  }
  const Eigen::VectorXd c = A.colPivHouseholderQr().solve(b);
  const double rss = (A * c - b).squaredNorm();
  return std::sqrt(rss / double(n - 3)) / std::sqrt(se2);
}

void write_record(const CuCalibrationRequest& r, const CuCalibrationOutcome& out) {
  const std::string tmp = r.output + ".tmp";
  {
    const io::H5File f = io::H5File::create(tmp);
    const io::H5Group root = f.root();
    root.attr("kind", std::string("calibration"));
    root.attr("code_version", std::string(kVersion));
    root.attr("command", r.command_line);
    root.attr("measured", r.measured);
    root.attr("study", r.study);
    const char* ended[] = {"fitted", "refused", "stopped", "failed", "inconsistent"};
    root.attr("ended", std::string(ended[int(out.ended)]));
    root.attr("message", out.message);
    root.attr("converged", long(out.fit.converged));
    root.attr("iterations", out.fit.iterations);
    root.attr("chi2_before", out.fit.chi2_before);
    root.attr("chi2_after", out.fit.chi2_after);
    root.attr("dof", out.fit.dof);
    root.attr("limits_consistent", long(out.limits_consistent));
    root.attr("replicas_per_point", out.replicas_per_point);
    root.attr("material_file", out.material_file);
    root.attr("after_fit", out.after_fit);
    root.attr("quantile", out.fit.quantile);
    root.attr("lab_relative_density", out.lab_relative_density);
    root.attr("dem_relative_density", out.dem_relative_density);
    const auto P = r.free.size(), T = out.targets.size();
    {
      const io::H5Group g = root.create_group("free");
      std::vector<std::string> keys;
      std::vector<double> lo, hi, start;
      for (const auto& p : r.free) keys.push_back(p.key), lo.push_back(p.lo), hi.push_back(p.hi), start.push_back(p.start);
      g.write_strings("key", keys);
      g.write("prior_lo", lo, "as key");
      g.write("prior_hi", hi, "as key");
      g.write("start", start, "as key");
      const auto pad = [P](std::vector<double> v) {
        v.resize(P, NAN);
        return v;
      };
      g.write("value", pad(out.fit.value), "as key");
      g.write("sd", pad(out.fit.sd), "as key");
      g.write("lo95", pad(out.fit.lo95), "as key");
      g.write("hi95", pad(out.fit.hi95), "as key");
    }
    {
      const io::H5Group g = root.create_group("targets");
      std::vector<std::string> name, unit, src, prov;
      std::vector<double> measured, sigma;
      for (const auto& t : out.targets)
        name.push_back(t.name), unit.push_back(t.unit), src.push_back(t.sigma_source), prov.push_back(t.provenance),
            measured.push_back(t.measured), sigma.push_back(t.sigma);
      g.write_strings("name", name);
      g.write_strings("unit", unit);
      g.write_strings("sigma_source", src);
      g.write_strings("provenance", prov);
      g.write("measured", measured, "SI (unit)");
      g.write("sigma", sigma, "SI (unit)");
      auto pad = [T](std::vector<double> v) {
        v.resize(T, NAN);
        return v;
      };
      g.write("before", pad(out.fit.before), "SI (unit)");
      g.write("after", pad(out.fit.after), "SI (unit)");
      g.write("se_after", pad(out.se_after), "SI (unit)");
      g.write("as_shipped", pad(out.own_value), "SI (unit)");
      g.write("as_shipped_se", pad(out.own_se), "SI (unit)");
    }
    {
      const io::H5Group g = root.create_group("trials");
      std::vector<double> par, pred, chi2;
      for (const auto& t : out.trials) {
        par.insert(par.end(), t.parameters.begin(), t.parameters.end());
        pred.insert(pred.end(), t.predictions.begin(), t.predictions.end());
        chi2.push_back(t.chi2);
      }
      g.write_matrix("parameters", out.trials.size(), P, par, "as free/key");
      g.write_matrix("predictions", out.trials.size(), T, pred, "as targets/unit");
      g.write("chi2", chi2, "");
      g.write("round", out.trial_round, "");
    }
    {
      const io::H5Group g = root.create_group("density_limits");
      const auto put = [&g](const std::string& name, const LimitsRound& l) {
        const io::H5Group rg = g.create_group(name);
        std::vector<double> t;
        for (const auto& [mu, e] : l.table) t.insert(t.end(), {mu, e});
        rg.write_matrix("table", l.table.size(), 2, t, "[mu_prep, void ratio]");
        rg.write("parameters", l.parameters, "as free/key");
        rg.attr("e_target", l.e_target);
      };
      for (std::size_t k = 0; k < out.rounds.size(); ++k) put("round_" + std::to_string(k + 1), out.rounds[k]);
      for (std::size_t k = 0; k < out.shipped_limits.size(); ++k)
        put("as_shipped_" + std::to_string(k + 1), out.shipped_limits[k]);
    }
    if (!out.scan.empty()) {
      const io::H5Group g = root.create_group("scan");
      std::vector<long> which;
      std::vector<double> par, val, se, chi2, rough;
      for (const auto& s : out.scan) {
        which.push_back(s.parameter);
        par.insert(par.end(), s.parameters.begin(), s.parameters.end());
        val.insert(val.end(), s.value.begin(), s.value.end());
        se.insert(se.end(), s.se.begin(), s.se.end());
        chi2.push_back(s.chi2);
      }
      for (const auto& row : out.scan_roughness) rough.insert(rough.end(), row.begin(), row.end());
      g.write("direction", which, "index into free/key");
      g.write_matrix("parameters", out.scan.size(), P, par, "as free/key");
      g.write_matrix("predictions", out.scan.size(), T, val, "as targets/unit");
      g.write_matrix("se", out.scan.size(), T, se, "as targets/unit");
      g.write("chi2", chi2, "");
      g.write_matrix("roughness", out.scan_roughness.size(), T, rough, "rms off a quadratic / mean se");
    }
    if (out.size_check.particles > 0) {
      const io::H5Group g = root.create_group("size_check");
      g.attr("particles", out.size_check.particles);
      g.attr("replicas", out.size_check.replicas);
      g.write("value", out.size_check.value, "as targets/unit");
      g.write("se", out.size_check.se, "as targets/unit");
      g.write("ratio", out.size_check.ratio, "fit size / check size");
      g.write("ratio_lo95", out.size_check.lo, "");
      g.write("ratio_hi95", out.size_check.hi, "");
    }
    f.flush();
  }
  fs::rename(tmp, r.output);
}

// Numbers as the shortest text that reads back the same (the resolved config keeps 17 digits).
void tidy_numbers(YAML::Node n) {
  if (n.IsMap()) {
    for (auto kv : n) tidy_numbers(kv.second);
  } else if (n.IsSequence()) {
    for (auto v : n) tidy_numbers(v);
  } else if (n.IsScalar()) {
    const std::string t = n.Scalar();
    char* end = nullptr;
    const double x = std::strtod(t.c_str(), &end);
    if (!t.empty() && end && *end == '\0' && t.find_first_not_of("0123456789+-.eE") == std::string::npos)
      for (int digits = 6; digits <= 17; ++digits) {
        char b[40];
        std::snprintf(b, sizeof b, "%.*g", digits, x);
        if (std::strtod(b, nullptr) == x) {
          n = std::string(b);
          break;
        }
      }
  }
}

// The material exactly as the fitted point ran it as shipped: the resolved `material` of its
// replicas (the study's material.* keys, --set and the fitted values all applied).
std::string write_material(const CuCalibrationRequest& r, const Runner& runner, const CuCalibrationOutcome& out,
                           const io::ReplicaSpec& spec) {
  YAML::Node root = YAML::Clone(YAML::Load(runner.plan_at(out.fit.value, false).tasks.front().spec.resolved_yaml)["material"]);
  tidy_numbers(root);
  std::string name = spec.material.name;
  if (name.size() < 11 || name.compare(name.size() - 11, 11, "_calibrated") != 0) name += "_calibrated";
  root["name"] = name;
  const std::string path = stem(r.output) + ".material.yaml";
  std::ofstream f(path);
  f << "# " << name << ": made by liq calibrate (liq " << kVersion << ") from " << spec.material.file << "\n";
  f << "#   " << r.command_line << "\n";
  f << "# Fitted to " << r.measured << " at the study's specimen (" << r.study << ", "
    << out.replicas_per_point << " packings per point):\n";
  if (r.dem_relative_density)
    f << "#   at DEM relative density " << g6(out.dem_relative_density) << " for the lab's "
      << lab_dr_text(out.lab_relative_density) << ": a specimen of this material stands for the lab's soil there\n";
  for (std::size_t j = 0; j < r.free.size(); ++j)
    f << "#   " << r.free[j].key << " = " << g6(out.fit.value[j]) << ", 95% [" << g6(out.fit.lo95[j]) << ", "
      << g6(out.fit.hi95[j]) << "] (prior [" << g6(r.free[j].lo) << ", " << g6(r.free[j].hi) << "])\n";
  for (std::size_t i = 0; i < out.targets.size(); ++i) {
    const auto* d = outcome_def(out.targets[i].name);
    f << "#   " << out.targets[i].name << ": measured " << g6(out.targets[i].measured / d->scale) << " +- "
      << g6(out.targets[i].sigma / d->scale) << " " << d->show << "; model before " << g6(out.fit.before[i] / d->scale)
      << ", after " << g6(out.fit.after[i] / d->scale) << ", as shipped "
      << (i < out.own_value.size() ? g6(out.own_value[i] / d->scale) + " +- " + g6(out.own_se[i] / d->scale) : "-")
      << " " << d->show << "\n";
  }
  f << "#   chi2 " << g6(out.fit.chi2_before) << " -> " << g6(out.fit.chi2_after) << " (" << out.fit.dof
    << " degrees of freedom); as shipped " << (out.limits_consistent ? "consistent with" : "NOT consistent with")
    << " the fit\n";
  YAML::Emitter e;
  e << root;
  f << e.c_str() << "\n";
  return path;
}

}  // namespace

FreeParameter parse_free_parameter(const std::string& text) {
  const auto eq = text.find('=');
  const auto bad = [&](const std::string& why) {
    return io::ConfigError("--free '" + text + "': " + why + " (expected KEY=LO:HI or KEY=LO:HI:START)");
  };
  if (eq == std::string::npos || eq == 0) throw bad("no key");
  FreeParameter p;
  p.key = text.substr(0, eq);
  std::vector<double> v;
  std::stringstream ss(text.substr(eq + 1));
  for (std::string part; std::getline(ss, part, ':');) {
    try {
      std::size_t used = 0;
      v.push_back(std::stod(part, &used));
      if (used != part.size()) throw std::invalid_argument(part);
    } catch (const std::exception&) {
      throw bad("'" + part + "' is not a number");
    }
  }
  if (v.size() < 2 || v.size() > 3) throw bad("two or three numbers");
  p.lo = v[0], p.hi = v[1];
  if (!(p.hi > p.lo)) throw bad("HI must exceed LO");
  p.start = v.size() == 3 ? v[2] : 0.5 * (p.lo + p.hi);
  if (p.start < p.lo || p.start > p.hi) throw bad("START must lie in [LO, HI]");
  return p;
}

CuCalibrationOutcome run_cu_calibration(const CuCalibrationRequest& r, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  g_quiet = r.quiet || rank != 0;
  CuCalibrationOutcome out;
  Runner runner(r, comm);

  // Targets and the measured test's state.
  const io::MeasuredSet m = io::read_measured_set(r.measured);
  const io::MeasuredTest& test = pick_test(m, r.test);
  std::vector<std::string> names = r.targets;
  if (names.empty())
    for (const auto& d : kOutcomes)
      if (test.outcomes.count(d.name)) names.push_back(d.name);
  std::vector<const OutcomeDef*> defs;
  std::vector<Target> targets;
  for (const auto& n : names) {
    const OutcomeDef* d = outcome_def(n);
    if (!d) throw io::ConfigError("--target '" + n + "': not a CU outcome the model computes (peak_q, initial_modulus)");
    const auto it = test.outcomes.find(n);
    if (it == test.outcomes.end()) throw io::ConfigError(test.where + ": test '" + test.id + "' gives no " + n);
    const io::Quantity& q = it->second;
    TargetRecord t{n, d->unit, q.central(), q.sd, "data set", q.provenance};
    if (!(t.sigma > 0)) {
      t.sigma = r.default_cv * std::abs(t.measured);
      t.sigma_source = "default cv " + g6(r.default_cv);
    }
    out.targets.push_back(t);
    targets.push_back({n, t.measured, t.sigma});
    defs.push_back(d);
  }
  runner.set_outcomes(defs);
  if (const auto it = test.conditions.numbers.find("sigma3c"); it != test.conditions.numbers.end())
    runner.state().push_back("consolidation.sigma3=" + g6(it->second.central()));
  if (const auto it = test.conditions.numbers.find("Dr"); it != test.conditions.numbers.end())
    out.lab_relative_density = it->second.central();
  if (r.dem_relative_density && !(*r.dem_relative_density > 0 && *r.dem_relative_density < 1))
    throw io::ConfigError("--dem-relative-density " + g6(*r.dem_relative_density) + ": outside (0, 1)");
  out.dem_relative_density = r.dem_relative_density ? *r.dem_relative_density : out.lab_relative_density;
  if (out.dem_relative_density >= 0)
    runner.state().push_back("specimen.relative_density=" + g6(out.dem_relative_density));

  // Only a contact law's parameters keep the packings common: the preparation freezes those
  // of sliding and rolling; anything else (damping, density, an effect) would prepare new ones.
  for (const auto& p : r.free)
    if (p.key.rfind("material.contact.", 0) != 0)
      throw io::ConfigError("--free '" + p.key + "': liq calibrate frees contact-law parameters only "
                            "(material.contact.<slot>.<parameter>): another key would change the packings "
                            "between trial points");
  for (const auto& key : r.surface_curved) {
    bool free = false;
    for (const auto& p : r.free) free = free || p.key == key;
    if (!free) throw io::ConfigError("--surface-curved '" + key + "': not a free parameter (--free)");
    if (r.method != "surface") throw io::ConfigError("--surface-curved '" + key + "': needs --method surface");
  }
  if (r.free.size() > targets.size()) {  // the ill-posed rule's first clause, before anything runs
    out.ended = CuCalibrationOutcome::Ended::refused;
    out.message = identifiability(std::vector<std::vector<double>>(targets.size(), std::vector<double>(r.free.size(), 0)),
                                  std::vector<double>(targets.size(), 1.0), r.free, r.fit.max_sd_in_widths)
                      .reason;
    return out;
  }

  // The store is this calibration's: finished replicas of an earlier run only with --resume.
  long held = 0;
  if (rank == 0) held = long(ensemble::ReplicaStore(ensemble::store_dir_for(r.output)).finished().size());
  MPI_Bcast(&held, 1, MPI_LONG, 0, comm);
  if (held > 0 && !r.resume) {
    out.ended = CuCalibrationOutcome::Ended::refused;
    out.message = ensemble::store_dir_for(r.output) + " holds " + std::to_string(held) +
                  " finished replicas of an earlier run: pass --resume to reuse them or remove it";
    return out;
  }

  std::vector<double> start;
  for (const auto& p : r.free) start.push_back(p.start);
  const ensemble::StudyPlan first = runner.plan_at(start, false);  // every key checked before anything runs
  const io::ReplicaSpec spec0 = first.tasks.front().spec;
  if (r.check_particles > 0 && spec0.specimen.geometry != "periodic")
    throw io::ConfigError("--check-particles: the study's specimen is a " + spec0.specimen.geometry +
                          "; a particle count is a periodic specimen's size");
  out.replicas_per_point = long(first.tasks.size());
  if (rank == 0 && !r.quiet) {
    std::printf("calibrating %zu parameter(s) to %s (test '%s'):", r.free.size(), r.measured.c_str(), test.id.c_str());
    for (std::size_t i = 0; i < targets.size(); ++i)
      std::printf(" %s %.4g +- %.2g %s (%s)", targets[i].name.c_str(), targets[i].value / defs[i]->scale,
                  targets[i].sigma / defs[i]->scale, defs[i]->show, out.targets[i].sigma_source.c_str());
    std::printf("\n  state:");
    for (const auto& o : runner.state()) std::printf(" %s", o.c_str());
    if (r.dem_relative_density)
      std::printf(" (the DEM density standing for the lab's %s)", lab_dr_text(out.lab_relative_density).c_str());
    std::printf("; %ld packings of %s per point\n", out.replicas_per_point, r.study.c_str());
    std::fflush(stdout);
  }

  long trial = 0, round = 0;
  try {
    std::vector<double> from = start;
    for (round = 1; round <= r.max_rounds; ++round) {
      // Frozen for this fit: the packing's preparation (contact law and density limits) at `from`.
      LimitsRound limits = runner.measure_limits(from, log_line);
      out.rounds.push_back(limits);
      runner.freeze(limits.table, r.freeze_preparation ? runner.contact_at(from) : std::string());
      std::vector<FreeParameter> params = r.free;
      for (std::size_t j = 0; j < params.size(); ++j) params[j].start = from[j];
      const long base = trial;
      ForwardModel model = [&](const std::vector<double>& p) {
        return runner.evaluate(p, "trial_" + std::to_string(++trial));
      };
      if (r.method == "surface") {
        SurfaceOptions so;
        so.span = r.surface_span;
        for (const auto& key : r.surface_curved) {
          std::size_t j = 0;
          while (j < r.free.size() && r.free[j].key != key) ++j;
          so.curved.push_back(j);  // a key not free was refused before anything ran
        }
        so.max_sd_in_widths = r.fit.max_sd_in_widths;
        out.fit = fit_response_surface(params, targets, model, so);
      } else {
        out.fit = calibrate(params, targets, model, r.fit);
      }
      for (long k = base; k < trial; ++k) out.trial_round.push_back(round);
      out.trials.insert(out.trials.end(), out.fit.trials.begin(), out.fit.trials.end());
      if (out.fit.refused || !out.fit.converged) break;
      from = out.fit.value;
      // The model's se at the solution (its replicas are the last trial's, reused from the store).
      out.se_after = runner.evaluate(from, "solution_" + std::to_string(round)).se;
      // The solution as shipped: packings prepared with its own contact law and density limits.
      // Consistent when each outcome agrees with the frozen fit's within 2 combined se.
      out.shipped_limits.push_back(runner.measure_limits(from, log_line));  // on rank 0, before the replicas
      const Prediction own = runner.evaluate(from, "as_shipped_" + std::to_string(round), 0, nullptr, false);
      out.own_value = own.value;
      out.own_se = own.se;
      // Consistent when what was frozen moved no prediction by more than its target's sigma (a
      // relevance bound: a significance test would pass any bias with few packings).
      out.limits_consistent = true;
      for (std::size_t i = 0; i < targets.size(); ++i)
        if (std::abs(own.value[i] - out.fit.after[i]) > targets[i].sigma) out.limits_consistent = false;
      if (out.limits_consistent) break;
      if (rank == 0 && !r.quiet && round < r.max_rounds)
        std::printf("prepared with its own contact law and density limits the solution differs: fitting again from it\n");
    }
    if (out.fit.ill_posed) {
      out.ended = CuCalibrationOutcome::Ended::refused;
      out.message = out.fit.reason;
    } else if (!out.fit.converged || out.fit.refused) {
      out.ended = CuCalibrationOutcome::Ended::failed;
      out.message = out.fit.reason;
    } else if (!out.limits_consistent) {
      out.ended = CuCalibrationOutcome::Ended::inconsistent;
      out.message = "after " + std::to_string(out.rounds.size()) +
                    " fit(s) the material as shipped still disagrees with the frozen fit (see 'as shipped')";
    }
    if (out.ended == CuCalibrationOutcome::Ended::fitted) try {
      if (r.scan_points >= 5) {
        for (std::size_t j = 0; j < r.free.size(); ++j) {
          std::vector<double> x, chi;
          std::vector<std::vector<double>> y(targets.size()), se(targets.size());
          const double w = r.free[j].hi - r.free[j].lo;
          for (long k = 0; k < r.scan_points; ++k) {
            std::vector<double> p = out.fit.value;
            p[j] = std::clamp(p[j] - r.scan_span * w + 2 * r.scan_span * w * double(k) / double(r.scan_points - 1),
                              r.free[j].lo, r.free[j].hi);
            const Prediction v = runner.evaluate(p, "scan" + std::to_string(j + 1) + "_" + std::to_string(k + 1));
            ScanPoint sp{long(j), p, v.value, v.se, 0};
            for (std::size_t i = 0; i < targets.size(); ++i) {
              const double s = std::hypot(targets[i].sigma, v.se[i]);
              sp.chi2 += std::pow((v.value[i] - targets[i].value) / s, 2);
              y[i].push_back(v.value[i]);
              se[i].push_back(v.se[i]);
            }
            x.push_back(p[j]);
            out.scan.push_back(sp);
          }
          std::vector<double> rough;
          for (std::size_t i = 0; i < targets.size(); ++i) rough.push_back(roughness(x, y[i], se[i]));
          out.scan_roughness.push_back(rough);
        }
      }
      if (r.check_particles > 0) {
        SizeCheck& c = out.size_check;
        c.particles = r.check_particles;
        const Prediction v = runner.evaluate(out.fit.value, "size_" + std::to_string(r.check_particles),
                                             r.check_particles, &c.replicas);
        for (std::size_t i = 0; i < targets.size(); ++i) {
          c.value.push_back(v.value[i]);
          c.se.push_back(v.se[i]);
          // ln ratio with the delta method's se: independent ensembles at the two sizes.
          // Both as shipped: the fit size's own packings against the check size's.
          const double ra = out.own_value[i], sa = out.own_se[i];
          const double lr = std::log(ra / v.value[i]);
          const double s = std::hypot(sa / ra, v.se[i] / v.value[i]);
          c.ratio.push_back(std::exp(lr));
          c.lo.push_back(std::exp(lr - 1.96 * s));
          c.hi.push_back(std::exp(lr + 1.96 * s));
        }
      }
    } catch (const Failed& f) {  // the fit stands; what came after it is reported as missing
      out.after_fit = f.why;
    }
  } catch (const Stopped& s) {
    out.ended = CuCalibrationOutcome::Ended::stopped;
    out.message = "stopped by " + s.cause + "; finished replicas are kept in " + ensemble::store_dir_for(r.output) +
                  ": run the same command with --resume to continue";
    return out;
  } catch (const Failed& f) {
    out.ended = CuCalibrationOutcome::Ended::failed;
    out.message = f.why;
  } catch (const std::exception& e) {
    out.ended = CuCalibrationOutcome::Ended::failed;
    out.message = e.what();
  }
  if (rank == 0) try {  // rank 0 alone: the others wait at the barrier, whatever happens here
      if (out.ended == CuCalibrationOutcome::Ended::fitted || out.ended == CuCalibrationOutcome::Ended::inconsistent)
        out.material_file = write_material(r, runner, out, spec0);
      write_record(r, out);
    } catch (const std::exception& e) {
      out.ended = CuCalibrationOutcome::Ended::failed;
      out.message = std::string("cannot write the outputs: ") + e.what();
    }
  ensemble::sleeping_barrier(comm);
  return out;
}

}  // namespace liq::loop
