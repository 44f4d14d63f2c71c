#include "stamp_brush.hpp"
#include "vfd/core/utilities/rotation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>

namespace vfd::painterly::detail {

namespace {

using V = Eigen::Vector2d;

/// The author's stopping test of the subdivision (see authorLimitCurve).
bool limitDone(const std::vector<V>& l) {
  if (l.size() < 3) return true;
  // The first direction, the one true atan2, is read only by the second
  // segment's test, and only when that segment is long: computed then.
  double lastTheta = 0;
  for (size_t i = 2; i < l.size(); ++i) {
    const double dx = l[i].x() - l[i - 1].x(), dy = l[i].y() - l[i - 1].y();
    // atan2(dy, dy): pi/4, -3pi/4 or 0 (dy is never -0 here).
    const double theta = dy > 0 ? kPi / 4 : dy < 0 ? -3 * kPi / 4 : 0.0;
    if (dx >= 2 || dy >= 2) {
      if (i == 2) lastTheta = std::atan2(l[1].y() - l[0].y(), l[1].x() - l[0].x());
      // fmod(d, pi) is d itself below pi (exactly): the libm call only above.
      const double d = std::fabs(theta - lastTheta);
      const double diff = d < kPi ? d : std::fmod(d, kPi);
      if (diff > 0.1) return false;
    }
    lastTheta = theta;
  }
  return true;
}

}  // namespace

void authorLimitCurve(const V* P, int n, std::vector<V>& out, std::vector<V>& scratch,
                      int maxRounds) {
  out.assign(P, P + n);
  // A round inserts the midpoints and smooths every inner point with 1/4,
  // 1/2, 1/4 of its neighbours on the refined polygon; written in one pass
  // from the old points (the same expressions on the same values).
  const auto smooth = [](const V& a, const V& b, const V& c) {
    return V(a.x() * 0.25 + b.x() * 0.5 + c.x() * 0.25, a.y() * 0.25 + b.y() * 0.5 + c.y() * 0.25);
  };
  for (int round = 0; round < maxRounds && !limitDone(out); ++round) {
    scratch.swap(out);  // scratch: the old points
    const size_t m = scratch.size();
    out.resize(2 * m - 1);
    const V* p = scratch.data();
    V* o = out.data();
    o[0] = p[0];
    V before = p[0];  // the midpoint left of p[k] (unused at k = 0)
    for (size_t k = 0; k + 1 < m; ++k) {
      const V mid((p[k].x() + p[k + 1].x()) / 2, (p[k].y() + p[k + 1].y()) / 2);
      if (k > 0) o[2 * k] = smooth(before, p[k], mid);
      o[2 * k + 1] = smooth(p[k], mid, p[k + 1]);
      before = mid;
    }
    o[2 * m - 2] = p[m - 1];
  }
}

namespace {

/// Calls f(x, y) for the stamp points of a limit curve, in order (with
/// repeats: appendStamps drops consecutive ones).
template <class F>
void forEachStamp(const V* limit, int n, F&& f) {
  if (n <= 0) return;
  if (n == 1) {
    f(static_cast<int>(limit[0].x()), static_cast<int>(limit[0].y()));
    return;
  }
  for (int i = 0; i + 1 < n; ++i) {
    const int x1 = static_cast<int>(limit[i].x()), y1 = static_cast<int>(limit[i].y());
    const int x2 = static_cast<int>(limit[i + 1].x()), y2 = static_cast<int>(limit[i + 1].y());
    if (x1 == x2) {
      for (int y = std::min(y1, y2); y <= std::max(y1, y2); ++y) f(x1, y);
      continue;
    }
    const bool forward = x1 < x2;
    const int xa = forward ? x1 : x2, xb = forward ? x2 : x1;
    const int ya = forward ? y1 : y2, yb = forward ? y2 : y1;
    const double m = (static_cast<double>(yb) - ya) / (xb - xa);
    double y = ya;
    for (int x = xa; x <= xb; ++x) {
      f(x, static_cast<int>(y));
      y += m;
    }
  }
}

}  // namespace

void appendStamps(const V* limit, int n, std::vector<Stamp>& out) {
  forEachStamp(limit, n, [&](int x, int y) {
    if (!out.empty() && out.back().x == x && out.back().y == y) return;
    out.push_back({x, y});
  });
}

namespace {

/// Row i of a stroke's table: its hull [x0, x1], or a row without stamps
/// (x0 > x1), as 16-bit offsets from x_min when table16 is given.
void setStampRow(StampRow16* table16, StampRow* table, int x_min, int i, int x0, int x1) {
  if (x0 > x1) {
    if (table16)
      table16[i] = StampRow16{};
    else
      table[i] = StampRow{};
  } else if (table16) {
    table16[i] = {static_cast<std::uint16_t>(x0 - x_min), static_cast<std::uint16_t>(x1 - x_min)};
  } else {
    table[i] = {x0, x1};
  }
}

/// Takes the row table of the stroke whose bounds view.rows holds from `out`
/// (16-bit offsets where its columns allow), empties scratch.runs, sizes
/// scratch.first and starts view.rows.simple as true. Returns the table (one
/// of the two pointers is null), for setStampRow.
std::pair<StampRow16*, StampRow*> startStampTable(StampStrokeView& view, StampScratch& scratch,
                                                  const StampWriters& out) {
  const StampRows& r = view.rows;
  const size_t rows = static_cast<size_t>(r.y_max - r.y_min + 1);
  const bool narrow = static_cast<long long>(r.x_max) - r.x_min <= StampRow16::kMaxOffset;
  StampRow16* table16 = narrow ? out.rows16->take(rows) : nullptr;
  StampRow* table = narrow ? nullptr : out.rows->take(rows);
  view.row16 = table16;
  view.row = table;
  scratch.runs.clear();
  scratch.first.resize(rows + 1);
  view.rows.simple = true;
  return {table16, table};
}

/// Closes the runs of a stroke's `rows` rows (scratch.runs, scratch.first)
/// and, when some row has several, keeps them in `out` for the view.
void keepStampRuns(StampStrokeView& view, StampScratch& scratch, int rows,
                   const StampWriters& out) {
  std::vector<StampRun>& runs = scratch.runs;
  std::vector<std::int32_t>& first = scratch.first;
  first[rows] = static_cast<std::int32_t>(runs.size());
  if (runs.empty()) return;
  StampRun* keptRuns = out.runs->take(runs.size());
  std::copy(runs.begin(), runs.end(), keptRuns);
  std::int32_t* keptFirst = out.first->take(first.size());
  std::copy(first.begin(), first.end(), keptFirst);
  view.runs = keptRuns;
  view.first = keptFirst;
}

/// The stroke's tables from a bitmap of its box (view.rows holds its bounds;
/// row i of the bitmap, `words` words, is stamp row y_min + i; bits past the
/// box's last column are clear): each row's runs read off as runs of set
/// bits. The same tables and flags as the sorted path, decision for decision.
StampStrokeView rowsFromBits(const std::uint64_t* bits, int words, StampScratch& scratch,
                             int radius, const StampWriters& out, StampStrokeView view) {
  StampRows& r = view.rows;
  const int rows = r.y_max - r.y_min + 1;
  // Not a structured binding: the lambdas below use them (clang 14 cannot).
  const std::pair<StampRow16*, StampRow*> tables = startStampTable(view, scratch, out);
  StampRow16* const table16 = tables.first;
  StampRow* const table = tables.second;
  std::vector<StampRun>& runs = scratch.runs;
  std::vector<std::int32_t>& first = scratch.first;
  int prevX0 = 0, prevX1 = 0;
  bool havePrev = false;
  // The runs (a, z) of a row in order, then its hull and the simple tests.
  const auto runOf = [&](int a, int z, size_t rowRuns, int& x0, int& x1, int& count) {
    if (count == 0) {
      x0 = a;
    } else {
      if (a - x1 > 2 * radius) r.simple = false;
      if (runs.size() == rowRuns) runs.push_back({x0, x1});  // the first run, deferred
      runs.push_back({a, z});
    }
    x1 = z;
    ++count;
  };
  const auto closeRow = [&](int i, int x0, int x1, int count) {
    if (count == 0) {
      setStampRow(table16, table, r.x_min, i, 1, 0);
      return;
    }
    setStampRow(table16, table, r.x_min, i, x0, x1);
    // Consecutive rows' squares must meet too.
    if (havePrev && (x0 > prevX1 + 2 * radius || prevX0 > x1 + 2 * radius)) r.simple = false;
    prevX0 = x0, prevX1 = x1, havePrev = true;
  };
  if (words == 1) {
    // One word a row (most strokes): the runs' first and last columns are
    // the bits that start and end runs of set bits.
    for (int i = 0; i < rows; ++i) {
      first[i] = static_cast<std::int32_t>(runs.size());
      const std::uint64_t b = bits[i];
      int x0 = 0, x1 = 0, count = 0;
      std::uint64_t starts = b & ~(b << 1), ends = b & ~(b >> 1);
      const size_t rowRuns = runs.size();
      for (; starts; starts &= starts - 1, ends &= ends - 1)
        runOf(r.x_min + __builtin_ctzll(starts), r.x_min + __builtin_ctzll(ends), rowRuns, x0, x1,
              count);
      closeRow(i, x0, x1, count);
    }
    keepStampRuns(view, scratch, rows, out);
    return view;
  }
  const int end = words << 6;
  for (int i = 0; i < rows; ++i) {
    first[i] = static_cast<std::int32_t>(runs.size());
    const std::uint64_t* b = bits + static_cast<size_t>(i) * words;
    // The first bit >= p that is set (flip = 0) or clear (flip = ~0), else `end`.
    const auto next = [&](int p, std::uint64_t flip) {
      int w = p >> 6;
      if (w >= words) return end;
      std::uint64_t m = (b[w] ^ flip) & (~0ull << (p & 63));
      while (!m) {
        if (++w == words) return end;
        m = b[w] ^ flip;
      }
      return (w << 6) + __builtin_ctzll(m);
    };
    const size_t rowRuns = runs.size();
    int x0 = 0, x1 = 0, count = 0;
    for (int p = next(0, 0); p < end;) {
      const int e = next(p, ~0ull) - 1;  // the run's last column
      runOf(r.x_min + p, r.x_min + e, rowRuns, x0, x1, count);
      p = next(e + 1, 0);
    }
    closeRow(i, x0, x1, count);
  }
  keepStampRuns(view, scratch, rows, out);
  return view;
}

/// buildStampRows through a bitmap of the stroke's box (view.rows holds its
/// bounds): one bit per stamp, then rowsFromBits, in place of sorting.
StampStrokeView bitmapStampRows(const std::vector<Stamp>& stamps, StampScratch& scratch, int radius,
                                const StampWriters& out, StampStrokeView view) {
  const StampRows& r = view.rows;
  const int rows = r.y_max - r.y_min + 1;
  const int words = ((r.x_max - r.x_min) >> 6) + 1;
  std::vector<std::uint64_t>& bits = scratch.bits;
  bits.assign(static_cast<size_t>(rows) * words, 0);
  for (const Stamp& s : stamps) {
    const int dx = s.x - r.x_min;
    bits[static_cast<size_t>(s.y - r.y_min) * words + (dx >> 6)] |= 1ull << (dx & 63);
  }
  return rowsFromBits(bits.data(), words, scratch, radius, out, view);
}

}  // namespace

StampStrokeView buildStampRows(std::vector<Stamp>& stamps, StampScratch& scratch, int radius,
                               const StampWriters& out) {
  StampStrokeView view;
  StampRows& r = view.rows;
  if (stamps.empty()) return view;  // no rows: y_max < y_min
  r.y_min = r.y_max = stamps.front().y;
  r.x_min = r.x_max = stamps.front().x;
  for (const Stamp& s : stamps) {
    r.y_min = std::min(r.y_min, s.y), r.y_max = std::max(r.y_max, s.y);
    r.x_min = std::min(r.x_min, s.x), r.x_max = std::max(r.x_max, s.x);
  }
  const int rows = r.y_max - r.y_min + 1;
  const long long words = ((static_cast<long long>(r.x_max) - r.x_min) >> 6) + 1;
  if (rows * words <= scratch.max_bitmap_words)
    return bitmapStampRows(stamps, scratch, radius, out, view);
  // Counting sort by row (rows span a few radii), then by column within a row
  // (a path's stamps come nearly sorted there).
  std::vector<std::int32_t>& start = scratch.counts;
  start.assign(static_cast<size_t>(rows) + 1, 0);
  for (const Stamp& s : stamps) ++start[s.y - r.y_min + 1];
  for (int i = 0; i < rows; ++i) start[i + 1] += start[i];
  std::vector<Stamp>& sorted = scratch.stamps;
  sorted.resize(stamps.size());
  {
    std::vector<std::int32_t>& cursor = scratch.first;  // borrowed until the runs
    cursor.assign(start.begin(), start.end());
    for (const Stamp& s : stamps) sorted[cursor[s.y - r.y_min]++] = s;
  }
  const auto [table16, table] = startStampTable(view, scratch, out);
  std::vector<StampRun>& runs = scratch.runs;
  std::vector<std::int32_t>& first = scratch.first;
  int prevX0 = 0, prevX1 = 0;
  bool havePrev = false;
  for (int i = 0; i < rows; ++i) {
    const int begin = start[i], end = start[i + 1];
    Stamp* a = sorted.data() + begin;
    const int n = end - begin;
    for (int j = 1; j < n; ++j) {  // insertion sort by column
      const Stamp v = a[j];
      int k = j;
      for (; k > 0 && a[k - 1].x > v.x; --k) a[k] = a[k - 1];
      a[k] = v;
    }
    first[i] = static_cast<std::int32_t>(runs.size());
    if (n == 0) {
      setStampRow(table16, table, r.x_min, i, 1, 0);
      continue;
    }
    // The row's runs; only a row of two or more keeps them (one run is the hull).
    const size_t rowRuns = runs.size();
    int x0 = a[0].x, x1 = a[0].x;
    for (int j = 0; j < n;) {
      int e = a[j].x;
      int k = j + 1;
      while (k < n && a[k].x <= e + 1) e = std::max(e, a[k++].x);
      if (j > 0) {
        if (a[j].x - x1 > 2 * radius) r.simple = false;
        if (runs.size() == rowRuns) runs.push_back({x0, x1});  // the first run, deferred
        runs.push_back({a[j].x, e});
      }
      x1 = e;
      j = k;
    }
    setStampRow(table16, table, r.x_min, i, x0, x1);
    // Consecutive rows' squares must meet too.
    if (havePrev && (x0 > prevX1 + 2 * radius || prevX0 > x1 + 2 * radius)) r.simple = false;
    prevX0 = x0, prevX1 = x1, havePrev = true;
  }
  keepStampRuns(view, scratch, rows, out);
  return view;
}

StampStrokeView curveStampRows(const V* limit, int n, std::vector<Stamp>& stamps,
                               StampScratch& scratch, int radius, const StampWriters& out) {
  if (n <= 0) return {};
  // The box from the curve's points: its columns are the stamps' exactly (a
  // segment's stamps run over every column between its ends); its rows one
  // more either side (a running slope can truncate to a row past an end).
  int x_min = static_cast<int>(limit[0].x()), x_max = x_min;
  int y_lo = static_cast<int>(limit[0].y()), y_hi = y_lo;
  for (int i = 1; i < n; ++i) {
    const int x = static_cast<int>(limit[i].x()), y = static_cast<int>(limit[i].y());
    x_min = std::min(x_min, x), x_max = std::max(x_max, x);
    y_lo = std::min(y_lo, y), y_hi = std::max(y_hi, y);
  }
  --y_lo, ++y_hi;
  const long long words = ((static_cast<long long>(x_max) - x_min) >> 6) + 1;
  if ((static_cast<long long>(y_hi) - y_lo + 1) * words > scratch.max_bitmap_words) {
    stamps.clear();
    appendStamps(limit, n, stamps);
    return buildStampRows(stamps, scratch, radius, out);
  }
  // The stamps straight into the bitmap; their rows' extent on the way.
  const int w = static_cast<int>(words);
  std::vector<std::uint64_t>& bits = scratch.bits;
  bits.assign(static_cast<size_t>(y_hi - y_lo + 1) * w, 0);
  int y_min = y_hi, y_max = y_lo;
  std::uint64_t* b = bits.data();
  if (w == 1) {  // most strokes: a row is a word
    forEachStamp(limit, n, [&](int x, int y) {
      b[y - y_lo] |= 1ull << (x - x_min);
      y_min = std::min(y_min, y), y_max = std::max(y_max, y);
    });
  } else {
    forEachStamp(limit, n, [&](int x, int y) {
      const int dx = x - x_min;
      b[static_cast<size_t>(y - y_lo) * w + (dx >> 6)] |= 1ull << (dx & 63);
      y_min = std::min(y_min, y), y_max = std::max(y_max, y);
    });
  }
  StampStrokeView view;
  view.rows.y_min = y_min, view.rows.y_max = y_max;
  view.rows.x_min = x_min, view.rows.x_max = x_max;
  return rowsFromBits(bits.data() + static_cast<size_t>(y_min - y_lo) * w, w, scratch, radius, out,
                      view);
}

StampMask::StampMask(int radius, double opacity) : radius_(radius), opacity_(opacity) {
  double falloff = 0.1 * radius;
  if (falloff >= radius) falloff = radius - 1;
  falloff_ = falloff;
  const double f = radius - falloff;
  inner2_ = f * f;
  // Keys K have squared distance K + 1/2 to the mask centre.
  for (int k = 0; k + 0.5 <= inner2_; ++k) inner_key_ = k;
  const long long keys = std::min<long long>(static_cast<long long>(radius) * radius, kTableKeys);
  table_.resize(static_cast<size_t>(std::max(0LL, keys)));
  for (int k = 0; k < static_cast<int>(table_.size()); ++k) table_[k] = compute(k);
}

double StampMask::compute(int key) const {
  const double d = key + 0.5;
  if (d > static_cast<double>(radius_) * radius_) return 0.0;
  double v = 1.0;
  if (d > inner2_) {
    const double t = (radius_ - std::sqrt(d)) / falloff_;
    v = t * t * (3 - 2 * t);
  }
  return v * opacity_;
}

void claimIntervals(const StampStrokeView& s, int radius, int y, int c0, int c1,
                    std::vector<std::pair<int, int>>& out,
                    std::vector<std::pair<int, int>>& scratch) {
  // Stamp rows whose squares reach row y: y - row in [-R, R-1].
  const int r0 = std::max(s.rows.y_min, y - radius + 1), r1 = std::min(s.rows.y_max, y + radius);
  if (r1 < r0) return;
  if (s.rows.simple) {
    int lo = std::numeric_limits<int>::max(), hi = std::numeric_limits<int>::min();
    for (int q = r0; q <= r1; ++q) {
      const StampRow h = s.at(q - s.rows.y_min);
      if (h.x0 <= h.x1) lo = std::min(lo, h.x0), hi = std::max(hi, h.x1);
    }
    if (lo > hi) return;
    lo = std::max(c0, lo - radius);
    hi = std::min(c1, hi + radius - 1);
    if (lo <= hi) out.emplace_back(lo, hi);
    return;
  }
  scratch.clear();
  const auto add = [&](int x0, int x1) {
    const int a = std::max(c0, x0 - radius), b = std::min(c1, x1 + radius - 1);
    if (a <= b) scratch.emplace_back(a, b);
  };
  for (int q = r0; q <= r1; ++q) {
    const StampRow h = s.at(q - s.rows.y_min);
    const int i = q - s.rows.y_min;
    if (s.keptRuns(i) == 0) {
      if (h.x0 <= h.x1) add(h.x0, h.x1);
    } else {
      for (int k = s.first[i]; k < s.first[i + 1]; ++k) add(s.runs[k].x0, s.runs[k].x1);
    }
  }
  if (scratch.empty()) return;
  // Insertion sort: the runs of a stroke come nearly sorted.
  for (size_t i = 1; i < scratch.size(); ++i) {
    const auto v = scratch[i];
    size_t j = i;
    for (; j > 0 && scratch[j - 1].first > v.first; --j) scratch[j] = scratch[j - 1];
    scratch[j] = v;
  }
  std::pair<int, int> cur = scratch[0];
  for (size_t i = 1; i < scratch.size(); ++i) {
    if (scratch[i].first <= cur.second + 1)
      cur.second = std::max(cur.second, scratch[i].second);
    else {
      out.push_back(cur);
      cur = scratch[i];
    }
  }
  out.push_back(cur);
}

}  // namespace vfd::painterly::detail
