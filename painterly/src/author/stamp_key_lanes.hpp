#pragma once
// Internal: smallestKey (stamp_brush.hpp) for eight neighbouring pixels of a
// row at once, from a table of a stroke's stamp rows near one block of the
// canvas. The z-buffer compositor needs a key at most pixels a stroke claims,
// and those come in runs along a row; one key costs ~7 stamp rows of ~20
// instructions, most of the compositor's work. In 16-bit lanes (SSE2, part of
// x86-64) eight keys cost about what one did. The keys are integers, so the
// lanes give the scalar loop's keys exactly, and the paintings the same bytes.
#include <algorithm>
#include <cstdint>
#include <vector>

#if defined(__SSE2__)
#include <emmintrin.h>
#endif

#include "stamp_brush.hpp"

namespace vfd::painterly::detail {

/// A stroke's stamp rows near a block: row `base + t` has the runs
/// runs[start[t], start[t + 1]) (none for a row without stamps), their columns
/// relative to the block's first column and saturated to
/// [-kKeyRunSaturation, kKeyRunSaturation] (see keyRowsOf).
struct KeyRows {
  const std::int32_t* start = nullptr;
  const StampRun* runs = nullptr;
  int base = 0;
};

/// Block columns the lanes serve: pixels bx in [0, kKeyColumns) of a block.
inline constexpr int kKeyColumns = 8192;
inline constexpr int kKeyRunSaturation = 16384;
/// The largest brush radius of the 16-bit lanes: a key plus a row term stays
/// below 2R^2 < 2^15. Wider brushes take the scalar loop.
inline constexpr int kLaneKeyMaxRadius = 127;

/// The table of stroke `s`'s stamp rows [base, base + count) with columns
/// relative to block column x0 (saturated; for pixels bx in [0, kKeyColumns)
/// every key is the one of the unsaturated runs: a saturated end is beyond the
/// mask's reach either way, or its side of the clamp does not bind). A row of
/// one run is its hull; a row without stamps or outside the stroke has none.
/// `start` and `runs` hold the table (reused storage; `runs` only grows).
KeyRows keyRowsOf(const StampStrokeView& s, int base, int count, int x0,
                  std::vector<std::int32_t>& start, std::vector<StampRun>& runs);

/// out[l] = smallestKey(stroke, radius, bx0 + l, y, limit, stopAt) for the
/// lanes l whose bit is set in `lanes` (bx0 + l in [0, kKeyColumns)), the
/// stroke's rows read from `rows`, which must hold rows [y - radius + 1,
/// y + radius - 1]. As there, a key <= stopAt may come back as any value
/// <= stopAt; the other lanes' out[] is unspecified.
__attribute__((always_inline)) inline void smallestKeys8(const KeyRows& rows, int radius, int bx0,
                                                         int y, int limit, int stopAt,
                                                         unsigned lanes, int out[8]) {
  const auto scalar = [&] {
    for (int l = 0; l < 8; ++l) {
      if (!(lanes >> l & 1u)) continue;
      const int x = bx0 + l;
      out[l] = smallestKeyOver(radius, y, limit, stopAt, [&](int row, int rowTerm, int& best) {
        const int t = row - rows.base;
        for (int i = rows.start[t]; i < rows.start[t + 1]; ++i)
          lowerKey(x, rows.runs[i].x0, rows.runs[i].x1, radius, rowTerm, best);
      });
    }
  };
#if defined(__SSE2__)
  if (radius > kLaneKeyMaxRadius) return scalar();
  const __m128i R = _mm_set1_epi16(static_cast<short>(radius));
  const __m128i minusR = _mm_set1_epi16(static_cast<short>(-radius));
  const __m128i twoR = _mm_set1_epi16(static_cast<short>(2 * radius));
  const __m128i one = _mm_set1_epi16(1);
  const __m128i x = _mm_add_epi16(_mm_set1_epi16(static_cast<short>(bx0)),
                                  _mm_setr_epi16(0, 1, 2, 3, 4, 5, 6, 7));
  // Lanes not asked for start at stopAt (at least -1): done from the start.
  const __m128i laneBit = _mm_setr_epi16(1, 2, 4, 8, 16, 32, 64, 128);
  const __m128i asked =
      _mm_cmpeq_epi16(_mm_and_si128(_mm_set1_epi16(static_cast<short>(lanes)), laneBit), laneBit);
  __m128i best = _mm_or_si128(
      _mm_and_si128(asked, _mm_set1_epi16(static_cast<short>(limit + 1))),
      _mm_andnot_si128(asked, _mm_set1_epi16(static_cast<short>(std::max(stopAt, -1)))));
  // Lowers best by one row's runs: a = x - clamp(x, x0, x1), clamped to
  // [-R, R] with R taken as -R (a in [1 - R, R - 1] counts, and -R's term
  // R(R + 1) + rowTerm exceeds every limit + 1 = R^2 + 1 it could lower).
  const auto visitRow = [&](int row, __m128i rowTerm) {
    const int t = row - rows.base;
    for (int i = rows.start[t]; i < rows.start[t + 1]; ++i) {
      const __m128i lo = _mm_set1_epi16(static_cast<short>(rows.runs[i].x0));
      const __m128i hi = _mm_set1_epi16(static_cast<short>(rows.runs[i].x1));
      __m128i a = _mm_sub_epi16(x, _mm_min_epi16(_mm_max_epi16(x, lo), hi));
      a = _mm_max_epi16(_mm_min_epi16(a, R), minusR);
      a = _mm_sub_epi16(a, _mm_and_si128(_mm_cmpeq_epi16(a, R), twoR));
      const __m128i term = _mm_add_epi16(_mm_mullo_epi16(a, _mm_sub_epi16(a, one)), rowTerm);
      best = _mm_min_epi16(best, term);
    }
  };
  // smallestKeyOver's loop for all lanes: a lane whose best is <= stopAt, or
  // <= the row term, is done (rows further on cannot lower it below a row
  // term >= its best, and values <= stopAt need not be exact).
  for (int j = 0; j < radius; ++j) {
    const int rowTerm = j * (j + 1);
    const __m128i open =
        _mm_cmpgt_epi16(best, _mm_set1_epi16(static_cast<short>(std::max(rowTerm, stopAt))));
    if (_mm_movemask_epi8(open) == 0) break;
    const __m128i term = _mm_set1_epi16(static_cast<short>(rowTerm));
    visitRow(y + j, term);
    if (j + 1 <= radius - 1) visitRow(y - j - 1, term);
  }
  alignas(16) short keys[8];
  _mm_store_si128(reinterpret_cast<__m128i*>(keys), best);
  for (int l = 0; l < 8; ++l) out[l] = keys[l];
#else
  scalar();
#endif
}

}  // namespace vfd::painterly::detail
