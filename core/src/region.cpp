#include "vfd/core/region.hpp"

#include <algorithm>
#include <limits>
#include <queue>
#include <string>

#include "vfd/core/errors.hpp"

namespace vfd {

FaceRegion::FaceRegion(int num_faces) : mask_(static_cast<size_t>(std::max(num_faces, 0)), 0) {}

FaceRegion::FaceRegion(int num_faces, const std::vector<int>& faces) : FaceRegion(num_faces) {
  for (int f : faces) {
    if (f < 0 || f >= num_faces)
      throw InvalidInputError("region: face " + std::to_string(f) + " is not in [0, " +
                              std::to_string(num_faces) + ")");
    mask_[f] = 1;
  }
  for (int f = 0; f < num_faces; ++f)
    if (mask_[f]) faces_.push_back(f);
}

FaceRegion FaceRegion::fromMask(std::vector<char> mask) {
  FaceRegion r;
  r.mask_ = std::move(mask);
  for (int f = 0; f < static_cast<int>(r.mask_.size()); ++f)
    if (r.mask_[f]) {
      r.mask_[f] = 1;
      r.faces_.push_back(f);
    }
  return r;
}

void FaceRegion::insert(int f) {
  if (mask_[f]) return;
  mask_[f] = 1;
  faces_.insert(std::lower_bound(faces_.begin(), faces_.end(), f), f);
}

FaceRegion FaceRegion::intersection(const FaceRegion& other) const {
  std::vector<char> m(mask_.size(), 0);
  for (int f : faces_)
    if (other.mask_[f]) m[f] = 1;
  return fromMask(std::move(m));
}

FaceRegion FaceRegion::minus(const FaceRegion& other) const {
  std::vector<char> m = mask_;
  for (int f : other.faces_) m[f] = 0;
  return fromMask(std::move(m));
}

namespace {

Vec3 centroid(const Mesh& mesh, int f) {
  const auto& t = mesh.face(f);
  return (mesh.position(t[0]) + mesh.position(t[1]) + mesh.position(t[2])) / 3.0;
}

bool insidePolygon(const std::vector<Vec3>& poly, double x, double y) {
  bool in = false;
  const size_t n = poly.size();
  for (size_t i = 0, j = n - 1; i < n; j = i++) {
    const double xi = poly[i].x(), yi = poly[i].y(), xj = poly[j].x(), yj = poly[j].y();
    if ((yi > y) != (yj > y) && x < (xj - xi) * (y - yi) / (yj - yi) + xi) in = !in;
  }
  return in;
}

// Shortest edge-path distances from the vertex nearest to p (Dijkstra).
std::vector<double> edgeDistances(const Mesh& mesh, const Vec3& p) {
  int src = 0;
  double best = std::numeric_limits<double>::infinity();
  for (int v = 0; v < mesh.numVertices(); ++v) {
    const double d = (mesh.position(v) - p).squaredNorm();
    if (d < best) {
      best = d;
      src = v;
    }
  }
  std::vector<double> dist(mesh.numVertices(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  dist[src] = std::sqrt(best);
  heap.emplace(dist[src], src);
  while (!heap.empty()) {
    const auto [d, v] = heap.top();
    heap.pop();
    if (d > dist[v]) continue;
    for (int h : mesh.outgoing(v)) {
      // Both the head of h and the vertex before v in h's face are neighbours.
      for (int w : {mesh.head(h), mesh.tail(Mesh::prev(h))}) {
        const double nd = d + (mesh.position(w) - mesh.position(v)).norm();
        if (nd < dist[w]) {
          dist[w] = nd;
          heap.emplace(nd, w);
        }
      }
    }
  }
  return dist;
}

}  // namespace

FaceRegion regionFromSpec(const Mesh& mesh, const Region& spec) {
  const int nf = mesh.numFaces();
  switch (spec.kind) {
    case Region::Kind::Whole:
      return FaceRegion::fromMask(std::vector<char>(nf, 1));
    case Region::Kind::Faces:
      return FaceRegion(nf, spec.faces);
    case Region::Kind::Polygon: {
      if (spec.polygon.size() < 3)
        throw InvalidInputError("region.polygon: " + std::to_string(spec.polygon.size()) +
                                " vertices, need at least 3");
      if (!mesh.isPlanar())
        throw InvalidInputError("region.polygon: polygons need a plane/image domain; use faces "
                                "or disk on a mesh");
      std::vector<char> m(nf, 0);
      for (int f = 0; f < nf; ++f) {
        const Vec3 c = centroid(mesh, f);
        m[f] = insidePolygon(spec.polygon, c.x(), c.y());
      }
      return FaceRegion::fromMask(std::move(m));
    }
    case Region::Kind::Disk: {
      if (!(spec.radius > 0))
        throw InvalidInputError("region.disk.radius: " + std::to_string(spec.radius) +
                                " is not positive");
      std::vector<char> m(nf, 0);
      if (mesh.isPlanar()) {
        const double r2 = spec.radius * spec.radius;
        for (int f = 0; f < nf; ++f) {
          const Vec3 c = centroid(mesh, f);
          const double dx = c.x() - spec.center.x(), dy = c.y() - spec.center.y();
          m[f] = dx * dx + dy * dy <= r2;
        }
      } else {
        const std::vector<double> d = edgeDistances(mesh, spec.center);
        for (int f = 0; f < nf; ++f) {
          const auto& t = mesh.face(f);
          m[f] = (d[t[0]] + d[t[1]] + d[t[2]]) / 3.0 <= spec.radius;
        }
      }
      return FaceRegion::fromMask(std::move(m));
    }
  }
  return FaceRegion(nf);
}

std::vector<int> regionVertices(const Mesh& mesh, const FaceRegion& region) {
  std::vector<char> seen(mesh.numVertices(), 0);
  for (int f : region.faces())
    for (int c = 0; c < 3; ++c) seen[mesh.face(f)[c]] = 1;
  std::vector<int> out;
  for (int v = 0; v < mesh.numVertices(); ++v)
    if (seen[v]) out.push_back(v);
  return out;
}

std::vector<int> interiorVertices(const Mesh& mesh, const FaceRegion& region) {
  std::vector<int> out;
  for (int v : regionVertices(mesh, region)) {
    if (mesh.isBoundaryVertex(v)) continue;
    bool all = true;
    for (int h : mesh.outgoing(v))
      if (!region.contains(Mesh::faceOf(h))) {
        all = false;
        break;
      }
    if (all) out.push_back(v);
  }
  return out;
}

namespace {
bool isRegionBoundary(const Mesh& mesh, const FaceRegion& region, int h) {
  const int g = mesh.adjacentFace(h);
  return g < 0 || !region.contains(g);
}
}  // namespace

std::vector<std::vector<int>> regionBoundaryLoops(const Mesh& mesh, const FaceRegion& region) {
  std::vector<std::vector<int>> loops;
  std::vector<char> seen(mesh.numHalfedges(), 0);
  for (int f : region.faces())
    for (int c = 0; c < 3; ++c) {
      const int h0 = 3 * f + c;
      if (seen[h0] || !isRegionBoundary(mesh, region, h0)) continue;
      std::vector<int> loop;
      int h = h0;
      while (!seen[h]) {
        seen[h] = 1;
        loop.push_back(h);
        // Next boundary half-edge out of head(h): turn about the head through
        // region faces until the edge has no region face on its right.
        int g = Mesh::next(h);
        while (!isRegionBoundary(mesh, region, g)) g = Mesh::next(mesh.twin(g));
        h = g;
      }
      loops.push_back(std::move(loop));
    }
  return loops;
}

ComponentLabels regionComponents(const Mesh& mesh, const FaceRegion& region) {
  ComponentLabels out;
  out.label.assign(mesh.numFaces(), -1);
  std::vector<int> stack;
  for (int f0 : region.faces()) {
    if (out.label[f0] >= 0) continue;
    stack.assign(1, f0);
    out.label[f0] = out.count;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int c = 0; c < 3; ++c) {
        const int g = mesh.adjacentFace(3 * f + c);
        if (g >= 0 && region.contains(g) && out.label[g] < 0) {
          out.label[g] = out.count;
          stack.push_back(g);
        }
      }
    }
    ++out.count;
  }
  return out;
}

RegionTopology regionTopology(const Mesh& mesh, const FaceRegion& region) {
  RegionTopology t;
  if (region.empty()) return t;
  t.components = regionComponents(mesh, region).count;
  const auto loops = regionBoundaryLoops(mesh, region);
  t.boundary_loops = static_cast<int>(loops.size());
  // Euler characteristic: boundary edges are seen once among the 3F face
  // sides, interior edges twice.
  int boundary_edges = 0;
  for (const auto& l : loops) boundary_edges += static_cast<int>(l.size());
  const int edges = (3 * region.size() - boundary_edges) / 2 + boundary_edges;
  const auto verts = regionVertices(mesh, region);
  t.euler = static_cast<int>(verts.size()) - edges + region.size();
  // Pinched vertices: a vertex that starts more than one boundary half-edge.
  std::vector<int> starts(mesh.numVertices(), 0);
  for (const auto& l : loops)
    for (int h : l)
      if (++starts[mesh.tail(h)] > 1) t.pinched = true;
  return t;
}

FaceRegion connectedComponent(const Mesh& mesh, const FaceRegion& region, int seed) {
  std::vector<char> m(mesh.numFaces(), 0);
  if (seed < 0 || seed >= mesh.numFaces() || !region.contains(seed))
    return FaceRegion::fromMask(std::move(m));
  const ComponentLabels c = regionComponents(mesh, region);
  for (int f : region.faces()) m[f] = c.label[f] == c.label[seed];
  return FaceRegion::fromMask(std::move(m));
}

FaceRegion fillHoles(const Mesh& mesh, const FaceRegion& region,
                     const std::vector<int>& keep_out) {
  // A single edge-connected component with one boundary loop and no pinched
  // vertex has no hole: a hole's border would be a second loop (the usual
  // case, decided without flooding the whole complement).
  if (region.empty()) return region;
  const RegionTopology t = regionTopology(mesh, region);
  if (t.components == 1 && t.boundary_loops == 1 && !t.pinched) return region;
  const int nf = mesh.numFaces();
  std::vector<int> comp(nf, -1);
  std::vector<int> comp_size;
  std::vector<char> comp_touches_boundary;
  for (int f0 = 0; f0 < nf; ++f0) {
    if (region.contains(f0) || comp[f0] >= 0) continue;
    const int id = static_cast<int>(comp_size.size());
    comp_size.push_back(0);
    comp_touches_boundary.push_back(0);
    std::vector<int> stack{f0};
    comp[f0] = id;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      ++comp_size[id];
      for (int c = 0; c < 3; ++c) {
        const int g = mesh.adjacentFace(3 * f + c);
        if (g < 0) {
          comp_touches_boundary[id] = 1;
        } else if (!region.contains(g) && comp[g] < 0) {
          comp[g] = id;
          stack.push_back(g);
        }
      }
    }
  }
  const int ncomp = static_cast<int>(comp_size.size());
  std::vector<char> outside(ncomp, 0);
  bool any_touch = false;
  for (int i = 0; i < ncomp; ++i)
    if (comp_touches_boundary[i]) outside[i] = any_touch = true;
  if (!any_touch && ncomp > 0)
    outside[std::max_element(comp_size.begin(), comp_size.end()) - comp_size.begin()] = 1;
  for (int f : keep_out)
    if (f >= 0 && f < nf && comp[f] >= 0) outside[comp[f]] = 1;
  std::vector<char> m = region.mask();
  for (int f = 0; f < nf; ++f)
    if (comp[f] >= 0 && !outside[comp[f]]) m[f] = 1;
  return FaceRegion::fromMask(std::move(m));
}

