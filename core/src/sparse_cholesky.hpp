#pragma once
// Internal: factorisation of a sparse symmetric (Hermitian) positive
// definite matrix, reused for many solves. With CHOLMOD (VFD_HAVE_CHOLMOD,
// Debian libsuitesparse-dev) it is CHOLMOD's supernodal Cholesky, several
// times faster to factor and to solve on large meshes; without it Eigen's
// SimplicialLDLT, so that vfd_core still builds with Eigen alone.
#include <Eigen/SparseCore>
#include <memory>

namespace vfd {

template <class Scalar>
class SparseCholesky {
 public:
  using Matrix = Eigen::SparseMatrix<Scalar>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;

  /// Factorises a (both triangles stored; the lower one is read).
  explicit SparseCholesky(const Matrix& a);
  ~SparseCholesky();
  SparseCholesky(const SparseCholesky&) = delete;
  SparseCholesky& operator=(const SparseCholesky&) = delete;

  /// False when the factorisation failed (not positive definite).
  bool ok() const;
  /// Solves a x = b. Safe to call from several threads (CHOLMOD's workspace
  /// is shared by the solves of one factorisation, so they are serialised).
  Vector solve(const Vector& b) const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

}  // namespace vfd
