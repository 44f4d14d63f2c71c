#include "raster.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vfd::painterly::detail {

void appendSpline(const Eigen::Vector2f* P, int n, std::vector<Segment>& out) {
  using V = Eigen::Vector2f;
  if (n <= 0) return;
  if (n == 1) {
    out.push_back({P[0].x(), P[0].y(), P[0].x(), P[0].y()});
    return;
  }
  const auto Q = [&](int i) -> V {
    if (i < 0) return 2 * P[0] - P[1];
    if (i >= n) return 2 * P[n - 1] - P[n - 2];
    return P[i];
  };
  const auto turn = [](const V& a, const V& b) {
    const float na = a.norm(), nb = b.norm();
    if (na <= 0 || nb <= 0) return 0.0f;
    return std::acos(std::clamp(a.dot(b) / (na * nb), -1.0f, 1.0f));
  };
  V prev = P[0];
  for (int j = 0; j + 1 < n; ++j) {
    const V q0 = Q(j - 1), q1 = Q(j), q2 = Q(j + 1), q3 = Q(j + 2);
    // Subdivide a span by how much the control polygon turns at its ends.
    const float a = std::max(turn(q1 - q0, q2 - q1), turn(q2 - q1, q3 - q2));
    const int k = std::clamp(static_cast<int>(std::ceil(a / 0.35f)), 1, 8);
    for (int s = 1; s <= k; ++s) {
      const float t = static_cast<float>(s) / k, t2 = t * t, t3 = t2 * t, u = 1 - t;
      const V p = (u * u * u * q0 + (3 * t3 - 6 * t2 + 4) * q1 +
                   (-3 * t3 + 3 * t2 + 3 * t + 1) * q2 + t3 * q3) /
                  6.0f;
      out.push_back({prev.x(), prev.y(), p.x(), p.y()});
      prev = p;
    }
  }
}

void strokeRows(const RasterStroke& s, const Segment* segs, int height, int& rowBegin,
                int& rowEnd) {
  float ymin = std::numeric_limits<float>::max(), ymax = std::numeric_limits<float>::lowest();
  for (int i = s.segBegin; i < s.segEnd; ++i) {
    ymin = std::min({ymin, segs[i].ay, segs[i].by});
    ymax = std::max({ymax, segs[i].ay, segs[i].by});
  }
  const float ro = s.radius + 0.5f;
  // Row y (centre y + 0.5) can be covered when |y + 0.5 - yseg| <= ro.
  rowBegin = std::max(0, static_cast<int>(std::ceil(ymin - ro - 0.5f)));
  rowEnd = std::min(height, static_cast<int>(std::floor(ymax + ro - 0.5f)) + 1);
  if (rowEnd < rowBegin) rowEnd = rowBegin;
}

namespace {

/// The x interval where the horizontal line y = yc meets the capsule of
/// radius r around segment s (convex, so an interval). False when empty.
inline bool capsuleSpan(const Segment& s, float dx, float dy, float len, float r, float yc,
                        float& lo, float& hi) {
  lo = std::numeric_limits<float>::max();
  hi = std::numeric_limits<float>::lowest();
  const float r2 = r * r;
  const float da = yc - s.ay, ha = r2 - da * da;
  if (ha >= 0) {
    const float h = std::sqrt(ha);
    lo = std::min(lo, s.ax - h);
    hi = std::max(hi, s.ax + h);
  }
  const float db = yc - s.by, hb = r2 - db * db;
  if (hb >= 0) {
    const float h = std::sqrt(hb);
    lo = std::min(lo, s.bx - h);
    hi = std::max(hi, s.bx + h);
  }
  if (len > 1e-6f && dy != 0) {
    const float nx = -dy / len * r, ny = dx / len * r;
    for (float sg : {1.0f, -1.0f}) {
      const float py = s.ay + sg * ny, qy = s.by + sg * ny;
      if ((py - yc) * (qy - yc) <= 0) {
        const float t = (yc - py) / (qy - py);
        const float x = s.ax + sg * nx + t * dx;
        lo = std::min(lo, x);
        hi = std::max(hi, x);
      }
    }
  }
  return lo <= hi;
}

struct Scratch {
  std::vector<float> cover;  // rows x width, kept all zero between strokes
  std::vector<int> rowMin, rowMax;
  int width = 0;
  void ensure(int rows, int w) {
    if (width != w || static_cast<int>(rowMin.size()) < rows) {
      width = w;
      cover.assign(static_cast<size_t>(rows) * w, 0.0f);
      rowMin.assign(rows, w);
      rowMax.assign(rows, -1);
    }
  }
};

}  // namespace

