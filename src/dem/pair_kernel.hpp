#pragma once
// The contact loop of the engine, written once for any combination of laws and any lane type
// (one contact, or four side by side; lanes.hpp). Per contact, in the fixed slot order of
// DESIGN.md section 3:
//   geometry -> normal spring -> normal dashpot -> clip -> tangential(Fn_spring)
//   -> shear dashpot (off while sliding) -> rolling(Fn_spring)
// Kinematics use the half-step velocities v(t - dt/2), i.e. the motion that led from t - dt to
// t, so the shear spring integrates the real displacement of the contact points. In a
// periodic cell the relative velocity includes the affine part rate_prev * l.
// Besides forces it accumulates the slip work, on request the contact virial sum F (x) l
// (Love-Weber stress), and with dashpots the dashpot forces per particle, which the
// integrator dots with the whole-step velocity to book the exact dashpot work.
#include <type_traits>

#include "dem/contact_model.hpp"
#include "dem/lanes.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/particles.hpp"
#include "dem/thread_partition.hpp"
#include "dem/types.hpp"

namespace liq::dem {

struct KernelContext {
  Vec3 L = Vec3::Zero();       // periodic cell lengths (zero without a cell), m
  Vec3 rate = Vec3::Zero();    // affine strain rate of the step just taken, 1/s
  double dt = 0;               // s
  double phys_rate = 1;        // physical seconds per simulated second (PhysicalClock::rate)
  bool virial = false;         // accumulate the contact virial
  bool contact_forces = false; // store each contact's total normal force (ContactList::fn)
  Rec4* td = nullptr;          // dashpot torque per particle (when a shear dashpot is on)
};

struct ForceSums {
  double slip = 0;                     // J, this step
  double rolling_slip = 0;             // J, this step
  bool has_virial = false;             // virial below was accumulated this step
  Mat3 virial = Mat3::Zero();          // sum over contacts of F_a l_b, N m
  Vec3 dashpot_virial = Vec3::Zero();  // diagonal of the same sum for dashpot forces only
};

// Forwarders that reach a law through its slot interface (one contact at a time), for laws the
// dispatcher has no compiled instance of.
struct AnyNormal {
  static constexpr bool kReadsContactRadius = true;
  static constexpr bool kReadsPreviousOverlap = true;
  const NormalSlotLaw* law;
  double force(const ContactState<double>& s) const { return law->force(s); }
  double tangent_stiffness(const Coeff<double>& c, double d) const {
    return law->tangent_stiffness(c, d);
  }
};
struct AnyDamping {
  const DampingSlotLaw* law;
  double normal(const ContactState<double>& s) const { return law->normal(s); }
  double clip(double fn) const { return law->clip(fn); }
  V3<double> shear(const ContactState<double>& s) const { return law->shear(s); }
};
struct AnyTangential {
  const TangentialSlotLaw* law;
  int history_size() const { return law->history_size(); }
  TangentialResult<double> compute(const ContactState<double>& s, double* h) const {
    return law->compute(s, h);
  }
  double tangent_stiffness(const Coeff<double>& c, double d) const {
    return law->tangent_stiffness(c, d);
  }
};
struct AnyRolling {
  static constexpr bool kActive = true;
  const RollingSlotLaw* law;
  int history_size() const { return law->history_size(); }
  RollingResult<double> compute(const ContactState<double>& s, double* h) const {
    return law->compute(s, h);
  }
};

// Whether a law reads ContactState::contact_radius (a sqrt per contact, skipped otherwise).
template <class Law>
constexpr bool reads_contact_radius() {
  if constexpr (requires { Law::kReadsContactRadius; })
    return Law::kReadsContactRadius;
  else
    return false;
}

// Whether a law's tangent stiffness is its pair constant (kn or ks) at every overlap, so that
// dashpots need no rescaling.
template <class Law>
constexpr bool constant_stiffness() {
  if constexpr (requires { Law::kConstantStiffness; })
    return Law::kConstantStiffness;
  else
    return false;
}

template <class Law>
constexpr bool reads_previous_overlap() {
  if constexpr (requires { Law::kReadsPreviousOverlap; })
    return Law::kReadsPreviousOverlap;
  else
    return false;
}

template <class N, class D, class Tg, class R>
struct Laws {  // copies: laws are small value types
  using Rolling = R;
  N normal;
  D damping;
  Tg tangential;
  R rolling;
  static constexpr bool kContactRadius = reads_contact_radius<N>() || reads_contact_radius<D>() ||
                                         reads_contact_radius<Tg>() || reads_contact_radius<R>();
  static constexpr bool kPreviousOverlap =
      reads_previous_overlap<N>() || reads_previous_overlap<D>() ||
      reads_previous_overlap<Tg>() || reads_previous_overlap<R>();
  // History values per contact, known at compile time for concrete laws (-1: ask at run time).
  static constexpr int static_history() {
    if constexpr (requires { std::integral_constant<int, Tg::history_size()>{}; } &&
                  requires { std::integral_constant<int, R::history_size()>{}; })
      return Tg::history_size() + R::history_size();
    else
      return -1;
  }
};

template <class T>
struct ContactOut {
  V3<T> force;       // total force on j (or on the wall), N
  V3<T> tangent;     // its tangential part (springs and dashpot), N
  V3<T> moment;      // rolling moment on j, N m
  V3<T> dash;        // dashpot part of `force`, N
  V3<T> dash_shear;  // shear dashpot force, N
  T fn;              // total normal force along n, N
  T slip;            // friction work, J
  T rolling_slip;    // rolling-friction work, J
};

// One contact (or a pack of them) given its geometry: overlap d > 0 where `touch`, unit
// normal n from i to j, relative velocity of j's contact point against i's, and the spins.
// Lanes without contact come out with zero force and zero history.
template <bool kNormalDash, bool kShearDash, class T, class Lw>
LIQ_INLINE ContactOut<T> contact_response(const Lw& laws, const Coeff<T>& c, const T& d,
                                      const T& d_prev, const V3<T>& n, const V3<T>& vrel,
                                      const V3<T>& spin_sum, const V3<T>& dspin, double dt,
                                      double phys_rate, T* h, int history_size,
                                      const MaskOf<T>& touch) {
  const T zero = splat<T>(0);
  ContactOut<T> o;
  ContactState<T> s;
  s.c = c;
  s.overlap = d;
  s.overlap_prev = d_prev;
  s.n = n;
  s.dt = dt;
  s.phys_rate = phys_rate;
  s.vn = dot(vrel, n);
  s.vt = vrel - s.vn * n;
  s.dus = dt * s.vt;
  s.twist = (0.5 * dt) * dot(spin_sum, n);
  s.dtheta = dt * dspin;
  s.contact_radius = zero;
  if constexpr (Lw::kContactRadius) s.contact_radius = lane_sqrt(c.rbar * d);
  s.fn_spring = laws.normal.force(s);
  s.kn_tangent = laws.normal.tangent_stiffness(c, d);
  s.ks_tangent = laws.tangential.tangent_stiffness(c, d);
  s.dash_n_scale = splat<T>(1);
  s.dash_s_scale = splat<T>(1);
  using N = std::decay_t<decltype(laws.normal)>;
  using Tg = std::decay_t<decltype(laws.tangential)>;
  if constexpr (kNormalDash && !constant_stiffness<N>())
    s.dash_n_scale = lane_sqrt(s.kn_tangent / (c.kn > zero ? c.kn : splat<T>(1)));
  if constexpr (kShearDash && !constant_stiffness<Tg>())
    s.dash_s_scale = lane_sqrt(s.ks_tangent / (c.ks > zero ? c.ks : splat<T>(1)));
  const T fs = s.fn_spring;
  T fn = fs;
  if constexpr (kNormalDash) fn = laws.damping.clip(fs + laws.damping.normal(s));
  const auto tg = laws.tangential.compute(s, h);
  V3<T> tangent = tg.fs;
  o.dash_shear = zero3<T>();
  if constexpr (kShearDash) {
    o.dash_shear = select(tg.sliding, zero3<T>(), laws.damping.shear(s));
    tangent = tangent + o.dash_shear;
  }
  o.moment = zero3<T>();
  o.rolling_slip = zero;
  if constexpr (Lw::Rolling::kActive) {
    const auto ro = laws.rolling.compute(s, h + laws.tangential.history_size());
    o.moment = select(touch, ro.moment, zero3<T>());
    o.rolling_slip = touch ? ro.slip : zero;
  }
  for (int q = 0; q < history_size; ++q) h[q] = touch ? h[q] : zero;
  o.fn = touch ? fn : zero;
  o.tangent = select(touch, tangent, zero3<T>());
  o.dash_shear = select(touch, o.dash_shear, zero3<T>());
  o.force = o.fn * n + o.tangent;
  o.dash = (o.fn - (touch ? fs : zero)) * n + o.dash_shear;
  o.slip = touch ? tg.slip : zero;
  return o;
}

template <class T>
inline MaskOf<T> valid_lanes(std::size_t k, std::size_t count);
template <>
inline bool valid_lanes<double>(std::size_t, std::size_t) {
  return true;
}
template <>
inline PackMask valid_lanes<Pack>(std::size_t k, std::size_t count) {
  const double left = double(count - k);
  return Pack{0, 1, 2, 3} < splat<Pack>(left);
}

// One particle's share of a contact: force f, torque t, dashpot force fd and torque td, added
// into its records, or into its slot when it is a seam particle of a threaded loop
// (thread_partition.hpp). `side` is 2k for the owner of contact k, 2k + 1 for the partner.
template <bool kDash, bool kShearDash, class V>
LIQ_INLINE void add_share(ParticleState& s, Rec4* td, const Seam& seam, std::size_t side,
                          const V& f, const V& t, const V& fd, const V& tdv) {
  if (seam.slot) {
    const std::int32_t q = seam.slot[side];
    if (q < -1) return;  // a padding lane
    if (q >= 0) {
      ContactShare& c = seam.shares[q];
      set_record(c.f, f);
      set_record(c.t, t);
      if constexpr (kDash) set_record(c.fd, fd);
      if constexpr (kShearDash) set_record(c.td, tdv);
      return;
    }
  }
  add_record(s.f, f);
  add_record(s.t, t);
  if constexpr (kDash) add_record(s.fd, fd);
  if constexpr (kShearDash) add_record(*td, tdv);
}

// Zeroes the seam slots of contacts [k, k + w), which add nothing this step.
LIQ_INLINE void clear_shares(const Seam& all, std::size_t k, std::size_t w) {
  const Seam seam = all.in_block(k / kPackWidth);
  if (!seam.slot) return;
  for (std::size_t side = 2 * k; side < 2 * (k + w); ++side)
    if (const std::int32_t q = seam.slot[side]; q >= 0) seam.shares[q] = ContactShare{};
}

// Adds the contact's force F (on j; -F on i), torques -r_i*q - M on i and M - r_j*q on j
// (q = n x tangential force, M the rolling moment on j), and the dashpot force D and torque
// arm qd into the particle records (or the seam's slots). k is the contact's index.
template <bool kDash, bool kShearDash, bool kMoment>
LIQ_INLINE void scatter_pair(Particles& p, const KernelContext& ctx, const Seam& all,
                             std::size_t k, const std::uint32_t* I, const std::uint32_t* J,
                             const V3<double>& F, const V3<double>& q, const V3<double>& M,
                             const V3<double>& D, const V3<double>& qd) {
  const Seam seam = all.in_block(k / kPackWidth);
  const double ri = p.radius(I[0]), rj = p.radius(J[0]);
  const V3<double> ti = kMoment ? -(ri * q) - M : -(ri * q);
  const V3<double> tj = kMoment ? M - rj * q : -(rj * q);
  Rec4* tdi = kShearDash ? &ctx.td[I[0]] : nullptr;
  Rec4* tdj = kShearDash ? &ctx.td[J[0]] : nullptr;
  add_share<kDash, kShearDash>(p.s[I[0]], tdi, seam, 2 * k, -F, ti, -D, -(ri * qd));
  add_share<kDash, kShearDash>(p.s[J[0]], tdj, seam, 2 * k + 1, F, tj, D, -(rj * qd));
}
template <bool kDash, bool kShearDash, bool kMoment>
LIQ_INLINE void scatter_pair(Particles& p, const KernelContext& ctx, const Seam& all,
                             std::size_t k0, const std::uint32_t* I, const std::uint32_t* J,
                             const V3<Pack>& F, const V3<Pack>& q, const V3<Pack>& M,
                             const V3<Pack>& D, const V3<Pack>& qd) {
  const Seam seam = all.in_block(k0 / kPackWidth);
  Pack f4[4], q4[4], m4[4], d4[4], qd4[4];
  const Pack zero{0, 0, 0, 0};
  lanes_to_records(F, f4);
  lanes_to_records(q, q4);
  if constexpr (kMoment) lanes_to_records(M, m4);
  if constexpr (kDash) lanes_to_records(D, d4);
  if constexpr (kShearDash) lanes_to_records(qd, qd4);
  for (int k = 0; k < kPackWidth; ++k) {
    const std::uint32_t i = I[k], j = J[k];
    ParticleState& si = p.s[i];
    ParticleState& sj = p.s[j];
    const Pack ri = splat<Pack>(si.x.a[3]), rj = splat<Pack>(sj.x.a[3]);
    Pack ti, tj;
    if constexpr (kMoment) {
      ti = -(ri * q4[k]) - m4[k];
      tj = m4[k] - rj * q4[k];
    } else {
      ti = -(ri * q4[k]);
      tj = -(rj * q4[k]);
    }
    const Pack di = kDash ? -d4[k] : zero, dj = kDash ? d4[k] : zero;
    const Pack tdi = kShearDash ? -(ri * qd4[k]) : zero, tdj = kShearDash ? -(rj * qd4[k]) : zero;
    Rec4* tdri = kShearDash ? &ctx.td[i] : nullptr;
    Rec4* tdrj = kShearDash ? &ctx.td[j] : nullptr;
    add_share<kDash, kShearDash>(si, tdri, seam, 2 * (k0 + std::size_t(k)), -f4[k], ti, di, tdi);
    add_share<kDash, kShearDash>(sj, tdrj, seam, 2 * (k0 + std::size_t(k)) + 1, f4[k], tj, dj, tdj);
  }
}

template <class T>
LIQ_INLINE T image_lanes(const std::int8_t* img);
template <>
LIQ_INLINE double image_lanes<double>(const std::int8_t* img) {
  return img[0];
}
template <>
LIQ_INLINE Pack image_lanes<Pack>(const std::int8_t* img) {
  return Pack{double(img[0]), double(img[1]), double(img[2]), double(img[3])};
}

// Contacts [k_begin, k_end) (whole blocks), their slip work and virial added into `sums`.
template <class T, bool kNormalDash, bool kShearDash, class Lw>
void pair_kernel(const Lw& laws, const KernelContext& ctx, PairList& pl, Particles& p,
                 ForceSums& sums, std::size_t k_begin, std::size_t k_end, const Seam& seam) {
  constexpr std::size_t W = std::is_same_v<T, double> ? 1 : kPackWidth;
  const T zero = splat<T>(0);
  constexpr int kH = Lw::static_history();
  const int H = kH >= 0 ? kH : pl.stride;  // a constant for compiled laws: h[] stays in registers
  // Constants outside the main block are loaded only by laws that may use them.
  constexpr bool kExtra = Lw::Rolling::kActive || kH < 0 || Lw::kContactRadius;
  const bool periodic = ctx.L.x() > 0;
  const bool deforming = ctx.rate.any();
  const V3<T> rate = splat3<T>(ctx.rate), L = splat3<T>(ctx.L);
  const double dt = ctx.dt;
  T slip = zero, rolling_slip = zero;
  T vir[9] = {zero, zero, zero, zero, zero, zero, zero, zero, zero};
  V3<T> dvir = zero3<T>();

  for (std::size_t k = k_begin; k < k_end; k += W) {
    ContactBlock& B = pl.blocks[k / kPackWidth];
    const ContactExtra& E = pl.extra[k / kPackWidth];
    const std::size_t q = k % kPackWidth;  // lane of a single contact (0 for a pack)
    double* hist = &pl.history[(k / kPackWidth) * std::size_t(H) * kPackWidth + q];
    const std::uint32_t* I = &B.i[q];
    const std::uint32_t* J = &B.j[q];
    V3<T> xi, xj;
    T ri, rj;
    const Rec4* state = &p.s[0].x;
    load_records(state, kStateStride, I, xi, ri);
    load_records(state, kStateStride, J, xj, rj);
    V3<T> l = xj - xi;
    if (periodic) {
      l.x = l.x + image_lanes<T>(&B.image[0][q]) * L.x;
      l.y = l.y + image_lanes<T>(&B.image[1][q]) * L.y;
      l.z = l.z + image_lanes<T>(&B.image[2][q]) * L.z;
    }
    const T r2 = dot(l, l);
    const T rs = ri + rj;
    const auto touch = (r2 < rs * rs) & valid_lanes<T>(k, pl.count);
    if (!any_lane(touch)) {
      clear_shares(seam, k, W);  // the gather adds these slots: they must hold this step's zero
      // Contact(s) just ended, or never began: the springs forget.
      for (std::size_t w = q; w < q + W; ++w) {
        if (B.overlap[w] <= 0) continue;
        B.overlap[w] = 0;
        for (int s = 0; s < H; ++s) hist[s * kPackWidth + (w - q)] = 0;
      }
      continue;
    }
    const T dist = lane_sqrt(touch ? r2 : splat<T>(1));
    const V3<T> n = select(touch, (1.0 / dist) * l, zero3<T>());
    const T d = touch ? rs - dist : zero;
    V3<T> vi, vj, wi, wj;
    T pad;
    load_records(&p.s[0].v, kStateStride, I, vi, pad);
    load_records(&p.s[0].v, kStateStride, J, vj, pad);
    load_records(&p.s[0].w, kStateStride, I, wi, pad);
    load_records(&p.s[0].w, kStateStride, J, wj, pad);
    V3<T> vrel = vj - vi - cross(ri * wi + rj * wj, n);
    if (deforming) vrel = vrel + V3<T>{rate.x * l.x, rate.y * l.y, rate.z * l.z};
    vrel = select(touch, vrel, zero3<T>());  // lanes out of contact stay still: no false slip
    Coeff<T> c{load_lanes(&B.kn[q], zero), load_lanes(&B.ks[q], zero),
               load_lanes(&B.cn[q], zero), zero, zero, zero};
    if constexpr (kShearDash) c.cs = load_lanes(&E.cs[q], zero);
    if constexpr (kExtra) {
      c.cs = load_lanes(&E.cs[q], zero);
      c.kr = load_lanes(&E.kr[q], zero);
      c.rbar = load_lanes(&E.rbar[q], zero);
    }
    T h[kMaxHistory];
    for (int s = 0; s < H; ++s) h[s] = load_lanes(&hist[s * kPackWidth], zero);
    T d_prev = zero;
    if constexpr (Lw::kPreviousOverlap) d_prev = load_lanes(&B.overlap[q], zero);
    const auto o = contact_response<kNormalDash, kShearDash>(laws, c, d, d_prev, n, vrel,
                                                            wi + wj, wj - wi, dt, ctx.phys_rate,
                                                            h, H, touch);
    for (int s = 0; s < H; ++s) store_lanes(&hist[s * kPackWidth], h[s]);
    store_lanes(&B.overlap[q], d);
    if (ctx.contact_forces) store_lanes(&pl.fn[k], o.fn);
    slip = slip + o.slip;
    if constexpr (Lw::Rolling::kActive) rolling_slip = rolling_slip + o.rolling_slip;

    // Scatter: force on j, its reaction on i; torques from the tangential force and the rolling
    // moment; dashpot forces for the ledger. One transpose per quantity, then one pass per lane.
    const V3<T> qt = cross(n, o.tangent);
    const V3<T> qd = kShearDash ? cross(n, o.dash_shear) : zero3<T>();
    if (ctx.virial && (kNormalDash || kShearDash))
      dvir = dvir + V3<T>{o.dash.x * l.x, o.dash.y * l.y, o.dash.z * l.z};
    scatter_pair<kNormalDash || kShearDash, kShearDash, Lw::Rolling::kActive>(
        p, ctx, seam, k, I, J, o.force, qt, o.moment, o.dash, qd);
    if (ctx.virial) {
      const T F[3] = {o.force.x, o.force.y, o.force.z};
      const T Bv[3] = {l.x, l.y, l.z};
      for (int a = 0; a < 3; ++a)
        for (int b = 0; b < 3; ++b) vir[3 * a + b] = vir[3 * a + b] + F[a] * Bv[b];
    }
  }
  sums.slip += sum_lanes(slip);
  if constexpr (Lw::Rolling::kActive) sums.rolling_slip += sum_lanes(rolling_slip);
  for (int a = 0; a < 3; ++a)
    for (int b = 0; b < 3; ++b) sums.virial(a, b) += sum_lanes(vir[3 * a + b]);
  sums.dashpot_virial += Vec3(sum_lanes(dvir.x), sum_lanes(dvir.y), sum_lanes(dvir.z));
}

}  // namespace liq::dem
