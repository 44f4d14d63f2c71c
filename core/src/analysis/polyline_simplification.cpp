#include "vfd/core/analysis/polyline_simplification.hpp"

#include <algorithm>
#include <utility>

namespace vfd {

namespace {

/// Distance from p to the segment [a, b] (to a when the segment is a point).
double segmentDistance(const Vec3& p, const Vec3& a, const Vec3& b) {
  const Vec3 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 == 0.0) return (p - a).norm();
  const double t = std::clamp((p - a).dot(ab) / len2, 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

}  // namespace

std::vector<Vec3> simplifyPolyline(const std::vector<Vec3>& points, double tolerance) {
  const size_t n = points.size();
  if (!(tolerance > 0.0) || n < 3) return points;
  std::vector<char> keep(n, 0);
  keep[0] = keep[n - 1] = 1;
  // Explicit stack of spans (first, last), both kept: a traced separatrix has
  // tens of thousands of points, too deep for recursion on a straight run.
  std::vector<std::pair<size_t, size_t>> spans{{0, n - 1}};
  while (!spans.empty()) {
    const auto [first, last] = spans.back();
    spans.pop_back();
    if (last <= first + 1) continue;
    size_t farthest = first + 1;
    double worst = -1.0;
    for (size_t i = first + 1; i < last; ++i) {
      const double d = segmentDistance(points[i], points[first], points[last]);
      if (d > worst) worst = d, farthest = i;
    }
    // A closed loop's one span has coincident ends: always split it once.
    const bool closed = first == 0 && last == n - 1 && points[first] == points[last];
    if (worst > tolerance || closed) {
      keep[farthest] = 1;
      spans.emplace_back(first, farthest);
      spans.emplace_back(farthest, last);
    }
  }
  std::vector<Vec3> out;
  for (size_t i = 0; i < n; ++i)
    if (keep[i]) out.push_back(points[i]);
  return out;
}

}  // namespace vfd
