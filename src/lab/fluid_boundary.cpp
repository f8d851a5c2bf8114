#include <cmath>

#include "lab/stages.hpp"
#include "measure/contacts.hpp"
#include "measure/porosity.hpp"

namespace liq::lab {

FluidBoundary::FluidBoundary(LabContext& c, double volume0, double dt_phys, bool resumed)
    : c_(c), law_(make_drainage(c.spec.drainage)) {
  if (resumed) return;
  auto& sys = c.cell.system();
  const double solid = measure::solid_volume(sys, measure::current_contacts(sys));
  c.result.porosity0 = 1.0 - solid / c.cell.volume();
  law_->start(volume0, c.result.porosity0);
  // The undrained axial modulus bounds the skeleton's bulk modulus (K/M = 2(1+nu)/(9(1-2nu))
  // is below 1 for nu < 0.35).
  law_->check_stable(c.result.modulus, dt_phys);
}

FluidBoundary::~FluidBoundary() = default;

double FluidBoundary::volume_for(double u) {
  // The work of the fluid pressure on the volume change since the last step (trapezoid in u).
  const double v = c_.cell.volume();
  if (!first_) c_.result.fluid_work += 0.5 * (u + u_prev_) * (v_prev_ - v);
  first_ = false;
  u_prev_ = u, v_prev_ = v;
  const auto& sys = c_.cell.system();
  return law_->target_volume(u, sys.physical_clock().rate * sys.dt());
}

void FluidBoundary::checkpoint(dem::StateArchive& a) {
  const dem::StateArchive::Scope scope(a, "fluid");
  a.value("u_prev", u_prev_);
  a.value("v_prev", v_prev_);
  a.value("first", first_);
  const dem::StateArchive::Scope law(a, "law");
  law_->checkpoint(a);
}

void FluidBoundary::finish() {
  c_.result.fluid_stored = law_->stored();
  c_.result.fluid_drained = law_->drained();
}

}  // namespace liq::lab
