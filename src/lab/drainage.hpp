#pragma once
// The pore fluid's boundary during undrained loading (DESIGN.md section 3, "effects"): the lab
// simulates the skeleton only, so a drainage law says which volume the lateral boundary holds
// each step, given the pore pressure u = sigma'_3c - sigma'_3 (the total lateral stress is the
// cell pressure, constant). `undrained` holds the volume at V0 exactly (the paper's constant
// volume method, the default); other laws let it change with the fluid's compressibility or
// its flow out of the specimen. The servo, ru and the criteria keep their meaning. Each law
// books the work the volume change does on the fluid, split into what the fluid stores and
// what drainage dissipates (J). One law per file (drainage_<name>.cpp), declared to the config
// reader (io/drainage_laws.hpp) and registered here from that file.
#include <functional>
#include <memory>
#include <string>

#include "dem/state_archive.hpp"
#include "io/drainage_laws.hpp"
#include "io/replica_spec.hpp"

namespace liq::lab {

class DrainageLaw {
 public:
  virtual ~DrainageLaw() = default;
  // At the start of loading: the specimen's volume (m3) and porosity.
  virtual void start(double volume, double porosity) = 0;
  // Throws (naming the bound) when the law's explicit coupling, one step behind u, would be
  // unstable for a skeleton of bulk modulus at most K (Pa) at physical steps of dt_phys (s).
  virtual void check_stable(double, double) const {}
  // The volume to hold over the coming step, from the pore pressure now (Pa) and the step's
  // physical duration (s; the engine's physical clock).
  virtual double target_volume(double u, double dt_phys) = 0;
  // Fluid energies since start(), J: stored in the compressed fluid, dissipated by drainage.
  virtual double stored() const { return 0; }
  virtual double drained() const { return 0; }
  // Saves or restores the law's state since start() (a checkpoint).
  virtual void checkpoint(dem::StateArchive&) {}
};

// Builds the configured law (validated by the config reader against its declaration).
std::unique_ptr<DrainageLaw> make_drainage(const io::DrainageSpec& spec);

using DrainageMaker = std::function<std::unique_ptr<DrainageLaw>(const dem::LawParams&)>;
// Declares the law to the config reader and registers its maker (call from the law's file).
bool register_drainage(io::DrainageDeclaration declaration, DrainageMaker make);

}  // namespace liq::lab
