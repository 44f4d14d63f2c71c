#pragma once
// Deterministic 32-bit integer hash (lowbias32) for seeded noise: the same seed
// gives the same pixels on every machine, whatever the thread count.
#include <cstdint>

namespace vfd {

inline std::uint32_t lowbiasHash(std::uint32_t x) {
  x ^= x >> 16;
  x *= 0x7feb352dU;
  x ^= x >> 15;
  x *= 0x846ca68bU;
  x ^= x >> 16;
  return x;
}

}  // namespace vfd
