#include "vfd/core/editing/region.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include <string>

#include "vfd/core/utilities/errors.hpp"

namespace vfd {

namespace {

size_t wordsFor(int n) {
  return (static_cast<size_t>(std::max(n, 0)) + 63) / 64;
}

// Set bits of a bit array, in increasing order.
std::vector<int> setBits(const std::vector<uint64_t>& bits) {
  std::vector<int> out;
  for (size_t i = 0; i < bits.size(); ++i)
    for (uint64_t w = bits[i]; w; w &= w - 1)
      out.push_back(static_cast<int>(64 * i) + std::countr_zero(w));
  return out;
}

void setBit(std::vector<uint64_t>& bits, int i) {
  bits[i >> 6] |= uint64_t{1} << (i & 63);
}
bool testBit(const std::vector<uint64_t>& bits, int i) {
  return (bits[i >> 6] >> (i & 63)) & 1u;
}

}  // namespace

FaceRegion::FaceRegion(int num_faces)
    : num_faces_(std::max(num_faces, 0)), bits_(wordsFor(num_faces), 0), rank_(bits_.size(), 0) {}

FaceRegion::FaceRegion(int num_faces, const std::vector<int>& faces) : FaceRegion(num_faces) {
  for (int f : faces) {
    if (f < 0 || f >= num_faces)
      throw InvalidInputError("region: face " + std::to_string(f) + " is not in [0, " +
                              std::to_string(num_faces) + ")");
    setBit(bits_, f);
  }
  index();
}

FaceRegion FaceRegion::fromMask(const std::vector<char>& mask) {
  FaceRegion r(static_cast<int>(mask.size()));
  for (size_t f = 0; f < mask.size(); ++f)
    if (mask[f]) setBit(r.bits_, static_cast<int>(f));
  r.index();
  return r;
}

void FaceRegion::index() {
  faces_ = setBits(bits_);
  // rank_[i]: members before word i, read off the sorted face list.
  size_t k = 0;
  for (size_t i = 0; i < bits_.size(); ++i) {
    while (k < faces_.size() && faces_[k] < static_cast<int>(64 * i)) ++k;
    rank_[i] = static_cast<int>(k);
  }
}

std::vector<char> FaceRegion::mask() const {
  std::vector<char> m(static_cast<size_t>(num_faces_), 0);
  for (int f : faces_) m[f] = 1;
  return m;
}

void FaceRegion::insert(int f) {
  if (contains(f)) return;
  setBit(bits_, f);
  faces_.insert(std::lower_bound(faces_.begin(), faces_.end(), f), f);
  for (size_t i = static_cast<size_t>(f >> 6) + 1; i < rank_.size(); ++i) ++rank_[i];
}

void FaceRegion::erase(int f) {
  if (!contains(f)) return;
  bits_[f >> 6] &= ~(uint64_t{1} << (f & 63));
  faces_.erase(std::lower_bound(faces_.begin(), faces_.end(), f));
  for (size_t i = static_cast<size_t>(f >> 6) + 1; i < rank_.size(); ++i) --rank_[i];
}

FaceRegion FaceRegion::intersection(const FaceRegion& other) const {
  FaceRegion r(num_faces_);
  for (size_t i = 0; i < bits_.size(); ++i)
    r.bits_[i] = bits_[i] & (i < other.bits_.size() ? other.bits_[i] : 0);
  r.index();
  return r;
}

FaceRegion FaceRegion::minus(const FaceRegion& other) const {
  FaceRegion r(num_faces_);
  for (size_t i = 0; i < bits_.size(); ++i)
    r.bits_[i] = bits_[i] & ~(i < other.bits_.size() ? other.bits_[i] : 0);
  r.index();
  return r;
}

FaceRegion FaceRegion::united(const FaceRegion& other) const {
  FaceRegion r(num_faces_);
  for (size_t i = 0; i < bits_.size(); ++i)
    r.bits_[i] = bits_[i] | (i < other.bits_.size() ? other.bits_[i] : 0);
  r.index();
  return r;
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

// Shortest edge-path distances from the vertex nearest to p (Dijkstra),
// exact up to a limit: the search stops once every remaining distance is
// larger, leaving larger (or infinite) values there. A settled distance never
// changes afterwards, so every distance <= the limit is the full search's.
// The limit is what a disk of `radius` needs: a face whose mean vertex
// distance is within the radius has a vertex v within it, and its other two
// vertices are neighbours of v, so within radius + the longest edge at a
// vertex within the radius (and within 3 radii, their mean's bound). The
// search settles to the radius first, then on to that limit.
struct EdgeDistances {
  std::vector<double> dist;  // per mesh vertex
  std::vector<int> settled;  // the vertices whose distance is <= the limit
};
EdgeDistances edgeDistances(const Mesh& mesh, const Vec3& p, double radius) {
  int src = 0;
  double best = std::numeric_limits<double>::infinity();
  for (int v = 0; v < mesh.numVertices(); ++v) {
    const double d = (mesh.position(v) - p).squaredNorm();
    if (d < best) {
      best = d;
      src = v;
    }
  }
  EdgeDistances out;
  std::vector<double>& dist = out.dist;
  dist.assign(mesh.numVertices(), std::numeric_limits<double>::infinity());
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<>> heap;
  dist[src] = std::sqrt(best);
  heap.emplace(dist[src], src);
  // A margin keeps rounding out of both bounds (a face's computed mean may
  // round below the radius with all three distances just above it).
  const double near = radius * (1.0 + 1e-9);
  double longest = 0;  // the longest edge at a vertex settled within `near`
  auto settle = [&](double limit) {
    while (!heap.empty()) {
      const auto [d, v] = heap.top();
      if (d > limit) break;
      heap.pop();
      if (d > dist[v]) continue;
      out.settled.push_back(v);
      for (int h : mesh.outgoing(v)) {
        // Both the head of h and the vertex before v in h's face are neighbours.
        for (int w : {mesh.head(h), mesh.tail(Mesh::prev(h))}) {
          const double len = (mesh.position(w) - mesh.position(v)).norm();
          if (d <= near) longest = std::max(longest, len);
          const double nd = d + len;
          if (nd < dist[w]) {
            dist[w] = nd;
            heap.emplace(nd, w);
          }
        }
      }
    }
  };
  settle(near);
  settle(std::min(near + longest, 3.0 * radius) * (1.0 + 1e-9));
  return out;
}

}  // namespace

FaceRegion regionFromSpec(const Mesh& mesh, const RegionSpec& spec) {
  const int nf = mesh.numFaces();
  std::vector<int> faces;
  switch (spec.kind) {
    case RegionSpec::Kind::Whole:
      faces.resize(static_cast<size_t>(nf));
      for (int f = 0; f < nf; ++f) faces[f] = f;
      return FaceRegion(nf, faces);
    case RegionSpec::Kind::Faces:
      return FaceRegion(nf, spec.faces);
    case RegionSpec::Kind::Polygon: {
      if (spec.polygon.size() < 3)
        throw InvalidInputError("region.polygon: " + std::to_string(spec.polygon.size()) +
                                " vertices, need at least 3");
      if (!mesh.isPlanar())
        throw InvalidInputError(
            "region.polygon: polygons need a plane/image domain; use faces "
            "or disk on a mesh");
      for (int f = 0; f < nf; ++f) {
        const Vec3 c = centroid(mesh, f);
        if (insidePolygon(spec.polygon, c.x(), c.y())) faces.push_back(f);
      }
      return FaceRegion(nf, faces);
    }
    case RegionSpec::Kind::Disk: {
      if (!(spec.radius > 0))
        throw InvalidInputError("region.disk.radius: " + std::to_string(spec.radius) +
                                " is not positive");
      if (mesh.isPlanar()) return planarDiskFaces(mesh, {spec.center}, spec.radius);
      {
        // Only faces around the vertices settled are tested: every face
        // within the disk has all three vertices among them (edgeDistances).
        const EdgeDistances e = edgeDistances(mesh, spec.center, spec.radius);
        std::vector<uint64_t> tested(wordsFor(nf), 0);
        for (int v : e.settled)
          for (int h : mesh.outgoing(v)) {
            const int f = Mesh::faceOf(h);
            if (testBit(tested, f)) continue;
            setBit(tested, f);
            const auto& t = mesh.face(f);
            if ((e.dist[t[0]] + e.dist[t[1]] + e.dist[t[2]]) / 3.0 <= spec.radius)
              faces.push_back(f);
          }
      }
      return FaceRegion(nf, faces);
    }
  }
  return FaceRegion(nf);
}

FaceRegion planarDiskFaces(const Mesh& mesh, const std::vector<Vec3>& centres, double radius) {
  const int nf = mesh.numFaces();
  if (!(radius > 0)) return FaceRegion(nf);
  std::vector<int> faces;
  const double r2 = radius * radius;
  // Bounding box of the disks, on three times the centroid: a face whose
  // coordinate sum is outside it by more than a rounding margin fails the
  // exact test below, so most faces are rejected without its divisions.
  double lo[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  double hi[2] = {-lo[0], -lo[1]};
  for (const Vec3& o : centres)
    for (int k = 0; k < 2; ++k) {
      lo[k] = std::min(lo[k], 3.0 * (o[k] - radius));
      hi[k] = std::max(hi[k], 3.0 * (o[k] + radius));
    }
  for (int k = 0; k < 2; ++k) {
    const double margin = 1e-9 * (std::abs(lo[k]) + std::abs(hi[k]) + 1.0);
    lo[k] -= margin;
    hi[k] += margin;
  }
  auto test = [&](int f) {
    const auto& t = mesh.face(f);
    const Vec3& p0 = mesh.position(t[0]);
    const Vec3& p1 = mesh.position(t[1]);
    const Vec3& p2 = mesh.position(t[2]);
    const double sx = p0.x() + p1.x() + p2.x(), sy = p0.y() + p1.y() + p2.y();
    if (sx < lo[0] || sx > hi[0] || sy < lo[1] || sy > hi[1]) return;
    const Vec3 c = centroid(mesh, f);
    for (const Vec3& o : centres) {
      const double dx = c.x() - o.x(), dy = c.y() - o.y();
      if (dx * dx + dy * dy <= r2) {
        faces.push_back(f);
        return;
      }
    }
  };
  const Eigen::Vector2i cells = mesh.gridCells();
  if (cells.x() > 0 && cells.y() > 0) {
    // makePlaneGrid's layout: a face's coordinate sum lies within three
    // times its cell's extent (to rounding), so only the cells that the box
    // overlaps, with two cells of margin for that rounding, can hold faces
    // that pass the test; the others are not visited.
    const Vec3 extent = mesh.bboxMax() - mesh.bboxMin();
    int first[2], last[2];
    for (int k = 0; k < 2; ++k) {
      if (!(lo[k] <= hi[k])) return FaceRegion(nf);  // no finite centre
      const int n = cells[k];
      const double cell = 3.0 * extent[k] / n;
      first[k] = static_cast<int>(std::clamp(std::floor(lo[k] / cell) - 2.0, 0.0, n - 1.0));
      last[k] = static_cast<int>(std::clamp(std::floor(hi[k] / cell) + 2.0, 0.0, n - 1.0));
    }
    for (int j = first[1]; j <= last[1]; ++j)
      for (int i = first[0]; i <= last[0]; ++i) {
        const int f = 2 * (j * cells.x() + i);
        test(f);
        test(f + 1);
      }
    return FaceRegion(nf, faces);
  }
  for (int f = 0; f < nf; ++f) test(f);
  return FaceRegion(nf, faces);
}

namespace {
// Vertices of the region's faces as a bit array over the mesh vertices.
std::vector<uint64_t> vertexBits(const Mesh& mesh, const FaceRegion& region) {
  std::vector<uint64_t> bits(wordsFor(mesh.numVertices()), 0);
  for (int f : region.faces())
    for (int c = 0; c < 3; ++c) setBit(bits, mesh.face(f)[c]);
  return bits;
}
}  // namespace

std::vector<int> regionVertices(const Mesh& mesh, const FaceRegion& region) {
  return setBits(vertexBits(mesh, region));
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
  // seen[3 i + c]: half-edge c of the i-th region face is in a loop already.
  std::vector<char> seen(3 * static_cast<size_t>(region.size()), 0);
  auto slot = [&](int h) -> char& {
    return seen[3 * static_cast<size_t>(region.indexOf(Mesh::faceOf(h))) + Mesh::cornerOf(h)];
  };
  for (int i = 0; i < region.size(); ++i)
    for (int c = 0; c < 3; ++c) {
      const int h0 = 3 * region.faces()[i] + c;
      if (!isRegionBoundary(mesh, region, h0) || seen[3 * static_cast<size_t>(i) + c]) continue;
      std::vector<int> loop;
      int h = h0;
      while (!slot(h)) {
        slot(h) = 1;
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
  out.label.assign(static_cast<size_t>(region.size()), -1);
  std::vector<uint64_t> seen(wordsFor(mesh.numFaces()), 0);
  std::vector<int> stack;
  for (int i0 = 0; i0 < region.size(); ++i0) {
    if (out.label[i0] >= 0) continue;
    const int f0 = region.faces()[i0];
    stack.assign(1, f0);
    setBit(seen, f0);
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      out.label[region.indexOf(f)] = out.count;
      for (int c = 0; c < 3; ++c) {
        const int g = mesh.adjacentFace(3 * f + c);
        if (g < 0 || !region.contains(g) || testBit(seen, g)) continue;
        setBit(seen, g);
        stack.push_back(g);
      }
    }
    ++out.count;
  }
  return out;
}

RegionStructure regionStructure(const Mesh& mesh, const FaceRegion& region) {
  return regionStructure(mesh, region, regionComponents(mesh, region));
}

RegionStructure regionStructure(const Mesh& mesh, const FaceRegion& region,
                                ComponentLabels components) {
  RegionStructure s;
  if (region.empty()) return s;
  s.components = std::move(components);
  s.loops = regionBoundaryLoops(mesh, region);
  const int ncomp = s.components.count;
  const std::vector<int>& label = s.components.label;
  const std::vector<int>& faces = region.faces();
  // Faces, boundary half-edges (= boundary edges) and vertices per component.
  std::vector<int> nfaces(ncomp, 0), nboundary(ncomp, 0), nverts(ncomp, 0);
  for (int l : label) ++nfaces[l];
  int boundary_edges = 0;
  for (const auto& loop : s.loops) {
    const int k = label[region.indexOf(Mesh::faceOf(loop.front()))];
    s.loop_component.push_back(k);
    nboundary[k] += static_cast<int>(loop.size());
    boundary_edges += static_cast<int>(loop.size());
  }
  std::vector<uint64_t> vbits = vertexBits(mesh, region);
  int verts = 0;
  for (uint64_t w : vbits) verts += std::popcount(w);
  if (ncomp == 1) {
    nverts[0] = verts;
  } else {
    // Components in turn (faces bucketed by label), each with its own marks.
    std::vector<int> start(ncomp + 1, 0), order(faces.size());
    for (int l : label) ++start[l + 1];
    for (int k = 0; k < ncomp; ++k) start[k + 1] += start[k];
    std::vector<int> fill(start.begin(), start.end() - 1);
    for (size_t i = 0; i < faces.size(); ++i) order[fill[label[i]]++] = faces[i];
    std::fill(vbits.begin(), vbits.end(), 0);
    std::vector<int> touched;
    for (int k = 0; k < ncomp; ++k) {
      touched.clear();
      for (int i = start[k]; i < start[k + 1]; ++i)
        for (int c = 0; c < 3; ++c) {
          const int v = mesh.face(order[i])[c];
          if (testBit(vbits, v)) continue;
          setBit(vbits, v);
          touched.push_back(v);
        }
      nverts[k] = static_cast<int>(touched.size());
      for (int v : touched) vbits[v >> 6] = 0;
    }
  }
  // Euler characteristics: boundary edges are seen once among the 3F face
  // sides, interior edges twice.
  auto euler = [](int v, int f, int b) { return v - ((3 * f - b) / 2 + b) + f; };
  for (int k = 0; k < ncomp; ++k)
    s.component_euler.push_back(euler(nverts[k], nfaces[k], nboundary[k]));
  RegionTopology& t = s.topology;
  t.components = ncomp;
  t.boundary_loops = static_cast<int>(s.loops.size());
  t.euler = euler(verts, region.size(), boundary_edges);
  // Pinched vertices: a vertex that starts more than one boundary half-edge.
  std::vector<int> tails;
  for (const auto& loop : s.loops)
    for (int h : loop) tails.push_back(mesh.tail(h));
  std::sort(tails.begin(), tails.end());
  t.pinched = std::adjacent_find(tails.begin(), tails.end()) != tails.end();
  return s;
}

RegionTopology regionTopology(const Mesh& mesh, const FaceRegion& region) {
  return regionStructure(mesh, region).topology;
}

FaceRegion connectedComponent(const Mesh& mesh, const FaceRegion& region, int seed) {
  if (seed < 0 || seed >= mesh.numFaces() || !region.contains(seed))
    return FaceRegion(mesh.numFaces());
  std::vector<uint64_t> in(wordsFor(mesh.numFaces()), 0);
  std::vector<int> faces{seed}, stack{seed};
  setBit(in, seed);
  while (!stack.empty()) {
    const int f = stack.back();
    stack.pop_back();
    for (int c = 0; c < 3; ++c) {
      const int g = mesh.adjacentFace(3 * f + c);
      if (g < 0 || !region.contains(g) || testBit(in, g)) continue;
      setBit(in, g);
      faces.push_back(g);
      stack.push_back(g);
    }
  }
  return FaceRegion(mesh.numFaces(), faces);
}

FaceRegion fillHoles(const Mesh& mesh, const FaceRegion& region, const std::vector<int>& keep_out) {
  if (region.empty()) return region;
  return fillHoles(mesh, region, regionStructure(mesh, region), keep_out);
}

FaceRegion fillHoles(const Mesh& mesh, const FaceRegion& region, const RegionStructure& structure,
                     const std::vector<int>& keep_out) {
  // A single edge-connected component with one boundary loop and no pinched
  // vertex has no hole: a hole's border would be a second loop (the usual
  // case, decided without flooding the whole complement).
  if (region.empty()) return region;
  const RegionTopology& t = structure.topology;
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
  std::vector<int> faces = region.faces();
  for (int f = 0; f < nf; ++f)
    if (comp[f] >= 0 && !outside[comp[f]]) faces.push_back(f);
  return FaceRegion(nf, faces);
}

FaceRegion dilate(const Mesh& mesh, const FaceRegion& region, int rings) {
  // Each ring adds every face around every vertex of the faces so far.
  std::vector<uint64_t> in(wordsFor(mesh.numFaces()), 0);
  std::vector<int> faces = region.faces();
  for (int f : faces) setBit(in, f);
  for (int r = 0; r < rings; ++r) {
    const std::vector<int> verts = setBits(vertexBits(mesh, FaceRegion(mesh.numFaces(), faces)));
    for (int v : verts)
      for (int h : mesh.outgoing(v)) {
        const int f = Mesh::faceOf(h);
        if (testBit(in, f)) continue;
        setBit(in, f);
        faces.push_back(f);
      }
  }
  return FaceRegion(mesh.numFaces(), faces);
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
