#include "vfd/core/mesh/mesh.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <climits>
#include <cmath>
#include <cstring>
#include <iterator>
#include <numbers>
#include <numeric>
#include <string>
#include <utility>
#include <vector>

#include "utilities/repeated_sum.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/parallel.hpp"
#include "vfd/core/utilities/rotation.hpp"

namespace vfd {

namespace {

double wrapAngle(double a) {
  // To (-pi, pi]; exact for values already in range.
  if (a > std::numbers::pi || a <= -std::numbers::pi) a = std::remainder(a, kTwoPi);
  if (a <= -std::numbers::pi) a += kTwoPi;
  return a;
}

int findRoot(LargeArray<int>& parent, int x) {
  while (parent[x] != x) {
    parent[x] = parent[parent[x]];
    x = parent[x];
  }
  return x;
}

bool sameBits(const Vec3& a, const Vec3& b) {
  return std::memcmp(a.data(), b.data(), sizeof(Vec3)) == 0;
}

// Runs fn(begin, end, worker) over [0, n) in the chunks of parallelChunks and
// returns the worker count (the same n and threads give the same chunks).
template <class Fn>
int forChunks(long long n, int threads, Fn&& fn) {
  const int workers = chunkWorkers(n, threads);
  parallelChunks(n, workers, fn);
  return workers;
}

// Smallest failing index noted by any worker (with a code), so that a parallel
// pass reports the same error as the sequential loop it replaces.
class FirstFailure {
 public:
  explicit FirstFailure(int workers) : index_(workers, LLONG_MAX), code_(workers, 0) {}
  void note(int worker, long long i, int code = 0) {
    if (i < index_[worker]) {
      index_[worker] = i;
      code_[worker] = code;
    }
  }
  bool failed() const { return index() != LLONG_MAX; }
  long long index() const { return *std::min_element(index_.begin(), index_.end()); }
  int code() const {
    return code_[std::min_element(index_.begin(), index_.end()) - index_.begin()];
  }

