// A test-only effect that breaks its replica's process after a number of force evaluations:
// `kind` 11 dereferences a null pointer (SIGSEGV), 6 calls abort() (SIGABRT), 0 hangs (sleeps
// forever: a stall the watchdog must end). With LIQ_FAULT_OFF set it does nothing (a fault that
// went away: --retry-failed). Compiled into `liq_faults` (this directory's CMakeLists.txt),
// never into `liq`: the crash-isolation tests run studies with it.
#include <chrono>
#include <cstdlib>
#include <thread>

#include "dem/effect.hpp"

namespace liq::dem {
namespace {

class Fault final : public Effect {
 public:
  Fault(long after, int kind) : after_(after), kind_(kind), off_(std::getenv("LIQ_FAULT_OFF") != nullptr) {}
  std::string name() const override { return "fault"; }
  void add_forces(const Particles&, const EffectContext&, std::vector<Vec3>&, std::vector<Vec3>&) override {
    if (off_ || ++calls_ < after_) return;
    if (kind_ == 11) {
      volatile int* nowhere = nullptr;
      *nowhere = 1;
    }
    if (kind_ == 6) std::abort();
    for (;;) std::this_thread::sleep_for(std::chrono::hours(1));
  }

 private:
  long after_, calls_ = 0;
  int kind_;
  bool off_;
};

const bool registered = add_effect(
    {"fault",
     {{"after", "force evaluations", 1, 1e12, 1000, false, "evaluations before the fault"},
      {"kind", "-", 0, 11, 11, false, "11 SIGSEGV, 6 SIGABRT, 0 hang"}},
     [](const LawParams& p) {
       return std::unique_ptr<Effect>(std::make_unique<Fault>(long(param(p, "after")), int(param(p, "kind"))));
     }});

}  // namespace
}  // namespace liq::dem
