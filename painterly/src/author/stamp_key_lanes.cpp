#include "stamp_key_lanes.hpp"

namespace vfd::painterly::detail {

KeyRows keyRowsOf(const StampStrokeView& s, int base, int count, int x0,
                  std::vector<std::int32_t>& start, std::vector<StampRun>& runs) {
  const auto column = [x0](int x) {
    return std::clamp(x - x0, -kKeyRunSaturation, kKeyRunSaturation);  // |x|, |x0| < 2^30
  };
  start.resize(static_cast<size_t>(count) + 1);
  const StampRows& sr = s.rows;
  // The stroke's rows in range, [qa, qb]; none outside them.
  const int qa = std::max(base, sr.y_min), qb = std::min(base + count - 1, sr.y_max);
  std::int32_t* st = start.data();
  if (qa > qb) {
    std::fill(st, st + count + 1, 0);
    return {st, runs.data(), base};
  }
  // At most one run per row, or the runs kept for those rows: `runs` only
  // grows, so it is not cleared or refilled per stroke.
  const size_t most = static_cast<size_t>(qb - qa + 1) +
                      (s.first ? s.first[qb - sr.y_min + 1] - s.first[qa - sr.y_min] : 0);
  if (runs.size() < most) runs.resize(most);
  StampRun* const r0 = runs.data();
  StampRun* out = r0;
  std::fill(st, st + (qa - base), 0);
  for (int q = qa; q <= qb; ++q) {
    st[q - base] = static_cast<std::int32_t>(out - r0);
    const int i = q - sr.y_min;
    const StampRow h = s.at(i);
    if (h.x0 > h.x1) continue;
    if (s.keptRuns(i) == 0) {
      *out++ = {column(h.x0), column(h.x1)};
    } else {
      for (int k = s.first[i]; k < s.first[i + 1]; ++k)
        *out++ = {column(s.runs[k].x0), column(s.runs[k].x1)};
    }
  }
  std::fill(st + (qb - base + 1), st + count + 1, static_cast<std::int32_t>(out - r0));
  return {st, r0, base};
}

}  // namespace vfd::painterly::detail