 private:
  std::vector<long long> index_;
  std::vector<int> code_;
};
// The boundary loops through `boundary`, the boundary half-edges in
// increasing order; each loop follows h -> first fan half-edge of head(h),
// starting at its smallest half-edge.
std::vector<std::vector<int>> walkBoundaryLoops(const Mesh& mesh,
                                                const std::vector<int>& boundary) {
  std::vector<std::vector<int>> loops;
  std::vector<char> seen(boundary.size(), 0);
  for (std::size_t first = 0; first < boundary.size(); ++first) {
    if (seen[first]) continue;
    std::vector<int> loop;
    int g = boundary[first];
    std::size_t k = first;
    while (!seen[k]) {
      seen[k] = 1;
      loop.push_back(mesh.tail(g));
      g = mesh.outgoing(mesh.head(g))[0];
      k = static_cast<std::size_t>(std::lower_bound(boundary.begin(), boundary.end(), g) -
                                   boundary.begin());
    }
    loops.push_back(std::move(loop));
  }
  return loops;
}
}  // namespace

Frame frameFromNormal(const Vec3& n) {
  Frame fr;
  fr.n = n;
  const Vec3 a = std::abs(n.x()) > 0.9 ? Vec3(0, 1, 0) : Vec3(1, 0, 0);
  fr.e1 = (a - a.dot(n) * n).normalized();
  fr.e2 = n.cross(fr.e1);
  return fr;
}

Mesh::Mesh(std::vector<Vec3> positions, std::vector<Eigen::Vector3i> triangles,
           const MeshBuildOptions& options)
    : positions_(std::move(positions)), faces_(std::move(triangles)) {
  validate(options.threads);
  buildAdjacency(options.threads);
  buildGeometry(options);
}

Mesh::Mesh(GridTag, std::vector<Vec3> positions, std::vector<Eigen::Vector3i> triangles, int nx,
           int ny, const MeshBuildOptions& options)
    : positions_(std::move(positions)), faces_(std::move(triangles)) {
  // The triangles are right by construction; the positions are checked (e.g.
  // an infinite size gives non-finite ones). Coordinates w i / nx grow with i
  // (and h j / ny with j), so when the last vertex is finite every one is;
  // otherwise the scan names the first that is not.
  if (!positions_.back().allFinite()) validate(options.threads, false);
  buildGridAdjacency(nx, ny);
  // For the same reason the bounds are the first and the last vertex; z is 0.
  planar_ = true;
  bbox_min_ = positions_.front();
  bbox_max_ = positions_.back();
  if (!buildUniformGridGeometry(nx, ny, options)) buildGeometry(options, false);
}

void Mesh::validate(int threads, bool check_faces) const {
  const int n = numVertices(), m = check_faces ? numFaces() : 0;
  auto badFace = [&](int f) {
    const auto& t = faces_[f];
    for (int c = 0; c < 3; ++c)
      if (t[c] < 0 || t[c] >= n) return true;
    return t[0] == t[1] || t[1] == t[2] || t[0] == t[2];
  };
  FirstFailure face_failure(chunkWorkers(m, threads));
  forChunks(m, threads, [&](long long b, long long e, int w) {
    for (long long f = b; f < e; ++f)
      if (badFace(static_cast<int>(f))) {
        face_failure.note(w, f);
        return;
      }
  });
  if (face_failure.failed()) {
    const int f = static_cast<int>(face_failure.index());
    const auto& t = faces_[f];
    for (int c = 0; c < 3; ++c) {
      if (t[c] < 0 || t[c] >= n)
        throw InvalidInputError("face " + std::to_string(f) + " has vertex index " +
                                std::to_string(t[c]) + " out of range [0, " + std::to_string(n) +
                                ")");
    }
    throw InvalidInputError("face " + std::to_string(f) + " repeats a vertex");
  }
  FirstFailure vertex_failure(chunkWorkers(n, threads));
  forChunks(n, threads, [&](long long b, long long e, int w) {
    for (long long v = b; v < e; ++v)
      if (!positions_[v].allFinite()) {
        vertex_failure.note(w, v);
        return;
      }
  });
  if (vertex_failure.failed())
    throw InvalidInputError("vertex " + std::to_string(vertex_failure.index()) +
                            " has a non-finite coordinate");
}

void Mesh::buildAdjacency(int threads) {
  const int n = numVertices(), m = numFaces();
  const int nh = numHalfedges();
  // Outgoing half-edges per vertex (CSR, in half-edge order: a counting sort
  // by tail) with their heads alongside, so twins and repeated directed edges
  // are found by scanning short contiguous lists.
  fan_start_.assign(n + 1, 0);
  for (const auto& t : faces_) {
    ++fan_start_[t[0] + 1];
    ++fan_start_[t[1] + 1];
    ++fan_start_[t[2] + 1];
  }
  std::partial_sum(fan_start_.begin(), fan_start_.end(), fan_start_.begin());
  fan_.resize(nh);
  LargeArray<int> out_head(nh);
  {
    LargeArray<int> fill(fan_start_.begin(), fan_start_.end() - 1);
    for (int f = 0; f < m; ++f)
      for (int c = 0; c < 3; ++c) {
        const int k = fill[faces_[f][c]]++;
        fan_[k] = 3 * f + c;
        out_head[k] = faces_[f][(c + 1) % 3];
      }
  }
  // A vertex of high valence (a fan of thousands of triangles: real files have them, and the
  // fuzzer builds them) also gets its list sorted by (head, half-edge), so a lookup there costs
  // log d instead of d and the mesh d log d instead of d^2; the usual short list is scanned.
  constexpr int kScanDegree = 32;
  std::vector<int> sorted_of;  // per vertex: where its list starts in by_head, or -1
  std::vector<std::pair<int, int>> by_head;
  for (int v = 0; v < n; ++v) {
    if (fan_start_[v + 1] - fan_start_[v] <= kScanDegree) continue;
    if (sorted_of.empty()) sorted_of.assign(n, -1);
    sorted_of[v] = static_cast<int>(by_head.size());
    for (int k = fan_start_[v]; k < fan_start_[v + 1]; ++k)
      by_head.emplace_back(out_head[k], fan_[k]);
    std::sort(by_head.begin() + sorted_of[v], by_head.end());
  }
  // The half-edges of v's list with head `head`, in increasing order.
  auto withHead = [&](int v, int head) {
    const auto first = by_head.begin() + sorted_of[v];
    const auto last = first + (fan_start_[v + 1] - fan_start_[v]);
    return std::equal_range(first, last, std::pair{head, -1},
                            [](const auto& x, const auto& y) { return x.first < y.first; });
  };
  twin_.resize(nh);
  FirstFailure repeated(chunkWorkers(nh, threads));
  forChunks(nh, threads, [&](long long begin, long long end, int w) {
    for (int h = static_cast<int>(begin); h < end; ++h) {
      const int a = tail(h), b = head(h);
      if (fan_start_[a + 1] - fan_start_[a] <= kScanDegree) {
        for (int k = fan_start_[a]; k < fan_start_[a + 1] && fan_[k] < h; ++k)
          if (out_head[k] == b) {
            repeated.note(w, h);
            break;
          }
      } else if (const auto [lo, hi] = withHead(a, b); lo != hi && lo->second < h) {
        repeated.note(w, h);
      }
      int t = -1;
      if (fan_start_[b + 1] - fan_start_[b] <= kScanDegree) {
        for (int k = fan_start_[b]; k < fan_start_[b + 1]; ++k)
          if (out_head[k] == a) t = fan_[k];
      } else if (const auto [lo, hi] = withHead(b, a); lo != hi) {
        t = std::prev(hi)->second;
      }
      twin_[h] = t;
    }
  });
  if (repeated.failed()) {
    const int h = static_cast<int>(repeated.index());
    const int a = tail(h), b = head(h);
    int other = -1;
    for (int k = fan_start_[a]; k < fan_start_[a + 1] && other < 0; ++k)
      if (fan_[k] < h && out_head[k] == b) other = fan_[k];
    throw InvalidInputError("edge (" + std::to_string(a) + ", " + std::to_string(b) +
                            ") is used in the same direction by faces " +
                            std::to_string(faceOf(other)) + " and " + std::to_string(faceOf(h)) +
                            " (non-manifold or inconsistently oriented)");
  }
  numberEdges(threads);

  // Vertex fans, counter-clockwise: h -> twin(prev(h)), starting at the
  // boundary half-edge or at the smallest half-edge; written over the CSR
  // lists in place.
  is_boundary_vertex_.resize(n);
  FirstFailure non_manifold(chunkWorkers(n, threads));
  forChunks(n, threads, [&](long long vb, long long ve, int w) {
    for (int v = static_cast<int>(vb); v < ve; ++v) {
      const int begin = fan_start_[v], end = fan_start_[v + 1];
      is_boundary_vertex_[v] = 0;
      if (begin == end) continue;  // isolated vertex: no fan
      int start = fan_[begin];
      int boundary_starts = 0;
      for (int k = begin; k < end; ++k) {
        const int h = fan_[k];
        if (twin_[h] < 0) {
          start = h;
          ++boundary_starts;
        }
      }
      if (boundary_starts > 1) {
        non_manifold.note(w, v, boundary_starts);
        continue;
      }
      is_boundary_vertex_[v] = boundary_starts == 1;
      const int degree = end - begin;
      int count = 0, h = start;
      do {
        if (count < degree) fan_[begin + count] = h;
        ++count;
        h = twin_[prev(h)];
      } while (h >= 0 && h != start && count <= degree);
      if (count != degree) non_manifold.note(w, v, -1);
    }
  });
  if (non_manifold.failed()) {
    const std::string v = std::to_string(non_manifold.index());
    if (non_manifold.code() > 1)
      throw InvalidInputError("vertex " + v + " is non-manifold (its faces form " +
                              std::to_string(non_manifold.code()) + " separate fans)");
    throw InvalidInputError("vertex " + v + " is non-manifold (its faces form more than one fan)");
  }
  buildBoundaryLoops(threads);

  // Components over faces (labelled in order of their first face).
  LargeArray<int> parent(m);
  std::iota(parent.begin(), parent.end(), 0);
  for (int h = 0; h < nh; ++h) {
    if (twin_[h] < h) continue;
    const int a = findRoot(parent, faceOf(h)), b = findRoot(parent, faceOf(twin_[h]));
    if (a != b) parent[a] = b;
  }
  reserveHuge(face_component_, m);
  face_component_.resize(m);
  LargeArray<int> id_of_root(m, -1);
  num_components_ = 0;
  for (int f = 0; f < m; ++f) {
    int& id = id_of_root[findRoot(parent, f)];
    if (id < 0) id = num_components_++;
    face_component_[f] = id;
  }
}

void Mesh::buildGridAdjacency(int nx, int ny) {
  // Twins, edge ids and fans are the closed forms of gridTwin and the others
  // (mesh.hpp); here only the fans of the nine vertex classes (corners, sides,
  // interior: i in {0, 1..nx-1, nx}, j likewise) are walked, once each, ccw
  // from the boundary half-edge or the smallest one, as the generic
  // construction orders them.
  const int m = numFaces();
  grid_nx_ = nx;
  grid_ny_ = ny;
  num_edges_ = 3 * nx * ny + nx + ny;
  auto degree = [&](int i, int j) {
    return (i < nx && j < ny) + 2 * (i > 0 && j < ny) + 2 * (i < nx && j > 0) + (i > 0 && j > 0);
  };
  const int is[3] = {0, std::min(1, nx - 1), nx}, js[3] = {0, std::min(1, ny - 1), ny};
  for (int cj = 0; cj < 3; ++cj)
    for (int ci = 0; ci < 3; ++ci) {
      if ((ci == 1 && nx < 2) || (cj == 1 && ny < 2)) continue;
      const int i = is[ci], j = js[cj];
      int any;
      if (i < nx && j < ny)
        any = 6 * (j * nx + i);  // v00 of cell (i, j)
      else if (i > 0 && j < ny)
        any = 6 * (j * nx + i - 1) + 2;  // v10 of cell (i-1, j)
      else if (j > 0 && i < nx)
        any = 6 * ((j - 1) * nx + i) + 1;  // v01 of cell (i, j-1)
      else
        any = 6 * ((j - 1) * nx + i - 1) + 5;  // v11 of cell (i-1, j-1)
      // Clockwise (h -> next(twin(h))) to the boundary, or once around.
      int h = any, smallest = any;
      while (twin(h) >= 0) {
        h = next(twin(h));
        if (h == any) break;
        smallest = std::min(smallest, h);
      }
      h = twin(h) < 0 ? h : smallest;
      const int c = 3 * cj + ci, base = 6 * (j * nx + i);
      grid_fan_sizes_[c] = degree(i, j);
      for (int k = 0; k < grid_fan_sizes_[c]; ++k) {
        grid_fans_[c][k] = h - base;
        h = twin(prev(h));
      }
    }
  // The boundary half-edges in increasing order: the bottom row's 2 (and the
  // first cell's 0), then per row the left 0 and right 5, then the top row's
  // 4 (and the last cell's 5 in each).
  std::vector<int> boundary;
  boundary.reserve(2 * (nx + ny));
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      if (j > 0 && j + 1 < ny && i > 0 && i + 1 < nx) {
        i = nx - 2;  // jump to the row's last cell
        continue;
      }
      const int h = 6 * (j * nx + i);
      if (i == 0) boundary.push_back(h + 0);
      if (j == 0) boundary.push_back(h + 2);
      if (j + 1 == ny) boundary.push_back(h + 4);
      if (i + 1 == nx) boundary.push_back(h + 5);
    }
  boundary_loops_ = walkBoundaryLoops(*this, boundary);
  num_components_ = m > 0 ? 1 : 0;
  reserveHuge(face_component_, m);
  face_component_.assign(m, 0);
}

