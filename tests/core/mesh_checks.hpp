#pragma once
// Property checks shared by the mesh test files: adjacency invariants, vertex
// fans, boundary loops and the discrete Gauss-Bonnet theorem.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cstring>
#include <numbers>
#include <set>

#include "vfd/core/mesh/mesh.hpp"

namespace vfd::test {

/// Asserts every adjacency invariant of `m` (twins, edges, fans, loops).
inline void expectConsistentAdjacency(const Mesh& m) {
  int boundary_halfedges = 0;
  for (int h = 0; h < m.numHalfedges(); ++h) {
    const int t = m.twin(h);
    if (t < 0) {
      ++boundary_halfedges;
      EXPECT_TRUE(m.isBoundaryEdge(m.edgeOf(h)));
      continue;
    }
    ASSERT_EQ(m.twin(t), h);
    EXPECT_EQ(m.tail(t), m.head(h));
    EXPECT_EQ(m.head(t), m.tail(h));
    EXPECT_EQ(m.edgeOf(t), m.edgeOf(h));
  }
  for (int e = 0; e < m.numEdges(); ++e) EXPECT_EQ(m.edgeOf(m.edgeHalfedge(e)), e);
  std::vector<int> out_count(m.numVertices(), 0);
  for (int h = 0; h < m.numHalfedges(); ++h) ++out_count[m.tail(h)];
  for (int v = 0; v < m.numVertices(); ++v) {
    const auto& fan = m.outgoing(v);
    ASSERT_EQ(static_cast<int>(fan.size()), out_count[v]) << "vertex " << v;
    std::set<int> distinct(fan.begin(), fan.end());
    EXPECT_EQ(distinct.size(), fan.size());
    for (std::size_t k = 0; k < fan.size(); ++k) {
      EXPECT_EQ(m.tail(fan[k]), v);
      // Counter-clockwise order: the next outgoing edge is the twin of prev().
      if (k + 1 < fan.size()) {
        EXPECT_EQ(m.twin(Mesh::prev(fan[k])), fan[k + 1]) << "vertex " << v;
      }
    }
    if (fan.empty()) continue;
    if (m.isBoundaryVertex(v)) {
      EXPECT_LT(m.twin(fan.front()), 0);
      EXPECT_LT(m.twin(Mesh::prev(fan.back())), 0);
    } else {
      EXPECT_EQ(m.twin(Mesh::prev(fan.back())), fan.front())
          << "interior fan of " << v << " not closed";
    }
  }
  int loop_vertices = 0;
  for (const auto& loop : m.boundaryLoops()) {
    loop_vertices += static_cast<int>(loop.size());
    for (int v : loop) EXPECT_TRUE(m.isBoundaryVertex(v));
  }
  EXPECT_EQ(loop_vertices, boundary_halfedges);
  // Each interior edge has two half-edges, each boundary edge one.
  EXPECT_EQ(2 * m.numEdges(), m.numHalfedges() + boundary_halfedges);
  EXPECT_EQ(m.eulerCharacteristic(), m.numVertices() - m.numEdges() + m.numFaces());
  for (int f = 0; f < m.numFaces(); ++f) EXPECT_NEAR(m.faceNormal(f).norm(), 1.0, 1e-12);
}

/// Discrete Gauss-Bonnet: sum over interior vertices of (2pi - theta) plus
/// sum over boundary vertices of (pi - theta) equals 2 pi chi.
inline double gaussBonnetDefect(const Mesh& m) {
  double total = 0;
  for (int v = 0; v < m.numVertices(); ++v) {
    if (m.outgoing(v).empty()) continue;
    total += (m.isBoundaryVertex(v) ? std::numbers::pi : 2 * std::numbers::pi) - m.totalAngle(v);
  }
  return total - 2 * std::numbers::pi * m.eulerCharacteristic();
}

/// Signed volume enclosed (positive when a closed mesh faces outwards).
inline double signedVolume(const Mesh& m) {
  double v6 = 0;
  for (int f = 0; f < m.numFaces(); ++f) {
    const auto& t = m.face(f);
    v6 += m.position(t[0]).dot(m.position(t[1]).cross(m.position(t[2])));
  }
  return v6 / 6;
}

/// Asserts that a and b are the same mesh bit for bit: arrays, adjacency,
/// fans, loops, components and every cached geometric quantity.
inline void expectIdenticalMeshes(const Mesh& a, const Mesh& b) {
  ASSERT_EQ(a.numVertices(), b.numVertices());
  ASSERT_EQ(a.numFaces(), b.numFaces());
  ASSERT_EQ(a.numEdges(), b.numEdges());
  EXPECT_EQ(a.positions(), b.positions());
  EXPECT_EQ(a.faces(), b.faces());
  auto same = [](double x, double y) { return std::memcmp(&x, &y, sizeof(double)) == 0; };
  auto same3 = [&](const Vec3& x, const Vec3& y) {
    return same(x.x(), y.x()) && same(x.y(), y.y()) && same(x.z(), y.z());
  };
  auto sameFrame = [&](const Frame& x, const Frame& y) {
    return same3(x.e1, y.e1) && same3(x.e2, y.e2) && same3(x.n, y.n);
  };
  int mismatches = 0;
  for (int h = 0; h < a.numHalfedges(); ++h) {
    const int f = Mesh::faceOf(h), c = Mesh::cornerOf(h);
    const bool ok = a.twin(h) == b.twin(h) && a.edgeOf(h) == b.edgeOf(h) &&
                    same(a.halfedgeAngle(h), b.halfedgeAngle(h)) &&
                    same(a.cornerAngle(f, c), b.cornerAngle(f, c)) &&
                    same(a.cornerLocal(f, c).x(), b.cornerLocal(f, c).x()) &&
                    same(a.cornerLocal(f, c).y(), b.cornerLocal(f, c).y()) &&
                    same(a.cornerTransport(f, c), b.cornerTransport(f, c)) &&
                    same(a.cornerTransportCos(f, c), b.cornerTransportCos(f, c)) &&
                    same(a.cornerTransportSin(f, c), b.cornerTransportSin(f, c));
    if (!ok && ++mismatches <= 5) ADD_FAILURE() << "half-edge " << h << " differs";
  }
  for (int e = 0; e < a.numEdges(); ++e)
    if (a.edgeHalfedge(e) != b.edgeHalfedge(e) && ++mismatches <= 5)
      ADD_FAILURE() << "edge " << e << " differs";
  for (int f = 0; f < a.numFaces(); ++f) {
    const bool ok = sameFrame(a.faceFrame(f), b.faceFrame(f)) &&
                    same3(a.faceNormal(f), b.faceNormal(f)) && same(a.faceArea(f), b.faceArea(f)) &&
                    a.faceComponent()[f] == b.faceComponent()[f];
    if (!ok && ++mismatches <= 5) ADD_FAILURE() << "face " << f << " differs";
  }
  for (int v = 0; v < a.numVertices(); ++v) {
    const auto fa = a.outgoing(v), fb = b.outgoing(v);
    const bool ok =
        std::equal(fa.begin(), fa.end(), fb.begin(), fb.end()) && fa.size() == fb.size() &&
        (fa.empty() || (fa.front() == fb.front() && fa.back() == fb.back() &&
                        fa[fa.size() / 2] == fb[fb.size() / 2])) &&
        a.isBoundaryVertex(v) == b.isBoundaryVertex(v) &&
        sameFrame(a.vertexFrame(v), b.vertexFrame(v)) &&
        same3(a.vertexNormal(v), b.vertexNormal(v)) && same(a.totalAngle(v), b.totalAngle(v)) &&
        same(a.angleScale(v), b.angleScale(v));
    if (!ok && ++mismatches <= 5) ADD_FAILURE() << "vertex " << v << " differs";
  }
  EXPECT_EQ(mismatches, 0);
  EXPECT_EQ(a.boundaryLoops(), b.boundaryLoops());
  EXPECT_EQ(a.numComponents(), b.numComponents());
  EXPECT_EQ(a.isPlanar(), b.isPlanar());
  EXPECT_TRUE(same(a.meanEdgeLength(), b.meanEdgeLength()));
  EXPECT_TRUE(same3(a.bboxMin(), b.bboxMin()));
  EXPECT_TRUE(same3(a.bboxMax(), b.bboxMax()));
}

}  // namespace vfd::test
