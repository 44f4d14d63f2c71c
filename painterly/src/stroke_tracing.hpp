#pragma once
// Internal: where a stroke goes. The direction at a point (designed field,
// gradient normal, or their blend; the gradient after the paper's or the
// author's definition) and the two ways of tracing a stroke from its start
// pixel: the paper's (continuous coordinates, pixel centres at +0.5) and the
// author's (his integer pixel coordinates, doubles, his order of tests).
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "raster.hpp"
#include "vfd/core/field/field_grid.hpp"
#include "vfd/core/utilities/large_array.hpp"
#include "vfd/painterly/paint.hpp"

namespace vfd::painterly::detail {

/// The author's gradient: Sobel of the integer luminance (30r + 59g + 11b)/100
/// of the reference, zero outside the image.
class AuthorGradient {
 public:
  /// `ref`: the reference (samples truncated to integers). Sizes the
  /// luminance; then fill(ref, y0, y1) computes rows [y0, y1) (in parallel).
  void resize(int width, int height);
  void fill(const RgbPixels& ref, int y0, int y1);
  /// The Sobel sums at pixel (x, y) (integers).
  Eigen::Vector2d at(int x, int y) const;

 private:
  LargeArray<std::int16_t> lum_;  // not zero-filled: fill() writes every row
  int width_ = 0, height_ = 0;
};

/// Stroke direction at a point, or false where it vanishes.
class DirectionSampler {
 public:
  /// `gradient`: the paper's gradient (Gradient and Blend with the paper's
  /// rule); `author`: the author's (with his rule), R the brush radius;
  /// `field_max2` the largest squared norm of guide.field's vectors (the
  /// field vanishes below 1e-12 of it; unused for Direction::Gradient),
  /// found once per painting by fieldMaxSquaredNorm.
  DirectionSampler(const StrokeGuide& guide, const FieldGrid* gradient,
                   const AuthorGradient* author, double R, float field_max2);
  /// The largest squared norm of the vectors of field rows [y0, y1) (0 for
  /// none; NaN vectors are skipped, so maxima of row ranges combine in any
  /// order to the same value).
  static float fieldMaxSquaredNorm(const FieldGrid& field, int y0, int y1);

  /// Unit direction at continuous p (paper tracing).
  bool operator()(const Eigen::Vector2f& p, Eigen::Vector2f& d) const;
  /// Direction at the author's point (cx, cy) (author tracing): the author's
  /// gradient normal unnormalised, anything else a unit vector.
  bool authorPoint(double cx, double cy, Eigen::Vector2d& d) const;

 private:
  bool field(const Eigen::Vector2f& p, Eigen::Vector2f& d) const;
  bool normal(const Eigen::Vector2f& p, Eigen::Vector2f& d) const;
  bool authorNormal(int x, int y, Eigen::Vector2d& d) const;
  bool blend(const Eigen::Vector2f& p, bool hf, Eigen::Vector2f f, bool hg, Eigen::Vector2f g,
             Eigen::Vector2f& d) const;

  const StrokeGuide& guide_;
  const FieldGrid* gradient_;
  const AuthorGradient* author_;
  double radius_;
  float field_eps2_ = 0;
};

/// What tracing reads: the layer's reference and the canvas before the layer.
struct TraceInput {
  int width = 0, height = 0;
  float radius = 0;  // brush radius R
  const PaintStyle* style = nullptr;
  RgbPixels ref;     // the layer's reference
  RgbPixels canvas;  // before the layer
  const std::uint8_t* flags = nullptr;
  const DirectionSampler* dir = nullptr;
  bool author_filter = false;
  /// The squared author's error of every pixel, an integer on his 8-bit
  /// values (-1 on the bare canvas; authorErrors), or null to compute it where
  /// needed.
  const std::int32_t* error = nullptr;
};

/// The author's error of pixel i: the RGB distance (double) of the reference
/// to the canvas, sqrt(2^31 - 1) on the bare canvas.
double authorError(const TraceInput& in, size_t i);
/// The squared error of the pixels [begin, end) into error[begin, end) (-1 on
/// the bare canvas), for TraceInput::error. Needs integral samples.
void authorErrors(const TraceInput& in, size_t begin, size_t end, std::int32_t* error);
extern const double kAuthorBareError;  // sqrt(2^31 - 1)

/// The paper's tracing from pixel (x0, y0): control points R apart, appended
/// to `points`; `color` is the reference colour at the start; `memory` the
/// author filter's memory (used with in.author_filter).
void tracePaper(const TraceInput& in, int x0, int y0, const std::array<float, 3>& color,
                Eigen::Vector2f& memory, LargeArray<Eigen::Vector2f>& points);

/// The author's tracing from pixel (x0, y0), in his coordinates; `memory` is
/// his filter's memory (carried from stroke to stroke with in.author_filter).
void traceAuthor(const TraceInput& in, int x0, int y0, Eigen::Vector2d& memory,
                 std::vector<Eigen::Vector2d>& points);

}  // namespace vfd::painterly::detail
