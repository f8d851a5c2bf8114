#include "lab/random_addition.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <unordered_map>

namespace liq::lab {

std::vector<dem::Vec3> random_addition(const std::vector<double>& r, const Region& g,
                                       stats::Random& rng) {
  using dem::Vec3;
  double rmax = 0;
  for (double x : r) rmax = std::max(rmax, x);
  const Vec3 extent = g.periodic ? g.box : Vec3(2 * g.radius, 2 * g.radius, g.height);
  int nc[3];
  Vec3 w;
  for (int a = 0; a < 3; ++a) {
    nc[a] = std::max(1, int(extent[a] / (2 * rmax)));
    w[a] = extent[a] / nc[a];
  }
  auto wrap = [&](int q, int a) { return g.periodic ? ((q % nc[a]) + nc[a]) % nc[a] : q; };
  auto key = [&](int a, int b, int c) { return (long(c) * (nc[1] + 2) + b) * (nc[0] + 2) + a; };
  std::unordered_map<long, std::vector<std::size_t>> grid;
  std::vector<Vec3> x(r.size());
  // Largest first: late large spheres find no room in a polydisperse packing.
  std::vector<std::size_t> order(r.size());
  for (std::size_t i = 0; i < r.size(); ++i) order[i] = i;
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return r[a] > r[b]; });
  for (std::size_t i : order) {
    for (int attempt = 0;; ++attempt) {
      if (attempt > 200000)
        throw std::runtime_error("random addition found no room for sphere " +
                                 std::to_string(i + 1) + " of " + std::to_string(r.size()) +
                                 "; start from a looser packing");
      Vec3 p(rng.uniform(0, extent.x()), rng.uniform(0, extent.y()), rng.uniform(0, extent.z()));
      if (!g.periodic) {
        if (std::hypot(p.x() - g.radius, p.y() - g.radius) > g.radius - r[i]) continue;
        if (p.z() < r[i] || p.z() > g.height - r[i]) continue;
      }
      const int ca = std::min(int(p.x() / w.x()), nc[0] - 1);
      const int cb = std::min(int(p.y() / w.y()), nc[1] - 1);
      const int cc = std::min(int(p.z() / w.z()), nc[2] - 1);
      bool free = true;
      for (int a = -1; a <= 1 && free; ++a)
        for (int b = -1; b <= 1 && free; ++b)
          for (int c = -1; c <= 1 && free; ++c) {
            auto it = grid.find(key(wrap(ca + a, 0), wrap(cb + b, 1), wrap(cc + c, 2)));
            if (it == grid.end()) continue;
            for (std::size_t j : it->second) {
              Vec3 d = x[j] - p;
              if (g.periodic)
                for (int q = 0; q < 3; ++q) d[q] -= extent[q] * std::round(d[q] / extent[q]);
              if (d.norm() < r[i] + r[j]) {
                free = false;
                break;
              }
            }
          }
      if (!free) continue;
      x[i] = p;
      grid[key(ca, cb, cc)].push_back(i);
      break;
    }
  }
  return x;
}

}  // namespace liq::lab