void Mesh::numberEdges(int threads) {
  // Edges are numbered in order of their first half-edge (the one without a
  // twin or with the larger twin): per-chunk counts, then ids.
  const int nh = numHalfedges();
  edge_of_.resize(nh);
  const int workers = chunkWorkers(nh, threads);
  std::vector<int> first_id(workers + 1, 0);
  auto owns = [&](int h) { return twin_[h] < 0 || twin_[h] > h; };
  parallelChunks(nh, workers, [&](long long b, long long e, int w) {
    int count = 0;
    for (int h = static_cast<int>(b); h < e; ++h) count += owns(h);
    first_id[w + 1] = count;
  });
  std::partial_sum(first_id.begin(), first_id.end(), first_id.begin());
  num_edges_ = first_id[workers];
  edge_halfedge_.resize(num_edges_);
  parallelChunks(nh, workers, [&](long long b, long long e, int w) {
    int id = first_id[w];
    for (int h = static_cast<int>(b); h < e; ++h) {
      if (!owns(h)) continue;
      edge_of_[h] = id;
      if (twin_[h] >= 0) edge_of_[twin_[h]] = id;
      edge_halfedge_[id++] = h;
    }
  });
}

void Mesh::buildBoundaryLoops(int threads) {
  const int nh = numHalfedges();
  std::vector<std::vector<int>> per_worker(chunkWorkers(nh, threads));
  forChunks(nh, threads, [&](long long b, long long e, int w) {
    for (int h = static_cast<int>(b); h < e; ++h)
      if (twin_[h] < 0) per_worker[w].push_back(h);
  });
  std::vector<int> boundary;
  for (const auto& part : per_worker) boundary.insert(boundary.end(), part.begin(), part.end());
  boundary_loops_ = walkBoundaryLoops(*this, boundary);
}

