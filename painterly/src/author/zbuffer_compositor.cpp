#include "zbuffer_compositor.hpp"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <limits>

#include "../final_pixels.hpp"
#include "../stroke_height.hpp"
#include "stamp_key_lanes.hpp"

namespace vfd::painterly::detail {

/// A stroke found at a pixel: its colour and its mask key there (kFull: mask
/// 1, the pixel is final), linked to the one found before it (a later cell).
/// Outside the unnamed namespace: ZBufferCompositor::State, which has linkage,
/// holds it.
struct ZBufferCompositor::Found {
  float color[3];
  int key;
  int next;
  const StrokeHeight* height;  // with a height field
};

namespace {

constexpr int kFull = -1;

}  // namespace

/// Per-thread state of the block being composited (indices relative to the
/// block's corner).
struct ZBufferCompositor::State {
  std::vector<std::int32_t> bound;  // smallest rank seen per pixel
  std::vector<std::int32_t> head;   // last stroke found per pixel (-1: none)
  std::vector<Found> found;
  std::vector<int> tile_final, tile_size;
  std::vector<std::uint64_t> final_bits;
  std::vector<std::uint64_t> stamp_row_bits;  // per stamp row: its squares' columns
  std::vector<std::uint64_t> claim_bits;      // one pixel row's claim
  std::vector<int> hull;                      // sliding hulls of stamp rows
  // The stroke's runs of stamp row KeyRows::base + t, for the keys (add()):
  // key_runs[key_row_start[t], key_row_start[t + 1]), as KeyRows holds them.
  std::vector<std::int32_t> key_row_start;
  std::vector<StampRun> key_runs;
  int words = 0, final_pixels = 0;
};
ZBufferCompositor::State& ZBufferCompositor::threadState() {
  // Reached once per compositor (z_): every access to a thread_local of a
  // position-independent library is a call.
  thread_local State state;
  return state;
}

ZBufferCompositor::ZBufferCompositor(const CanvasView& canvas, const PixelBox& box,
                                     const StampMask& mask, const ZBufferOptions& options)
    : canvas_(canvas),
      mask_(mask),
      z_(threadState()),
      y0_(box.row_begin),
      y1_(box.row_end),
      x0_(box.col_begin),
      x1_(box.col_end),
      cols_(box.col_end - box.col_begin),
      tiles_x_((cols_ + kTile - 1) / kTile),
      direct_radius_(options.direct_radius) {
  assert(cols_ <= kKeyColumns);
  State& z = z_;
  const int rows = y1_ - y0_;
  const size_t n = static_cast<size_t>(rows) * cols_;
  z.bound.assign(n, std::numeric_limits<std::int32_t>::max());
  z.head.assign(n, -1);
  z.found.clear();
  countTilePixels(rows, cols_, tiles_x_, z.tile_size);
  z.tile_final.assign(z.tile_size.size(), 0);
  z.words = (cols_ + 63) / 64;
  z.claim_bits.assign(z.words, 0);
  z.final_bits.assign(static_cast<size_t>(rows) * z.words, 0);
  z.final_pixels = 0;
}

bool ZBufferCompositor::tilesFinal(int xa, int xb, int ya, int yb) const {
  const State& z = z_;
  return detail::tilesFinal(z.tile_final, z.tile_size, tiles_x_, xa - x0_, xb - x0_, ya - y0_,
                            yb - y0_);
}

bool ZBufferCompositor::done() const {
  return z_.final_pixels == (y1_ - y0_) * cols_;
}

void ZBufferCompositor::add(const SequenceStroke& s, std::int32_t rank) {
  State& z = z_;
  const int ya = std::max(y0_, s.box.row_begin), yb = std::min(y1_, s.box.row_end);
  const int xa = std::max(x0_, s.box.col_begin), xb = std::min(x1_, s.box.col_end);
  if (ya >= yb || xa >= xb || tilesFinal(xa, xb - 1, ya, yb - 1)) return;
  const int R = mask_.radius();
  const int keyLimit = R * R;  // keys >= R^2 have mask 0
  // With opacity 1 the mask is 1 up to innerKey; below 1 nothing is final.
  const int inner = mask_.value(0) >= 1 ? mask_.innerKey() : -1;
  const StampRows& sr = s.stamps.rows;
  const int r0 = std::max(sr.y_min, ya - R + 1), r1 = std::min(sr.y_max, yb - 1 + R);
  if (r0 > r1) return;
  const int words = z.words;
  // A pixel's key is smallestKey's, eight neighbouring pixels at a time
  // (stamp_key_lanes.hpp), its rows read from a table (keyRowsOf) of the
  // stamp rows that can hold a pixel of rows [y, yb), [y - R + 1, yb + R - 2]:
  // per pixel and row no check of the stroke's rows, no 16-bit row decoding,
  // no run index. Built on the first pixel that needs a key, in row y (most
  // strokes show at no pixel of most blocks they reach; both claim loops go
  // down the rows, so no later key reads a row above y - R + 1).
  KeyRows keyRows;
  bool keyRowsBuilt = false;
  // The pixels of word w of block row ry in `claim`: a stroke shows where its
  // cell comes before every stroke of smaller z seen there. Inlined into every
  // claim loop: called once per word it reloaded its captures every time
  // (about 2.5% of a painting's instructions).
  const auto visit = [&](int y, int ry, int w, std::uint64_t claim) __attribute__((always_inline)) {
    std::uint64_t* bits = z.final_bits.data() + static_cast<size_t>(ry) * words;
    const size_t off = static_cast<size_t>(ry) * cols_;
    // The pixels where the stroke shows (its rank lowers the bound).
    std::uint64_t shows = 0;
    for (std::uint64_t m = claim & ~bits[w]; m; m &= m - 1) {
      const int c = __builtin_ctzll(m);
      std::int32_t& b = z.bound[off + (w << 6) + c];
      if (rank >= b) continue;
      b = rank;
      shows |= 1ull << c;
    }
    if (!shows) return;
    if (!keyRowsBuilt) {
      keyRows =
          keyRowsOf(s.stamps, y - R + 1, (yb - y) + 2 * R - 2, x0_, z.key_row_start, z.key_runs);
      keyRowsBuilt = true;
    }
    const KeyRows rows = keyRows;  // a copy: its fields stay in registers
    // Eight pixels from the first that shows, then on from the next.
    while (shows) {
      const int g = __builtin_ctzll(shows);
      const unsigned lanes = static_cast<unsigned>(shows >> g) & 0xFFu;
      shows &= g <= 56 ? ~(0xFFull << g) : 0;
      int keys[8];
      smallestKeys8(rows, R, (w << 6) + g, y, keyLimit, inner, lanes, keys);
      for (unsigned l = lanes; l; l &= l - 1) {
        const int lane = __builtin_ctz(l), bx = (w << 6) + g + lane;
        const int x = x0_ + bx;
        const int key = keys[lane];
        const bool full = key <= inner;
        // A mask of 0 only matters on a bare pixel (which takes the colour).
        if (!full && key >= keyLimit &&
            (canvas_.flags[static_cast<size_t>(y) * canvas_.width + x] & kTouched))
          continue;
        std::int32_t& h = z.head[off + bx];
        z.found.push_back({{s.color[0], s.color[1], s.color[2]}, full ? kFull : key, h, s.height});
        h = static_cast<std::int32_t>(z.found.size() - 1);
        if (full) {
          bits[w] |= 1ull << (bx & 63);
          ++z.tile_final[static_cast<unsigned>(ry) / kTile * tiles_x_ +
                         static_cast<unsigned>(bx) / kTile];
          ++z.final_pixels;
        }
      }
    }
  };
  if (sr.simple) {
    // One interval per row: the stamp rows [y - R + 1, y + R] reach row y
    // and their squares meet, so their hulls, widened, give the claim. The
    // hull of those 2R rows: directly, or for brushes wider than
    // direct_radius_ (ZBufferOptions) a sliding minimum and maximum, van Herk /
    // Gil-Werman (prefix and suffix extremes within blocks of 2R rows), over
    // padded index t = q - (ya - R + 1).
    const int L = 2 * R, rows = yb - ya, T = rows + L - 1, base = ya - R + 1;
    const bool sliding = R > direct_radius_;
    int *preLo = nullptr, *preHi = nullptr, *sufLo = nullptr, *sufHi = nullptr;
    if (sliding) {
      z.hull.resize(static_cast<size_t>(4) * T);
      preLo = z.hull.data(), preHi = preLo + T, sufLo = preHi + T, sufHi = sufLo + T;
      const auto rowAt = [&](int t, int& lo, int& hi) {
        const int q = base + t;
        if (q < r0 || q > r1) {
          lo = StampRow::kEmptyX0, hi = StampRow::kEmptyX1;
          return;
        }
        const StampRow h = s.stamps.at(q - sr.y_min);
        lo = h.x0, hi = h.x1;
      };
      // phase: t mod L, counted (a division per row cost more than the hull).
      for (int t = 0, phase = 0; t < T; ++t, phase = phase + 1 == L ? 0 : phase + 1) {
        int lo, hi;
        rowAt(t, lo, hi);
        if (phase != 0) lo = std::min(lo, preLo[t - 1]), hi = std::max(hi, preHi[t - 1]);
        preLo[t] = lo, preHi[t] = hi;
      }
      for (int t = T - 1, phase = (T - 1) % L; t >= 0;
           --t, phase = phase == 0 ? L - 1 : phase - 1) {
        int lo, hi;
        rowAt(t, lo, hi);
        if (phase != L - 1 && t + 1 < T)
          lo = std::min(lo, sufLo[t + 1]), hi = std::max(hi, sufHi[t + 1]);
        sufLo[t] = lo, sufHi[t] = hi;
      }
    }
    for (int y = ya; y < yb; ++y) {
      const int ry = y - y0_;
      const std::uint64_t* bits = z.final_bits.data() + static_cast<size_t>(ry) * words;
      if (allFinal(bits, xa - x0_, xb - 1 - x0_)) continue;
      int lo = std::numeric_limits<int>::max(), hi = std::numeric_limits<int>::min();
      if (sliding) {
        const int t = y - ya;  // the window is t .. t + L - 1
        lo = std::min(sufLo[t], preLo[t + L - 1]);
        hi = std::max(sufHi[t], preHi[t + L - 1]);
      } else {
        for (int q = std::max(r0, y - R + 1); q <= std::min(r1, y + R); ++q) {
          const StampRow h = s.stamps.at(q - sr.y_min);
          lo = std::min(lo, h.x0);  // an empty row has x0 > x1: no effect on the hull
          hi = std::max(hi, h.x1);
        }
      }
      lo = std::max(xa, lo - R) - x0_;
      hi = std::min(xb - 1, hi + R - 1) - x0_;
      if (lo > hi) continue;
      for (int w = lo >> 6; w <= (hi >> 6); ++w) {
        std::uint64_t m = ~0ull;
        if (w == (lo >> 6)) m &= ~0ull << (lo & 63);
        if (w == (hi >> 6)) m &= ~0ull >> (63 - (hi & 63));
        visit(y, ry, w, m);
      }
    }
    return;
  }
  // Otherwise the squares column by column, for each stamp row that reaches
  // rows [ya, yb) (stamp row q reaches rows [q - R, q + R - 1]), ORed over the
  // 2R stamp rows of each pixel row: directly, or for brushes wider than
  // direct_radius_ (van Herk / Gil-Werman: prefix and suffix ORs within blocks
  // of 2R rows). Only the words of columns [xa, xb).
  const int wa = (xa - x0_) >> 6, wb = (xb - 1 - x0_) >> 6, nw = wb - wa + 1;
  // Padded index t = q - (ya - R + 1): row y reads t in [y - ya, y - ya + 2R).
  const int L = 2 * R, rows = yb - ya, T = rows + L - 1, base = ya - R + 1;
  const bool direct = R <= direct_radius_;  // see ZBufferOptions
  z.stamp_row_bits.assign(static_cast<size_t>(direct ? 1 : 3) * T * nw, 0);
  std::uint64_t* rm = z.stamp_row_bits.data();
  std::uint64_t* pre = rm + static_cast<size_t>(T) * nw;
  std::uint64_t* suf = pre + static_cast<size_t>(T) * nw;
  for (int q = r0; q <= r1; ++q) {
    const StampRow h = s.stamps.at(q - sr.y_min);
    if (h.x0 > h.x1) continue;
    std::uint64_t* row = rm + static_cast<size_t>(q - base) * nw;
    const auto add = [&](int x0, int x1) {
      const int a = std::max(xa, x0 - R), b = std::min(xb - 1, x1 + R - 1);
      if (a <= b) setBits(row, a - x0_ - 64 * wa, b - x0_ - 64 * wa);
    };
    const int i = q - sr.y_min;
    if (s.stamps.keptRuns(i) == 0) {
      add(h.x0, h.x1);  // one run: the hull
    } else {
      for (int k = s.stamps.first[i]; k < s.stamps.first[i + 1]; ++k)
        add(s.stamps.runs[k].x0, s.stamps.runs[k].x1);
    }
  }
  if (direct) {
    for (int y = ya; y < yb; ++y) {
      const int ry = y - y0_;
      const std::uint64_t* bits = z.final_bits.data() + static_cast<size_t>(ry) * words;
      if (allFinal(bits, xa - x0_, xb - 1 - x0_)) continue;
      const std::uint64_t* m = rm + static_cast<size_t>(y - ya) * nw;
      if (nw == 1) {  // most strokes: one word, the 2R rows' words consecutive
        std::uint64_t claim = 0;
        for (int k = 0; k < L; ++k) claim |= m[k];
        visit(y, ry, wa, claim);
        continue;
      }
      for (int w = 0; w < nw; ++w) {
        std::uint64_t claim = 0;
        for (int k = 0; k < L; ++k) claim |= m[static_cast<size_t>(k) * nw + w];
        visit(y, ry, wa + w, claim);
      }
    }
    return;
  }
  for (int t = 0, phase = 0; t < T; ++t, phase = phase + 1 == L ? 0 : phase + 1) {
    const std::uint64_t* m = rm + static_cast<size_t>(t) * nw;
    std::uint64_t* p = pre + static_cast<size_t>(t) * nw;
    for (int w = 0; w < nw; ++w) p[w] = (phase ? p[w - nw] : 0) | m[w];
  }
  for (int t = T - 1; t >= 0; --t) {
    const std::uint64_t* m = rm + static_cast<size_t>(t) * nw;
    std::uint64_t* q = suf + static_cast<size_t>(t) * nw;
    const bool blockEnd = (t + 1) % L == 0 || t + 1 == T;
    for (int w = 0; w < nw; ++w) q[w] = (blockEnd ? 0 : q[w + nw]) | m[w];
  }
  for (int y = ya; y < yb; ++y) {
    const int ry = y - y0_;
    const std::uint64_t* bits = z.final_bits.data() + static_cast<size_t>(ry) * words;
    if (allFinal(bits, xa - x0_, xb - 1 - x0_)) continue;
    const int t = y - ya;
    const std::uint64_t* a = suf + static_cast<size_t>(t) * nw;
    const std::uint64_t* b = pre + static_cast<size_t>(t + L - 1) * nw;
    for (int w = 0; w < nw; ++w) visit(y, ry, wa + w, a[w] | b[w]);
  }
}

void ZBufferCompositor::finish() {
  // Without a height field (the common case) no relief per pixel at all.
  if (canvas_.rgb8)
    canvas_.relief ? finishPixels<std::uint8_t, true>(canvas_.rgb8)
                   : finishPixels<std::uint8_t, false>(canvas_.rgb8);
  else
    canvas_.relief ? finishPixels<float, true>(canvas_.rgb)
                   : finishPixels<float, false>(canvas_.rgb);
}

template <class P, bool kRelief>
void ZBufferCompositor::finishPixels(P* rgb) {
  const State& z = z_;
  const int R = mask_.radius();
  const int keyLimit = R * R;
  for (int y = y0_; y < y1_; ++y) {
    const size_t off = static_cast<size_t>(y - y0_) * cols_;
    for (int bx = 0; bx < cols_; ++bx) {
      int f = z.head[off + bx];
      if (f < 0) continue;
      const size_t i = static_cast<size_t>(y) * canvas_.width + x0_ + bx;
      P* px = rgb + 3 * i;
      std::uint8_t& fl = canvas_.flags[i];
      float* relief = kRelief ? canvas_.relief + i : nullptr;
      const int x = x0_ + bx;
      // The list runs from the earliest cell (painted first) to the latest.
      for (; f >= 0; f = z.found[f].next) {
        const Found& r = z.found[f];
        const float h = kRelief && r.height ? r.height->at(x, y) : 0.0f;
        if (!(fl & kTouched)) {
          for (int ch = 0; ch < 3; ++ch) px[ch] = static_cast<P>(r.color[ch]);
          if (kRelief) *relief = h;
          fl |= kTouched | kCovered;
          continue;
        }
        const double a = r.key == kFull ? 1.0 : r.key < keyLimit ? mask_.value(r.key) : 0.0;
        if (a <= 0) continue;
        if (a >= 1) {
          for (int ch = 0; ch < 3; ++ch) px[ch] = static_cast<P>(r.color[ch]);
          if (kRelief) *relief = h;
          fl |= kCovered;
          continue;
        }
        const double b = 1 - a;
        for (int ch = 0; ch < 3; ++ch)
          px[ch] = static_cast<P>(
              static_cast<int>(a * r.color[ch] + b * static_cast<double>(px[ch])));  // >= 0: floor
        if (kRelief) *relief = static_cast<float>(a) * h + static_cast<float>(b) * *relief;
      }
    }
  }
}

}  // namespace vfd::painterly::detail
