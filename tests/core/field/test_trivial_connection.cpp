// Trivial connections (Crane, Desbrun, Schröder 2010): the adjusted transport
// closes around every interior vertex and every generator, with one
// factorisation per mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <string>
#include <vector>

#include "vfd/core/field/trivial_connection.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/mesh/io/mesh_io.hpp"
#include "vfd/core/mesh/subdivision.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/rotation.hpp"

namespace vfd {
namespace {

std::shared_ptr<const Mesh> bundledMesh(const std::string& name, int levels) {
  const Mesh m = loadMesh(std::string(VFD_SOURCE_DIR) + "/meshes/" + name).mesh;
  return std::make_shared<const Mesh>(levels > 0 ? subdivide(m, levels).mesh : m);
}

// Largest |holonomy| (wrapped) of the adjusted transport around an interior
// vertex: the crossings of its incoming half-edges, counter-clockwise.
double largestVertexHolonomy(const TrivialConnectionSolver& s, const std::vector<double>& u) {
  const Mesh& m = s.mesh();
  double worst = 0;
  for (int v = 0; v < m.numVertices(); ++v) {
    if (m.isBoundaryVertex(v)) continue;
    double sum = 0;
    for (int h : m.outgoing(v)) sum += s.crossing(u, Mesh::prev(h));
    worst = std::max(worst, std::abs(wrapToPi(sum)));
  }
  return worst;
}

// Largest mismatch of the face angles propagated through the dual tree
// across every interior edge: 0 when every dual cycle (vertices and
// generators) has trivial holonomy.
double largestEdgeMismatch(const TrivialConnectionSolver& s, const std::vector<double>& u) {
  const Mesh& m = s.mesh();
  std::vector<double> phi(m.numFaces(), 0.0);
  for (int f : s.treeOrder()) {
    const int h = s.treeEntry(f);
    if (h >= 0) phi[f] = phi[Mesh::faceOf(h)] + s.crossing(u, h);
  }
  double worst = 0;
  for (int h = 0; h < m.numHalfedges(); ++h) {
    const int g = m.adjacentFace(h);
    if (g < 0) continue;
    worst = std::max(worst, std::abs(wrapToPi(phi[g] - phi[Mesh::faceOf(h)] - s.crossing(u, h))));
  }
  return worst;
}

TEST(TrivialConnection, ClosesAroundEveryVertexOnGenusZero) {
  const std::vector<std::pair<std::string, std::shared_ptr<const Mesh>>> meshes{
      {"icosphere", std::make_shared<const Mesh>(makeIcosphere(1.0, 3))},
      {"bunny_small s1", bundledMesh("bunny_small.obj", 1)},
      {"cow s1", bundledMesh("cow.obj", 1)}};
  for (const auto& [name, mesh] : meshes) {
    SCOPED_TRACE(name);
    ASSERT_EQ(mesh->eulerCharacteristic(), 2);
    TrivialConnectionSolver s(mesh);
    EXPECT_TRUE(s.generators().empty());
    const int n = mesh->numVertices();
    // Two sources; a source, a sink and two saddles... (sum 2 each time).
    const std::vector<IndexPrescription> ps{{{{n / 10, 1}, {n / 2, 1}}},
                                            {{{n / 7, 1}, {n / 3, 1}, {2 * n / 3, 1}, {n - 1, -1}}},
                                            {{{n / 5, 2}}}};
    for (const IndexPrescription& p : ps) {
      const std::vector<double> u = s.solve(p);
      EXPECT_LT(largestVertexHolonomy(s, u), 1e-9);
      EXPECT_LT(largestEdgeMismatch(s, u), 1e-9);
      // The holonomy is 2 pi k at the prescribed vertices, K_v elsewhere
      // before the adjustment: the adjustment's circulation around each
      // vertex is exactly 2 pi k_v - K_v.
      std::vector<int> k(n, 0);
      for (const auto& [v, i] : p.vertex_index) k[v] += i;
      double worst = 0;
      for (int v = 0; v < n; ++v) {
        double circulation = 0;
        for (int h : mesh->outgoing(v))
          circulation += s.crossing(u, Mesh::prev(h)) - s.leviCivita(Mesh::prev(h));
        worst = std::max(worst, std::abs(circulation - (2 * std::numbers::pi * k[v] -
                                                        mesh->gaussianCurvature(v))));
      }
      EXPECT_LT(worst, 1e-9);
    }
    EXPECT_EQ(s.factorisations(), 1);
  }
}

TEST(TrivialConnection, RejectsIndicesThatDoNotSumToChi) {
  auto mesh = std::make_shared<const Mesh>(makeIcosphere(1.0, 2));
  TrivialConnectionSolver s(mesh);
  EXPECT_THROW(s.solve({{{0, 1}}}), InvalidInputError);
  EXPECT_THROW(s.solve({{{0, 1}, {5, 1}, {9, -1}}}), InvalidInputError);
  EXPECT_THROW(s.solve({}), InvalidInputError);
  EXPECT_THROW(s.solve({{{mesh->numVertices(), 2}}}), InvalidInputError);
  EXPECT_NO_THROW(s.solve({{{0, 1}, {5, 1}}}));
  try {
    s.solve({{{0, 1}}});
  } catch (const InvalidInputError& e) {
    EXPECT_NE(std::string(e.what()).find("sum to 1"), std::string::npos) << e.what();
  }
}

TEST(TrivialConnection, OneFactorisationForManySolves) {
  auto mesh = bundledMesh("bunny_small.obj", 1);
  TrivialConnectionSolver s(mesh);
  const int n = mesh->numVertices();
  for (int i = 0; i < 10; ++i) {
    const std::vector<double> u = s.solve({{{(i * 733) % n, 1}, {(i * 2111 + 17) % n, 1}}});
    EXPECT_LT(largestVertexHolonomy(s, u), 1e-9);
  }
  EXPECT_EQ(s.factorisations(), 1);
}

// Handles and boundary loops: 2g + b - 1 generators (2g when closed), whose
// holonomy is a multiple of 2 pi after the solve, so the face field closes.
TEST(TrivialConnection, GeneratorsCloseOnHandlesAndBoundaries) {
  struct Case {
    const char* name;
    std::shared_ptr<const Mesh> mesh;
    int generators;
  };
  const std::vector<Case> cases{
      {"torus", std::make_shared<const Mesh>(makeTorus(1.0, 0.35, 48, 24)), 2},
      {"genus 2", std::make_shared<const Mesh>(makeGenus2(2)), 4},
      {"open cylinder", std::make_shared<const Mesh>(makeOpenCylinder(1.0, 2.0, 32, 8)), 1},
      {"disk with hole", std::make_shared<const Mesh>(makeDiskWithHole(0.5, 1.0, 4, 32)), 1},
      {"plane", std::make_shared<const Mesh>(makePlaneGrid(4, 3, 8, 6)), 0}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.name);
    TrivialConnectionSolver s(c.mesh);
    EXPECT_EQ(static_cast<int>(s.generators().size()), c.generators);
    const int chi = c.mesh->eulerCharacteristic();
    IndexPrescription p;
    const int n = c.mesh->numVertices();
    // Closed: chi spread as -1s (genus > 0); with boundary: one +1 anywhere.
    if (c.mesh->boundaryLoops().empty()) {
      for (int i = 0; i < -chi; ++i) p.vertex_index.emplace_back((i * 97 + 5) % n, -1);
    } else {
      for (int v = 0; v < n; ++v)
        if (!c.mesh->isBoundaryVertex(v)) {
          p.vertex_index.emplace_back(v, 1);
          break;
        }
    }
    const std::vector<double> u = s.solve(p);
    EXPECT_LT(largestVertexHolonomy(s, u), 1e-9);
    EXPECT_LT(largestEdgeMismatch(s, u), 1e-9);
    for (const DualPath& g : s.generators()) {
      const double t = s.transport(u, g);
      EXPECT_LT(std::abs(t - 2 * std::numbers::pi * std::round(t / (2 * std::numbers::pi))), 1e-9);
    }
  }
}

// twist() turns the transport along a path by the asked angle and keeps
// every holonomy.
TEST(TrivialConnection, TwistKeepsTheSingularities) {
  auto mesh = std::make_shared<const Mesh>(makeTorus(1.0, 0.35, 48, 24));
  TrivialConnectionSolver s(mesh);
  const int n = mesh->numVertices();
  const std::vector<double> u = s.solve({{{10, 1}, {n / 2, -1}}});
  const DualPath a = s.treePath(3, mesh->numFaces() / 2);
  const DualPath b = s.treePath(7, mesh->numFaces() / 3);
  const std::vector<double> t = s.twist(u, {a, b}, {0.7, -1.1});
  EXPECT_NEAR(s.transport(t, a) - s.transport(u, a), 0.7, 1e-9);
  EXPECT_NEAR(s.transport(t, b) - s.transport(u, b), -1.1, 1e-9);
  EXPECT_LT(largestVertexHolonomy(s, t), 1e-9);
  EXPECT_LT(largestEdgeMismatch(s, t), 1e-9);
  EXPECT_THROW(s.twist(u, {a, a}, {0.1, 0.2}), InvalidInputError);
}

// solveTwisted solves the prescription and the chains' columns in one pass
// over the factor: the same u, bit for bit, as solve() then twist() with the
// angles it computes from the untwisted u; on a torus (generators) and on a
// disk (boundary).
TEST(TrivialConnection, SolveTwistedIsSolveThenTwist) {
  for (const auto& mesh : {std::make_shared<const Mesh>(makeTorus(1.0, 0.35, 48, 24)),
                           std::make_shared<const Mesh>(makePlaneGrid(1.0, 1.0, 24, 24))}) {
    TrivialConnectionSolver s(mesh);
    const int n = mesh->numVertices(), nf = mesh->numFaces();
    const IndexPrescription p{{{n / 3 + 5, 1}, {n / 2 + 7, -1}}};
    std::vector<DualChain> chains{chainOf(s.treePath(3, nf / 2)), chainOf(s.treePath(7, nf / 3))};
    // A weighted chain with repeated crossings (as the mean of paths is).
    for (int h : s.treePath(5, nf - 9)) chains[1].emplace_back(h, 0.25);
    auto angles = [&](const std::vector<double>& u) {
      return std::vector<double>{0.3 + 0.1 * s.transport(u, chains[0]),
                                 -0.8 + 0.05 * s.transport(u, chains[1])};
    };
    const std::vector<double> u = s.solve(p);
    const std::vector<double> twisted = s.twist(u, chains, angles(u));
    const std::vector<double> together = s.solveTwisted(p, chains, angles);
    ASSERT_EQ(together.size(), twisted.size());
    for (size_t e = 0; e < twisted.size(); ++e) ASSERT_EQ(together[e], twisted[e]) << e;
    EXPECT_NEAR(s.transport(together, chains[0]) - s.transport(u, chains[0]), angles(u)[0], 1e-9);
    EXPECT_EQ(
        s.solveTwisted(p, {}, [](const std::vector<double>&) { return std::vector<double>{}; }), u);
  }
}

}  // namespace
}  // namespace vfd
