#pragma once
// The neighbourhood searches of both syntheses (planar_synthesis.cpp,
// surface_synthesis.cpp) compare one gathered neighbourhood with the
// exemplar's at many candidate pixels. One candidate's squared distance is a
// chain of dependent float additions, so a search one candidate at a time runs
// at the adder's latency. Here kCandidateBatch candidates are summed at once as
// independent accumulators, each term by term in the order of the
// one-candidate loop (sample by sample, channel by channel, in float), so each
// sum keeps that loop's bits and the search its choices.
#include <cstddef>
#include <vector>

#include "exemplar_pyramid.hpp"
#include "vfd/texsynth/planar_synthesis.hpp"

namespace vfd::texsynth::detail {

inline constexpr int kCandidateBatch = 8;

/// A neighbourhood's layout against an exemplar level: the fine terms in
/// summation order (the gathered value's index, the exemplar value's offset in
/// floats from the candidate pixel's first channel), where each fine row of
/// terms ends (a search may stop after a row), and a block of
/// (2 coarse_radius + 1)^2 samples of the coarser level around the candidate's
/// pixel / 2 (edges clamped), whose values start at index coarse_first, row by
/// row, channel by channel (used only with a coarser level).
struct NeighbourhoodTerms {
  std::vector<int> value;
  std::vector<std::ptrdiff_t> offset;
  std::vector<int> row_end;
  int coarse_radius = 0;
  int coarse_first = 0;

  void clear();
  /// The c channels of the gathered sample whose first value is at index
  /// `first`, against the exemplar pixel (dx, dy) from the candidate's, in an
  /// exemplar of width w and c channels.
  void addSample(int first, int dx, int dy, int w, int c);
  /// Ends a fine row.
  void endRow() { row_end.push_back(static_cast<int>(value.size())); }
};

/// The search's choice among the candidates offered so far, in its order: the
/// least distance, ties to the lower exemplar row, then column.
struct BestCandidate {
  ExemplarCoord q;
  float d;
  void offer(ExemplarCoord c, float dc) {
    if (dc < d || (dc == d && (c.y < q.y || (c.y == q.y && c.x < q.x)))) {
      d = dc;
      q = c;
    }
  }
};

/// out[l] = the squared distance of the gathered values n to the exemplar at
/// q[l] (l < count <= kCandidateBatch): the sum over t's terms in their order.
/// A sum above `bound` may be partial (the rest is skipped once every sum is
/// above it after a fine row); it is still above `bound`.
void candidateDistances(const Level& ex, const Level* coarse, const NeighbourhoodTerms& t,
                        const float* n, const ExemplarCoord* q, int count, float bound, float* out);

/// Offers q[0..count) to `best` in order, each with its distance, as offering
/// them one by one with the one-candidate distance would (count of any size).
void offerCandidates(const Level& ex, const Level* coarse, const NeighbourhoodTerms& t,
                     const float* n, const ExemplarCoord* q, std::size_t count,
                     BestCandidate& best);

}  // namespace vfd::texsynth::detail
