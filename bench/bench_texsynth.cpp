// Planar texture synthesis (issue 13): 512 x 512 from a 128 x 128 exemplar
// (a crop of the bundled grass), in process (synthesizePlanar alone, fast and
// exact-free) and whole process (`vfd texsynth`: start-up, design, reading,
// synthesis, writing). Floor 2 s, aim 1 s on the team's 2 cores.
// Run: build/bench/vfd_bench_texsynth --benchmark_repetitions=5
//      --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <chrono>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>

#include "vfd/images/image_io.hpp"
#include "vfd/texsynth/planar_synthesis.hpp"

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

}  // namespace

BENCHMARK_MAIN();
