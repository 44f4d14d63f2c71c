#include "vfd/hatching/paper_grain.hpp"

#include <algorithm>
#include <cmath>

#include "vfd/core/utilities/hash.hpp"
#include "vfd/core/utilities/parallel.hpp"

namespace vfd {

namespace {

double lattice(std::int64_t x, std::int64_t y, std::uint32_t seed) {
  const std::uint32_t h =
      lowbiasHash(lowbiasHash(static_cast<std::uint32_t>(x) * 0x9E3779B1U ^ seed) ^
                  static_cast<std::uint32_t>(y) * 0x85EBCA77U);
  return (h >> 8) / 16777216.0;
}

/// Smoothly interpolated value noise at (x, y) in lattice units.
double valueNoise(double x, double y, std::uint32_t seed) {
  const double fx = std::floor(x), fy = std::floor(y);
  const auto ix = static_cast<std::int64_t>(fx), iy = static_cast<std::int64_t>(fy);
  const double u = x - fx, v = y - fy;
  const double su = u * u * (3 - 2 * u), sv = v * v * (3 - 2 * v);
  const double a = lattice(ix, iy, seed), b = lattice(ix + 1, iy, seed);
  const double c = lattice(ix, iy + 1, seed), d = lattice(ix + 1, iy + 1, seed);
  return (a + (b - a) * su) * (1 - sv) + (c + (d - c) * su) * sv;
}

/// Grain height at pixel (x, y).
float grainAt(int x, int y, double s, std::uint32_t seed) {
  const double g = 0.5 * valueNoise(x / s, y / s, seed) +
                   0.3 * valueNoise(x / (0.5 * s), y / (0.5 * s), seed + 1) +
                   0.2 * valueNoise(x / 1.5, y / 1.5, seed + 2);
  return static_cast<float>(std::clamp(g, 0.0, 1.0));
}

/// Grain of a width x height picture at the pixels where covered(k) holds.
template <class Covered>
std::vector<float> grainWhere(int width, int height, const PaperGrainOptions& o, Covered covered) {
  std::vector<float> out(static_cast<size_t>(std::max(0, width)) * std::max(0, height));
  const double s = std::max(o.scale, 0.5);
  parallelChunks(
      std::max(0, height), o.threads,
      [&](long long y0, long long y1, int) {
        for (int y = static_cast<int>(y0); y < y1; ++y)
          for (int x = 0; x < width; ++x) {
            const size_t k = static_cast<size_t>(y) * width + x;
            if (covered(k)) out[k] = grainAt(x, y, s, o.seed);
          }
      },
      16);
  return out;
}

}  // namespace

std::vector<float> paperGrain(int width, int height, const PaperGrainOptions& o) {
  return grainWhere(width, height, o, [](size_t) { return true; });
}

std::vector<float> paperGrain(const GBuffer& g, const PaperGrainOptions& o) {
  return grainWhere(g.width, g.height, o, [&](size_t k) { return g.face[k] >= 0; });
}

}  // namespace vfd
