#include "vfd/core/geodesics/geodesic_fmm.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/large_array.hpp"
#include "vfd/core/utilities/parallel.hpp"

namespace vfd {

namespace {
constexpr double kInf = std::numeric_limits<double>::infinity();

// Both local solvers take the triangle in the frame of the known edge X -> Y
// (X at the origin, Y at (l, 0), the updated vertex P at (px, py), py > 0)
// with distances t1 at X and t2 at Y. Both accept a value only when the
// characteristic reaching P passes between X and Y (upwind); otherwise they
// return infinity.
//
// Planar front (Kimmel-Sethian): T(x) = T_P + n.(x - P) with |n| = 1, the
// larger root of the quadratic |n|^2 = 1, also required to be causal
// (T_P >= max(t1, t2), their condition u < t).
double planarUpdate(double l, double px, double py, double t1, double t2) {
  const Vec2 p1(-px, -py), p2(l - px, -py);  // X - P, Y - P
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
// plane with |S - X| = t1, |S - Y| = t2 on the far side of X Y (y < 0);
// T_P = |S - P|. Exact on developable surfaces where the unfolding is
// consistent.
double circularUpdate(double l, double inv2l, double px, double py, double t1, double t2) {
  const double x = (t1 - t2) * (t1 + t2) * inv2l + 0.5 * l;
  const double y2 = t1 * t1 - x * x;
  if (y2 < 0.0) return kInf;
  const double y = std::sqrt(y2);  // S = (x, -y)
  // Upwind: the segment P S crosses the x-axis inside [0, l]; it crosses at
  // (px y + x py) / (py + y), and py + y > 0.
  const double cross = px * y + x * py;
  if (cross < 0.0 || cross > l * (py + y)) return kInf;
  // No causality test: near a point source the exact value may be below
  // max(t1, t2) (the ray crosses X Y near the closer end); accepting it
  // keeps the plane exact and the sweep still accepts each vertex once.
  const double dx = x - px, dy = y + py;
  return std::sqrt(dx * dx + dy * dy);
}

// Min-heap of (distance, vertex) holding each vertex at most once, with
// decrease-key: a sweep pops every vertex once instead of once per
// improvement, and the heap stays as small as the narrow band.
class BandHeap {
 public:
  explicit BandHeap(int n) : pos_(n, -1) {}
  bool empty() const { return heap_.empty(); }
  int topVertex() const { return heap_.front().v; }
  // Inserts v or lowers its key (d must not exceed its current key).
  void push(double d, int v) {
    int i = pos_[v];
    if (i < 0) {
      i = static_cast<int>(heap_.size());
      heap_.push_back({d, v});
    }
    siftUp(i, {d, v});
  }
  std::pair<double, int> pop() {
    const Entry top = heap_.front();
    pos_[top.v] = -1;
    const Entry last = heap_.back();
    heap_.pop_back();
    if (!heap_.empty()) siftDown(last);
    return {top.d, top.v};
  }

 private:
  struct Entry {
    double d;
    int v;
  };
  void place(int i, const Entry& e) {
    heap_[i] = e;
    pos_[e.v] = i;
  }
  void siftUp(int i, const Entry& e) {
    while (i > 0) {
      const int parent = (i - 1) >> 1;
      if (!(e.d < heap_[parent].d)) break;
      place(i, heap_[parent]);
      i = parent;
    }
    place(i, e);
  }
  void siftDown(const Entry& e) {
    const int size = static_cast<int>(heap_.size());
    int i = 0;
    for (;;) {
      int c = 2 * i + 1;
      if (c >= size) break;
      if (c + 1 < size && heap_[c + 1].d < heap_[c].d) ++c;
      if (!(heap_[c].d < e.d)) break;
      place(i, heap_[c]);
      i = c;
    }
    place(i, e);
  }
  std::vector<Entry> heap_;
  std::vector<int> pos_;
};

// Update triangle of P from X = p1, Y = p2 given in any 2D frame with P at
// the origin and p1, p2 counter-clockwise about it.
template <class Tri>
Tri makeTri(const Vec2& p1, const Vec2& p2) {
  const Vec2 e = p2 - p1;
  const double l = e.norm();
  Tri t;
  t.l = l;
  t.inv2l = 0.5 / l;
  const Vec2 eh = e / l, left(-eh.y(), eh.x());
  t.px = -p1.dot(eh);
  t.py = -p1.dot(left);
  return t;
}
}  // namespace

double FastMarching::triUpdate(const Tri& t, double t1, double t2) const {
  return options_.wavefront == Wavefront::Circular
             ? circularUpdate(t.l, t.inv2l, t.px, t.py, t1, t2)
             : planarUpdate(t.l, t.px, t.py, t1, t2);
}

FastMarching::FastMarching(std::shared_ptr<const Mesh> mesh, const FastMarchingOptions& options)
    : mesh_(std::move(mesh)), options_(options) {
  if (!mesh_) throw InvalidInputError("FastMarching: null mesh");
  const Mesh& m = *mesh_;
  const int nh = m.numHalfedges();
  const int nf = m.numFaces();
  // Corner geometry in the corner's frame: P at the origin, A = (la, 0),
  // B = (bx, by) with by >= 0.
  struct CornerFrame {
    double la, bx, by;
  };
  // Computed where needed (not stored: writing and rereading 24 bytes a
  // corner cost more than the arithmetic). la is |A - P|, the edge length.
  auto frameOf = [&m](int h) {
    const int f = Mesh::faceOf(h), c = Mesh::cornerOf(h);
    const auto& t = m.face(f);
    const Vec3 a = m.position(t[(c + 1) % 3]) - m.position(t[c]);
    const Vec3 b = m.position(t[(c + 2) % 3]) - m.position(t[c]);
    CornerFrame k;
    k.la = a.norm();
    k.bx = a.dot(b) / k.la;
    k.by = std::sqrt(std::max(0.0, b.squaredNorm() - k.bx * k.bx));
    return k;
  };
  // The per-corner and per-face passes below run in parallel chunks; every
  // element gets the arithmetic of the sequential loop and per-chunk lists
  // are joined in chunk order, so nothing depends on the thread count. The
  // large arrays are LargeArrays: huge pages, and not zeroed where every
  // element is written (utilities/large_array.hpp). What is left of the
  // set-up's time is mostly the kernel clearing those pages: the fewer
  // bytes, the faster.
  const int threads = options_.threads;
  // Obtuse corners: the virtual vertex D (original id, corner-frame position).
  struct RawSplit {
    int corner = -1, vertex = -1;
    Vec2 at;
  };
  std::vector<RawSplit> raw;
  if (options_.unfold_obtuse) {
    const double half_pi = 0.5 * std::numbers::pi;
    std::vector<std::vector<RawSplit>> per_chunk(chunkWorkers(nh, threads));
    parallelChunks(nh, threads, [&](long long hb, long long he, int chunk) {
      std::vector<RawSplit>& found = per_chunk[chunk];
      for (int h = static_cast<int>(hb); h < he; ++h) {
        const int f = Mesh::faceOf(h), c = Mesh::cornerOf(h);
        const double gamma = m.cornerAngle(f, c);
        if (gamma <= half_pi) continue;
        // Corner frame: C at the origin, A on +x, B at angle gamma.
        const CornerFrame k = frameOf(h);
        Vec2 P(k.la, 0.0), Q(k.bx, k.by);
        int pv = m.face(f)[(c + 1) % 3], qv = m.face(f)[(c + 2) % 3];
        const Vec2 lo(std::cos(gamma - half_pi),
                      std::sin(gamma - half_pi));  // cone boundary near A
        const Vec2 hi(0.0, 1.0);                   // cone boundary near B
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
            found.push_back({h, xv, X});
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
    });
    for (const auto& part : per_chunk) raw.insert(raw.end(), part.begin(), part.end());
  }
  split_corners_ = static_cast<int>(raw.size());

  // Vertices renumbered along a Morton (Z-order) curve of their positions, so
  // that a wave front in any direction touches nearby memory.
  const int n = m.numVertices();
  {
    const Vec3 lo = m.bboxMin();
    const double extent = std::max((m.bboxMax() - lo).maxCoeff(), 1e-300);
    auto spread = [](std::uint64_t x) {  // 21 bits -> every third bit
      x &= 0x1fffff;
      x = (x | x << 32) & 0x1f00000000ffffULL;
      x = (x | x << 16) & 0x1f0000ff0000ffULL;
      x = (x | x << 8) & 0x100f00f00f00f00fULL;
      x = (x | x << 4) & 0x10c30c30c30c30c3ULL;
      x = (x | x << 2) & 0x1249249249249249ULL;
      return x;
    };
    LargeArray<std::pair<std::uint64_t, int>> keys(n);
    parallelChunks(n, threads, [&](long long vb, long long ve, int) {
      for (int v = static_cast<int>(vb); v < ve; ++v) {
        const Vec3 q = (m.position(v) - lo) / extent * 2097151.0;
        std::uint64_t code = 0;
        for (int k = 0; k < 3; ++k)
          code |= spread(static_cast<std::uint64_t>(std::clamp(q[k], 0.0, 2097151.0))) << k;
        keys[v] = {code, v};
      }
    });
    // The keys are distinct (the vertex breaks ties): any sort gives this
    // order, so the chunks' sorted runs are merged.
    const int workers = chunkWorkers(n, threads);
    std::vector<long long> bounds(workers + 1);
    for (int w = 0; w <= workers; ++w) bounds[w] = static_cast<long long>(n) * w / workers;
    parallelChunks(n, threads, [&](long long b, long long e, int) {
      std::sort(keys.begin() + b, keys.begin() + e);
    });
    for (int w = 1; w < workers; ++w)
      std::inplace_merge(keys.begin(), keys.begin() + bounds[w], keys.begin() + bounds[w + 1]);
    to_internal_.resize(n);
    to_original_.resize(n);
    parallelChunks(n, threads, [&](long long b, long long e, int) {
      for (int i = static_cast<int>(b); i < e; ++i) {
        to_original_[i] = keys[i].second;
        to_internal_[keys[i].second] = i;
      }
    });
  }
  // Faces in the order the renumbered vertices first reach them: a face is
  // reached first by its corner of smallest internal id, in that vertex's
  // fan order. Each chunk of vertices lists the faces it reaches first; the
  // lists are joined in chunk order.
  LargeArray<int> first_corner(nf);
  parallelChunks(nf, threads, [&](long long fb, long long fe, int) {
    for (int f = static_cast<int>(fb); f < fe; ++f) {
      const auto& t = m.face(f);
      first_corner[f] = std::min({to_internal_[t[0]], to_internal_[t[1]], to_internal_[t[2]]});
    }
  });
  std::vector<std::vector<int>> reached(chunkWorkers(n, threads));
  parallelChunks(n, threads, [&](long long b, long long e, int w) {
    std::vector<int>& list = reached[w];
    list.reserve(static_cast<size_t>(2 * (e - b)) + 16);
    for (int i = static_cast<int>(b); i < e; ++i)
      for (int h : m.outgoing(to_original_[i]))
        if (first_corner[Mesh::faceOf(h)] == i) list.push_back(Mesh::faceOf(h));
  });
  std::vector<int> list_start(reached.size() + 1, 0);
  for (size_t w = 0; w < reached.size(); ++w)
    list_start[w + 1] = list_start[w] + static_cast<int>(reached[w].size());
  // Every face is reached once (by its first corner): both arrays are filled.
  LargeArray<int> face_internal(nf), face_original(nf);
  parallelChunks(
      static_cast<long long>(reached.size()), threads,
      [&](long long b, long long e, int) {
        for (long long w = b; w < e; ++w)
          for (size_t k = 0; k < reached[w].size(); ++k) {
            const int fi = list_start[w] + static_cast<int>(k);
            face_original[fi] = reached[w][k];
            face_internal[reached[w][k]] = fi;
          }
      },
      1);
  // Splits are numbered in internal face order, then corner order.
  std::vector<int> split_raw(raw.size());  // split number -> index into raw
  std::iota(split_raw.begin(), split_raw.end(), 0);
  auto splitKey = [&](int i) {
    const int h = raw[i].corner;
    return 3LL * face_internal[Mesh::faceOf(h)] + Mesh::cornerOf(h);
  };
  std::sort(split_raw.begin(), split_raw.end(),
            [&](int x, int y) { return splitKey(x) < splitKey(y); });
  std::vector<int> number_of_raw(raw.size());
  for (size_t k = 0; k < split_raw.size(); ++k) number_of_raw[split_raw[k]] = static_cast<int>(k);
  faces_.resize(nf);  // not zeroed: every field is written below
  splits_.resize(raw.size());
  // In the mesh's face order (its memory order), each written to its place.
  // raw is in corner order: each chunk walks its part of it beside its faces.
  parallelChunks(nf, threads, [&](long long fb, long long fe, int) {
    size_t next_raw =
        std::lower_bound(raw.begin(), raw.end(), 3 * fb,
                         [](const RawSplit& r, long long corner) { return r.corner < corner; }) -
        raw.begin();
    for (int f = static_cast<int>(fb); f < fe; ++f) {
      const auto& t = m.face(f);
      Face& face = faces_[face_internal[f]];
      for (int c = 0; c < 3; ++c) face.v[c] = to_internal_[t[c]];
      for (int c = 0; c < 3; ++c) {
        const int h = 3 * f + c;
        const CornerFrame k = frameOf(h);
        face.len[c] = k.la;
        const Vec2 pa(k.la, 0.0), pb(k.bx, k.by);
        face.tri[c] = makeTri<Tri>(pa, pb);
        int number = -1;
        if (next_raw < raw.size() && raw[next_raw].corner == h) number = number_of_raw[next_raw++];
        face.split[c] = number;
        if (number < 0) continue;
        const RawSplit& r = raw[split_raw[number]];
        Split& sp = splits_[number];
        sp.p = face.v[c];
        sp.a = face.v[(c + 1) % 3];
        sp.b = face.v[(c + 2) % 3];
        sp.d = to_internal_[r.vertex];
        sp.ld = r.at.norm();
        sp.ad = makeTri<Tri>(pa, r.at);
        sp.db = makeTri<Tri>(r.at, pb);
      }
    }
  });
  fan_start_.resize(n + 1);
  fan_start_[0] = 0;
  for (int i = 0; i < n; ++i)
    fan_start_[i + 1] = fan_start_[i] + static_cast<int>(m.outgoing(to_original_[i]).size());
  fan_.resize(fan_start_.back());
  parallelChunks(n, threads, [&](long long b, long long e, int) {
    for (int i = static_cast<int>(b); i < e; ++i) {
      int j = fan_start_[i];
      for (int h : m.outgoing(to_original_[i]))
        fan_[j++] = 4 * face_internal[Mesh::faceOf(h)] + Mesh::cornerOf(h);
    }
  });
  virtual_start_.assign(n + 1, 0);
  for (const Split& sp : splits_) ++virtual_start_[sp.d + 1];
  for (int v = 0; v < n; ++v) virtual_start_[v + 1] += virtual_start_[v];
  virtual_splits_.assign(splits_.size(), -1);
  std::vector<int> fill(virtual_start_.begin(), virtual_start_.end() - 1);
  for (size_t i = 0; i < splits_.size(); ++i)
    virtual_splits_[fill[splits_[i].d]++] = static_cast<int>(i);
}

std::vector<double> FastMarching::distance(const SurfacePoint& source) const {
  return distance(std::vector<SurfacePoint>{source});
}

std::vector<double> FastMarching::distance(const std::vector<SurfacePoint>& sources) const {
  const Mesh& m = *mesh_;
  const int n = m.numVertices();
  std::vector<double> dist(n, kInf);
  std::vector<char> done(n, 0);
  BandHeap heap(n);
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
        heap.push(d, v);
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
      heap.push(d, v);
    }
  };
  // A triangle update can only matter when a lower bound of its value is
  // below both the edge update and the vertex's current distance; skipping
  // it otherwise changes no result. Circular: the segment from S to P
  // crosses X Y, so |S - P| >= dist(P, line XY) + (t1 + t2 - l) / 2 by the
  // triangle inequality; planar: the value is causal, >= max(t1, t2).
  const bool circular = options_.wavefront == Wavefront::Circular;
  auto tri = [&](const Tri& t, double t1, double t2, double bound) {
    const double lower = circular ? t.py + 0.5 * (t1 + t2 - t.l) : std::max(t1, t2);
    return lower < bound ? triUpdate(t, t1, t2) : kInf;
  };
  // Corner k of face fc (vertex P) after vertex `from` (A when from_a, else
  // B) has been accepted.
  auto updateCorner = [&](const Face& fc, int k, bool from_a) {
    const int k1 = k == 2 ? 0 : k + 1, k2 = k == 0 ? 2 : k - 1;
    const int p = fc.v[k], a = fc.v[k1], b = fc.v[k2];
    const double ta = dist[a], tb = dist[b];
    double best = from_a ? ta + fc.len[k] : tb + fc.len[k2];
    const double bound = std::min(best, dist[p]);
    if (done[from_a ? b : a]) best = std::min(best, tri(fc.tri[k], ta, tb, bound));
    if (fc.split[k] >= 0) {
      const Split& s = splits_[fc.split[k]];
      if (done[s.d]) {
        const double td = dist[s.d];
        best = std::min(best, from_a ? tri(s.ad, ta, td, bound) : tri(s.db, td, tb, bound));
      }
    }
    relax(p, best);
  };
  // Corner of split i after its virtual vertex has been accepted.
  auto updateVirtual = [&](int i) {
    const Split& s = splits_[i];
    const double td = dist[s.d];
    double best = td + s.ld;
    const double bound = std::min(best, dist[s.p]);
    if (done[s.a]) best = std::min(best, tri(s.ad, dist[s.a], td, bound));
    if (done[s.b]) best = std::min(best, tri(s.db, td, dist[s.b], bound));
    relax(s.p, best);
  };

  while (!heap.empty()) {
    const auto [d, v] = heap.pop();
    if (d > options_.max_distance) {
      dist[v] = kInf;
      break;
    }
    done[v] = 1;
    // The sweep is bound by memory latency: request v's faces (and the fan of
    // the likely next vertex) before working on them.
    const int j0 = fan_start_[v], j1 = fan_start_[v + 1];
    for (int j = j0; j < j1; ++j) {
      const char* fp = reinterpret_cast<const char*>(&faces_[fan_[j] >> 2]);
      __builtin_prefetch(fp);
      __builtin_prefetch(fp + 64);
      __builtin_prefetch(fp + sizeof(Face) - 1);
    }
    if (!heap.empty()) __builtin_prefetch(&fan_[fan_start_[heap.topVertex()]]);
    for (int j = j0; j < j1; ++j) {
      const Face& fc = faces_[fan_[j] >> 2];
      const int c = fan_[j] & 3;
      updateCorner(fc, c == 2 ? 0 : c + 1, false);  // v is that corner's B
      updateCorner(fc, c == 0 ? 2 : c - 1, true);   // v is that corner's A
    }
    for (int j = virtual_start_[v]; j < virtual_start_[v + 1]; ++j)
      updateVirtual(virtual_splits_[j]);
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