void Mesh::computeBounds(int threads) {
  const int n = numVertices();
  const int workers = chunkWorkers(n, threads);
  std::vector<Vec3> lo(workers), hi(workers);
  std::vector<char> flat_z(workers, 1);
  parallelChunks(n, workers, [&](long long b, long long e, int w) {
    Vec3 l = positions_[b], u = positions_[b];
    bool z = true;
    for (long long v = b; v < e; ++v) {
      const Vec3& p = positions_[v];
      if (p.z() != 0.0) z = false;
      l = l.cwiseMin(p);
      u = u.cwiseMax(p);
    }
    lo[w] = l;
    hi[w] = u;
    flat_z[w] = z;
  });
  planar_ = n > 0;
  bbox_min_ = bbox_max_ = n > 0 ? positions_[0] : Vec3::Zero();
  for (int w = 0; w < (n > 0 ? workers : 0); ++w) {
    if (!flat_z[w]) planar_ = false;
    bbox_min_ = bbox_min_.cwiseMin(lo[w]);
    bbox_max_ = bbox_max_.cwiseMax(hi[w]);
  }
}

bool Mesh::computeFaceGeometry(int f) {
  // Everything here is a function of the three edge vectors.
  const auto& t = faces_[f];
  const Vec3 &p0 = positions_[t[0]], &p1 = positions_[t[1]], &p2 = positions_[t[2]];
  const Vec3 cr = (p1 - p0).cross(p2 - p0);
  const double len = cr.norm();
  if (!(len > 0.0)) return false;
  const int s = faceSlot(f);
  face_areas_[s] = 0.5 * len;
  face_frames_[s] = frameFromNormal(cr / len);
  const Frame& fr = face_frames_[s];
  for (int c = 0; c < 3; ++c) {
    const Vec3 a = positions_[t[(c + 1) % 3]] - positions_[t[c]];
    const Vec3 b = positions_[t[(c + 2) % 3]] - positions_[t[c]];
    corner_angles_[3 * s + c] = std::atan2(a.cross(b).norm(), a.dot(b));
    corner_local_[3 * s + c] = fr.toLocal(positions_[t[c]] - positions_[t[0]]);
    corner_transport_[3 * s + c] = a.norm();  // the edge length until the vertices are done
  }
  return true;
}

