// Hatching speed (issue 12): one IBFV advection step at 512^2 and 1024^2 on
// a plane that fills the picture (every pixel advected: the worst case) and
// on the bunny, for 1 and 2 threads; the whole still (64 steps each way,
// tone, lines, grain) in process. The plain scalar C warp-and-blend peer
// figure is BM_ScalarWarpBlend: the same backward bilinear gather of a
// full-screen float texture with the noise blend, one thread, no maps.
#include <benchmark/benchmark.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <vector>

#include "vfd/core/document/design_field.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/mesh/io/mesh_io.hpp"
#include "vfd/hatching/hatching.hpp"
#include "vfd/hatching/ibfv.hpp"

namespace vfd {
namespace {

/// A square plane filling a head-on picture with a swirling field.
GBuffer planeScene(int size, int threads) {
  auto plane = std::make_shared<const Mesh>(makePlaneGrid(2.0, 2.0, 64, 64));
  std::vector<Vec2> values(plane->numVertices());
  for (int v = 0; v < plane->numVertices(); ++v) {
    const Vec3 p = plane->position(v);
    values[v] = plane->vertexFrame(v).toLocal(Vec3(-p.y() + 0.3, p.x(), 0));
  }
  const VectorField field(plane, values);
  CameraOptions o;
  o.azimuth = 0;
  o.elevation = 0;
  o.fov_y = 0.6;
  Camera cam = makeCamera(*plane, size, size, o);
  // Move the eye so the plane fills the picture.
  cam.eye.z() = 1.0 / std::tan(0.3) * 0.98;
  return rasterize(field, cam, threads);
}

void BM_IbfvStep(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  IbfvOptions o;
  o.threads = static_cast<int>(state.range(1));
  const GBuffer g = planeScene(size, o.threads);
  const AdvectionMap map = advectionMap(g, 1.0, o);
  IbfvTexture tex(map, o);
  tex.advance(8);
  for (auto _ : state) tex.advance(1);
  state.counters["covered"] = static_cast<double>(map.size());
  state.SetItemsProcessed(state.iterations() * static_cast<int64_t>(map.size()));
}
BENCHMARK(BM_IbfvStep)
    ->Args({512, 1})
    ->Args({512, 2})
    ->Args({1024, 1})
    ->Args({1024, 2})
    ->Unit(benchmark::kMicrosecond);

// 64 steps in one call (one thread start per call, a barrier between steps).
void BM_Ibfv64Steps(benchmark::State& state) {
  const int size = static_cast<int>(state.range(0));
  IbfvOptions o;
  o.threads = static_cast<int>(state.range(1));
  const GBuffer g = planeScene(size, o.threads);
  const AdvectionMap map = advectionMap(g, 1.0, o);
  IbfvTexture tex(map, o);
  for (auto _ : state) tex.advance(64);
}
BENCHMARK(BM_Ibfv64Steps)->Args({1024, 1})->Args({1024, 2})->Unit(benchmark::kMillisecond);

// The peer: a plain scalar C warp-and-blend step at size^2 (backward
// bilinear lookup at x - v(x) clamped to the picture, blend with alpha).
void BM_ScalarWarpBlend(benchmark::State& state) {
  const int n = static_cast<int>(state.range(0));
  std::vector<float> vx(static_cast<size_t>(n) * n), vy(vx.size()), a(vx.size(), 0.5f),
      b(vx.size()), noise(vx.size());
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x) {
      const double px = (x + 0.5) / n - 0.5, py = (y + 0.5) / n - 0.5;
      const double len = std::hypot(px, py) + 1e-9;
      vx[y * n + x] = static_cast<float>(2.0 * -py / len);
      vy[y * n + x] = static_cast<float>(2.0 * px / len);
      noise[y * n + x] = static_cast<float>((x * 7 + y * 13) % 2);
    }
  const float alpha = 0.12f;
  for (auto _ : state) {
    for (int y = 0; y < n; ++y)
      for (int x = 0; x < n; ++x) {
        const int k = y * n + x;
        float sx = x - vx[k], sy = y - vy[k];
        sx = sx < 0 ? 0 : (sx > n - 1.001f ? n - 1.001f : sx);
        sy = sy < 0 ? 0 : (sy > n - 1.001f ? n - 1.001f : sy);
        const int ix = static_cast<int>(sx), iy = static_cast<int>(sy);
        const float fx = sx - ix, fy = sy - iy;
        const float* r0 = &a[static_cast<size_t>(iy) * n + ix];
        const float* r1 = r0 + n;
        const float v =
            (1 - fy) * ((1 - fx) * r0[0] + fx * r0[1]) + fy * ((1 - fx) * r1[0] + fx * r1[1]);
        b[k] = (1 - alpha) * v + alpha * noise[k];
      }
    std::swap(a, b);
    benchmark::DoNotOptimize(a.data());
  }
}
BENCHMARK(BM_ScalarWarpBlend)->Arg(512)->Arg(1024)->Unit(benchmark::kMicrosecond);

/// The whole-process benchmark's torus (bench/hatch_process.sh): 500 x 100
/// cells, exactly 100,000 faces, seen head-on, with a field along the ring.
VectorField torusField() {
  auto torus = std::make_shared<const Mesh>(makeTorus(1.0, 0.25, 500, 100));
  std::vector<Vec2> values(torus->numVertices());
  for (int v = 0; v < torus->numVertices(); ++v) {
    const Vec3 p = torus->position(v);
    values[v] = torus->vertexFrame(v).toLocal(Vec3(-p.y(), p.x(), 0));
  }
  return VectorField(torus, values);
}

// The G-buffer of the 100K-face torus at 1024^2 with the projected field
// (rasterising by bands of rows, then the field per pixel), 1 and 2 threads.
void BM_RasterizeTorus100K(benchmark::State& state) {
  static const VectorField field = torusField();
  CameraOptions o;
  o.azimuth = 0;
  o.elevation = 0;
  const Camera cam = makeCamera(field.mesh(), 1024, 1024, o);
  const int threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const GBuffer g = rasterize(field, cam, threads);
    benchmark::DoNotOptimize(g.field.data());
  }
  state.counters["faces"] = field.mesh().numFaces();
}
BENCHMARK(BM_RasterizeTorus100K)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

