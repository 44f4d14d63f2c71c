#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "vfd/core/analysis/polyline_simplification.hpp"

namespace vfd {
namespace {

/// Distance from p to the polyline's nearest segment.
double distanceToPolyline(const Vec3& p, const std::vector<Vec3>& line) {
  double best = (p - line.front()).norm();
  for (size_t i = 0; i + 1 < line.size(); ++i) {
    const Vec3 ab = line[i + 1] - line[i];
    const double t =
        ab.squaredNorm() > 0 ? std::clamp((p - line[i]).dot(ab) / ab.squaredNorm(), 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (line[i] + t * ab)).norm());
  }
  return best;
}

/// A helix traced with a step of 1e-3 radians, like a separatrix's dense points.
std::vector<Vec3> helix(int n) {
  std::vector<Vec3> pts;
  for (int i = 0; i < n; ++i) {
    const double a = 1e-3 * i;
    pts.emplace_back(std::cos(a), std::sin(a), 0.05 * a);
  }
  return pts;
}

TEST(SimplifyPolyline, StraightRunBecomesItsTwoEnds) {
  std::vector<Vec3> line;
  for (int i = 0; i <= 20000; ++i) line.emplace_back(0.5 * i, -0.25 * i, 2.0);
  const auto out = simplifyPolyline(line, 1e-9);
  ASSERT_EQ(out.size(), 2u);
  EXPECT_EQ(out.front(), line.front());
  EXPECT_EQ(out.back(), line.back());
}

TEST(SimplifyPolyline, EveryTracedPointStaysWithinTheTolerance) {
  const auto pts = helix(6000);  // six radians: almost a full turn
  for (double tolerance : {1e-2, 1e-3, 1e-4}) {
    const auto out = simplifyPolyline(pts, tolerance);
    EXPECT_EQ(out.front(), pts.front());
    EXPECT_EQ(out.back(), pts.back());
    double worst = 0;
    for (const Vec3& p : pts) worst = std::max(worst, distanceToPolyline(p, out));
    EXPECT_LE(worst, tolerance) << tolerance;
    // A chord of angle a deviates by a^2/8 from a unit circle: an optimal cover needs
    // about 6 / sqrt(8 tolerance) chords; Douglas-Peucker halves spans, so up to twice that.
    EXPECT_LT(out.size(), 6.0 / std::sqrt(8 * tolerance) * 2 + 2) << tolerance;
    EXPECT_GT(out.size(), 6.0 / std::sqrt(8 * tolerance) * 0.5) << tolerance;
  }
}

TEST(SimplifyPolyline, KeepsAnOrderedSubsequence) {
  const auto pts = helix(3000);
  const auto out = simplifyPolyline(pts, 1e-3);
  size_t at = 0;
  for (const Vec3& q : out) {
    while (at < pts.size() && pts[at] != q) ++at;
    ASSERT_LT(at, pts.size()) << "a point that is not the input's, or out of order";
  }
}

TEST(SimplifyPolyline, ZeroToleranceOrShortInputIsUnchanged) {
  const auto pts = helix(100);
  EXPECT_EQ(simplifyPolyline(pts, 0.0), pts);
  EXPECT_EQ(simplifyPolyline(pts, -1.0), pts);
  const std::vector<Vec3> two = {{0, 0, 0}, {1, 1, 1}};
  EXPECT_EQ(simplifyPolyline(two, 10.0), two);
}

TEST(SimplifyPolyline, ClosedLoopStaysALoop) {
  std::vector<Vec3> loop;
  for (int i = 0; i <= 1000; ++i) {
    const double a = 2 * std::numbers::pi * i / 1000;
    loop.emplace_back(std::cos(a), std::sin(a), 0);
  }
  loop.back() = loop.front();
  const auto out = simplifyPolyline(loop, 1e-3);
  ASSERT_GE(out.size(), 4u);
  EXPECT_EQ(out.front(), out.back());
  double worst = 0;
  for (const Vec3& p : loop) worst = std::max(worst, distanceToPolyline(p, out));
  EXPECT_LE(worst, 1e-3);
  // Even a huge tolerance keeps one point besides the ends.
  EXPECT_EQ(simplifyPolyline(loop, 10.0).size(), 3u);
}

}  // namespace
}  // namespace vfd
