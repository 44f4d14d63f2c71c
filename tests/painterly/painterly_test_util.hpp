#pragma once
// Synthetic photos and analytic fields for the painterly tests.
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "vfd/core/field/field_grid.hpp"
#include "vfd/images/image.hpp"
#include "vfd/painterly/paint.hpp"

namespace vfd::test {

/// A photo of smooth colour blobs: `blobs` Gaussians (sigma ~ W/8) of random
/// colours over a mid-grey ground. Deterministic (raw mt19937 outputs).
inline Image blobsPhoto(int w, int h, int blobs = 12, std::uint32_t seed = 7, int channels = 3) {
  std::mt19937 gen(seed);
  const auto u = [&] { return static_cast<double>(gen()) / 4294967296.0; };
  struct Blob {
    double x, y, s, c[3];
  };
  std::vector<Blob> bs;
  for (int i = 0; i < blobs; ++i)
    bs.push_back({u() * w, u() * h, (0.08 + 0.08 * u()) * std::max(w, h), {u(), u(), u()}});
  Image img(w, h, channels);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      double c[3] = {0.5, 0.5, 0.5}, wsum = 1.0;
      for (const Blob& b : bs) {
        const double dx = x + 0.5 - b.x, dy = y + 0.5 - b.y;
        const double g = 4.0 * std::exp(-(dx * dx + dy * dy) / (2 * b.s * b.s));
        for (int k = 0; k < 3; ++k) c[k] += g * b.c[k];
        wsum += g;
      }
      for (int k = 0; k < std::min(channels, 3); ++k)
        img.at(x, y, k) = static_cast<float>(c[k] / wsum);
      if (channels == 4) img.at(x, y, 3) = static_cast<float>(x) / w;
    }
  return img;
}

/// A picture of known structure for the reference tests, 8-bit valued
/// (samples k/255, as the author's program reads them): a flat background
/// B = (40, 90, 160); a disc of colour D = (250, 220, 40) where the pixel
/// centre lies within r of (cx, cy); and a ramp above row rampY right of
/// column rampX: B + (x - rampX) * (4, -2, 2).
inline constexpr int kDiscBackground[3] = {40, 90, 160};
inline constexpr int kDiscColour[3] = {250, 220, 40};
inline Image discAndGradient(int w, int h, double cx, double cy, double r, int rampX, int rampY) {
  Image img(w, h, 3);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) {
      int c[3] = {kDiscBackground[0], kDiscBackground[1], kDiscBackground[2]};
      const double dx = x + 0.5 - cx, dy = y + 0.5 - cy;
      if (dx * dx + dy * dy <= r * r) {
        for (int k = 0; k < 3; ++k) c[k] = kDiscColour[k];
      } else if (x >= rampX && y < rampY) {
        const int t = x - rampX, step[3] = {4, -2, 2};
        for (int k = 0; k < 3; ++k) c[k] = std::clamp(kDiscBackground[k] + t * step[k], 0, 255);
      }
      for (int k = 0; k < 3; ++k) img.at(x, y, k) = static_cast<float>(c[k] / 255.0);
    }
  return img;
}

/// The field of one regular element: the same vector everywhere.
inline FieldGrid uniformField(int w, int h, double angle) {
  FieldGrid f(w, h);
  for (auto& v : f.data)
    v = Eigen::Vector2f(static_cast<float>(std::cos(angle)), static_cast<float>(std::sin(angle)));
  return f;
}

/// A center at (cx, cy): v = (-(y - cy), x - cx) in pixel coordinates.
inline FieldGrid centerField(int w, int h, double cx, double cy) {
  FieldGrid f(w, h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x)
      f.at(x, y) =
          Eigen::Vector2f(static_cast<float>(-(y + 0.5 - cy)), static_cast<float>(x + 0.5 - cx));
  return f;
}

/// A guide that turns strokes along the photo's gradient (Hertzmann's rule).
inline painterly::StrokeGuide gradientGuide() {
  painterly::StrokeGuide g;
  g.direction = painterly::Direction::Gradient;
  return g;
}

inline painterly::StrokeGuide fieldGuide(FieldGrid f) {
  painterly::StrokeGuide g;
  g.direction = painterly::Direction::Field;
  g.field = std::move(f);
  return g;
}

}  // namespace vfd::test
