#include "vfd/core/geodesic_fmm.hpp"

#include <cmath>
#include <numbers>
#include <queue>
#include <string>
#include <utility>

#include "vfd/core/errors.hpp"

namespace vfd {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Updates at a corner C (the origin of a 2D frame) from two known vertices at
// p1 and p2 (counter-clockwise about C) with distances t1 and t2. Both accept
// a value only when the characteristic reaching C passes between p1 and p2
// (upwind); otherwise they return infinity.
//
// Planar front (Kimmel-Sethian): T(x) = T_C + n.(x - C) with |n| = 1, the
// larger root of the quadratic |n|^2 = 1, also required to be causal
// (T_C >= max(t1, t2), their condition u < t).
double planarUpdate(const Vec2& p1, double t1, const Vec2& p2, double t2) {
  const double g11 = p1.squaredNorm(), g12 = p1.dot(p2), g22 = p2.squaredNorm();
  const double det = g11 * g22 - g12 * g12;
  if (!(det > 0.0)) return kInf;
  const double i11 = g22 / det, i12 = -g12 / det, i22 = g11 / det;
  const double s1 = i11 + 2.0 * i12 + i22;                // 1' G^-1 1
  const double st = (i11 + i12) * t1 + (i12 + i22) * t2;  // 1' G^-1 t
  const double tt = i11 * t1 * t1 + 2.0 * i12 * t1 * t2 + i22 * t2 * t2;
  const double disc = st * st - s1 * (tt - 1.0);
  if (disc < 0.0) return kInf;
  const double t = (st + std::sqrt(disc)) / s1;
  if (t < std::max(t1, t2)) return kInf;
  // n in the basis (p1, p2) is G^-1 (t - T); -n must lie in their cone.
  const double w1 = t1 - t, w2 = t2 - t;
  if (i11 * w1 + i12 * w2 > 0.0 || i12 * w1 + i22 * w2 > 0.0) return kInf;
  return t;
}

// Circular front: the virtual point source S unfolded into the triangle's
// plane with |S - p1| = t1, |S - p2| = t2 on the far side of p1 p2; T_C = |S|.
// Exact on developable surfaces where the unfolding is consistent.
double circularUpdate(const Vec2& p1, double t1, const Vec2& p2, double t2) {
  const Vec2 e = p2 - p1;
  const double L2 = e.squaredNorm();
  if (!(L2 > 0.0)) return kInf;
  const double L = std::sqrt(L2);
  const double x = (t1 * t1 - t2 * t2 + L2) / (2.0 * L);
  const double y2 = t1 * t1 - x * x;
  if (y2 < 0.0) return kInf;
  const Vec2 eh = e / L;
  const Vec2 out(eh.y(), -eh.x());  // right of p1 -> p2: away from C (C is on the left)
  const Vec2 S = p1 + x * eh + std::sqrt(y2) * out;
  const double c1 = p1.x() * S.y() - p1.y() * S.x();  // S counter-clockwise of p1
  const double c2 = S.x() * p2.y() - S.y() * p2.x();  // S clockwise of p2
  if (c1 < 0.0 || c2 < 0.0) return kInf;
  // No causality test: near a point source the exact value may be below
  // max(t1, t2) (the ray crosses p1 p2 near the closer end); accepting it
  // keeps the plane exact and the sweep still accepts each vertex once.
  return S.norm();
}
}  // namespace

