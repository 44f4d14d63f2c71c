#include "stamp_key_lanes.hpp"

namespace vfd::painterly::detail {

KeyRows keyRowsOf(const StampStrokeView& s, int base, int count, int x0,
                  std::vector<std::int32_t>& start, std::vector<StampRun>& runs) {
  const auto column = [x0](int x) {
    return std::clamp(x - x0, -kKeyRunSaturation, kKeyRunSaturation);  // |x|, |x0| < 2^30
  };
  start.resize(static_cast<size_t>(count) + 1);
  runs.clear();
  const StampRows& sr = s.rows;
  for (int t = 0; t < count; ++t) {
    start[t] = static_cast<std::int32_t>(runs.size());
    const int q = base + t, i = q - sr.y_min;
    if (q < sr.y_min || q > sr.y_max) continue;
    const StampRow h = s.at(i);
    if (h.x0 > h.x1) continue;
    if (s.keptRuns(i) == 0) {
      runs.push_back({column(h.x0), column(h.x1)});
    } else {
      for (int k = s.first[i]; k < s.first[i + 1]; ++k)
        runs.push_back({column(s.runs[k].x0), column(s.runs[k].x1)});
    }
  }
  start[count] = static_cast<std::int32_t>(runs.size());
  return {start.data(), runs.data(), base};
}

}  // namespace vfd::painterly::detail
