#pragma once
// Rigid boundaries: infinite planes and an inner cylinder (the specimen's lateral boundary;
// particles inside, axis along z). A controller may set the velocity before every step (the
// servo of the lab); the previous velocity is kept for the contact kinematics, which need the
// motion that brought the wall where it is.
#include <string>
#include <variant>

#include "dem/types.hpp"

namespace liq::dem {

struct PlaneWall {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // unit, pointing into the particle side
  Vec3 velocity = Vec3::Zero();       // m/s, for the coming step
  Vec3 velocity_prev = Vec3::Zero();  // m/s, of the step just taken
};

struct CylinderWall {
  Vec3 centre = Vec3::Zero();  // a point on the axis (the axis is parallel to z)
  double radius = 1;           // m
  double radial_velocity = 0;       // dR/dt for the coming step, m/s
  double radial_velocity_prev = 0;  // dR/dt of the step just taken, m/s
};

struct Wall {
  std::string name;
  std::variant<PlaneWall, CylinderWall> shape;

  // Read-outs of the last force evaluation:
  Vec3 force = Vec3::Zero();  // force of the particles on the wall, N
  double radial_force = 0;    // cylinder: outward total of the normal forces, N
  int contacts = 0;           // particles touching the wall

  // Bookkeeping for the energy ledger (dashpot part of the forces above):
  Vec3 dashpot_force = Vec3::Zero();
  double dashpot_radial_force = 0;
};

}  // namespace liq::dem
