#include "io/packing_file.hpp"

#include <cmath>
#include <cstdio>
#include <fstream>
#include <sstream>
#include <stdexcept>

namespace liq::io {

SpherePacking read_packing(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open packing file");
  SpherePacking p;
  std::string line;
  int line_no = 0;
  bool have_box = false;
  while (std::getline(in, line)) {
    ++line_no;
    if (auto h = line.find('#'); h != std::string::npos) line.erase(h);
    std::istringstream s(line);
    std::vector<double> v;
    double d;
    while (s >> d) v.push_back(d);
    if (!s.eof())
      throw std::runtime_error(path + ":" + std::to_string(line_no) + ": not a number");
    if (v.empty()) continue;
    const auto where = path + ":" + std::to_string(line_no) + ": ";
    if (!have_box) {
      if (v.size() != 6)
        throw std::runtime_error(where + "header must give the box as xlo xhi ylo yhi zlo zhi");
      p.lo = dem::Vec3(v[0], v[2], v[4]);
      p.hi = dem::Vec3(v[1], v[3], v[5]);
      if (!(p.hi.array() > p.lo.array()).all())
        throw std::runtime_error(where + "box bounds need xhi > xlo, yhi > ylo, zhi > zlo");
      have_box = true;
      continue;
    }
    if (v.size() != 4) throw std::runtime_error(where + "expected `x y z r`");
    if (!(v[3] > 0)) throw std::runtime_error(where + "radius must be > 0 m");
    p.x.emplace_back(v[0], v[1], v[2]);
    p.r.push_back(v[3]);
  }
  if (!have_box) throw std::runtime_error(path + ": no box header line");
  if (p.r.empty()) throw std::runtime_error(path + ": no spheres");
  return p;
}

void write_packing(const std::string& path, const SpherePacking& p) {
  std::FILE* f = std::fopen(path.c_str(), "w");
  if (!f) throw std::runtime_error(path + ": cannot write packing file");
  std::fprintf(f, "# liq sphere packing: box xlo xhi ylo yhi zlo zhi, then x y z r (m)\n");
  std::fprintf(f, "%.17g %.17g %.17g %.17g %.17g %.17g\n", p.lo.x(), p.hi.x(), p.lo.y(), p.hi.y(),
               p.lo.z(), p.hi.z());
  for (std::size_t i = 0; i < p.r.size(); ++i)
    std::fprintf(f, "%.17g %.17g %.17g %.17g\n", p.x[i].x(), p.x[i].y(), p.x[i].z(), p.r[i]);
  if (std::fclose(f) != 0) throw std::runtime_error(path + ": write failed");
}

}  // namespace liq::io
