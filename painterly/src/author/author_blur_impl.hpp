#pragma once
// Internal: the template body of authorBlur (see author_blur.hpp).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <type_traits>
#include <vector>

namespace vfd::painterly::detail {

namespace blur_detail {

// The row loops (author_blur.cpp): a[j] = s[j] * w, a[j] += s[j] * w, and the
// sums as 8-bit values (floor, at most 255) for j in [0, n). Built for AVX2
// too, chosen at load time: the same operations in the same order per sample
// (no fused multiply-add), so the same bits, on twice the lanes of SSE2.
void mulRow(double* a, const float* s, double w, int n);
void addRow(double* a, const float* s, double w, int n);
void mulRow(double* a, const std::uint8_t* s, double w, int n);
void addRow(double* a, const std::uint8_t* s, double w, int n);
void finishRow(const double* acc, std::uint8_t* out, int n);
void finishRow(const double* acc, float* out, int n);

}  // namespace blur_detail

template <class T, class ParallelFor>
void authorBlur(const float* in, T* out, std::uint8_t* tmp, int width, int height, double sigma,
                ParallelFor&& parallelFor) {
  const AuthorKernel k = authorKernel(sigma);
  const size_t n = static_cast<size_t>(width) * height * 3;
  if (k.taps.empty()) {
    if constexpr (std::is_same_v<T, float>) {
      std::memcpy(out, in, n * sizeof(float));
    } else {
      const size_t row = static_cast<size_t>(width) * 3;
      parallelFor(height, [&](int y) {
        const float* s = in + static_cast<size_t>(y) * row;
        T* d = out + static_cast<size_t>(y) * row;
        for (size_t j = 0; j < row; ++j) d[j] = static_cast<T>(s[j]);  // integral 0..255
      });
    }
    return;
  }
  const int taps = static_cast<int>(k.taps.size()), c = k.center;
  const int row = 3 * width;
  // Along rows: tap i reads column x + i - c, skipped outside the row. A
  // sample's sum starts at its first tap inside the row (0 + x is x).
  parallelFor(height, [&](int y) {
    thread_local std::vector<double> acc;
    acc.resize(row);
    double* a = acc.data();
    const float* src = in + static_cast<size_t>(y) * row;
    // Tap i covers columns [max(0, c - i), min(width, width + c - i)).
    const auto first = [&](int x) { return std::max(0, c - x); };  // first tap of column x
    for (int x = 0; x < width; ++x)
      if (x < c || x + (taps - 1 - c) >= width) {  // a border column: explicit
        double s0 = 0, s1 = 0, s2 = 0;
        for (int i = first(x); i < taps && x + i - c < width; ++i) {
          const float* p = src + 3 * (x + i - c);
          const double w = k.taps[i];
          s0 += p[0] * w, s1 += p[1] * w, s2 += p[2] * w;
        }
        a[3 * x] = s0, a[3 * x + 1] = s1, a[3 * x + 2] = s2;
      }
    // Interior columns [c, width - (taps - 1 - c)): every tap inside.
    const int xa = std::min(width, c), xb = std::max(xa, width - (taps - 1 - c));
    const int ja = 3 * xa, jb = 3 * xb;
    blur_detail::mulRow(a + ja, src - 3 * c + ja, k.taps[0], jb - ja);
    for (int i = 1; i < taps; ++i)
      blur_detail::addRow(a + ja, src + 3 * (i - c) + ja, k.taps[i], jb - ja);
    blur_detail::finishRow(a, tmp + static_cast<size_t>(y) * row, row);
  });
  // Along columns: tap i reads row y + i - c, skipped outside the image.
  parallelFor(height, [&](int y) {
    thread_local std::vector<double> acc;
    acc.resize(row);
    double* a = acc.data();
    bool started = false;
    for (int i = 0; i < taps; ++i) {
      const int yi = y + i - c;
      if (yi < 0 || yi >= height) continue;
      const double w = k.taps[i];
      const std::uint8_t* si = tmp + static_cast<size_t>(yi) * row;
      if (!started) {
        blur_detail::mulRow(a, si, w, row);
        started = true;
      } else {
        blur_detail::addRow(a, si, w, row);
      }
    }
    blur_detail::finishRow(a, out + static_cast<size_t>(y) * row, row);
  });
}

}  // namespace vfd::painterly::detail
