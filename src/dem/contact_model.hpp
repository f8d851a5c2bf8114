#pragma once
// The contact model: one law per slot, evaluated in a fixed order
//   normal -> damping -> clip Fn -> tangential(Fn_spring) -> rolling(Fn_spring)
// (DESIGN.md section 3, STYLE.md). Each law is a value type with its parameters, its history
// size and stateless compute functions written once as templates over the lane type
// (lanes.hpp; see models/ for the pattern). A law added in its own file registers itself
// (models/registry.hpp) and plugs in without touching the engine: the pair loop is compiled
// for the baseline laws and reaches any other law through the slot interfaces below, one
// indirect call per contact and slot.
#include <memory>
#include <string>

#include "dem/contact_state.hpp"
#include "dem/lanes.hpp"
#include "dem/pair_coefficients.hpp"
#include "dem/types.hpp"

namespace liq::dem {

template <class T>
struct TangentialResult {
  V3<T> fs;           // elastic shear force on j, N
  MaskOf<T> sliding;  // Coulomb limit reached this step
  T slip;             // frictional work of this step, J
};

template <class T>
struct RollingResult {
  V3<T> moment;  // rolling moment on j, N m
  T slip;        // rolling-friction work of this step, J (its own ledger channel)
};

// Every call sees the whole contact state (contact_state.hpp); a law reads what it needs.
struct NormalSlotLaw {
  virtual ~NormalSlotLaw() = default;
  virtual void fill(PairCoefficients& c) const = 0;
  virtual double force(const ContactState<double>& s) const = 0;  // spring, N
  // dFn/dd at overlap d, N/m: the stable step asks it, at the largest overlap it expects.
  virtual double tangent_stiffness(const Coeff<double>& c, double overlap) const = 0;
  virtual double energy(const Coeff<double>& c, double overlap) const = 0;  // J
  // The spring force of a contact at rest at this overlap (measurements, the servo), N.
  double spring_force(const Coeff<double>& c, double overlap) const;
};

struct DampingSlotLaw {
  virtual ~DampingSlotLaw() = default;
  virtual void fill(PairCoefficients& c) const = 0;
  virtual bool normal_dashpot() const = 0;
  virtual bool shear_dashpot() const = 0;
  virtual double normal(const ContactState<double>& s) const = 0;  // dashpot force, N
  virtual double clip(double fn_total) const = 0;
  virtual V3<double> shear(const ContactState<double>& s) const = 0;  // N
};

struct TangentialSlotLaw {
  virtual ~TangentialSlotLaw() = default;
  virtual int history_size() const = 0;
  virtual void fill(PairCoefficients& c) const = 0;
  virtual TangentialResult<double> compute(const ContactState<double>& s, double* h) const = 0;
  // dFs/dus at overlap d, N/m (the stable step; the shear dashpot's scale).
  virtual double tangent_stiffness(const Coeff<double>& c, double overlap) const = 0;
  virtual double energy(const Coeff<double>& c, double overlap, const double* h) const = 0;
  // The shear force on particle j that the history holds (N), for measures (particle stress).
  virtual V3<double> shear_force(const double* h) const = 0;
};

struct RollingSlotLaw {
  virtual ~RollingSlotLaw() = default;
  virtual int history_size() const = 0;
  virtual void fill(PairCoefficients& c) const = 0;
  // The law takes the part of s.dtheta it resists (e.g. the tangent-plane, rolling part).
  virtual RollingResult<double> compute(const ContactState<double>& s, double* h) const = 0;
  virtual double energy(const Coeff<double>& c, const double* h) const = 0;
};

struct ContactModel {
  std::shared_ptr<const NormalSlotLaw> normal;
  std::shared_ptr<const DampingSlotLaw> damping;
  std::shared_ptr<const TangentialSlotLaw> tangential;
  std::shared_ptr<const RollingSlotLaw> rolling;
  std::string description;  // e.g. "linear+viscous+coulomb+none"

  int history_size() const { return tangential->history_size() + rolling->history_size(); }
  int rolling_offset() const { return tangential->history_size(); }
  bool normal_dashpot() const { return damping->normal_dashpot(); }
  bool shear_dashpot() const { return damping->shear_dashpot(); }
  bool has_dashpots() const { return normal_dashpot() || shear_dashpot(); }
  // Coefficients of a pair of spheres (for a wall: rj = 0 and mj = 0 mean "rigid").
  PairCoefficients coefficients(double ri, double rj, double mi, double mj) const;
  // Strain energy stored in one contact (J), from its overlap and history.
  double energy(const PairCoefficients& c, double overlap, const double* h) const;
  void validate() const;  // throws dem::Error when a slot is empty or history is too long
};

}  // namespace liq::dem
