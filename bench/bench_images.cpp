// Image I/O, colour conversion and resizing on a bundled 512x512 photo.
// Run: build/bench/vfd_bench_images --benchmark_repetitions=5
// --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <unistd.h>
#include <filesystem>

#include "vfd/core/utilities/thread_limit.hpp"
#include "vfd/images/colour.hpp"
#include "vfd/images/image_io.hpp"
#include "vfd/images/resize.hpp"

namespace {

namespace fs = std::filesystem;

const fs::path& portrait() {
  static const fs::path p =
      fs::path(VFD_SOURCE_DIR) / "images" / "samples" / "portrait_astronaut.jpg";
  return p;
}

const vfd::Image& portraitImage() {
  static const vfd::Image img = vfd::readImage(portrait());
  return img;
}

fs::path scratch(const char* name) {
  return fs::temp_directory_path() /
         ("vfd_bench_images_" + std::to_string(::getpid()) + "_" + name);
}

void BM_ReadJpeg512(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(vfd::readImage(portrait()));
}
BENCHMARK(BM_ReadJpeg512)->Unit(benchmark::kMillisecond);

void BM_ReadSpecOnly(benchmark::State& state) {
  for (auto _ : state) benchmark::DoNotOptimize(vfd::readImageSpec(portrait()));
}
BENCHMARK(BM_ReadSpecOnly)->Unit(benchmark::kMicrosecond);

void writeBench(benchmark::State& state, const char* name, vfd::BitDepth depth, bool linear) {
  const vfd::Image img = linear ? vfd::toLinear(portraitImage()) : portraitImage();
  const fs::path out = scratch(name);
  vfd::WriteOptions o;
  o.depth = depth;
  for (auto _ : state) vfd::writeImage(out, img, o);
  fs::remove(out);
}
void BM_WritePng8(benchmark::State& s) {
  writeBench(s, "w.png", vfd::BitDepth::U8, false);
}
void BM_WriteJpeg(benchmark::State& s) {
  writeBench(s, "w.jpg", vfd::BitDepth::U8, false);
}
void BM_WriteExrHalf(benchmark::State& s) {
  writeBench(s, "w.exr", vfd::BitDepth::Half, true);
}
BENCHMARK(BM_WritePng8)->Unit(benchmark::kMillisecond);

// The PNG `vfd paint` writes at 1280x850 (the bundled still life resized, as
// bench/startup.sh paints it) on 1 and 2 workers: the encoder compresses bands
// of rows in parallel.
void BM_WritePng1280x850(benchmark::State& state) {
  static const vfd::Image photo = vfd::resize(
      vfd::readImage(fs::path(VFD_SOURCE_DIR) / "images" / "samples" / "still_life_coffee.jpg"),
      1280, 850);
  vfd::setThreadLimit(static_cast<int>(state.range(0)));
  const fs::path out = scratch("w1280.png");
  for (auto _ : state) vfd::writeImage(out, photo, {});
  vfd::setThreadLimit(0);
  fs::remove(out);
}
BENCHMARK(BM_WritePng1280x850)->Arg(1)->Arg(2)->Unit(benchmark::kMillisecond)->UseRealTime();
BENCHMARK(BM_WriteJpeg)->Unit(benchmark::kMillisecond);
BENCHMARK(BM_WriteExrHalf)->Unit(benchmark::kMillisecond);

void BM_SrgbToLinear512(benchmark::State& state) {
  const vfd::Image& img = portraitImage();
  for (auto _ : state) benchmark::DoNotOptimize(vfd::toLinear(img));
}
BENCHMARK(BM_SrgbToLinear512)->Unit(benchmark::kMillisecond);

void BM_ResizeDown512To256(benchmark::State& state) {
  const vfd::Image& img = portraitImage();
  for (auto _ : state) benchmark::DoNotOptimize(vfd::resize(img, 256, 256));
}
BENCHMARK(BM_ResizeDown512To256)->Unit(benchmark::kMillisecond);

void BM_ResizeUp512To1024(benchmark::State& state) {
  const vfd::Image& img = portraitImage();
  for (auto _ : state) benchmark::DoNotOptimize(vfd::resize(img, 1024, 1024));
}
BENCHMARK(BM_ResizeUp512To1024)->Unit(benchmark::kMillisecond);

}  // namespace

BENCHMARK_MAIN();
