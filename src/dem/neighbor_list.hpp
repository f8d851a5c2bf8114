#pragma once
// Cell list + Verlet list with a skin (DESIGN.md section 3, "performance shape").
// Contacts are stored in blocks of four (one per SIMD lane), so the contact loop reads four
// contacts with one load per field from a single stream. Pairs are sorted by owner, and
// within chunks of owners those in contact at the build come first. A pair stores its owner i,
// its partner j, the periodic image of j (so the per-step loop does no
// minimum-image arithmetic), its constants (derived once here) and its contact history.
// History is carried across rebuilds by persistent particle id; history values are vectors
// acting on the partner, odd under exchange of the pair, so a pair whose owner changes gets
// its history negated.
#include <cstdint>
#include <vector>

#include "dem/contact_model.hpp"
#include "dem/particles.hpp"
#include "dem/periodic_cell.hpp"
#include "dem/walls.hpp"

namespace liq::dem {

// Four contacts side by side, one per lane: the fields the contact loop reads every step, in
// one stream (64-byte aligned). Rarely used constants sit in ContactExtra, history in its own
// array, so that a step streams ~90 bytes per contact.
struct alignas(64) ContactBlock {
  std::uint32_t i[kPackWidth] = {};          // owner particle
  std::uint32_t j[kPackWidth] = {};          // partner particle (pairs only)
  std::int8_t image[3][kPackWidth] = {};     // partner's periodic image, in cell lengths
  double kn[kPackWidth] = {}, ks[kPackWidth] = {}, cn[kPackWidth] = {};
  double overlap[kPackWidth] = {};           // m, > 0 while in contact (last step)
};
struct ContactExtra {
  double cs[kPackWidth] = {}, kr[kPackWidth] = {}, rbar[kPackWidth] = {};
};

class ContactList {
 public:
  std::size_t count = 0;  // contacts; blocks hold a multiple of kPackWidth (padding)
  int stride = 0;         // history values per contact
  std::vector<ContactBlock> blocks;
  std::vector<ContactExtra> extra;
  std::vector<double> history;  // value q of contact k at [((k/4)*stride + q)*4 + k%4]
  std::vector<double> fn;       // total normal force on the partner (or wall), N, per
                                // contact; written only while the system tracks it

  std::size_t capacity() const { return blocks.size() * kPackWidth; }
  std::uint32_t i(std::size_t k) const { return blocks[k / 4].i[k % 4]; }
  std::uint32_t j(std::size_t k) const { return blocks[k / 4].j[k % 4]; }
  Vec3 image(std::size_t k) const {
    const auto& b = blocks[k / 4];
    return Vec3(b.image[0][k % 4], b.image[1][k % 4], b.image[2][k % 4]);
  }
  double overlap(std::size_t k) const { return blocks[k / 4].overlap[k % 4]; }
  bool touching(std::size_t k) const { return overlap(k) > 0; }
  double kn(std::size_t k) const { return blocks[k / 4].kn[k % 4]; }
  double hist(int q, std::size_t k) const { return history[hist_index(q, k)]; }
  std::size_t hist_index(int q, std::size_t k) const {
    return ((k / 4) * std::size_t(stride) + std::size_t(q)) * 4 + k % 4;
  }
  PairCoefficients coefficients(std::size_t k) const;
  void set_coefficients(std::size_t k, const PairCoefficients& c);
  void set_contact(std::size_t k, std::uint32_t owner, std::uint32_t partner, int image_code);
  void set_overlap(std::size_t k, double d) { blocks[k / 4].overlap[k % 4] = d; }
  // Sizes the list for `n` contacts (padded to whole blocks), zeroing everything.
  void resize(std::size_t n, int history_stride);
};
using PairList = ContactList;
using WallContacts = ContactList;

class NeighborSearch {
 public:
  // Rebuilds `pairs` and `walls_contacts` for the current positions; wraps positions into a
  // periodic cell; when `resort` is set, first reorders the particles by cell for locality.
  void build(Particles& p, const PeriodicCell* cell, const std::vector<Wall>& walls,
             const ContactModel& particle_model, const ContactModel& wall_model, double skin,
             bool resort, PairList& pairs, std::vector<WallContacts>& wall_contacts);

  double cutoff() const { return cutoff_; }  // 2*r_max + skin at the last build, m
  // The cut-off is the only state between builds (the rest is a build's scratch).
  void set_cutoff(double c) { cutoff_ = c; }

 private:
  struct Saved {
    std::uint64_t key;
    std::uint32_t offset;  // into saved_values_: overlap, then the history
  };
  void save_history(const Particles& p, const PairList& pairs,
                    const std::vector<WallContacts>& wall_contacts);
  const double* find_saved(std::uint64_t key) const;

  std::vector<Saved> saved_;
  std::vector<double> saved_values_;
  std::vector<std::uint32_t> cell_of_, cell_start_, members_;
  double cutoff_ = 0;
};

}  // namespace liq::dem