bool Mesh::computeVertexGeometry(int v, const MeshBuildOptions& options, double flat_tolerance,
                                 std::vector<int>& scratch) {
  const VertexFan fan = outgoing(v);
  // Angle-weighted normal summed in half-edge (= face) order.
  scratch.assign(fan.begin(), fan.end());
  std::sort(scratch.begin(), scratch.end());
  Vec3 normal = Vec3::Zero();
  for (int h : scratch) normal += corner_angles_[halfedgeSlot(h)] * faceFrame(faceOf(h)).n;
  const double len = normal.norm();
  normal = len > 0 ? Vec3(normal / len) : Vec3(0, 0, 1);
  Frame& fr = vertex_frames_[vertexSlot(v)];
  fr = frameFromNormal(normal);
  double total = 0;
  for (int h : fan) total += corner_angles_[halfedgeSlot(h)];  // corner of tail(h) is h's corner
  total_angles_[vertexSlot(v)] = total;  // one slot per class on a uniform grid
  double& r = angle_scale_[vertexSlot(v)];
  r = 1.0;
  if (!isBoundaryVertex(v) && std::abs(total - kTwoPi) >= options.euclidean_tolerance)
    r = total / kTwoPi;

  bool flat = true;
  for (int h : fan)
    if (std::abs((positions_[head(h)] - positions_[v]).dot(fr.n)) > flat_tolerance) flat = false;
  if (fan.empty()) return false;
  bool nonzero_transport = false;
  const Vec2 d0 = fr.toLocal(positions_[head(fan[0])] - positions_[v]);
  double phi = std::atan2(d0.y(), d0.x());
  for (int h : fan) {
    const int s = halfedgeSlot(h);
    const Frame& ff = faceFrame(faceOf(h));
    const Vec3 edge = positions_[head(h)] - positions_[v];
    if (flat && r == 1.0) {
      const Vec2 d = fr.toLocal(edge);
      halfedge_angles_[s] = std::atan2(d.y(), d.x());
      // The same frame gives the same local edge: the transport is 0.
      if (sameBits(ff.e1, fr.e1) && sameBits(ff.e2, fr.e2)) {
        corner_transport_[s] = 0.0;
        phi += corner_angles_[s] / r;
        continue;
      }
    } else {
      halfedge_angles_[s] = wrapAngle(phi);
    }
    phi += corner_angles_[s] / r;
    const Vec2 d = ff.toLocal(edge);
    const double transport = wrapAngle(std::atan2(d.y(), d.x()) - halfedge_angles_[s]);
    corner_transport_[s] = transport;
    if (transport != 0.0 || std::signbit(transport)) nonzero_transport = true;
  }
  return nonzero_transport;
}

