#pragma once
// Internal: the stroke rasteriser. A stroke is a polyline (the sampled
// B-spline) of segments with one radius; its coverage at a pixel centre p is
// clamp(R + 0.5 - dist(p, polyline), 0, 1), i.e. the union of round brushes
// with a one-pixel antialiased rim, so overlapping parts of one stroke are
// painted once. Rows are filled span by span: pixels well inside a segment's
// capsule are set without a distance evaluation, only the rim is measured.
// Painting is done per block of pixels so that blocks can run in parallel; a
// pixel's result never depends on how the canvas is split into blocks.
#include <array>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

namespace vfd::painterly::detail {

struct Segment {
  float ax, ay, bx, by;
};

/// A stroke ready to paint: segments [seg_begin, seg_end) of a shared array.
struct RasterStroke {
  float radius = 1;
  std::array<float, 3> color{};  // 0-255
  int seg_begin = 0, seg_end = 0;
  int row_begin = 0, row_end = 0;  // rows it may touch, [row_begin, row_end)
  int col_begin = 0, col_end = 0;  // columns it may touch, [col_begin, col_end)
};

/// Bits of the per-pixel coverage flags.
/// kTouched: some stroke covered the pixel partly or fully; kCovered: a stroke
/// covered it fully, or strokes left no more than 1/4096 of what was under them.
inline constexpr std::uint8_t kTouched = 1, kCovered = 2;

/// Appends the cubic uniform B-spline through control points P[0..n) (end
/// points interpolated through mirrored phantom points) as segments.
void appendSpline(const Eigen::Vector2f* P, int n, std::vector<Segment>& out);

/// Pixels a stroke can touch: rows [row_begin, row_end), columns [col_begin, col_end).
struct PixelBox {
  int row_begin = 0, row_end = 0, col_begin = 0, col_end = 0;
};

/// The pixels the stroke can touch, clipped to the width x height canvas
/// (empty ranges when it touches none).
PixelBox strokeBox(const RasterStroke& s, const Segment* segs, int width, int height);

/// Read access to an interleaved RGB image on the 0-255 scale: floats, or
/// bytes where every value is an 8-bit integer (a quarter of the memory).
struct RgbPixels {
  const float* floats = nullptr;
  const std::uint8_t* bytes = nullptr;
  /// The three samples of pixel i.
  void load(size_t i, float out[3]) const {
    if (bytes) {
      for (int k = 0; k < 3; ++k) out[k] = bytes[3 * i + k];
    } else {
      for (int k = 0; k < 3; ++k) out[k] = floats[3 * i + k];
    }
  }
};

/// The canvas being painted: RGB on the 0-255 scale and flags. The colour is
/// `rgb` (floats) or, with the author's 8-bit colour, `rgb8` (bytes; rgb is
/// null then): the sequence and z-buffer compositors write either, the
/// front-to-back BlockCompositor floats only.
struct CanvasView {
  float* rgb = nullptr;
  std::uint8_t* flags = nullptr;
  int width = 0, height = 0;
  /// The paint's height field (one value per pixel), or null without texture.
  float* relief = nullptr;
  std::uint8_t* rgb8 = nullptr;
};

struct StrokeHeight;

/// Paints the strokes of one layer onto a block (rectangle) of the canvas.
/// Strokes are added front to back (the last painted first): per pixel it
/// keeps the colour gathered so far and the transmittance T of the strokes
/// above, so
///   result = sum_i T_i a_i c_i + T * canvas,  a_i = alpha * coverage_i,
/// which is exactly painting them back to front with "over". Where T falls to
/// 1/4096 or below (at once for alpha = 1) the pixel is final and strokes
/// underneath are skipped: whole strokes and segments where the 16x16 tiles
/// they touch are final, whole rows of a segment where its span is final (a
/// bit per pixel), single pixels otherwise, and everything once the block is
/// final. That keeps Hertzmann's heavy overdraw on the coarse layers (every
/// pixel ~30 times) cheap; blocks small enough for the core's cache keep the
/// rest cheap. The result of a pixel does not depend on the block split. Not
/// thread-safe; use one per block (its buffers are per thread).
class BlockCompositor {
 public:
  /// `box`: the block's rows and columns (non-empty, inside the canvas).
  BlockCompositor(const CanvasView& canvas, const PixelBox& box, float alpha);
  /// Adds the stroke below all strokes added so far; with a height field in
  /// the canvas view, `height` gives the height it deposits.
  void addBelow(const RasterStroke& s, const Segment* segs, const StrokeHeight* height = nullptr);
  /// Composites the gathered strokes over the canvas block and marks flags.
  void finish();
  /// True when every pixel of the block is final: strokes added from now on
  /// change nothing.
  bool done() const;

 private:
  bool tilesFinal(int xa, int xb, int ya, int yb) const;
  CanvasView canvas_;
  int y0_, y1_, x0_, x1_, cols_;
  float alpha_;
  int tiles_x_;
};

}  // namespace vfd::painterly::detail