FastMarching::FastMarching(std::shared_ptr<const Mesh> mesh, const FastMarchingOptions& options)
    : mesh_(std::move(mesh)), options_(options) {
  if (!mesh_) throw InvalidInputError("FastMarching: null mesh");
  const Mesh& m = *mesh_;
  const int nh = m.numHalfedges();
  corners_.resize(nh);
  for (int h = 0; h < nh; ++h) {
    const int f = Mesh::faceOf(h), c = Mesh::cornerOf(h);
    const auto& t = m.face(f);
    Corner& k = corners_[h];
    k.p = t[c];
    k.a = t[(c + 1) % 3];
    k.b = t[(c + 2) % 3];
    const Vec3 a = m.position(k.a) - m.position(k.p);
    const Vec3 b = m.position(k.b) - m.position(k.p);
    k.la = a.norm();
    k.lb = b.norm();
    k.bx = a.dot(b) / k.la;
    k.by = std::sqrt(std::max(0.0, b.squaredNorm() - k.bx * k.bx));
  }
  if (options_.unfold_obtuse) {
    const double half_pi = 0.5 * std::numbers::pi;
    for (int h = 0; h < nh; ++h) {
      const int f = Mesh::faceOf(h), c = Mesh::cornerOf(h);
      const double gamma = m.cornerAngle(f, c);
      if (gamma <= half_pi) continue;
      // Corner frame: C at the origin, A on +x, B at angle gamma.
      Vec2 P(corners_[h].la, 0.0), Q(corners_[h].bx, corners_[h].by);
      int pv = m.face(f)[(c + 1) % 3], qv = m.face(f)[(c + 2) % 3];
      const Vec2 lo(std::cos(gamma - half_pi), std::sin(gamma - half_pi));  // cone boundary near A
      const Vec2 hi(0.0, 1.0);                                              // cone boundary near B
      const Vec2 mid = (lo + hi).normalized();
      int cur = 3 * f + (c + 1) % 3;  // half-edge A -> B, C on its left
      for (int step = 0; step < options_.max_unfold_steps; ++step) {
        const int tw = m.twin(cur);
        if (tw < 0) break;
        const int xv = m.head(Mesh::next(tw));
        const Vec2 e = Q - P;
        const double L = e.norm();
        const double lp = (m.position(xv) - m.position(pv)).norm();
        const double lq = (m.position(xv) - m.position(qv)).norm();
        const double x = (lp * lp - lq * lq + L * L) / (2.0 * L);
        const double y = std::sqrt(std::max(0.0, lp * lp - x * x));
        const Vec2 eh = e / L;
        const Vec2 X = P + x * eh + y * Vec2(eh.y(), -eh.x());  // right of P -> Q
        if (X.dot(mid) <= 0.0) break;
        const double cross_lo = lo.x() * X.y() - lo.y() * X.x();
        const double cross_hi = X.x() * hi.y() - X.y() * hi.x();
        if (cross_lo > 0.0 && cross_hi > 0.0) {
          corners_[h].split = static_cast<int>(splits_.size());
          splits_.push_back({xv, X.x(), X.y()});
          split_corner_.push_back(h);
          break;
        }
        if (cross_lo <= 0.0) {  // X on A's side: the cone crosses edge X -> Q
          cur = Mesh::prev(tw);
          P = X;
          pv = xv;
        } else {  // X on B's side: the cone crosses edge P -> X
          cur = Mesh::next(tw);
          Q = X;
          qv = xv;
        }
      }
    }
  }
  split_corners_ = static_cast<int>(splits_.size());

  // Breadth-first renumbering (per component) for memory locality.
  const int n = m.numVertices();
  to_internal_.assign(n, -1);
  to_original_.clear();
  to_original_.reserve(n);
  for (int s0 = 0; s0 < n; ++s0) {
    if (to_internal_[s0] >= 0) continue;
    size_t head = to_original_.size();
    to_internal_[s0] = static_cast<int>(to_original_.size());
    to_original_.push_back(s0);
    while (head < to_original_.size()) {
      const int v = to_original_[head++];
      for (int h : m.outgoing(v)) {
        for (int u : {m.head(h), m.tail(Mesh::prev(h))}) {
          if (to_internal_[u] >= 0) continue;
          to_internal_[u] = static_cast<int>(to_original_.size());
          to_original_.push_back(u);
        }
      }
    }
  }
  for (Corner& k : corners_) {
    k.p = to_internal_[k.p];
    k.a = to_internal_[k.a];
    k.b = to_internal_[k.b];
  }
  for (Split& sp : splits_) sp.vertex = to_internal_[sp.vertex];
  ring_start_.assign(n + 1, 0);
  for (int i = 0; i < n; ++i)
    ring_start_[i + 1] = ring_start_[i] + 2 * static_cast<int>(m.outgoing(to_original_[i]).size());
  ring_.resize(ring_start_.back());
  for (int i = 0; i < n; ++i) {
    int j = ring_start_[i];
    for (int h : m.outgoing(to_original_[i])) {  // h = v -> p: the corners of p and q
      for (int k : {Mesh::next(h), Mesh::prev(h)}) {
        ring_[j].corner = corners_[k];
        ring_[j].from_a = corners_[k].a == i;
        ++j;
      }
    }
  }
  virtual_start_.assign(n + 1, 0);
  for (const Split& sp : splits_) ++virtual_start_[sp.vertex + 1];
  for (int v = 0; v < n; ++v) virtual_start_[v + 1] += virtual_start_[v];
  virtual_corners_.assign(splits_.size(), -1);
  std::vector<int> fill(virtual_start_.begin(), virtual_start_.end() - 1);
  for (size_t i = 0; i < splits_.size(); ++i)
    virtual_corners_[fill[splits_[i].vertex]++] = static_cast<int>(i);
}

std::vector<double> FastMarching::distance(const SurfacePoint& source) const {
  return distance(std::vector<SurfacePoint>{source});
}

