// Writes a mesh with point fields as a VTK XML UnstructuredGrid file (.vtu, ASCII), readable by
// ParaView: hexahedral solids, beam lines, displacements and mode shapes as point vectors.
#pragma once

#include <Eigen/Core>

#include <array>
#include <string>
#include <vector>

namespace vbi {

/// A mesh in plain types (io sits beside fem, not above its element types): points in m,
/// cells as 0-based point indices.
struct VtkMesh {
  /// Point coordinates, one row a point (x, y, z), m.
  Eigen::Matrix<double, Eigen::Dynamic, 3> points;
  /// 8-node hexahedra in VTK_HEXAHEDRON (= ABAQUS C3D8) node order; VTK cell type 12.
  std::vector<std::array<int, 8>> hexahedra;
  /// 2-node lines (beams, rails); VTK cell type 3.
  std::vector<std::array<int, 2>> lines;
};

/// A named point field: vectors (one row a point, 3 components) or scalars (one value a point).
struct VtkPointVectors {
  std::string name;
  Eigen::Matrix<double, Eigen::Dynamic, 3> values;
};
struct VtkPointScalars {
  std::string name;
  Eigen::VectorXd values;
};

/// `s` with & < > " ' as XML entities: for names and file names in XML attributes.
std::string xmlEscaped(const std::string& s);

/// Writes `mesh` and the fields to `path`; the first vector and the first scalar field are the
/// active ones. Throws std::invalid_argument for a cell index out of range, a field whose row
/// count is not the number of points, an empty or duplicate field name, or a non-finite value;
/// std::runtime_error naming the file if it cannot be written.
void writeVtu(const std::string& path, const VtkMesh& mesh,
              const std::vector<VtkPointVectors>& vectors = {},
              const std::vector<VtkPointScalars>& scalars = {});

}  // namespace vbi
