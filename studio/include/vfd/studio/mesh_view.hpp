#pragma once
// A mesh domain as the tools see it through an OrbitView: a pixel picks the
// nearest surface point its ray hits (Möller–Trumbore over the faces), a
// point is visible when nothing of the surface lies in front of it, and a
// lasso selects the faces seen inside it (render's rasteriser at the view's
// size, the same camera as the GPU view).
#include <memory>
#include <optional>

#include "vfd/core/mesh/mesh.hpp"
#include "vfd/studio/orbit_view.hpp"
#include "vfd/studio/tool_view.hpp"

namespace vfd::studio {

/// The first surface point along the ray (face and barycentric coordinates
/// in the face's corner order) and its distance along the ray; nullopt when
/// the ray misses the mesh.
struct SurfaceHit {
  SurfacePoint point;
  double distance = 0.0;
};
std::optional<SurfaceHit> pickSurface(const Mesh& mesh, const Ray& ray);

class MeshView : public ToolView {
 public:
  /// `view` is read at each call (the window orbits it between events).
  MeshView(const OrbitView& view, std::shared_ptr<const Mesh> mesh);

  std::optional<Vec2> pixelOf(const Vec3& p) const override;
  bool visible(const Vec3& p) const override;
  std::optional<Vec3> pick(const Vec2& pixel) const override;
  /// The camera's right axis.
  Vec3 rightAt(const Vec3& p) const override;
  double unitsPerPixel(const Vec3& p) const override;
  /// The faces with a visible pixel inside the lasso (even-odd rule): a
  /// Faces region.
  RegionSpec lassoRegion(const std::vector<Vec2>& pixels) const override;
  /// The surface point under a pixel, as a SurfacePoint.
  std::optional<SurfaceHit> hit(const Vec2& pixel) const;

 private:
  const OrbitView* view_;
  std::shared_ptr<const Mesh> mesh_;
};

}  // namespace vfd::studio
