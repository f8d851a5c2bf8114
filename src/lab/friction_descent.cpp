#include "lab/friction_descent.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "dem/error.hpp"
#include "dem/state_archive.hpp"
#include "lab/stop_request.hpp"

namespace liq::lab {
namespace {

constexpr double kAimFraction = 0.7;   // of the remaining void-ratio gap, per friction step
constexpr double kSecondMargin = 0.10;  // Dr looser than the shifted target, for a second compression
constexpr double kFirstStep = 0.10;    // friction step, a fraction of the current friction
constexpr double kMaxStep = 0.40;
constexpr double kMinStep = 0.002;
constexpr int kMaxDescentSteps = 40;

dem::StateArchive::Blocks save(dem::System& s) {
  dem::StateArchive a(dem::StateArchive::Mode::save);
  s.checkpoint(a);
  return a.blocks();
}

void restore(dem::System& s, const dem::StateArchive::Blocks& b) {
  dem::StateArchive a(dem::StateArchive::Mode::restore, b);
  s.checkpoint(a);
}

void set_friction(const io::MaterialSpec& m, TriaxialCell& cell, double mu) {
  cell.system().set_contact_models(with_friction(m.contact, mu), cell.system().wall_model());
}

}  // namespace

Specimen first_compression(const io::MaterialSpec& m, const io::SpecimenSpec& sp, long n, double sigma3,
                           const DensityLimits& limits, double e_target) {
  return compact_by_friction(m, sp, n, sigma3, limits.mu_for_void_ratio(e_target), std::uint64_t(sp.seed),
                             ServoSettings{});
}

Specimen prepare_by_friction_descent(const io::MaterialSpec& m, const io::SpecimenSpec& sp, long n,
                                     double sigma3, const DensityLimits& limits, double e_target,
                                     double tolerance, Progress& progress) {
  long steps = 0;
  auto log = [&](const std::string& what, double mu, double e) {
    progress.info("preparation " + what + ": mu_prep " + std::to_string(mu) + ", Dr " +
                  std::to_string(limits.relative_density(e)) + " (" + std::to_string(steps) + " steps)");
  };
  // The friction the single-friction preparation tries first, to the bit: a cloud that lands
  // within the tolerance is its packing.
  Specimen s = first_compression(m, sp, n, sigma3, limits, e_target);
  double mu = s.mu_prep;
  steps = s.steps;
  log("compression 1", mu, s.void_ratio);
  int attempts = 1;
  if (s.void_ratio < e_target - tolerance) {
    // Denser than the target: the table's friction for a target shifted by this cloud's error,
    // and a margin looser, so that the second compression lands looser and can descend. The
    // first stays if it ends closer (e(mu) of one cloud is not monotone).
    const double Dr_target = limits.relative_density(e_target), Dr_first = limits.relative_density(s.void_ratio);
    const double mu2 =
        limits.mu_for_void_ratio(limits.void_ratio(std::max(0.0, 2 * Dr_target - Dr_first - kSecondMargin)));
    if (mu2 != mu) {  // else the table is clamped: the same compression again
      Specimen second = compact_by_friction(m, sp, n, sigma3, mu2, std::uint64_t(sp.seed), ServoSettings{});
      steps += second.steps;
      log("compression 2", mu2, second.void_ratio);
      attempts = 2;
      if (second.void_ratio >= e_target - tolerance ||
          std::abs(second.void_ratio - e_target) < std::abs(s.void_ratio - e_target)) {
        s = std::move(second);
        mu = mu2;
      }
    }
  }
  double step = kFirstStep;
  int taken = 0;
  auto& sys = s.cell->system();
  struct Best {
    double error, mu, e;
    dem::StateArchive::Blocks state;
    Equilibrium eq;
  } best{std::abs(s.void_ratio - e_target), mu, s.void_ratio, {}, s.equilibrium};
  dem::StateArchive::Blocks last = save(sys);
  best.state = last;
  while (s.void_ratio > e_target + tolerance && taken < kMaxDescentSteps && step >= kMinStep) {
    const double trial = mu * (1 - step);
    if (!(trial < mu)) break;  // frictionless already: nothing left to lower
    set_friction(m, *s.cell, trial);
    Servo servo(*s.cell, ServoSettings{});
    Equilibrium eq;
    ++taken;
    try {
      steps += hold_until_equilibrium(*s.cell, servo, AxisControl::stress(sigma3), AxisControl::stress(sigma3),
                                      0.01, kMaxPrepSteps, &eq);
    } catch (const Interrupted&) {
      throw;
    } catch (const dem::Error&) {  // the engine's own failures (an instability) end the replica
      throw;
    } catch (const std::runtime_error& e) {  // a step that does not settle: undone, as an overshoot
      steps += kMaxPrepSteps;
      log("friction step " + std::to_string(taken) + " (did not settle: " + e.what() + ")", trial, s.void_ratio);
      restore(sys, last);
      step *= 0.5;
      continue;
    }
    const double e = measured_void_ratio(*s.cell, s.d50);
    log("friction step " + std::to_string(taken), trial, e);
    if (std::abs(e - e_target) < best.error) best = {std::abs(e - e_target), trial, e, save(sys), eq};
    if (e < e_target - tolerance) {  // overshot: undo, and a smaller step
      restore(sys, last);  // the next step sets its own friction
      step *= 0.5;
      continue;
    }
    const double fell = s.void_ratio - e;
    const double dmu = mu - trial;
    mu = trial;
    s.void_ratio = e;
    s.equilibrium = eq;
    last = save(sys);
    // The next step from this packing's own response (a secant), aiming short of the target;
    // a step that barely moved it is lengthened at most by half: a collapse comes unannounced.
    const double gap = s.void_ratio - e_target;
    double next = fell > 0 ? kAimFraction * gap / (fell / dmu) / mu : kMaxStep;
    step = std::clamp(next, kMinStep, std::min(kMaxStep, 1.5 * step));
  }
  if (best.error < std::abs(s.void_ratio - e_target)) {
    restore(sys, best.state);
    mu = best.mu;
    s.void_ratio = best.e;
    s.equilibrium = best.eq;
  }
  s.spheres = measurement_spheres(*s.cell, sp.measurement_spheres, s.d50);
  s.mu_prep = mu;
  s.steps = steps;
  s.attempts = attempts;
  s.descent_steps = taken;
  return s;
}

}  // namespace liq::lab
