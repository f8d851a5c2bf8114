#pragma once
// Contact force evaluation for particle pairs and wall contacts: picks the compiled contact
// loop for the configured laws (pair_kernel.hpp) and runs the wall loops.
#include <vector>

#include "dem/contact_model.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/pair_kernel.hpp"
#include "dem/thread_partition.hpp"
#include "dem/walls.hpp"

namespace liq::dem {

// Whether the four-lane contact loop is compiled for the model's laws (models/lane_laws.hpp);
// otherwise pairs run one contact at a time, a few times slower.
bool lane_path_covers(const ContactModel& model);

// With `threads` (built for `pairs` since its last rebuild), on that many threads with the same
// bits as one (thread_partition.hpp).
void compute_pair_forces(const ContactModel& model, const KernelContext& ctx, PairList& pairs,
                         Particles& p, ForceSums& sums, ThreadPartition* threads = nullptr);

void compute_wall_forces(const ContactModel& model, const KernelContext& ctx,
                         std::vector<Wall>& walls, std::vector<WallContacts>& contacts,
                         Particles& p, ForceSums& sums);

}  // namespace liq::dem
