#include "author_blur.hpp"
#include "../cpu_clones.hpp"

#include <algorithm>
#include <cmath>

namespace vfd::painterly::detail {

namespace blur_detail {

VFD_CPU_CLONES void mulRow(double* a, const float* s, double w, int n) {
  for (int j = 0; j < n; ++j) a[j] = s[j] * w;
}
VFD_CPU_CLONES void addRow(double* a, const float* s, double w, int n) {
  for (int j = 0; j < n; ++j) a[j] += s[j] * w;
}
VFD_CPU_CLONES void mulRow(double* a, const std::uint8_t* s, double w, int n) {
  for (int j = 0; j < n; ++j) a[j] = s[j] * w;
}
VFD_CPU_CLONES void addRow(double* a, const std::uint8_t* s, double w, int n) {
  for (int j = 0; j < n; ++j) a[j] += s[j] * w;
}
// Sums are >= 0, so truncation is the floor.
VFD_CPU_CLONES void finishRow(const double* acc, std::uint8_t* out, int n) {
  for (int i = 0; i < n; ++i)
    out[i] = static_cast<std::uint8_t>(std::min(static_cast<int>(acc[i]), 255));
}
VFD_CPU_CLONES void finishRow(const double* acc, float* out, int n) {
  for (int i = 0; i < n; ++i) out[i] = static_cast<float>(std::min(static_cast<int>(acc[i]), 255));
}

}  // namespace blur_detail

AuthorKernel authorKernel(double sigma) {
  AuthorKernel k;
  if (!(sigma > 0)) return k;  // f_sigma = 0: the photo itself, as there
  const double s = sigma / 6;
  const int length = std::max(3, static_cast<int>(s * 8));
  k.center = length / 2;
  const double pi = 3.14159265358979323846;
  const double denominator = 2 * pi * s * s;
  k.taps.resize(length);
  for (int x = 0; x < length; ++x) {
    const int d = x - k.center;
    k.taps[x] = std::exp(-d * d / denominator);
  }
  double sum = 0;
  for (double w : k.taps) sum += w;
  for (double& w : k.taps) w /= sum;
  if (length == 3 && k.taps[0] < 0.01) k.taps.clear();
  return k;
}

}  // namespace vfd::painterly::detail
