#include "dem/system.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "dem/contact_forces.hpp"
#include "dem/error.hpp"
#include "dem/integrator.hpp"
#include "dem/timestep.hpp"

namespace liq::dem {
namespace {
std::string num(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

double wall_offset(const Wall& w) {
  if (const auto* p = std::get_if<PlaneWall>(&w.shape)) return p->point.dot(p->normal);
  return std::get<CylinderWall>(w.shape).radius;
}
}  // namespace

System::System(ContactModel particle_model, ContactModel wall_model) {
  set_contact_models(std::move(particle_model), std::move(wall_model));
}

std::uint32_t System::add_particle(const Vec3& x, double radius, double density, const Vec3& v,
                                   const Vec3& w) {
  dirty_ = true;
  return particles_.add(x, radius, density, v, w);
}

void System::set_periodic_cell(const Vec3& lengths) {
  if (!lengths.allFinite() || !(lengths.minCoeff() > 0))
    throw Error("periodic cell lengths must be finite and > 0 m");
  if (!walls_.empty()) throw Error("walls inside a periodic cell are not supported");
  cell_ = PeriodicCell{};
  cell_->L = lengths;
  dirty_ = true;
}

std::size_t System::add_wall(Wall wall) {
  if (cell_) throw Error("walls inside a periodic cell are not supported");
  if (auto* p = std::get_if<PlaneWall>(&wall.shape)) {
    if (!p->point.allFinite() || !p->normal.allFinite() || !(p->normal.norm() > 0))
      throw Error("plane wall '" + wall.name + "': point and normal must be finite, normal non-zero");
    p->normal.normalize();
  } else {
    const auto& c = std::get<CylinderWall>(wall.shape);
    if (!c.centre.allFinite() || !(c.radius > 0) || !std::isfinite(c.radius))
      throw Error("cylinder wall '" + wall.name + "': radius must be finite and > 0 m");
  }
  walls_.push_back(std::move(wall));
  dirty_ = true;
  return walls_.size() - 1;
}

void System::add_effect(std::unique_ptr<Effect> effect) {
  ledger_.effect_work.emplace_back(effect->name(), 0.0);
  effects_.push_back(std::move(effect));
  dirty_ = true;  // its buffers, and a near-pair list if it has a reach
}

void System::set_physical_clock(const PhysicalClock& c) {
  // The near-pair list is built only while the clock runs (pair effects are off at rate 0).
  if (c.quasi_static() != clock_.quasi_static())
    for (const auto& e : effects_)
      if (e->pair_reach(particles_) > 0) dirty_ = true;
  clock_ = c;
}

void System::set_skin(double skin) {
  if (!(skin > 0) || !std::isfinite(skin)) throw Error("Verlet skin must be finite and > 0 m");
  skin_ = skin;
  dirty_ = true;
}

void System::set_timestep(TimestepPolicy policy) {
  if (policy.fixed < 0 || !std::isfinite(policy.fixed))
    throw Error("fixed timestep must be finite and >= 0 s (0 = automatic)");
  if (!(policy.safety > 0 && policy.safety <= 1))
    throw Error("timestep safety factor must lie in (0, 1], got " + num(policy.safety));
  policy_ = policy;
  dirty_ = true;
}

void System::set_local_damping(double alpha) {
  if (!(alpha >= 0 && alpha < 1)) throw Error("local damping alpha must lie in [0, 1)");
  alpha_ = alpha;
}

void System::set_contact_models(ContactModel particle_model, ContactModel wall_model) {
  particle_model.validate();
  wall_model.validate();
  particle_model_ = std::move(particle_model);
  wall_model_ = std::move(wall_model);
  dirty_ = true;
}

void System::set_resort_interval(long steps) {
  if (steps < 0) throw Error("re-sort interval must be >= 0 steps");
  resort_interval_ = steps;
}

void System::set_radius(std::size_t i, double radius) {
  particles_.set_radius(i, radius, particles_.density(i));
  dirty_ = true;
}

void System::set_default_threads(int threads) {
  if (threads < 1) throw Error("threads must be >= 1, got " + std::to_string(threads));
  default_threads_ = threads;
}

void System::set_threads(int threads) {
  if (threads < 1) throw Error("threads must be >= 1, got " + std::to_string(threads));
  threads_ = threads;
  partition_stale_ = true;
}

bool System::needs_rebuild() const {
  if (dirty_) return true;
  const double max_disp = std::sqrt(max_disp2_);
  double affine = 0;
  if (cell_)
    for (int a = 0; a < 3; ++a)
      affine = std::max(affine, std::abs(cell_->L[a] / L_build_[a] - 1.0));
  if (2 * max_disp + affine * search_.cutoff() >= skin_) return true;
  for (std::size_t w = 0; w < walls_.size(); ++w)
    if (max_disp + std::abs(wall_offset(walls_[w]) - wall_build_[w]) >= skin_) return true;
  return false;
}

void System::rebuild() {
  if (particles_.size() == 0) throw Error("the system has no particles");
  if (skin_ == 0) {
    double rmin = particles_.radius(0);
    for (std::size_t i = 0; i < particles_.size(); ++i) rmin = std::min(rmin, particles_.radius(i));
    skin_ = 0.2 * rmin;
  }
  const bool resort =
      resort_interval_ > 0 && (last_resort_ < 0 || steps_ - last_resort_ >= resort_interval_);
  if (resort) last_resort_ = steps_;
  search_.build(particles_, cell(), walls_, particle_model_, wall_model_, skin_, resort, pairs_,
                wall_contacts_);
  // An effect between near neighbours gets its own list, the contacts' skin widened by its reach
  // (the contacts' list, builds and steps stay those without the effect). Until the contacts'
  // trigger fires a pair's gap shrinks by less than skin + reach' * affine, affine < skin /
  // (2 r_max + skin), so reach' = reach (2 r_max + skin) / (2 r_max) keeps every pair within
  // `reach` in it.
  double reach = 0;
  if (!clock_.quasi_static())
    for (const auto& e : effects_) reach = std::max(reach, e->pair_reach(particles_));
  if (reach > 0) {
    double rmax = 0;
    for (std::size_t i = 0; i < particles_.size(); ++i) rmax = std::max(rmax, particles_.radius(i));
    reach *= (2 * rmax + skin_) / (2 * rmax);
    std::vector<WallContacts> no_walls;
    near_search_.build(particles_, cell(), {}, particle_model_, wall_model_, skin_ + reach, false,
                       near_pairs_, no_walls);
  }
  has_near_pairs_ = reach > 0;
  if (!has_near_pairs_) near_pairs_ = PairList{};
  const std::size_t n = particles_.size();
  disp_.assign(n, Rec4{});
  max_disp2_ = 0;
  if (cell_) L_build_ = cell_->L;
  wall_build_.resize(walls_.size());
  for (std::size_t w = 0; w < walls_.size(); ++w) wall_build_[w] = wall_offset(walls_[w]);

  dt_crit_ = stable_timestep(particles_, pairs_, wall_contacts_, walls_,
                             cell_ ? cell_->L : Vec3::Zero(), particle_model_, wall_model_, skin_);
  if (policy_.fixed > 0) {
    if (policy_.fixed > dt_crit_)
      throw Error("configured dt = " + num(policy_.fixed) +
                  " s exceeds the stable step dt_crit = " + num(dt_crit_) +
                  " s (min over particles of sqrt(m/sum(kn+ks)) and sqrt(I/sum(ks r^2+kr)))");
    dt_ = policy_.fixed;
  } else {
    dt_ = policy_.safety * dt_crit_;
  }

  const bool shear = particle_model_.shear_dashpot() || wall_model_.shear_dashpot();
  td_.assign(shear ? n : 0, Rec4{});
  effect_f_.assign(effects_.size(), std::vector<Vec3>(n));
  effect_t_.assign(effects_.size(), std::vector<Vec3>(n));
  vbar_.resize(effects_.empty() ? 0 : n);
  wbar_.resize(effects_.empty() ? 0 : n);
  ++rebuilds_;
  partition_stale_ = true;
  dirty_ = false;
}

void System::prepare() {
  if (needs_rebuild()) {
    rebuild();
    forces_consumed_ = false;  // records were permuted or resized
  }
}

void System::compute_forces() {
  prepare();
  if (!forces_consumed_) {  // after advance() the records are already zero
    for (auto& st : particles_.s) st.f = st.t = st.fd = Rec4{};
    std::fill(td_.begin(), td_.end(), Rec4{});
  }
  forces_consumed_ = false;
  KernelContext ctx;
  ctx.L = cell_ ? cell_->L : Vec3::Zero();
  ctx.rate = cell_ ? cell_->rate_prev : Vec3::Zero();
  ctx.dt = dt_;
  ctx.phys_rate = clock_.rate;
  // The cell's boundary work needs the virial while the cell deforms (before or after now).
  ctx.virial = track_virial_ || (cell_ && (cell_->rate_prev.any() || cell_->rate.any()));
  ctx.contact_forces = track_contact_forces_;
  ctx.td = td_.empty() ? nullptr : td_.data();
  sums_ = ForceSums{};
  sums_.has_virial = ctx.virial;
  if (threads_ > 1 && partition_stale_) {
    partition_.build(pairs_, particles_.size(), threads_);
    partition_stale_ = false;
  }
  compute_pair_forces(particle_model_, ctx, pairs_, particles_, sums_,
                      threads_ > 1 ? &partition_ : nullptr);
  compute_wall_forces(wall_model_, ctx, walls_, wall_contacts_, particles_, sums_);

  const EffectContext ectx{time_, clock_, dt_, cell(), has_near_pairs_ ? &near_pairs_ : nullptr};
  for (std::size_t e = 0; e < effects_.size(); ++e) {
    std::fill(effect_f_[e].begin(), effect_f_[e].end(), Vec3::Zero());
    std::fill(effect_t_[e].begin(), effect_t_[e].end(), Vec3::Zero());
    effects_[e]->add_forces(particles_, ectx, effect_f_[e], effect_t_[e]);
    for (std::size_t i = 0; i < particles_.size(); ++i) {
      particles_.s[i].f.set(particles_.force(i) + effect_f_[e][i]);
      particles_.s[i].t.set(particles_.torque(i) + effect_t_[e][i]);
    }
  }
  forces_ready_ = true;
}

void System::advance() {
  if (!forces_ready_) throw Error("System::advance() needs compute_forces() first");
  forces_ready_ = false;
  const double dt = dt_;
  IntegratorInput in;
  in.dt = dt;
  in.alpha = alpha_;
  if (cell_) in.ratio = Vec3::Ones() + cell_->rate * dt;
  in.dashpots = particle_model_.has_dashpots() || wall_model_.has_dashpots();
  in.td = td_.empty() ? nullptr : td_.data();
  in.vbar = vbar_.empty() ? nullptr : vbar_.data();
  in.wbar = wbar_.empty() ? nullptr : wbar_.data();
  in.threads = threads_;
  IntegratorSums out;
  integrate(particles_, in, disp_, out);
  forces_consumed_ = true;
  max_disp2_ = out.max_disp2;
  mean_unbalanced_force_ = out.mean_unbalanced_force;

  // Boundary work and the boundary part of the dashpot work, with the wall (cell) velocity
  // at the whole step, the mean of the velocities before and after it.
  double work = 0, dash_boundary = 0;
  for (auto& w : walls_) {
    if (auto* p = std::get_if<PlaneWall>(&w.shape)) {
      const Vec3 vbar = 0.5 * (p->velocity_prev + p->velocity);
      work -= w.force.dot(vbar) * dt;
      dash_boundary += w.dashpot_force.dot(vbar) * dt;
      p->point += p->velocity * dt;
      p->velocity_prev = p->velocity;
    } else {
      auto& c = std::get<CylinderWall>(w.shape);
      const double rbar = 0.5 * (c.radial_velocity_prev + c.radial_velocity);
      work -= w.radial_force * rbar * dt;
      dash_boundary += w.dashpot_radial_force * rbar * dt;
      c.radius += c.radial_velocity * dt;
      c.radial_velocity_prev = c.radial_velocity;
    }
  }
  if (cell_) {
    const Vec3 rbar = 0.5 * (cell_->rate_prev + cell_->rate);
    for (int a = 0; a < 3; ++a) {
      work -= rbar[a] * sums_.virial(a, a) * dt;
      dash_boundary += rbar[a] * sums_.dashpot_virial[a] * dt;
    }
    cell_->L = cell_->L.cwiseProduct(in.ratio);
    cell_->rate_prev = cell_->rate;
  }

  ledger_.kinetic = out.kinetic;
  ledger_.slip += sums_.slip;
  ledger_.rolling_slip += sums_.rolling_slip;
  ledger_.damping_local += out.local_absorbed;
  ledger_.damping_dashpot += -out.dashpot_power * dt - dash_boundary;
  ledger_.boundary_work += work;
  ledger_.boundary_work_abs += std::abs(work);
  for (std::size_t e = 0; e < effects_.size(); ++e) {
    double power = 0;
    for (std::size_t i = 0; i < particles_.size(); ++i)
      power += effect_f_[e][i].dot(vbar_[i].vec()) + effect_t_[e][i].dot(wbar_[i].vec());
    const double affine = effects_[e]->affine_power() * dt;
    ledger_.effect_work[e].second += power * dt + affine;
    ledger_.boundary_work -= affine;
    ledger_.boundary_work_abs += std::abs(affine);
  }

  time_ += dt;
  clock_.time += clock_.rate * dt;
  ++steps_;
  if (!std::isfinite(out.kinetic))
    throw Error("non-finite state at step " + std::to_string(steps_) + " (t = " + num(time_) +
                " s): kinetic energy = " + num(out.kinetic) +
                " J; the step or the loading is unstable");
}

double System::strain_energy() const {
  double e = 0;
  double h[kMaxHistory];
  auto add = [&](const ContactList& c, const ContactModel& m) {
    for (std::size_t k = 0; k < c.count; ++k) {
      if (!c.touching(k)) continue;
      for (int q = 0; q < c.stride; ++q) h[q] = c.hist(q, k);
      e += m.energy(c.coefficients(k), c.overlap(k), h);
    }
  };
  add(pairs_, particle_model_);
  for (const auto& wc : wall_contacts_) add(wc, wall_model_);
  return e;
}

EnergyLedger System::ledger() const {
  EnergyLedger l = ledger_;
  l.strain = strain_energy();
  return l;
}

void System::reset_ledger() {
  ledger_.strain = strain_energy();
  ledger_.reset();
}

void System::run(long steps) {
  for (long s = 0; s < steps; ++s) step();
}

}  // namespace liq::dem
