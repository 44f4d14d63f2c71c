#include <gtest/gtest.h>

#include <limits>
#include <numbers>
#include <string>
#include <tuple>
#include <vector>

#include "core/mesh_checks.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/mesh/mesh.hpp"
#include "vfd/core/utilities/errors.hpp"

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

// makePlaneGrid builds its adjacency in closed form, and on a uniform grid
// (bit-identical cell edges) keeps one copy of the geometry of each kind of
// face, half-edge and vertex; the generic construction on the same arrays
// must give the identical mesh, uniform or not (sizes whose coordinates are
// not exact binary fractions), thin or wide, with several chunks per pass.
TEST(PlaneGrid, ClosedFormAdjacencyEqualsGenericConstruction) {
  for (const auto& [w, h, nx, ny] :
       std::vector<std::tuple<double, double, int, int>>{{1, 1, 1, 1},
                                                         {3, 1, 5, 1},
                                                         {1, 7, 1, 6},
                                                         {6, 1, 3, 1},
                                                         {2, 12, 1, 3},
                                                         {3, 2, 2, 2},
                                                         {512, 512, 16, 16},
                                                         {512, 256, 128, 64},
                                                         {3.7, 1.3, 13, 9},
                                                         {640, 480, 101, 77}}) {
    SCOPED_TRACE(std::to_string(nx) + " x " + std::to_string(ny));
    const Mesh grid = makePlaneGrid(w, h, nx, ny);
    test::expectConsistentAdjacency(grid);
    test::expectIdenticalMeshes(grid, Mesh(grid.positions(), grid.faces()));
  }
}

// The closed-form path rejects what the generic one rejects, with the same
// message (an infinite size gives a non-finite position).
TEST(PlaneGrid, InfiniteSizeIsRejectedLikeTheGenericConstruction) {
  try {
    makePlaneGrid(std::numeric_limits<double>::infinity(), 1.0, 4, 3);
    FAIL() << "no exception";
  } catch (const InvalidInputError& e) {
    EXPECT_STREQ(e.what(), "vertex 0 has a non-finite coordinate");
  }
}

// The parallel construction does not depend on the thread count (big enough
// for several chunks in every pass), on a plane and on a curved surface.
TEST(Mesh, ConstructionIndependentOfThreads) {
  MeshBuildOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const Mesh plane = makePlaneGrid(2.5, 1.5, 120, 90);
  const Mesh torus = makeTorus(1.0, 0.3, 120, 70);
  for (const Mesh* m : {&plane, &torus}) {
    const Mesh a(m->positions(), m->faces(), one), b(m->positions(), m->faces(), two);
    test::expectIdenticalMeshes(a, b);
    test::expectIdenticalMeshes(a, *m);
  }
}

}  // namespace
}  // namespace vfd
