#pragma once
// Vector types used throughout the engine: SI units everywhere (m, kg, s, N, Pa).
#include <Eigen/Core>
#include <Eigen/Geometry>  // cross products

namespace liq::dem {
using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
}  // namespace liq::dem
