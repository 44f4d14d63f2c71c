// The sparse Cholesky behind the heat method, the vector heat method and the
// trivial connections (internal header): solveColumns must give every column
// exactly the bits of solve() (the substitutions are shared, the factor is
// read once), for real and complex systems, dense and point right-hand sides,
// on one thread and on two.
#include <gtest/gtest.h>

#include <complex>
#include <random>
#include <vector>

#include "numerical/sparse_cholesky.hpp"

namespace vfd {
namespace {

// A shifted weighted Laplacian of an nx x ny grid with diagonals: SPD; at
// 200 x 170 (34,000 unknowns) the solves run their two parts on two threads
// when given two.
template <class Scalar>
Eigen::SparseMatrix<Scalar> gridMatrix(int nx, int ny, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> w(0.1, 2.0);
  const int n = nx * ny;
  std::vector<Eigen::Triplet<Scalar>> t;
  std::vector<double> diag(n, 1e-3);
  auto edge = [&](int a, int b) {
    const double x = w(rng);
    t.emplace_back(a, b, Scalar(-x));
    t.emplace_back(b, a, Scalar(-x));
    diag[a] += x;
    diag[b] += x;
  };
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const int v = y * nx + x;
      if (x + 1 < nx) edge(v, v + 1);
      if (y + 1 < ny) edge(v, v + nx);
      if (x + 1 < nx && y + 1 < ny) edge(v, v + nx + 1);
    }
  for (int v = 0; v < n; ++v) t.emplace_back(v, v, Scalar(diag[v]));
  Eigen::SparseMatrix<Scalar> a(n, n);
  a.setFromTriplets(t.begin(), t.end());
  return a;
}

template <class Scalar>
void expectColumnsAsSingleSolves(int threads) {
  const auto a = gridMatrix<Scalar>(200, 170, 3);
  const SparseCholesky<Scalar> factor(a, threads);
  ASSERT_TRUE(factor.ok());
  const int n = static_cast<int>(a.rows());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  typename SparseCholesky<Scalar>::Block b = SparseCholesky<Scalar>::Block::Zero(n, 4);
  for (int i = 0; i < n; ++i) b(i, 0) = Scalar(u(rng));
  b(n / 3, 1) = Scalar(1.0);  // a point source: most of the forward pass skips zeros
  b(5, 2) = Scalar(-2.0);
  b(n - 7, 2) = Scalar(0.5);
  for (int i = 0; i < n; i += 3) b(i, 3) = Scalar(u(rng));
  const auto x = factor.solveColumns(b);
  ASSERT_EQ(x.rows(), n);
  ASSERT_EQ(x.cols(), 4);
  for (int c = 0; c < 4; ++c) {
    const typename SparseCholesky<Scalar>::Vector single = factor.solve(b.col(c));
    for (int i = 0; i < n; ++i) ASSERT_EQ(x(i, c), single[i]) << "column " << c << " row " << i;
    // And it solves the system.
    EXPECT_LT((a * single - b.col(c)).norm(), 1e-9 * (1 + b.col(c).norm()));
  }
}

TEST(SparseCholesky, SolveColumnsGivesTheBitsOfSolveReal) {
  expectColumnsAsSingleSolves<double>(1);
  expectColumnsAsSingleSolves<double>(2);
}

TEST(SparseCholesky, SolveColumnsGivesTheBitsOfSolveComplex) {
  expectColumnsAsSingleSolves<std::complex<double>>(1);
  expectColumnsAsSingleSolves<std::complex<double>>(2);
}

}  // namespace
}  // namespace vfd
