#pragma once
// Threads within one replica whose results do not depend on their number, bit for bit.
// The serial pair loop adds each contact's force into both particles' records in contact order.
// Threaded, the contact list is cut into chunks that depend on its length only (chunk_size; the
// slip work and the virial are summed per chunk and the chunks' sums added in chunk order,
// threads or not), each thread takes a run of whole chunks, and:
//  - a particle whose contacts all lie in one thread's run gets its forces added by that thread,
//    in contact order, as the serial loop adds them;
//  - a particle touched by two threads' runs (the seam; a thin layer once particles are sorted
//    in space) gets each contribution written to a slot of its own instead, its slots in
//    contact order, and a gather after the loop adds them in that order.
// So every record is the same sum in the same order whatever the thread count. Two things this
// rests on: the records start at +0 each step, so a sum can never be -0 and the zeros that one
// path adds and the other does not (cleared slots, padding lanes, the spare fourth value) change
// no bit; and the build's -ffp-contract=off, without which the compiler could fuse a
// multiply-add on the direct path and not on the slot path.
#include <cstdint>
#include <vector>

#include "dem/lanes.hpp"
#include "dem/neighbor_list.hpp"
#include "dem/particles.hpp"

namespace liq::dem {

// The chunk of a loop over `n` items: below `one_chunk` items the whole loop is one chunk, so its
// sums are taken in the order of the serial loop of earlier versions and small replicas (too
// small to gain from threads: below 16,384 pairs in the list, ~3,900 spheres at the 4.2 pairs
// per sphere of liq bench's dense packing, and 4,096 particles) keep their bits; above, chunks of 1024 (a
// multiple of kPackWidth) balance the threads. The integrator's chunks follow the particles as
// the pair loop's runs roughly do, so each thread finds its particles in its own cache.
inline constexpr std::size_t kOneChunkContacts = 16384, kOneChunkParticles = 4096;
inline std::size_t chunk_size(std::size_t n, std::size_t one_chunk) {
  return n < one_chunk ? one_chunk : 1024;
}

// One contact's share of a seam particle's records (force, torque, dashpot force and torque).
struct alignas(64) ContactShare {  // whole cache lines: the two threads write neighbouring slots
  Rec4 f, t, fd, td;
};

// Where the pair loop puts a particle's share: slot[2k] (owner i) and slot[2k + 1] (partner j)
// of contact k index `shares`, or are -1 for a particle whose records the thread adds to itself
// (-2 for the padding lanes of the last block, which add nothing).
// A null slot (one thread) means every share goes to the records.
struct Seam {
  const std::int32_t* slot = nullptr;
  ContactShare* shares = nullptr;
  const std::uint8_t* block = nullptr;  // per block of kPackWidth contacts: any seam side in it
  // The seam as block b of contacts sees it: none when no side of the block is a seam one.
  Seam in_block(std::size_t b) const { return slot && block[b] ? *this : Seam{}; }
};

class ThreadPartition {
 public:
  // Splits `pl` for `threads` threads; call again after every rebuild of the list.
  void build(const PairList& pl, std::size_t particles, int threads);
  int threads() const { return threads_; }
  std::size_t chunks() const { return chunks_; }
  std::size_t contacts() const { return contacts_; }  // the list's length at the build
  // Chunks [first_chunk(t), first_chunk(t + 1)) are thread t's.
  std::size_t first_chunk(int t) const { return chunk_begin_[std::size_t(t)]; }
  Seam seam() { return {slot_.data(), shares_.data(), block_.data()}; }
  std::size_t seam_particles() const { return seam_.size(); }
  // Adds the slots of seam particles [begin, end) into their records, in contact order.
  void gather(std::size_t begin, std::size_t end, Particles& p, Rec4* td, bool dashpots) const;

 private:
  int threads_ = 1;
  std::size_t chunks_ = 0, contacts_ = 0;
  std::vector<std::size_t> chunk_begin_;
  std::vector<std::int32_t> slot_;
  std::vector<std::uint8_t> block_;
  std::vector<std::uint32_t> seam_, seam_start_;  // seam particles, their first slot (CSR)
  std::vector<ContactShare> shares_;
};

}  // namespace liq::dem
