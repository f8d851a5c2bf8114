#include "lab/waveform.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace liq::lab {

std::vector<std::pair<double, double>> read_history(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error(path + ": cannot open the time history");
  std::vector<std::pair<double, double>> out;
  std::string line;
  for (int n = 1; std::getline(in, line); ++n) {
    if (auto h = line.find('#'); h != std::string::npos) line.erase(h);
    std::replace(line.begin(), line.end(), ',', ' ');
    std::istringstream s(line);
    double t, q;
    if (!(s >> t)) continue;  // blank
    if (!(s >> q)) {
      if (out.empty()) continue;  // a header line
      throw std::runtime_error(path + ":" + std::to_string(n) + ": expected `time, q`");
    }
    if (!out.empty() && !(t > out.back().first))
      throw std::runtime_error(path + ":" + std::to_string(n) + ": times must increase");
    out.emplace_back(t, q);
  }
  if (out.size() < 2) throw std::runtime_error(path + ": a time history needs two rows or more");
  return out;
}

Waveform::Waveform(const io::LoadingSpec& l, double q_static)
    : kind_(l.waveform), q_s_(q_static), sigma_d_(l.amplitude), f_(l.frequency) {
  if (kind_ == "csv") {
    history_ = read_history(l.history);
    q_min_ = q_max_ = history_.front().second;
    for (const auto& [t, q] : history_) q_min_ = std::min(q_min_, q), q_max_ = std::max(q_max_, q);
  } else {
    const double base = kind_ == "biased_sine" ? q_s_ : 0.0;
    q_min_ = base - sigma_d_;
    q_max_ = base + sigma_d_;
  }
}

double Waveform::q(double phase) const {
  if (kind_ == "biased_sine") return q_s_ + sigma_d_ * std::sin(phase);
  if (kind_ == "two_way_sine") return sigma_d_ * std::sin(phase);
  const double t = phase / (2 * std::numbers::pi * f_);
  if (t <= history_.front().first) return history_.front().second;
  if (t >= history_.back().first) return history_.back().second;
  auto it = std::upper_bound(history_.begin(), history_.end(), t,
                             [](double x, const std::pair<double, double>& p) { return x < p.first; });
  const auto& [t1, q1] = *it;
  const auto& [t0, q0] = *(it - 1);
  return q0 + (q1 - q0) * (t - t0) / (t1 - t0);
}

}  // namespace liq::lab
