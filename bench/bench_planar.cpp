// Planar design and analysis speed (issue 3). Run:
//   build/bench/vfd_bench_planar --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <memory>
#include <random>

#include "vfd/core/analysis/analysis.hpp"
#include "vfd/core/analysis/singularities.hpp"
#include "vfd/core/document/design_field.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/utilities/thread_limit.hpp"

namespace vfd {
namespace {

// Ten elements of every kind at fixed pseudo-random places on a 512 x 512 plane.
Design tenElements(int resolution) {
  Design d;
  d.domain.size = Vec2(512, 512);
  d.domain.resolution = resolution;
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> u(0, 1);
  for (int i = 0; i < 10; ++i) {
    Element e;
    e.type = static_cast<ElementType>(i % 6);
    e.at = Vec3(40 + 432 * u(rng), 40 + 432 * u(rng), 0);
    e.strength = 0.5 + u(rng);
    e.rotation = 6.28 * u(rng);
    e.vector = Vec3(100 * (u(rng) - 0.5), 100 * (u(rng) - 0.5), 0);
    d.elements.push_back(e);
  }
  return d;
}

std::shared_ptr<const Mesh> gridFor(const Design& d) {
  const Eigen::Vector2i c = planeCells(d.domain.size.x(), d.domain.size.y(), d.domain.resolution);
  return std::make_shared<const Mesh>(
      makePlaneGrid(d.domain.size.x(), d.domain.size.y(), c.x(), c.y()));
}

// Sampling the elements on an existing domain mesh, then finding and
// classifying all singularities.
void BM_FieldAndSingularities(benchmark::State& state) {
  const Design d = tenElements(static_cast<int>(state.range(0)));
  const auto mesh = gridFor(d);
  DesignFieldOptions fo;
  fo.threads = static_cast<int>(state.range(1));
  SingularityOptions so;
  so.threads = fo.threads;
  size_t n = 0;
  for (auto _ : state) {
    const DesignedField df = buildPlanarDesignField(d, mesh, d.domain.size, fo);
    const auto s = findSingularities(df.field, so);
    n = s.size();
    benchmark::DoNotOptimize(s.data());
  }
  state.counters["faces"] = mesh->numFaces();
  state.counters["singularities"] = static_cast<double>(n);
}
BENCHMARK(BM_FieldAndSingularities)
    ->Args({128, 1})
    ->Args({128, 2})
    ->Args({1024, 2})
    ->Unit(benchmark::kMillisecond);

// The same including building the domain mesh (makePlaneGrid + adjacency).
void BM_BuildDesignFieldAndSingularities(benchmark::State& state) {
  const Design d = tenElements(static_cast<int>(state.range(0)));
  DesignFieldOptions fo;
  fo.threads = static_cast<int>(state.range(1));
  SingularityOptions so;
  so.threads = fo.threads;
  for (auto _ : state) {
    const DesignedField df = buildDesignField(d, fo);
    const auto s = findSingularities(df.field, so);
    benchmark::DoNotOptimize(s.data());
  }
}
BENCHMARK(BM_BuildDesignFieldAndSingularities)
    ->Args({128, 2})
    ->Args({1024, 2})
    ->Unit(benchmark::kMillisecond);

// The planar grid mesh alone, 1024 x 1024 cells (1025 x 1025 vertices), as
// buildDesignField builds it for a resolution-1024 plane (issue 16: < 20 ms).
// The threads argument caps core's pools (setThreadLimit), as --threads does.
void BM_PlaneGrid(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  setThreadLimit(static_cast<int>(state.range(1)));
  for (auto _ : state) {
    const Mesh m = makePlaneGrid(512, 512, n, n);
    benchmark::DoNotOptimize(m.numEdges());
  }
  setThreadLimit(0);
  state.counters["vertices"] = (n + 1.0) * (n + 1.0);
}
BENCHMARK(BM_PlaneGrid)->Args({1024, 1})->Args({1024, 2})->Unit(benchmark::kMillisecond);

// Full skeleton: singularities and all separatrices of a built field.
void BM_Skeleton(benchmark::State& state) {
  const Design d = tenElements(static_cast<int>(state.range(0)));
  const DesignedField df = buildDesignField(d);
  AnalysisOptions ao;
  ao.threads = static_cast<int>(state.range(1));
  size_t seps = 0;
  for (auto _ : state) {
    const FieldTopology t = analyze(df.field, ao);
    seps = t.separatrices.size();
    benchmark::DoNotOptimize(t.separatrices.data());
  }
  state.counters["separatrices"] = static_cast<double>(seps);
}
BENCHMARK(BM_Skeleton)->Args({128, 1})->Args({128, 2})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace vfd

BENCHMARK_MAIN();
