// Editing speed on a 256 x 256-cell plane (66,049 vertices): smoothing a
// 10K-vertex region (factorise + solve, and solve with a reused
// factorisation). Run:
//   build/bench/vfd_bench_editing --benchmark_repetitions=5 --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <memory>
#include <random>

#include "vfd/core/generators.hpp"
#include "vfd/core/region.hpp"
#include "vfd/core/smoothing.hpp"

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

// A disk with about 10,000 interior vertices (radius 56.5 cells).
FaceRegion tenKRegion(const Mesh& mesh) {
  Region disk;
  disk.kind = Region::Kind::Disk;
  disk.center = Vec3(256, 256, 0);
  disk.radius = 2.0 * 56.5;
  return regionFromSpec(mesh, disk);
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

}  // namespace
}  // namespace vfd

BENCHMARK_MAIN();
