#include "vbi_monitor/core/io/vtk_writer.h"

#include <stdexcept>

namespace vbi {

// Stub: the implementation follows.
void writeVtu(const std::string&, const VtkMesh&, const std::vector<VtkPointVectors>&,
              const std::vector<VtkPointScalars>&) {
  throw std::logic_error("writeVtu: not implemented yet");
}

}  // namespace vbi
