#include <gtest/gtest.h>

#include <cmath>
#include <cstring>
#include <memory>

#include "core/surface_test_meshes.hpp"
#include "vfd/core/geodesics/geodesic_fmm.hpp"
#include "vfd/core/geodesics/geodesic_heat.hpp"
#include "vfd/core/mesh/generators.hpp"

namespace vfd {
namespace {

// The surface point at the mesh vertex nearest to x.
SurfacePoint atNearestVertex(const Mesh& m, const Vec3& x) {
  int best = 0;
  for (int v = 1; v < m.numVertices(); ++v)
    if ((m.position(v) - x).squaredNorm() < (m.position(best) - x).squaredNorm()) best = v;
  const int h = m.outgoing(best).front();
  Vec3 b = Vec3::Zero();
  b[Mesh::cornerOf(h)] = 1.0;
  return SurfacePoint{Mesh::faceOf(h), b};
}

struct ErrorStats {
  double mean_relative = 0;
  double max_absolute = 0;
};

template <class Exact>
ErrorStats compare(const Mesh& mesh, const std::vector<double>& d, const Vec3& src, Exact exact,
                   double min_distance) {
  ErrorStats s;
  int count = 0;
  for (int v = 0; v < mesh.numVertices(); ++v) {
    const double e = exact(src, mesh.position(v));
    s.max_absolute = std::max(s.max_absolute, std::abs(d[v] - e));
    if (e < min_distance) continue;
    s.mean_relative += std::abs(d[v] - e) / e;
    ++count;
  }
  s.mean_relative /= std::max(count, 1);
  return s;
}

// Unit sphere: mean relative error below 1 % and shrinking with resolution.
TEST(FastMarching, UnitSphereConvergesToGreatCircleDistance) {
  double previous = 1.0;
  for (int level : {3, 4, 5}) {
    auto mesh = std::make_shared<Mesh>(makeIcosphere(1.0, level));
    FastMarching fmm(mesh);
    const SurfacePoint src{0, Vec3(1, 0, 0)};
    const Vec3 x = src.position(*mesh);
    const auto d = fmm.distance(src);
    const auto s = compare(
        *mesh, d, x, [](const Vec3& a, const Vec3& b) { return test::sphereDistance(a, b, 1.0); },
        0.05);
    EXPECT_LT(s.mean_relative, 0.01) << "level " << level;
    EXPECT_LT(s.mean_relative, previous) << "level " << level;
    previous = s.mean_relative;
  }
}

// A flat grid: the circular front is exact (the virtual source is the
// source); the planar front converges at first order.
TEST(FastMarching, FlatGridIsEuclidean) {
  double previous = 1.0;
  for (int n : {16, 32, 64}) {
    auto mesh = std::make_shared<Mesh>(makePlaneGrid(1.0, 1.0, n, n));
    const SurfacePoint src{n * n + n / 2 * 2, Vec3(0.2, 0.3, 0.5)};
    const Vec3 x = src.position(*mesh);
    auto euclid = [](const Vec3& a, const Vec3& b) { return (a - b).norm(); };
    const auto circ = compare(*mesh, FastMarching(mesh).distance(src), x, euclid, 0.05);
    EXPECT_LT(circ.max_absolute, 1e-12) << n;
    FastMarchingOptions o;
    o.wavefront = Wavefront::Planar;
    const auto d = FastMarching(mesh, o).distance(src);
    const auto s = compare(*mesh, d, x, euclid, 0.05);
    EXPECT_LT(s.mean_relative, 0.04) << n;
    EXPECT_LT(s.mean_relative, previous) << n;
    previous = s.mean_relative;
    for (int v = 0; v < mesh->numVertices(); ++v)
      EXPECT_GE(d[v] + 1e-12, (mesh->position(v) - x).norm()) << "shorter than a straight line";
  }
}

TEST(FastMarching, CylinderMatchesUnrolledDistance) {
  double previous = 1.0;
  for (int n : {32, 64, 128}) {
    auto mesh = std::make_shared<Mesh>(makeOpenCylinder(1.0, 4.0, n, n / 2));
    const SurfacePoint src = atNearestVertex(*mesh, Vec3(1, 0, 2));
    const Vec3 x = src.position(*mesh);
    const auto d = FastMarching(mesh).distance(src);
    const auto s = compare(
        *mesh, d, x, [](const Vec3& a, const Vec3& b) { return test::cylinderDistance(a, b, 1.0); },
        0.1);
    EXPECT_LT(s.mean_relative, 0.015) << n;
    EXPECT_LT(s.mean_relative, previous) << n;
    previous = s.mean_relative;
  }
}

// A sheared grid: every cell has an obtuse triangle pair. Splitting the
// obtuse corners by unfolding keeps the planar (Kimmel-Sethian) update
// accurate there; without it the sweep degrades towards Dijkstra.
std::shared_ptr<Mesh> shearedGrid(int n, double shear) {
  const Mesh g = makePlaneGrid(1.0, 1.0, n, n);
  std::vector<Vec3> p = g.positions();
  for (auto& q : p) q.x() += shear * q.y();
  return std::make_shared<Mesh>(std::move(p), g.faces());
}

TEST(FastMarching, ObtuseUnfoldingImprovesPlanarUpdate) {
  auto mesh = shearedGrid(32, 1.5);
  const SurfacePoint src{32 * 16 * 2 + 16 * 2, Vec3(1.0 / 3, 1.0 / 3, 1.0 / 3)};
  const Vec3 x = src.position(*mesh);
  auto err = [&](bool unfold, Wavefront w) {
    FastMarchingOptions o;
    o.unfold_obtuse = unfold;
    o.wavefront = w;
    FastMarching fmm(mesh, o);
    if (unfold) {
      EXPECT_GT(fmm.splitCorners(), mesh->numFaces() / 2);
    }
    return compare(
               *mesh, fmm.distance(src), x,
               [](const Vec3& a, const Vec3& b) { return (a - b).norm(); }, 0.05)
        .mean_relative;
  };
  const double planar_split = err(true, Wavefront::Planar);
  const double planar_plain = err(false, Wavefront::Planar);
  const double circular_split = err(true, Wavefront::Circular);
  EXPECT_LT(planar_split, 0.5 * planar_plain);
  EXPECT_LT(planar_split, 0.05);
  EXPECT_LT(circular_split, 0.01);
  RecordProperty("planar_split", std::to_string(planar_split));
  RecordProperty("planar_plain", std::to_string(planar_plain));
  RecordProperty("circular_split", std::to_string(circular_split));
}

// The set-up's parallel passes (corner frames, unfolding, Morton order, face
// order, faces, fans) give the same solver on any thread count: the same
// bits in every distance, planar and circular, with many obtuse corners.
TEST(FastMarching, ResultDoesNotDependOnThreads) {
  auto mesh = shearedGrid(96, 1.5);  // 18432 faces: several chunks per pass
  const std::vector<SurfacePoint> sources = {{100, Vec3(0.2, 0.3, 0.5)},
                                             {9000, Vec3(1.0 / 3, 1.0 / 3, 1.0 / 3)}};
  for (const Wavefront w : {Wavefront::Circular, Wavefront::Planar}) {
    std::vector<std::vector<double>> by_threads;
    for (int threads : {1, 2, 3}) {
      FastMarchingOptions o;
      o.wavefront = w;
      o.threads = threads;
      const FastMarching fmm(mesh, o);
      EXPECT_GT(fmm.splitCorners(), mesh->numFaces() / 2);
      by_threads.push_back(fmm.distance(sources[0]));
      const std::vector<double> second = fmm.distance(sources[1]);
      by_threads.back().insert(by_threads.back().end(), second.begin(), second.end());
    }
    for (size_t k = 1; k < by_threads.size(); ++k)
      for (size_t v = 0; v < by_threads[0].size(); ++v)
        ASSERT_EQ(std::memcmp(&by_threads[0][v], &by_threads[k][v], sizeof(double)), 0)
            << "entry " << v << ": " << by_threads[0][v] << " vs " << by_threads[k][v];
  }
}

TEST(FastMarching, MaxDistanceStopsTheSweep) {
  auto mesh = std::make_shared<Mesh>(makeOpenCylinder(1.0, 4.0, 64, 8));
  FastMarchingOptions opt;
  opt.max_distance = 1.0;
  const auto d = FastMarching(mesh, opt).distance(atNearestVertex(*mesh, Vec3(1, 0, 2)));
  int finite = 0;
  for (double x : d) {
    if (std::isfinite(x)) {
      ++finite;
      EXPECT_LE(x, 1.0);
    }
  }
  EXPECT_GT(finite, 0);
  EXPECT_LT(finite, mesh->numVertices());
}

// The heat method factorises once; every source reuses it. Its error is
// larger than fast marching's (smoothing of order sqrt(t) near the source)
// but it must still converge on the sphere.
TEST(HeatGeodesics, SphereDistanceConvergesAndFactorisationIsReused) {
  double previous = 1.0;
  for (int level : {3, 4, 5}) {
    auto mesh = std::make_shared<Mesh>(makeIcosphere(1.0, level));
    HeatGeodesics heat(mesh);
    for (int f : {0, mesh->numFaces() / 3}) {
      const SurfacePoint src{f, Vec3(0.2, 0.5, 0.3)};
      const Vec3 x = src.position(*mesh);
      const auto d = heat.distance(src);
      const auto s = compare(
          *mesh, d, x, [](const Vec3& a, const Vec3& b) { return test::sphereDistance(a, b, 1.0); },
          0.1);
      EXPECT_LT(s.mean_relative, 0.04) << "level " << level << " face " << f;
      if (f == 0) {
        EXPECT_LT(s.mean_relative, previous) << "level " << level;
        previous = s.mean_relative;
      }
    }
  }
}

// The stored factorisation solves M + tL exactly (to rounding) for a point
// source (its forward substitution skips the zero entries) and for a dense
// right-hand side, and gives bit-identical results on one or two threads
// (the elimination tree is split the same way for both).
TEST(HeatGeodesics, DiffuseSolvesTheHeatSystemOnAnyThreadCount) {
  auto mesh = std::make_shared<Mesh>(makeIcosphere(1.0, 6));  // 40962 vertices: two workers
  const int n = mesh->numVertices();
  Eigen::VectorXd point = Eigen::VectorXd::Zero(n), dense(n);
  point[123] = 0.7;
  point[124] = 0.3;
  for (int v = 0; v < n; ++v)
    dense[v] = std::sin(3.0 * mesh->position(v).x()) + mesh->position(v).z();
  HeatGeodesicOptions o;
  o.threads = 1;
  const HeatGeodesics one(mesh, o);
  o.threads = 2;
  const HeatGeodesics two(mesh, o);
  Eigen::SparseMatrix<double> A = cotanLaplacian(*mesh) * one.time();
  for (int v = 0; v < n; ++v) A.coeffRef(v, v) += one.mass()[v];
  for (const Eigen::VectorXd* rhs : {&point, &dense}) {
    const Eigen::VectorXd u = one.diffuse(*rhs);
    EXPECT_LT((A * u - *rhs).norm(), 1e-12 * rhs->norm());
    EXPECT_TRUE(u == two.diffuse(*rhs));
  }
  const SurfacePoint src{77, Vec3(0.1, 0.6, 0.3)};
  EXPECT_EQ(one.distance(src), two.distance(src));
}

TEST(HeatGeodesics, FlatGridAndOtherComponentsAreInfinite) {
  const Mesh a = makePlaneGrid(1.0, 1.0, 32, 32);
  std::vector<Vec3> p = a.positions();
  std::vector<Eigen::Vector3i> f = a.faces();
  const int off = static_cast<int>(p.size());
  for (const Vec3& q : a.positions()) p.push_back(q + Vec3(3, 0, 0));
  for (const auto& t : a.faces()) f.emplace_back(t[0] + off, t[1] + off, t[2] + off);
  auto mesh = std::make_shared<Mesh>(std::move(p), std::move(f));
  HeatGeodesics heat(mesh);
  const SurfacePoint src{32 * 16 * 2 + 16 * 2, Vec3(1.0 / 3, 1.0 / 3, 1.0 / 3)};
  const auto d = heat.distance(src);
  const Vec3 x = src.position(*mesh);
  double err = 0;
  int cnt = 0;
  for (int v = 0; v < off; ++v) {
    const double e = (mesh->position(v) - x).norm();
    if (e > 0.1) {
      err += std::abs(d[v] - e) / e;
      ++cnt;
    }
  }
  EXPECT_LT(err / cnt, 0.05);
  for (int v = off; v < mesh->numVertices(); ++v) EXPECT_TRUE(std::isinf(d[v]));
}

}  // namespace
}  // namespace vfd
