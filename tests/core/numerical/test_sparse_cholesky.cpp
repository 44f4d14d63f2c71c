// The sparse Cholesky behind the heat method, the vector heat method and the
// trivial connections (internal header): solveColumns must give every column
// exactly the bits of solve() (the substitutions are shared, the factor is
// read once), for real and complex systems, dense and point right-hand sides,
// on one thread and on two.
#include <gtest/gtest.h>

#include <complex>
#include <random>
#include <string>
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

// k columns in four kinds (dense, a point, two points, every third entry);
// k = 1 to 8 take the backward pass with a compile-time count, 9 the general
// one.
template <class Scalar>
void expectColumnsAsSingleSolves(int threads, int k) {
  SCOPED_TRACE("threads " + std::to_string(threads) + ", " + std::to_string(k) + " columns");
  const auto a = gridMatrix<Scalar>(200, 170, 3);
  const SparseCholesky<Scalar> factor(a, threads);
  ASSERT_TRUE(factor.ok());
  const int n = static_cast<int>(a.rows());
  std::mt19937 rng(11);
  std::uniform_real_distribution<double> u(-1, 1);
  typename SparseCholesky<Scalar>::Block b = SparseCholesky<Scalar>::Block::Zero(n, k);
  for (int c = 0; c < k; ++c) {
    switch (c % 4) {
      case 0:
        for (int i = 0; i < n; ++i) b(i, c) = Scalar(u(rng));
        break;
      case 1:  // a point source: most of the forward pass skips zeros
        b((n / 3 + 17 * c) % n, c) = Scalar(1.0);
        break;
      case 2:
        b(5 + c, c) = Scalar(-2.0);
        b(n - 7 - c, c) = Scalar(0.5);
        break;
      default:
        for (int i = c % 3; i < n; i += 3) b(i, c) = Scalar(u(rng));
    }
  }
  const auto x = factor.solveColumns(b);
  ASSERT_EQ(x.rows(), n);
  ASSERT_EQ(x.cols(), k);
  for (int c = 0; c < k; ++c) {
    const typename SparseCholesky<Scalar>::Vector single = factor.solve(b.col(c));
    for (int i = 0; i < n; ++i) ASSERT_EQ(x(i, c), single[i]) << "column " << c << " row " << i;
    // And it solves the system.
    EXPECT_LT((a * single - b.col(c)).norm(), 1e-9 * (1 + b.col(c).norm()));
  }
}

TEST(SparseCholesky, SolveColumnsGivesTheBitsOfSolveReal) {
  for (int k : {1, 4, 9}) {
    expectColumnsAsSingleSolves<double>(1, k);
    expectColumnsAsSingleSolves<double>(2, k);
  }
}

TEST(SparseCholesky, SolveColumnsGivesTheBitsOfSolveComplex) {
  for (int k : {3, 9}) {
    expectColumnsAsSingleSolves<std::complex<double>>(1, k);
    expectColumnsAsSingleSolves<std::complex<double>>(2, k);
  }
}

// The ordering of one matrix, given for another with the same pattern,
// gives the factor that other's own ordering gives: the same solutions, bit
// for bit, with one ordering computed instead of two (the heat method's two
// systems, the vector heat method's complex one). Real and complex.
template <class Scalar>
void expectGivenOrderingGivesTheSameBits() {
  const auto first = gridMatrix<Scalar>(120, 90, 5), second = gridMatrix<Scalar>(120, 90, 6);
  const SparseCholesky<Scalar> a(first, 1), own(second, 1), given(second, 1, &a.ordering());
  ASSERT_TRUE(a.ok() && own.ok() && given.ok());
  EXPECT_EQ(own.ordering(), a.ordering());  // the pattern decides it
  EXPECT_EQ(given.ordering(), a.ordering());
  EXPECT_EQ(given.factorNonZeros(), own.factorNonZeros());
  const int n = static_cast<int>(second.rows());
  std::mt19937 rng(13);
  std::uniform_real_distribution<double> u(-1, 1);
  typename SparseCholesky<Scalar>::Vector b(n);
  for (int i = 0; i < n; ++i) b[i] = Scalar(u(rng));
  const auto x_own = own.solve(b), x_given = given.solve(b);
  for (int i = 0; i < n; ++i) ASSERT_EQ(x_own[i], x_given[i]) << "row " << i;
  EXPECT_LT((second * x_given - b).norm(), 1e-9 * (1 + b.norm()));
}

TEST(SparseCholesky, GivenOrderingOfTheSamePatternGivesTheSameBits) {
  expectGivenOrderingGivesTheSameBits<double>();
  expectGivenOrderingGivesTheSameBits<std::complex<double>>();
}

}  // namespace
}  // namespace vfd
