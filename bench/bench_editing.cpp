// Editing speed on a 256 x 256-cell plane (66,049 vertices): a pair
// cancellation, a singularity movement, and smoothing a 10K-vertex region
// (factorise + solve, and solve with a reused factorisation); the region
// system's factorisation and a two-column solve by our multifrontal Cholesky
// next to Eigen's SimplicialLDLT and, when CHOLMOD is found, CHOLMOD's
// supernodal LL^T (its BLAS: whatever libblas.so.3 is, OpenBLAS on Debian
// with libopenblas-dev) on the same matrix, on the 10K-vertex disk and on a
// 40K-vertex one; and a source and a saddle movement on a 40,962-vertex
// icosphere (curved: every vertex non-Euclidean; the saddle through a
// reflection in a disk). Run:
//   build/bench/vfd_bench_editing --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// The solvers alone: add --benchmark_filter='Factorise|Solve'.
#include <benchmark/benchmark.h>

#include <Eigen/SparseCholesky>
#ifdef VFD_HAVE_CHOLMOD
#include <Eigen/CholmodSupport>
#endif

#include <cmath>
#include <memory>
#include <random>

#include "numerical/multifrontal_cholesky.hpp"  // internal (core/src)
#include "vfd/core/analysis/singularities.hpp"
#include "vfd/core/document/design_field.hpp"
#include "vfd/core/editing/cancellation.hpp"
#include "vfd/core/editing/movement.hpp"
#include "vfd/core/editing/region.hpp"
#include "vfd/core/editing/smoothing.hpp"
#include "vfd/core/field/elements.hpp"
#include "vfd/core/field/surface_basis.hpp"
#include "vfd/core/geodesics/polar_map.hpp"
#include "vfd/core/mesh/generators.hpp"

