#include "vfd/studio/mesh_view.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

#include <Eigen/Geometry>

#include "vfd/core/utilities/errors.hpp"
#include "vfd/render/rasterizer.hpp"

namespace vfd::studio {

std::optional<SurfaceHit> pickSurface(const Mesh& mesh, const Ray& ray) {
  // Möller–Trumbore, two-sided; the nearest hit in front of the origin.
  std::optional<SurfaceHit> best;
  double nearest = std::numeric_limits<double>::infinity();
  const Vec3& d = ray.direction;
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const auto& face = mesh.face(f);
    const Vec3& a = mesh.position(face[0]);
    const Vec3 e1 = mesh.position(face[1]) - a, e2 = mesh.position(face[2]) - a;
    const Vec3 p = d.cross(e2);
    const double det = e1.dot(p);
    if (std::abs(det) < 1e-300) continue;
    const double inv = 1.0 / det;
    const Vec3 s = ray.origin - a;
    const double u = s.dot(p) * inv;
    if (u < 0.0 || u > 1.0) continue;
    const Vec3 q = s.cross(e1);
    const double v = d.dot(q) * inv;
    if (v < 0.0 || u + v > 1.0) continue;
    const double t = e2.dot(q) * inv;
    if (t <= 0.0 || t >= nearest) continue;
    nearest = t;
    best = SurfaceHit{SurfacePoint{f, Vec3(1.0 - u - v, u, v)}, t};
  }
  return best;
}

MeshView::MeshView(const OrbitView& view, std::shared_ptr<const Mesh> mesh)
    : view_(&view), mesh_(std::move(mesh)) {}

std::optional<Vec2> MeshView::pixelOf(const Vec3& p) const {
  if (view_->camera().depth(p) <= 0.0) return std::nullopt;
  return view_->project(p);
}

bool MeshView::visible(const Vec3& p) const {
  const auto pixel = pixelOf(p);
  if (!pixel) return false;
  const Ray ray = view_->ray(*pixel);
  const auto h = pickSurface(*mesh_, ray);
  // Seen when the first surface along its ray is the point's own (within
  // 1% of its distance, as the GPU overlays' depth test).
  const double distance = (p - ray.origin).norm();
  return !h || h->distance >= distance * (1.0 - 0.01);
}

std::optional<SurfaceHit> MeshView::hit(const Vec2& pixel) const {
  return pickSurface(*mesh_, view_->ray(pixel));
}

std::optional<Vec3> MeshView::pick(const Vec2& pixel) const {
  const auto h = hit(pixel);
  if (!h) return std::nullopt;
  return h->point.position(*mesh_);
}

Vec3 MeshView::rightAt(const Vec3&) const {
  return view_->camera().right;
}

double MeshView::unitsPerPixel(const Vec3& p) const {
  const Camera c = view_->camera();
  return std::max(c.depth(p), 1e-12) / c.focal;
}

RegionSpec MeshView::lassoRegion(const std::vector<Vec2>& pixels) const {
  if (pixels.size() < 3) throw EditError("the lasso encloses no area");
  const Camera camera = view_->camera();
  const GBuffer g = rasterize(*mesh_, camera, 0);
  // The lasso in the view's pixels; its bounding box bounds the scan.
  std::vector<Vec2> polygon;
  double x0 = 1e30, y0 = 1e30, x1 = -1e30, y1 = -1e30;
  for (const Vec2& p : pixels) {
    polygon.push_back(p - view_->origin());
    x0 = std::min(x0, polygon.back().x());
    y0 = std::min(y0, polygon.back().y());
    x1 = std::max(x1, polygon.back().x());
    y1 = std::max(y1, polygon.back().y());
  }
  std::vector<char> chosen(static_cast<std::size_t>(mesh_->numFaces()), 0);
  const int ya = std::max(0, static_cast<int>(std::floor(y0))),
            yb = std::min(g.height - 1, static_cast<int>(std::ceil(y1)));
  const int xa = std::max(0, static_cast<int>(std::floor(x0))),
            xb = std::min(g.width - 1, static_cast<int>(std::ceil(x1)));
  for (int y = ya; y <= yb; ++y)
    for (int x = xa; x <= xb; ++x) {
      const int f = g.face[static_cast<std::size_t>(y) * g.width + x];
      if (f < 0 || chosen[static_cast<std::size_t>(f)]) continue;
      // Even-odd rule at the pixel's centre.
      const Vec2 c(x + 0.5, y + 0.5);
      bool inside = false;
      for (std::size_t i = 0, j = polygon.size() - 1; i < polygon.size(); j = i++) {
        const Vec2 &a = polygon[i], &b = polygon[j];
        if ((a.y() > c.y()) != (b.y() > c.y()) &&
            c.x() < (b.x() - a.x()) * (c.y() - a.y()) / (b.y() - a.y()) + a.x())
          inside = !inside;
      }
      if (inside) chosen[static_cast<std::size_t>(f)] = 1;
    }
  RegionSpec r;
  r.kind = RegionSpec::Kind::Faces;
  for (int f = 0; f < mesh_->numFaces(); ++f)
    if (chosen[static_cast<std::size_t>(f)]) r.faces.push_back(f);
  if (r.faces.empty()) throw EditError("the lasso holds no part of the surface");
  return r;
}

}  // namespace vfd::studio
