#include <algorithm>
#include <chrono>
#include <cmath>
#include <numbers>
#include <stdexcept>

#include "lab/stages.hpp"
#include "lab/stop_request.hpp"
#include "measure/contacts.hpp"
#include "measure/porosity.hpp"

namespace liq::lab {

// A step of 1e-5 axial strain at constant volume (200 steps), held 2000 steps, then undone and
// held again: the undrained axial modulus M = dsigma_a/deps_a, with the stress drift of the held
// specimen (creep under a static deviator) removed by averaging the windows before and after,
// which lie symmetrically in time about the stepped one. T_1 = 4 H sqrt(rho_bulk / M), the
// period of the specimen's first axial mode; T_sim = max(T_I, periods_T1 T_1), where T_I keeps
// the inertial number at its bound for a strain amplitude sigma_d / M.
TimeScale measure_time_scale(LabContext& c, double stress_amplitude) {
  auto& sys = c.cell.system();
  const double v0 = c.cell.volume();
  const double step = 1e-5;
  const long move = 200, hold = 2000, window = 500;
  auto run = [&](long n, double rate) {
    double mean = 0;
    for (long k = 0; k < n; ++k) {
      if (k % 1000 == 0) stop_if_requested("time scaling");
      sys.compute_forces();
      if (k >= n - window) mean += c.cell.stresses().axial / double(window);
      c.cell.set_constant_volume_rates(rate, v0);
      sys.advance();
    }
    return mean;
  };
  const auto t0 = std::chrono::steady_clock::now();
  const double before = run(hold, 0.0);
  const double h = c.cell.height();
  run(move, step / (move * sys.dt()));
  const double stepped = run(hold, 0.0);
  const double eps = 1.0 - c.cell.height() / h;
  run(move, -eps / (move * sys.dt()));
  const double after = run(hold, 0.0);
  const double secs = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();

  TimeScale ts;
  ts.seconds_per_step = secs / double(3 * hold + 2 * move);
  ts.modulus = (stepped - 0.5 * (before + after)) / eps;
  if (!(ts.modulus > 0) || !std::isfinite(ts.modulus))
    throw std::runtime_error("time scaling: the undrained step test found no stiffness (M = " +
                             std::to_string(ts.modulus) + " Pa); the specimen is not in equilibrium");
  const auto contacts = measure::current_contacts(sys);
  const double solid = measure::solid_volume(sys, contacts) / c.cell.volume();
  const double rho_bulk = c.spec.material.particle_density * solid;
  ts.T1 = 4 * c.cell.height() * std::sqrt(rho_bulk / ts.modulus);
  const double eps_amp = stress_amplitude / ts.modulus;
  const double rho = c.spec.material.particle_density;
  const double p = c.cell.stresses().p();
  ts.T_I = 2 * std::numbers::pi * eps_amp * c.d50 * std::sqrt(rho / std::max(p, 0.05 * c.result.sigma3c)) /
           c.spec.time_scaling.inertial_bound;
  ts.T_sim = std::max(ts.T_I, c.spec.time_scaling.periods_T1 * ts.T1);
  return ts;
}

}  // namespace liq::lab