namespace vfd {
namespace {

std::shared_ptr<const Mesh> plane256() {
  static const auto mesh = std::make_shared<const Mesh>(makePlaneGrid(512, 512, 256, 256));
  return mesh;
}

VectorField noisyField(std::shared_ptr<const Mesh> mesh) {
  std::mt19937 rng(1);
  std::normal_distribution<double> g;
  VectorField f(mesh);
  for (int v = 0; v < mesh->numVertices(); ++v) f.setValue(v, Vec2(g(rng), g(rng)));
  return f;
}

// A disk about the plane's centre with radius `cells` cells (56.5: about
// 10,000 interior vertices; 113: about 40,000).
FaceRegion diskRegion(const Mesh& mesh, double cells) {
  RegionSpec disk;
  disk.kind = RegionSpec::Kind::Disk;
  disk.center = Vec3(256, 256, 0);
  disk.radius = 2.0 * cells;
  return regionFromSpec(mesh, disk);
}

FaceRegion tenKRegion(const Mesh& mesh) {
  return diskRegion(mesh, 56.5);
}

void BM_SmoothRegion10K_FactoriseAndSolve(benchmark::State& state) {
  const auto mesh = plane256();
  const VectorField field = noisyField(mesh);
  const FaceRegion region = tenKRegion(*mesh);
  int free = 0;
  for (auto _ : state) {
    const RegionSmoother smoother(mesh, region);
    free = smoother.numFree();
    benchmark::DoNotOptimize(smoother.smooth(field));
  }
  state.counters["free_vertices"] = free;
}
BENCHMARK(BM_SmoothRegion10K_FactoriseAndSolve)->Unit(benchmark::kMillisecond);

void BM_SmoothRegion10K_SolveOnly(benchmark::State& state) {
  const auto mesh = plane256();
  const VectorField field = noisyField(mesh);
  const RegionSmoother smoother(mesh, tenKRegion(*mesh));
  for (auto _ : state) benchmark::DoNotOptimize(smoother.smooth(field));
  state.counters["free_vertices"] = smoother.numFree();
}
BENCHMARK(BM_SmoothRegion10K_SolveOnly)->Unit(benchmark::kMillisecond);

// The pattern of a region's smoothing system: the graph Laplacian of the
// mesh edges among its interior vertices, the other vertices fixed (the
// plane's mean-value weights are uniform, so this is the matrix
// RegionSmoother factorises, up to the row scaling), with a two-column
// right-hand side like the field's (x, y).
struct RegionSystem {
  Eigen::SparseMatrix<double> a;
  std::vector<Vec3> points;
  Eigen::MatrixXd b;
};
RegionSystem regionSystem(double cells) {
  const auto mesh = plane256();
  const std::vector<int> free = interiorVertices(*mesh, diskRegion(*mesh, cells));
  std::vector<int> slot(mesh->numVertices(), -1);
  for (size_t i = 0; i < free.size(); ++i) slot[free[i]] = static_cast<int>(i);
  std::vector<Eigen::Triplet<double>> t;
  RegionSystem s;
  for (size_t i = 0; i < free.size(); ++i) {
    const int v = free[i];
    s.points.push_back(mesh->position(v));
    const auto& fan = mesh->outgoing(v);
    t.emplace_back(static_cast<int>(i), static_cast<int>(i), static_cast<double>(fan.size()));
    for (int h : fan)
      if (slot[mesh->head(h)] >= 0) t.emplace_back(static_cast<int>(i), slot[mesh->head(h)], -1.0);
  }
  s.a.resize(static_cast<int>(free.size()), static_cast<int>(free.size()));
  s.a.setFromTriplets(t.begin(), t.end());
  std::mt19937 rng(2);
  std::normal_distribution<double> g;
  s.b.resize(static_cast<int>(free.size()), 2);
  for (Eigen::Index i = 0; i < s.b.size(); ++i) s.b.data()[i] = g(rng);
  return s;
}
// Arg 0: the 10K disk, 1: the 40K disk (built once each).
const RegionSystem& systemOf(int which) {
  static const RegionSystem ten = regionSystem(56.5);
  static const RegionSystem forty = regionSystem(113.0);
  return which == 0 ? ten : forty;
}

void setCounters(benchmark::State& state, const RegionSystem& s, double residual) {
  state.counters["unknowns"] = static_cast<double>(s.points.size());
  state.counters["residual"] = residual;
}
double relativeResidual(const RegionSystem& s, const Eigen::MatrixXd& x) {
  return (s.a * x - s.b).norm() / s.b.norm();
}

// Multifrontal: args (system, threads).
void BM_Factorise_Multifrontal(benchmark::State& state) {
  const RegionSystem& s = systemOf(static_cast<int>(state.range(0)));
  MultifrontalOptions o;
  o.threads = static_cast<int>(state.range(1));
  for (auto _ : state) {
    const MultifrontalCholesky c(s.a, s.points, o);
    if (!c.ok()) state.SkipWithError("not positive definite");
  }
  const MultifrontalCholesky c(s.a, s.points, o);
  setCounters(state, s, relativeResidual(s, c.solve(s.b)));
}
BENCHMARK(BM_Factorise_Multifrontal)
    ->Args({0, 1})
    ->Args({0, 2})
    ->Args({1, 1})
    ->Args({1, 2})
    ->Unit(benchmark::kMillisecond);

void BM_Solve_Multifrontal(benchmark::State& state) {
  const RegionSystem& s = systemOf(static_cast<int>(state.range(0)));
  const MultifrontalCholesky c(s.a, s.points);
  Eigen::MatrixXd x;
  for (auto _ : state) benchmark::DoNotOptimize(x = c.solve(s.b));
  setCounters(state, s, relativeResidual(s, x));
}
BENCHMARK(BM_Solve_Multifrontal)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_Factorise_EigenSimplicialLDLT(benchmark::State& state) {
  const RegionSystem& s = systemOf(static_cast<int>(state.range(0)));
  for (auto _ : state) {
    const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> c(s.a);
    if (c.info() != Eigen::Success) state.SkipWithError("not positive definite");
  }
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> c(s.a);
  setCounters(state, s, relativeResidual(s, c.solve(s.b)));
}
BENCHMARK(BM_Factorise_EigenSimplicialLDLT)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

void BM_Solve_EigenSimplicialLDLT(benchmark::State& state) {
  const RegionSystem& s = systemOf(static_cast<int>(state.range(0)));
  const Eigen::SimplicialLDLT<Eigen::SparseMatrix<double>> c(s.a);
  Eigen::MatrixXd x;
  for (auto _ : state) benchmark::DoNotOptimize(x = c.solve(s.b));
  setCounters(state, s, relativeResidual(s, x));
}
BENCHMARK(BM_Solve_EigenSimplicialLDLT)->Arg(0)->Arg(1)->Unit(benchmark::kMillisecond);

#ifdef VFD_HAVE_CHOLMOD
// CHOLMOD's supernodal LL^T; args (system, ordering): 0 its default choice
// (AMD, and METIS too when AMD's fill is high), 1 AMD only, 2 METIS only. The
// BLAS threads are OpenBLAS's own (OPENBLAS_NUM_THREADS).
using CholmodSupernodal = Eigen::CholmodSupernodalLLT<Eigen::SparseMatrix<double>, Eigen::Lower>;

void factoriseCholmod(CholmodSupernodal& c, const RegionSystem& s, int ordering) {
  if (ordering > 0) {
    c.cholmod().nmethods = 1;
    c.cholmod().method[0].ordering = ordering == 1 ? CHOLMOD_AMD : CHOLMOD_METIS;
  }
  c.compute(s.a);
}

void BM_Factorise_CholmodSupernodal(benchmark::State& state) {
  const RegionSystem& s = systemOf(static_cast<int>(state.range(0)));
  const int ordering = static_cast<int>(state.range(1));
  for (auto _ : state) {
    CholmodSupernodal c;
    factoriseCholmod(c, s, ordering);
    if (c.info() != Eigen::Success) state.SkipWithError("not positive definite");
  }
  CholmodSupernodal c;
  factoriseCholmod(c, s, ordering);
  setCounters(state, s, relativeResidual(s, c.solve(s.b)));
}
BENCHMARK(BM_Factorise_CholmodSupernodal)
    ->ArgsProduct({{0, 1}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond);

void BM_Solve_CholmodSupernodal(benchmark::State& state) {
  const RegionSystem& s = systemOf(static_cast<int>(state.range(0)));
  CholmodSupernodal c;
  factoriseCholmod(c, s, static_cast<int>(state.range(1)));
  Eigen::MatrixXd x;
  for (auto _ : state) benchmark::DoNotOptimize(x = c.solve(s.b));
  setCounters(state, s, relativeResidual(s, x));
}
BENCHMARK(BM_Solve_CholmodSupernodal)
    ->ArgsProduct({{0, 1}, {0, 1, 2}})
    ->Unit(benchmark::kMillisecond);
#endif

// A 512 x 512 document on 256 x 256 cells: a source feeding a saddle 112 px
// away (its incoming axis turned to the source) and a sink elsewhere.
const DesignedField& editScene() {
  static const DesignedField df = [] {
    Design d;
    d.domain.kind = Domain::Kind::Plane;
    d.domain.size = Vec2(512, 512);
    d.domain.resolution = 256;
    d.decay = 1e-4;
    auto element = [](ElementType t, double x, double y, double rot) {
      Element e;
      e.type = t;
      e.at = Vec3(x, y, 0);
      e.rotation = rot;
      return e;
    };
    d.elements = {element(ElementType::Source, 160, 240, 0),
                  element(ElementType::Saddle, 272, 240, 1.5707963267948966),
                  element(ElementType::Sink, 420, 440, 0)};
    return buildDesignField(d);
  }();
  return df;
}

void BM_CancelPair256(benchmark::State& state) {
  const DesignedField& df = editScene();
  const auto sings = findSingularities(df.field);
  const int src = nearestSingularity(sings, Vec3(160, 240, 0));
  const int sad = nearestSingularity(sings, Vec3(272, 240, 0));
  int faces = 0;
  for (auto _ : state) {
    const TopologicalEditResult e = cancelPair(df.field, sings, src, sad);
    if (!e.ok) state.SkipWithError(e.message.c_str());
    faces = e.region.size();
  }
  state.counters["region_faces"] = faces;
}
BENCHMARK(BM_CancelPair256)->Unit(benchmark::kMillisecond);

void BM_MoveSource256(benchmark::State& state) {
  const DesignedField& df = editScene();
  const auto sings = findSingularities(df.field);
  const int src = nearestSingularity(sings, Vec3(160, 240, 0));
  int faces = 0;
  for (auto _ : state) {
    const TopologicalEditResult e = moveSingularity(df.field, sings, src, Vec3(140.5, 205.3, 0));
    if (!e.ok) state.SkipWithError(e.message.c_str());
    faces = e.region.size();
  }
  state.counters["region_faces"] = faces;
}
BENCHMARK(BM_MoveSource256)->Unit(benchmark::kMillisecond);

// One element of each kind on a unit icosphere with 40,962 vertices (built once).
struct SphereScene {
  std::shared_ptr<const Mesh> mesh = std::make_shared<const Mesh>(makeIcosphere(1.0, 6));
  VectorField field;
  std::vector<Singularity> sings;
  SphereScene() {
    const PolarMapper mapper(mesh);
    std::vector<SurfaceElement> elements;
    for (const auto& [type, at] : {std::pair{ElementType::Source, Vec3(0, 0, 1)},
                                   std::pair{ElementType::Sink, Vec3(0, 0, -1)},
                                   std::pair{ElementType::CcwCenter, Vec3(1, 0, 0)},
                                   std::pair{ElementType::Saddle, Vec3(0, 1, 0)}}) {
      SurfaceElement e;
      e.at = closestSurfacePoint(*mesh, at);
      e.matrix = elementMatrix(type, 1.0);
      e.decay = 3.0;
      elements.push_back(e);
    }
    field = surfaceDesignField(mapper, elements);
    sings = findSingularities(field);
  }
};

const SphereScene& sphereScene() {
  static const SphereScene s;
  return s;
}

// Moves the singularity nearest `from` by about 0.12 (6 mean edges).
void moveOnSphere(benchmark::State& state, const Vec3& from, const Vec3& to) {
  const SphereScene& sc = sphereScene();
  const int which = nearestSingularity(sc.sings, from);
  int faces = 0;
  for (auto _ : state) {
    const TopologicalEditResult e = moveSingularity(sc.field, sc.sings, which, to);
    if (!e.ok) state.SkipWithError(e.message.c_str());
    faces = e.region.size();
  }
  state.counters["region_faces"] = faces;
}

void BM_MoveSourceSphere40K(benchmark::State& state) {
  moveOnSphere(state, Vec3(0, 0, 1), Vec3(0.1, 0.06, 1));
}
BENCHMARK(BM_MoveSourceSphere40K)->Unit(benchmark::kMillisecond);

void BM_MoveSaddleSphere40K(benchmark::State& state) {
  moveOnSphere(state, Vec3(0, 1, 0), Vec3(0.08, 1, -0.08));
}
BENCHMARK(BM_MoveSaddleSphere40K)->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace vfd

BENCHMARK_MAIN();
