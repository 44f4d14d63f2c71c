#include "raster.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <limits>

#include "final_pixels.hpp"
#include "stroke_height.hpp"

namespace vfd::painterly::detail {

namespace {

/// Pieces a span is cut into: clamp(ceil(turn / 0.35), 1, 8), turn =
/// acos(c) the angle the control polygon turns by at the span's ends, c its
/// cosine. acos falls monotonically, so the count exceeds j exactly where c
/// is below the smallest float whose count is j or less: those seven
/// thresholds are found once by bisection over the floats, and a span needs
/// comparisons instead of an acos.
class SpanPieces {
 public:
  SpanPieces() {
    for (int j = 1; j <= 7; ++j) {
      std::uint32_t lo = key(-1.0f), hi = key(1.0f);  // count(lo) > j >= count(hi)
      while (hi - lo > 1) {
        const std::uint32_t mid = lo + (hi - lo) / 2;
        (count(fromKey(mid)) <= j ? hi : lo) = mid;
      }
      threshold_[j - 1] = fromKey(hi);
    }
  }
  /// The count for cosine c (1 for a degenerate corner, c = 1).
  int operator()(float c) const {
    int k = 1;
    for (float t : threshold_) k += c < t;
    return k;
  }
  /// The definition the thresholds reproduce.
  static int count(float c) {
    return std::clamp(static_cast<int>(std::ceil(std::acos(c) / 0.35f)), 1, 8);
  }

