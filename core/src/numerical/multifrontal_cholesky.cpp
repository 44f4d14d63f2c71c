#include "numerical/multifrontal_cholesky.hpp"

#include <Eigen/Cholesky>
#include <algorithm>
#include <atomic>
#include <memory>
#include <thread>

#include "vfd/core/utilities/parallel.hpp"

namespace vfd {

namespace {

using Dense = Eigen::MatrixXd;
using DenseMap = Eigen::Map<Dense>;
using ConstDenseMap = Eigen::Map<const Dense>;

// Unknowns adjacent to each unknown (the off-diagonal pattern of a, made
// symmetric), in compressed rows.
struct Graph {
  std::vector<int> start, adj;
};

Graph adjacency(const Eigen::SparseMatrix<double>& a) {
  // The strict lower triangle, entered both ways (a is symmetric).
  const int n = static_cast<int>(a.rows());
  Graph g;
  g.start.assign(n + 1, 0);
  for (int j = 0; j < a.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, j); it; ++it)
      if (it.row() > j) {
        ++g.start[it.row() + 1];
        ++g.start[j + 1];
      }
  for (int i = 0; i < n; ++i) g.start[i + 1] += g.start[i];
  g.adj.resize(g.start[n]);
  std::vector<int> fill(g.start.begin(), g.start.end() - 1);
  for (int j = 0; j < a.outerSize(); ++j)
    for (Eigen::SparseMatrix<double>::InnerIterator it(a, j); it; ++it)
      if (it.row() > j) {
        g.adj[fill[it.row()]++] = j;
        g.adj[fill[j]++] = static_cast<int>(it.row());
      }
  return g;
}

// Entries of the packed columns 0..s-1 of an m-row panel: column j holds
// rows j..m-1.
long long packedSize(long long m, long long s) {
  return s * m - s * (s - 1) / 2;
}

// Forward substitution with one node's packed panel (s own rows, then b
// boundary rows) for K right-hand sides interleaved by row: the own rows y
// (s x K) are solved in place and the boundary rows' updates are
// accumulated in acc (b x K, added to).
template <int K>
void forwardPanel(const double* col, int s, int b, double* y, double* acc, int k) {
  const int kk = K > 0 ? K : k;
  for (int j = 0; j < s; ++j) {
    const int len = s - j;  // own rows from the diagonal
    double x[K > 0 ? K : 16];
    for (int c = 0; c < kk; ++c) x[c] = y[j * kk + c] /= col[0];
    for (int i = 1; i < len; ++i)
      for (int c = 0; c < kk; ++c) y[(j + i) * kk + c] -= col[i] * x[c];
    const double* lb = col + len;
    for (int i = 0; i < b; ++i)
      for (int c = 0; c < kk; ++c) acc[i * kk + c] -= lb[i] * x[c];
    col += len + b;
  }
}

// Backward substitution L^T with the same panel: the own rows y are solved
// in place, the boundary rows' values (already solved) are in z.
template <int K>
void backwardPanel(const double* panel, int s, int b, double* y, const double* z, int k) {
  const int kk = K > 0 ? K : k;
  const int m = s + b;
  for (int j = s - 1; j >= 0; --j) {
    const double* col = panel + packedSize(m, j);
    const int len = s - j;
    double a[K > 0 ? K : 16];
    for (int c = 0; c < kk; ++c) a[c] = y[j * kk + c];
    for (int i = 1; i < len; ++i)
      for (int c = 0; c < kk; ++c) a[c] -= col[i] * y[(j + i) * kk + c];
    const double* lb = col + len;
    for (int i = 0; i < b; ++i)
      for (int c = 0; c < kk; ++c) a[c] -= lb[i] * z[i * kk + c];
    for (int c = 0; c < kk; ++c) y[j * kk + c] = a[c] / col[0];
  }
}

// Recursive geometric bisection of work[lo, hi) into nodes in post-order.
struct Dissection {
  const Graph& graph;
  const std::vector<Vec3>& points;
  int leaf;
  std::vector<int> work;   // unknowns, permuted in place
  std::vector<int> stamp;  // per unknown: the cut that last marked it
  int cut = 0;
  std::vector<int> order;  // elimination order (position -> unknown)
  struct Part {
    int begin, end, children, first;  // own positions, child count, first node of subtree
  };
  std::vector<Part> parts;

  int emit(int lo, int hi, int children, int first) {
    const int begin = static_cast<int>(order.size());
    order.insert(order.end(), work.begin() + lo, work.begin() + hi);
    parts.push_back({begin, static_cast<int>(order.size()), children, first});
    return static_cast<int>(parts.size()) - 1;
  }