FaceRegion dilate(const Mesh& mesh, const FaceRegion& region, int rings) {
  std::vector<char> m = region.mask();
  for (int r = 0; r < rings; ++r) {
    std::vector<char> vert(mesh.numVertices(), 0);
    for (int f = 0; f < mesh.numFaces(); ++f)
      if (m[f])
        for (int c = 0; c < 3; ++c) vert[mesh.face(f)[c]] = 1;
    for (int v = 0; v < mesh.numVertices(); ++v)
      if (vert[v])
        for (int h : mesh.outgoing(v)) m[Mesh::faceOf(h)] = 1;
  }
  return FaceRegion::fromMask(std::move(m));
}

int locatePlanarFace(const Mesh& mesh, const Vec3& point) {
  const double eps = 1e-12;
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const auto& t = mesh.face(f);
    const Vec3& a = mesh.position(t[0]);
    const Vec3& b = mesh.position(t[1]);
    const Vec3& c = mesh.position(t[2]);
    const double d = (b.x() - a.x()) * (c.y() - a.y()) - (b.y() - a.y()) * (c.x() - a.x());
    if (d == 0) continue;
    const double l1 =
        ((point.x() - a.x()) * (c.y() - a.y()) - (point.y() - a.y()) * (c.x() - a.x())) / d;
    const double l2 =
        ((b.x() - a.x()) * (point.y() - a.y()) - (b.y() - a.y()) * (point.x() - a.x())) / d;
    if (l1 >= -eps && l2 >= -eps && l1 + l2 <= 1 + eps) return f;
  }
  return -1;
}

}  // namespace vfd
