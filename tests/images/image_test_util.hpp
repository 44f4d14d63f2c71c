#pragma once
// Helpers shared by the vfd_images tests.
#include <gtest/gtest.h>

#include <unistd.h>
#include <atomic>
#include <cstdint>
#include <filesystem>
#include <string>
#include <vector>

#include "vfd/images/image.hpp"

namespace vfd::test {

/// A fresh empty folder under the system temp folder, removed with its
/// contents on destruction.
class TempDir {
 public:
  TempDir() {
    static std::atomic<int> counter{0};
    path_ = std::filesystem::temp_directory_path() /
            ("vfd_images_test_" + std::to_string(::getpid()) + "_" + std::to_string(counter++));
    std::filesystem::remove_all(path_);
    std::filesystem::create_directories(path_);
  }
  ~TempDir() {
    std::error_code ec;
    std::filesystem::remove_all(path_, ec);
  }
  TempDir(const TempDir&) = delete;
  TempDir& operator=(const TempDir&) = delete;
  const std::filesystem::path& path() const { return path_; }
  std::filesystem::path operator/(const std::string& name) const { return path_ / name; }
  /// Names of the entries in the folder, sorted.
  std::vector<std::string> entries() const {
    std::vector<std::string> names;
    for (const auto& e : std::filesystem::directory_iterator(path_))
      names.push_back(e.path().filename().string());
    std::sort(names.begin(), names.end());
    return names;
  }

 private:
  std::filesystem::path path_;
};

/// Deterministic pseudo-random samples: xorshift, no <random> distribution
/// differences between standard libraries.
class Xorshift {
 public:
  explicit Xorshift(uint32_t seed) : s_(seed ? seed : 1u) {}
  uint32_t next() {
    s_ ^= s_ << 13;
    s_ ^= s_ >> 17;
    s_ ^= s_ << 5;
    return s_;
  }
  /// Uniform integer in [0, n).
  uint32_t below(uint32_t n) { return next() % n; }

 private:
  uint32_t s_;
};

/// An image whose samples are random multiples of 1/levels in [0, 1]: exactly
/// representable by an integer file with that many levels (255, 65535) or,
/// for levels <= 2048, by a half float.
inline Image quantisedNoise(int w, int h, int c, uint32_t levels, uint32_t seed, Encoding e) {
  Image img(w, h, c, e);
  Xorshift rng(seed);
  for (float& v : img.pixels)
    v = static_cast<float>(rng.below(levels + 1)) / static_cast<float>(levels);
  return img;
}

/// Largest absolute difference between two images of the same shape.
inline float maxAbsDiff(const Image& a, const Image& b) {
  float worst = 0.0f;
  for (size_t i = 0; i < a.pixels.size() && i < b.pixels.size(); ++i)
    worst = std::max(worst, std::abs(a.pixels[i] - b.pixels[i]));
  return worst;
}

}  // namespace vfd::test
