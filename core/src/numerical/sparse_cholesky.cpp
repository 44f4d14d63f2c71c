#include "numerical/sparse_cholesky.hpp"

#include <algorithm>
#include <array>
#include <complex>
#include <thread>
#include <type_traits>

#include "numerical/cholmod_plugin.hpp"
#include "vfd/core/utilities/large_array.hpp"
#include "vfd/core/utilities/parallel.hpp"

#ifdef VFD_HAVE_CHOLMOD
#include "vfd/core/utilities/module_loader.hpp"
#else
#include <Eigen/SparseCholesky>
#endif

namespace vfd {

#ifdef VFD_HAVE_CHOLMOD
const cholmod_plugin::Api& cholmod_plugin::api() {
  using Entry = const Api* (*)();
  static const Api* const loaded =
      reinterpret_cast<Entry>(moduleSymbol("libvfd_core_cholmod.so", "vfd_core_cholmod_api"))();
  return *loaded;
}
#endif

namespace {

// Factor in compressed columns (diagonal first) and its permutation.
template <class Scalar>
using Factor = cholmod_plugin::Factor<Scalar>;

#ifdef VFD_HAVE_CHOLMOD
// The lower triangle of a in compressed columns (a's order within a column),
// in huge-page arrays (a copy of a big system is megabytes of fresh pages).
template <class Scalar>
struct LowerCopy {
  LargeArray<int> colptr, rows;
  LargeArray<Scalar> values;

