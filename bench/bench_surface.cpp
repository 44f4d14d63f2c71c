// Surface fields speed and accuracy (issue 5). Run:
//   build/bench/vfd_bench_surface --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
// The bunny benchmarks need ../shared/data/meshes/bunny_closed.obj (skipped
// when absent); it is 4-fold subdivided once (150.8K vertices, 301K faces).
// The timed ones report wall time and the process's CPU time (all threads).
#include <benchmark/benchmark.h>

#include <Eigen/Geometry>

#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <random>

#include "vfd/core/analysis/singularities.hpp"
#include "vfd/core/field/elements.hpp"
#include "vfd/core/field/smoothest_field.hpp"
#include "vfd/core/field/surface_basis.hpp"
#include "vfd/core/field/trivial_connection.hpp"
#include "vfd/core/geodesics/geodesic_fmm.hpp"
#include "vfd/core/geodesics/geodesic_heat.hpp"
#include "vfd/core/geodesics/polar_map.hpp"
#include "vfd/core/geodesics/vector_heat.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/mesh/io/mesh_io.hpp"
#include "vfd/core/mesh/subdivision.hpp"

namespace vfd {
namespace {

std::shared_ptr<const Mesh> bunny() {
  static std::shared_ptr<const Mesh> mesh = [] {
    const std::filesystem::path p =
        std::filesystem::path(VFD_SHARED_DATA) / "meshes" / "bunny_closed.obj";
    if (!std::filesystem::exists(p)) return std::shared_ptr<const Mesh>();
    return std::make_shared<const Mesh>(subdivide(loadMesh(p).mesh, 1).mesh);
  }();
  return mesh;
}

#define VFD_NEED_BUNNY(state, m)                                             \
  const auto m = bunny();                                                    \
  if (!m) {                                                                  \
    state.SkipWithError("../shared/data/meshes/bunny_closed.obj not found"); \
    return;                                                                  \
  }

// The k-th element location: a fixed pseudo-random surface point.
SurfacePoint site(const Mesh& m, int k) {
  std::mt19937 rng(100 + k);
  std::uniform_int_distribution<int> face(0, m.numFaces() - 1);
  return SurfacePoint{face(rng), Vec3(0.2, 0.3, 0.5)};
}

void BM_BunnyFastMarchingSetup(benchmark::State& state) {
  VFD_NEED_BUNNY(state, m);
  for (auto _ : state) {
    FastMarching fmm(m);
    benchmark::DoNotOptimize(fmm.splitCorners());
  }
  state.counters["vertices"] = m->numVertices();
}
BENCHMARK(BM_BunnyFastMarchingSetup)->Unit(benchmark::kMillisecond);

// One element's fast-marching distance (goal < 75 ms).
void BM_BunnyFastMarching(benchmark::State& state) {
  VFD_NEED_BUNNY(state, m);
  FastMarchingOptions o;
  o.wavefront = static_cast<Wavefront>(state.range(0));
  const FastMarching fmm(m, o);
  int k = 0;
  for (auto _ : state) {
    const auto d = fmm.distance(site(*m, k++ % 8));
    benchmark::DoNotOptimize(d.data());
  }
  state.SetLabel(state.range(0) == 0 ? "planar (Kimmel-Sethian)" : "circular");
}
BENCHMARK(BM_BunnyFastMarching)
    ->Arg(1)
    ->Arg(0)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// Polar map (fast marching + angles + transport) and the transported basis
// field of one element (goal < 150 ms).
void BM_BunnyPolarMapAndBasisField(benchmark::State& state) {
  VFD_NEED_BUNNY(state, m);
  PolarMapOptions o;
  o.method = static_cast<PolarMapMethod>(state.range(0));
  const PolarMapper mapper(m, o);
  SurfaceElement e;
  e.matrix = elementMatrix(ElementType::CcwCenter, 1.0);
  e.decay = 16.0 / (m->bboxDiagonal() * m->bboxDiagonal());
  int k = 0;
  for (auto _ : state) {
    e.at = site(*m, k++ % 8);
    const auto w = surfaceBasisField(mapper.compute(e.at), e);
    benchmark::DoNotOptimize(w.data());
  }
  state.SetLabel(state.range(0) == 0 ? "two-region" : "vector heat (after factorisation)");
}
BENCHMARK(BM_BunnyPolarMapAndBasisField)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// The first field on a new mesh (issue 16, item 1): every one-time cost of
// one method, from the built Mesh, on the closed bunny (arg 0: 37.7K
// vertices) or its 1-to-4 subdivision (arg 1: 150.8K). The side-by-side
// rows against geometry-central's FMMDistance, HeatMethodDistanceSolver and
// VectorHeatMethodSolver::computeLogMap (which start from its geometry).
std::shared_ptr<const Mesh> bunnyLevel(int level) {
  static const std::shared_ptr<const Mesh> closed = [] {
    const std::filesystem::path p =
        std::filesystem::path(VFD_SHARED_DATA) / "meshes" / "bunny_closed.obj";
    if (!std::filesystem::exists(p)) return std::shared_ptr<const Mesh>();
    return std::make_shared<const Mesh>(loadMesh(p).mesh);
  }();
  return level == 0 ? closed : bunny();
}

#define VFD_NEED_BUNNY_LEVEL(state, m)                                       \
  const auto m = bunnyLevel(static_cast<int>(state.range(0)));               \
  if (!m) {                                                                  \
    state.SkipWithError("../shared/data/meshes/bunny_closed.obj not found"); \
    return;                                                                  \
  }

// Fast marching: the per-face set-up and the first distance.
void BM_FirstFieldFastMarching(benchmark::State& state) {
  VFD_NEED_BUNNY_LEVEL(state, m);
  int k = 0;
  for (auto _ : state) {
    const FastMarching fmm(m);
    const auto d = fmm.distance(site(*m, k++ % 8));
    benchmark::DoNotOptimize(d.data());
  }
  state.counters["vertices"] = m->numVertices();
}
BENCHMARK(BM_FirstFieldFastMarching)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// The heat method: Laplacian and mass assembly, both factorisations.
void BM_FirstFieldHeatSolver(benchmark::State& state) {
  VFD_NEED_BUNNY_LEVEL(state, m);
  for (auto _ : state) {
    const HeatGeodesics heat(m);
    benchmark::DoNotOptimize(heat.time());
  }
  state.counters["vertices"] = m->numVertices();
}
BENCHMARK(BM_FirstFieldHeatSolver)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// The vector heat method's polar map: its set-up (assembly, factorisations)
// and the first polar map and basis field.
void BM_FirstFieldVectorHeatPolarMap(benchmark::State& state) {
  VFD_NEED_BUNNY_LEVEL(state, m);
  PolarMapOptions o;
  o.method = PolarMapMethod::VectorHeat;
  SurfaceElement e;
  e.matrix = elementMatrix(ElementType::CcwCenter, 1.0);
  e.decay = 16.0 / (m->bboxDiagonal() * m->bboxDiagonal());
  int k = 0;
  for (auto _ : state) {
    const PolarMapper mapper(m, o);
    e.at = site(*m, k++ % 8);
    const auto w = surfaceBasisField(mapper.compute(e.at), e);
    benchmark::DoNotOptimize(w.data());
  }
  state.counters["vertices"] = m->numVertices();
}
BENCHMARK(BM_FirstFieldVectorHeatPolarMap)
    ->Arg(0)
    ->Arg(1)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

void BM_BunnyHeatFactorisation(benchmark::State& state) {
  VFD_NEED_BUNNY(state, m);
  for (auto _ : state) {
    HeatGeodesics heat(m);
    benchmark::DoNotOptimize(heat.time());
  }
}
BENCHMARK(BM_BunnyHeatFactorisation)->Unit(benchmark::kMillisecond)->Iterations(1);

// Heat-method distance of a further element after the factorisation
// (goal < 30 ms).
void BM_BunnyHeatDistance(benchmark::State& state) {
  VFD_NEED_BUNNY(state, m);
  static const HeatGeodesics heat(m);
  int k = 0;
  for (auto _ : state) {
    const auto d = heat.distance(site(*m, k++ % 8));
    benchmark::DoNotOptimize(d.data());
  }
}
BENCHMARK(BM_BunnyHeatDistance)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// Locating and classifying all singularities of a 10-element design
// (goal < 100 ms).
void BM_BunnyAllSingularities(benchmark::State& state) {
  VFD_NEED_BUNNY(state, m);
  static const VectorField field = [&] {
    const PolarMapper mapper(m);
    std::vector<SurfaceElement> els;
    for (int k = 0; k < 10; ++k) {
      SurfaceElement e;
      e.at = site(*m, k);
      const auto t = static_cast<ElementType>(k % 6);
      e.regular = t == ElementType::Regular;
      e.matrix = elementMatrix(t, 1.0);
      e.vector = Vec2(1, 0);
      e.decay = 30.0 / (m->bboxDiagonal() * m->bboxDiagonal());
      els.push_back(e);
    }
    return surfaceDesignField(mapper, els);
  }();
  SingularityOptions so;
  so.threads = static_cast<int>(state.range(0));
  size_t n = 0;
  for (auto _ : state) {
    const auto s = findSingularities(field, so);
    n = s.size();
    benchmark::DoNotOptimize(s.data());
  }
  state.counters["singularities"] = static_cast<double>(n);
}
BENCHMARK(BM_BunnyAllSingularities)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// Mean relative error of fast marching against the closed-form distance
// (goal < 1.5 %), as counters; sphere and open cylinder of ~40K vertices.
template <class Exact>
double meanRelativeError(const Mesh& m, const std::vector<double>& d, const Vec3& x, Exact exact,
                         double min_distance) {
  double sum = 0;
  int n = 0;
  for (int v = 0; v < m.numVertices(); ++v) {
    const double e = exact(x, m.position(v));
    if (e < min_distance) continue;
    sum += std::abs(d[v] - e) / e;
    ++n;
  }
  return sum / n;
}

void BM_FastMarchingAccuracy(benchmark::State& state) {
  const auto wave = static_cast<Wavefront>(state.range(0));
  FastMarchingOptions o;
  o.wavefront = wave;
  auto sphere = std::make_shared<const Mesh>(makeIcosphere(1.0, 6));
  auto cylinder = std::make_shared<const Mesh>(makeOpenCylinder(1.0, 6.0, 256, 160));
  double es = 0, ec = 0;
  for (auto _ : state) {
    const SurfacePoint sp{123, Vec3(0.2, 0.3, 0.5)};
    const Vec3 xs = sp.position(*sphere);
    es = meanRelativeError(
        *sphere, FastMarching(sphere, o).distance(sp), xs,
        [](const Vec3& a, const Vec3& b) {
          const Vec3 u = a.normalized(), v = b.normalized();
          return std::atan2(u.cross(v).norm(), u.dot(v));
        },
        0.05);
    const SurfacePoint sc = closestSurfacePoint(*cylinder, Vec3(1, 0, 3));
    const Vec3 xc = sc.position(*cylinder);
    ec = meanRelativeError(
        *cylinder, FastMarching(cylinder, o).distance(sc), xc,
        [](const Vec3& a, const Vec3& b) {
          const double da = std::remainder(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x()),
                                           2 * std::numbers::pi);
          return std::hypot(da, b.z() - a.z());
        },
        0.05);
  }
  state.counters["sphere_mean_rel_err_pct"] = 100 * es;
  state.counters["cylinder_mean_rel_err_pct"] = 100 * ec;
  state.counters["sphere_vertices"] = sphere->numVertices();
  state.counters["cylinder_vertices"] = cylinder->numVertices();
  state.SetLabel(state.range(0) == 0 ? "planar (Kimmel-Sethian)" : "circular");
}
BENCHMARK(BM_FastMarchingAccuracy)->Arg(1)->Arg(0)->Unit(benchmark::kMillisecond)->Iterations(1);

// The "smoothest" method (issue 14): the one factorisation of the cotan
// Laplacian per mesh (goal < 2 s), and a new field after moving or adding an
// element (goal < 60 ms): prescription (one placement solve per forced
// singularity), one solve, one twist solve per further element, propagation,
// vertex averaging, supports.
void BM_SmoothestFactorisation(benchmark::State& state) {
  VFD_NEED_BUNNY(state, m);
  for (auto _ : state) {
    TrivialConnectionSolver solver(m);
    benchmark::DoNotOptimize(solver.factorisations());
  }
}
BENCHMARK(BM_SmoothestFactorisation)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// The i-th element of the benchmark designs at site k: a source, a saddle,
// a sink, then sources (sum of indices 1 for three elements, so chi = 2
// forces one singularity, as for one source).
SurfaceElement smoothestElement(const Mesh& m, int i, int k) {
  SurfaceElement e;
  e.at = site(m, k);
  e.matrix = elementMatrix(i == 1   ? ElementType::Saddle
                           : i == 2 ? ElementType::Sink
                                    : ElementType::Source,
                           1.0);
  return e;
}

const SmoothestDesigner& bunnyDesigner(const std::shared_ptr<const Mesh>& m) {
  static const SmoothestDesigner designer(m);
  return designer;
}

// Moving element 1 of a design of range(0) elements (arg 1: the only one)
// over 8 sites; range(1) = 1: a drag step (a few edges, the forced
// singularities stay); 0: a jump to another site (forced ones placed anew).
void BM_SmoothestMoveElement(benchmark::State& state) {
  VFD_NEED_BUNNY(state, m);
  const SmoothestDesigner& designer = bunnyDesigner(m);
  std::vector<SurfaceElement> els;
  for (int i = 0; i < state.range(0); ++i) els.push_back(smoothestElement(*m, i, 20 + 3 * i));
  const int moving = state.range(0) > 1 ? 1 : 0;
  const bool drag = state.range(1) == 1;
  SmoothestResult last = designer.design(els);
  const SurfacePoint start = els[moving].at;
  int k = 0;
  for (auto _ : state) {
    if (drag) {  // to a neighbouring face and back
      const int h = 3 * start.face + (k++ % 3);
      els[moving].at.face = k % 2 ? m->adjacentFace(h) : start.face;
    } else {
      els[moving].at = site(*m, k++ % 8);
    }
    SmoothestResult r = designer.design(els, drag ? &last : nullptr);
    benchmark::DoNotOptimize(r.field.values().data());
    if (drag) last = std::move(r);
  }
}
BENCHMARK(BM_SmoothestMoveElement)
    ->Args({1, 1})
    ->Args({1, 0})
    ->Args({3, 1})
    ->Args({3, 0})
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

// Adding a fourth element to a 3-element design.
void BM_SmoothestAddElement(benchmark::State& state) {
  VFD_NEED_BUNNY(state, m);
  const SmoothestDesigner& designer = bunnyDesigner(m);
  std::vector<SurfaceElement> els;
  for (int i = 0; i < 3; ++i) els.push_back(smoothestElement(*m, i, 20 + 3 * i));
  int k = 0;
  for (auto _ : state) {
    std::vector<SurfaceElement> more = els;
    more.push_back(smoothestElement(*m, 3, k++ % 8));
    const SmoothestResult r = designer.design(more);
    benchmark::DoNotOptimize(r.field.values().data());
  }
}
BENCHMARK(BM_SmoothestAddElement)
    ->Unit(benchmark::kMillisecond)
    ->MeasureProcessCPUTime()
    ->UseRealTime();

}  // namespace
}  // namespace vfd

BENCHMARK_MAIN();
