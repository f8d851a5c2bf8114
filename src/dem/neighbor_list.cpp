#include "dem/neighbor_list.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <sstream>

#include "dem/error.hpp"

namespace liq::dem {
namespace {
std::uint64_t pair_key(std::uint32_t a, std::uint32_t b) {
  return (std::uint64_t(std::min(a, b)) << 32) | std::max(a, b);
}
std::uint64_t wall_key(std::size_t wall, std::uint32_t id) {
  return (std::uint64_t(wall + 1) << 56) | id;  // disjoint from pair keys for ids < 2^24
}

// The 13 forward neighbour cells plus the cell itself: every unordered pair of cells once.
constexpr std::array<std::array<int, 3>, 14> kHalfStencil = {
    {{0, 0, 0}, {1, 0, 0}, {-1, 1, 0}, {0, 1, 0}, {1, 1, 0}, {-1, -1, 1}, {0, -1, 1},
     {1, -1, 1}, {-1, 0, 1}, {0, 0, 1}, {1, 0, 1}, {-1, 1, 1}, {0, 1, 1}, {1, 1, 1}}};

double wall_gap(const Wall& w, const Vec3& x, double r) {
  if (const auto* pl = std::get_if<PlaneWall>(&w.shape)) return (x - pl->point).dot(pl->normal) - r;
  const auto& cy = std::get<CylinderWall>(w.shape);
  const double rho = std::hypot(x.x() - cy.centre.x(), x.y() - cy.centre.y());
  return cy.radius - rho - r;
}
}  // namespace

void ContactList::resize(std::size_t n, int history_stride) {
  count = n;
  stride = history_stride;
  const std::size_t nb = (n + kPackWidth - 1) / kPackWidth;
  blocks.assign(nb, ContactBlock{});
  extra.assign(nb, ContactExtra{});
  history.assign(nb * kPackWidth * std::size_t(stride), 0.0);
  fn.assign(nb * kPackWidth, 0.0);
}

PairCoefficients ContactList::coefficients(std::size_t k) const {
  const auto& b = blocks[k / 4];
  const auto& e = extra[k / 4];
  const std::size_t q = k % 4;
  PairCoefficients c;
  c.rbar = e.rbar[q];
  c.kn = b.kn[q];
  c.ks = b.ks[q];
  c.cn = b.cn[q];
  c.cs = e.cs[q];
  c.kr = e.kr[q];
  return c;
}

void ContactList::set_coefficients(std::size_t k, const PairCoefficients& c) {
  auto& b = blocks[k / 4];
  auto& e = extra[k / 4];
  const std::size_t q = k % 4;
  b.kn[q] = c.kn;
  b.ks[q] = c.ks;
  b.cn[q] = c.cn;
  e.cs[q] = c.cs;
  e.kr[q] = c.kr;
  e.rbar[q] = c.rbar;
}

void ContactList::set_contact(std::size_t k, std::uint32_t owner, std::uint32_t partner,
                              int code) {
  auto& b = blocks[k / 4];
  const std::size_t q = k % 4;
  b.i[q] = owner;
  b.j[q] = partner;
  b.image[0][q] = std::int8_t(code % 3 - 1);
  b.image[1][q] = std::int8_t((code / 3) % 3 - 1);
  b.image[2][q] = std::int8_t(code / 9 - 1);
}

void NeighborSearch::save_history(const Particles& p, const PairList& pl,
                                  const std::vector<WallContacts>& wcs) {
  saved_.clear();
  saved_values_.clear();
  for (std::size_t k = 0; k < pl.count; ++k) {
    if (!pl.touching(k)) continue;
    const std::uint32_t a = p.id[pl.i(k)], b = p.id[pl.j(k)];
    const double sign = a < b ? 1.0 : -1.0;  // orient from the smaller id
    saved_.push_back({pair_key(a, b), std::uint32_t(saved_values_.size())});
    saved_values_.push_back(pl.overlap(k));
    for (int q = 0; q < pl.stride; ++q) saved_values_.push_back(sign * pl.hist(q, k));
  }
  for (std::size_t w = 0; w < wcs.size(); ++w)
    for (std::size_t k = 0; k < wcs[w].count; ++k) {
      if (!wcs[w].touching(k)) continue;
      saved_.push_back({wall_key(w, p.id[wcs[w].i(k)]), std::uint32_t(saved_values_.size())});
      saved_values_.push_back(wcs[w].overlap(k));
      for (int q = 0; q < wcs[w].stride; ++q) saved_values_.push_back(wcs[w].hist(q, k));
    }
  std::sort(saved_.begin(), saved_.end(),
            [](const Saved& x, const Saved& y) { return x.key < y.key; });
}

const double* NeighborSearch::find_saved(std::uint64_t key) const {
  auto it = std::lower_bound(saved_.begin(), saved_.end(), key,
                             [](const Saved& s, std::uint64_t k) { return s.key < k; });
  return (it != saved_.end() && it->key == key) ? &saved_values_[it->offset] : nullptr;
}

void NeighborSearch::build(Particles& p, const PeriodicCell* cell, const std::vector<Wall>& walls,
                           const ContactModel& pm, const ContactModel& wm, double skin,
                           bool resort, PairList& pairs, std::vector<WallContacts>& wcs) {
  const std::size_t n = p.size();
  if (n >= (std::size_t(1) << 24)) throw Error("too many particles (limit 2^24)");
  if (pairs.stride == pm.history_size() && wcs.size() == walls.size())
    save_history(p, pairs, wcs);
  else
    saved_.clear(), saved_values_.clear();

  double rmax = 0;
  for (std::size_t i = 0; i < n; ++i) rmax = std::max(rmax, p.radius(i));
  cutoff_ = 2 * rmax + skin;

  // Grid.
  Vec3 lo, width;
  std::array<int, 3> nc;
  if (cell) {
    for (std::size_t i = 0; i < n; ++i)
      for (int a = 0; a < 3; ++a) {
        double& xa = p.s[i].x.a[a];
        xa -= std::floor(xa / cell->L[a]) * cell->L[a];
        if (xa >= cell->L[a]) xa = 0;  // round-off at the upper face
      }
    for (int a = 0; a < 3; ++a) {
      // At least two cutoffs, so that a particle can touch only one image of a partner. With
      // fewer than three cells on an axis the half stencil still visits each image once (the
      // offsets that wrap onto the same cell carry different images).
      if (cell->L[a] < 2 * cutoff_) {
        std::ostringstream s;
        s << "periodic cell length L[" << a << "] = " << cell->L[a]
          << " m is below 2 * (2*r_max + skin) = " << 2 * cutoff_
          << " m; enlarge the cell or use smaller particles";
        throw Error(s.str());
      }
      nc[a] = std::max(1, int(std::floor(cell->L[a] / cutoff_)));
      lo[a] = 0;
      width[a] = cell->L[a] / nc[a];
    }
  } else {
    Vec3 hi = Vec3::Constant(-1e300);
    lo = Vec3::Constant(1e300);
    for (std::size_t i = 0; i < n; ++i) {
      lo = lo.cwiseMin(p.position(i));
      hi = hi.cwiseMax(p.position(i));
    }
    // Cap the grid so that scattered particles cannot make it huge.
    const int cap = std::max(1, 4 * int(std::cbrt(4.0 * double(n) + 27.0)));
    for (int a = 0; a < 3; ++a) {
      const double extent = hi[a] - lo[a];
      nc[a] = std::clamp(int(std::floor(extent / cutoff_)), 1, cap);
      width[a] = std::max(extent / nc[a], cutoff_) * (1.0 + 1e-12);
    }
  }
  const std::size_t ncell = std::size_t(nc[0]) * nc[1] * nc[2];
  auto cell_index = [&](const Vec3& x) {
    std::array<int, 3> c;
    for (int a = 0; a < 3; ++a) c[a] = std::clamp(int((x[a] - lo[a]) / width[a]), 0, nc[a] - 1);
    return std::uint32_t((c[2] * nc[1] + c[1]) * nc[0] + c[0]);
  };
  auto bin = [&] {
    cell_of_.resize(n);
    cell_start_.assign(ncell + 1, 0);
    for (std::size_t i = 0; i < n; ++i)
      ++cell_start_[(cell_of_[i] = cell_index(p.position(i))) + 1];
    for (std::size_t c = 0; c < ncell; ++c) cell_start_[c + 1] += cell_start_[c];
    members_.resize(n);
    std::vector<std::uint32_t> fill(cell_start_.begin(), cell_start_.end() - 1);
    for (std::size_t i = 0; i < n; ++i) members_[fill[cell_of_[i]]++] = std::uint32_t(i);
  };
  bin();
  if (resort) {
    p.permute(members_);  // counting sort by cell: deterministic
    bin();
  }

  // Candidate pairs, by owner.
  // Without a cell every image is the particle itself (Eigen vectors are not zeroed by {}).
  std::array<Vec3, 27> shift;
  if (cell)
    shift = cell->shifts();
  else
    shift.fill(Vec3::Zero());
  std::vector<std::uint32_t> pi, pj;
  std::vector<std::uint8_t> code_of;
  pi.reserve(pairs.count + n);
  pj.reserve(pairs.count + n);
  code_of.reserve(pairs.count + n);
  for (std::uint32_t i = 0; i < n; ++i) {
    const std::uint32_t ci = cell_of_[i];
    const int cx = int(ci % nc[0]), cy = int((ci / nc[0]) % nc[1]), cz = int(ci / (nc[0] * nc[1]));
    const Vec3 xi = p.position(i);
    const double ri = p.radius(i);
    for (const auto& o : kHalfStencil) {
      int c3[3] = {cx + o[0], cy + o[1], cz + o[2]};
      int s3[3] = {0, 0, 0};
      bool inside = true;
      for (int a = 0; a < 3; ++a)
        if (c3[a] < 0 || c3[a] >= nc[a]) {
          inside = inside && cell != nullptr;
          s3[a] = c3[a] < 0 ? -1 : 1;
          c3[a] -= s3[a] * nc[a];
        }
      if (!inside) continue;
      const int code = PeriodicCell::code(s3[0], s3[1], s3[2]);
      const std::uint32_t c = std::uint32_t((c3[2] * nc[1] + c3[1]) * nc[0] + c3[0]);
      const bool same_cell = o[0] == 0 && o[1] == 0 && o[2] == 0;
      for (std::uint32_t m = cell_start_[c]; m < cell_start_[c + 1]; ++m) {
        const std::uint32_t j = members_[m];
        if (same_cell ? j <= i : j == i) continue;  // never a particle with its own image
        const Vec3 d = p.position(j) + shift[code] - xi;
        const double reach = ri + p.radius(j) + skin;
        if (d.squaredNorm() >= reach * reach) continue;
        pi.push_back(i);
        pj.push_back(j);
        code_of.push_back(std::uint8_t(code));
      }
    }
  }

  // Within each chunk of 256 owners, pairs already in contact come first, then the gaps: lane
  // blocks of the contact loop are then nearly all contacts (full work) or all gaps (a
  // distance check), while the loop still sweeps the particles once, in order.
  std::vector<std::uint32_t> order(pi.size());
  std::vector<std::uint8_t> in_contact(pi.size());
  for (std::size_t k = 0; k < pi.size(); ++k) {
    const double rs = p.radius(pi[k]) + p.radius(pj[k]);
    in_contact[k] =
        (p.position(pj[k]) + shift[code_of[k]] - p.position(pi[k])).squaredNorm() < rs * rs;
  }
  constexpr std::uint32_t kChunk = 256;
  std::size_t placed = 0;
  for (std::size_t begin = 0; begin < pi.size();) {
    std::size_t end = begin;
    while (end < pi.size() && pi[end] / kChunk == pi[begin] / kChunk) ++end;
    for (int pass = 0; pass < 2; ++pass)
      for (std::size_t k = begin; k < end; ++k)
        if (bool(in_contact[k]) == (pass == 0)) order[placed++] = std::uint32_t(k);
    begin = end;
  }

  PairList np;
  np.resize(pi.size(), pm.history_size());
  for (std::size_t k = 0; k < pi.size(); ++k) {
    const std::uint32_t i = pi[order[k]], j = pj[order[k]];
    np.set_contact(k, i, j, code_of[order[k]]);
    np.set_coefficients(k, pm.coefficients(p.radius(i), p.radius(j), p.m[i], p.m[j]));
    if (saved_.empty()) continue;
    const std::uint32_t a = p.id[i], b = p.id[j];
    if (const double* s = find_saved(pair_key(a, b))) {
      const double sign = a < b ? 1.0 : -1.0;
      np.set_overlap(k, s[0]);
      for (int q = 0; q < np.stride; ++q) np.history[np.hist_index(q, k)] = sign * s[1 + q];
    }
  }
  pairs = std::move(np);

  // Wall candidates.
  std::vector<WallContacts> nw(walls.size());
  for (std::size_t w = 0; w < walls.size(); ++w) {
    std::vector<std::uint32_t> near;
    for (std::uint32_t i = 0; i < n; ++i)
      if (wall_gap(walls[w], p.position(i), p.radius(i)) < skin) near.push_back(i);
    auto& wc = nw[w];
    wc.resize(near.size(), wm.history_size());
    for (std::size_t k = 0; k < near.size(); ++k) {
      const std::uint32_t i = near[k];
      wc.set_contact(k, i, 0, PeriodicCell::kNoShift);
      wc.set_coefficients(k, wm.coefficients(p.radius(i), 0.0, p.m[i], 0.0));
      if (const double* s = saved_.empty() ? nullptr : find_saved(wall_key(w, p.id[i]))) {
        wc.set_overlap(k, s[0]);
        for (int q = 0; q < wc.stride; ++q) wc.history[wc.hist_index(q, k)] = s[1 + q];
      }
    }
  }
  wcs = std::move(nw);
}

}  // namespace liq::dem
