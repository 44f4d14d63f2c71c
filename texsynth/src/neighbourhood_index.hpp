#pragma once
// Internal: the search structures of the k-coherence search (Tong et al.
// 2002) over one exemplar level: the K x K neighbourhood of every interior
// exemplar pixel reduced by PCA to a few dimensions, a kd-tree over the
// reduced vectors (the non-coherent fallback: the exemplar pixel whose
// neighbourhood is nearest, in PCA space, to a given one; approximate: a
// query visits a fixed budget of leaves, nearest first), and each pixel's
// k-coherence set (the k pixels with the most similar neighbourhoods, at
// least a neighbourhood radius away from it, so they are other places).
#include <algorithm>
#include <cmath>
#include <cstdint>
#include <vector>

#include "exemplar_pyramid.hpp"
#include "vfd/texsynth/planar_synthesis.hpp"

namespace vfd::texsynth::detail {

class NeighbourhoodIndex {
 public:
  /// ex: the exemplar level; K: neighbourhood side (odd); dims: PCA
  /// dimensions kept (at most K * K * channels); k: size of each k-coherence
  /// set. Deterministic; `threads` only splits the work.
  NeighbourhoodIndex(const Level& ex, int K, int dims, int k, int threads);

  /// The interior exemplar pixel whose neighbourhood is nearest (PCA space)
  /// to `neighbourhood` (K * K * channels values, row-major, as in the
  /// exemplar around its centre).
  ExemplarCoord nearest(const float* neighbourhood) const;

  /// The k-coherence set of interior pixel q (fewer near the edges of small
  /// exemplars).
  const ExemplarCoord* similar(ExemplarCoord q, int& count) const;

 private:
  struct Node {
    int lo = 0, hi = 0;  // range of points_ (leaf when hi - lo <= leaf size)
    int axis = -1;       // split dimension, -1 for a leaf
    float split = 0;     // split value
    int left = -1, right = -1;
  };
  void project(const float* values, float* out) const;
  int build(int lo, int hi);
  /// The k nearest points in PCA space, visiting at most `leaves` leaves.
  void search(int node, const float* q, int k, std::vector<std::pair<float, int>>& best,
              int& leaves) const;

  int w_ = 0, h_ = 0, r_ = 0, n_values_ = 0, dims_ = 0, k_ = 0;
  std::vector<float> mean_;       // n_values_
  std::vector<float> basis_;      // dims_ x n_values_
  std::vector<float> projected_;  // per interior pixel, dims_
  std::vector<ExemplarCoord> coord_;
  std::vector<int> points_;  // permutation for the tree
  std::vector<Node> nodes_;
  std::vector<ExemplarCoord> sets_;  // k_ per interior pixel
  std::vector<int> set_count_;
};

/// Tries coherent candidate q unless tried already for this pixel (`seen`),
/// then, with an index, its k-coherence set.
template <class Try>
void tryCoherent(const NeighbourhoodIndex* index, ExemplarCoord q, std::vector<ExemplarCoord>& seen,
                 Try&& tryq) {
  // Neighbours in one coherent patch imply the same candidate.
  if (std::find(seen.begin(), seen.end(), q) != seen.end()) return;
  seen.push_back(q);
  tryq(q);
  if (!index) return;
  int count = 0;
  const ExemplarCoord* similar = index->similar(q, count);
  for (int k = 0; k < count; ++k) tryq(similar[k]);
}

/// The exemplar pixels a search may return: those a neighbourhood radius or
/// more from the edges.
struct Interior {
  int lo_x = 0, hi_x = 0, lo_y = 0, hi_y = 0;
  bool contains(int x, int y) const { return x >= lo_x && x <= hi_x && y >= lo_y && y <= hi_y; }
  /// The interior pixel a 64-bit random number picks.
  ExemplarCoord pick(std::uint64_t h) const {
    return {lo_x + static_cast<int>(h % static_cast<unsigned>(hi_x - lo_x + 1)),
            lo_y + static_cast<int>((h >> 32) % static_cast<unsigned>(hi_y - lo_y + 1))};
  }
};

/// The integer exemplar offsets to try for a neighbour at fractional offset
/// e whose nearest integer is `nearest` (written to out, returns how many):
/// `nearest`; with `both` (a texture scale is set), where e is not within
/// 1/4 of an integer, the two around it (a magnified texture repeats
/// coordinates, and rounding alone would always step).
inline int offsetCandidates(int nearest, float e, bool both, int* out) {
  if (!both || std::abs(e - std::round(e)) < 0.25f) {
    out[0] = nearest;
    return 1;
  }
  out[0] = static_cast<int>(std::floor(e));
  out[1] = out[0] + 1;
  return 2;
}

/// The coherent candidates of one neighbour (Ashikhmin 2001): the neighbour
/// holds exemplar coordinate `source` and sits at exemplar offset (ex, ey)
/// (nearest integers rx, ry) from the pixel or point, so the pixel continues
/// its patch at source minus that offset (both integer neighbours of a
/// fractional offset with `both`). Candidates off the interior are skipped:
/// clamping them would copy the border into runs. Each goes through
/// tryCoherent.
template <class Try>
void tryNeighbourCandidates(const NeighbourhoodIndex* index, ExemplarCoord source, int rx, int ry,
                            float ex, float ey, bool both, const Interior& interior,
                            std::vector<ExemplarCoord>& seen, Try&& tryq) {
  int xs[2], ys[2];
  const int nxs = offsetCandidates(rx, ex, both, xs), nys = offsetCandidates(ry, ey, both, ys);
  for (int a = 0; a < nxs; ++a)
    for (int b = 0; b < nys; ++b) {
      const int qx = source.x - xs[a], qy = source.y - ys[b];
      if (interior.contains(qx, qy)) tryCoherent(index, {qx, qy}, seen, tryq);
    }
}

}  // namespace vfd::texsynth::detail
