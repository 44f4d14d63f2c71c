// Texture synthesis (issue 13). Planar: 512 x 512 from a 128 x 128 exemplar
// (a crop of the bundled grass), in process (synthesizePlanar alone, fast and
// exact-free) and whole process (`vfd texsynth`: start-up, design, reading,
// synthesis, writing). Floor 2 s, aim 1 s on the team's 2 cores.
// Surface: the bunny with the paper's Fig. 2 design, 117570 points on the
// finest of 3 levels, a 128 x 128 generated stripe exemplar, in process
// (synthesizeSurface alone: hierarchy, neighbourhood layout, synthesis) and
// whole process (`vfd texsynth MESH ... -o OUT.ply --render OUT.png`).
// Floor 30 s, aim 10 s.
// Run: build/bench/vfd_bench_texsynth --benchmark_repetitions=5
//      --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include <nlohmann/json.hpp>

#include "vfd/core/document/design_field.hpp"
#include "vfd/core/document/design_io.hpp"
#include "vfd/images/image_io.hpp"
#include "vfd/texsynth/planar_synthesis.hpp"
#include "vfd/texsynth/stripe_exemplar.hpp"
#include "vfd/texsynth/surface_synthesis.hpp"

namespace {

namespace fs = std::filesystem;
using namespace vfd;

Image grass128() {
  const Image g = readImage(fs::path(VFD_SOURCE_DIR) / "images/samples/grass_gray.png");
  Image c(128, 128, g.channels, g.encoding);
  for (int y = 0; y < 128; ++y)
    for (int x = 0; x < 128; ++x)
      for (int k = 0; k < g.channels; ++k) c.at(x, y, k) = g.at(x + 64, y + 64, k);
  return c;
}

FieldGrid centerField(int n) {
  FieldGrid f(n, n);
  for (int y = 0; y < n; ++y)
    for (int x = 0; x < n; ++x)
      f.at(x, y) = Eigen::Vector2f(-(y + 0.5f - n / 2.f), x + 0.5f - n / 2.f);
  return f;
}

void BM_Planar512From128(benchmark::State& state) {
  const Image ex = grass128();
  const FieldGrid f = centerField(512);
  texsynth::PlanarSynthesisOptions o;
  o.threads = static_cast<int>(state.range(0));
  double err = 0;
  for (auto _ : state) {
    const texsynth::PlanarSynthesis r = texsynth::synthesizePlanar(ex, f, o);
    err = r.mean_error;
    benchmark::DoNotOptimize(r.coords.data());
  }
  state.counters["mean_error"] = err;
}
BENCHMARK(BM_Planar512From128)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();

void BM_VfdTexsynth512From128(benchmark::State& state) {
  const fs::path dir = fs::temp_directory_path() / "vfd_bench_texsynth";
  fs::create_directories(dir);
  writeImage(dir / "grass128.png", grass128());
  std::ofstream(dir / "center.json")
      << R"({"version": 1, "domain": {"kind": "plane", "size": [512, 512]},
             "elements": [{"type": "ccw_center", "at": [256, 256]}]})";
  const std::string cmd = std::string(VFD_CLI_PATH) + " texsynth --design " +
                          (dir / "center.json").string() + " --exemplar " +
                          (dir / "grass128.png").string() + " -o " + (dir / "out.png").string() +
                          " --quiet --threads 2";
  for (auto _ : state)
    if (std::system(cmd.c_str()) != 0) state.SkipWithError("vfd texsynth failed");
  fs::remove_all(dir);
}
BENCHMARK(BM_VfdTexsynth512From128)->Unit(benchmark::kMillisecond)->UseRealTime();

/// The paper's Fig. 2 design on the bundled bunny: a source on the forehead, a
/// sink at the tail (the domain subdivided once, as designs default to).
nlohmann::json bunnyDesign() {
  return nlohmann::json::parse(R"({"version": 1,
      "domain": {"kind": "mesh", "path": ")" +
                               std::string(VFD_SOURCE_DIR) +
                               R"(/meshes/bunny_small.obj"},
      "elements": [{"type": "source", "at": [-3.2, 7.0, 1.0]},
                   {"type": "sink", "at": [4.6, 3.0, -0.5]}]})");
}

void BM_SurfaceBunny100KFrom128(benchmark::State& state) {
  const DesignedField df = buildDesignField(designFromJson(bunnyDesign()));
  const Image ex = texsynth::stripeExemplar({128, 128, 16, 0.5});
  texsynth::SurfaceSynthesisOptions o;
  o.threads = static_cast<int>(state.range(0));
  double err = 0, points = 0;
  for (auto _ : state) {
    const texsynth::SurfaceSynthesis r = texsynth::synthesizeSurface(ex, df.field, o);
    err = r.mean_error;
    points = static_cast<double>(r.coords.size());
    benchmark::DoNotOptimize(r.coords.data());
  }
  state.counters["mean_error"] = err;
  state.counters["points"] = points;
}
BENCHMARK(BM_SurfaceBunny100KFrom128)
    ->Arg(1)
    ->Arg(2)
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->Iterations(1);

void BM_VfdTexsynthBunny100K(benchmark::State& state) {
  const fs::path dir = fs::temp_directory_path() / "vfd_bench_texsynth_surface";
  fs::create_directories(dir);
  writeImage(dir / "stripes128.png", texsynth::stripeExemplar({128, 128, 16, 0.5}));
  std::ofstream(dir / "fig2.json") << bunnyDesign().dump();
  const std::string cmd = std::string(VFD_CLI_PATH) + " texsynth --design " +
                          (dir / "fig2.json").string() + " --exemplar " +
                          (dir / "stripes128.png").string() + " -o " + (dir / "out.ply").string() +
                          " --render " + (dir / "out.png").string() + " --quiet --threads 2";
  for (auto _ : state)
    if (std::system(cmd.c_str()) != 0) state.SkipWithError("vfd texsynth failed");
  fs::remove_all(dir);
}
BENCHMARK(BM_VfdTexsynthBunny100K)->Unit(benchmark::kMillisecond)->UseRealTime()->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
