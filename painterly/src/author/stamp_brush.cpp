#include "stamp_brush.hpp"
#include "vfd/core/utilities/rotation.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace vfd::painterly::detail {

namespace {

using V = Eigen::Vector2d;

/// The author's stopping test of the subdivision (see authorLimitCurve).
bool limitDone(const std::vector<V>& l) {
  if (l.size() < 3) return true;
  double lastTheta = std::atan2(l[1].y() - l[0].y(), l[1].x() - l[0].x());
  for (size_t i = 2; i < l.size(); ++i) {
    const double dx = l[i].x() - l[i - 1].x(), dy = l[i].y() - l[i - 1].y();
    // atan2(dy, dy): pi/4, -3pi/4 or 0 (dy is never -0 here).
    const double theta = dy > 0 ? kPi / 4 : dy < 0 ? -3 * kPi / 4 : 0.0;
    const double diff = std::fmod(std::fabs(theta - lastTheta), kPi);
    if ((dx >= 2 || dy >= 2) && diff > 0.1) return false;
    lastTheta = theta;
  }
  return true;
}

}  // namespace

void authorLimitCurve(const V* P, int n, std::vector<V>& out, std::vector<V>& scratch,
                      int maxRounds) {
  out.assign(P, P + n);
  for (int round = 0; round < maxRounds && !limitDone(out); ++round) {
    const size_t m = out.size();
    scratch.resize(2 * m - 1);
    for (size_t i = 0; i < scratch.size(); ++i) {
      if (i % 2 == 0)
        scratch[i] = out[i / 2];
      else
        scratch[i] =
            V((out[i / 2].x() + out[i / 2 + 1].x()) / 2, (out[i / 2].y() + out[i / 2 + 1].y()) / 2);
    }
    out.resize(scratch.size());
    out.front() = scratch.front();
    out.back() = scratch.back();
    for (size_t i = 1; i + 1 < scratch.size(); ++i) {
      const V& a = scratch[i - 1];
      const V& b = scratch[i];
      const V& c = scratch[i + 1];
      out[i] =
          V(a.x() * 0.25 + b.x() * 0.5 + c.x() * 0.25, a.y() * 0.25 + b.y() * 0.5 + c.y() * 0.25);
    }
  }
}

void appendStamps(const V* limit, int n, std::vector<Stamp>& out) {
  const auto add = [&](int x, int y) {
    if (!out.empty() && out.back().x == x && out.back().y == y) return;
    out.push_back({x, y});
  };
  if (n <= 0) return;
  if (n == 1) {
    add(static_cast<int>(limit[0].x()), static_cast<int>(limit[0].y()));
    return;
  }
  for (int i = 0; i + 1 < n; ++i) {
    const int x1 = static_cast<int>(limit[i].x()), y1 = static_cast<int>(limit[i].y());
    const int x2 = static_cast<int>(limit[i + 1].x()), y2 = static_cast<int>(limit[i + 1].y());
    if (x1 == x2) {
      for (int y = std::min(y1, y2); y <= std::max(y1, y2); ++y) add(x1, y);
      continue;
    }
    const bool forward = x1 < x2;
    const int xa = forward ? x1 : x2, xb = forward ? x2 : x1;
    const int ya = forward ? y1 : y2, yb = forward ? y2 : y1;
    const double m = (static_cast<double>(yb) - ya) / (xb - xa);
    double y = ya;
    for (int x = xa; x <= xb; ++x) {
      add(x, static_cast<int>(y));
      y += m;
    }
  }
}

namespace {

/// A stroke's row table and kept runs, from each row's runs of stamps (rows in
/// order, a row's runs in increasing column order, each a maximal run of
/// consecutive columns); shared by the bitmap and the sorted path of
/// buildStampRows. view.rows holds the stroke's bounds.
class StampRowTable {
 public:
  StampRowTable(StampStrokeView& view, StampScratch& scratch, int radius, const StampWriters& out)
      : view_(view),
        r_(view.rows),
        runs_(scratch.runs),
        first_(scratch.first),
        out_(out),
        radius_(radius),
        rows_(r_.y_max - r_.y_min + 1),
        narrow_(static_cast<long long>(r_.x_max) - r_.x_min <= StampRow16::kMaxOffset) {
    table16_ = narrow_ ? out.rows16->take(static_cast<size_t>(rows_)) : nullptr;
    table_ = narrow_ ? nullptr : out.rows->take(static_cast<size_t>(rows_));
    view.row16 = table16_;
    view.row = table_;
    runs_.clear();
    first_.resize(static_cast<size_t>(rows_) + 1);
    r_.simple = true;
  }
  void beginRow(int i) {
    i_ = i;
    count_ = 0;
    row_runs_ = runs_.size();
    first_[i] = static_cast<std::int32_t>(runs_.size());
  }
  /// The row's next run [a, z]; only a row of two or more keeps them (one run
  /// is the hull).
  void addRun(int a, int z) {
    if (count_++ == 0) {
      x0_ = a;
    } else {
      if (a - x1_ > 2 * radius_) r_.simple = false;
      if (runs_.size() == row_runs_) runs_.push_back({x0_, x1_});  // the first run, deferred
      runs_.push_back({a, z});
    }
    x1_ = z;
  }
  void endRow() {
    if (count_ == 0) {
      if (narrow_)
        table16_[i_] = StampRow16{};
      else
        table_[i_] = StampRow{};
      return;
    }
    if (narrow_)
      table16_[i_] = {static_cast<std::uint16_t>(x0_ - r_.x_min),
                      static_cast<std::uint16_t>(x1_ - r_.x_min)};
    else
      table_[i_] = {x0_, x1_};
    // Consecutive rows' squares must meet too.
    if (have_prev_ && (x0_ > prev_x1_ + 2 * radius_ || prev_x0_ > x1_ + 2 * radius_))
      r_.simple = false;
    prev_x0_ = x0_, prev_x1_ = x1_, have_prev_ = true;
  }
  /// Keeps the runs (if any row has several) and returns the view.
  StampStrokeView finish() {
    first_[rows_] = static_cast<std::int32_t>(runs_.size());
    if (!runs_.empty()) {
      StampRun* keptRuns = out_.runs->take(runs_.size());
      std::copy(runs_.begin(), runs_.end(), keptRuns);
      std::int32_t* keptFirst = out_.first->take(first_.size());
      std::copy(first_.begin(), first_.end(), keptFirst);
      view_.runs = keptRuns;
      view_.first = keptFirst;
    }
    return view_;
  }

