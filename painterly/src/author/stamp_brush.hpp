#pragma once
// Internal: strokes drawn the way the author's renderer draws them. The
// control points (author coordinates: pixel (i, j) is the point (i, j)) are
// refined by his subdivision into a limit curve; along each limit segment,
// between its truncated end points, a 2R x 2R brush mask is stamped at every
// column (at every row for a vertical segment), the row truncated from a
// running slope. A pixel's coverage by a stroke is the largest mask value of
// the stamps over it. The mask is 1 within 0.9R of its centre, falls off as a
// smoothstep to 0 at R, and its centre lies half a pixel right of and below
// the stamp point; a stamp at s covers the square s + [-R, R-1]^2, where its
// zeros still count in the z-buffer (see zbuffer_compositor.hpp).
//
// Coverage is evaluated from the stamps, not by stamping: with a, b the
// pixel's offsets from a stamp, the mask is a function of the key
// K = a(a-1) + b(b-1) (the squared distance to the mask centre minus 1/2), so
// a stroke's coverage is the mask of its smallest key over the stamps whose
// square holds the pixel.
#include <algorithm>
#include <cstdint>
#include <vector>

#include <Eigen/Core>

#include "../slab_arena.hpp"

namespace vfd::painterly::detail {

struct Stamp {
  int x = 0, y = 0;
};

/// Stamps x0..x1 of one row (a stroke's stamps merged per row).
struct StampRun {
  int x0 = 0, x1 = 0;
};

/// The author's limit curve of control points P[0..n): repeated cubic B-spline
/// subdivision with fixed end points until his stopping test passes (the test
/// as written: segments with a positive x or y step of 2 or more whose
/// direction differs by more than 0.1 rad from the previous one's, where every
/// direction but the first is taken as atan2(dy, dy)). At most `maxRounds`
/// rounds. `out` receives the curve; `scratch` is reused storage.
void authorLimitCurve(const Eigen::Vector2d* P, int n, std::vector<Eigen::Vector2d>& out,
                      std::vector<Eigen::Vector2d>& scratch, int maxRounds = 24);

/// Appends the stamp points of a limit curve (consecutive duplicates dropped).
void appendStamps(const Eigen::Vector2d* limit, int n, std::vector<Stamp>& out);

/// One stamp row of a stroke: [x0, x1] is the hull of its runs (kEmptyX0,
/// kEmptyX1 for a row without stamps, so that it leaves minima and maxima of
/// hulls alone). The table of a layer's rows is most of its memory, so a row
/// is its hull only: one run is the hull (most rows are so), and the runs of
/// a row of several are kept beside (StampStrokeView).
struct StampRow {
  static constexpr std::int32_t kEmptyX0 = 1 << 29, kEmptyX1 = -(1 << 29);
  std::int32_t x0 = kEmptyX0, x1 = kEmptyX1;
};

/// A stamp row as stored: its hull as 16-bit offsets from the stroke's
/// smallest stamp column (x0 > x1 for a row without stamps), half the memory
/// of StampRow; strokes wider than kMaxOffset columns keep StampRows.
struct StampRow16 {
  static constexpr int kMaxOffset = 0xFFFE;
  std::uint16_t x0 = 0xFFFF, x1 = 0;
};

/// The stamps of one stroke as rows of runs: rows[y - y_min] for y in
/// [y_min, y_max].
struct StampRows {
  int y_min = 0, y_max = -1, x_min = 0, x_max = -1;
  /// The squares of each row's stamps meet (no gap between its runs exceeds
  /// 2R), and so do those of consecutive rows with stamps: then a pixel row's
  /// claim is one interval, from the smallest and largest stamp columns of the
  /// rows that reach it.
  bool simple = false;
};
/// The author's brush mask for radius R (an integer >= 1) and opacity alpha.
class StampMask {
 public:
  StampMask(int radius, double opacity);
  int radius() const { return radius_; }
  /// Mask value times alpha at key K (from a table of the keys below R^2, up
  /// to kTableKeys of them: the compositors read it per pixel).
  double value(int key) const {
    return key >= 0 && key < static_cast<int>(table_.size()) ? table_[key] : compute(key);
  }
  /// The largest key of mask value 1 (before alpha); -1 if there is none.
  int innerKey() const { return inner_key_; }