// Everything vfd hatch does after the field design on the same torus: the
// G-buffer, both advection maps, tone, lines and grain, 64 steps each way and
// the composition, 1 and 2 threads.
void BM_HatchTorus100K(benchmark::State& state) {
  static const VectorField field = torusField();
  HatchOptions o;
  o.width = o.height = 1024;
  o.steps = 64;
  o.camera.azimuth = 0;
  o.camera.elevation = 0;
  o.threads = static_cast<int>(state.range(0));
  for (auto _ : state) {
    const Image img = hatch(field, o);
    benchmark::DoNotOptimize(img.pixels.data());
  }
}
BENCHMARK(BM_HatchTorus100K)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond);

/// The bundled bunny with a one-source field (as the demo).
VectorField bunnyField() {
  Design d;
  d.domain.kind = Domain::Kind::Mesh;
  d.domain.path = std::string(VFD_SOURCE_DIR) + "/meshes/bunny_small.obj";
  d.domain.subdivide = 1;
  d.decay = 0.01;
  Element e;
  e.type = ElementType::Source;
  e.at = Vec3(-1.5, 5, 1.5);
  d.elements.push_back(e);
  return buildDesignField(d).field;
}

// The whole still on the bunny at 1024^2: rasterising, maps, 64 steps each
// way, tone, lines, grain and composition.
void BM_HatchStill(benchmark::State& state) {
  static const VectorField field = bunnyField();
  HatchOptions o;
  o.threads = static_cast<int>(state.range(0));
  o.cross = state.range(1) != 0;
  for (auto _ : state) {
    const Image img = hatch(field, o);
    benchmark::DoNotOptimize(img.pixels.data());
  }
}
BENCHMARK(BM_HatchStill)->Args({1, 0})->Args({2, 0})->Args({2, 1})->Unit(benchmark::kMillisecond);

}  // namespace
}  // namespace vfd

BENCHMARK_MAIN();
