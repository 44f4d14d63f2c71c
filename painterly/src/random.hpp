#pragma once
// Internal: a small counter-based random generator (SplitMix64) so that every
// stroke gets its own stream derived from (seed, layer, cell): the result does
// not depend on how the work is split over threads, and is the same on every
// standard library (std:: distributions are not).
#include <cstdint>

namespace vfd::painterly::detail {

inline std::uint64_t mix64(std::uint64_t z) {
  z = (z ^ (z >> 30)) * 0xBF58476D1CE4E5B9ull;
  z = (z ^ (z >> 27)) * 0x94D049BB133111EBull;
  return z ^ (z >> 31);
}

class Rng {
 public:
  explicit Rng(std::uint64_t seed) : state_(mix64(seed + 0x9E3779B97F4A7C15ull)) {}
  Rng(std::uint64_t seed, std::uint64_t a, std::uint64_t b)
      : Rng(mix64(mix64(seed ^ 0xD1B54A32D192ED03ull) + a) ^ mix64(b + 0x632BE59BD9B4E019ull)) {}
  std::uint64_t next() { return mix64(state_ += 0x9E3779B97F4A7C15ull); }
  /// Uniform in [0, 1).
  double uniform() { return static_cast<double>(next() >> 11) * 0x1.0p-53; }
  /// Uniform integer in [0, n).
  std::uint64_t below(std::uint64_t n) { return next() % n; }

 private:
  std::uint64_t state_;
};

}  // namespace vfd::painterly::detail
