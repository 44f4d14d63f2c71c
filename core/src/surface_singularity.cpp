#include "vfd/core/surface_singularity.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <limits>

#include "vfd/core/face_quantities.hpp"

namespace vfd {

Vec2 clampToFace(const Mesh& mesh, int f, const Vec2& x) {
  const Vec3 b = barycentricOf(mesh, f, x);
  if (b.minCoeff() >= 0.0) return x;
  Vec2 best = x;
  double best_d = std::numeric_limits<double>::infinity();
  for (int c = 0; c < 3; ++c) {
    const Vec2 a = mesh.cornerLocal(f, c);
    const Vec2 d = mesh.cornerLocal(f, (c + 1) % 3) - a;
    const double t = std::clamp((x - a).dot(d) / d.squaredNorm(), 0.0, 1.0);
    const Vec2 p = a + t * d;
    const double dist = (p - x).squaredNorm();
    if (dist < best_d) {
      best_d = dist;
      best = p;
    }
  }
  return best;
}

Vec2 locateSingularityNonlinear(const VectorField& field, int f,
                                const NonlinearZeroOptions& options) {
  const Mesh& m = field.mesh();
  std::array<Vec2, 3> p{m.cornerLocal(f, 0), m.cornerLocal(f, 1), m.cornerLocal(f, 2)};
  double scale = 0;
  for (int c = 0; c < 3; ++c) scale = std::max(scale, field.value(m.face(f)[c]).norm());
  const Vec2 centroid = (p[0] + p[1] + p[2]) / 3.0;
  if (scale == 0.0) return centroid;
  // Start points: the centroid and a point near each corner and each edge.
  std::vector<Vec2> starts{centroid};
  for (int c = 0; c < 3; ++c) {
    starts.push_back(0.7 * p[c] + 0.15 * p[(c + 1) % 3] + 0.15 * p[(c + 2) % 3]);
    starts.push_back(0.1 * p[c] + 0.45 * p[(c + 1) % 3] + 0.45 * p[(c + 2) % 3]);
  }
  Vec2 best = centroid;
  double best_norm = field.evaluateLocal(f, centroid).norm();
  const double target = options.tolerance * scale;
  for (const Vec2& start : starts) {
    Vec2 x = start;
    double vn = field.evaluateLocal(f, x).norm();
    for (int it = 0; it < options.max_iterations && vn > target; ++it) {
      const Vec2 v = field.evaluateLocal(f, x);
      const Mat2 j = faceJacobian(field, f, x);
      if (!(std::abs(j.determinant()) > 0.0)) break;
      const Vec2 dx = -j.inverse() * v;
      double t = 1.0;
      Vec2 next = clampToFace(m, f, x + dx);
      double nn = field.evaluateLocal(f, next).norm();
      while (nn >= vn && t > 1e-6) {
        t *= 0.5;
        next = clampToFace(m, f, x + t * dx);
        nn = field.evaluateLocal(f, next).norm();
      }
      if (nn >= vn) break;
      x = next;
      vn = nn;
    }
    if (vn < best_norm) {
      best_norm = vn;
      best = x;
    }
    if (best_norm <= target) break;
  }
  return best;
}

}  // namespace vfd
