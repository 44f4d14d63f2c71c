#include "candidate_distances.hpp"

#include <algorithm>

namespace vfd::texsynth::detail {

void NeighbourhoodTerms::clear() {
  value.clear();
  offset.clear();
  row_end.clear();
}

void NeighbourhoodTerms::addSample(int first, int dx, int dy, int w, int c) {
  for (int ch = 0; ch < c; ++ch) {
    value.push_back(first + ch);
    offset.push_back((static_cast<std::ptrdiff_t>(dy) * w + dx) * c + ch);
  }
}

void candidateDistances(const Level& ex, const Level* coarse, const NeighbourhoodTerms& t,
                        const float* n, const ExemplarCoord* q, int count, float bound,
                        float* out) {
  constexpr int kB = kCandidateBatch;
  const int c = ex.c;
  float sum[kB] = {};
  const float* base[kB];
  for (int l = 0; l < kB; ++l) {
    const ExemplarCoord& ql = q[l < count ? l : 0];  // spare lanes repeat the first
    base[l] = ex.at(ql.x, ql.y);
  }
  // A row of adjacent pixels of a one-channel exemplar (an exhaustive
  // search's candidates): the lanes' values are adjacent floats.
  bool adjacent = c == 1 && count == kB;
  for (int l = 1; l < count && adjacent; ++l) adjacent = q[l].y == q[0].y && q[l].x == q[0].x + l;
  const int* value = t.value.data();
  const std::ptrdiff_t* offset = t.offset.data();
  int k = 0;
  for (const int end : t.row_end) {
    if (adjacent) {
      for (; k < end; ++k) {
        const float nv = n[value[k]];
        const float* e = base[0] + offset[k];
        for (int l = 0; l < kB; ++l) {
          const float d = nv - e[l];
          sum[l] += d * d;
        }
      }
    } else {
      for (; k < end; ++k) {
        const float nv = n[value[k]];
        const std::ptrdiff_t o = offset[k];
        for (int l = 0; l < kB; ++l) {
          const float d = nv - base[l][o];
          sum[l] += d * d;
        }
      }
    }
    bool above = true;
    for (int l = 0; l < count; ++l) above = above && sum[l] > bound;
    if (above) {
      std::copy(sum, sum + count, out);
      return;
    }
  }
  if (coarse) {
    const int r = t.coarse_radius;
    int px[kB], py[kB];
    for (int l = 0; l < kB; ++l) {
      px[l] = q[l < count ? l : 0].x / 2;
      py[l] = q[l < count ? l : 0].y / 2;
    }
    const float* cn = n + t.coarse_first;
    for (int j = -r; j <= r; ++j)
      for (int i = -r; i <= r; ++i, cn += c)
        for (int l = 0; l < kB; ++l) {
          const float* e = coarse->at(std::clamp(px[l] + i, 0, coarse->w - 1),
                                      std::clamp(py[l] + j, 0, coarse->h - 1));
          for (int ch = 0; ch < c; ++ch) {
            const float d = cn[ch] - e[ch];
            sum[l] += d * d;
          }
        }
  }
  std::copy(sum, sum + count, out);
}

void offerCandidates(const Level& ex, const Level* coarse, const NeighbourhoodTerms& t,
                     const float* n, const ExemplarCoord* q, std::size_t count,
                     BestCandidate& best) {
  float d[kCandidateBatch];
  for (std::size_t i = 0; i < count; i += kCandidateBatch) {
    const int m = static_cast<int>(std::min<std::size_t>(kCandidateBatch, count - i));
    candidateDistances(ex, coarse, t, n, q + i, m, best.d, d);
    for (int l = 0; l < m; ++l) best.offer(q[i + l], d[l]);
  }
}

}  // namespace vfd::texsynth::detail
