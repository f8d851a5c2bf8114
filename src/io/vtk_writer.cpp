#include "io/vtk_writer.hpp"

#include <cstdio>
#include <stdexcept>

namespace liq::io {
namespace {
struct File {
  std::FILE* f;
  explicit File(const std::string& path) : f(std::fopen(path.c_str(), "w")) {
    if (!f) throw std::runtime_error(path + ": cannot write");
  }
  ~File() { std::fclose(f); }
};
}  // namespace

void write_vtp(const std::string& path, const VtkParticles& p) {
  File out(path);
  std::FILE* f = out.f;
  const std::size_t n = p.x.size();
  std::fprintf(f, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
  std::fprintf(f, "<PolyData><Piece NumberOfPoints=\"%zu\" NumberOfVerts=\"%zu\">\n", n, n);
  std::fprintf(f, "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (const auto& x : p.x) std::fprintf(f, "%.9g %.9g %.9g\n", x.x(), x.y(), x.z());
  std::fprintf(f, "</DataArray></Points>\n<PointData Scalars=\"radius\" Vectors=\"velocity\"%s>\n",
               p.stress.size() == n ? " Tensors=\"stress\"" : "");
  std::fprintf(f, "<DataArray type=\"Float64\" Name=\"radius\" format=\"ascii\">\n");
  for (double r : p.r) std::fprintf(f, "%.9g\n", r);
  std::fprintf(f, "</DataArray>\n<DataArray type=\"Float64\" Name=\"velocity\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (const auto& v : p.v) std::fprintf(f, "%.6g %.6g %.6g\n", v.x(), v.y(), v.z());
  std::fprintf(f, "</DataArray>\n<DataArray type=\"Int64\" Name=\"id\" format=\"ascii\">\n");
  for (long i : p.id) std::fprintf(f, "%ld\n", i);
  if (p.stress.size() == n) {  // 9 components, row-major: ParaView's tensor (Tensors attribute)
    std::fprintf(f, "</DataArray>\n<DataArray type=\"Float64\" Name=\"stress\" NumberOfComponents=\"9\" format=\"ascii\">\n");
    for (const auto& m : p.stress)
      std::fprintf(f, "%.6g %.6g %.6g %.6g %.6g %.6g %.6g %.6g %.6g\n", m(0, 0), m(0, 1), m(0, 2), m(1, 0), m(1, 1),
                   m(1, 2), m(2, 0), m(2, 1), m(2, 2));
  }
  std::fprintf(f, "</DataArray></PointData>\n<Verts>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
  for (std::size_t i = 0; i < n; ++i) std::fprintf(f, "%zu\n", i);
  std::fprintf(f, "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
  for (std::size_t i = 0; i < n; ++i) std::fprintf(f, "%zu\n", i + 1);
  std::fprintf(f, "</DataArray></Verts>\n</Piece></PolyData></VTKFile>\n");
}

void write_vtp(const std::string& path, const VtkContacts& c) {
  File out(path);
  std::FILE* f = out.f;
  const std::size_t n = c.ends.size();
  std::fprintf(f, "<?xml version=\"1.0\"?>\n<VTKFile type=\"PolyData\" version=\"0.1\" byte_order=\"LittleEndian\">\n");
  std::fprintf(f, "<PolyData><Piece NumberOfPoints=\"%zu\" NumberOfLines=\"%zu\">\n", 2 * n, n);
  std::fprintf(f, "<Points><DataArray type=\"Float64\" NumberOfComponents=\"3\" format=\"ascii\">\n");
  for (const auto& [a, b] : c.ends)
    std::fprintf(f, "%.9g %.9g %.9g\n%.9g %.9g %.9g\n", a.x(), a.y(), a.z(), b.x(), b.y(), b.z());
  std::fprintf(f, "</DataArray></Points>\n<CellData Scalars=\"normal_force\">\n");
  std::fprintf(f, "<DataArray type=\"Float64\" Name=\"normal_force\" format=\"ascii\">\n");
  for (double x : c.force) std::fprintf(f, "%.6g\n", x);
  std::fprintf(f, "</DataArray></CellData>\n<Lines>\n<DataArray type=\"Int64\" Name=\"connectivity\" format=\"ascii\">\n");
  for (std::size_t i = 0; i < n; ++i) std::fprintf(f, "%zu %zu\n", 2 * i, 2 * i + 1);
  std::fprintf(f, "</DataArray>\n<DataArray type=\"Int64\" Name=\"offsets\" format=\"ascii\">\n");
  for (std::size_t i = 0; i < n; ++i) std::fprintf(f, "%zu\n", 2 * i + 2);
  std::fprintf(f, "</DataArray></Lines>\n</Piece></PolyData></VTKFile>\n");
}

void write_pvd(const std::string& path, const std::vector<std::pair<double, std::string>>& steps) {
  File out(path);
  std::fprintf(out.f, "<?xml version=\"1.0\"?>\n<VTKFile type=\"Collection\" version=\"0.1\">\n<Collection>\n");
  for (const auto& [t, file] : steps)
    std::fprintf(out.f, "<DataSet timestep=\"%.9g\" file=\"%s\"/>\n", t, file.c_str());
  std::fprintf(out.f, "</Collection>\n</VTKFile>\n");
}

}  // namespace liq::io
