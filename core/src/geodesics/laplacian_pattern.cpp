#include "geodesics/laplacian_pattern.hpp"

#include <algorithm>
#include <type_traits>
#include <utility>

#include "vfd/core/geodesics/geodesic_heat.hpp"
#include "vfd/core/utilities/parallel.hpp"

namespace vfd {

namespace {
// The start of every sum: -0.0 + x is x for every x, signed zeros included.
template <class Scalar>
Scalar negativeZero() {
  if constexpr (std::is_same_v<Scalar, double>)
    return -0.0;
  else
    return Scalar(-0.0, -0.0);
}

int positionIn(const std::vector<int>& colptr, const std::vector<int>& rows, int column, int row) {
  const auto first = rows.begin() + colptr[column], last = rows.begin() + colptr[column + 1];
  return static_cast<int>(std::lower_bound(first, last, row) - rows.begin());
}
}  // namespace

LaplacianPattern::LaplacianPattern(const Mesh& mesh, int threads) : mesh_(&mesh) {
  const int n = mesh.numVertices(), nf = mesh.numFaces();
  // Candidate rows of each column: the vertex itself, then the two other
  // corners of every face around it (an interior edge twice).
  std::vector<int> start(n + 1, 0);
  for (int v = 0; v < n; ++v) start[v + 1] = 1;
  for (int f = 0; f < nf; ++f)
    for (int c = 0; c < 3; ++c) start[mesh.face(f)[c] + 1] += 2;
  for (int v = 0; v < n; ++v) start[v + 1] += start[v];
  std::vector<int> candidates(start[n]);
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int v = 0; v < n; ++v) candidates[fill[v]++] = v;
  for (int f = 0; f < nf; ++f) {
    const auto& t = mesh.face(f);
    for (int c = 0; c < 3; ++c) {
      candidates[fill[t[c]]++] = t[(c + 1) % 3];
      candidates[fill[t[c]]++] = t[(c + 2) % 3];
    }
  }
  std::vector<int> length(n);
  parallelChunks(n, threads, [&](long long lo, long long hi, int) {
    for (long long v = lo; v < hi; ++v) {
      const auto first = candidates.begin() + start[v], last = candidates.begin() + start[v + 1];
      std::sort(first, last);
      length[v] = static_cast<int>(std::unique(first, last) - first);
    }
  });
  colptr_.resize(n + 1);
  colptr_[0] = 0;
  for (int v = 0; v < n; ++v) colptr_[v + 1] = colptr_[v] + length[v];
  rows_.resize(colptr_[n]);
  diagonal_.resize(n);
  parallelChunks(n, threads, [&](long long lo, long long hi, int) {
    for (long long v = lo; v < hi; ++v) {
      std::copy_n(candidates.begin() + start[v], length[v], rows_.begin() + colptr_[v]);
      diagonal_[v] = positionIn(colptr_, rows_, static_cast<int>(v), static_cast<int>(v));
    }
  });
  ij_.resize(3 * static_cast<size_t>(nf));
  ji_.resize(3 * static_cast<size_t>(nf));
  parallelChunks(nf, threads, [&](long long lo, long long hi, int) {
    for (long long f = lo; f < hi; ++f) {
      const auto& t = mesh.face(static_cast<int>(f));
      for (int c = 0; c < 3; ++c) {
        const int i = t[(c + 1) % 3], j = t[(c + 2) % 3];
        ij_[3 * f + c] = positionIn(colptr_, rows_, j, i);
        ji_[3 * f + c] = positionIn(colptr_, rows_, i, j);
      }
    }
  });
}

template <class Scalar, class Fn>
Eigen::SparseMatrix<Scalar> LaplacianPattern::assemble(const std::vector<double>& w,
                                                       const Fn& off) const {
  const int n = size();
  const int nnz = colptr_[n];
  Eigen::SparseMatrix<Scalar> a(n, n);
  a.resizeNonZeros(nnz);
  std::copy(colptr_.begin(), colptr_.end(), a.outerIndexPtr());
  std::copy(rows_.begin(), rows_.end(), a.innerIndexPtr());
  Scalar* x = a.valuePtr();
  std::fill(x, x + nnz, negativeZero<Scalar>());
  // Faces in increasing order: the order of the triplets (see the header).
  const int nf = mesh_->numFaces();
  for (int f = 0; f < nf; ++f) {
    const auto& t = mesh_->face(f);
    for (int c = 0; c < 3; ++c) {
      const int k = 3 * f + c;
      const std::pair<Scalar, Scalar> e = off(k);
      x[ij_[k]] += e.first;
      x[ji_[k]] += e.second;
      x[diagonal_[t[(c + 1) % 3]]] += Scalar(w[k]);
      x[diagonal_[t[(c + 2) % 3]]] += Scalar(w[k]);
    }
  }
  return a;
}

Eigen::SparseMatrix<double> LaplacianPattern::cotangent(const std::vector<double>& w) const {
  return assemble<double>(w, [&](int k) { return std::pair{-w[k], -w[k]}; });
}

Eigen::SparseMatrix<std::complex<double>> LaplacianPattern::connection(
    const std::vector<double>& w, const std::vector<std::complex<double>>& r) const {
  return assemble<std::complex<double>>(w, [&](int k) {
    return std::pair{-w[k] * std::conj(r[k]), -w[k] * r[k]};
  });
}

std::vector<double> cornerHalfCotangents(const Mesh& mesh, int threads) {
  std::vector<double> w(3 * static_cast<size_t>(mesh.numFaces()));
  parallelChunks(mesh.numFaces(), threads, [&](long long lo, long long hi, int) {
    for (long long f = lo; f < hi; ++f)
      for (int c = 0; c < 3; ++c) w[3 * f + c] = halfCotangent(mesh, static_cast<int>(f), c);
  });
  return w;
}

}  // namespace vfd
