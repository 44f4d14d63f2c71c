#include "vfd/core/transport.hpp"

#include <cmath>
#include <numbers>

namespace vfd {

double wrapToPi(double a) {
  if (a > std::numbers::pi || a <= -std::numbers::pi) a = std::remainder(a, 2.0 * std::numbers::pi);
  if (a <= -std::numbers::pi) a += 2.0 * std::numbers::pi;
  return a;
}

double cornerRotation(const Mesh& mesh, int f, int c, double beta) {
  const double r = mesh.angleScale(mesh.face(f)[c]);
  return r == 1.0 ? mesh.cornerTransport(f, c) : mesh.cornerTransport(f, c) + beta * (1.0 - 1.0 / r);
}

Vec2 faceToVertexFrame(const Mesh& mesh, int f, int c, const Vec2& w, double beta) {
  return rotated(w, -cornerRotation(mesh, f, c, beta));
}

Vec2 faceGradient(const Mesh& mesh, int f, double g0, double g1, double g2) {
  const Vec2& p1 = mesh.cornerLocal(f, 1);
  const Vec2& p2 = mesh.cornerLocal(f, 2);
  const double d1 = g1 - g0, d2 = g2 - g0;
  // Solve [p1'; p2'] grad = (d1, d2).
  const double det = p1.x() * p2.y() - p1.y() * p2.x();
  return {(d1 * p2.y() - d2 * p1.y()) / det, (p1.x() * d2 - p2.x() * d1) / det};
}

Vec2 vertexGradient(const Mesh& mesh, const std::vector<double>& g, int v) {
  Vec2 sum = Vec2::Zero();
  for (int h : mesh.outgoing(v)) {
    const int f = Mesh::faceOf(h), c = Mesh::cornerOf(h);
    const auto& t = mesh.face(f);
    const double g0 = g[t[0]], g1 = g[t[1]], g2 = g[t[2]];
    if (!std::isfinite(g0) || !std::isfinite(g1) || !std::isfinite(g2)) continue;
    const double a = mesh.cornerAngle(f, c);
    sum += a * faceToVertexFrame(mesh, f, c, faceGradient(mesh, f, g0, g1, g2), 0.5 * a);
  }
  return sum;
}

}  // namespace vfd
