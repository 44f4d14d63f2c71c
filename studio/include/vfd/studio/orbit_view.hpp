#pragma once
// The camera of a mesh domain: an eye orbiting a target at a distance, the
// convention of render's CameraOptions (azimuth about +y from +z towards +x,
// elevation above the xz-plane, vertical field of view 0.6 rad), resolved
// into render's Camera for the view's rectangle. The GPU view, the overlays
// and picking all use camera(), so they agree with each other and with the
// CPU rasteriser by construction.
#include "vfd/core/mesh/mesh.hpp"
#include "vfd/core/utilities/types.hpp"
#include "vfd/render/rasterizer.hpp"

namespace vfd::studio {

/// A ray from the eye through a window pixel (unit direction).
struct Ray {
  Vec3 origin = Vec3::Zero();
  Vec3 direction = -Vec3::UnitZ();
};

class OrbitView {
 public:
  /// Places the view in the window rectangle at `origin` of `size` pixels.
  void setViewport(const Vec2& origin, const Vec2& size);
  /// Looks at the centre of the mesh's bounding box from the direction and
  /// distance of `options` (distance 0: the one that fits its bounding
  /// sphere), so camera() equals makeCamera(mesh, viewport size, options).
  /// Throws InvalidInputError for options makeCamera refuses.
  void fit(const Mesh& mesh, const CameraOptions& options = {});
  /// The camera of the viewport (its width and height are the viewport's).
  Camera camera() const;
  /// Window pixel of a world point (in front of the eye), and the ray
  /// through a window pixel.
  Vec2 project(const Vec3& p) const;
  Ray ray(const Vec2& pixel) const;
  /// Turns the eye about the target by a mouse delta in pixels (right:
  /// the eye moves left around the target; down: it rises).
  void orbit(const Vec2& pixels);
  /// Moves the target (and the eye) so the point at the target's depth
  /// follows the cursor by `pixels`.
  void pan(const Vec2& pixels);
  /// Moves the eye towards (factor > 1) or away from the point at the
  /// target's depth under `pixel`, which stays under it.
  void zoom(double factor, const Vec2& pixel);

  double azimuth() const { return azimuth_; }
  double elevation() const { return elevation_; }
  double distance() const { return distance_; }
  const Vec3& target() const { return target_; }
  const Vec2& origin() const { return origin_; }
  const Vec2& size() const { return size_; }

 private:
  Vec3 target_ = Vec3::Zero();
  double azimuth_ = 0.5, elevation_ = 0.35, distance_ = 1.0, fov_y_ = 0.6;
  double radius_ = 1.0;  // of the fitted mesh: bounds the distance
  Vec2 origin_ = Vec2::Zero(), size_ = Vec2(1, 1);
};

}  // namespace vfd::studio
