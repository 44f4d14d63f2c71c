#include "vfd/render/rasterizer.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <atomic>
#include <cmath>
#include <limits>
#include <numbers>
#include <string>
#include <thread>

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

namespace {

/// A face set up for scan conversion: its corners on screen, their depths,
/// twice its signed screen area and its pixel bounding box (empty when the
/// face is behind the near plane, degenerate or off the picture).
struct ScreenFace {
  Vec2 s[3];
  double z[3];
  double area = 0;
  int x0 = 0, x1 = -1, y0 = 0, y1 = -1;
};

ScreenFace screenFace(const Mesh& mesh, const Camera& cam, int f, double near) {
  ScreenFace sf;
  const auto& t = mesh.face(f);
  bool behind = false;
  for (int c = 0; c < 3; ++c) {
    sf.z[c] = cam.depth(mesh.position(t[c]));
    if (sf.z[c] <= near) behind = true;
    sf.s[c] = cam.project(mesh.position(t[c]));
  }
  if (behind) return sf;  // the auto camera keeps the mesh in front
  const Vec2* s = sf.s;
  sf.area = (s[1] - s[0]).x() * (s[2] - s[0]).y() - (s[1] - s[0]).y() * (s[2] - s[0]).x();
  if (sf.area == 0.0) return sf;
  sf.x0 = std::max(0, static_cast<int>(std::floor(std::min({s[0].x(), s[1].x(), s[2].x()}))));
  sf.x1 = std::min(cam.width - 1,
                   static_cast<int>(std::ceil(std::max({s[0].x(), s[1].x(), s[2].x()}))));
  sf.y0 = std::max(0, static_cast<int>(std::floor(std::min({s[0].y(), s[1].y(), s[2].y()}))));
  sf.y1 = std::min(cam.height - 1,
                   static_cast<int>(std::ceil(std::max({s[0].y(), s[1].y(), s[2].y()}))));
  return sf;
}

/// Scan-converts face f over rows [ya, yb) of the G-buffer.
void scanFace(const Mesh& mesh, const ScreenFace& sf, int f, int ya, int yb, int width,
              GBuffer& g) {
  const int y0 = std::max(sf.y0, ya), y1 = std::min(sf.y1, yb - 1);
  for (int y = y0; y <= y1; ++y)
    for (int x = sf.x0; x <= sf.x1; ++x) {
      const Vec2 p(x + 0.5, y + 0.5);
      // Screen-space barycentrics (edge functions), either winding.
      double w[3];
      for (int c = 0; c < 3; ++c) {
        const Vec2& a = sf.s[(c + 1) % 3];
        const Vec2& b = sf.s[(c + 2) % 3];
        w[c] = ((b - a).x() * (p - a).y() - (b - a).y() * (p - a).x()) / sf.area;
      }
      if (w[0] < 0 || w[1] < 0 || w[2] < 0) continue;
      // Perspective-correct: interpolate b/z, then normalise.
      const double q0 = w[0] / sf.z[0], q1 = w[1] / sf.z[1], q2 = w[2] / sf.z[2];
      const double qs = q0 + q1 + q2;
      const double depth = 1.0 / qs;
      const size_t k = static_cast<size_t>(y) * width + x;
      if (depth < g.depth[k] || (depth == g.depth[k] && f < g.face[k])) {
        g.depth[k] = static_cast<float>(depth);
        g.face[k] = f;
        g.bary[k] = Vec3(q0, q1, q2) / qs;
        g.normal[k] = mesh.faceNormal(f);
      }
    }
}

constexpr int kBandRows = 16;

}  // namespace

