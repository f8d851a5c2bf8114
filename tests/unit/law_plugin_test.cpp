// Contact laws plug in from their own files (issue 2: "adding rolling resistance later must be
// new files only"). This file registers two laws the engine has never heard of:
//  - "linear_copy", the linear normal spring under another name, which the contact loop
//    cannot recognise, so it runs one contact at a time through the slot interfaces: its
//    forces must match the four-lane fast path of "linear" (same physics, other summation
//    order, so to 1e-9 relative);
//  - "test_rolling", a linear rolling spring M = -kr*theta with no cap, whose moments must
//    reach the particles (equal and opposite) and whose energy must enter the ledger.
#include <gtest/gtest.h>

#include <cmath>

#include "dem/contact_forces.hpp"
#include "dem/models/normal_linear.hpp"
#include "dem/models/normal_hertz.hpp"
#include "dem/models/rolling_linear.hpp"
#include "dem/models/tangential_mindlin.hpp"
#include "dem/models/tangential_rate.hpp"
#include "dem/models/registry.hpp"
#include "lab/dense_packing.hpp"
#include "support/dem_fixtures.hpp"

namespace liq::test {
namespace {
using dem::Coeff;
using dem::V3;
using dem::Vec3;

struct LinearCopy : dem::LinearNormal {
  static constexpr const char* kName = "linear_copy";
  using dem::LinearNormal::LinearNormal;
};

struct HertzCopy : dem::HertzNormal {
  static constexpr const char* kName = "hertz_copy";
  using dem::HertzNormal::HertzNormal;
};
struct MindlinCopy : dem::MindlinTangential {
  static constexpr const char* kName = "mindlin_copy";
  using dem::MindlinTangential::MindlinTangential;
};

struct RateCopy : dem::RateTangential {
  static constexpr const char* kName = "rate_friction_copy";
  using dem::RateTangential::RateTangential;
};

struct RollingCopy : dem::LinearRolling {
  static constexpr const char* kName = "rrlinear_copy";
  using dem::LinearRolling::LinearRolling;
};

struct TestRolling {
  static constexpr dem::Slot kSlot = dem::Slot::rolling;
  static constexpr const char* kName = "test_rolling";
  static constexpr int history_size() { return 3; }
  static std::vector<dem::ParamInfo> parameters() {
    return {{"kr", "N m/rad", 0.0, 1e6, 0.0, true, "rolling stiffness"}};
  }
  explicit TestRolling(const dem::LawParams& p) : kr(dem::param(p, "kr")) {}
  double kr;
  void fill(dem::PairCoefficients& c) const { c.kr = kr; }
  template <class T>
  dem::RollingResult<T> compute(const dem::ContactState<T>& s, T* h) const {
    const V3<T> m = V3<T>{h[0], h[1], h[2]} - s.c.kr * s.dtheta;  // moment on j
    h[0] = m.x;
    h[1] = m.y;
    h[2] = m.z;
    return {m, dem::splat<T>(0)};
  }
  template <class T>
  static T energy(const Coeff<T>& c, const T* h) {
    return 0.5 * (h[0] * h[0] + h[1] * h[1] + h[2] * h[2]) / c.kr;
  }
};

const bool registered = dem::register_law<LinearCopy>() && dem::register_law<TestRolling>() &&
                        dem::register_law<RollingCopy>() && dem::register_law<HertzCopy>() &&
                        dem::register_law<MindlinCopy>() && dem::register_law<RateCopy>();

dem::ContactModel model(const std::string& normal, const std::string& rolling, double kr = 0) {
  dem::ContactModelSpec spec;
  spec.normal.name = normal;
  spec.normal.params.values["kn"] = 3e8;
  spec.tangential.params.values["ks"] = 3e8;
  spec.tangential.params.values["mu"] = 0.5;
  spec.damping.params.values["beta_n"] = 0.2;
  spec.damping.params.values["beta_s"] = 0.1;
  spec.rolling.name = rolling;
  if (rolling == "test_rolling") spec.rolling.params.values["kr"] = kr;
  if (rolling.starts_with("rrlinear")) spec.rolling.params.values["mu_r"] = 0.05;
  return dem::make_contact_model(spec);
}

// Forces and torques on every particle of a sheared periodic packing after 300 steps.
std::vector<Vec3> sheared_packing_loads(const dem::ContactModel& m) {
  lab::DensePackingSpec spec;
  spec.particles = 300;
  static const auto pk = lab::make_dense_packing(spec, nullptr);
  dem::System s(m, m);
  s.set_periodic_cell(pk.size());
  for (std::size_t i = 0; i < pk.r.size(); ++i) s.add_particle(pk.x[i] - pk.lo, pk.r[i], 2640);
  s.set_resort_interval(0);  // keep indices comparable
  s.prepare();
  for (int k = 0; k < 300; ++k) {
    s.cell()->rate = Vec3(-300.0, 150.0, 150.0);
    s.step();
  }
  s.compute_forces();
  std::vector<Vec3> out;
  for (std::size_t i = 0; i < s.particles().size(); ++i) out.push_back(s.particles().force(i));
  for (std::size_t i = 0; i < s.particles().size(); ++i) out.push_back(s.particles().torque(i));
  return out;
}

// Largest difference between two load sets, relative to the largest force (first half) and
// torque (second half).
void expect_same_loads(const std::vector<Vec3>& a, const std::vector<Vec3>& b) {
  ASSERT_EQ(a.size(), b.size());
  const std::size_t n = a.size() / 2;
  for (std::size_t half = 0; half < 2; ++half) {
    double scale = 0, diff = 0;
    for (std::size_t i = half * n; i < (half + 1) * n; ++i) {
      scale = std::max(scale, a[i].norm());
      diff = std::max(diff, (a[i] - b[i]).norm());
    }
    EXPECT_GT(scale, 0);
    EXPECT_LT(diff, 1e-9 * scale) << (half ? "torques" : "forces");
  }
}

TEST(LawPlugin, GenericPathMatchesTheLanePath) {
  ASSERT_TRUE(registered);
  expect_same_loads(sheared_packing_loads(model("linear", "none")),
                    sheared_packing_loads(model("linear_copy", "none")));
}

TEST(LawPlugin, RollingResistanceRunsInLanesAsOneContactAtATime) {
  // rrlinear is in the lane lists (models/lane_laws.hpp); its copy under another name is not,
  // so it runs through the slot interfaces: same physics, so the same loads to round-off.
  ASSERT_TRUE(registered);
  const auto lanes = model("linear", "rrlinear");
  const auto scalar = model("linear", "rrlinear_copy");
  EXPECT_TRUE(dem::lane_path_covers(lanes));
  EXPECT_FALSE(dem::lane_path_covers(scalar));
  const auto a = sheared_packing_loads(lanes), b = sheared_packing_loads(scalar);
  expect_same_loads(a, b);
  // And the rolling moments act: the torques differ from the packing without them.
  const auto none = sheared_packing_loads(model("linear", "none"));
  double change = 0;
  for (std::size_t i = a.size() / 2; i < a.size(); ++i) change += (a[i] - none[i]).norm();
  EXPECT_GT(change, 0);
}

dem::ContactModel hertz_mindlin(const std::string& normal, const std::string& tangential) {
  dem::ContactModelSpec spec;
  spec.normal.name = normal;
  spec.normal.params.values = {{"G", 3e9}, {"nu", 0.25}};
  spec.tangential.name = tangential;
  spec.tangential.params.values = {{"G", 3e9}, {"nu", 0.25}, {"mu", 0.5}};
  spec.damping.params.values = {{"beta_n", 0.2}, {"beta_s", 0.1}};
  return dem::make_contact_model(spec);
}

TEST(LawPlugin, HertzMindlinRunsInLanesAsOneContactAtATime) {
  ASSERT_TRUE(registered);
  const auto lanes = hertz_mindlin("hertz", "mindlin");
  const auto scalar = hertz_mindlin("hertz_copy", "mindlin_copy");
  EXPECT_TRUE(dem::lane_path_covers(lanes));
  EXPECT_FALSE(dem::lane_path_covers(scalar));
  expect_same_loads(sheared_packing_loads(lanes), sheared_packing_loads(scalar));
}

TEST(LawPlugin, RateFrictionRunsInLanesAsOneContactAtATime) {
  ASSERT_TRUE(registered);
  auto rate = [](const std::string& name) {
    dem::ContactModelSpec spec;
    spec.normal.params.values["kn"] = 3e8;
    spec.tangential.name = name;
    spec.tangential.params.values = {{"ks", 3e8}, {"mu", 0.5}, {"a", 0.02}};
    spec.damping.params.values = {{"beta_n", 0.2}, {"beta_s", 0.1}};
    spec.rolling.name = "rrlinear";
    spec.rolling.params.values["mu_r"] = 0.05;
    return dem::make_contact_model(spec);
  };
  EXPECT_TRUE(dem::lane_path_covers(rate("rate_friction")));
  EXPECT_FALSE(dem::lane_path_covers(rate("rate_friction_copy")));
  expect_same_loads(sheared_packing_loads(rate("rate_friction")),
                    sheared_packing_loads(rate("rate_friction_copy")));
}

TEST(LawPlugin, RollingLawFromItsOwnFileActs) {
  // A closed chain of counter-rotating spheres (gears): the contact points move together, so
  // nothing slides, but each pair rolls on the other at relative spin 2*w: only the rolling
  // spring resists, with equal and opposite moments, and it stores energy.
  const double kr = 1e-3, r = 1e-3, w = 10.0;
  const auto m = model("linear", "test_rolling", kr);
  EXPECT_EQ(m.history_size(), 6);  // shear force + rolling moment
  dem::System s(m, m);
  const int n = 6;
  const double a = 2 * r - 1e-7;
  s.set_periodic_cell(Vec3(n * a, 0.01, 0.01));
  for (int i = 0; i < n; ++i)
    s.add_particle(Vec3((i + 0.5) * a, 0.005, 0.005), r, 2640, Vec3::Zero(),
                   Vec3(0, 0, i % 2 ? w : -w));
  s.set_resort_interval(0);
  s.step();
  s.reset_ledger();
  for (int k = 0; k < 200; ++k) s.step();
  s.compute_forces();
  const auto& p = s.particles();
  for (int i = 0; i < n; ++i) {
    const double tz = p.torque(i).z();
    EXPECT_LT(tz * p.spin(i).z(), 0.0) << "the rolling moment brakes sphere " << i;
    EXPECT_NEAR(tz, -p.torque((i + 1) % n).z(), 1e-9 * std::abs(tz));
  }
  s.advance();
  const auto l = s.ledger();
  EXPECT_GT(l.strain - l.strain0, 0.0);  // the rolling springs' energy is counted
  EXPECT_NEAR(l.slip, 0.0, 1e-20);
  EXPECT_LT(std::abs(l.balance_error()), 1e-3 * l.kinetic0);
}

}  // namespace
}  // namespace liq::test
