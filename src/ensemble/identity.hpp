#pragma once
// Seeds and ids (DESIGN.md section 5). A packing's seed depends only on the study seed, the
// packing index and the inputs that draw the particle cloud, so every condition of a study
// (loading, density target, micro-parameters) starts from the same packings: common random
// numbers. A replica's id hashes every resolved input that changes its numbers, plus the code
// version: equal ids are the same computation, run once.
#include <cstdint>
#include <string>

#include "io/replica_spec.hpp"

namespace liq::ensemble {

// The specimen-generation inputs as canonical text: geometry, size, grading, size scale,
// preparation method (not the density target and not the contact parameters: those act on the
// same cloud of particles).
std::string generation_inputs(const io::ReplicaSpec& spec);

// In [0, 2^62), the range of specimen.seed.
std::uint64_t packing_seed(long study_seed, long packing, const std::string& generation_inputs);

// 16 hex digits. The physical loading rate (a sine wave's frequency, a monotonic test's strain
// rate) is left out unless a part of the material reads the physical clock: the simulated
// loading period is set by the specimen (time scaling, DESIGN.md section 4), so without such a
// part two frequencies give the same numbers.
std::string replica_id(const io::ReplicaSpec& spec);
// Whether any part of the replica (a contact law of its material, its drainage law) reads the
// physical clock.
bool reads_physical_clock(const io::ReplicaSpec& spec);

}  // namespace liq::ensemble
