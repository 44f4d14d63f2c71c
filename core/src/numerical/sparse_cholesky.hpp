#pragma once
// Internal: Cholesky factorisation L L^H = P A P^T of a sparse symmetric
// (Hermitian) positive definite matrix, reused for many solves. The factor
// is computed by CHOLMOD (VFD_HAVE_CHOLMOD, Debian libsuitesparse-dev) with
// a METIS nested-dissection ordering, or by Eigen's SimplicialLLT (AMD
// ordering) so that vfd_core still builds with Eigen alone. The solves are
// our own: a forward substitution that skips zero entries (a point source's
// right-hand side touches only its elimination-tree path) and both
// substitutions split over the two largest independent subtrees, run on two
// threads with the same arithmetic as on one.
#include <Eigen/SparseCore>
#include <memory>
#include <vector>

#include "numerical/cholmod_plugin.hpp"

namespace vfd {

template <class Scalar>
class SparseCholesky {
 public:
  using Matrix = Eigen::SparseMatrix<Scalar>;
  using Vector = Eigen::Matrix<Scalar, Eigen::Dynamic, 1>;
  using Block = Eigen::Matrix<Scalar, Eigen::Dynamic, Eigen::Dynamic>;

  /// Factorises a (both triangles stored; the lower one is read). threads:
  /// workers for the solves (0 = all hardware threads; at most two are used).
  /// ordering: null to compute a fill-reducing one, or the ordering() of a
  /// factor of a matrix with the same pattern, which gives the factor the
  /// computed ordering would (the same bits) without computing it again
  /// (with CHOLMOD; Eigen's fallback orders by AMD regardless).
  explicit SparseCholesky(const Matrix& a, int threads = 0,
                          const std::vector<int>* ordering = nullptr);

  /// False when the factorisation failed (not positive definite).
  bool ok() const { return ok_; }
  /// The fill-reducing ordering a factorisation of a (its pattern: values
  /// are not read) computes, for factorising several matrices of that
  /// pattern at once with it. Empty without CHOLMOD or when a is not square.
  static std::vector<int> fillReducingOrdering(const Matrix& a);
  /// The same for an n x n pattern given in compressed columns (colptr: n +
  /// 1 entries; rows: both triangles, sorted within each column).
  static std::vector<int> fillReducingOrdering(int n, const std::vector<int>& colptr,
                                               const std::vector<int>& rows);
  /// The permutation P (row k of P A P^T is row ordering()[k] of a).
  const std::vector<int>& ordering() const { return perm_; }
  /// Entries of L.
  long long factorNonZeros() const { return static_cast<long long>(values_.size()); }
  /// Solves a x = b. Safe to call from several threads.
  Vector solve(const Vector& b) const;
  /// Solves a X = B for every column of B (n x k) in one pass over the
  /// factor: each column gets exactly the arithmetic of solve() (the same
  /// bits), but L is read once for all of them, which is what the solves'
  /// time goes to. Safe to call from several threads.
  Block solveColumns(const Block& b) const;

 private:
  // Substitutions over one part's columns (increasing for forward,
  // decreasing for backward). forward writes updates of rows inside the part
  // to y and of rows outside it (common ancestors) to outside.
  void forward(int part, Scalar* y, Scalar* outside) const;
  void backward(int part, Scalar* y) const;
  // The whole forward substitution of y (every part; outside: scratch of n).
  void forwardAll(Scalar* y, Vector& outside) const;
  // backward() for k right-hand sides stored row by row (entry r of row j at
  // y[j * k + r]), each column with the arithmetic of the single one.
  void backwardColumns(int part, int k, Scalar* y) const;
  // Runs fn(1) and fn(2), on two threads when the solves may use them.
  template <class Fn>
  void bothParts(const Fn& fn) const;

  int n_ = 0;
  int threads_ = 0;
  bool ok_ = false;
  std::vector<int> perm_;  // row k of P A P^T is row perm_[k] of a
  // L in compressed columns: the diagonal first, then the rows inside the
  // column's part, then (from inside_end_[j]) those outside it.
  // (rows_ and values_ are the factorisation's own arrays, taken over.)
  std::vector<int> colptr_, inside_end_;
  cholmod_plugin::MallocArray<int> rows_;
  cholmod_plugin::MallocArray<Scalar> values_;
  // Columns of the two largest independent subtrees of the elimination tree
  // (parts 1 and 2) and of the rest, their common ancestors (part 0), each
  // in increasing order.
  std::vector<int> part_cols_[3];
};

}  // namespace vfd
