#include "vfd/studio/orbit_view.hpp"

#include <algorithm>
#include <cmath>

#include <Eigen/Geometry>

namespace vfd::studio {

void OrbitView::setViewport(const Vec2& origin, const Vec2& size) {
  origin_ = origin;
  size_ = size.cwiseMax(Vec2(1, 1));
}

void OrbitView::fit(const Mesh& mesh, const CameraOptions& options) {
  const Camera c = makeCamera(mesh, static_cast<int>(std::lround(size_.x())),
                              static_cast<int>(std::lround(size_.y())), options);
  azimuth_ = options.azimuth;
  elevation_ = options.elevation;
  fov_y_ = options.fov_y;
  target_ = 0.5 * (mesh.bboxMin() + mesh.bboxMax());
  distance_ = (c.eye - target_).norm();
  radius_ = 1e-12;
  for (const Vec3& p : mesh.positions()) radius_ = std::max(radius_, (p - target_).norm());
}

Camera OrbitView::camera() const {
  Camera c;
  c.width = static_cast<int>(std::lround(size_.x()));
  c.height = static_cast<int>(std::lround(size_.y()));
  const Vec3 dir(std::cos(elevation_) * std::sin(azimuth_), std::sin(elevation_),
                 std::cos(elevation_) * std::cos(azimuth_));
  c.eye = target_ + distance_ * dir;
  c.forward = -dir;
  c.right = c.forward.cross(Vec3::UnitY()).normalized();
  c.up = c.right.cross(c.forward);
  c.focal = 0.5 * c.height / std::tan(0.5 * fov_y_);
  return c;
}

Vec2 OrbitView::project(const Vec3& p) const {
  return origin_ + camera().project(p);
}

Ray OrbitView::ray(const Vec2& pixel) const {
  const Camera c = camera();
  const Vec2 q = pixel - origin_ - 0.5 * Vec2(c.width, c.height);
  Ray r;
  r.origin = c.eye;
  r.direction = (c.forward + (q.x() / c.focal) * c.right - (q.y() / c.focal) * c.up).normalized();
  return r;
}

void OrbitView::orbit(const Vec2& pixels) {
  azimuth_ = std::remainder(azimuth_ - 0.008 * pixels.x(), 2 * M_PI);
  elevation_ = std::clamp(elevation_ + 0.008 * pixels.y(), -1.5, 1.5);
}

void OrbitView::pan(const Vec2& pixels) {
  const Camera c = camera();
  const double units = distance_ / c.focal;  // world units per pixel at the target's depth
  target_ += units * (-pixels.x() * c.right + pixels.y() * c.up);
}

void OrbitView::zoom(double factor, const Vec2& pixel) {
  // The point P at the target's depth under the cursor is the centre of a
  // homothety of the eye and the target: it keeps its pixel.
  const Camera c = camera();
  const Ray r = ray(pixel);
  const Vec3 p = r.origin + r.direction * (distance_ / r.direction.dot(c.forward));
  const double next = std::clamp(distance_ / factor, 1e-3 * radius_, 50.0 * radius_);
  const double k = next / distance_;
  target_ = p + k * (target_ - p);
  distance_ = next;
}

}  // namespace vfd::studio
