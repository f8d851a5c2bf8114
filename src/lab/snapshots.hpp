#pragma once
// VTK snapshots of the particles and of the contact network at the configured cycles (or, in
// a monotonic test, fractions of the target strain), with .pvd series for ParaView.
#include <string>
#include <utility>
#include <vector>

#include "dem/system.hpp"
#include "io/replica_spec.hpp"

namespace liq::lab {

class Snapshots {
 public:
  Snapshots(const io::OutputSpec& out, const dem::System& s);
  // Writes a snapshot when `progress` (cycles) passes the next requested value.
  void maybe_write(double progress, const dem::System& s);
  void checkpoint(dem::StateArchive& a);  // which snapshots were written, for the .pvd series

 private:
  void write(double at, const dem::System& s);
  std::string dir_;
  std::vector<double> at_;
  std::size_t next_ = 0;
  std::vector<std::pair<double, std::string>> particles_, contacts_;
};

}  // namespace liq::lab
