#include "vfd/studio/plane_view.hpp"

#include <algorithm>

#include "vfd/core/analysis/polyline_simplification.hpp"
#include "vfd/core/utilities/errors.hpp"

namespace vfd::studio {

void PlaneView::fit(const Vec2& size, const Vec2& origin, const Vec2& viewport, double margin) {
  const double m = margin * std::min(viewport.x(), viewport.y());
  const Vec2 room = (viewport - Vec2(2 * m, 2 * m)).cwiseMax(Vec2(1, 1));
  scale_ = std::min(room.x() / size.x(), room.y() / size.y());
  offset_ = origin + 0.5 * (viewport - scale_ * size);
}

void PlaneView::zoom(double factor, const Vec2& pixel) {
  const Vec2 under = unproject(pixel);
  scale_ = std::clamp(scale_ * factor, 1e-4, 1e4);
  offset_ = pixel - scale_ * under;
}

std::optional<Vec3> PlaneView::pick(const Vec2& pixel) const {
  const Vec2 p = unproject(pixel);
  return Vec3(p.x(), p.y(), 0.0);
}

RegionSpec PlaneView::lassoRegion(const std::vector<Vec2>& pixels) const {
  std::vector<Vec3> closed;
  for (const Vec2& px : pixels) closed.push_back(*pick(px));
  if (!closed.empty()) closed.push_back(closed.front());
  std::vector<Vec3> simple = simplifyPolyline(closed, 0.5 / scale_);
  if (simple.size() >= 2 && simple.front() == simple.back()) simple.pop_back();
  if (simple.size() < 3) throw EditError("the lasso encloses no area");
  RegionSpec r;
  r.kind = RegionSpec::Kind::Polygon;
  r.polygon = std::move(simple);
  return r;
}

}  // namespace vfd::studio
