#include "dem/thread_partition.hpp"

#include <algorithm>
#include <cstring>

namespace liq::dem {

void ThreadPartition::build(const PairList& pl, std::size_t particles, int threads) {
  threads_ = std::max(1, threads);
  const std::size_t chunk = chunk_size(pl.count, kOneChunkContacts);
  chunks_ = (pl.count + chunk - 1) / chunk;
  contacts_ = pl.count;
  chunk_begin_.assign(std::size_t(threads_) + 1, 0);
  for (int t = 0; t <= threads_; ++t)
    chunk_begin_[std::size_t(t)] = chunks_ * std::size_t(t) / std::size_t(threads_);
  seam_.clear();
  seam_start_.assign(1, 0);
  shares_.clear();
  block_.clear();
  slot_.clear();
  if (threads_ == 1 || chunks_ < 2) return;  // the pair loop runs serially: nothing to split
  // Padding lanes of the last block (k >= count) add nothing: -2, skipped.
  slot_.assign(2 * pl.capacity(), -2);
  std::fill(slot_.begin(), slot_.begin() + std::ptrdiff_t(2 * pl.count), -1);

  // The threads whose runs touch each particle: lowest and highest.
  constexpr std::int32_t kNone = -1;
  std::vector<std::int32_t> lo(particles, kNone), hi(particles, kNone);
  auto touch = [&](std::uint32_t i, std::int32_t t) {
    if (lo[i] == kNone || t < lo[i]) lo[i] = t;
    if (hi[i] == kNone || t > hi[i]) hi[i] = t;
  };
  for (int t = 0; t < threads_; ++t) {
    const std::size_t k0 = chunk_begin_[std::size_t(t)] * chunk;
    const std::size_t k1 = std::min(pl.count, chunk_begin_[std::size_t(t) + 1] * chunk);
    for (std::size_t k = k0; k < k1; ++k) {
      touch(pl.i(k), t);
      touch(pl.j(k), t);
    }
  }
  // Seam particles and their slot counts, then slots in contact order per particle.
  std::vector<std::uint32_t> next(particles, 0);
  std::vector<std::uint32_t> count(particles, 0);
  for (std::size_t k = 0; k < pl.count; ++k) {
    if (lo[pl.i(k)] != hi[pl.i(k)]) ++count[pl.i(k)];
    if (lo[pl.j(k)] != hi[pl.j(k)]) ++count[pl.j(k)];
  }
  std::uint32_t total = 0;
  for (std::uint32_t i = 0; i < particles; ++i) {
    if (lo[i] == hi[i]) continue;
    seam_.push_back(i);
    next[i] = total;
    total += count[i];
    seam_start_.push_back(total);
  }
  for (std::size_t k = 0; k < pl.count; ++k) {
    const std::uint32_t i = pl.i(k), j = pl.j(k);
    if (lo[i] != hi[i]) slot_[2 * k] = std::int32_t(next[i]++);
    if (lo[j] != hi[j]) slot_[2 * k + 1] = std::int32_t(next[j]++);
  }
  shares_.assign(total, ContactShare{});
  block_.assign(pl.blocks.size(), 0);
  for (std::size_t k = 0; k < pl.count; ++k)
    if (slot_[2 * k] >= 0 || slot_[2 * k + 1] >= 0) block_[k / kPackWidth] = 1;
  // The last block's padding lanes (slot -2) must be skipped: mark it for the checked path.
  if (pl.count % kPackWidth) block_[pl.count / kPackWidth] = 1;
}

void ThreadPartition::gather(std::size_t begin, std::size_t end, Particles& p, Rec4* td,
                             bool dashpots) const {
  for (std::size_t s = begin; s < end; ++s) {
    ParticleState& st = p.s[seam_[s]];
    for (std::uint32_t q = seam_start_[s]; q < seam_start_[s + 1]; ++q) {
      const ContactShare& c = shares_[q];
      add_record(st.f, record_pack(c.f));
      add_record(st.t, record_pack(c.t));
      if (dashpots) add_record(st.fd, record_pack(c.fd));
      if (td) add_record(td[seam_[s]], record_pack(c.td));
    }
  }
}

}  // namespace liq::dem