 private:
  static constexpr int kTableKeys = 1 << 16;
  double compute(int key) const;
  int radius_;
  double opacity_, falloff_, inner2_;
  int inner_key_ = -1;
  std::vector<double> table_;  // compute(k) for k < min(R^2, kTableKeys)
};

/// One stroke's stamps as the compositor reads them.
struct StampStrokeView {
  /// Row y's hull is at(y - rows.y_min): row16[i] + rows.x_min, or, for a
  /// stroke too wide for 16-bit offsets, row[i].
  const StampRow16* row16 = nullptr;
  const StampRow* row = nullptr;
  StampRow at(int i) const {
    if (row16) {
      const StampRow16 h = row16[i];
      if (h.x0 > h.x1) return {};
      return {rows.x_min + h.x0, rows.x_min + h.x1};
    }
    return row[i];
  }
  /// The start of the row table (for prefetching).
  const void* table() const { return row16 ? static_cast<const void*>(row16) : row; }
  /// Null when no row has more than one run; else row y's runs are
  /// runs[first[i], first[i + 1]) with i = y - rows.y_min, none for a row of
  /// one run.
  const std::int32_t* first = nullptr;
  const StampRun* runs = nullptr;
  StampRows rows;
  /// The number of runs kept for row index i (0: the row is its hull).
  int keptRuns(int i) const { return first ? first[i + 1] - first[i] : 0; }
};

/// Reused storage of buildStampRows.
struct StampScratch {
  std::vector<Stamp> stamps;
  std::vector<StampRun> runs;
  std::vector<std::int32_t> counts, first;
  std::vector<std::uint64_t> bits;
  /// The largest bitmap (rows x 64-column words of the stroke's box) that
  /// buildStampRows sets its stamps' bits in; a stroke whose box needs more is
  /// sorted instead (0: always sorted). The tables are the same either way.
  int max_bitmap_words = 4096;
};

/// Where buildStampRows puts a stroke's tables.
struct StampWriters {
  SlabArena<StampRow16>::Writer* rows16 = nullptr;
  SlabArena<StampRow>::Writer* rows = nullptr;  // strokes too wide for rows16
  SlabArena<std::int32_t>::Writer* first = nullptr;
  SlabArena<StampRun>::Writer* runs = nullptr;
};

/// Merges `stamps` into the stroke's row table and runs, taken from `out`:
/// each row's stamp columns as their maximal runs of consecutive columns.
/// `radius` is the brush radius (for StampRows::simple).
StampStrokeView buildStampRows(std::vector<Stamp>& stamps, StampScratch& scratch, int radius,
                               const StampWriters& out);

/// buildStampRows of appendStamps' stamps of a limit curve (the same tables),
/// without the list where the stroke's box allows a bitmap: the stamps are
/// set in it as the curve is walked. `stamps` is scratch for the others.
StampStrokeView curveStampRows(const Eigen::Vector2d* limit, int n, std::vector<Stamp>& stamps,
                               StampScratch& scratch, int radius, const StampWriters& out);

/// The loop of smallestKey over the stamp rows that can hold pixel (x, y), in
/// order of their row term b(b-1) (b = -j and b = j + 1 share j(j + 1)), each
/// row read through `visitRow(row, rowTerm, best)`, which lowers `best` to the
/// smallest key of that row's stamps. Shared by smallestKey and the
/// compositors that keep the rows near a block in a table of their own.
template <class VisitRow>
int smallestKeyOver(int radius, int y, int limit, int stopAt, VisitRow&& visitRow) {
  int best = limit + 1;
  for (int j = 0; j < radius; ++j) {
    const int rowTerm = j * (j + 1);
    if (rowTerm >= best) break;
    visitRow(y + j, rowTerm, best);
    if (j + 1 <= radius - 1) visitRow(y - j - 1, rowTerm, best);
    if (best <= stopAt) return best;
  }
  return best;
}

/// Lowers `best` to the key a(a - 1) + rowTerm of pixel column x against one
/// run of stamps [x0, x1] (a = x - clamp(x, x0, x1)) where a is within the
/// mask, [1 - R, R - 1].
inline void lowerKey(int x, int x0, int x1, int radius, int rowTerm, int& best) {
  const int a = x - std::clamp(x, x0, x1);
  if (a >= 1 - radius && a <= radius - 1) best = std::min(best, a * (a - 1) + rowTerm);
}

/// The smallest key of the stamps whose square holds pixel (x, y), restricted
/// to keys of offsets a, b in [1 - R, R - 1] (the mask is 0 elsewhere); a value
/// above `limit` when there is none. Stops early once the key is <= `stopAt`
/// (any value <= stopAt may come back then).
// Inline: called per pixel from the compositors.
inline int smallestKey(const StampStrokeView& s, int radius, int x, int y, int limit, int stopAt) {
  const int y_min = s.rows.y_min, y_max = s.rows.y_max;
  return smallestKeyOver(radius, y, limit, stopAt, [&](int row, int rowTerm, int& best) {
    if (row < y_min || row > y_max) return;
    const StampRow h = s.at(row - y_min);
    if (h.x0 > h.x1) return;
    if (s.keptRuns(row - y_min) == 0) {  // one run: the hull
      lowerKey(x, h.x0, h.x1, radius, rowTerm, best);
      return;
    }
    for (int i = s.first[row - y_min]; i < s.first[row - y_min + 1]; ++i)
      lowerKey(x, s.runs[i].x0, s.runs[i].x1, radius, rowTerm, best);
  });
}

/// Appends to `out` the pixel intervals [x0, x1] of row y covered by the
/// squares of the stroke's stamps, merged and sorted, clipped to [c0, c1].
/// `scratch` is reused storage.
void claimIntervals(const StampStrokeView& s, int radius, int y, int c0, int c1,
                    std::vector<std::pair<int, int>>& out,
                    std::vector<std::pair<int, int>>& scratch);

}  // namespace vfd::painterly::detail
