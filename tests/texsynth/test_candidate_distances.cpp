// The batched neighbourhood distances of both syntheses' searches
// (texsynth/src/candidate_distances.hpp) against the one-candidate loop they
// replace: the same sums bit for bit, partial sums only above the bound, and
// the same choice.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <vector>

#include "candidate_distances.hpp"

namespace vfd::texsynth::detail {
namespace {

Level randomLevel(int w, int h, int c, std::mt19937& rng) {
  std::uniform_real_distribution<float> u(0.f, 1.f);
  Level l;
  l.w = w;
  l.h = h;
  l.c = c;
  l.px.resize(static_cast<size_t>(w) * h * c);
  for (float& v : l.px) v = u(rng);
  return l;
}

// The one-candidate loop: known fine samples row by row, then the coarse
// block (q / 2, edges clamped), each term (n - e)^2 added in float.
float reference(const Level& ex, const Level* coarse, int r, int rc, const std::vector<char>& known,
                const float* n, ExemplarCoord q) {
  const int c = ex.c, side = 2 * r + 1;
  float s = 0;
  for (int j = -r; j <= r; ++j)
    for (int i = -r; i <= r; ++i) {
      const int k = (j + r) * side + (i + r);
      if (!known[k]) continue;
      const float* e = ex.at(q.x + i, q.y + j);
      for (int ch = 0; ch < c; ++ch) {
        const float t = n[k * c + ch] - e[ch];
        s += t * t;
      }
    }
  if (!coarse) return s;
  const float* cn = n + side * side * c;
  for (int j = -rc; j <= rc; ++j)
    for (int i = -rc; i <= rc; ++i, cn += c) {
      const float* e = coarse->at(std::clamp(q.x / 2 + i, 0, coarse->w - 1),
                                  std::clamp(q.y / 2 + j, 0, coarse->h - 1));
      for (int ch = 0; ch < c; ++ch) {
        const float t = cn[ch] - e[ch];
        s += t * t;
      }
    }
  return s;
}

TEST(CandidateDistances, EachSumHasTheOneCandidateLoopsBits) {
  std::mt19937 rng(7);
  for (int c : {1, 3}) {
    for (bool with_coarse : {false, true}) {
      const int r = 3, rc = 2, side = 2 * r + 1;
      const Level ex = randomLevel(40, 36, c, rng);
      const Level coarse = randomLevel(20, 18, c, rng);
      std::vector<char> known(side * side);
      std::bernoulli_distribution some(0.7);
      for (char& k : known) k = some(rng);
      NeighbourhoodTerms t;
      for (int j = -r; j <= r; ++j) {
        for (int i = -r; i <= r; ++i)
          if (known[(j + r) * side + i + r])
            t.addSample(((j + r) * side + i + r) * c, i, j, ex.w, c);
        t.endRow();
      }
      t.coarse_radius = rc;
      t.coarse_first = side * side * c;
      std::vector<float> n(static_cast<size_t>(side * side + (2 * rc + 1) * (2 * rc + 1)) * c);
      std::uniform_real_distribution<float> u(0.f, 1.f);
      for (float& v : n) v = u(rng);
      const Level* cl = with_coarse ? &coarse : nullptr;
      // Adjacent rows (the exhaustive search's batches) and scattered ones.
      std::uniform_int_distribution<int> px(r, ex.w - 1 - r), py(r, ex.h - 1 - r);
      for (int trial = 0; trial < 200; ++trial) {
        ExemplarCoord q[kCandidateBatch];
        const int count = 1 + trial % kCandidateBatch;
        const bool adjacent = trial % 2 == 0;
        const ExemplarCoord first{std::min(px(rng), ex.w - 1 - r - count), py(rng)};
        for (int l = 0; l < count; ++l)
          q[l] = adjacent ? ExemplarCoord{first.x + l, first.y} : ExemplarCoord{px(rng), py(rng)};
        float got[kCandidateBatch];
        candidateDistances(ex, cl, t, n.data(), q, count, std::numeric_limits<float>::infinity(),
                           got);
        for (int l = 0; l < count; ++l)
          ASSERT_EQ(got[l], reference(ex, cl, r, rc, known, n.data(), q[l]))
              << "c " << c << " trial " << trial << " lane " << l;
        // With a bound below every sum the batch may stop early, but only
        // above the bound.
        const float low = 0.25f * *std::min_element(got, got + count);
        float part[kCandidateBatch];
        candidateDistances(ex, cl, t, n.data(), q, count, low, part);
        for (int l = 0; l < count; ++l) {
          EXPECT_GT(part[l], low);
          EXPECT_LE(part[l], got[l]);
        }
      }
    }
  }
}

TEST(CandidateDistances, OfferingInBatchesChoosesAsOneByOne) {
  std::mt19937 rng(11);
  const int r = 2, side = 2 * r + 1, c = 1;
  const Level ex = randomLevel(24, 24, c, rng);
  // Few distinct values: ties happen, and the lower row, then column, wins.
  Level quantised = ex;
  for (float& v : quantised.px) v = std::floor(v * 3) / 3;
  const std::vector<char> known(side * side, 1);
  NeighbourhoodTerms t;
  for (int j = -r; j <= r; ++j) {
    for (int i = -r; i <= r; ++i) t.addSample(((j + r) * side + i + r) * c, i, j, ex.w, c);
    t.endRow();
  }
  std::vector<float> n(side * side * c);
  for (int trial = 0; trial < 50; ++trial) {
    for (float& v : n) v = std::floor(std::uniform_real_distribution<float>(0, 3)(rng)) / 3;
    std::vector<ExemplarCoord> q;
    std::uniform_int_distribution<int> p(r, ex.w - 1 - r);
    for (int k = 0; k < 37; ++k) q.push_back({p(rng), p(rng)});
    BestCandidate batched{q[0], std::numeric_limits<float>::infinity()};
    offerCandidates(quantised, nullptr, t, n.data(), q.data(), q.size(), batched);
    BestCandidate single{q[0], std::numeric_limits<float>::infinity()};
    for (const ExemplarCoord& qk : q)
      single.offer(qk, reference(quantised, nullptr, r, 0, known, n.data(), qk));
    EXPECT_EQ(batched.q.x, single.q.x) << trial;
    EXPECT_EQ(batched.q.y, single.q.y) << trial;
    EXPECT_EQ(batched.d, single.d) << trial;
  }
}

}  // namespace
}  // namespace vfd::texsynth::detail
