// Helper of bench/paint_side_by_side.sh (issue 17):
//   vfd_paint_bench_tool inputs DIR   the shared raccoon upscaled with OpenCV INTER_CUBIC on its
//                                     8-bit samples to 1280x850 and 3840x2160, as PNG and PPM
//                                     (the author's program reads PPM)
//   vfd_paint_bench_tool compare A B  pixels that differ and the mean Euclidean RGB distance
//                                     (0-255) of two pictures (PNG or binary PPM)
//   vfd_paint_bench_tool resize SRC W H DST   SRC resized with vfd::resize to W x H (issue 18's
//                                     bench/startup.sh: the bundled photo at 1280x850)
// The shared data folder is VFD_SHARED_DATA from the environment, else the build's.
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

#include <opencv2/imgproc.hpp>

#include "vfd/images/image_io.hpp"
#include "vfd/images/resize.hpp"

namespace fs = std::filesystem;
using vfd::Image;

namespace {

/// 8-bit RGB samples, row-major.
struct Rgb8 {
  int width = 0, height = 0;
  std::vector<unsigned char> samples;
};

Rgb8 readPicture(const fs::path& p) {
  Rgb8 out;
  if (p.extension() == ".ppm") {
    std::ifstream in(p, std::ios::binary);
    std::string magic;
    int maxValue = 0;
    in >> magic >> out.width >> out.height >> maxValue;
    in.get();
    if (magic != "P6" || maxValue != 255)
      throw std::runtime_error(p.string() + ": not a binary 8-bit PPM");
    out.samples.resize(static_cast<size_t>(out.width) * out.height * 3);
    in.read(reinterpret_cast<char*>(out.samples.data()),
            static_cast<std::streamsize>(out.samples.size()));
    if (!in) throw std::runtime_error(p.string() + ": truncated PPM");
    return out;
  }
  vfd::ReadOptions ro;
  ro.encoding = vfd::Encoding::SRGB;
  ro.channels = 3;
  const Image img = vfd::readImage(p, ro);
  out.width = img.width;
  out.height = img.height;
  out.samples.resize(img.pixels.size());
  for (size_t i = 0; i < img.pixels.size(); ++i)
    out.samples[i] = static_cast<unsigned char>(std::lround(255 * img.pixels[i]));
  return out;
}

int inputs(const fs::path& dir) {
  const char* env = std::getenv("VFD_SHARED_DATA");
  const fs::path photo = fs::path(env ? env : VFD_SHARED_DATA) / "photos" / "raccoon.png";
  const Rgb8 small = readPicture(photo);
  const cv::Mat in(small.height, small.width, CV_8UC3,
                   const_cast<unsigned char*>(small.samples.data()));
  fs::create_directories(dir);
  for (const auto& [w, h] : {std::pair{1280, 850}, std::pair{3840, 2160}}) {
    cv::Mat big;
    cv::resize(in, big, cv::Size(w, h), 0, 0, cv::INTER_CUBIC);
    const std::string base =
        (dir / ("raccoon-" + std::to_string(w) + "x" + std::to_string(h))).string();
    std::ofstream ppm(base + ".ppm", std::ios::binary);
    ppm << "P6\n" << w << " " << h << "\n255\n";
    ppm.write(reinterpret_cast<const char*>(big.data),
              static_cast<std::streamsize>(big.total() * 3));
    Image img(w, h, 3);
    for (size_t i = 0; i < img.pixels.size(); ++i) img.pixels[i] = big.data[i] / 255.0f;
    vfd::writeImage(base + ".png", img);
    std::printf("%s.png %s.ppm\n", base.c_str(), base.c_str());
  }
  return 0;
}

int compare(const fs::path& a, const fs::path& b) {
  const Rgb8 p = readPicture(a), q = readPicture(b);
  if (p.width != q.width || p.height != q.height) {
    std::printf("sizes differ: %dx%d and %dx%d\n", p.width, p.height, q.width, q.height);
    return 1;
  }
  const size_t n = static_cast<size_t>(p.width) * p.height;
  long differing = 0;
  double sum = 0;
  for (size_t i = 0; i < n; ++i) {
    double d = 0;
    for (int k = 0; k < 3; ++k) {
      const double e = static_cast<double>(p.samples[3 * i + k]) - q.samples[3 * i + k];
      d += e * e;
    }
    differing += d > 0;
    sum += std::sqrt(d);
  }
  std::printf("differing %ld of %zu pixels, mean RGB distance %.4f\n", differing, n,
              sum / static_cast<double>(n));
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    const std::string what = argc > 1 ? argv[1] : "";
    if (what == "inputs" && argc == 3) return inputs(argv[2]);
    if (what == "compare" && argc == 4) return compare(argv[2], argv[3]);
    if (what == "resize" && argc == 6) {
      vfd::writeImage(argv[5],
                      vfd::resize(vfd::readImage(argv[2]), std::stoi(argv[3]), std::stoi(argv[4])));
      return 0;
    }
    std::fprintf(stderr, "usage: %s inputs DIR | compare A B | resize SRC W H DST\n", argv[0]);
    return 2;
  } catch (const std::exception& e) {
    std::fprintf(stderr, "error: %s\n", e.what());
    return 2;
  }
}
