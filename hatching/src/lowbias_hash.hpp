#pragma once
// Deterministic 32-bit integer hash (lowbias32) for the noise phases and the
// paper grain: the same seed gives the same picture on every machine.
#include <cstdint>

namespace vfd::hatching_detail {

inline std::uint32_t lowbiasHash(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

}  // namespace vfd::hatching_detail
