// Speed of `vfd paint` (issue 6): impressionist at 1280x850 should take under
// 0.3 s median on 2 cores and 3840x2160 under 2 s. The photo is synthetic
// (colour blobs with fine texture, so every layer has work); the field is a
// center with a regular element, as a design would give. Counters report the
// strokes and milliseconds of each layer; the 1-thread runs show what the
// second core brings. Only the stripes (period 1% of the longer side) need
// the small brushes: at 1280x850 (12.8 px) the R4 reference (sigma 2) keeps
// too little of them to exceed the threshold, so R4 paints a few dozen
// strokes there against ~47K at 3840x2160 (38.4 px).
//
//   build/bench/vfd_bench_painterly --benchmark_repetitions=5
//   --benchmark_report_aggregates_only=true
#include <benchmark/benchmark.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <map>
#include <random>
#include <utility>

#include <opencv2/imgproc.hpp>

#include "vfd/images/image_io.hpp"
#include "vfd/painterly/paint.hpp"

namespace {

using namespace vfd;
using namespace vfd::painterly;

Image benchPhoto(int w, int h) {
  std::mt19937 gen(17);
  const auto u = [&] { return static_cast<double>(gen()) / 4294967296.0; };
  struct Blob {
    double x, y, s, c[3];
  };
  std::vector<Blob> bs;
  for (int i = 0; i < 40; ++i)
    bs.push_back({u() * w, u() * h, (0.03 + 0.08 * u()) * std::max(w, h), {u(), u(), u()}});
  Image img(w, h, 3);
  const double f = 2 * 3.14159265 / (0.01 * std::max(w, h));
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double c[3] = {0.5, 0.5, 0.5}, ws = 1;
      for (const Blob& b : bs) {
        const double dx = x - b.x, dy = y - b.y, q = dx * dx + dy * dy;
        if (q > 9 * b.s * b.s) continue;
        const double g = 4 * std::exp(-q / (2 * b.s * b.s));
        for (int k = 0; k < 3; ++k) c[k] += g * b.c[k];
        ws += g;
      }
      // Fine stripes in the right third: detail for the small brushes.
      const double t = x > 2 * w / 3 ? 0.25 * std::sin(f * (x + 0.7 * y)) : 0.0;
      for (int k = 0; k < 3; ++k)
        img.at(x, y, k) = static_cast<float>(std::clamp(c[k] / ws + t, 0.0, 1.0));
    }
  return img;
}

FieldGrid benchField(int w, int h) {
  FieldGrid f(w, h);
  const double cx = 0.35 * w, cy = 0.45 * h, d = 16.0 / (w * w + h * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      const double dx = x + 0.5 - cx, dy = y + 0.5 - cy, r = std::hypot(dx, dy) + 1e-9;
      const double wc = std::exp(-d * r * r);
      f.at(x, y) = Eigen::Vector2f(static_cast<float>(wc * -dy / r + (1 - wc) * 0.8),
                                   static_cast<float>(wc * dx / r + (1 - wc) * 0.6));
    }
  return f;
}

void BM_PaintImpressionist(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  const Image photo = benchPhoto(w, h);
  StrokeGuide guide;
  guide.field = benchField(w, h);
  PaintOptions o;
  o.style = preset("impressionist");
  o.threads = threads;
  Painting last;
  for (auto _ : state) {
    last = paint(photo, guide, o);
    benchmark::DoNotOptimize(last.image.pixels.data());
  }
  for (size_t l = 0; l < last.layers.size(); ++l)
    state.counters["strokes_R" + std::to_string(static_cast<int>(last.layers[l].radius))] =
        last.layers[l].strokes;
  for (size_t l = 0; l < last.layers.size(); ++l)
    state.counters["ms_R" + std::to_string(static_cast<int>(last.layers[l].radius))] =
        last.layers[l].milliseconds;
  state.SetLabel(std::to_string(w) + "x" + std::to_string(h) + ", " +
                 (threads > 0 ? std::to_string(threads) + " thread(s)" : "all cores"));
}

/// The shared raccoon photo upscaled with OpenCV INTER_CUBIC on its 8-bit
/// samples (the input of issue 17's measurements); empty when the shared data
/// is absent. Cached per size.
const Image& raccoon(int w, int h) {
  static std::map<std::pair<int, int>, Image> cache;
  auto it = cache.find({w, h});
  if (it != cache.end()) return it->second;
  Image& out = cache[{w, h}];
  const char* env = std::getenv("VFD_SHARED_DATA");
  const std::filesystem::path path =
      std::filesystem::path(env ? env : VFD_SHARED_DATA) / "photos" / "raccoon.png";
  if (!std::filesystem::exists(path)) return out;
  ReadOptions ro;
  ro.encoding = Encoding::SRGB;
  const Image small = readImage(path, ro);
  cv::Mat in(small.height, small.width, CV_8UC3), big;
  for (int y = 0; y < small.height; ++y)
    for (int x = 0; x < small.width; ++x)
      for (int k = 0; k < 3; ++k)
        in.at<cv::Vec3b>(y, x)[k] =
            static_cast<unsigned char>(std::lround(255 * small.at(x, y, k)));
  cv::resize(in, big, cv::Size(w, h), 0, 0, cv::INTER_CUBIC);
  out = Image(w, h, 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      for (int k = 0; k < 3; ++k) out.at(x, y, k) = big.at<cv::Vec3b>(y, x)[k] / 255.0f;
  return out;
}

// Issue 17: the author's reference at his stroke counts (17,120 / 21,632 /
// 96,291 at 1280x850), gradient directions as in his program, in process.
// The whole-process figures and the side-by-side run with his program are
// bench/paint_side_by_side.sh.
void BM_PaintRaccoonAuthor(benchmark::State& state) {
  const int w = static_cast<int>(state.range(0)), h = static_cast<int>(state.range(1));
  const int threads = static_cast<int>(state.range(2));
  const Image& photo = raccoon(w, h);
  if (photo.empty()) {
    state.SkipWithError("shared data not found (../shared/data/photos/raccoon.png)");
    return;
  }
  StrokeGuide guide;
  guide.direction = Direction::Gradient;
  PaintOptions o;
  o.style = preset("impressionist");
  o.rules = rulesOf(Reference::Author);
  o.threads = threads;
  o.texture.strength = static_cast<double>(state.range(3));
  Painting last;
  for (auto _ : state) {
    last = paint(photo, guide, o);
    benchmark::DoNotOptimize(last.image.pixels.data());
  }
  for (size_t l = 0; l < last.layers.size(); ++l)
    state.counters["strokes_R" + std::to_string(static_cast<int>(last.layers[l].radius))] =
        last.layers[l].strokes;
  state.SetLabel(std::to_string(w) + "x" + std::to_string(h) + ", " + std::to_string(threads) +
                 " thread(s)" + (o.texture.enabled() ? ", texture" : ""));
}

}  // namespace

BENCHMARK(BM_PaintRaccoonAuthor)
    ->Args({1280, 850, 1, 0})
    ->Args({1280, 850, 2, 0})
    ->Args({3840, 2160, 1, 0})
    ->Args({3840, 2160, 2, 0})
    ->Args({1280, 850, 2, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

BENCHMARK(BM_PaintImpressionist)
    ->Args({1280, 850, 0})
    ->Args({1280, 850, 1})
    ->Args({3840, 2160, 0})
    ->Args({3840, 2160, 1})
    ->Unit(benchmark::kMillisecond)
    ->UseRealTime()
    ->MinTime(1.0);

BENCHMARK_MAIN();
