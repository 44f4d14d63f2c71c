#include "vfd/texsynth/tangent_walk.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

#include "vfd/core/field/vector_field.hpp"
#include "vfd/core/utilities/parallel.hpp"

namespace vfd::texsynth {

namespace {

constexpr double kTwoPi = 2 * std::numbers::pi;

/// Scale from Euclidean angles in v's star to fan-frame angles (a full turn).
double starScale(const Mesh& mesh, int v) {
  double total = 0;
  for (int h : mesh.outgoing(v)) total += mesh.cornerAngle(Mesh::faceOf(h), Mesh::cornerOf(h));
  if (mesh.isBoundaryVertex(v) || total <= 0) return 1.0;
  return kTwoPi / total;
}

Vec2 rotate(const Vec2& a, double t) {
  const double c = std::cos(t), s = std::sin(t);
  return {c * a.x() - s * a.y(), s * a.x() + c * a.y()};
}

double cross2(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

SurfacePoint pointAt(const Mesh& mesh, int f, const Vec2& x) {
  Vec3 b = barycentricOf(mesh, f, x);
  for (int k = 0; k < 3; ++k) b[k] = std::max(0.0, b[k]);
  const double s = b.sum();
  SurfacePoint p;
  p.face = f;
  p.bary = s > 0 ? Vec3(b / s) : Vec3(1.0 / 3, 1.0 / 3, 1.0 / 3);
  return p;
}

/// The walk of walkFromVertex to n distances at once (ascending), out[k] the
/// point at distances[k]. Each stop keeps its own remaining length, reduced by
/// the same crossings in the same order as a walk of its own would, and a
/// stop ends where its own walk would: where the nearest crossing is at least
/// its remaining length (so the shared walk gives the same bits).
///
/// `directions`, when given, holds every half-edge's unit vector (EdgeDirections): the same bits
/// as computing them here, which is what a crossing would do twice otherwise.
void walkRay(const Mesh& mesh, int v, double angle, const double* distances, int n,
             SurfacePoint* out, double* left, const EdgeDirections* directions) {
  // The wedge (fan face) holding the direction, and the Euclidean angle in it.
  const auto fan = mesh.outgoing(v);
  // A direction exactly along an edge would run through vertices, where the
  // walk cannot tell which face is next; turning it by a hair avoids that.
  double a = std::fmod(angle + 1e-7, kTwoPi);
  if (a < 0) a += kTwoPi;
  a /= starScale(mesh, v);
  int h = fan[0];
  for (size_t i = 0; i < fan.size(); ++i) {
    h = fan[i];
    const double ca = mesh.cornerAngle(Mesh::faceOf(h), Mesh::cornerOf(h));
    if (a <= ca || i + 1 == fan.size()) {
      a = std::min(a, ca);
      break;
    }
    a -= ca;
  }
  int f = Mesh::faceOf(h);
  const int c = Mesh::cornerOf(h);
  Vec2 pos = mesh.cornerLocal(f, c);
  int k = 0;  // the first stop not yet reached
  for (; k < n && distances[k] <= 0; ++k) out[k] = pointAt(mesh, f, pos);
  if (k == n) return;
  Vec2 dir = rotate((mesh.cornerLocal(f, (c + 1) % 3) - pos).normalized(), a);
  for (int q = k; q < n; ++q) left[q] = distances[q];
  // Leaving the start corner only the opposite edge can be crossed.
  int skip_a = c, skip_b = (c + 2) % 3;  // edges c -> c+1 and c+2 -> c
  for (int step = 0; step < 256; ++step) {
    double best_t = std::numeric_limits<double>::infinity();
    int best_edge = -1;
    for (int e = 0; e < 3; ++e) {
      if (e == skip_a || e == skip_b) continue;
      const Vec2 p0 = mesh.cornerLocal(f, e), p1 = mesh.cornerLocal(f, (e + 1) % 3);
      const Vec2 s = p1 - p0;
      const double den = cross2(dir, s);
      if (std::abs(den) < 1e-300) continue;
      // pos + t dir = p0 + u s (the edge's length only for a crossing inside it)
      const double t = cross2(p0 - pos, s) / den;
      const double u = cross2(p0 - pos, dir) / den;
      if (u < -1e-9 || u > 1 + 1e-9 || t <= 1e-12 * s.norm()) continue;
      if (t < best_t) {
        best_t = t;
        best_edge = e;
      }
    }
    // A stop whose remaining length does not reach the crossing ends in f.
    for (; k < n && left[k] <= best_t; ++k) out[k] = pointAt(mesh, f, pos + left[k] * dir);
    if (k == n) return;
    pos += best_t * dir;
    for (int q = k; q < n; ++q) left[q] -= best_t;
    const int he = 3 * f + best_edge;
    const int tw = mesh.twin(he);
    if (tw < 0) {
      for (; k < n; ++k) out[k] = pointAt(mesh, f, pos);
      return;
    }
    // Unfold into the neighbour: the rigid map taking the shared edge's ends
    // (A -> B in f, B -> A in the neighbour) onto each other.
    const Vec2 A = mesh.cornerLocal(f, best_edge), B = mesh.cornerLocal(f, (best_edge + 1) % 3);
    const int g = Mesh::faceOf(tw), gc = Mesh::cornerOf(tw);
    const Vec2 A2 = mesh.cornerLocal(g, (gc + 1) % 3), B2 = mesh.cornerLocal(g, gc);
    // The twin runs B2 -> A2: its unit vector negated is (B2 - A2)'s, exactly.
    const Vec2 u1 = directions ? (*directions)[he] : Vec2((B - A).normalized());
    const Vec2 u2 = directions ? Vec2(-(*directions)[tw]) : Vec2((B2 - A2).normalized());
    const Vec2 w1(-u1.y(), u1.x()), w2(-u2.y(), u2.x());
    const Vec2 rel = pos - A;
    pos = A2 + rel.dot(u1) * u2 + rel.dot(w1) * w2;
    dir = dir.dot(u1) * u2 + dir.dot(w1) * w2;
    f = g;
    skip_a = gc;
    skip_b = -1;
  }
  for (; k < n; ++k) out[k] = pointAt(mesh, f, pos);
}

}  // namespace

double halfedgeFanAngle(const Mesh& mesh, int h) {
  const int v = mesh.tail(h);
  double a = 0;
  for (int g : mesh.outgoing(v)) {
    if (g == h) break;
    a += mesh.cornerAngle(Mesh::faceOf(g), Mesh::cornerOf(g));
  }
  return a * starScale(mesh, v);
}

double fanAngle(const Mesh& mesh, int v, const Vec3& direction) {
  const int h = mesh.outgoing(v)[0];
  const int f = Mesh::faceOf(h), c = Mesh::cornerOf(h);
  const Vec2 d = mesh.faceFrame(f).toLocal(direction);
  if (d.squaredNorm() == 0) return 0;
  const Vec2 e = mesh.cornerLocal(f, (c + 1) % 3) - mesh.cornerLocal(f, c);
  double a = std::atan2(cross2(e, d), e.dot(d));
  if (a < 0) a += kTwoPi;
  return a;
}

SurfacePoint walkFromVertex(const Mesh& mesh, int v, double angle, double distance) {
  SurfacePoint p;
  double left;
  walkRay(mesh, v, angle, &distance, 1, &p, &left, nullptr);
  return p;
}

WalkFan::WalkFan(const std::vector<Stop>& stops) : stops_(stops) {
  order_.resize(stops_.size());
  for (size_t k = 0; k < order_.size(); ++k) order_[k] = static_cast<int>(k);
  // A ray is the stops of one angle (bit for bit equal, so one walk is theirs).
  std::stable_sort(order_.begin(), order_.end(),
                   [&](int x, int y) { return stops_[x].angle < stops_[y].angle; });
  for (size_t k = 0; k < order_.size(); ++k) {
    const double angle = stops_[order_[k]].angle;
    if (rays_.empty() || rays_.back().angle != angle)
      rays_.push_back({angle, static_cast<int>(k), 0});
    longest_ = std::max(longest_, ++rays_.back().count);
  }
}

EdgeDirections::EdgeDirections(const Mesh& mesh, int threads) : unit_(3 * mesh.numFaces()) {
  parallelChunks(
      mesh.numFaces(), threads,
      [&](long long b, long long e, int) {
        for (int f = static_cast<int>(b); f < e; ++f)
          for (int k = 0; k < 3; ++k)
            unit_[3 * f + k] =
                (mesh.cornerLocal(f, (k + 1) % 3) - mesh.cornerLocal(f, k)).normalized();
      },
      16384);
}

void WalkFan::walk(const Mesh& mesh, int v, double base, double step, SurfacePoint* out,
                   const EdgeDirections* directions) const {
  std::vector<double> distances(longest_), left(longest_);
  std::vector<int> slot(longest_);
  std::vector<SurfacePoint> points(longest_);
  for (const Ray& ray : rays_) {
    // The ray's distances in ascending order (insertion sort: a handful).
    for (int q = 0; q < ray.count; ++q) {
      const int k = order_[ray.first + q];
      const double d = (stops_[k].scale * step) * stops_[k].length;
      int p = q;
      for (; p > 0 && distances[p - 1] > d; --p) {
        distances[p] = distances[p - 1];
        slot[p] = slot[p - 1];
      }
      distances[p] = d;
      slot[p] = k;
    }
    walkRay(mesh, v, base + ray.angle, distances.data(), ray.count, points.data(), left.data(),
            directions);
    for (int q = 0; q < ray.count; ++q) out[slot[q]] = points[q];
  }
}

}  // namespace vfd::texsynth
