#include "lab/triaxial_cell.hpp"

#include <cmath>
#include <numbers>

#include "dem/stress.hpp"

namespace liq::lab {
namespace {
using dem::Vec3;

class PeriodicTriaxial final : public TriaxialCell {
 public:
  explicit PeriodicTriaxial(std::unique_ptr<dem::System> s) : TriaxialCell(std::move(s)) {
    system_->track_virial(true);  // the servo reads the stress every step
  }
  std::string geometry() const override { return "periodic"; }
  Stresses stresses() const override {
    const auto& sys = *system_;
    Stresses out;
    if (!sys.force_sums().has_virial) return out;
    const dem::Mat3 s = dem::love_weber_stress(sys.force_sums(), sys.cell()->volume());
    out.axial = out.top = out.bottom = s(2, 2);
    out.lateral_x = s(0, 0);
    out.lateral_y = s(1, 1);
    out.radial = 0.5 * (s(0, 0) + s(1, 1));
    return out;
  }
  double height() const override { return system_->cell()->L.z(); }
  double volume() const override { return system_->cell()->volume(); }
  double lateral_area() const override { return system_->cell()->L.x() * system_->cell()->L.y(); }
  void set_rates(double axial, double lateral_x, double lateral_y) override {
    system_->cell()->rate = Vec3(-lateral_x, -lateral_y, -axial);
  }
  bool independent_lateral_axes() const override { return true; }
  // dsigma_aa/deps_aa of an affine strain: (1/V) sum_c kn (n_a l_a)^2.
  double stiffness(int a) const override {
    const auto& sys = *system_;
    const auto& pl = sys.pairs();
    const Vec3 L = sys.cell()->L;
    double k = 0;
    for (std::size_t c = 0; c < pl.count; ++c) {
      if (!pl.touching(c)) continue;
      const Vec3 l = sys.particles().position(pl.j(c)) + pl.image(c).cwiseProduct(L) -
                     sys.particles().position(pl.i(c));
      const double la = l[a], n2 = la * la / l.squaredNorm();
      k += pl.kn(c) * n2 * la * la;
    }
    return k / sys.cell()->volume();
  }

 protected:
  double lateral_rate_for_volume(double axial, double v0) const override {
    const auto& c = *system_->cell();
    const double dt = system_->dt();
    const double lz = c.L.z() * (1 - axial * dt);
    const double lx = std::sqrt(v0 * c.L.x() / (lz * c.L.y()));  // keeps L_x/L_y
    return -(lx / c.L.x() - 1) / dt;
  }
};

class CylinderTriaxial final : public TriaxialCell {
 public:
  CylinderTriaxial(std::unique_ptr<dem::System> s, double cx, double cy, double R, double H)
      : TriaxialCell(std::move(s)) {
    dem::Wall bottom, top, side;
    bottom.name = "bottom";
    bottom.shape = dem::PlaneWall{Vec3(cx, cy, 0), Vec3::UnitZ()};
    top.name = "top";
    top.shape = dem::PlaneWall{Vec3(cx, cy, H), -Vec3::UnitZ()};
    side.name = "lateral";
    side.shape = dem::CylinderWall{Vec3(cx, cy, 0), R};
    bottom_ = system_->add_wall(bottom);
    top_ = system_->add_wall(top);
    side_ = system_->add_wall(side);
  }
  std::string geometry() const override { return "cylinder"; }
  const dem::PlaneWall& plane(std::size_t k) const {
    return std::get<dem::PlaneWall>(system_->walls()[k].shape);
  }
  double radius() const { return std::get<dem::CylinderWall>(system_->walls()[side_].shape).radius; }
  Stresses stresses() const override {
    const auto& w = system_->walls();
    const double A = lateral_area();
    Stresses out;
    out.top = w[top_].force.z() / A;  // the particles push the top plate up
    out.bottom = -w[bottom_].force.z() / A;
    out.axial = 0.5 * (out.top + out.bottom);
    out.radial = out.lateral_x = out.lateral_y =
        w[side_].radial_force / (2 * std::numbers::pi * radius() * height());
    return out;
  }
  double height() const override { return plane(top_).point.z() - plane(bottom_).point.z(); }
  double volume() const override { return lateral_area() * height(); }
  double lateral_area() const override { return std::numbers::pi * radius() * radius(); }
  void set_rates(double axial, double lateral, double) override {
    auto& w = system_->walls();
    const double v = 0.5 * axial * height();  // each plate moves by half
    std::get<dem::PlaneWall>(w[top_].shape).velocity = Vec3(0, 0, -v);
    std::get<dem::PlaneWall>(w[bottom_].shape).velocity = Vec3(0, 0, v);
    std::get<dem::CylinderWall>(w[side_].shape).radial_velocity = -lateral * radius();
  }
  // A wall moving by dx changes its force by (sum of kn over its contacts) dx.
  double wall_kn(std::size_t w) const {
    const auto& wc = system_->wall_contacts()[w];
    double k = 0;
    for (std::size_t c = 0; c < wc.count; ++c)
      if (wc.touching(c)) k += wc.kn(c);
    return k;
  }
  bool independent_lateral_axes() const override { return false; }
  double stiffness(int axis) const override {
    // Both plates move by H*deps/2: dsigma = kn_plate (H/2) deps / A, averaged over the plates;
    // the lateral wall moves by R*deps: dsigma = kn_side R deps / (2 pi R H).
    if (axis == 2) return 0.5 * (wall_kn(top_) + wall_kn(bottom_)) * 0.5 * height() / lateral_area();
    return wall_kn(side_) * radius() / (2 * std::numbers::pi * radius() * height());
  }

 protected:
  double lateral_rate_for_volume(double axial, double v0) const override {
    const double dt = system_->dt();
    const double h = height() * (1 - axial * dt);
    const double r = std::sqrt(v0 / (std::numbers::pi * h));
    return -(r / radius() - 1) / dt;
  }

 private:
  std::size_t bottom_ = 0, top_ = 0, side_ = 0;
};
}  // namespace

void TriaxialCell::set_constant_volume_rates(double axial, double volume0) {
  set_rates(axial, lateral_rate_for_volume(axial, volume0));
}

std::unique_ptr<TriaxialCell> make_periodic_cell(std::unique_ptr<dem::System> s) {
  return std::make_unique<PeriodicTriaxial>(std::move(s));
}

std::unique_ptr<TriaxialCell> make_cylinder_cell(std::unique_ptr<dem::System> s, double cx,
                                                 double cy, double radius, double height) {
  return std::make_unique<CylinderTriaxial>(std::move(s), cx, cy, radius, height);
}

}  // namespace liq::lab
