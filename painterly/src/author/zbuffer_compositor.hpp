#pragma once
// Internal: the author's z-buffer order with his stamped brush and 8-bit
// colour, composited front to back.
//
// There, strokes are painted in cell order and a stroke paints a pixel when
// its z is not above the smallest z painted there so far in the layer (a
// lower z lies on top; ties go to the later stroke); the squares of its stamps
// count even where its mask is 0. So a stroke s shows at pixel p iff no stroke
// over p earlier in cell order has a smaller z. Taking the strokes in
// increasing z (ties: later cell first), s is such a stroke iff its cell comes
// before that of every stroke taken so far over p: the pixel keeps the
// smallest cell seen, and each stroke that beats it is the next one down in
// his painting. The first of them whose mask is 1 there fixes the pixel
// (everything below it is painted over), so the pixel is final and strokes
// still to come are skipped, whole 16x16 tiles at once. The strokes found are
// then blended bottom to top with his arithmetic, which gives his bytes.
#include <cstdint>
#include <vector>

#include "../raster.hpp"
#include "../sequence_compositor.hpp"
#include "stamp_brush.hpp"

namespace vfd::painterly::detail {

/// Composites one block of the canvas. `strokes` are the layer's strokes in
/// cell order (their index is their rank in it); `byZ[0..count)` the indices of
/// those that may touch the block, in increasing z (ties: larger index first).
/// Flags: kTouched once a pixel is painted (a bare pixel takes the colour of
/// the first stroke over it, whatever the mask), kCovered where a mask of 1 or
/// a bare pixel was painted. A block is at most kKeyColumns
/// (stamp_key_lanes.hpp) wide.
/// How a ZBufferCompositor finds the pixels a stroke claims (the same pixels,
/// so the same bytes, either way).
struct ZBufferOptions {
  /// Brushes up to this radius take a pixel row's claim from its 2R stamp
  /// rows directly, and only for rows not final yet; wider ones from sliding
  /// extremes over all of the stroke's rows (van Herk / Gil-Werman), whose
  /// cost per row does not grow with the brush. At R = 8 and 4 the direct
  /// loops take fewer instructions (-2.5% of a painting) but more time: their
  /// row-by-row minima are chains of dependent loads (perf samples of add(),
  /// the still life at --threads 1: 2,243 / 2,180 with 8 against 1,805 /
  /// 1,788 with 2; the raccoon 2,343 / 2,315 against 2,307 / 2,307).
  int direct_radius = 2;
};

class ZBufferCompositor {
 public:
  ZBufferCompositor(const CanvasView& canvas, const PixelBox& box, const StampMask& mask,
                    const ZBufferOptions& options = {});
  /// Adds the next stroke in z order.
  void add(const SequenceStroke& s, std::int32_t rank);
  /// True when every pixel of the block is final.
  bool done() const;
  /// Blends the strokes found into the canvas block.
  void finish();

 private:
  struct Found;  // a stroke found at a pixel
  struct State;  // per thread, reused from block to block
  static State& threadState();
  bool tilesFinal(int xa, int xb, int ya, int yb) const;
  /// finish() on the canvas colour `rgb` (canvas_.rgb or canvas_.rgb8), with
  /// a height field or without.
  template <class P, bool kRelief>
  void finishPixels(P* rgb);
  CanvasView canvas_;
  const StampMask& mask_;
  State& z_;
  int y0_, y1_, x0_, x1_, cols_, tiles_x_, direct_radius_;
};

}  // namespace vfd::painterly::detail
