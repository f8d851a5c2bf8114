#pragma once
// Cell list + Verlet list with a skin (DESIGN.md section 3, "performance shape").
// Contacts are stored as structure-of-arrays, padded to a multiple of the lane width, so the
// contact loop reads four contacts with one load per field. Pairs in contact at the build
// come first, then the others, each part sorted by owner. A pair stores its owner i, its
// partner j, the periodic image of j (so the per-step loop does no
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

struct ContactList {
  std::size_t count = 0;           // contacts; arrays hold capacity() >= count (padding)
  std::vector<std::uint32_t> i;    // owner particle
  std::vector<std::uint32_t> j;    // partner particle (pairs only)
  std::vector<double> image_x, image_y, image_z;  // partner's image, in cell lengths (-1, 0, 1)
  std::vector<double> kn, ks, cn, cs, kr, rbar;   // PairCoefficients, one array per field
  std::vector<double> history;     // value q of contact k at [q * capacity() + k]
  std::vector<double> fn;          // total normal force on the partner (or wall), last step, N
  std::vector<double> overlap;     // m, > 0 while in contact (last step)
  int stride = 0;                  // history values per contact

  std::size_t capacity() const { return i.size(); }
  bool touching(std::size_t k) const { return overlap[k] > 0; }
  double hist(int q, std::size_t k) const { return history[q * capacity() + k]; }
  PairCoefficients coefficients(std::size_t k) const {
    return {rbar[k], 0.0, kn[k], ks[k], cn[k], cs[k], kr[k]};
  }
  // Sizes every array for `n` contacts (padded), zeroing history and outputs.
  void resize(std::size_t n, int history_stride, bool with_partner);
  void set_coefficients(std::size_t k, const PairCoefficients& c);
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
