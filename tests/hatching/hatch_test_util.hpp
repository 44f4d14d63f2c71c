#pragma once
// Scenes and measurements shared by the hatching tests: generated meshes with
// fields, the structure tensor of a picture, luminance.
#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "vfd/core/field/vector_field.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/mesh/mesh.hpp"
#include "vfd/images/image.hpp"

namespace vfd::test {

/// A field whose world vector at each vertex is `world(p)` projected into the
/// vertex's tangent plane.
template <class F>
VectorField tangentField(std::shared_ptr<const Mesh> mesh, F&& world) {
  std::vector<Vec2> values(mesh->numVertices());
  for (int v = 0; v < mesh->numVertices(); ++v)
    values[v] = mesh->vertexFrame(v).toLocal(world(mesh->position(v)));
  return VectorField(mesh, values);
}

/// Two meshes as one (faces of b after those of a).
inline Mesh joined(const Mesh& a, const Mesh& b) {
  std::vector<Vec3> p = a.positions();
  p.insert(p.end(), b.positions().begin(), b.positions().end());
  std::vector<Eigen::Vector3i> f;
  for (int i = 0; i < a.numFaces(); ++i) f.push_back(a.face(i));
  for (int i = 0; i < b.numFaces(); ++i)
    f.push_back(b.face(i) + Eigen::Vector3i::Constant(a.numVertices()));
  return Mesh(p, f);
}

inline Mesh translated(const Mesh& m, const Vec3& by) {
  std::vector<Vec3> p = m.positions();
  for (Vec3& q : p) q += by;
  std::vector<Eigen::Vector3i> f;
  for (int i = 0; i < m.numFaces(); ++i) f.push_back(m.face(i));
  return Mesh(p, f);
}

inline std::vector<double> luminance(const Image& img) {
  std::vector<double> out(static_cast<size_t>(img.width) * img.height);
  for (size_t k = 0; k < out.size(); ++k)
    out[k] = 0.2126 * img.pixels[k * 3] + 0.7152 * img.pixels[k * 3 + 1] +
             0.0722 * img.pixels[k * 3 + 2];
  return out;
}

/// Structure tensor (sums of gx^2, gx gy, gy^2 of Scharr derivatives, y
/// down) over the pixels where mask(x, y) holds.
struct Tensor {
  double xx = 0, xy = 0, yy = 0;
  /// Orientation of the streaks (least change), radians in [0, pi), screen
  /// angle measured from +x towards +y (down).
  double streakAngle() const {
    const double gradient = 0.5 * std::atan2(2 * xy, xx - yy);
    double a = gradient + 0.5 * std::numbers::pi;
    while (a < 0) a += std::numbers::pi;
    while (a >= std::numbers::pi) a -= std::numbers::pi;
    return a;
  }
  /// (l1 - l2) / (l1 + l2): 1 for perfectly oriented streaks, 0 for none.
  double coherence() const {
    const double d = std::sqrt((xx - yy) * (xx - yy) + 4 * xy * xy);
    return xx + yy > 0 ? d / (xx + yy) : 0;
  }
};

template <class Mask>
Tensor structureTensor(const std::vector<double>& v, int w, int h, Mask&& mask) {
  Tensor t;
  for (int y = 1; y + 1 < h; ++y)
    for (int x = 1; x + 1 < w; ++x) {
      if (!mask(x, y)) continue;
      // Scharr derivatives: nearly isotropic, unlike plain central
      // differences, which pull fine streaks towards the diagonals.
      auto at = [&](int dx, int dy) { return v[(y + dy) * w + x + dx]; };
      const double gx = (3 * (at(1, -1) - at(-1, -1)) + 10 * (at(1, 0) - at(-1, 0)) +
                         3 * (at(1, 1) - at(-1, 1))) /
                        32.0;
      const double gy = (3 * (at(-1, 1) - at(-1, -1)) + 10 * (at(0, 1) - at(0, -1)) +
                         3 * (at(1, 1) - at(1, -1))) /
                        32.0;
      t.xx += gx * gx;
      t.xy += gx * gy;
      t.yy += gy * gy;
    }
  return t;
}

/// Difference of two line orientations (radians, mod pi), in [0, pi/2].
inline double orientationError(double a, double b) {
  double d = std::fmod(std::abs(a - b), std::numbers::pi);
  return std::min(d, std::numbers::pi - d);
}

/// Screen angle in [0, pi) of a screen vector (x right, y down).
inline double lineAngle(const Vec2& v) {
  double a = std::atan2(v.y(), v.x());
  while (a < 0) a += std::numbers::pi;
  while (a >= std::numbers::pi) a -= std::numbers::pi;
  return a;
}

}  // namespace vfd::test
