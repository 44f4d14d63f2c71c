#include <gtest/gtest.h>

#include <complex>
#include <cstring>
#include <memory>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "geodesics/laplacian_pattern.hpp"
#include "vfd/core/geodesics/geodesic_heat.hpp"
#include "vfd/core/geodesics/vector_heat.hpp"
#include "vfd/core/mesh/generators.hpp"

namespace vfd {
namespace {

// The face-by-face triplet assembly through setFromTriplets: the reference
// whose pattern and bits the direct assembly must reproduce.
Eigen::SparseMatrix<double> cotangentByTriplets(const Mesh& mesh) {
  std::vector<Eigen::Triplet<double>> trip;
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const auto& t = mesh.face(f);
    for (int c = 0; c < 3; ++c) {
      const double w = halfCotangent(mesh, f, c);
      const int i = t[(c + 1) % 3], j = t[(c + 2) % 3];
      trip.emplace_back(i, j, -w);
      trip.emplace_back(j, i, -w);
      trip.emplace_back(i, i, w);
      trip.emplace_back(j, j, w);
    }
  }
  Eigen::SparseMatrix<double> L(mesh.numVertices(), mesh.numVertices());
  L.setFromTriplets(trip.begin(), trip.end());
  return L;
}

// The same for the connection Laplacian, with the rotations written out from
// the mesh's normalized angles (vector_heat.hpp's convention).
Eigen::SparseMatrix<std::complex<double>> connectionByTriplets(const Mesh& mesh) {
  using Complex = std::complex<double>;
  std::vector<Eigen::Triplet<Complex>> trip;
  for (int f = 0; f < mesh.numFaces(); ++f) {
    for (int c = 0; c < 3; ++c) {
      const double w = halfCotangent(mesh, f, c);
      const int h = 3 * f + (c + 1) % 3;
      const int i = mesh.tail(h), j = mesh.head(h);
      const int k = Mesh::next(h);
      const double reverse =
          mesh.halfedgeAngle(k) +
          mesh.cornerAngle(Mesh::faceOf(k), Mesh::cornerOf(k)) / mesh.angleScale(mesh.tail(k));
      const Complex r = std::polar(1.0, reverse + std::numbers::pi - mesh.halfedgeAngle(h));
      trip.emplace_back(i, i, w);
      trip.emplace_back(j, j, w);
      trip.emplace_back(i, j, -w * std::conj(r));
      trip.emplace_back(j, i, -w * r);
    }
  }
  Eigen::SparseMatrix<Complex> L(mesh.numVertices(), mesh.numVertices());
  L.setFromTriplets(trip.begin(), trip.end());
  return L;
}

template <class Scalar>
void expectSameMatrixBits(const Eigen::SparseMatrix<Scalar>& a,
                          const Eigen::SparseMatrix<Scalar>& b, const std::string& what) {
  ASSERT_TRUE(a.isCompressed()) << what;
  ASSERT_EQ(a.rows(), b.rows()) << what;
  ASSERT_EQ(a.nonZeros(), b.nonZeros()) << what;
  for (int j = 0; j <= a.cols(); ++j)
    ASSERT_EQ(a.outerIndexPtr()[j], b.outerIndexPtr()[j]) << what << " column " << j;
  for (int p = 0; p < a.nonZeros(); ++p) {
    ASSERT_EQ(a.innerIndexPtr()[p], b.innerIndexPtr()[p]) << what << " entry " << p;
    ASSERT_EQ(std::memcmp(a.valuePtr() + p, b.valuePtr() + p, sizeof(Scalar)), 0)
        << what << " entry " << p << ": " << a.valuePtr()[p] << " vs " << b.valuePtr()[p];
  }
}

// A grid with jittered interior vertices: every corner weight differs, and
// some triangles are obtuse (negative weights).
Mesh jitteredPlaneGrid(int n, double amount) {
  const Mesh grid = makePlaneGrid(1.0, 1.0, n, n);
  std::vector<Vec3> p = grid.positions();
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(-amount, amount);
  for (auto& x : p)
    if (x.x() > 0 && x.x() < 1 && x.y() > 0 && x.y() < 1) x += Vec3(u(rng), u(rng), 0.0);
  return Mesh(p, grid.faces());
}

TEST(LaplacianPattern, CotangentAndConnectionLaplaciansAreTheBitsOfTheTripletAssembly) {
  // Closed, open, planar with right angles (zero weights, signed zeros),
  // jittered, several components.
  std::vector<std::pair<std::string, Mesh>> meshes;
  meshes.emplace_back("icosphere", makeIcosphere(1.0, 3));
  meshes.emplace_back("torus", makeTorus(1.0, 0.3, 24, 12));
  meshes.emplace_back("open cylinder", makeOpenCylinder(1.0, 2.0, 16, 5));
  meshes.emplace_back("plane grid", makePlaneGrid(2.0, 1.0, 9, 5));
  meshes.emplace_back("jittered grid", jitteredPlaneGrid(12, 0.03));
  meshes.emplace_back("disk with hole", makeDiskWithHole(0.5, 1.0, 3, 20));
  {
    const Mesh a = makeIcosphere(1.0, 1);
    std::vector<Vec3> p = a.positions();
    std::vector<Eigen::Vector3i> t = a.faces();
    const int n = static_cast<int>(p.size());
    for (const Vec3& x : a.positions()) p.push_back(x + Vec3(3, 0, 0));
    for (const auto& f : a.faces()) t.emplace_back(f + Eigen::Vector3i::Constant(n));
    meshes.emplace_back("two spheres", Mesh(p, t));
  }
  for (const auto& [name, mesh] : meshes) {
    expectSameMatrixBits(cotanLaplacian(mesh), cotangentByTriplets(mesh), name + ", cotangent");
    expectSameMatrixBits(connectionLaplacian(mesh), connectionByTriplets(mesh),
                         name + ", connection");
    // Thread count: the pattern's parallel parts do not change it.
    const LaplacianPattern one(mesh, 1), two(mesh, 2);
    const std::vector<double> w = cornerHalfCotangents(mesh, 2);
    expectSameMatrixBits(one.cotangent(w), two.cotangent(w), name + ", 1 vs 2 threads");
    for (int v = 0; v < mesh.numVertices(); ++v) {
      const int p = one.diagonalEntry(v);
      ASSERT_EQ(one.cotangent(w).innerIndexPtr()[p], v) << name << " vertex " << v;
    }
  }
}

TEST(LaplacianPattern, IsolatedVertexKeepsAZeroDiagonal) {
  const Mesh a = makeIcosphere(1.0, 1);
  std::vector<Vec3> p = a.positions();
  p.emplace_back(5, 5, 5);
  const Mesh mesh(p, a.faces());
  const int v = mesh.numVertices() - 1;
  const Eigen::SparseMatrix<double> L = cotanLaplacian(mesh);
  EXPECT_EQ(L.outerIndexPtr()[v + 1] - L.outerIndexPtr()[v], 1);
  EXPECT_EQ(L.coeff(v, v), 0.0);
  // Everything else is the triplet assembly's.
  const Eigen::SparseMatrix<double> ref = cotangentByTriplets(mesh);
  EXPECT_EQ(L.nonZeros(), ref.nonZeros() + 1);
  for (int j = 0; j < v; ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(ref, j); it; ++it)
      EXPECT_EQ(L.coeff(it.row(), j), it.value());
}

}  // namespace
}  // namespace vfd
