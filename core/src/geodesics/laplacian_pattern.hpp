#pragma once
// Internal: the sparsity pattern of a mesh's cotangent Laplacian and where
// each corner's weight goes in it, so that the cotangent and connection
// Laplacians (and the heat systems made from them) are written straight into
// compressed columns instead of going through Eigen's setFromTriplets, which
// sorts 12 triplets per face and was most of their assembly.
//
// Bits: setFromTriplets of the face-by-face triplets (corner c of face f
// adds its weight to (i, i), (j, j), (i, j) and (j, i), i and j the face's
// other two corners; faces in increasing order) sums the duplicates of an
// entry in triplet order. The assembly here adds in that order too: a
// diagonal entry face by face starting from -0.0 (so that the first term is
// kept as it is, signed zeros included); an off-diagonal entry has at most
// two terms (the mesh is manifold and consistently oriented, so an edge has
// at most two faces), whose sum does not depend on their order. The values
// are therefore bit for bit those of the triplet assembly, and so is the
// pattern (each column: its vertex and the vertex's neighbours, rows sorted),
// except that an isolated vertex keeps an explicit zero diagonal.
#include <Eigen/SparseCore>
#include <complex>
#include <vector>

#include "vfd/core/mesh/mesh.hpp"

namespace vfd {

class LaplacianPattern {
 public:
  /// The pattern of mesh's cotangent Laplacian; faces split over `threads`
  /// workers (0: all) where the work is independent.
  explicit LaplacianPattern(const Mesh& mesh, int threads = 0);

  int size() const { return static_cast<int>(colptr_.size()) - 1; }
  /// The pattern in compressed columns: column j's rows (sorted) are
  /// rows()[colptr()[j] .. colptr()[j + 1]).
  const std::vector<int>& colptr() const { return colptr_; }
  const std::vector<int>& rows() const { return rows_; }
  /// Position of entry (v, v) in the values of the matrices below.
  int diagonalEntry(int v) const { return diagonal_[v]; }

  /// The cotangent Laplacian from the corner weights w (w[3f + c]: half the
  /// cotangent at corner c of face f, the weight of the opposite edge):
  /// +w on both diagonals, -w on both off-diagonal entries.
  Eigen::SparseMatrix<double> cotangent(const std::vector<double>& w) const;

  /// The connection Laplacian from the corner weights w and the rotations r
  /// (r[3f + c]: from T_i to T_j along the edge i -> j opposite corner c):
  /// +w on both diagonals, -w conj(r) at (i, j), -w r at (j, i).
  Eigen::SparseMatrix<std::complex<double>> connection(
      const std::vector<double>& w, const std::vector<std::complex<double>>& r) const;

 private:
  template <class Scalar, class Fn>
  Eigen::SparseMatrix<Scalar> assemble(const std::vector<double>& w, const Fn& off) const;

  const Mesh* mesh_;
  std::vector<int> colptr_, rows_, diagonal_;
  // Per corner k = 3f + c: positions of (i, j) and (j, i).
  std::vector<int> ij_, ji_;
};

/// Half the cotangent of every corner (halfCotangent, geodesic_heat.hpp),
/// indexed 3f + c; faces split over `threads` workers (0: all).
std::vector<double> cornerHalfCotangents(const Mesh& mesh, int threads = 0);

}  // namespace vfd