 private:
  StampStrokeView& view_;
  StampRows& r_;
  std::vector<StampRun>& runs_;
  std::vector<std::int32_t>& first_;
  const StampWriters& out_;
  int radius_, rows_;
  bool narrow_;
  StampRow16* table16_;
  StampRow* table_;
  int i_ = 0, count_ = 0, x0_ = 0, x1_ = 0, prev_x0_ = 0, prev_x1_ = 0;
  size_t row_runs_ = 0;
  bool have_prev_ = false;
};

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
  if (rows * words <= scratch.max_bitmap_words) {
    // A bitmap of the stroke's box: one bit per stamp, each row's runs then
    // read off as runs of set bits.
    const int nw = static_cast<int>(words);
    std::vector<std::uint64_t>& bits = scratch.bits;
    bits.assign(static_cast<size_t>(rows) * nw, 0);
    for (const Stamp& s : stamps) {
      const int dx = s.x - r.x_min;
      bits[static_cast<size_t>(s.y - r.y_min) * nw + (dx >> 6)] |= 1ull << (dx & 63);
    }
    StampRowTable table(view, scratch, radius, out);
    const int end = nw << 6;  // bits past the box's last column are clear
    for (int i = 0; i < rows; ++i) {
      table.beginRow(i);
      const std::uint64_t* b = bits.data() + static_cast<size_t>(i) * nw;
      // The first bit >= p that is set (flip = 0) or clear (flip = ~0), else `end`.
      const auto next = [&](int p, std::uint64_t flip) {
        int w = p >> 6;
        if (w >= nw) return end;
        std::uint64_t m = (b[w] ^ flip) & (~0ull << (p & 63));
        while (!m) {
          if (++w == nw) return end;
          m = b[w] ^ flip;
        }
        return (w << 6) + __builtin_ctzll(m);
      };
      for (int p = next(0, 0); p < end;) {
        const int e = next(p, ~0ull) - 1;  // the run's last column
        table.addRun(r.x_min + p, r.x_min + e);
        p = next(e + 1, 0);
      }
      table.endRow();
    }
    return table.finish();
  }
  // Otherwise a counting sort by row (rows span a few radii), then by column
  // within a row (a path's stamps come nearly sorted there).
  std::vector<std::int32_t>& start = scratch.counts;
  start.assign(static_cast<size_t>(rows) + 1, 0);
  for (const Stamp& s : stamps) ++start[s.y - r.y_min + 1];
  for (int i = 0; i < rows; ++i) start[i + 1] += start[i];
  std::vector<Stamp>& sorted = scratch.stamps;
  sorted.resize(stamps.size());
  {
    std::vector<std::int32_t>& cursor = scratch.first;  // borrowed until the table
    cursor.assign(start.begin(), start.end());
    for (const Stamp& s : stamps) sorted[cursor[s.y - r.y_min]++] = s;
  }
  StampRowTable table(view, scratch, radius, out);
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
    table.beginRow(i);
    for (int j = 0; j < n;) {
      int e = a[j].x;
      int k = j + 1;
      while (k < n && a[k].x <= e + 1) e = std::max(e, a[k++].x);
      table.addRun(a[j].x, e);
      j = k;
    }
    table.endRow();
  }
  return table.finish();
}

StampMask::StampMask(int radius, double opacity) : radius_(radius), opacity_(opacity) {
  double falloff = 0.1 * radius;
  if (falloff >= radius) falloff = radius - 1;
  falloff_ = falloff;
  const double f = radius - falloff;
  inner2_ = f * f;
  // Keys K have squared distance K + 1/2 to the mask centre.
  for (int k = 0; k + 0.5 <= inner2_; ++k) inner_key_ = k;
}

double StampMask::value(int key) const {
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
