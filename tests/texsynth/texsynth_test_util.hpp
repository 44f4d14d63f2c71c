#pragma once
// Shared helpers of the texsynth tests: fields and the structure-tensor
// orientation of a synthesised image.
#include <cmath>
#include <numbers>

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

}  // namespace vfd::test
