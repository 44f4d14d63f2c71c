#pragma once
// Deterministic 32-bit integer hash (lowbias32) for the pictures' noise
// textures: the same seed gives the same pixels on every machine.
#include <cstdint>

namespace vfd::render_detail {

inline std::uint32_t noiseHash(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

}  // namespace vfd::render_detail