 private:
  // Floats in an order-preserving unsigned encoding.
  static std::uint32_t key(float f) {
    const std::uint32_t u = std::bit_cast<std::uint32_t>(f);
    return (u & 0x80000000u) ? ~u : (u | 0x80000000u);
  }
  static float fromKey(std::uint32_t k) {
    return std::bit_cast<float>((k & 0x80000000u) ? (k & 0x7FFFFFFFu) : ~k);
  }
  float threshold_[7];
};

}  // namespace

void appendSpline(const Eigen::Vector2f* P, int n, std::vector<Segment>& out) {
  using V = Eigen::Vector2f;
  static const SpanPieces pieces;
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
  // Cosine of the turn from a to b (1 when either vanishes).
  const auto turnCos = [](const V& a, const V& b) {
    const float na = a.norm(), nb = b.norm();
    if (na <= 0 || nb <= 0) return 1.0f;
    return std::clamp(a.dot(b) / (na * nb), -1.0f, 1.0f);
  };
  V prev = P[0];
  float startCos = turnCos(Q(0) - Q(-1), Q(1) - Q(0));
  for (int j = 0; j + 1 < n; ++j) {
    const V q0 = Q(j - 1), q1 = Q(j), q2 = Q(j + 1), q3 = Q(j + 2);
    // Subdivide a span by how much the control polygon turns at its ends
    // (its end's turn is the next span's start).
    const float endCos = turnCos(q2 - q1, q3 - q2);
    const int k = std::max(pieces(startCos), pieces(endCos));
    startCos = endCos;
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

PixelBox strokeBox(const RasterStroke& s, const Segment* segs, int width, int height) {
  float xmin = std::numeric_limits<float>::max(), xmax = std::numeric_limits<float>::lowest();
  float ymin = xmin, ymax = xmax;
  for (int i = s.seg_begin; i < s.seg_end; ++i) {
    xmin = std::min({xmin, segs[i].ax, segs[i].bx});
    xmax = std::max({xmax, segs[i].ax, segs[i].bx});
    ymin = std::min({ymin, segs[i].ay, segs[i].by});
    ymax = std::max({ymax, segs[i].ay, segs[i].by});
  }
  const float ro = s.radius + 0.5f;
  // Pixel y (centre y + 0.5) can be covered when |y + 0.5 - yseg| <= ro; same in x.
  PixelBox b;
  b.row_begin = std::max(0, static_cast<int>(std::ceil(ymin - ro - 0.5f)));
  b.row_end = std::min(height, static_cast<int>(std::floor(ymax + ro - 0.5f)) + 1);
  if (b.row_end < b.row_begin) b.row_end = b.row_begin;
  b.col_begin = std::max(0, static_cast<int>(std::ceil(xmin - ro - 0.5f)));
  b.col_end = std::min(width, static_cast<int>(std::floor(xmax + ro - 0.5f)) + 1);
  if (b.col_end < b.col_begin) b.col_end = b.col_begin;
  return b;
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

constexpr float kFinalT = 1.0f / 4096;

/// Per-thread buffers of the block being composited (reused across blocks).
/// Indices are relative to the block's corner.
struct BlockState {
  std::vector<float> cover;  // rows x cols, all zero between strokes
  std::vector<int> row_min, row_max;
  std::vector<float> gathered;            // rows x cols x 3
  std::vector<float> gathered_height;     // rows x cols (with a height field)
  std::vector<float> trans;               // rows x cols
  std::vector<int> tile_final;            // final pixels per tile
  std::vector<int> tile_size;             // pixels per tile
  std::vector<std::uint64_t> final_bits;  // rows x words: 1 = final pixel
  int words = 0;                          // 64-bit words a row
  int final_pixels = 0;                   // of the block
};

thread_local BlockState block;

}  // namespace

BlockCompositor::BlockCompositor(const CanvasView& canvas, const PixelBox& box, float alpha)
    : canvas_(canvas),
      y0_(box.row_begin),
      y1_(box.row_end),
      x0_(box.col_begin),
      x1_(box.col_end),
      cols_(box.col_end - box.col_begin),
      alpha_(alpha),
      tiles_x_((cols_ + kTile - 1) / kTile) {
  const int rows = y1_ - y0_;
  const size_t n = static_cast<size_t>(rows) * cols_;
  if (block.cover.size() < n) block.cover.assign(n, 0.0f);
  block.row_min.assign(rows, cols_);
  block.row_max.assign(rows, -1);
  block.gathered.assign(3 * n, 0.0f);
  if (canvas.relief) block.gathered_height.assign(n, 0.0f);
  block.trans.assign(n, 1.0f);
  countTilePixels(rows, cols_, tiles_x_, block.tile_size);
  block.tile_final.assign(block.tile_size.size(), 0);
  block.words = (cols_ + 63) / 64;
  block.final_bits.assign(static_cast<size_t>(rows) * block.words, 0);
  block.final_pixels = 0;
}

bool BlockCompositor::tilesFinal(int xa, int xb, int ya, int yb) const {
  return detail::tilesFinal(block.tile_final, block.tile_size, tiles_x_, xa - x0_, xb - x0_,
                            ya - y0_, yb - y0_);
}

bool BlockCompositor::done() const {
  return block.final_pixels == (y1_ - y0_) * cols_;
}

void BlockCompositor::addBelow(const RasterStroke& s, const Segment* segs,
                               const StrokeHeight* height) {
  const int y0 = std::max(y0_, s.row_begin), y1 = std::min(y1_, s.row_end);
  const int c0 = std::max(x0_, s.col_begin), c1 = std::min(x1_, s.col_end);
  if (y1 <= y0 || c1 <= c0 || tilesFinal(c0, c1 - 1, y0, y1 - 1)) return;
  const int cols = cols_, bx = x0_;
  float* cover = block.cover.data();
  int* row_min = block.row_min.data();
  int* row_max = block.row_max.data();
  const float* trans = block.trans.data();

  const float r = s.radius, ro = r + 0.5f, ri = r - 0.5f;
  for (int si = s.seg_begin; si < s.seg_end; ++si) {
    const Segment& g = segs[si];
    const int gy0 = std::max(y0, static_cast<int>(std::ceil(std::min(g.ay, g.by) - ro - 0.5f)));
    const int gy1 =
        std::min(y1 - 1, static_cast<int>(std::floor(std::max(g.ay, g.by) + ro - 0.5f)));
    if (gy1 < gy0) continue;
    const int gx0 = std::max(c0, static_cast<int>(std::ceil(std::min(g.ax, g.bx) - ro - 0.5f)));
    const int gx1 =
        std::min(c1 - 1, static_cast<int>(std::floor(std::max(g.ax, g.bx) + ro - 0.5f)));
    if (gx1 < gx0 || tilesFinal(gx0, gx1, gy0, gy1)) continue;
    const float dx = g.bx - g.ax, dy = g.by - g.ay;
    const float len2 = dx * dx + dy * dy, len = std::sqrt(len2);
    const float inv = len2 > 0 ? 1.0f / len2 : 0.0f;
    for (int y = gy0; y <= gy1; ++y) {
      const std::uint64_t* bits =
          block.final_bits.data() + static_cast<size_t>(y - y0_) * block.words;
      // Skip the row when every pixel the segment could touch on it is final.
      if (allFinal(bits, gx0 - bx, gx1 - bx)) continue;
      const float yc = y + 0.5f;
      float lo, hi;
      if (!capsuleSpan(g, dx, dy, len, ro, yc, lo, hi)) continue;
      // Block-relative span [x0, x1].
      const int x0 = std::max(c0, static_cast<int>(std::ceil(lo - 0.5f))) - bx;
      const int x1 = std::min(c1 - 1, static_cast<int>(std::floor(hi - 0.5f))) - bx;
      if (x1 < x0 || allFinal(bits, x0, x1)) continue;
      int xi0 = x1 + 1, xi1 = x1;  // inner (fully covered) pixels: [xi0, xi1]
      float ilo, ihi;
      if (ri > 0 && capsuleSpan(g, dx, dy, len, ri, yc, ilo, ihi)) {
        xi0 = std::max(x0, static_cast<int>(std::ceil(ilo - 0.5f)) - bx);
        xi1 = std::min(x1, static_cast<int>(std::floor(ihi - 0.5f)) - bx);
        if (xi1 < xi0) xi0 = x1 + 1, xi1 = x1;
      }
      const size_t off = static_cast<size_t>(y - y0_) * cols;
      float* row = cover + off;
      const float* t = trans + off;
      const auto rim = [&](int x) {
        if (row[x] >= 1.0f || t[x] <= kFinalT) return;
        const float px = static_cast<float>(x + bx) + 0.5f - g.ax, py = yc - g.ay;
        const float u = std::clamp((px * dx + py * dy) * inv, 0.0f, 1.0f);
        const float ex = px - u * dx, ey = py - u * dy;
        const float c = std::clamp(ro - std::sqrt(ex * ex + ey * ey), 0.0f, 1.0f);
        row[x] = std::max(row[x], c);
      };
      const int rimEnd = std::min(xi0, x1 + 1);
      for (int x = x0; x < rimEnd; ++x) rim(x);
      for (int x = xi0; x <= xi1; ++x) row[x] = 1.0f;
      for (int x = std::max(xi1 + 1, rimEnd); x <= x1; ++x) rim(x);
      int& mn = row_min[y - y0_];
      int& mx = row_max[y - y0_];
      mn = std::min(mn, x0);
      mx = std::max(mx, x1);
    }
  }

  const float a0 = alpha_;
  for (int y = y0; y < y1; ++y) {
    int& mn = row_min[y - y0_];
    int& mx = row_max[y - y0_];
    if (mx < mn) continue;
    const size_t off = static_cast<size_t>(y - y0_) * cols;
    float* row = cover + off;
    float* t = block.trans.data() + off;
    float* acc = block.gathered.data() + 3 * off;
    float* hacc = height ? block.gathered_height.data() + off : nullptr;
    std::uint8_t* fl = canvas_.flags + static_cast<size_t>(y) * canvas_.width + bx;
    int* tileRow = block.tile_final.data() + static_cast<size_t>((y - y0_) / kTile) * tiles_x_;
    std::uint64_t* bits = block.final_bits.data() + static_cast<size_t>(y - y0_) * block.words;
    for (int x = mn; x <= mx; ++x) {
      const float c = row[x];
      if (c <= 0) continue;
      row[x] = 0.0f;
      fl[x] |= c >= 1.0f ? (kTouched | kCovered) : kTouched;
      if (t[x] <= kFinalT) continue;
      const float a = a0 * c, w = t[x] * a;
      float* p = acc + 3 * x;
      p[0] += w * s.color[0];
      p[1] += w * s.color[1];
      p[2] += w * s.color[2];
      if (hacc) hacc[x] += w * height->at(x + bx, y);
      t[x] *= 1.0f - a;
      if (t[x] <= kFinalT) {
        t[x] = 0.0f;
        fl[x] |= kCovered;
        ++tileRow[x / kTile];
        ++block.final_pixels;
        bits[x >> 6] |= 1ull << (x & 63);
      }
    }
    mn = cols;
    mx = -1;
  }
}

void BlockCompositor::finish() {
  for (int y = y0_; y < y1_; ++y) {
    const size_t off = static_cast<size_t>(y - y0_) * cols_;
    const float* t = block.trans.data() + off;
    const float* acc = block.gathered.data() + 3 * off;
    float* px = canvas_.rgb + (static_cast<size_t>(y) * canvas_.width + x0_) * 3;
    for (int x = 0; x < cols_; ++x)
      for (int k = 0; k < 3; ++k) px[3 * x + k] = acc[3 * x + k] + t[x] * px[3 * x + k];
    if (canvas_.relief) {
      const float* ha = block.gathered_height.data() + off;
      float* h = canvas_.relief + static_cast<size_t>(y) * canvas_.width + x0_;
      for (int x = 0; x < cols_; ++x) h[x] = ha[x] + t[x] * h[x];
    }
  }
}

}  // namespace vfd::painterly::detail
