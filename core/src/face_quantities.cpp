#include "vfd/core/face_quantities.hpp"

#include <Eigen/LU>
#include <algorithm>

#include "vfd/core/parallel.hpp"

namespace vfd {

std::pair<Vec2, Vec2> edgeEndValues(const VectorField& field, int h) {
  const Mesh& m = field.mesh();
  const int f = Mesh::faceOf(h), c = Mesh::cornerOf(h), c1 = (c + 1) % 3;
  // Edge c -> c+1 is the first edge of corner c (angle 0) and the second edge
  // of corner c+1 (angle = corner angle).
  return {field.transported(f, c, 0.0), field.transported(f, c1, m.cornerAngle(f, c1))};
}

FaceDivCurl faceDivCurl(const VectorField& field, int f) {
  const Mesh& m = field.mesh();
  double flux = 0, circ = 0;
  for (int c = 0; c < 3; ++c) {
    const Vec2 d = m.cornerLocal(f, (c + 1) % 3) - m.cornerLocal(f, c);
    const auto [a, b] = edgeEndValues(field, 3 * f + c);
    const Vec2 mean = 0.5 * (a + b);
    // L (mean . n) with n = (d.y, -d.x) / L, and L (mean . t) with t = d / L.
    flux += mean.x() * d.y() - mean.y() * d.x();
    circ += mean.dot(d);
  }
  const double area = m.faceArea(f);
  return {flux / area, circ / area};
}

std::vector<FaceDivCurl> faceDivCurls(const VectorField& field, int threads) {
  std::vector<FaceDivCurl> out(field.mesh().numFaces());
  parallelChunks(field.mesh().numFaces(), threads, [&](long long b, long long e, int) {
    for (long long f = b; f < e; ++f) out[f] = faceDivCurl(field, static_cast<int>(f));
  });
  return out;
}

Mat2 faceJacobian(const VectorField& field, int f, const Vec2& x, double h) {
  const Mesh& m = field.mesh();
  if (m.isLinearFace(f)) return field.affine(f).M;
  double longest = 0;
  for (int c = 0; c < 3; ++c)
    longest = std::max(longest, (m.cornerLocal(f, (c + 1) % 3) - m.cornerLocal(f, c)).norm());
  const double step = h * longest;
  // Offsets towards the face interior: the directions from x to the centroid
  // and perpendicular to it keep the probe points inside for x anywhere.
  const Vec2 centroid = (m.cornerLocal(f, 0) + m.cornerLocal(f, 1) + m.cornerLocal(f, 2)) / 3.0;
  Vec2 u = centroid - x;
  if (u.norm() < 1e-12 * longest) u = Vec2(1, 0);
  u.normalize();
  const Vec2 w(-u.y(), u.x());
  const Vec2 p1 = x + step * u;
  const Vec2 p2 = x + step * (0.5 * u + w * 0.5);
  const Vec2 v0 = field.evaluateLocal(f, x);
  Mat2 dx, dv;
  dx.col(0) = p1 - x;
  dx.col(1) = p2 - x;
  dv.col(0) = field.evaluateLocal(f, p1) - v0;
  dv.col(1) = field.evaluateLocal(f, p2) - v0;
  return dv * dx.inverse();
}

}  // namespace vfd
