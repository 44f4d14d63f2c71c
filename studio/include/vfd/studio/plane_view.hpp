#pragma once
// The camera of a plane or photo domain: document coordinates (pixels, x
// right, y down) to window pixels (x right, y down) by a uniform scale and an
// offset. The GL projection of the domain is derived from it, so the flow,
// the overlays and picking agree by construction.
#include "vfd/core/utilities/types.hpp"
#include "vfd/studio/tool_view.hpp"

namespace vfd::studio {

class PlaneView : public ToolView {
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

  // ToolView: every point of the plane is seen; a pick is the unprojection.
  std::optional<Vec2> pixelOf(const Vec3& p) const override { return project(Vec2(p.head<2>())); }
  bool visible(const Vec3&) const override { return true; }
  std::optional<Vec3> pick(const Vec2& pixel) const override;
  Vec3 rightAt(const Vec3&) const override { return Vec3::UnitX(); }
  double unitsPerPixel(const Vec3&) const override { return 1.0 / scale_; }
  /// The lasso unprojected and simplified to within half a pixel (at most
  /// the corners of a straight-sided lasso remain): a Polygon region.
  RegionSpec lassoRegion(const std::vector<Vec2>& pixels) const override;

 private:
  double scale_ = 1.0;
  Vec2 offset_ = Vec2::Zero();
};

}  // namespace vfd::studio
