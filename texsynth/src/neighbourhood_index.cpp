#include "neighbourhood_index.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>

#include "vfd/core/utilities/parallel.hpp"

namespace vfd::texsynth::detail {

namespace {

constexpr int kLeafSize = 8;
// Leaves a query may visit (approximate nearest neighbours, deterministic):
// the fallback per pixel, and the k-coherence sets built once per level.
constexpr int kQueryLeaves = 2;
constexpr int kSetLeaves = 64;

}  // namespace

NeighbourhoodIndex::NeighbourhoodIndex(const Level& ex, int K, int dims, int k, int threads)
    : w_(ex.w), h_(ex.h), r_(K / 2), n_values_(K * K * ex.c), k_(k) {
  dims_ = std::clamp(dims, 1, n_values_);
  const int iw = w_ - 2 * r_, ih = h_ - 2 * r_;
  const int n = std::max(0, iw) * std::max(0, ih);
  std::vector<float> values(static_cast<size_t>(n) * n_values_);
  coord_.resize(n);
  for (int y = 0; y < ih; ++y)
    for (int x = 0; x < iw; ++x) {
      const int i = y * iw + x;
      coord_[i] = {x + r_, y + r_};
      float* out = &values[static_cast<size_t>(i) * n_values_];
      for (int j = -r_; j <= r_; ++j) {
        const float* row = ex.at(x, y + r_ + j);
        std::copy(row, row + K * ex.c, out);
        out += K * ex.c;
      }
    }
  // PCA: the covariance's leading eigenvectors.
  mean_.assign(n_values_, 0.f);
  for (int i = 0; i < n; ++i)
    for (int d = 0; d < n_values_; ++d) mean_[d] += values[static_cast<size_t>(i) * n_values_ + d];
  for (float& m : mean_) m /= std::max(1, n);
  Eigen::MatrixXd cov = Eigen::MatrixXd::Zero(n_values_, n_values_);
  Eigen::VectorXd v(n_values_);
  for (int i = 0; i < n; ++i) {
    for (int d = 0; d < n_values_; ++d)
      v[d] = values[static_cast<size_t>(i) * n_values_ + d] - mean_[d];
    cov.selfadjointView<Eigen::Lower>().rankUpdate(v);
  }
  cov = cov.selfadjointView<Eigen::Lower>();
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(cov);
  basis_.resize(static_cast<size_t>(dims_) * n_values_);
  for (int d = 0; d < dims_; ++d)
    for (int e = 0; e < n_values_; ++e)
      basis_[static_cast<size_t>(d) * n_values_ + e] =
          static_cast<float>(eig.eigenvectors()(e, n_values_ - 1 - d));
  projected_.resize(static_cast<size_t>(n) * dims_);
  parallelChunks(
      n, threads,
      [&](long long b, long long e, int) {
        for (long long i = b; i < e; ++i)
          project(&values[static_cast<size_t>(i) * n_values_], &projected_[i * dims_]);
      },
      1024);
  points_.resize(n);
  for (int i = 0; i < n; ++i) points_[i] = i;
  if (n > 0) build(0, n);
  // k-coherence sets: nearest others at least a radius away (Chebyshev).
  sets_.assign(static_cast<size_t>(n) * k_, {});
  set_count_.assign(n, 0);
  parallelChunks(
      n, threads,
      [&](long long b, long long e, int) {
        std::vector<std::pair<float, int>> best;
        for (long long i = b; i < e; ++i) {
          best.clear();
          int leaves = kSetLeaves;
          search(0, &projected_[i * dims_], 4 * k_ + 16, best, leaves);
          std::sort(best.begin(), best.end());
          int c = 0;
          for (const auto& [dist, j] : best) {
            if (c == k_) break;
            if (std::max(std::abs(coord_[j].x - coord_[i].x),
                         std::abs(coord_[j].y - coord_[i].y)) <= r_)
              continue;
            sets_[i * k_ + c++] = coord_[j];
          }
          set_count_[i] = c;
        }
      },
      256);
}

void NeighbourhoodIndex::project(const float* values, float* out) const {
  for (int d = 0; d < dims_; ++d) {
    const float* b = &basis_[static_cast<size_t>(d) * n_values_];
    float s = 0;
    for (int e = 0; e < n_values_; ++e) s += b[e] * (values[e] - mean_[e]);
    out[d] = s;
  }
}

int NeighbourhoodIndex::build(int lo, int hi) {
  const int id = static_cast<int>(nodes_.size());
  nodes_.push_back({lo, hi});
  if (hi - lo <= kLeafSize) return id;
  // Split the widest dimension at its median.
  int axis = 0;
  float spread = -1;
  for (int d = 0; d < dims_; ++d) {
    float mn = std::numeric_limits<float>::max(), mx = -mn;
    for (int i = lo; i < hi; ++i) {
      const float x = projected_[static_cast<size_t>(points_[i]) * dims_ + d];
      mn = std::min(mn, x);
      mx = std::max(mx, x);
    }
    if (mx - mn > spread) {
      spread = mx - mn;
      axis = d;
    }
  }
  const int mid = (lo + hi) / 2;
  std::nth_element(points_.begin() + lo, points_.begin() + mid, points_.begin() + hi,
                   [&](int a, int b) {
                     const float fa = projected_[static_cast<size_t>(a) * dims_ + axis];
                     const float fb = projected_[static_cast<size_t>(b) * dims_ + axis];
                     return fa < fb || (fa == fb && a < b);
                   });
  const float split = projected_[static_cast<size_t>(points_[mid]) * dims_ + axis];
  const int left = build(lo, mid);
  const int right = build(mid, hi);
  nodes_[id].axis = axis;
  nodes_[id].split = split;
  nodes_[id].left = left;
  nodes_[id].right = right;
  return id;
}

void NeighbourhoodIndex::search(int node, const float* q, int k,
                                std::vector<std::pair<float, int>>& best, int& leaves) const {
  // best: a max-heap of (distance, point) holding up to k entries.
  const Node& nd = nodes_[node];
  if (nd.axis < 0) {
    --leaves;
    for (int i = nd.lo; i < nd.hi; ++i) {
      const int p = points_[i];
      const float* x = &projected_[static_cast<size_t>(p) * dims_];
      float s = 0;
      for (int d = 0; d < dims_; ++d) s += (x[d] - q[d]) * (x[d] - q[d]);
      const std::pair<float, int> e{s, p};
      if (static_cast<int>(best.size()) < k) {
        best.push_back(e);
        std::push_heap(best.begin(), best.end());
      } else if (e < best.front()) {
        std::pop_heap(best.begin(), best.end());
        best.back() = e;
        std::push_heap(best.begin(), best.end());
      }
    }
    return;
  }
  const float diff = q[nd.axis] - nd.split;
  const int near = diff < 0 ? nd.left : nd.right, far = diff < 0 ? nd.right : nd.left;
  search(near, q, k, best, leaves);
  // Approximate past the leaf budget: in 12 dimensions an exact
  // branch-and-bound visits most of the tree.
  if (leaves > 0 && (static_cast<int>(best.size()) < k || diff * diff < best.front().first))
    search(far, q, k, best, leaves);
}

ExemplarCoord NeighbourhoodIndex::nearest(const float* neighbourhood) const {
  if (coord_.empty()) return {r_, r_};
  std::vector<float> q(dims_);
  project(neighbourhood, q.data());
  std::vector<std::pair<float, int>> best;
  int leaves = kQueryLeaves;
  search(0, q.data(), 1, best, leaves);
  return coord_[best.front().second];
}

const ExemplarCoord* NeighbourhoodIndex::similar(ExemplarCoord q, int& count) const {
  const int iw = w_ - 2 * r_;
  const int i = (q.y - r_) * iw + (q.x - r_);
  count = set_count_[i];
  return &sets_[static_cast<size_t>(i) * k_];
}

}  // namespace vfd::texsynth::detail
