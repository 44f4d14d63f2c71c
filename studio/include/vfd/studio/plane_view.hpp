#pragma once
// The camera of a plane or photo domain: document coordinates (pixels, x
// right, y down) to window pixels (x right, y down) by a uniform scale and an
// offset. The GL projection of the domain is derived from it, so the flow,
// the overlays and picking agree by construction.
#include "vfd/core/utilities/types.hpp"

namespace vfd::studio {

class PlaneView {
 public:
  /// Fits a domain of `size` into the `viewport` (window pixels, origin
  /// `origin`) with `margin` of the viewport's shorter side on each side.
  void fit(const Vec2& size, const Vec2& origin, const Vec2& viewport, double margin = 0.05);
  /// Window pixel of a document point, and back.
  Vec2 project(const Vec2& document) const { return offset_ + scale_ * document; }
  Vec2 unproject(const Vec2& pixel) const { return (pixel - offset_) / scale_; }
  /// Moves the view by a pixel delta.
  void pan(const Vec2& pixels) { offset_ += pixels; }
  /// Zooms by `factor` keeping the document point under `pixel` fixed.
  void zoom(double factor, const Vec2& pixel);
  /// Window pixels per document unit.
  double scale() const { return scale_; }
  const Vec2& offset() const { return offset_; }

 private:
  double scale_ = 1.0;
  Vec2 offset_ = Vec2::Zero();
};

}  // namespace vfd::studio