GBuffer rasterize(const Mesh& mesh, const Camera& cam, int threads) {
  GBuffer g;
  g.width = cam.width;
  g.height = cam.height;
  const size_t n = static_cast<size_t>(cam.width) * cam.height;
  // Each band of rows fills (and so first touches) its own part of the
  // buffers; Eigen vectors are left uninitialised by resize.
  g.depth.resize(n);
  g.face.resize(n);
  g.bary.resize(n);
  g.normal.resize(n);
  const double near = 1e-6 * mesh.bboxDiagonal();
  const int faces = mesh.numFaces();
  std::vector<ScreenFace> screen(static_cast<size_t>(faces));
  parallelChunks(faces, threads, [&](long long b, long long e, int) {
    for (long long f = b; f < e; ++f) screen[f] = screenFace(mesh, cam, static_cast<int>(f), near);
  });
  // Faces per band of kBandRows rows, in increasing face id: every pixel sees
  // the faces covering it in the same order as a serial scan, so the result
  // is the same for any thread count.
  const int bands = (cam.height + kBandRows - 1) / kBandRows;
  std::vector<int> start(static_cast<size_t>(bands) + 1, 0);
  for (const ScreenFace& sf : screen)
    if (sf.x0 <= sf.x1 && sf.y0 <= sf.y1)
      for (int b = sf.y0 / kBandRows; b <= sf.y1 / kBandRows; ++b) ++start[b + 1];
  for (int b = 0; b < bands; ++b) start[b + 1] += start[b];
  std::vector<int> order(static_cast<size_t>(start[bands]));
  {
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (int f = 0; f < faces; ++f) {
      const ScreenFace& sf = screen[f];
      if (sf.x0 <= sf.x1 && sf.y0 <= sf.y1)
        for (int b = sf.y0 / kBandRows; b <= sf.y1 / kBandRows; ++b) order[fill[b]++] = f;
    }
  }
  // Bands are handed out one at a time (faces crowd in some bands).
  std::atomic<int> next{0};
  auto work = [&] {
    for (int b; (b = next.fetch_add(1)) < bands;) {
      const int ya = b * kBandRows, yb = std::min(cam.height, ya + kBandRows);
      const size_t k0 = static_cast<size_t>(ya) * cam.width,
                   k1 = static_cast<size_t>(yb) * cam.width;
      std::fill(g.depth.begin() + k0, g.depth.begin() + k1, std::numeric_limits<float>::infinity());
      std::fill(g.face.begin() + k0, g.face.begin() + k1, -1);
      std::fill(g.bary.begin() + k0, g.bary.begin() + k1, Vec3::Zero());
      std::fill(g.normal.begin() + k0, g.normal.begin() + k1, Vec3::Zero());
      for (int i = start[b]; i < start[b + 1]; ++i)
        scanFace(mesh, screen[order[i]], order[i], ya, yb, cam.width, g);
    }
  };
  const int workers = std::min(resolveThreads(threads), bands);
  std::vector<std::thread> pool;
  for (int w = 1; w < workers; ++w) pool.emplace_back(work);
  work();
  for (auto& t : pool) t.join();
  return g;
}

std::vector<Vec2> projectField(const VectorField& field, const Camera& cam, const GBuffer& g,
                               int threads) {
  const Mesh& m = field.mesh();
  std::vector<Vec2> out;
  out.resize(g.face.size());  // Eigen: uninitialised; every pixel is written below
  parallelChunks(static_cast<long long>(g.face.size()), threads,
                 [&](long long b, long long e, int) {
                   // Neighbouring pixels mostly show the same face: its
                   // corner vectors transported into the face (what
                   // VectorField::evaluate sums on a linear face) are kept.
                   int last = -1;
                   bool linear = false;
                   Vec2 a[3];
                   for (long long k = b; k < e; ++k) {
                     const int f = g.face[k];
                     if (f < 0) {
                       out[k] = Vec2::Zero();
                       continue;
                     }
                     const SurfacePoint sp{f, g.bary[k]};
                     if (f != last) {
                       last = f;
                       linear = m.isLinearFace(f);
                       if (linear)
                         for (int c = 0; c < 3; ++c) a[c] = field.transported(f, c, 0.0);
                     }
                     Vec3 v;
                     if (linear) {
                       // The same sum, in the same order, as VectorField::evaluate.
                       Vec2 local = Vec2::Zero();
                       for (int c = 0; c < 3; ++c) local += sp.bary[c] * a[c];
                       v = m.faceFrame(f).toWorld(local);
                     } else {
                       v = field.evaluateWorld(sp);
                     }
                     out[k] = cam.projectVector(sp.position(m), v);
                   }
                 });
  return out;
}

GBuffer rasterize(const VectorField& field, const Camera& cam, int threads) {
  GBuffer g = rasterize(field.mesh(), cam, threads);
  g.field = projectField(field, cam, g, threads);
  return g;
}

}  // namespace vfd
