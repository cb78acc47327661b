// The 3D bridge as a VTK unstructured grid: its hexahedra and rail lines, with displacement
// fields (a state, a mode shape) as point vectors, for ParaView ("Warp By Vector").
#pragma once

#include <string>
#include <vector>

#include "vbi_monitor/core/fem/eigen_analysis.h"
#include "vbi_monitor/core/fem/solid_bridge_model.h"
#include "vbi_monitor/core/io/vtk_writer.h"

namespace vbi {

/// Points: the solid nodes (same numbers), then every rail's nodes at (x, rail y, rail z), rail
/// after rail. Cells: the hexahedra, then each rail's elements as lines.
VtkMesh solidBridgeVtkMesh(const SolidBridgeModel& model);

/// A reduced displacement vector (state or mode) on those points, m: solid nodes their three
/// components, rail nodes (0, 0, w). Throws std::invalid_argument for a vector of the wrong size.
VtkPointVectors solidBridgeDisplacementField(const SolidBridgeModel& model,
                                             const Eigen::VectorXd& u, const std::string& name);

/// Writes the mesh with one vector field a mode, "mode_<k>" (1-based, mass-normalised, m per
/// sqrt(kg)), and the point scalar "material" (SolidMaterial of an element around the node;
/// rails -1). Throws as writeVtu does.
void writeSolidBridgeModes(const std::string& path, const SolidBridgeModel& model,
                           const ModalResult& modes);

}  // namespace vbi