  // Returns the index of the subtree's root node.
  int split(int lo, int hi) {
    const int first = static_cast<int>(parts.size());
    if (hi - lo <= leaf) return emit(lo, hi, 0, first);
    Vec3 low = points[work[lo]], high = low;
    for (int k = lo + 1; k < hi; ++k) {
      low = low.cwiseMin(points[work[k]]);
      high = high.cwiseMax(points[work[k]]);
    }
    int axis = 0;
    (high - low).maxCoeff(&axis);
    // Cut at the median coordinate, ties to the far side: on a grid the cut
    // then runs along a grid line instead of zigzagging through one.
    const int half = lo + (hi - lo) / 2;
    std::nth_element(work.begin() + lo, work.begin() + half, work.begin() + hi,
                     [&](int u, int v) { return points[u][axis] < points[v][axis]; });
    const double at = points[work[half]][axis];
    int mid = static_cast<int>(std::partition(work.begin() + lo, work.begin() + hi,
                                              [&](int u) { return points[u][axis] < at; }) -
                               work.begin());
    if (mid == lo)  // the median is the lowest coordinate: ties to the near side
      mid = static_cast<int>(std::partition(work.begin() + lo, work.begin() + hi,
                                            [&](int u) { return points[u][axis] <= at; }) -
                             work.begin());
    if (mid == hi) return emit(lo, hi, 0, first);  // all points coincide
    // Near side [lo, mid); the far side's unknowns that touch it form the
    // separator, moved to the end of the range.
    ++cut;
    for (int k = lo; k < mid; ++k) stamp[work[k]] = cut;
    auto touches_near = [&](int u) {
      for (int p = graph.start[u]; p < graph.start[u + 1]; ++p)
        if (stamp[graph.adj[p]] == cut) return true;
      return false;
    };
    const int sep = static_cast<int>(std::partition(work.begin() + mid, work.begin() + hi,
                                                    [&](int u) { return !touches_near(u); }) -
                                     work.begin());
    if (sep == mid) return emit(lo, hi, 0, first);  // no far side left: cut no further
    split(lo, mid);
    split(mid, sep);
    return emit(sep, hi, 2, first);
  }
};

}  // namespace

