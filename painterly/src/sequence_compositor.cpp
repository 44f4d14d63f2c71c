#include "sequence_compositor.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <type_traits>

#include "stroke_height.hpp"

namespace vfd::painterly::detail {

namespace {

/// Per-thread row buffers.
struct RowScratch {
  std::vector<std::pair<int, int>> intervals, work;
  std::vector<float> cover;  // round brush: coverage of the row, 0 between strokes
};
thread_local RowScratch scratch;

/// The round brush's coverage of row y by one stroke (max over its segments)
/// into scratch.cover, and the intervals where it is > 0.
void roundRow(const SequenceStroke& s, float r, int y, int c0, int c1, int width) {
  if (scratch.cover.size() < static_cast<size_t>(width)) scratch.cover.assign(width, 0.0f);
  float* row = scratch.cover.data();
  const float ro = r + 0.5f, yc = y + 0.5f;
  scratch.work.clear();
  for (int si = s.seg_begin; si < s.seg_end; ++si) {
    const Segment& g = s.segments[si];
    const float dx = g.bx - g.ax, dy = g.by - g.ay, len2 = dx * dx + dy * dy;
    const float inv = len2 > 0 ? 1.0f / len2 : 0.0f;
    // The capsule's x extent on this row (a bound; coverage decides).
    const float ymin = std::min(g.ay, g.by) - ro, ymax = std::max(g.ay, g.by) + ro;
    if (yc < ymin || yc > ymax) continue;
    const int x0 = std::max(c0, static_cast<int>(std::ceil(std::min(g.ax, g.bx) - ro - 0.5f)));
    const int x1 = std::min(c1, static_cast<int>(std::floor(std::max(g.ax, g.bx) + ro - 0.5f)));
    int first = -1, last = -1;
    for (int x = x0; x <= x1; ++x) {
      const float px = x + 0.5f - g.ax, py = yc - g.ay;
      const float u = std::clamp((px * dx + py * dy) * inv, 0.0f, 1.0f);
      const float ex = px - u * dx, ey = py - u * dy;
      const float c = std::clamp(ro - std::sqrt(ex * ex + ey * ey), 0.0f, 1.0f);
      if (c > 0) {
        row[x] = std::max(row[x], c);
        if (first < 0) first = x;
        last = x;
      }
    }
    if (first >= 0) scratch.work.emplace_back(first, last);
  }
  std::sort(scratch.work.begin(), scratch.work.end());
  for (const auto& iv : scratch.work) {
    if (!scratch.intervals.empty() && iv.first <= scratch.intervals.back().second + 1)
      scratch.intervals.back().second = std::max(scratch.intervals.back().second, iv.second);
    else
      scratch.intervals.push_back(iv);
  }
}

/// compositeBand on the canvas colour `rgb` (canvas.rgb or canvas.rgb8).
template <class P>
void compositeBandPixels(P* rgb, const CanvasView& canvas, std::int32_t* zbuffer, int y0, int y1,
                         const SequenceStroke* strokes, const int* order, int count,
                         const StampMask& mask, const SequenceOptions& o) {
  const int W = canvas.width;
  const int R = mask.radius();
  const int keyLimit = R * R;  // keys >= R^2 have mask 0 (squared distance > R^2)
  const int inner = mask.innerKey();
  for (int k = 0; k < count; ++k) {
    const SequenceStroke& s = strokes[order[k]];
    const int ra = std::max(y0, s.box.row_begin), rb = std::min(y1, s.box.row_end);
    if (ra >= rb || s.box.col_end <= s.box.col_begin) continue;
    const double c[3] = {s.color[0], s.color[1], s.color[2]};
    for (int y = ra; y < rb; ++y) {
      scratch.intervals.clear();
      if (o.stamped)
        claimIntervals(s.stamps, R, y, s.box.col_begin, s.box.col_end - 1, scratch.intervals,
                       scratch.work);
      else
        roundRow(s, o.radius, y, s.box.col_begin, s.box.col_end - 1, W);
      const size_t row = static_cast<size_t>(y) * W;
      for (const auto& [xa, xb] : scratch.intervals) {
        for (int x = xa; x <= xb; ++x) {
          const size_t i = row + x;
          P* px = rgb + 3 * i;
          std::uint8_t& fl = canvas.flags[i];
          double a;
          if (o.stamped) {
            if (o.zbuffer) {
              if (zbuffer[i] < s.z) continue;
              zbuffer[i] = s.z;
            }
            // A bare pixel takes the colour whatever the mask is (8 bits).
            if (o.eight_bit && !(fl & kTouched)) {
              for (int ch = 0; ch < 3; ++ch) px[ch] = static_cast<P>(s.color[ch]);
              if (canvas.relief && s.height) canvas.relief[i] = s.height->at(x, y);
              fl |= kTouched | kCovered;
              continue;
            }
            const int key = smallestKey(s.stamps, R, x, y, keyLimit, inner);
            a = key < keyLimit ? mask.value(key) : 0.0;
          } else {
            float& cv = scratch.cover[x];
            const float cover = cv;
            cv = 0.0f;
            if (o.zbuffer) {
              if (zbuffer[i] < s.z) continue;
              zbuffer[i] = s.z;
            }
            a = o.opacity * cover;
          }
          float* relief = canvas.relief && s.height ? canvas.relief + i : nullptr;
          if (o.eight_bit) {
            if (!(fl & kTouched)) {
              for (int ch = 0; ch < 3; ++ch) px[ch] = static_cast<P>(s.color[ch]);
              if (relief) *relief = s.height->at(x, y);
              fl |= kTouched | kCovered;
              continue;
            }
            if (a <= 0) continue;
            const double b = 1 - a;
            for (int ch = 0; ch < 3; ++ch)
              px[ch] = static_cast<P>(
                  static_cast<int>(a * c[ch] + b * static_cast<double>(px[ch])));  // >= 0: floor
          } else if constexpr (std::is_same_v<P, float>) {  // bytes hold 8-bit colour only
            if (a <= 0) continue;
            const float af = static_cast<float>(a);
            for (int ch = 0; ch < 3; ++ch) px[ch] = af * s.color[ch] + (1 - af) * px[ch];
            fl |= kTouched;
          }
          if (relief)
            *relief =
                static_cast<float>(a) * s.height->at(x, y) + static_cast<float>(1 - a) * *relief;
          if (a >= 1) fl |= kCovered;
        }
      }
      // The round brush's row buffer must be all zero for the next stroke:
      // pixels skipped by the z-buffer still hold their coverage.
      if (!o.stamped)
        for (const auto& [xa, xb] : scratch.intervals)
          std::fill(scratch.cover.begin() + xa, scratch.cover.begin() + xb + 1, 0.0f);
    }
  }
}

}  // namespace

void compositeBand(const CanvasView& canvas, std::int32_t* zbuffer, int y0, int y1,
                   const SequenceStroke* strokes, const int* order, int count,
                   const StampMask& mask, const SequenceOptions& o) {
  if (canvas.rgb8)
    compositeBandPixels(canvas.rgb8, canvas, zbuffer, y0, y1, strokes, order, count, mask, o);
  else
    compositeBandPixels(canvas.rgb, canvas, zbuffer, y0, y1, strokes, order, count, mask, o);
}

}  // namespace vfd::painterly::detail
