// Bad input to the engine API (issue 2, item 9) gives a clear error, never a silent NaN.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "dem/error.hpp"
#include "dem/models/registry.hpp"
#include "support/dem_fixtures.hpp"

namespace liq::test {
namespace {
using dem::Vec3;
constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// The message must mention every fragment.
template <class F>
void expect_error(F&& f, std::initializer_list<const char*> fragments) {
  try {
    f();
    ADD_FAILURE() << "no error raised";
  } catch (const dem::Error& e) {
    const std::string what = e.what();
    for (const char* frag : fragments)
      EXPECT_NE(what.find(frag), std::string::npos) << "'" << frag << "' missing in: " << what;
  }
}

TEST(EngineInput, ContactLawParameters) {
  dem::ContactModelSpec spec;
  spec.normal.params.values["kn"] = -3e8;
  expect_error([&] { dem::make_contact_model(spec); }, {"normal", "kn", "-3e+08", "[0, 1e+15]", "N/m"});
  spec = {};
  spec.normal.params.values["kn"] = 1e8;
  spec.tangential.params.values["ks"] = 1e8;
  spec.tangential.params.values["mu"] = kNaN;
  expect_error([&] { dem::make_contact_model(spec); }, {"tangential", "mu"});
  spec = {};
  spec.normal.name = "hertz_typo";
  expect_error([&] { dem::make_contact_model(spec); }, {"unknown law 'hertz_typo'", "linear"});
  spec = {};
  spec.normal.params.values["k_n"] = 1e8;
  expect_error([&] { dem::make_contact_model(spec); }, {"unknown parameter 'k_n'", "kn, E_c"});
  spec = {};
  spec.normal.params.values["kn"] = 1e8;
  spec.tangential.params.values["ks"] = 1e8;
  spec.damping.params.options["mode"] = "clipped";
  expect_error([&] { dem::make_contact_model(spec); }, {"mode", "full, no_tension"});
  spec = {};  // neither kn nor E_c
  expect_error([&] { dem::make_contact_model(spec); }, {"exactly one of kn", "E_c"});
  spec = {};
  spec.normal.params.values["kn"] = 1e8;
  spec.tangential.params.values["ks"] = 1e8;
  spec.damping.params.values["beta_n"] = 1.0;  // critical: no rebound, closed forms fail
  expect_error([&] { dem::make_contact_model(spec); }, {"beta_n", "0.999"});
}

TEST(EngineInput, ParticlesAndBoundaries) {
  const auto m = linear_model({});
  dem::System s(m, m);
  expect_error([&] { s.add_particle(Vec3::Zero(), 0.0, 2640); }, {"radius", "> 0"});
  expect_error([&] { s.add_particle(Vec3::Zero(), -1e-3, 2640); }, {"radius"});
  expect_error([&] { s.add_particle(Vec3::Zero(), 1e-3, 0.0); }, {"density"});
  expect_error([&] { s.add_particle(Vec3(0, kNaN, 0), 1e-3, 2640); }, {"position", "finite"});
  expect_error([&] { s.add_particle(Vec3::Zero(), 1e-3, 2640, Vec3(INFINITY, 0, 0)); },
               {"velocity", "finite"});
  s.add_particle(Vec3::Zero(), 1e-3, 2640);
  expect_error([&] { s.particles().set_velocity(0, Vec3(kNaN, 0, 0)); }, {"velocity"});
  expect_error([&] { s.set_radius(0, kNaN); }, {"radius"});
  dem::Wall w;
  w.shape = dem::PlaneWall{Vec3::Zero(), Vec3::Zero()};
  expect_error([&] { s.add_wall(w); }, {"normal", "non-zero"});
  w.shape = dem::CylinderWall{Vec3::Zero(), -1.0};
  expect_error([&] { s.add_wall(w); }, {"radius"});
  expect_error([&] { s.set_timestep({-1e-9, 0.2}); }, {"timestep"});
  expect_error([&] { s.set_timestep({0.0, 1.5}); }, {"safety", "(0, 1]"});
  expect_error([&] { s.set_local_damping(1.0); }, {"alpha", "[0, 1)"});
  expect_error([&] { s.set_skin(0.0); }, {"skin"});
}

TEST(EngineInput, TimestepAboveTheStableStepNamesTheLimit) {
  const auto m = linear_model({1e6, 1e6});
  dem::System s(m, m);
  s.add_particle(Vec3::Zero(), 1e-3, 2640);
  const double m1 = sphere_mass(1e-3, 2640);
  const double limit = std::sqrt(0.4 * m1 / 1e6);  // rotation of a free sphere, one contact
  s.set_timestep({2 * limit, 0.2});
  expect_error([&] { s.prepare(); }, {"configured dt", "exceeds the stable step dt_crit"});
  s.set_timestep({0.9 * limit, 0.2});
  EXPECT_NO_THROW(s.prepare());
  EXPECT_NEAR(s.critical_timestep(), limit, 1e-12 * limit);
}

TEST(EngineInput, PeriodicCellTooSmallForTheCutoff) {
  const auto m = linear_model({});
  dem::System s(m, m);
  s.set_periodic_cell(Vec3(0.004, 0.02, 0.02));
  s.add_particle(Vec3(0.001, 0.01, 0.01), 1e-3, 2640);
  expect_error([&] { s.prepare(); }, {"periodic cell length L[0]", "2 * (2*r_max + skin)"});
  expect_error([&] { s.set_periodic_cell(Vec3(0.01, 0.0, 0.01)); }, {"cell lengths"});
}

// A force that turns non-finite stops the run with an error naming the step, not NaN output.
class PoisonEffect final : public dem::Effect {
 public:
  std::string name() const override { return "poison"; }
  void add_forces(const dem::Particles& p, const dem::EffectContext& ctx,
                  std::vector<Vec3>& f, std::vector<Vec3>&) override {
    if (ctx.time > 50 * ctx.dt) f[p.size() - 1] = Vec3(kNaN, 0, 0);
  }
};

TEST(EngineInput, NonFiniteStateStopsTheRun) {
  const auto m = linear_model({});
  dem::System s(m, m);
  s.add_particle(Vec3::Zero(), 1e-3, 2640);
  s.add_effect(std::make_unique<PoisonEffect>());
  expect_error([&] { s.run(1000); }, {"non-finite state at step", "unstable"});
  EXPECT_LT(s.steps(), 60);
}

}  // namespace
}  // namespace liq::test
