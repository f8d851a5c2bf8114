#pragma once
// Lane types for the contact loop. A contact law is written once as a template over its number
// type T: either `double` (one contact) or `Pack` (four contacts side by side in SIMD lanes,
// GCC/Clang vector extensions, AVX2 where the target has it). The same source works for both
// because arithmetic, comparisons and `mask ? a : b` act lane by lane on a Pack; the few
// things that differ (sqrt, splat, loads) are overloaded here.
//
// Why not Eigen here: Eigen's fixed 3-vectors split into a 2-lane packet plus a scalar, and the
// per-contact loop spent most of its time shuffling. Laying four contacts across the lanes
// instead gave 2.5x the throughput (bench/README.md). Eigen stays the vector type elsewhere.
#include <cmath>
#include <cstdint>
#include <cstring>

#include "dem/types.hpp"

// The contact loop passes packs of 3-vectors by value; they must never leave registers.
#define LIQ_INLINE inline __attribute__((always_inline))

namespace liq::dem {

using Pack = double __attribute__((vector_size(32)));
using PackMask = decltype(Pack{} < Pack{});  // lane-wise comparison result
inline constexpr int kPackWidth = 4;

// A 3-vector stored in 4 doubles (the fourth is free for a scalar that travels with it, e.g.
// the radius beside a position), so that one aligned load brings a whole record.
struct alignas(32) Rec4 {
  double a[4] = {0, 0, 0, 0};
  Vec3 vec() const { return Vec3(a[0], a[1], a[2]); }
  void set(const Vec3& v) {
    a[0] = v.x();
    a[1] = v.y();
    a[2] = v.z();
  }
};

// ---- scalar helpers, overloaded for double and Pack
LIQ_INLINE double lane_sqrt(double x) { return std::sqrt(x); }
LIQ_INLINE Pack lane_sqrt(const Pack& x) {
  Pack r;
  for (int q = 0; q < kPackWidth; ++q) r[q] = __builtin_sqrt(x[q]);  // -> one vsqrtpd
  return r;
}
template <class T>
LIQ_INLINE T splat(double s);
template <>
LIQ_INLINE double splat<double>(double s) {
  return s;
}
template <>
LIQ_INLINE Pack splat<Pack>(double s) {
  return Pack{s, s, s, s};
}
template <class T>
using MaskOf = decltype(T{} < T{});

LIQ_INLINE bool any_lane(bool m) { return m; }
LIQ_INLINE bool any_lane(const PackMask& m) {
  return (m[0] | m[1] | m[2] | m[3]) != 0;
}
LIQ_INLINE double sum_lanes(double x) { return x; }
LIQ_INLINE double sum_lanes(const Pack& x) { return (x[0] + x[1]) + (x[2] + x[3]); }

// ---- a 3-vector of lanes
template <class T>
struct V3 {
  T x, y, z;
};
template <class T>
LIQ_INLINE V3<T> operator+(const V3<T>& a, const V3<T>& b) {
  return {a.x + b.x, a.y + b.y, a.z + b.z};
}
template <class T>
LIQ_INLINE V3<T> operator-(const V3<T>& a, const V3<T>& b) {
  return {a.x - b.x, a.y - b.y, a.z - b.z};
}
template <class T>
LIQ_INLINE V3<T> operator-(const V3<T>& a) {
  return {-a.x, -a.y, -a.z};
}
template <class T, class S>
LIQ_INLINE V3<T> operator*(const S& s, const V3<T>& a) {
  return {s * a.x, s * a.y, s * a.z};
}
template <class T>
LIQ_INLINE T dot(const V3<T>& a, const V3<T>& b) {
  return a.x * b.x + a.y * b.y + a.z * b.z;
}
template <class T>
LIQ_INLINE V3<T> cross(const V3<T>& a, const V3<T>& b) {
  return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T, class M>
LIQ_INLINE V3<T> select(const M& m, const V3<T>& a, const V3<T>& b) {
  return {m ? a.x : b.x, m ? a.y : b.y, m ? a.z : b.z};
}
template <class T>
LIQ_INLINE V3<T> zero3() {
  return {splat<T>(0), splat<T>(0), splat<T>(0)};
}
template <class T>
LIQ_INLINE V3<T> splat3(const Vec3& v) {
  return {splat<T>(v.x()), splat<T>(v.y()), splat<T>(v.z())};
}
LIQ_INLINE Vec3 to_vec3(const V3<double>& v) { return Vec3(v.x, v.y, v.z); }

// ---- contiguous loads and stores of `width` values
LIQ_INLINE double load_lanes(const double* p, double) { return *p; }
LIQ_INLINE Pack load_lanes(const double* p, const Pack&) {
  Pack r;
  std::memcpy(&r, p, sizeof r);
  return r;
}
LIQ_INLINE void store_lanes(double* p, double v) { *p = v; }
LIQ_INLINE void store_lanes(double* p, const Pack& v) { std::memcpy(p, &v, sizeof v); }

// ---- records <-> lanes (4x4 transposes for a Pack); record k sits at rec[idx[k] * stride]
LIQ_INLINE void load_records(const Rec4* rec, std::size_t stride, const std::uint32_t* idx,
                             V3<double>& v, double& w) {
  const Rec4& r = rec[idx[0] * stride];
  v = {r.a[0], r.a[1], r.a[2]};
  w = r.a[3];
}
LIQ_INLINE void load_records(const Rec4* rec, std::size_t stride, const std::uint32_t* idx,
                             V3<Pack>& v, Pack& w) {
  Pack r0, r1, r2, r3;
  std::memcpy(&r0, rec[idx[0] * stride].a, 32);
  std::memcpy(&r1, rec[idx[1] * stride].a, 32);
  std::memcpy(&r2, rec[idx[2] * stride].a, 32);
  std::memcpy(&r3, rec[idx[3] * stride].a, 32);
  const Pack t0 = __builtin_shufflevector(r0, r1, 0, 4, 2, 6);
  const Pack t1 = __builtin_shufflevector(r0, r1, 1, 5, 3, 7);
  const Pack t2 = __builtin_shufflevector(r2, r3, 0, 4, 2, 6);
  const Pack t3 = __builtin_shufflevector(r2, r3, 1, 5, 3, 7);
  v.x = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
  v.y = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
  v.z = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
  w = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
}
// Lane q of v as a record-shaped Pack (fourth value 0), for adding into a Rec4.
LIQ_INLINE void lanes_to_records(const V3<Pack>& v, Pack out[4]) {
  const Pack zero{0, 0, 0, 0};
  const Pack t0 = __builtin_shufflevector(v.x, v.y, 0, 4, 2, 6);
  const Pack t1 = __builtin_shufflevector(v.x, v.y, 1, 5, 3, 7);
  const Pack t2 = __builtin_shufflevector(v.z, zero, 0, 4, 2, 6);
  const Pack t3 = __builtin_shufflevector(v.z, zero, 1, 5, 3, 7);
  out[0] = __builtin_shufflevector(t0, t2, 0, 1, 4, 5);
  out[1] = __builtin_shufflevector(t1, t3, 0, 1, 4, 5);
  out[2] = __builtin_shufflevector(t0, t2, 2, 3, 6, 7);
  out[3] = __builtin_shufflevector(t1, t3, 2, 3, 6, 7);
}
LIQ_INLINE void add_record(Rec4& r, const Pack& v) {
  Pack x;
  std::memcpy(&x, r.a, 32);
  x += v;
  std::memcpy(r.a, &x, 32);
}
LIQ_INLINE void add_record(Rec4& r, const V3<double>& v) {  // x, y, z only
  r.a[0] += v.x;
  r.a[1] += v.y;
  r.a[2] += v.z;
}
LIQ_INLINE Pack record_pack(const Rec4& r) {
  Pack x;
  std::memcpy(&x, r.a, 32);
  return x;
}
LIQ_INLINE void set_record(Rec4& r, const Pack& v) { std::memcpy(r.a, &v, 32); }
LIQ_INLINE void set_record(Rec4& r, const V3<double>& v) {  // fourth value 0
  r.a[0] = v.x;
  r.a[1] = v.y;
  r.a[2] = v.z;
  r.a[3] = 0;
}

}  // namespace liq::dem
