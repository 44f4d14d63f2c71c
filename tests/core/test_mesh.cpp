#include <gtest/gtest.h>

#include <numbers>

#include "vfd/core/errors.hpp"
#include "vfd/core/generators.hpp"
#include "vfd/core/mesh.hpp"

namespace vfd {
namespace {

TEST(PlaneGrid, CountsAndTopology) {
  const Mesh m = makePlaneGrid(512, 256, 8, 4);
  EXPECT_EQ(m.numVertices(), 9 * 5);
  EXPECT_EQ(m.numFaces(), 2 * 8 * 4);
  EXPECT_EQ(m.eulerCharacteristic(), 1);
  EXPECT_EQ(m.boundaryLoops().size(), 1u);
  EXPECT_EQ(m.boundaryLoops()[0].size(), 2u * (8 + 4));
  EXPECT_EQ(m.numComponents(), 1);
  EXPECT_TRUE(m.isPlanar());
}

TEST(PlaneGrid, FramesAreExactlyXAndMinusY) {
  const Mesh m = makePlaneGrid(10, 10, 3, 3);
  for (int f = 0; f < m.numFaces(); ++f) {
    EXPECT_EQ(m.faceNormal(f), Vec3(0, 0, -1));
    EXPECT_EQ(m.faceFrame(f).e1, Vec3(1, 0, 0));
    EXPECT_EQ(m.faceFrame(f).e2, Vec3(0, -1, 0));
    EXPECT_TRUE(m.isLinearFace(f));
    for (int c = 0; c < 3; ++c) EXPECT_EQ(m.cornerTransport(f, c), 0.0);
  }
  for (int v = 0; v < m.numVertices(); ++v) {
    EXPECT_EQ(m.vertexFrame(v).e1, Vec3(1, 0, 0));
    EXPECT_EQ(m.angleScale(v), 1.0);
  }
}

TEST(PlaneGrid, InteriorVerticesHaveFullAngle) {
  const Mesh m = makePlaneGrid(4, 4, 4, 4);
  for (int v = 0; v < m.numVertices(); ++v) {
    if (m.isBoundaryVertex(v)) continue;
    EXPECT_NEAR(m.totalAngle(v), 2 * std::numbers::pi, 1e-12);
    EXPECT_EQ(m.outgoing(v).size(), 6u);
  }
}

TEST(Mesh, RejectsBadFaces) {
  std::vector<Vec3> p{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}};
  EXPECT_THROW(Mesh(p, {Eigen::Vector3i(0, 1, 3)}), InvalidInputError);
  EXPECT_THROW(Mesh(p, {Eigen::Vector3i(0, 1, 1)}), InvalidInputError);
  EXPECT_THROW(Mesh(p, {Eigen::Vector3i(0, 1, 2), Eigen::Vector3i(0, 1, 2)}), InvalidInputError);
  std::vector<Vec3> line{{0, 0, 0}, {1, 0, 0}, {2, 0, 0}};
  EXPECT_THROW(Mesh(line, {Eigen::Vector3i(0, 1, 2)}), InvalidInputError);
}

}  // namespace
}  // namespace vfd
