#include "vfd/render/rasterizer.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>

#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/parallel.hpp"

namespace vfd {

Vec2 Camera::project(const Vec3& p) const {
  const Vec3 d = p - eye;
  const double z = d.dot(forward);
  return {0.5 * width + focal * d.dot(right) / z, 0.5 * height - focal * d.dot(up) / z};
}

Vec2 Camera::projectVector(const Vec3& p, const Vec3& v) const {
  // Derivative of project() along v.
  const Vec3 d = p - eye;
  const double z = d.dot(forward), x = d.dot(right), y = d.dot(up);
  const double dz = v.dot(forward), dx = v.dot(right), dy = v.dot(up);
  return {focal * (dx * z - x * dz) / (z * z), -focal * (dy * z - y * dz) / (z * z)};
}

Camera makeCamera(const Mesh& mesh, int width, int height, const CameraOptions& o) {
  if (width <= 0 || height <= 0)
    throw InvalidInputError("camera: image size " + std::to_string(width) + " x " +
                            std::to_string(height) + " must be positive");
  if (!(std::abs(o.elevation) < 0.5 * std::numbers::pi))
    throw InvalidInputError("camera: elevation " + std::to_string(o.elevation) +
                            " must lie in (-pi/2, pi/2)");
  if (!(o.distance >= 0 && o.distance_diagonals >= 0))
    throw InvalidInputError("camera: distance must not be negative");
  if (!(o.fov_y > 0 && o.fov_y < std::numbers::pi))
    throw InvalidInputError("camera: field of view " + std::to_string(o.fov_y) +
                            " must lie in (0, pi)");
  Camera cam;
  cam.width = width;
  cam.height = height;
  const Vec3 target = 0.5 * (mesh.bboxMin() + mesh.bboxMax());
  double radius = 1e-12;  // bounding sphere about the target
  for (const Vec3& p : mesh.positions()) radius = std::max(radius, (p - target).norm());
  const double aspect = static_cast<double>(width) / height;
  const double half = 0.5 * o.fov_y;
  const double fit = std::min(std::tan(half), std::tan(half) * aspect);
  const double dist = o.distance > 0             ? o.distance
                      : o.distance_diagonals > 0 ? o.distance_diagonals * mesh.bboxDiagonal()
                                                 : 1.08 * radius / std::sin(std::atan(fit));
  const Vec3 dir(std::cos(o.elevation) * std::sin(o.azimuth), std::sin(o.elevation),
                 std::cos(o.elevation) * std::cos(o.azimuth));
  cam.eye = target + dist * dir;
  cam.forward = -dir;
  cam.right = cam.forward.cross(Vec3::UnitY()).normalized();
  cam.up = cam.right.cross(cam.forward);
  cam.focal = 0.5 * height / std::tan(half);
  return cam;
}

GBuffer rasterize(const Mesh& mesh, const Camera& cam) {
  GBuffer g;
  g.width = cam.width;
  g.height = cam.height;
  const size_t n = static_cast<size_t>(cam.width) * cam.height;
  g.depth.assign(n, std::numeric_limits<float>::infinity());
  g.face.assign(n, -1);
  g.bary.assign(n, Vec3::Zero());
  g.normal.assign(n, Vec3::Zero());
  const double near = 1e-6 * mesh.bboxDiagonal();
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const auto& t = mesh.face(f);
    Vec2 s[3];
    double z[3];
    bool behind = false;
    for (int c = 0; c < 3; ++c) {
      z[c] = cam.depth(mesh.position(t[c]));
      if (z[c] <= near) behind = true;
      s[c] = cam.project(mesh.position(t[c]));
    }
    if (behind) continue;  // the auto camera keeps the mesh in front
    const double area =
        (s[1] - s[0]).x() * (s[2] - s[0]).y() - (s[1] - s[0]).y() * (s[2] - s[0]).x();
    if (area == 0.0) continue;
    const int x0 =
        std::max(0, static_cast<int>(std::floor(std::min({s[0].x(), s[1].x(), s[2].x()}))));
    const int x1 = std::min(cam.width - 1,
                            static_cast<int>(std::ceil(std::max({s[0].x(), s[1].x(), s[2].x()}))));
    const int y0 =
        std::max(0, static_cast<int>(std::floor(std::min({s[0].y(), s[1].y(), s[2].y()}))));
    const int y1 = std::min(cam.height - 1,
                            static_cast<int>(std::ceil(std::max({s[0].y(), s[1].y(), s[2].y()}))));
    for (int y = y0; y <= y1; ++y)
      for (int x = x0; x <= x1; ++x) {
        const Vec2 p(x + 0.5, y + 0.5);
        // Screen-space barycentrics (edge functions), either winding.
        double w[3];
        for (int c = 0; c < 3; ++c) {
          const Vec2& a = s[(c + 1) % 3];
          const Vec2& b = s[(c + 2) % 3];
          w[c] = ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x()) / area;
        }
        if (w[0] < 0 || w[1] < 0 || w[2] < 0) continue;
        // Perspective-correct: interpolate b/z, then normalise.
        const double q0 = w[0] / z[0], q1 = w[1] / z[1], q2 = w[2] / z[2];
        const double qs = q0 + q1 + q2;
        const double depth = 1.0 / qs;
        const size_t k = static_cast<size_t>(y) * cam.width + x;
        if (depth < g.depth[k] || (depth == g.depth[k] && f < g.face[k])) {
          g.depth[k] = static_cast<float>(depth);
          g.face[k] = f;
          g.bary[k] = Vec3(q0, q1, q2) / qs;
          g.normal[k] = mesh.faceNormal(f);
        }
      }
  }
  return g;
}

std::vector<Vec2> projectField(const VectorField& field, const Camera& cam, const GBuffer& g,
                               int threads) {
  const Mesh& m = field.mesh();
  std::vector<Vec2> out(g.face.size(), Vec2::Zero());
  parallelChunks(static_cast<long long>(g.face.size()), threads,
                 [&](long long b, long long e, int) {
                   for (long long k = b; k < e; ++k) {
                     if (g.face[k] < 0) continue;
                     const SurfacePoint sp{g.face[k], g.bary[k]};
                     out[k] = cam.projectVector(sp.position(m), field.evaluateWorld(sp));
                   }
                 });
  return out;
}

GBuffer rasterize(const VectorField& field, const Camera& cam, int threads) {
  GBuffer g = rasterize(field.mesh(), cam);
  g.field = projectField(field, cam, g, threads);
  return g;
}

}  // namespace vfd
