#pragma once
// Seeded random streams (GSL's MT19937): the same seed gives the same numbers on every machine
// and library build, which the ensemble's common random numbers rely on.
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <cstdint>
#include <memory>

namespace liq::stats {

class Random {
 public:
  explicit Random(std::uint64_t seed) : rng_(gsl_rng_alloc(gsl_rng_mt19937), &gsl_rng_free) {
    // MT19937 takes 32-bit seeds: fold the 64-bit seed so both halves matter.
    gsl_rng_set(rng_.get(), static_cast<unsigned long>((seed ^ (seed >> 32)) & 0xffffffffu));
  }
  double uniform() { return gsl_rng_uniform(rng_.get()); }  // [0, 1)
  double uniform(double lo, double hi) { return lo + (hi - lo) * uniform(); }
  double normal(double mean, double sd) { return mean + gsl_ran_gaussian(rng_.get(), sd); }
  gsl_rng* get() { return rng_.get(); }

 private:
  std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng_;
};

}  // namespace liq::stats