MultifrontalCholesky::MultifrontalCholesky(const Eigen::SparseMatrix<double>& a,
                                           const std::vector<Vec3>& points,
                                           const MultifrontalOptions& options) {
  n_ = static_cast<int>(a.rows());
  if (a.cols() != n_ || static_cast<int>(points.size()) != n_) return;
  if (n_ == 0) {
    ok_ = true;
    return;
  }
  const Graph graph = adjacency(a);

  // Ordering.
  Dissection d{graph, points, std::max(options.leaf_size, 1), {}, {}, 0, {}, {}};
  d.work.resize(n_);
  for (int i = 0; i < n_; ++i) d.work[i] = i;
  d.stamp.assign(n_, 0);
  d.order.reserve(n_);
  d.split(0, n_);
  perm_ = std::move(d.order);
  pos_.assign(n_, 0);
  for (int p = 0; p < n_; ++p) pos_[perm_[p]] = p;

  // Symbolic: each node's boundary, the later positions its own unknowns are
  // coupled to directly or through the fill of its children's fronts.
  const int nn = static_cast<int>(d.parts.size());
  nodes_.resize(nn);
  std::vector<int> mark(n_, -1);
  std::vector<int> bnd;
  long long panel = 0;
  size_t max_front = 0;
  for (int t = 0; t < nn; ++t) {
    Node& node = nodes_[t];
    node.begin = d.parts[t].begin;
    node.end = d.parts[t].end;
    node.children = d.parts[t].children;
    bnd.clear();
    auto add = [&](int p) {
      if (p >= node.end && mark[p] != t) {
        mark[p] = t;
        bnd.push_back(p);
      }
    };
    for (int p = node.begin; p < node.end; ++p) {
      const int u = perm_[p];
      for (int q = graph.start[u]; q < graph.start[u + 1]; ++q) add(pos_[graph.adj[q]]);
    }
    for (int c = t - 1, k = 0; k < node.children; ++k) {
      for (int q = nodes_[c].bnd_begin; q < nodes_[c].bnd_end; ++q) add(bnd_[q]);
      c = d.parts[c].first - 1;  // the previous sibling ends where this subtree starts
    }
    std::sort(bnd.begin(), bnd.end());
    node.bnd_begin = static_cast<int>(bnd_.size());
    bnd_.insert(bnd_.end(), bnd.begin(), bnd.end());
    node.bnd_end = static_cast<int>(bnd_.size());
    node.panel = panel;
    const size_t m = static_cast<size_t>(node.own() + node.boundary());
    panel += packedSize(static_cast<long long>(m), node.own());
    max_front = std::max(max_front, m);
  }
  values_.resize(static_cast<size_t>(panel));

  // Numeric. Each worker keeps a stack of update matrices (the Schur
  // complement, b x b over the boundary, that a node passes to its parent);
  // in post-order a node's children are the top entries when it comes.
  struct Update {
    int node;
    size_t offset;
  };
  struct Worker {
    std::unique_ptr<double[]> front;  // not zeroed: each node zeroes its lower triangle
    std::vector<double> stack;
    std::vector<Update> updates;
    std::vector<int> local;  // position -> row of the current front
  };
  using Kid = std::pair<int, const double*>;  // child node, its update matrix
  // Assembles and partially factors node t's front in w.front: its panel
  // goes to values_, its update stays in the front's lower right block.
  auto factorNode = [&](int t, Worker& w, const std::vector<Kid>& kids) {
    const Node& node = nodes_[t];
    const int s = node.own(), b = node.boundary(), m = s + b;
    for (int p = node.begin; p < node.end; ++p) w.local[p] = p - node.begin;
    for (int k = 0; k < b; ++k) w.local[bnd_[node.bnd_begin + k]] = s + k;
    DenseMap F(w.front.get(), m, m);
    // Only the lower triangle of a front is ever read: assembly, extend-add,
    // the LLT of F11, the solve for F21 and the rank update of F22 all work
    // below the diagonal, and the panel and the update are taken from there.
    // Zeroing the upper part too was 10 % of a 256^2 cancellation's work.
    for (int j = 0; j < m; ++j) F.col(j).tail(m - j).setZero();
    // A's lower triangle (in elimination order) in the own columns.
    for (int p = node.begin; p < node.end; ++p) {
      const int col = p - node.begin;
      for (Eigen::SparseMatrix<double>::InnerIterator it(a, perm_[p]); it; ++it) {
        const int q = pos_[it.row()];
        if (q >= p) F(w.local[q], col) += it.value();
      }
    }
    // Extend-add of the children's updates (their boundaries are sorted, so
    // lower stays lower).
    for (const auto& [c, data] : kids) {
      const int cb = nodes_[c].boundary();
      const ConstDenseMap U(data, cb, cb);
      const int* cidx = bnd_.data() + nodes_[c].bnd_begin;
      for (int j = 0; j < cb; ++j) {
        const int lj = w.local[cidx[j]];
        for (int i = j; i < cb; ++i) F(w.local[cidx[i]], lj) += U(i, j);
      }
    }
    if (s == 0) return true;
    Eigen::Ref<Dense> F11 = F.topLeftCorner(s, s);
    const Eigen::LLT<Eigen::Ref<Dense>> llt(F11);  // in place: L11 in F11's lower triangle
    if (llt.info() != Eigen::Success) return false;
    if (b > 0) {
      auto F21 = F.bottomLeftCorner(b, s);
      F11.triangularView<Eigen::Lower>().transpose().solveInPlace<Eigen::OnTheRight>(F21);
      F.bottomRightCorner(b, b).selfadjointView<Eigen::Lower>().rankUpdate(F21, -1.0);
    }
    // Keep the factor's columns packed: column j from its diagonal down.
    double* out = values_.data() + node.panel;
    for (int j = 0; j < s; ++j) {
      const double* col = F.data() + static_cast<size_t>(j) * m + j;
      out = std::copy(col, col + (m - j), out);
    }
    return true;
  };
  // Nodes [lo, hi), whose children all lie in the range.
  auto factorRange = [&](int lo, int hi, Worker& w) {
    std::vector<Kid> kids;
    for (int t = lo; t < hi; ++t) {
      size_t top = w.updates.size();
      while (top > 0 && w.updates[top - 1].node >= d.parts[t].first) --top;
      kids.clear();
      for (size_t k = top; k < w.updates.size(); ++k)
        kids.emplace_back(w.updates[k].node, w.stack.data() + w.updates[k].offset);
      if (!factorNode(t, w, kids)) return false;
      if (top < w.updates.size()) {
        w.stack.resize(w.updates[top].offset);
        w.updates.resize(top);
      }
      const int s = nodes_[t].own(), b = nodes_[t].boundary();
      if (b > 0) {
        const size_t off = w.stack.size();
        w.stack.resize(off + static_cast<size_t>(b) * b);
        // The update's lower triangle (all the parent's extend-add reads).
        DenseMap U(w.stack.data() + off, b, b);
        const auto F22 = DenseMap(w.front.get(), s + b, s + b).bottomRightCorner(b, b);
        for (int j = 0; j < b; ++j) U.col(j).tail(b - j) = F22.col(j).tail(b - j);
        w.updates.push_back({t, off});
      }
    }
    return true;
  };
  // The most the update stack holds when one worker runs every node in
  // post-order (a half of the root never holds more), so that it is
  // allocated once instead of growing by copies.
  size_t peak = 0;
  {
    std::vector<std::pair<int, size_t>> pending;  // node, entries of its update
    size_t held = 0;
    for (int t = 0; t < nn; ++t) {
      while (!pending.empty() && pending.back().first >= d.parts[t].first) {
        held -= pending.back().second;
        pending.pop_back();
      }
      const size_t b = static_cast<size_t>(nodes_[t].boundary());
      if (b == 0) continue;
      pending.emplace_back(t, b * b);
      held += b * b;
      peak = std::max(peak, held);
    }
  }
  auto makeWorker = [&] {
    Worker w;
    w.front.reset(new double[max_front * max_front]);
    w.stack.reserve(peak);
    w.local.assign(n_, 0);
    return w;
  };
  const int root = nn - 1;
  if (resolveThreads(options.threads) < 2 || nodes_[root].children != 2 || n_ < 2000) {
    Worker w = makeWorker();
    ok_ = factorRange(0, nn, w);
    return;
  }
  // The root's two halves on two threads, nodes [0, half) and [half, root),
  // then the root from both stacks (left first, as on one thread). The
  // second half goes to whichever thread claims it first: on a busy machine
  // the helper may not have started when the caller is done with the first,
  // and then the caller factors it too instead of waiting. The arithmetic is
  // the same whichever thread runs it.
  const int half = d.parts[root - 1].first;
  Worker w0 = makeWorker(), w1 = makeWorker();
  std::atomic<bool> claimed{false};
  bool ok1 = false;
  auto secondHalf = [&] {
    if (!claimed.exchange(true)) ok1 = factorRange(half, root, w1);
  };
  std::thread other(secondHalf);
  const bool ok0 = factorRange(0, half, w0);
  if (ok0)
    secondHalf();
  else
    claimed = true;  // not positive definite: the other half is not needed
  other.join();
  if (!ok0 || !ok1) return;
  std::vector<Kid> kids;
  for (const Worker* w : {&w0, &w1})
    for (const Update& u : w->updates) kids.emplace_back(u.node, w->stack.data() + u.offset);
  ok_ = factorNode(root, w0, kids);
}

