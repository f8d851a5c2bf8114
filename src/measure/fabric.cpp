#include "measure/fabric.hpp"

#include <Eigen/Eigenvalues>
#include <cmath>

namespace liq::measure {

FabricMeasure fabric_of(const dem::Mat3& phi) {
  FabricMeasure m;
  m.phi = phi;
  Eigen::SelfAdjointEigenSolver<dem::Mat3> eig(phi, Eigen::EigenvaluesOnly);
  const auto& ev = eig.eigenvalues();  // ascending
  m.eigenvalues = {ev(2), ev(1), ev(0)};
  m.anisotropy = ev(2) - ev(0);
  const dem::Mat3 dev = phi - phi.trace() / 3.0 * dem::Mat3::Identity();
  m.a_c = 7.5 * std::sqrt(2.0 / 3.0 * dev.cwiseProduct(dev).sum());
  return m;
}

Fabric fabric(const std::vector<Contact>& contacts) {
  dem::Mat3 count = dem::Mat3::Zero(), weighted = dem::Mat3::Zero();
  double fsum = 0;
  for (const auto& c : contacts) {
    const dem::Mat3 nn = c.n * c.n.transpose();
    count += nn;
    weighted += c.fn * nn;
    fsum += c.fn;
  }
  Fabric f;
  if (contacts.empty()) return f;
  f.normals = fabric_of(count / double(contacts.size()));
  f.forces = fabric_of(fsum > 0 ? dem::Mat3(weighted / fsum) : dem::Mat3::Zero());
  return f;
}

}  // namespace liq::measure
