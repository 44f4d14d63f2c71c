#include "vfd/studio/plane_view.hpp"

#include <algorithm>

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

}  // namespace vfd::studio
