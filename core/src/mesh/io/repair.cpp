// The checks and repairs between a reader's polygon soup and a Mesh, step by
// step; each step reports what it found. Vertex and face numbers in messages
// are the file's.
#include "mesh/io/repair.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <limits>
#include <numeric>
#include <string>
#include <unordered_map>

namespace vfd::detail {

namespace {

using Tri = Eigen::Vector3i;

// Items 0..count-1 grouped by a vertex key in [0, n) (counting sort, stable):
// the items of vertex v are list[start[v] .. start[v+1]).
struct Buckets {
  std::vector<int> start, list;
};

template <class Key>
Buckets bucketBy(int n, int count, Key key) {
  Buckets b;
  b.start.assign(static_cast<std::size_t>(n) + 1, 0);
  for (int i = 0; i < count; ++i) ++b.start[key(i) + 1];
  std::partial_sum(b.start.begin(), b.start.end(), b.start.begin());
  b.list.resize(count);
  std::vector<int> fill(b.start.begin(), b.start.end() - 1);
  for (int i = 0; i < count; ++i) b.list[fill[key(i)]++] = i;
  return b;
}

struct Soup {
  std::vector<Vec3> positions;
  std::vector<Tri> tris;
  std::vector<int> source_face;  // per triangle: polygon index in the file
  std::vector<Tri> file_tris;    // per triangle: its corners' vertices before welding
  int base = 0;
  std::string v(std::int64_t i) const { return "vertex " + std::to_string(i + base); }
  std::string f(std::int64_t i) const { return "face " + std::to_string(i + base); }
};

void checkCoordinates(const RawMesh& raw) {
  std::int64_t bad = 0, first = -1;
  for (std::size_t i = 0; i < raw.positions.size(); ++i)
    if (!raw.positions[i].allFinite()) {
      if (first < 0) first = static_cast<std::int64_t>(i);
      ++bad;
    }
  if (bad > 0) {
    const Vec3& p = raw.positions[first];
    std::ostringstream s;
    s << bad << " of " << raw.positions.size()
      << " vertices have NaN/inf coordinates (first: vertex " << first + raw.index_base << " = "
      << p.x() << " " << p.y() << " " << p.z() << ")";
    throw InvalidInputError(s.str());
  }
}

void checkIndices(const RawMesh& raw) {
  const auto n = static_cast<std::int64_t>(raw.positions.size());
  std::int64_t bad = 0, first_face = -1, first_index = 0;
  std::int64_t small = 0, first_small = -1, small_size = 0;
  for (int p = 0; p < raw.numPolygons(); ++p) {
    const std::int64_t b = raw.offsets[p], e = raw.offsets[p + 1];
    if (e - b < 3) {
      if (first_small < 0) first_small = p, small_size = e - b;
      ++small;
    }
    bool out = false;
    for (std::int64_t k = b; k < e; ++k)
      if (raw.indices[k] < 0 || raw.indices[k] >= n) {
        if (!out && first_face < 0) first_face = p, first_index = raw.indices[k];
        out = true;
      }
    bad += out;
  }
  if (bad > 0)
    throw InvalidInputError(std::to_string(bad) + " of " + std::to_string(raw.numPolygons()) +
                            " faces use vertex indices out of range (first: face " +
                            std::to_string(first_face + raw.index_base) + " uses " +
                            std::to_string(first_index + raw.index_base) + "; the file has " +
                            std::to_string(n) + " vertices)");
  if (small > 0)
    throw InvalidInputError(
        std::to_string(small) + " faces have fewer than 3 vertices (first: face " +
        std::to_string(first_small + raw.index_base) + " with " + std::to_string(small_size) + ")");
}

// Maps every vertex to the first vertex with bit-identical position.
std::vector<int> weld(const RawMesh& raw, bool enabled) {
  const int n = static_cast<int>(raw.positions.size());
  std::vector<int> rep(n);
  std::iota(rep.begin(), rep.end(), 0);
  if (!enabled) return rep;
  struct Key {
    std::uint64_t a, b, c;
    bool operator==(const Key&) const = default;
  };
  struct Hash {
    std::size_t operator()(const Key& k) const {
      std::uint64_t h = k.a * 0x9E3779B97F4A7C15ull;
      h ^= (k.b + 0x7F4A7C159E3779B9ull + (h << 6) + (h >> 2));
      h ^= (k.c + 0x94D049BB133111EBull + (h << 6) + (h >> 2));
      return static_cast<std::size_t>(h);
    }
  };
  auto bits = [](double d) {
    return std::bit_cast<std::uint64_t>(d == 0.0 ? 0.0 : d);
  };  // -0 == +0
  std::unordered_map<Key, int, Hash> seen;
  seen.reserve(static_cast<std::size_t>(n) * 2);
  for (int i = 0; i < n; ++i) {
    const Vec3& p = raw.positions[i];
    auto [it, inserted] = seen.emplace(Key{bits(p.x()), bits(p.y()), bits(p.z())}, i);
    if (!inserted) rep[i] = it->second;
  }
  return rep;
}

// Reports the welds that stuck (vertices still merged into another).
void reportWelds(const Soup& s, const std::vector<int>& rep, const std::vector<char>& unwelded,
                 std::vector<MeshWarning>& warnings) {
  int merged = 0, first = -1;
  for (int i = 0; i < static_cast<int>(rep.size()); ++i)
    if (rep[i] != i && !unwelded[i]) {
      if (first < 0) first = i;
      ++merged;
    }
  if (merged > 0)
    warnings.push_back({MeshWarningKind::WeldedVertices,
                        "welded " + std::to_string(merged) +
                            " vertices at duplicate positions (first: " + s.v(first) + " onto " +
                            s.v(rep[first]) + ")"});
}

// Triangles (as polygon corner triples, in the polygon's winding) covering a
// simple polygon: a fan when it is convex, else ear clipping in the plane of
// its Newell normal; a fan again when the polygon is not simple enough for
// ears (self-intersecting, or degenerate).
//
// Cost: an ear is tested against a list of the reflex corners only (for a simple polygon a
// corner inside a candidate ear implies a reflex one inside it), and the search resumes where
// the last ear was cut, so a polygon costs about k x reflex corner tests. `budget` is the number
// of corner tests the whole file may still spend: a file of many huge non-convex polygons
// (the fuzzer builds them) must load in well under a second, so once it is spent the rest
// of each polygon is fanned, as for a polygon with no ear.
std::vector<std::array<int, 3>> triangulatePolygon(const std::vector<Vec3>& pts,
                                                   std::int64_t& budget) {
  const int k = static_cast<int>(pts.size());
  std::vector<std::array<int, 3>> tris;
  auto fan = [&](const std::vector<int>& idx) {
    for (std::size_t i = 1; i + 1 < idx.size(); ++i) tris.push_back({idx[0], idx[i], idx[i + 1]});
  };
  std::vector<int> remaining(k);
  std::iota(remaining.begin(), remaining.end(), 0);
  Vec3 normal = Vec3::Zero();
  for (int i = 0; i < k; ++i) normal += pts[i].cross(pts[(i + 1) % k]);
  if (k == 3 || !(normal.norm() > 0) || k > 1024) {
    fan(remaining);
    return tris;
  }
  const Frame frame = frameFromNormal(normal.normalized());
  std::vector<Vec2> q(k);
  for (int i = 0; i < k; ++i) q[i] = frame.toLocal(pts[i]);
  auto turn = [&](int a, int b, int c) {  // plain doubles: the hot loop of a big polygon
    const double ux = q[b].x() - q[a].x(), uy = q[b].y() - q[a].y();
    const double wx = q[c].x() - q[b].x(), wy = q[c].y() - q[b].y();
    return ux * wy - uy * wx;
  };
  // Corners that are collinear up to the rounding of the projection count as not turning:
  // an ear over them would be a zero-area sliver.
  double extent = 0;
  for (int i = 0; i < k; ++i) extent = std::max(extent, (q[i] - q[0]).squaredNorm());
  const double flat = 1e-12 * extent;
  auto left = [&](int a, int b, int c) { return turn(a, b, c) > flat; };
  // The reflex corners (those not turning left between their current neighbours; collinear
  // counts), as a list an ear is tested against and, per corner, its place in it or -1.
  std::vector<int> reflex, place(k, -1);
  auto setReflex = [&](int c, bool is_reflex) {
    if (is_reflex == (place[c] >= 0)) return;
    if (is_reflex) {
      place[c] = static_cast<int>(reflex.size());
      reflex.push_back(c);
    } else {
      place[reflex.back()] = place[c];
      reflex[place[c]] = reflex.back();
      reflex.pop_back();
      place[c] = -1;
    }
  };
  for (int i = 0; i < k; ++i) setReflex((i + 1) % k, !left(i, (i + 1) % k, (i + 2) % k));
  if (reflex.empty()) {
    fan(remaining);
    return tris;
  }
  auto inside = [&](int p, int a, int b, int c) {  // closed triangle a, b, c (counter-clockwise)
    return turn(a, b, p) >= 0 && turn(b, c, p) >= 0 && turn(c, a, p) >= 0;
  };
  int cursor = 0, failures = 0;
  while (remaining.size() > 3 && budget > 0) {
    const int r = static_cast<int>(remaining.size());
    if (failures >= r) break;  // a whole turn without an ear: not simple enough
    const int i = cursor % r;
    const int a = remaining[(i + r - 1) % r], b = remaining[i], c = remaining[(i + 1) % r];
    bool ear = place[b] < 0;
    for (std::size_t n = 0; ear && n < reflex.size(); ++n) {
      const int j = reflex[n];
      if (j != a && j != c && inside(j, a, b, c) && q[j] != q[a] && q[j] != q[c]) ear = false;
    }
    budget -= 1 + (place[b] < 0 ? static_cast<std::int64_t>(reflex.size()) : 0);
    if (!ear) {
      cursor = i + 1;
      ++failures;
      continue;
    }
    tris.push_back({a, b, c});
    remaining.erase(remaining.begin() + i);
    const int m = r - 1;  // a and c are now neighbours: their turns change
    const int ia = (i + m - 1) % m, ic = i % m;
    setReflex(a, !left(remaining[(ia + m - 1) % m], a, c));
    setReflex(c, !left(a, c, remaining[(ic + 1) % m]));
    cursor = i;  // the corner after the cut ear now sits at i
    failures = 0;
  }
  fan(remaining);
  return tris;
}

// Drops polygons naming a vertex twice, fan-triangulates the rest and drops
// zero-area triangles.
Soup triangulate(const RawMesh& raw, const std::vector<int>& rep, const MeshLoadOptions& options,
                 std::vector<MeshWarning>& warnings) {
  Soup s;
  s.positions = raw.positions;
  s.base = raw.index_base;
  s.tris.reserve(raw.indices.size() / 3 + 1);
  s.source_face.reserve(raw.indices.size() / 3 + 1);
  int repeated = 0, first_repeated = -1, zero = 0, first_zero = -1;
  std::vector<int> poly, file_poly, sorted;
  std::vector<Vec3> corners;
  std::int64_t ear_budget = 1'000'000 + 16 * static_cast<std::int64_t>(raw.indices.size());
  for (int p = 0; p < raw.numPolygons(); ++p) {
    poly.clear();
    file_poly.clear();
    for (std::int64_t k = raw.offsets[p]; k < raw.offsets[p + 1]; ++k) {
      file_poly.push_back(static_cast<int>(raw.indices[k]));
      poly.push_back(rep[file_poly.back()]);
    }
    sorted.assign(poly.begin(), poly.end());
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
      if (first_repeated < 0) first_repeated = p;
      ++repeated;
      continue;
    }
    auto emit = [&](int i, int j, int k) {
      const Vec3 &a = s.positions[poly[i]], &b = s.positions[poly[j]], &c = s.positions[poly[k]];
      const double longest =
          std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
      if ((b - a).cross(c - a).norm() <= options.zero_area_tolerance * longest) {
        if (first_zero < 0) first_zero = p;
        ++zero;
        return;
      }
      s.tris.emplace_back(poly[i], poly[j], poly[k]);
      s.file_tris.emplace_back(file_poly[i], file_poly[j], file_poly[k]);
      s.source_face.push_back(p);
    };
    if (poly.size() == 3) {
      emit(0, 1, 2);
      continue;
    }
    corners.clear();
    for (int v : poly) corners.push_back(s.positions[v]);
    for (const auto& [i, j, k] : triangulatePolygon(corners, ear_budget)) emit(i, j, k);
  }
  if (repeated > 0)
    warnings.push_back({MeshWarningKind::RepeatedVertexFace,
                        "dropped " + std::to_string(repeated) +
                            " faces that repeat a vertex (first: " + s.f(first_repeated) + ")"});
  if (zero > 0)
    warnings.push_back({MeshWarningKind::ZeroAreaFace, "dropped " + std::to_string(zero) +
                                                           " zero-area triangles (first: from " +
                                                           s.f(first_zero) + ")"});
  return s;
}

void dropDuplicates(Soup& s, std::vector<MeshWarning>& warnings) {
  const int m = static_cast<int>(s.tris.size());
  auto sorted = [&](int t) {
    std::array<int, 3> k{s.tris[t][0], s.tris[t][1], s.tris[t][2]};
    std::sort(k.begin(), k.end());
    return k;
  };
  // A later triangle over the same three vertices as an earlier one is dropped. Each bucket
  // (triangles with the same lowest vertex) is sorted by its key, so a vertex of high valence
  // (a fan of many thousand triangles) costs d log d, not d^2.
  const Buckets by_min =
      bucketBy(static_cast<int>(s.positions.size()), m, [&](int t) { return sorted(t)[0]; });
  std::vector<char> drop(m, 0);
  std::vector<int> dup_of(m, -1);
  std::vector<std::pair<std::array<int, 3>, int>> group;
  for (std::size_t v = 0; v + 1 < by_min.start.size(); ++v) {
    if (by_min.start[v + 1] - by_min.start[v] < 2) continue;
    group.clear();
    for (int i = by_min.start[v]; i < by_min.start[v + 1]; ++i)
      group.emplace_back(sorted(by_min.list[i]), by_min.list[i]);
    std::sort(group.begin(), group.end());  // by key, then by triangle: the first one is kept
    for (std::size_t i = 1; i < group.size(); ++i)
      if (group[i].first == group[i - 1].first) {
        const int kept =
            dup_of[group[i - 1].second] < 0 ? group[i - 1].second : dup_of[group[i - 1].second];
        drop[group[i].second] = 1;
        dup_of[group[i].second] = kept;
      }
  }
  int dropped = 0, first = -1, first_of = -1;
  std::size_t out = 0;
  for (int t = 0; t < m; ++t) {
    if (drop[t]) {
      if (first < 0) first = s.source_face[t], first_of = s.source_face[dup_of[t]];
      ++dropped;
      continue;
    }
    s.tris[out] = s.tris[t];
    s.file_tris[out] = s.file_tris[t];
    s.source_face[out] = s.source_face[t];
    ++out;
  }
  s.tris.resize(out);
  s.file_tris.resize(out);
  s.source_face.resize(out);
  if (dropped > 0)
    warnings.push_back({MeshWarningKind::DuplicateFace,
                        "dropped " + std::to_string(dropped) + " duplicate faces (first: " +
                            s.f(first) + " repeats " + s.f(first_of) + ")"});
}

// Undirected edges with the triangles (and corners) that use them.
struct EdgeUse {
  int a = -1, b = -1;  // a < b
  int t0 = -1, c0 = -1, t1 = -1, c1 = -1, count = 0;
};

std::vector<EdgeUse> collectEdges(const Soup& s) {
  const int corners = 3 * static_cast<int>(s.tris.size());
  auto ends = [&](int k) {
    const int x = s.tris[k / 3][k % 3], y = s.tris[k / 3][(k % 3 + 1) % 3];
    return std::pair{std::min(x, y), std::max(x, y)};
  };
  const Buckets by_low =
      bucketBy(static_cast<int>(s.positions.size()), corners, [&](int k) { return ends(k).first; });
  std::vector<EdgeUse> edges;
  edges.reserve(corners / 2 + 16);
  // slot[hi]: the edge (v, hi) of the bucket at hand, or -1; reset after each bucket, so a
  // vertex of high valence costs its degree, not its degree squared.
  std::vector<int> slot(s.positions.size(), -1);
  for (std::size_t v = 0; v + 1 < by_low.start.size(); ++v) {
    const std::size_t first_edge = edges.size();
    for (int i = by_low.start[v]; i < by_low.start[v + 1]; ++i) {
      const int k = by_low.list[i];
      const auto [lo, hi] = ends(k);
      if (slot[hi] < 0) {
        slot[hi] = static_cast<int>(edges.size());
        edges.push_back({lo, hi});
      }
      EdgeUse& use = edges[slot[hi]];
      if (use.count == 0)
        use.t0 = k / 3, use.c0 = k % 3;
      else if (use.count == 1)
        use.t1 = k / 3, use.c1 = k % 3;
      ++use.count;
    }
    for (std::size_t e = first_edge; e < edges.size(); ++e) slot[edges[e].b] = -1;
  }
  return edges;
}

// Edges used by more than two triangles, in (a, b) order.
std::vector<EdgeUse> nonManifoldEdges(const std::vector<EdgeUse>& edges) {
  std::vector<EdgeUse> bad;
  for (const EdgeUse& e : edges)
    if (e.count > 2) bad.push_back(e);
  return bad;
}

[[noreturn]] void throwNonManifold(const Soup& s, const std::vector<EdgeUse>& bad) {
  const EdgeUse& first = bad.front();
  throw InvalidInputError(std::to_string(bad.size()) + " non-manifold edges (first: edge between " +
                          s.v(first.a) + " and " + s.v(first.b) + " is used by " +
                          std::to_string(first.count) + " faces)");
}

// Undoes the welds at the ends of non-manifold edges (surface sheets that only
// touch along a line of coincident vertices). False when none were welded.
bool unweldEdges(const std::vector<EdgeUse>& bad, std::vector<int>& rep) {
  std::vector<char> end(rep.size(), 0);
  for (const EdgeUse& e : bad) end[e.a] = end[e.b] = 1;
  bool changed = false;
  for (std::size_t i = 0; i < rep.size(); ++i)
    if (rep[i] != static_cast<int>(i) && end[rep[i]]) {
      rep[i] = static_cast<int>(i);
      changed = true;
    }
  return changed;
}

// Orients each edge-connected component consistently by BFS (flipping the
// smaller part), optionally turns closed inward-wound components outwards, and
// reports the number of components.
int orient(Soup& s, const std::vector<EdgeUse>& edges, const MeshLoadOptions& options,
           std::vector<MeshWarning>& warnings) {
  const int m = static_cast<int>(s.tris.size());
  // Triangle adjacency through manifold interior edges: (neighbour, same direction?).
  std::vector<std::array<int, 3>> nb(m, {-1, -1, -1});
  std::vector<std::array<char, 3>> same(m, {0, 0, 0});
  for (const EdgeUse& e : edges) {
    if (e.count != 2) continue;
    const bool same_dir = s.tris[e.t0][e.c0] == s.tris[e.t1][e.c1];
    nb[e.t0][e.c0] = e.t1;
    nb[e.t1][e.c1] = e.t0;
    same[e.t0][e.c0] = same[e.t1][e.c1] = same_dir;
  }
  std::vector<int> comp(m, -1);
  std::vector<char> flip(m, 0);
  std::vector<int> queue;
  int num_comp = 0, flipped = 0, first_flipped = -1, inside_out = 0, first_inside = -1;
  for (int seed = 0; seed < m; ++seed) {
    if (comp[seed] >= 0) continue;
    queue.assign(1, seed);
    comp[seed] = num_comp;
    bool is_closed = true;
    for (std::size_t q = 0; q < queue.size(); ++q) {
      const int t = queue[q];
      for (int c = 0; c < 3; ++c) {
        const int u = nb[t][c];
        if (u < 0) {
          is_closed = false;
          continue;
        }
        const char want = static_cast<char>(flip[t] ^ same[t][c]);
        if (comp[u] < 0) {
          comp[u] = num_comp;
          flip[u] = want;
          queue.push_back(u);
        } else if (flip[u] != want) {
          throw InvalidInputError(
              "non-orientable surface: the component containing " + s.f(s.source_face[seed]) +
              " cannot be oriented consistently (conflict at " + s.f(s.source_face[u]) + ")");
        }
      }
    }
    // Flip the smaller part; then, for a closed component, make the volume positive.
    std::size_t nflip = 0;
    for (int t : queue) nflip += flip[t];
    const bool invert = 2 * nflip > queue.size();
    for (int t : queue) {
      if (invert) flip[t] = !flip[t];
      if (flip[t]) {
        if (first_flipped < 0 || s.source_face[t] < first_flipped) first_flipped = s.source_face[t];
        ++flipped;
      }
    }
    if (options.orient_outward && is_closed) {
      double volume = 0;
      for (int t : queue) {
        const Tri& f = s.tris[t];
        const double v6 = s.positions[f[0]].dot(s.positions[f[1]].cross(s.positions[f[2]]));
        volume += flip[t] ? -v6 : v6;
      }
      if (volume < 0) {
        for (int t : queue) flip[t] = !flip[t];
        if (first_inside < 0) first_inside = s.source_face[seed];
        ++inside_out;
      }
    }
    for (int t : queue)
      if (flip[t]) {
        std::swap(s.tris[t][1], s.tris[t][2]);
        std::swap(s.file_tris[t][1], s.file_tris[t][2]);
      }
    ++num_comp;
  }
  if (flipped > 0)
    warnings.push_back({MeshWarningKind::Reoriented,
                        "flipped " + std::to_string(flipped) + " of " + std::to_string(m) +
                            " faces to agree with their neighbours (first: " + s.f(first_flipped) +
                            ")"});
  if (inside_out > 0)
    warnings.push_back({MeshWarningKind::InsideOut,
                        "turned " + std::to_string(inside_out) +
                            " closed inward-facing components outwards (first contains " +
                            s.f(first_inside) + ")"});
  return num_comp;
}

// Splits vertices whose incident triangles form several fans. When each fan
// of a welded vertex uses exactly one, distinct, vertex of the file, the weld
// is undone instead (two surface sheets touching at a point, as in cow.obj)
// and those vertices are marked in `unwelded`. Returns, per vertex of the
// result, the vertex of the soup it came from.
std::vector<int> splitNonManifoldVertices(Soup& s, std::vector<char>& unwelded,
                                          std::vector<MeshWarning>& warnings) {
  const int n = static_cast<int>(s.positions.size());
  const int m = static_cast<int>(s.tris.size());
  const Buckets corners = bucketBy(n, 3 * m, [&](int k) { return s.tris[k / 3][k % 3]; });
  const std::vector<int>& start = corners.start;
  const std::vector<int>& corner = corners.list;

  std::vector<int> origin(n);
  std::iota(origin.begin(), origin.end(), 0);
  int split = 0, first = -1, first_fans = 0;
  std::vector<int> parent, fan_of, fan_file, fan_of_root;
  // seen_at[w]: the first corner around v whose triangle has neighbour w, or -1 (reset after
  // each v from `seen`), so a vertex of high valence costs its degree, not its square.
  std::vector<int> seen_at(n, -1), seen;
  for (int v = 0; v < n; ++v) {
    const int b = start[v], e = start[v + 1];
    if (e - b <= 1) continue;
    parent.resize(e - b);
    std::iota(parent.begin(), parent.end(), 0);
    auto root = [&](int x) {
      while (parent[x] != x) x = parent[x] = parent[parent[x]];
      return x;
    };
    // Two corners at v are in the same fan when their triangles share an edge at v.
    for (int k = b; k < e; ++k) {
      const int t = corner[k] / 3, c = corner[k] % 3;
      for (int w : {s.tris[t][(c + 1) % 3], s.tris[t][(c + 2) % 3]}) {
        // (w may be a vertex split off an earlier v, numbered from n up)
        if (static_cast<std::size_t>(w) >= seen_at.size()) seen_at.resize(w + 1, -1);
        if (seen_at[w] < 0) {
          seen_at[w] = k - b;
          seen.push_back(w);
        } else {
          parent[root(k - b)] = root(seen_at[w]);
        }
      }
    }
    for (int w : seen) seen_at[w] = -1;
    seen.clear();
    fan_of_root.assign(e - b, -1);
    fan_of.assign(e - b, 0);
    int fans = 0;
    for (int k = b; k < e; ++k) {
      int& id = fan_of_root[root(k - b)];
      if (id < 0) id = fans++;
      fan_of[k - b] = id;
    }
    if (fans == 1) continue;
    // The file vertex of each fan, or -1 when a fan mixes several.
    fan_file.assign(fans, -2);
    for (int k = b; k < e; ++k) {
      const int f = s.file_tris[corner[k] / 3][corner[k] % 3];
      int& ff = fan_file[fan_of[k - b]];
      ff = ff == -2 || ff == f ? f : -1;
    }
    std::vector<int> sorted(fan_file);
    std::sort(sorted.begin(), sorted.end());
    const bool undo_weld =
        sorted.front() >= 0 && std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end();
    std::vector<int> fan_vertex(fans);
    for (int i = 0; i < fans; ++i) {
      if (undo_weld) {
        fan_vertex[i] = fan_file[i];
        unwelded[fan_file[i]] = 1;
      } else if (i == 0) {
        fan_vertex[i] = v;
      } else {
        fan_vertex[i] = static_cast<int>(s.positions.size());
        s.positions.push_back(s.positions[v]);
        origin.push_back(v);
      }
    }
    for (int k = b; k < e; ++k) s.tris[corner[k] / 3][corner[k] % 3] = fan_vertex[fan_of[k - b]];
    if (!undo_weld) {
      if (first < 0) first = v, first_fans = fans;
      ++split;
    }
  }
  if (split > 0)
    warnings.push_back({MeshWarningKind::NonManifoldVertex,
                        "split " + std::to_string(split) +
                            " non-manifold vertices into one vertex per fan (first: " + s.v(first) +
                            " with " + std::to_string(first_fans) + " fans)"});
  return origin;
}

}  // namespace

