// `undrained`: closed drainage valves and an incompressible pore fluid, the paper's constant
// volume method (section 3.2): V = V0 exactly, every step. The fluid does no work.
#include "lab/drainage.hpp"

namespace liq::lab {
namespace {

class Undrained final : public DrainageLaw {
 public:
  void start(double volume, double) override { v0_ = volume; }
  double target_volume(double, double) override { return v0_; }
  void checkpoint(dem::StateArchive& a) override { a.value("volume0", v0_); }

 private:
  double v0_ = 0;
};

const bool registered = register_drainage(
    {"undrained", {}, false, "constant volume (incompressible fluid, closed valves)"},
    [](const dem::LawParams&) { return std::make_unique<Undrained>(); });

}  // namespace
}  // namespace liq::lab
