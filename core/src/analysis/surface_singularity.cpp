#include "vfd/core/analysis/surface_singularity.hpp"

#include <Eigen/LU>
#include <algorithm>
#include <array>
#include <cmath>
#include <limits>
#include <numbers>

#include "vfd/core/field/face_quantities.hpp"
#include "vfd/core/utilities/rotation.hpp"

namespace vfd {

namespace {

double cross2(const Vec2& a, const Vec2& b) {
  return a.x() * b.y() - a.y() * b.x();
}

// Damped Newton on evaluateLocal from several start points (faces with more
// than one non-Euclidean vertex, which the paper's subdivision rules out).
Vec2 newtonZero(const VectorField& field, int f, const NonlinearZeroOptions& options,
                double scale) {
  const Mesh& m = field.mesh();
  const std::array<Vec2, 3> p{m.cornerLocal(f, 0), m.cornerLocal(f, 1), m.cornerLocal(f, 2)};
  const Vec2 centroid = (p[0] + p[1] + p[2]) / 3.0;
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
}  // namespace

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
  const auto& t = m.face(f);
  double scale = 0;
  for (int c = 0; c < 3; ++c) scale = std::max(scale, field.value(t[c]).norm());
  const Vec2 centroid = (m.cornerLocal(f, 0) + m.cornerLocal(f, 1) + m.cornerLocal(f, 2)) / 3.0;
  if (scale == 0.0) return centroid;
  int q = -1, curved = 0;
  for (int c = 0; c < 3; ++c)
    if (m.angleScale(t[c]) != 1.0) {
      q = c;
      ++curved;
    }
  if (curved == 0) {  // linear face: the zero of the affine form
    const AffineForm af = field.affine(f);
    if (std::abs(af.matrix.determinant()) > 0.0)
      return clampToFace(m, f, -af.matrix.inverse() * af.offset);
    return newtonZero(field, f, options, scale);
  }
  if (curved > 1) return newtonZero(field, f, options, scale);

  // T = QRS with Q the only non-Euclidean vertex (paper §6.2.2, Fig. 17). The
  // field is linear on RS and along every ray from Q: on the ray to
  // M = (1 - s) R + s S it is (1 - m) W_QM + m V_M, with V_M the linear
  // interpolation on RS and W_QM Q's value transported along the ray. A zero
  // lies on the ray where W_QM and V_M are antiparallel, W_QM = -alpha V_M,
  // at m = alpha / (1 + alpha).
  const int r = (q + 1) % 3, s = (q + 2) % 3;
  const Vec2 Q = m.cornerLocal(f, q), R = m.cornerLocal(f, r), S = m.cornerLocal(f, s);
  const Vec2 VR = field.transported(f, r, 0.0);
  const Vec2 VS = field.transported(f, s, m.cornerAngle(f, s));
  if (field.value(t[q]).squaredNorm() == 0.0) return Q;  // the zero is Q itself
  auto VM = [&](double u) { return Vec2((1 - u) * VR + u * VS); };
  auto WQ = [&](double u) {
    const Vec2 M = (1 - u) * R + u * S;
    return field.transported(f, q, cornerRayAngle(m, f, q, M));
  };
  // delta(u): angle from W_QM to -V_M, unwrapped along u; a zero of the field
  // on the ray of u is where delta crosses a multiple of 2 pi.
  auto relAngle = [&](double u) {
    const Vec2 a = WQ(u), b = -VM(u);
    return std::atan2(cross2(a, b), a.dot(b));
  };
  const int samples = 64;
  std::vector<double> us(samples + 1), delta(samples + 1);
  for (int i = 0; i <= samples; ++i) {
    us[i] = static_cast<double>(i) / samples;
    const double a = relAngle(us[i]);
    delta[i] = i == 0 ? a : delta[i - 1] + std::remainder(a - delta[i - 1], kTwoPi);
  }
  // The interval where delta crosses 2 pi k (the sign of the crossing matches
  // the index; take the first).
  int seg = -1;
  double level = 0;
  for (int i = 0; i < samples; ++i) {
    const double lo = std::min(delta[i], delta[i + 1]), hi = std::max(delta[i], delta[i + 1]);
    const double k = std::ceil(lo / kTwoPi);
    if (kTwoPi * k <= hi) {
      seg = i;
      level = kTwoPi * k;
      break;
    }
  }
  // No antiparallel pair along RS: no zero inside the quadrilateral (it sits
  // at Q's cut corner or the perturbation decided the index); best effort.
  if (seg < 0) return newtonZero(field, f, options, scale);
  // Bisection on the continuous branch of delta within the interval.
  double a = us[seg], b = us[seg + 1];
  double fa = delta[seg] - level;
  for (int it = 0; it < 200 && b - a > 1e-16; ++it) {
    const double mid = 0.5 * (a + b);
    const double fm = delta[seg] + std::remainder(relAngle(mid) - delta[seg], kTwoPi) - level;
    if ((fm <= 0) == (fa <= 0)) {
      a = mid;
      fa = fm;
    } else {
      b = mid;
    }
  }
  const double u = 0.5 * (a + b);
  const Vec2 M = (1 - u) * R + u * S;
  const double w = WQ(u).norm(), v = VM(u).norm();
  const double mm = w + v > 0 ? w / (w + v) : 0.0;
  return clampToFace(m, f, (1 - mm) * Q + mm * M);
}

}  // namespace vfd