Eigen::MatrixXd MultifrontalCholesky::solve(const Eigen::MatrixXd& b) const {
  const int k = static_cast<int>(b.cols());
  if (k > 16) {  // the kernels keep a row of right-hand sides on the stack
    Eigen::MatrixXd x(n_, k);
    for (int c0 = 0; c0 < k; c0 += 16) {
      const int w = std::min(16, k - c0);
      x.middleCols(c0, w) = solve(b.middleCols(c0, w));
    }
    return x;
  }
  // Right-hand sides interleaved by row, in elimination order: a node's own
  // rows are contiguous and each boundary row is one short run.
  std::vector<double> y(static_cast<size_t>(n_) * k), acc;
  for (int p = 0; p < n_; ++p)
    for (int c = 0; c < k; ++c) y[static_cast<size_t>(p) * k + c] = b(perm_[p], c);
  auto forward = k == 1 ? forwardPanel<1> : k == 2 ? forwardPanel<2> : forwardPanel<0>;
  auto backward = k == 1 ? backwardPanel<1> : k == 2 ? backwardPanel<2> : backwardPanel<0>;
  for (const Node& node : nodes_) {
    const int s = node.own(), bn = node.boundary();
    if (s == 0) continue;
    acc.assign(static_cast<size_t>(bn) * k, 0.0);
    forward(values_.data() + node.panel, s, bn, y.data() + static_cast<size_t>(node.begin) * k,
            acc.data(), k);
    const int* idx = bnd_.data() + node.bnd_begin;
    for (int i = 0; i < bn; ++i)
      for (int c = 0; c < k; ++c) y[static_cast<size_t>(idx[i]) * k + c] += acc[i * k + c];
  }
  for (auto it = nodes_.rbegin(); it != nodes_.rend(); ++it) {
    const Node& node = *it;
    const int s = node.own(), bn = node.boundary();
    if (s == 0) continue;
    acc.resize(static_cast<size_t>(bn) * k);
    const int* idx = bnd_.data() + node.bnd_begin;
    for (int i = 0; i < bn; ++i)
      for (int c = 0; c < k; ++c) acc[i * k + c] = y[static_cast<size_t>(idx[i]) * k + c];
    backward(values_.data() + node.panel, s, bn, y.data() + static_cast<size_t>(node.begin) * k,
             acc.data(), k);
  }
  Eigen::MatrixXd x(n_, k);
  for (int p = 0; p < n_; ++p)
    for (int c = 0; c < k; ++c) x(perm_[p], c) = y[static_cast<size_t>(p) * k + c];
  return x;
}

}  // namespace vfd
