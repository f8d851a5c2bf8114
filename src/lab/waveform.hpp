#pragma once
// Target deviator q against the loading phase (paper 2.2.4, fig. 3; DESIGN.md section 4):
//   biased sine (train)    q = q_s + sigma_d sin(phase)
//   two-way sine (seismic) q = sigma_d sin(phase)
//   time history (CSV)     q(t), t = phase/(2 pi f), linear between samples, last value held
// The phase advances with the waveform clock (time_scaling), one cycle per 2 pi.
#include <string>
#include <utility>
#include <vector>

#include "io/replica_spec.hpp"

namespace liq::lab {

class Waveform {
 public:
  Waveform(const io::LoadingSpec& loading, double q_static);
  double q(double phase) const;
  double q_min() const { return q_min_; }  // over a cycle: > 0 means the wave never reverses
  double q_max() const { return q_max_; }
  const std::string& kind() const { return kind_; }

 private:
  std::string kind_;
  double q_s_ = 0, sigma_d_ = 0, f_ = 1;
  std::vector<std::pair<double, double>> history_;  // (t s, q Pa)
  double q_min_ = 0, q_max_ = 0;
};

// Reads `time,q` rows (s, Pa); a header line and '#' comments are skipped. Throws with line.
std::vector<std::pair<double, double>> read_history(const std::string& path);

}  // namespace liq::lab
