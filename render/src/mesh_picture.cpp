#include "vfd/render/mesh_picture.hpp"

#include <algorithm>
#include <cmath>
#include <string>

#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/hash.hpp"
#include "vfd/core/utilities/parallel.hpp"
#include "vfd/render/field_picture.hpp"

namespace vfd {

namespace {

struct DepthCanvas {
  Image& img;
  const GBuffer& g;
  const Camera& cam;
  // Blend colour c at pixel (x, y) with coverage a, if the point at depth z is
  // not hidden (a small tolerance lets lines on the surface show).
  void blend(int x, int y, const Rgb& c, double a, double z) {
    if (x < 0 || y < 0 || x >= img.width || y >= img.height || a <= 0) return;
    const size_t k = static_cast<size_t>(y) * img.width + x;
    const double tol = 2e-3 * (cam.eye.norm() + 1.0) + 0.01 * z;
    if (g.face[k] >= 0 && z > g.depth[k] + tol) return;
    a = std::min(1.0, a);
    float* p = &img.pixels[k * 3];
    p[0] = static_cast<float>((1 - a) * p[0] + a * c.r);
    p[1] = static_cast<float>((1 - a) * p[1] + a * c.g);
    p[2] = static_cast<float>((1 - a) * p[2] + a * c.b);
  }
  void dot(const Vec3& p, double radius, const Rgb& c) {
    const double z = cam.depth(p);
    if (z <= 0) return;
    const Vec2 s = cam.project(p);
    for (int y = static_cast<int>(s.y() - radius - 1); y <= static_cast<int>(s.y() + radius + 1);
         ++y)
      for (int x = static_cast<int>(s.x() - radius - 1); x <= static_cast<int>(s.x() + radius + 1);
           ++x) {
        const double d = (Vec2(x + 0.5, y + 0.5) - s).norm();
        blend(x, y, c, radius + 0.5 - d, z);
      }
  }
  void segment(const Vec3& a3, const Vec3& b3, double width, const Rgb& c) {
    const double za = cam.depth(a3), zb = cam.depth(b3);
    if (za <= 0 || zb <= 0) return;
    const Vec2 a = cam.project(a3), b = cam.project(b3);
    const double r = 0.5 * width + 1;
    const Vec2 d = b - a;
    const double len2 = std::max(d.squaredNorm(), 1e-12);
    for (int y = static_cast<int>(std::min(a.y(), b.y()) - r);
         y <= static_cast<int>(std::max(a.y(), b.y()) + r); ++y)
      for (int x = static_cast<int>(std::min(a.x(), b.x()) - r);
           x <= static_cast<int>(std::max(a.x(), b.x()) + r); ++x) {
        const Vec2 p(x + 0.5, y + 0.5);
        const double t = std::clamp((p - a).dot(d) / len2, 0.0, 1.0);
        const double dist = (p - (a + t * d)).norm();
        blend(x, y, c, 0.5 * width + 0.5 - dist, (1 - t) * za + t * zb);
      }
  }
};
}  // namespace

Image meshFieldPicture(const VectorField& field, const FieldTopology& topology,
                       const MeshPictureOptions& o) {
  const Mesh& m = field.mesh();
  const Camera cam = makeCamera(m, o.width, o.height, o.camera);
  const GBuffer g = rasterize(field, cam, o.threads);
  const int W = o.width, H = o.height;
  const size_t n = static_cast<size_t>(W) * H;

  // Screen-space unit directions of the field and white noise on the surface.
  std::vector<Vec2> dir(n, Vec2::Zero());
  std::vector<float> noise(n, 0.5f);
  for (size_t k = 0; k < n; ++k) {
    if (g.face[k] < 0) continue;
    const Vec2& v = g.field[k];
    const double len = v.norm();
    if (len > 0) dir[k] = v / len;
    noise[k] =
        static_cast<float>(lowbiasHash(static_cast<std::uint32_t>(k) * 2654435761U ^ o.seed) >> 8) /
        16777216.0f;
  }
  // Line integral convolution along the projected field (box kernel, forward
  // and backward, midpoint steps of one pixel), stopping at silhouettes and
  // where the surface jumps in depth.
  std::vector<float> lic(n, 0.5f);
  // Each pixel reads only dir, noise and the G-buffer: rows in parallel give
  // the same picture for any thread count.
  parallelChunks(
      H, o.threads,
      [&](long long y0, long long y1, int) {
        for (int y = static_cast<int>(y0); y < y1; ++y)
          for (int x = 0; x < W; ++x) {
            const size_t k0 = static_cast<size_t>(y) * W + x;
            if (g.face[k0] < 0) continue;
            double sum = noise[k0];
            int count = 1;
            for (double sign : {1.0, -1.0}) {
              Vec2 p(x + 0.5, y + 0.5);
              size_t prev = k0;
              for (int s = 0; s < o.lic_length; ++s) {
                const Vec2 d0 = dir[prev];
                if (d0.squaredNorm() == 0) break;
                const Vec2 mid = p + 0.5 * sign * d0;
                const int mx = static_cast<int>(mid.x()), my = static_cast<int>(mid.y());
                if (mx < 0 || my < 0 || mx >= W || my >= H) break;
                const size_t km = static_cast<size_t>(my) * W + mx;
                if (g.face[km] < 0) break;
                Vec2 d1 = dir[km];
                if (d1.dot(d0) < 0) d1 = -d1;
                p += sign * d1;
                const int qx = static_cast<int>(p.x()), qy = static_cast<int>(p.y());
                if (qx < 0 || qy < 0 || qx >= W || qy >= H) break;
                const size_t kq = static_cast<size_t>(qy) * W + qx;
                if (g.face[kq] < 0 || std::abs(g.depth[kq] - g.depth[prev]) > 0.02 * g.depth[prev])
                  break;
                sum += noise[kq];
                ++count;
                prev = kq;
              }
            }
            lic[k0] = static_cast<float>(sum / count);
          }
      },
      16);
  // Contrast stretch of the texture (the box average narrows the noise).
  double mean = 0, var = 0;
  size_t cov = 0;
  for (size_t k = 0; k < n; ++k)
    if (g.face[k] >= 0) {
      mean += lic[k];
      ++cov;
    }
  mean /= std::max<size_t>(cov, 1);
  for (size_t k = 0; k < n; ++k)
    if (g.face[k] >= 0) var += (lic[k] - mean) * (lic[k] - mean);
  const double sd = std::sqrt(var / std::max<size_t>(cov, 1)) + 1e-9;

  Image img(W, H, 3);
  const Vec3 light = (-cam.forward + 0.5 * cam.up + 0.3 * cam.right).normalized();
  for (size_t k = 0; k < n; ++k) {
    float* px = &img.pixels[k * 3];
    if (g.face[k] < 0) {
      px[0] = px[1] = px[2] = o.background;
      continue;
    }
    const double tex = std::clamp(0.5 + 0.22 * (lic[k] - mean) / sd, 0.0, 1.0);
    const double shade = o.ambient + (1 - o.ambient) * std::max(0.0, g.normal[k].dot(light));
    const double v = std::clamp((0.25 + 0.75 * tex) * shade, 0.0, 1.0);
    // A faint warm tint keeps the surface apart from the grey background.
    px[0] = static_cast<float>(v);
    px[1] = static_cast<float>(0.96 * v);
    px[2] = static_cast<float>(0.9 * v);
  }
  DepthCanvas canvas{img, g, cam};
  for (const RegionOutline& outline : o.regions)
    for (const std::vector<Vec3>& loop : outline.loops)
      for (size_t i = 0; i < loop.size(); ++i)
        canvas.segment(loop[i], loop[(i + 1) % loop.size()], o.line_width, outline.color);
  if (o.draw_periodic_orbits)
    for (const auto& orbit : topology.periodic_orbits)
      for (size_t i = 1; i < orbit.points.size(); ++i)
        canvas.segment(orbit.points[i - 1], orbit.points[i], o.line_width, periodicOrbitColor());
  if (o.draw_separatrices)
    for (const auto& s : topology.separatrices)
      for (size_t i = 1; i < s.points.size(); ++i)
        canvas.segment(s.points[i - 1], s.points[i], o.line_width, separatrixColor(s.kind));
  if (o.draw_singularities)
    for (const auto& s : topology.singularities) {
      canvas.dot(s.position, o.dot_radius + 1.5, Rgb{0, 0, 0});
      canvas.dot(s.position, o.dot_radius, singularityColor(s.type));
    }
  return img;
}

}  // namespace vfd