  explicit LowerCopy(const Eigen::SparseMatrix<Scalar>& a, bool with_values)
      : colptr(a.cols() + 1) {
    using It = typename Eigen::SparseMatrix<Scalar>::InnerIterator;
    const int n = static_cast<int>(a.cols());
    colptr[0] = 0;
    for (int j = 0; j < n; ++j) {
      int count = 0;
      for (It it(a, j); it; ++it) count += it.row() >= j;
      colptr[j + 1] = colptr[j] + count;
    }
    rows.resize(colptr[n]);
    if (with_values) values.resize(colptr[n]);
    for (int j = 0; j < n; ++j) {
      int q = colptr[j];
      for (It it(a, j); it; ++it)
        if (it.row() >= j) {
          rows[q] = static_cast<int>(it.row());
          if (with_values) values[q] = it.value();
          ++q;
        }
    }
  }
};
#endif

template <class Scalar>
Factor<Scalar> factorise(const Eigen::SparseMatrix<Scalar>& a, const std::vector<int>* ordering) {
  Factor<Scalar> out;
  const int n = static_cast<int>(a.rows());
#ifdef VFD_HAVE_CHOLMOD
  const LowerCopy<Scalar> lower(a, true);
  const cholmod_plugin::LowerTriangle<Scalar> triangle{n, lower.colptr.data(), lower.rows.data(),
                                                       lower.values.data()};
  const int* given =
      ordering && static_cast<int>(ordering->size()) == n ? ordering->data() : nullptr;
  if constexpr (std::is_same_v<Scalar, double>)
    out = cholmod_plugin::api().factorise_real(triangle, given);
  else
    out = cholmod_plugin::api().factorise_complex(triangle, given);
#else
  (void)ordering;
  Eigen::SimplicialLLT<Eigen::SparseMatrix<Scalar>, Eigen::Lower> llt(a);
  if (llt.info() != Eigen::Success) return out;
  // Eigen: L L^* = P A P^-1 with (P b)[P.indices()[i]] = b[i].
  out.perm.resize(n);
  for (int i = 0; i < n; ++i) out.perm[llt.permutationP().indices()[i]] = i;
  const auto& L = llt.matrixL().nestedExpression();
  out.colptr.assign(L.outerIndexPtr(), L.outerIndexPtr() + n + 1);
  out.rows = cholmod_plugin::MallocArray<int>::allocate(L.nonZeros());
  out.values = cholmod_plugin::MallocArray<Scalar>::allocate(L.nonZeros());
  std::copy(L.innerIndexPtr(), L.innerIndexPtr() + L.nonZeros(), out.rows.data());
  std::copy(L.valuePtr(), L.valuePtr() + L.nonZeros(), out.values.data());
  out.ok = true;
#endif
  return out;
}
}  // namespace

template <class Scalar>
std::vector<int> SparseCholesky<Scalar>::fillReducingOrdering(const Matrix& a) {
#ifdef VFD_HAVE_CHOLMOD
  if (a.rows() != a.cols()) return {};
  const LowerCopy<Scalar> lower(a, false);
  const int n = static_cast<int>(a.rows());
  return cholmod_plugin::api().order(
      {n, lower.colptr.data(), lower.rows.data(), static_cast<const double*>(nullptr)});
#else
  (void)a;
  return {};
#endif
}

template <class Scalar>
std::vector<int> SparseCholesky<Scalar>::fillReducingOrdering(int n, const std::vector<int>& colptr,
                                                              const std::vector<int>& rows) {
#ifdef VFD_HAVE_CHOLMOD
  if (n < 0 || static_cast<int>(colptr.size()) != n + 1) return {};
  LargeArray<int> lower_colptr(n + 1), lower_rows(rows.size());
  lower_colptr[0] = 0;
  int q = 0;
  for (int j = 0; j < n; ++j) {
    for (int p = colptr[j]; p < colptr[j + 1]; ++p)
      if (rows[p] >= j) lower_rows[q++] = rows[p];
    lower_colptr[j + 1] = q;
  }
  return cholmod_plugin::api().order(
      {n, lower_colptr.data(), lower_rows.data(), static_cast<const double*>(nullptr)});
#else
  (void)n;
  (void)colptr;
  (void)rows;
  return {};
#endif
}

template <class Scalar>
SparseCholesky<Scalar>::SparseCholesky(const Matrix& a, int threads,
                                       const std::vector<int>* ordering)
    : threads_(threads) {
  n_ = static_cast<int>(a.rows());
  Factor<Scalar> f = factorise(a, ordering);
  if (!f.ok) return;
  for (int j = 0; j < n_; ++j)  // both sources store the diagonal first
    if (f.colptr[j] == f.colptr[j + 1] || f.rows[f.colptr[j]] != j) return;
  ok_ = true;
  perm_ = std::move(f.perm);

  // Elimination tree (parent: the first off-diagonal row of a column) and
  // the work (entries) of every subtree; children come before parents.
  std::vector<int> parent(n_, -1);
  std::vector<long long> work(n_);
  for (int j = 0; j < n_; ++j) {
    work[j] += f.colptr[j + 1] - f.colptr[j];
    for (int p = f.colptr[j] + 1; p < f.colptr[j + 1]; ++p)
      parent[j] = parent[j] < 0 ? f.rows[p] : std::min(parent[j], f.rows[p]);
    if (parent[j] >= 0) work[parent[j]] += work[j];
  }
  std::vector<int> child_start(n_ + 1, 0), children(n_);
  for (int j = 0; j < n_; ++j)
    if (parent[j] >= 0) ++child_start[parent[j] + 1];
  for (int j = 0; j < n_; ++j) child_start[j + 1] += child_start[j];
  {
    std::vector<int> fill(child_start.begin(), child_start.end() - 1);
    for (int j = 0; j < n_; ++j)
      if (parent[j] >= 0) children[fill[parent[j]]++] = j;
  }
  // Two groups of independent subtrees minimising (rest) + max(group work):
  // expand the heaviest subtree of the frontier (its root joins the rest),
  // split the frontier between the groups (heaviest first, to the lighter
  // group) and keep the best split seen.
  std::vector<int> frontier;
  for (int j = 0; j < n_; ++j)
    if (parent[j] < 0) frontier.push_back(j);
  long long total = 0;
  for (int j : frontier) total += work[j];
  std::vector<int> best_group1, best_group2;
  long long best_cost = total;
  for (int step = 0; step < 256 && !frontier.empty(); ++step) {
    std::sort(frontier.begin(), frontier.end(), [&](int x, int y) { return work[x] > work[y]; });
    std::vector<int> g1, g2;
    long long w1 = 0, w2 = 0, in_frontier = 0;
    for (int j : frontier) {
      in_frontier += work[j];
      if (w1 <= w2) {
        g1.push_back(j);
        w1 += work[j];
      } else {
        g2.push_back(j);
        w2 += work[j];
      }
    }
    const long long cost = total - in_frontier + std::max(w1, w2);
    if (cost < best_cost) {
      best_cost = cost;
      best_group1 = std::move(g1);
      best_group2 = std::move(g2);
    }
    int heaviest = frontier.front();
    frontier.erase(frontier.begin());
    // Down a chain (a separator) at once: splitting there cannot help.
    while (child_start[heaviest + 1] - child_start[heaviest] == 1)
      heaviest = children[child_start[heaviest]];
    frontier.insert(frontier.end(), children.begin() + child_start[heaviest],
                    children.begin() + child_start[heaviest + 1]);
  }
  std::vector<char> part(n_, 0);
  for (int k = 0; k < 2; ++k) {
    std::vector<int> stack = k == 0 ? best_group1 : best_group2;
    while (!stack.empty()) {
      const int j = stack.back();
      stack.pop_back();
      part[j] = static_cast<char>(k + 1);
      stack.insert(stack.end(), children.begin() + child_start[j],
                   children.begin() + child_start[j + 1]);
    }
  }
  for (int j = 0; j < n_; ++j) part_cols_[static_cast<int>(part[j])].push_back(j);
  // Entries of each column: diagonal, rows inside its part, rows outside,
  // each group in the factor's order. In place (the factor is tens of
  // megabytes): the outside entries wait in a scratch buffer while the
  // inside ones move up.
  colptr_ = std::move(f.colptr);
  rows_ = std::move(f.rows);
  values_ = std::move(f.values);
  inside_end_.resize(n_);
  std::vector<int> outside_rows;
  std::vector<Scalar> outside_values;
  for (int j = 0; j < n_; ++j) {
    outside_rows.clear();
    outside_values.clear();
    int q = colptr_[j] + 1;
    for (int p = colptr_[j] + 1; p < colptr_[j + 1]; ++p)
      if (part[rows_[p]] == part[j]) {
        rows_[q] = rows_[p];
        values_[q] = values_[p];
        ++q;
      } else {
        outside_rows.push_back(rows_[p]);
        outside_values.push_back(values_[p]);
      }
    inside_end_[j] = q;
    std::copy(outside_rows.begin(), outside_rows.end(), rows_.data() + q);
    std::copy(outside_values.begin(), outside_values.end(), values_.data() + q);
  }
}

template <class Scalar>
void SparseCholesky<Scalar>::forward(int part, Scalar* y, Scalar* outside) const {
  for (int j : part_cols_[part]) {
    Scalar yj = y[j];
    if (yj == Scalar(0)) continue;  // nothing to propagate (sparse right-hand sides)
    const int p0 = colptr_[j], pm = inside_end_[j], p1 = colptr_[j + 1];
    yj /= values_[p0];
    y[j] = yj;
    for (int p = p0 + 1; p < pm; ++p) y[rows_[p]] -= values_[p] * yj;
    for (int p = pm; p < p1; ++p) outside[rows_[p]] -= values_[p] * yj;
  }
}

template <class Scalar>
void SparseCholesky<Scalar>::backward(int part, Scalar* y) const {
  const std::vector<int>& cols = part_cols_[part];
  for (auto it = cols.rbegin(); it != cols.rend(); ++it) {
    const int j = *it;
    const int p0 = colptr_[j], p1 = colptr_[j + 1];
    Scalar s = y[j];
    for (int p = p0 + 1; p < p1; ++p) s -= Eigen::numext::conj(values_[p]) * y[rows_[p]];
    y[j] = s / Eigen::numext::conj(values_[p0]);
  }
}

namespace {

// backwardColumns' loop for K right-hand sides (K > 0: a compile-time count,
// so the partial sums stay in registers instead of being stored and reloaded
// on every entry of L, which they would be when they might alias y; 0: k).
// Each column gets exactly the operations of the single backward().
template <int K, class Scalar>
void backwardColumnsOf(const std::vector<int>& cols, const std::vector<int>& colptr,
                       const int* rows, const Scalar* values, int k, Scalar* y) {
  constexpr int kFixed = K > 0 ? K : 1;
  const int n = K > 0 ? K : k;
  std::array<Scalar, kFixed> fixed{};
  std::vector<Scalar> dynamic(K > 0 ? 0 : k);
  Scalar* s = K > 0 ? fixed.data() : dynamic.data();
  for (auto it = cols.rbegin(); it != cols.rend(); ++it) {
    const int j = *it;
    const int p0 = colptr[j], p1 = colptr[j + 1];
    Scalar* yj = y + static_cast<size_t>(j) * n;
    for (int r = 0; r < n; ++r) s[r] = yj[r];
    for (int p = p0 + 1; p < p1; ++p) {
      const Scalar l = Eigen::numext::conj(values[p]);
      const Scalar* row = y + static_cast<size_t>(rows[p]) * n;
      for (int r = 0; r < n; ++r) s[r] -= l * row[r];
    }
    const Scalar d = Eigen::numext::conj(values[p0]);
    for (int r = 0; r < n; ++r) yj[r] = s[r] / d;
  }
}

}  // namespace

template <class Scalar>
void SparseCholesky<Scalar>::backwardColumns(int part, int k, Scalar* y) const {
  using Loop = void (*)(const std::vector<int>&, const std::vector<int>&, const int*, const Scalar*,
                        int, Scalar*);
  static constexpr Loop kLoops[] = {
      &backwardColumnsOf<0, Scalar>, &backwardColumnsOf<1, Scalar>, &backwardColumnsOf<2, Scalar>,
      &backwardColumnsOf<3, Scalar>, &backwardColumnsOf<4, Scalar>, &backwardColumnsOf<5, Scalar>,
      &backwardColumnsOf<6, Scalar>, &backwardColumnsOf<7, Scalar>, &backwardColumnsOf<8, Scalar>};
  kLoops[k >= 1 && k <= 8 ? k : 0](part_cols_[part], colptr_, rows_.data(), values_.data(), k, y);
}

template <class Scalar>
template <class Fn>
void SparseCholesky<Scalar>::bothParts(const Fn& fn) const {
  // Parts 1 and 2 are independent: the arithmetic is the same whether they
  // run on one thread or two.
  if (chunkWorkers(n_, threads_, 16384) > 1 && !part_cols_[2].empty()) {
    std::thread second([&] { fn(2); });
    fn(1);
    second.join();
  } else {
    fn(1);
    fn(2);
  }
}

template <class Scalar>
typename SparseCholesky<Scalar>::Block SparseCholesky<Scalar>::solveColumns(const Block& b) const {
  const int k = static_cast<int>(b.cols());
  // The forward substitutions one column at a time (a sparse right-hand side
  // touches only its elimination-tree paths), the backward ones together
  // (every column is dense by then: L is read once for all of them).
  std::vector<Scalar> y(static_cast<size_t>(n_) * k);
  Vector c(n_), outside(n_);
  for (int r = 0; r < k; ++r) {
    for (int j = 0; j < n_; ++j) c[j] = b(perm_[j], r);
    forwardAll(c.data(), outside);
    for (int j = 0; j < n_; ++j) y[static_cast<size_t>(j) * k + r] = c[j];
  }
  backwardColumns(0, k, y.data());
  bothParts([&](int part) { backwardColumns(part, k, y.data()); });
  Block x(n_, k);
  for (int j = 0; j < n_; ++j)
    for (int r = 0; r < k; ++r) x(perm_[j], r) = y[static_cast<size_t>(j) * k + r];
  return x;
}

template <class Scalar>
void SparseCholesky<Scalar>::forwardAll(Scalar* y, Vector& outside) const {
  // Part 2's updates of the common ancestors go to their own buffer, added
  // before part 0.
  outside.setZero();
  bothParts([&](int part) { forward(part, y, part == 2 ? outside.data() : y); });
  for (int j : part_cols_[0]) y[j] += outside[j];
  forward(0, y, y);
}

template <class Scalar>
typename SparseCholesky<Scalar>::Vector SparseCholesky<Scalar>::solve(const Vector& b) const {
  Vector y(n_);
  for (int k = 0; k < n_; ++k) y[k] = b[perm_[k]];
  Vector outside(n_);
  forwardAll(y.data(), outside);
  backward(0, y.data());
  bothParts([&](int part) { backward(part, y.data()); });
  Vector x(n_);
  for (int k = 0; k < n_; ++k) x[perm_[k]] = y[k];
  return x;
}

template class SparseCholesky<double>;
template class SparseCholesky<std::complex<double>>;

}  // namespace vfd