std::vector<double> FastMarching::distance(const std::vector<SurfacePoint>& sources) const {
  const Mesh& m = *mesh_;
  const int n = m.numVertices();
  std::vector<double> dist(n, kInf);
  std::vector<char> done(n, 0);
  using Entry = std::pair<double, int>;
  std::vector<Entry> storage;
  storage.reserve(static_cast<size_t>(n) * 2);
  std::priority_queue<Entry, std::vector<Entry>, std::greater<>> heap(std::greater<>{},
                                                                      std::move(storage));
  for (const SurfacePoint& s : sources) {
    if (s.face < 0 || s.face >= m.numFaces())
      throw InvalidInputError("fast marching: source face " + std::to_string(s.face) +
                              " is out of range [0, " + std::to_string(m.numFaces()) + ")");
    // The source face's vertices and their 1-rings start at the straight-line
    // distance: exact in the face and on a flat neighbourhood, and within
    // O(h^3 kappa^2) on a smooth surface, where the wave front is too curved
    // for the marching updates to be accurate.
    const Vec3 x = s.position(m);
    auto seed = [&](int original) {
      const int v = to_internal_[original];
      const double d = (m.position(original) - x).norm();
      if (d < dist[v]) {
        dist[v] = d;
        heap.emplace(d, v);
      }
    };
    for (int c = 0; c < 3; ++c) {
      const int v = m.face(s.face)[c];
      seed(v);
      if (options_.seed_one_ring)
        for (int h : m.outgoing(v)) seed(m.head(h));
    }
  }

  // A vertex may improve after it was accepted (the circular front is not
  // causal near the source: a vertex can be reached exactly through a
  // triangle whose other vertex is farther). It is then reopened and
  // propagates again (label correcting); the relative margin keeps rounding
  // from reopening anything.
  auto relax = [&](int v, double d) {
    if (d < dist[v] * (1.0 - 1e-12)) {
      dist[v] = d;
      done[v] = 0;
      heap.emplace(d, v);
    }
  };
  const bool circular = options_.wavefront == Wavefront::Circular;
  auto tri = [circular](const Vec2& p1, double t1, const Vec2& p2, double t2) {
    return circular ? circularUpdate(p1, t1, p2, t2) : planarUpdate(p1, t1, p2, t2);
  };
  // Corner q (vertex P) after vertex `from` (one of its two neighbours in
  // the face) has been accepted.
  auto updateCorner = [&](const Corner& q, bool from_a, int from) {
    const Vec2 pa(q.la, 0.0), pb(q.bx, q.by);
    double best = dist[from] + (from_a ? q.la : q.lb);
    if (done[from_a ? q.b : q.a]) best = std::min(best, tri(pa, dist[q.a], pb, dist[q.b]));
    if (q.split >= 0 && done[splits_[q.split].vertex]) {
      const Split& s = splits_[q.split];
      const Vec2 pd(s.dx, s.dy);
      best = std::min(best, from_a ? tri(pa, dist[q.a], pd, dist[s.vertex])
                                   : tri(pd, dist[s.vertex], pb, dist[q.b]));
    }
    relax(q.p, best);
  };
  // Corner of split i after its virtual vertex has been accepted.
  auto updateVirtual = [&](int i) {
    const Corner& q = corners_[split_corner_[i]];
    const Split& s = splits_[i];
    const Vec2 pa(q.la, 0.0), pd(s.dx, s.dy);
    double best = dist[s.vertex] + pd.norm();
    if (done[q.a]) best = std::min(best, tri(pa, dist[q.a], pd, dist[s.vertex]));
    if (done[q.b]) best = std::min(best, tri(pd, dist[s.vertex], Vec2(q.bx, q.by), dist[q.b]));
    relax(q.p, best);
  };

  while (!heap.empty()) {
    const auto [d, v] = heap.top();
    heap.pop();
    if (done[v] || d > dist[v]) continue;
    if (d > options_.max_distance) {
      dist[v] = kInf;
      break;
    }
    done[v] = 1;
    for (int j = ring_start_[v]; j < ring_start_[v + 1]; ++j)
      updateCorner(ring_[j].corner, ring_[j].from_a, v);
    for (int j = virtual_start_[v]; j < virtual_start_[v + 1]; ++j) updateVirtual(virtual_corners_[j]);
  }
  std::vector<double> out(n);
  for (int i = 0; i < n; ++i)
    out[to_original_[i]] = (options_.max_distance < kInf && !done[i]) ? kInf : dist[i];
  return out;
}

std::vector<double> fastMarchingDistance(std::shared_ptr<const Mesh> mesh,
                                         const SurfacePoint& source,
                                         const FastMarchingOptions& options) {
  return FastMarching(std::move(mesh), options).distance(source);
}

}  // namespace vfd
