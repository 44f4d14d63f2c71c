#include "exemplar_pyramid.hpp"

#include <algorithm>

namespace vfd::texsynth::detail {

namespace {

std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

}  // namespace

Level downsample(const Level& in) {
  Level out;
  out.w = std::max(1, in.w / 2);
  out.h = std::max(1, in.h / 2);
  out.c = in.c;
  out.px.assign(static_cast<size_t>(out.w) * out.h * out.c, 0.f);
  const auto tap = [&](int x, int y, int k) {
    x = std::clamp(x, 0, in.w - 1);
    y = std::clamp(y, 0, in.h - 1);
    return in.at(x, y)[k];
  };
  static const float wts[4] = {0.125f, 0.375f, 0.375f, 0.125f};
  for (int y = 0; y < out.h; ++y)
    for (int x = 0; x < out.w; ++x)
      for (int k = 0; k < out.c; ++k) {
        float s = 0;
        for (int j = 0; j < 4; ++j)
          for (int i = 0; i < 4; ++i) s += wts[i] * wts[j] * tap(2 * x - 1 + i, 2 * y - 1 + j, k);
        out.px[(static_cast<size_t>(y) * out.w + x) * out.c + k] = s;
      }
  return out;
}

std::uint64_t hashOf(std::uint64_t seed, int level, int pass, long long item, int draw) {
  std::uint64_t h = mix(seed);
  h = mix(h ^ static_cast<std::uint64_t>(level));
  h = mix(h ^ static_cast<std::uint64_t>(pass));
  h = mix(h ^ static_cast<std::uint64_t>(item));
  return mix(h ^ static_cast<std::uint64_t>(draw));
}

}  // namespace vfd::texsynth::detail