void Mesh::buildGeometry(const MeshBuildOptions& options, bool bounds) {
  const int n = numVertices(), m = numFaces();
  const int threads = options.threads;
  face_mask_ = vertex_mask_ = -1;
  if (bounds) computeBounds(threads);

  // Faces. A face that is a translated copy of the face two before it (grids)
  // copies it.
  face_areas_.resize(m);
  face_frames_.resize(m);
  corner_angles_.resize(3 * m);
  corner_local_.resize(3 * m);
  corner_transport_.resize(3 * m);  // first holds the edge lengths
  FirstFailure zero_area(chunkWorkers(m, threads));
  forChunks(m, threads, [&](long long fb, long long fe, int w) {
    Vec3 prev_d[2][3];
    for (int f = static_cast<int>(fb); f < fe; ++f) {
      const auto& t = faces_[f];
      const Vec3 &p0 = positions_[t[0]], &p1 = positions_[t[1]], &p2 = positions_[t[2]];
      Vec3* d = prev_d[f & 1];
      const bool copy = f - 2 >= fb && sameBits(d[0], p1 - p0) && sameBits(d[1], p2 - p0) &&
                        sameBits(d[2], p2 - p1);
      if (copy) {
        face_areas_[f] = face_areas_[f - 2];
        face_frames_[f] = face_frames_[f - 2];
        for (int c = 0; c < 3; ++c) {
          corner_angles_[3 * f + c] = corner_angles_[3 * (f - 2) + c];
          corner_local_[3 * f + c] = corner_local_[3 * (f - 2) + c];
          corner_transport_[3 * f + c] = corner_transport_[3 * (f - 2) + c];
        }
        continue;
      }
      d[0] = p1 - p0;
      d[1] = p2 - p0;
      d[2] = p2 - p1;
      if (!computeFaceGeometry(f)) {
        zero_area.note(w, f);
        d[0] = Vec3::Constant(std::nan(""));  // never copied
      }
    }
  });
  if (zero_area.failed())
    throw InvalidInputError("face " + std::to_string(zero_area.index()) + " has zero area");
  double edge_sum = 0;  // in half-edge order, as a plain sum
  for (int h = 0; h < 3 * m; ++h) edge_sum += corner_transport_[h];
  mean_edge_length_ = m > 0 ? edge_sum / (3.0 * m) : 0.0;

  // Vertices, with the half-edge angles and corner transports of their fans.
  vertex_frames_.resize(n);
  total_angles_.resize(n);
  angle_scale_.resize(n);
  halfedge_angles_.resize(3 * m);
  std::vector<char> nonzero_transport(chunkWorkers(n, threads), 0);
  const double tol = options.flat_tolerance * std::max(mean_edge_length_, 1e-300);
  forChunks(n, threads, [&](long long vb, long long ve, int worker) {
    std::vector<int> scratch;
    for (int v = static_cast<int>(vb); v < ve; ++v)
      if (computeVertexGeometry(v, options, tol, scratch)) nonzero_transport[worker] = 1;
  });
  // Cached cos/sin, unless every transport is exactly +0 (then nothing is
  // stored and the accessors return 0, 1, 0).
  zero_transport_ =
      std::find(nonzero_transport.begin(), nonzero_transport.end(), 1) == nonzero_transport.end();
  if (zero_transport_) {
    LargeArray<double>().swap(corner_transport_);
    return;
  }
  corner_transport_cs_.resize(3 * m);
  forChunks(3LL * m, threads, [&](long long b, long long e, int) {
    for (long long h = b; h < e; ++h) {
      const double a = corner_transport_[h];
      corner_transport_cs_[h] = a == 0.0 ? Vec2(1.0, 0.0) : Vec2(std::cos(a), std::sin(a));
    }
  });
}

