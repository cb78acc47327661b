// The 3D bridge as a VTK grid: points, cells and displacement fields line up with the model.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>

#include "vbi_monitor/core/io/solid_bridge_vtk.h"

namespace vbi {
namespace {

SolidBridgeModel smallBridge() {
  BoxGirderBridge b;
  b.spans = {12.0};
  b.girder = {2.0, 6.0, 3.0, 0.25, 0.25, 0.4};
  b.bearings = {0.5, 0.4, 0.3};
  b.tracks = {0.0};
  b.track_layer.slab_width = 2.6;
  b.rails.approach_length = 2.0;
  b.element_size = 3.0;
  return SolidBridgeModel(meshBoxGirderBridge(b));
}

TEST(SolidBridgeVtk, PointsCellsAndFieldsFollowTheModel) {
  const SolidBridgeModel model = smallBridge();
  const VtkMesh vtk = solidBridgeVtkMesh(model);
  const SolidMesh& mesh = model.mesh();
  const int rail_nodes = static_cast<int>(mesh.rails[0].node_x.size());
  ASSERT_EQ(vtk.points.rows(), mesh.numNodes() + 2 * rail_nodes);
  EXPECT_EQ(vtk.hexahedra.size(), mesh.hexahedra.size());
  EXPECT_EQ(vtk.lines.size(), 2u * (rail_nodes - 1));
  EXPECT_EQ(vtk.points(7, 1), mesh.nodes[7].y());
  const int first_rail_point = mesh.numNodes();
  EXPECT_EQ(vtk.points(first_rail_point + 3, 0), mesh.rails[0].node_x[3]);
  EXPECT_EQ(vtk.points(first_rail_point + 3, 1), mesh.rails[0].y);
  EXPECT_EQ(vtk.points(first_rail_point + 3, 2), mesh.rails[0].z);
  // A vector with a value in one solid DOF and one rail DOF.
  Eigen::VectorXd u = Eigen::VectorXd::Zero(model.numDofs());
  const int a = mesh.nodeSet("midspan_1")[0];
  u[model.solidDof(a, Axis::kY)] = 0.5;
  u[model.railDof(1, 4, 0)] = -0.25;
  const VtkPointVectors f = solidBridgeDisplacementField(model, u, "state");
  EXPECT_EQ(f.name, "state");
  ASSERT_EQ(f.values.rows(), vtk.points.rows());
  EXPECT_EQ(f.values(a, 1), 0.5);
  EXPECT_EQ(f.values(first_rail_point + rail_nodes + 4, 2), -0.25);
  EXPECT_EQ(f.values.cwiseAbs().sum(), 0.75);
  EXPECT_THROW(solidBridgeDisplacementField(model, Eigen::VectorXd::Zero(3), "x"),
               std::invalid_argument);
}

TEST(SolidBridgeVtk, WritesTheModesAsPointVectors) {
  const SolidBridgeModel model = smallBridge();
  EigenAnalysisOptions o;
  o.num_modes = 2;
  const ModalResult modes = computeModes(model.stiffnessMatrix(), model.massMatrix(), o);
  const std::string path = ::testing::TempDir() + "/solid_bridge_modes.vtu";
  writeSolidBridgeModes(path, model, modes);
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  const std::string t = text.str();
  const VtkMesh vtk = solidBridgeVtkMesh(model);
  const std::string counts = "NumberOfPoints=\"" + std::to_string(vtk.points.rows()) +
                             "\" NumberOfCells=\"" +
                             std::to_string(vtk.hexahedra.size() + vtk.lines.size()) + "\"";
  EXPECT_NE(t.find(counts), std::string::npos) << counts;
  EXPECT_NE(t.find("Name=\"mode_1\""), std::string::npos);
  EXPECT_NE(t.find("Name=\"mode_2\""), std::string::npos);
  EXPECT_EQ(t.find("Name=\"mode_3\""), std::string::npos);
  EXPECT_NE(t.find("Name=\"material\""), std::string::npos);
  std::remove(path.c_str());
}

}  // namespace
}  // namespace vbi
