#pragma once
// A digest of a packing: every particle's centre and radius, in insertion-id order, hashed
// bit for bit. Two replicas with equal digests started from the identical packing (the
// ensemble's common random numbers are checked this way).
#include <string>

#include "dem/particles.hpp"

namespace liq::measure {

std::string packing_digest(const dem::Particles& p);  // 16 hex digits

}  // namespace liq::measure
