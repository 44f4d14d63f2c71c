#pragma once
// Internal: the exemplar's Gaussian pyramid and the counter-based random
// numbers shared by the planar and the surface synthesis.
#include <cstddef>
#include <cstdint>
#include <vector>

namespace vfd::texsynth::detail {

/// One level of the exemplar pyramid: w x h pixels of c float channels.
struct Level {
  int w = 0, h = 0, c = 0;
  std::vector<float> px;  // w * h * c
  const float* at(int x, int y) const { return &px[(static_cast<std::size_t>(y) * w + x) * c]; }
};

/// [1 3 3 1]/8 separable blur (edges clamped) then every other pixel: the next
/// Gaussian level.
Level downsample(const Level& in);

/// Deterministic random number for (seed, level, pass, item, draw): the same
/// draws for any thread count or visiting order.
std::uint64_t hashOf(std::uint64_t seed, int level, int pass, long long item, int draw);

}  // namespace vfd::texsynth::detail