bool Mesh::buildUniformGridGeometry(int nx, int ny, const MeshBuildOptions& options) {
  const int row = nx + 1, m = numFaces();
  // Uniform: every cell has bit-identical edge vectors, so every face of one
  // parity computes bit-identical quantities from them (computeFaceGeometry).
  for (int i = 1; i < nx; ++i)
    if (!sameBits(positions_[i + 1] - positions_[i], positions_[1] - positions_[0])) return false;
  for (int j = 1; j < ny; ++j)
    if (!sameBits(positions_[(j + 1) * row] - positions_[j * row], positions_[row] - positions_[0]))
      return false;
  face_mask_ = 1;
  vertex_mask_ = 0;
  const int face_slots = std::min(m, 2);
  face_areas_.resize(face_slots);
  face_frames_.resize(face_slots);
  corner_angles_.resize(3 * face_slots);
  corner_local_.resize(3 * face_slots);
  corner_transport_.resize(3 * face_slots);
  halfedge_angles_.resize(3 * face_slots);
  for (int f = 0; f < face_slots; ++f)
    if (!computeFaceGeometry(f))
      throw InvalidInputError("face " + std::to_string(f) + " has zero area");
  // The plain sum of the edge lengths in half-edge order, as buildGeometry
  // takes it (the same bits), over the repeating six.
  const double edge_sum = repeatedSum({corner_transport_.data(), 6}, m / 2);
  mean_edge_length_ = m > 0 ? edge_sum / (3.0 * m) : 0.0;

  // Vertices fall into nine classes (corners, sides, interior) whose fans are
  // translated copies; one vertex of each computes the frame, the angle scale,
  // the half-edge angles of its fan and the class's total angle. The shared
  // slots hold only when every class agrees (a planar grid: one frame, r = 1,
  // no transport); otherwise the general construction runs.
  vertex_frames_.resize(1);
  angle_scale_.resize(1);
  total_angles_.resize(1);
  const double tol = options.flat_tolerance * std::max(mean_edge_length_, 1e-300);
  std::vector<int> scratch;
  double class_total[9] = {};
  bool have_frame = false;
  Frame first;
  const int is[3] = {0, std::min(1, nx - 1), nx}, js[3] = {0, std::min(1, ny - 1), ny};
  for (int cj = 0; cj < 3; ++cj)
    for (int ci = 0; ci < 3; ++ci) {
      if ((ci == 1 && nx < 2) || (cj == 1 && ny < 2)) continue;
      const int v = js[cj] * row + is[ci];
      if (computeVertexGeometry(v, options, tol, scratch) || angle_scale_[0] != 1.0) return false;
      const Frame& fr = vertex_frames_[0];
      if (have_frame &&
          !(sameBits(fr.e1, first.e1) && sameBits(fr.e2, first.e2) && sameBits(fr.n, first.n)))
        return false;
      first = fr;
      have_frame = true;
      class_total[3 * cj + ci] = total_angles_[0];
    }
  std::copy(std::begin(class_total), std::end(class_total), grid_class_totals_.begin());
  zero_transport_ = true;
  LargeArray<double>().swap(corner_transport_);
  return true;
}

double Mesh::gaussianCurvature(int v) const {
  return isBoundaryVertex(v) ? 0.0 : kTwoPi - totalAngle(v);
}

bool Mesh::isLinearFace(int f) const {
  const auto& t = faces_[f];
  return angleScale(t[0]) == 1.0 && angleScale(t[1]) == 1.0 && angleScale(t[2]) == 1.0;
}

Vec3 SurfacePoint::position(const Mesh& mesh) const {
  const auto& t = mesh.face(face);
  return bary[0] * mesh.position(t[0]) + bary[1] * mesh.position(t[1]) +
         bary[2] * mesh.position(t[2]);
}

Vec2 SurfacePoint::local(const Mesh& mesh) const {
  return bary[1] * mesh.cornerLocal(face, 1) + bary[2] * mesh.cornerLocal(face, 2);
}

}  // namespace vfd
