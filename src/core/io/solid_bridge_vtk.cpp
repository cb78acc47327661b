#include "vbi_monitor/core/io/solid_bridge_vtk.h"

#include <stdexcept>

namespace vbi {

VtkMesh solidBridgeVtkMesh(const SolidBridgeModel& model) {
  const SolidMesh& mesh = model.mesh();
  int rail_points = 0;
  for (const auto& r : mesh.rails) rail_points += static_cast<int>(r.node_x.size());
  VtkMesh out;
  out.points.resize(mesh.numNodes() + rail_points, 3);
  for (int n = 0; n < mesh.numNodes(); ++n) out.points.row(n) = mesh.nodes[n].transpose();
  out.hexahedra = mesh.hexahedra;
  int p = mesh.numNodes();
  for (const auto& r : mesh.rails) {
    for (size_t j = 0; j < r.node_x.size(); ++j) {
      out.points.row(p + static_cast<int>(j)) << r.node_x[j], r.y, r.z;
      if (j > 0) out.lines.push_back({p + static_cast<int>(j) - 1, p + static_cast<int>(j)});
    }
    p += static_cast<int>(r.node_x.size());
  }
  return out;
}

VtkPointVectors solidBridgeDisplacementField(const SolidBridgeModel& model,
                                             const Eigen::VectorXd& u, const std::string& name) {
  const SolidMesh& mesh = model.mesh();
  const auto solid = model.nodeDisplacements(u);  // checks the size
  int rail_points = 0;
  for (const auto& r : mesh.rails) rail_points += static_cast<int>(r.node_x.size());
  VtkPointVectors f;
  f.name = name;
  f.values = Eigen::Matrix<double, Eigen::Dynamic, 3>::Zero(mesh.numNodes() + rail_points, 3);
  f.values.topRows(mesh.numNodes()) = solid;
  int p = mesh.numNodes();
  for (int r = 0; r < model.numLines(); ++r) {
    const int nr = static_cast<int>(mesh.rails[r].node_x.size());
    for (int j = 0; j < nr; ++j) {
      const int d = model.railDof(r, j, 0);
      f.values(p + j, 2) = d >= 0 ? u[d] : 0.0;
    }
    p += nr;
  }
  return f;
}

void writeSolidBridgeModes(const std::string& path, const SolidBridgeModel& model,
                           const ModalResult& modes) {
  const VtkMesh mesh = solidBridgeVtkMesh(model);
  std::vector<VtkPointVectors> fields;
  for (int k = 0; k < modes.shapes.cols(); ++k) {
    fields.push_back(solidBridgeDisplacementField(model, modes.shapes.col(k),
                                                  "mode_" + std::to_string(k + 1)));
  }
  VtkPointScalars material{"material", Eigen::VectorXd::Constant(mesh.points.rows(), -1.0)};
  const SolidMesh& sm = model.mesh();
  for (int e = 0; e < sm.numElements(); ++e)
    for (int n : sm.hexahedra[e]) material.values[n] = static_cast<double>(sm.elementMaterial(e));
  writeVtu(path, mesh, fields, {material});
}

}  // namespace vbi
