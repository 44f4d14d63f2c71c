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

/// The integer exemplar offsets to try for a neighbour at fractional
/// exemplar offset e (written to out, returns how many): the nearest one;
/// with `both` (a texture scale is set), where e is not within 1/4 of an
/// integer, the two around it (a magnified texture repeats coordinates, and
/// rounding alone would always step).
inline int offsetCandidates(float e, bool both, int* out) {
  const float r = std::round(e);
  if (!both || std::abs(e - r) < 0.25f) {
    out[0] = static_cast<int>(r);
    return 1;
  }
  out[0] = static_cast<int>(std::floor(e));
  out[1] = out[0] + 1;
  return 2;
}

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

}  // namespace vfd::texsynth::detail
