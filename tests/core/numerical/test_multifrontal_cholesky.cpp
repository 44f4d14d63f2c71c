// The multifrontal Cholesky behind region smoothing (internal header): it
// must solve SPD systems to rounding whatever the points look like, refuse
// indefinite ones, give the same bits on one thread as on two, and the same
// solutions as the simplicial factorisation of the surface solvers (issue 16).
#include <gtest/gtest.h>

#include <Eigen/Cholesky>
#include <cmath>
#include <random>

#include "numerical/multifrontal_cholesky.hpp"
#include "numerical/sparse_cholesky.hpp"

namespace vfd {
namespace {

using SpMat = Eigen::SparseMatrix<double>;

// A weighted graph Laplacian plus `shift` on the diagonal, over the edges of
// a triangulated nx x ny grid (diagonals included), with random symmetric
// weights; the points are the grid positions jittered.
struct System {
  SpMat a;
  std::vector<Vec3> points;
};

System gridSystem(int nx, int ny, double shift, unsigned seed, double jitter = 0.3) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> w(0.1, 2.0), j(-jitter, jitter);
  const int n = nx * ny;
  std::vector<Eigen::Triplet<double>> t;
  Eigen::VectorXd diag = Eigen::VectorXd::Constant(n, shift);
  auto edge = [&](int u, int v) {
    const double x = w(rng);
    t.emplace_back(u, v, -x);
    t.emplace_back(v, u, -x);
    diag[u] += x;
    diag[v] += x;
  };
  System s;
  for (int y = 0; y < ny; ++y)
    for (int x = 0; x < nx; ++x) {
      const int v = y * nx + x;
      s.points.emplace_back(x + j(rng), y + j(rng), 0.0);
      if (x + 1 < nx) edge(v, v + 1);
      if (y + 1 < ny) edge(v, v + nx);
      if (x + 1 < nx && y + 1 < ny) edge(v, v + nx + 1);
    }
  for (int v = 0; v < n; ++v) t.emplace_back(v, v, diag[v]);
  s.a.resize(n, n);
  s.a.setFromTriplets(t.begin(), t.end());
  return s;
}

// Largest |x - x_dense| / |x_dense| over the columns, x_dense from a dense LLT.
double errorAgainstDense(const System& s, const MultifrontalCholesky& c, const Eigen::MatrixXd& b) {
  const Eigen::MatrixXd dense = Eigen::MatrixXd(s.a);
  const Eigen::MatrixXd want = dense.llt().solve(b);
  const Eigen::MatrixXd got = c.solve(b);
  double worst = 0;
  for (int k = 0; k < b.cols(); ++k)
    worst = std::max(worst, (got.col(k) - want.col(k)).norm() / want.col(k).norm());
  return worst;
}

TEST(MultifrontalCholesky, SolvesJitteredGridSystemsLikeADenseCholesky) {
  for (int leaf : {1, 8, 48, 10000}) {
    const System s = gridSystem(37, 29, 1e-3, 7u + leaf);
    MultifrontalOptions o;
    o.leaf_size = leaf;
    const MultifrontalCholesky c(s.a, s.points, o);
    ASSERT_TRUE(c.ok()) << "leaf " << leaf;
    EXPECT_EQ(c.size(), 37 * 29);
    const Eigen::MatrixXd b = Eigen::MatrixXd::Random(c.size(), 3);
    EXPECT_LT(errorAgainstDense(s, c, b), 1e-10) << "leaf " << leaf;
  }
}

TEST(MultifrontalCholesky, SameBitsOnOneAndTwoThreads) {
  const System s = gridSystem(80, 70, 1e-4, 11u);  // big enough to split over two threads
  MultifrontalOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const MultifrontalCholesky c1(s.a, s.points, one), c2(s.a, s.points, two);
  ASSERT_TRUE(c1.ok() && c2.ok());
  const Eigen::MatrixXd b = Eigen::MatrixXd::Random(c1.size(), 2);
  const Eigen::MatrixXd x1 = c1.solve(b), x2 = c2.solve(b);
  EXPECT_EQ(x1, x2);
  EXPECT_LT((s.a * x1 - b).norm() / b.norm(), 1e-12);
}

TEST(MultifrontalCholesky, CoincidentPointsAndDisconnectedParts) {
  // Every point at the same place: no cut is possible, one dense front.
  System s = gridSystem(12, 10, 0.5, 3u);
  for (auto& p : s.points) p = Vec3(1, 2, 3);
  MultifrontalCholesky c(s.a, s.points);
  ASSERT_TRUE(c.ok());
  EXPECT_LT(errorAgainstDense(s, c, Eigen::MatrixXd::Random(c.size(), 2)), 1e-10);

  // Two grids side by side with no coupling: a separator may be empty.
  const System l = gridSystem(30, 30, 0.2, 4u), r = gridSystem(25, 30, 0.2, 5u);
  const int nl = static_cast<int>(l.points.size()), nr = static_cast<int>(r.points.size());
  System both;
  std::vector<Eigen::Triplet<double>> t;
  for (int k = 0; k < l.a.outerSize(); ++k)
    for (SpMat::InnerIterator it(l.a, k); it; ++it) t.emplace_back(it.row(), it.col(), it.value());
  for (int k = 0; k < r.a.outerSize(); ++k)
    for (SpMat::InnerIterator it(r.a, k); it; ++it)
      t.emplace_back(nl + it.row(), nl + it.col(), it.value());
  both.a.resize(nl + nr, nl + nr);
  both.a.setFromTriplets(t.begin(), t.end());
  both.points = l.points;
  for (const Vec3& p : r.points) both.points.push_back(p + Vec3(40, 0, 0));
  const MultifrontalCholesky cb(both.a, both.points);
  ASSERT_TRUE(cb.ok());
  EXPECT_LT(errorAgainstDense(both, cb, Eigen::MatrixXd::Random(cb.size(), 2)), 1e-10);
}

TEST(MultifrontalCholesky, PointsInSpace) {
  // The grid wrapped onto a cylinder: the cuts are taken in 3D.
  System s = gridSystem(40, 25, 1e-2, 9u, 0.0);
  for (auto& p : s.points) {
    const double a = 2 * 3.14159265358979 * p.x() / 40.0;
    p = Vec3(6 * std::cos(a), 6 * std::sin(a), p.y());
  }
  const MultifrontalCholesky c(s.a, s.points);
  ASSERT_TRUE(c.ok());
  EXPECT_LT(errorAgainstDense(s, c, Eigen::MatrixXd::Random(c.size(), 1)), 1e-10);
}

// The two factorisations of the core: the supernodal one (dense fronts over
// a geometric nested dissection, region smoothing) and the simplicial one
// (SparseCholesky: CHOLMOD's simplicial LL^T with METIS, or Eigen's; the heat
// method and the trivial connections). On the same systems their solutions
// agree to 1e-10 relative, column by column, and both solve the system.
TEST(MultifrontalCholesky, SameSolutionsAsTheSimplicialFactorisation) {
  System grid = gridSystem(150, 120, 1e-4, 21u);  // 18,000 unknowns, badly conditioned
  System cylinder = gridSystem(90, 60, 1e-2, 22u, 0.0);
  for (auto& p : cylinder.points) {
    const double a = 2 * 3.14159265358979 * p.x() / 90.0;
    p = Vec3(14 * std::cos(a), 14 * std::sin(a), p.y());
  }
  for (const System* s : {&grid, &cylinder}) {
    const MultifrontalCholesky supernodal(s->a, s->points);
    const SparseCholesky<double> simplicial(s->a, 1);
    ASSERT_TRUE(supernodal.ok() && simplicial.ok());
    const Eigen::MatrixXd b = Eigen::MatrixXd::Random(supernodal.size(), 3);
    const Eigen::MatrixXd x = supernodal.solve(b);
    for (int k = 0; k < b.cols(); ++k) {
      const Eigen::VectorXd y = simplicial.solve(b.col(k));
      EXPECT_LT((x.col(k) - y).norm() / y.norm(), 1e-10) << "column " << k;
      EXPECT_LT((s->a * x.col(k) - b.col(k)).norm() / b.col(k).norm(), 1e-12);
      EXPECT_LT((s->a * y - b.col(k)).norm() / b.col(k).norm(), 1e-12);
    }
  }
}

TEST(MultifrontalCholesky, RefusesIndefiniteAndMismatchedInput) {
  System s = gridSystem(20, 20, -0.5, 2u);  // Laplacian - 0.5 I: indefinite
  EXPECT_FALSE(MultifrontalCholesky(s.a, s.points).ok());
  s = gridSystem(20, 20, 0.5, 2u);
  s.points.pop_back();
  EXPECT_FALSE(MultifrontalCholesky(s.a, s.points).ok());
  const MultifrontalCholesky empty(SpMat(0, 0), {});
  EXPECT_TRUE(empty.ok());
  EXPECT_EQ(empty.solve(Eigen::MatrixXd(0, 2)).rows(), 0);
}

}  // namespace
}  // namespace vfd
