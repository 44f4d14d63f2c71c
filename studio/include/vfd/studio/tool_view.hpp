#pragma once
// What the mouse tools need of a view, whatever the domain: where a document
// point is on the screen (and whether the view shows it there), and which
// document point is under a window pixel. PlaneView (plane and photo
// domains) and MeshView (a mesh seen through an OrbitView) implement it, so
// every tool works the same way on both.
#include <optional>
#include <vector>

#include "vfd/core/editing/region.hpp"
#include "vfd/core/utilities/types.hpp"

namespace vfd::studio {

class ToolView {
 public:
  virtual ~ToolView() = default;
  /// Window pixel of a document point; nullopt when it is behind the eye.
  virtual std::optional<Vec2> pixelOf(const Vec3& p) const = 0;
  /// Whether the point is seen at its pixel (not hidden by the surface).
  virtual bool visible(const Vec3& p) const = 0;
  /// The document point under a window pixel: on a plane the unprojection
  /// (also off the domain, which the document then refuses), on a mesh the
  /// nearest surface point the pixel's ray hits; nullopt when it hits none.
  virtual std::optional<Vec3> pick(const Vec2& pixel) const = 0;
  /// A unit document direction that points right on the screen at `p` (the
  /// vector of a regular element placed by a click).
  virtual Vec3 rightAt(const Vec3& p) const = 0;
  /// Document units per window pixel near `p`.
  virtual double unitsPerPixel(const Vec3& p) const = 0;
  /// The region a closed lasso of window pixels selects. Throws EditError
  /// when it holds nothing of the domain.
  virtual RegionSpec lassoRegion(const std::vector<Vec2>& pixels) const = 0;
};

}  // namespace vfd::studio
