#pragma once
// Carries an incremental contact vector (a shear force, a rolling moment) from the last
// step's tangent plane into this one: drop its normal part, turn it with the pair's common
// spin about n, and restore its magnitude, since a rotation stores or frees no energy.
#include "dem/lanes.hpp"

namespace liq::dem {

template <class T>
LIQ_INLINE V3<T> rotate_into_tangent_plane(V3<T> f, const V3<T>& n, const T& twist) {
  const T zero = splat<T>(0), one = splat<T>(1);
  const T old2 = dot(f, f);
  f = f - dot(f, n) * n;
  f = f + twist * cross(n, f);
  const T new2 = dot(f, f);
  // Rescale to the old magnitude: sqrt(1 + e) with e = old2/new2 - 1 of order (w*dt)^2, by
  // its series, exact to round-off (error e^3/16 < 1e-16) while |e| < 1e-5, else sqrt.
  const auto rotated = new2 > zero;  // no history: nothing to rescale
  const T e = rotated ? old2 / (rotated ? new2 : one) - one : zero;
  T rescale = one + e * (0.5 - 0.125 * e);
  const auto big = (e > splat<T>(1e-5)) | (e < splat<T>(-1e-5));
  if (any_lane(big)) rescale = big ? lane_sqrt(one + e) : rescale;
  return rescale * f;
}

}  // namespace liq::dem
