#pragma once
// The lab's physical time as the engine sees it. The lab integrates its loading faster than
// the laboratory did (time scaling: quasi-static, but with inertia far below the real test's
// duration); the material's own rate effects must see the real rates. The clock says how many
// physical seconds one simulated second stands for, step by step (it follows the waveform
// clock, so it slows when the inertial bound slows the loading): a simulated velocity v is
// the physical velocity v / rate.
namespace liq::dem {

struct PhysicalClock {
  double time = 0;  // s, physical time of the test
  // Physical seconds per simulated second. 1 without a lab (simulated time is physical);
  // 0 in quasi-static stages with no physical duration (preparation, consolidation): parts
  // that read the clock then act at their quasi-static limit.
  double rate = 1;
  bool quasi_static() const { return rate == 0; }
};

}  // namespace liq::dem