void paintStroke(const RasterStroke& s, const Segment* segs, float alpha, int y0, int y1,
                 const CanvasView& canvas) {
  y0 = std::max(y0, s.rowBegin);
  y1 = std::min(y1, s.rowEnd);
  if (y1 <= y0) return;
  const int W = canvas.width;
  thread_local Scratch scratch;
  scratch.ensure(y1 - y0, W);
  float* cover = scratch.cover.data();
  int* rowMin = scratch.rowMin.data();
  int* rowMax = scratch.rowMax.data();

  const float r = s.radius, ro = r + 0.5f, ri = r - 0.5f;
  for (int si = s.segBegin; si < s.segEnd; ++si) {
    const Segment& g = segs[si];
    const float dx = g.bx - g.ax, dy = g.by - g.ay;
    const float len2 = dx * dx + dy * dy, len = std::sqrt(len2);
    const float inv = len2 > 0 ? 1.0f / len2 : 0.0f;
    const int gy0 = std::max(y0, static_cast<int>(std::ceil(std::min(g.ay, g.by) - ro - 0.5f)));
    const int gy1 = std::min(y1 - 1, static_cast<int>(std::floor(std::max(g.ay, g.by) + ro - 0.5f)));
    for (int y = gy0; y <= gy1; ++y) {
      const float yc = y + 0.5f;
      float lo, hi;
      if (!capsuleSpan(g, dx, dy, len, ro, yc, lo, hi)) continue;
      const int x0 = std::max(0, static_cast<int>(std::ceil(lo - 0.5f)));
      const int x1 = std::min(W - 1, static_cast<int>(std::floor(hi - 0.5f)));
      if (x1 < x0) continue;
      int xi0 = x1 + 1, xi1 = x1;  // inner (fully covered) pixels: [xi0, xi1]
      float ilo, ihi;
      if (ri > 0 && capsuleSpan(g, dx, dy, len, ri, yc, ilo, ihi)) {
        xi0 = std::max(x0, static_cast<int>(std::ceil(ilo - 0.5f)));
        xi1 = std::min(x1, static_cast<int>(std::floor(ihi - 0.5f)));
        if (xi1 < xi0) xi0 = x1 + 1, xi1 = x1;
      }
      float* row = cover + static_cast<size_t>(y - y0) * W;
      const auto rim = [&](int x) {
        const float px = x + 0.5f - g.ax, py = yc - g.ay;
        const float t = std::clamp((px * dx + py * dy) * inv, 0.0f, 1.0f);
        const float ex = px - t * dx, ey = py - t * dy;
        const float c = std::clamp(ro - std::sqrt(ex * ex + ey * ey), 0.0f, 1.0f);
        row[x] = std::max(row[x], c);
      };
      const int rimEnd = std::min(xi0, x1 + 1);
      for (int x = x0; x < rimEnd; ++x) rim(x);
      for (int x = xi0; x <= xi1; ++x) row[x] = 1.0f;
      for (int x = std::max(xi1 + 1, rimEnd); x <= x1; ++x) rim(x);
      int& mn = rowMin[y - y0];
      int& mx = rowMax[y - y0];
      mn = std::min(mn, x0);
      mx = std::max(mx, x1);
    }
  }

  for (int y = y0; y < y1; ++y) {
    int& mn = rowMin[y - y0];
    int& mx = rowMax[y - y0];
    if (mx < mn) continue;
    float* row = cover + static_cast<size_t>(y - y0) * W;
    float* px = canvas.rgb + (static_cast<size_t>(y) * W) * 3;
    std::uint8_t* fl = canvas.flags + static_cast<size_t>(y) * W;
    for (int x = mn; x <= mx; ++x) {
      const float c = row[x];
      if (c <= 0) continue;
      const float a = alpha * c;
      float* p = px + 3 * x;
      p[0] += a * (s.color[0] - p[0]);
      p[1] += a * (s.color[1] - p[1]);
      p[2] += a * (s.color[2] - p[2]);
      fl[x] |= c >= 1.0f ? (kTouched | kCovered) : kTouched;
      row[x] = 0.0f;
    }
    mn = W;
    mx = -1;
  }
}

}  // namespace vfd::painterly::detail
