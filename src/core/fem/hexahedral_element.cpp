#include "vbi_monitor/core/fem/hexahedral_element.h"

#include <stdexcept>

namespace vbi {

// Stub: the implementation follows.
HexMatrix hexahedronStiffness(const HexNodes&, const IsotropicMaterial&, HexFormulation) {
  throw std::logic_error("hexahedronStiffness: not implemented yet");
}
HexMatrix hexahedronConsistentMass(const HexNodes&, double) {
  throw std::logic_error("hexahedronConsistentMass: not implemented yet");
}
double hexahedronVolume(const HexNodes&) {
  throw std::logic_error("hexahedronVolume: not implemented yet");
}

}  // namespace vbi
