#pragma once
// The laws the contact loop is compiled for, in lanes, per slot. Every combination of one law
// from each list gets a four-lane instance (contact_forces.cpp expands the product); a model
// with any other law runs one contact at a time through the slot interfaces. A shipped law
// joins its slot's list here.
#include "dem/models/damping_viscous.hpp"
#include "dem/models/normal_hertz.hpp"
#include "dem/models/normal_linear.hpp"
#include "dem/models/rolling_linear.hpp"
#include "dem/models/rolling_none.hpp"
#include "dem/models/tangential_coulomb.hpp"
#include "dem/models/tangential_mindlin.hpp"
#include "dem/models/tangential_rate.hpp"

namespace liq::dem {

template <class... Laws>
struct LawList {};

using LaneNormalLaws = LawList<LinearNormal, HertzNormal>;
using LaneDampingLaws = LawList<ViscousDamping>;
using LaneTangentialLaws = LawList<CoulombTangential, MindlinTangential, RateTangential>;
using LaneRollingLaws = LawList<NoRolling, LinearRolling>;

}  // namespace liq::dem