RepairedMesh repairMesh(const RawMesh& raw, const MeshLoadOptions& options) {
  RepairedMesh result;
  checkCoordinates(raw);
  checkIndices(raw);
  auto& warnings = result.warnings;
  std::vector<int> rep = weld(raw, options.weld);
  Soup soup;
  std::vector<EdgeUse> edges;
  for (int attempt = 0;; ++attempt) {
    std::vector<MeshWarning> found;
    soup = triangulate(raw, rep, options, found);
    dropDuplicates(soup, found);
    if (soup.tris.empty())
      throw InvalidInputError("no usable faces left (all " + std::to_string(raw.numPolygons()) +
                              " are degenerate)");
    edges = collectEdges(soup);
    const std::vector<EdgeUse> bad = nonManifoldEdges(edges);
    if (bad.empty()) {
      warnings.insert(warnings.end(), found.begin(), found.end());
      break;
    }
    if (attempt >= 4 || !unweldEdges(bad, rep)) throwNonManifold(soup, bad);
  }
  const int components = orient(soup, edges, options, warnings);
  std::vector<char> unwelded(raw.positions.size(), 0);
  std::vector<int> origin = splitNonManifoldVertices(soup, unwelded, warnings);
  reportWelds(soup, rep, unwelded, warnings);
  if (components > 1)
    warnings.push_back(
        {MeshWarningKind::MultipleComponents,
         "the mesh has " + std::to_string(components) + " connected components (kept)"});

  // Compact: keep referenced vertices in file order (and those never
  // referenced when asked to keep them; never welded duplicates).
  const int n = static_cast<int>(soup.positions.size());
  std::vector<int> remap(n, -1);
  std::vector<char> used(n, 0);
  for (const Tri& t : soup.tris)
    for (int c = 0; c < 3; ++c) used[t[c]] = 1;
  int unreferenced = 0, first_unref = -1, next = 0;
  std::vector<Vec3> positions;
  std::vector<int> source;  // raw vertex per kept vertex
  for (int v = 0; v < n; ++v) {
    const bool is_dup = v < static_cast<int>(rep.size()) && rep[v] != v;
    if (!used[v] && !is_dup) {
      if (first_unref < 0) first_unref = v;
      ++unreferenced;
    }
    if (used[v] || (!is_dup && !options.drop_unreferenced)) {
      remap[v] = next++;
      positions.push_back(soup.positions[v]);
      source.push_back(origin[v]);
    }
  }
  if (unreferenced > 0 && options.drop_unreferenced)
    warnings.push_back({MeshWarningKind::UnreferencedVertices,
                        "dropped " + std::to_string(unreferenced) +
                            " vertices used by no face (first: " + soup.v(first_unref) + ")"});
  for (Tri& t : soup.tris)
    for (int c = 0; c < 3; ++c) t[c] = remap[t[c]];
  result.positions = std::move(positions);
  result.triangles = std::move(soup.tris);
  result.source = std::move(source);
  return result;
}

}  // namespace vfd::detail
