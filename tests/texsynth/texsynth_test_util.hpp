#pragma once
// Shared helpers of the texsynth tests: fields and the structure-tensor
// orientation of a synthesised image.
#include <cmath>
#include <numbers>
#include <vector>

#include "vfd/core/field/field_grid.hpp"
#include "vfd/images/image.hpp"

namespace vfd::test {

/// A uniform field at `degrees` (x right, y down) on w x h pixels.
inline FieldGrid uniformField(int w, int h, double degrees) {
  FieldGrid f(w, h);
  const double a = degrees * std::numbers::pi / 180;
  for (auto& v : f.data)
    v = Eigen::Vector2f(static_cast<float>(std::cos(a)), static_cast<float>(std::sin(a)));
  return f;
}

/// A counter-clockwise center at (cx, cy) (tangent field).
inline FieldGrid centerField(int w, int h, double cx, double cy) {
  FieldGrid f(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      f.at(x, y) =
          Eigen::Vector2f(static_cast<float>(-(y + 0.5 - cy)), static_cast<float>(x + 0.5 - cx));
  return f;
}

/// Structure tensor (sum of outer products of central-difference gradients of
/// channel 0) over the pixels (x, y) with pred(x, y); returns the direction of
/// the stripes (perpendicular to the dominant gradient) in radians, mod pi.
template <class Pred>
double stripeAngle(const Image& img, Pred pred) {
  double jxx = 0, jxy = 0, jyy = 0;
  for (int y = 1; y + 1 < img.height; ++y)
    for (int x = 1; x + 1 < img.width; ++x) {
      if (!pred(x, y)) continue;
      const double gx = 0.5 * (img.at(x + 1, y, 0) - img.at(x - 1, y, 0));
      const double gy = 0.5 * (img.at(x, y + 1, 0) - img.at(x, y - 1, 0));
      jxx += gx * gx;
      jxy += gx * gy;
      jyy += gy * gy;
    }
  return 0.5 * std::atan2(2 * jxy, jxx - jyy) + std::numbers::pi / 2;
}

/// |a - b| between two orientations (mod pi), in degrees, in [0, 90].
inline double orientationErrorDegrees(double a, double b) {
  double d = std::fmod(std::abs(a - b), std::numbers::pi);
  if (d > std::numbers::pi / 2) d = std::numbers::pi - d;
  return d * 180 / std::numbers::pi;
}

/// The period (pixels) of horizontal stripes (channel 0 varying along y) in
/// the columns [x0, x1) and rows [y0, y1): the first local maximum, after the
/// first negative value, of the mean over columns of the normalised
/// autocorrelation along y, refined by a parabola through its neighbours.
/// 0 when there is none.
inline double stripePeriod(const Image& img, int x0, int x1, int y0, int y1) {
  const int n = y1 - y0, max_lag = n / 2;
  std::vector<double> r(max_lag + 1, 0.0);
  for (int x = x0; x < x1; ++x) {
    std::vector<double> s(n);
    double mean = 0;
    for (int y = 0; y < n; ++y) mean += s[y] = img.at(x, y0 + y, 0);
    mean /= n;
    double var = 0;
    for (double& v : s) {
      v -= mean;
      var += v * v;
    }
    if (var <= 0) continue;
    for (int lag = 0; lag <= max_lag; ++lag) {
      double c = 0;
      for (int y = 0; y + lag < n; ++y) c += s[y] * s[y + lag];
      r[lag] += c / var * n / (n - lag);
    }
  }
  int lag = 1;
  while (lag < max_lag && r[lag] >= 0) ++lag;
  for (; lag < max_lag; ++lag)
    if (r[lag] > 0 && r[lag] >= r[lag - 1] && r[lag] >= r[lag + 1]) {
      const double den = r[lag - 1] - 2 * r[lag] + r[lag + 1];
      return lag + (den < 0 ? 0.5 * (r[lag - 1] - r[lag + 1]) / den : 0.0);
    }
  return 0;
}

}  // namespace vfd::test
