// loadMesh: read the file, then repair and check the polygon soup step by step
// (each step reports what it found) before building the Mesh. savePly.
#include "vfd/core/mesh_io.hpp"

#include <Eigen/Geometry>
#include <algorithm>
#include <array>
#include <bit>
#include <charconv>
#include <limits>
#include <cstring>
#include <fstream>
#include <numeric>
#include <sstream>
#include <unordered_map>

#include "mesh_io_internal.hpp"
#include "vfd/core/atomic_file.hpp"

namespace vfd {

namespace fs = std::filesystem;

const char* toString(MeshWarningKind kind) {
  switch (kind) {
    case MeshWarningKind::WeldedVertices: return "welded-vertices";
    case MeshWarningKind::RepeatedVertexFace: return "repeated-vertex-face";
    case MeshWarningKind::ZeroAreaFace: return "zero-area-face";
    case MeshWarningKind::DuplicateFace: return "duplicate-face";
    case MeshWarningKind::Reoriented: return "reoriented";
    case MeshWarningKind::InsideOut: return "inside-out";
    case MeshWarningKind::NonManifoldVertex: return "non-manifold-vertex";
    case MeshWarningKind::UnreferencedVertices: return "unreferenced-vertices";
    case MeshWarningKind::MultipleComponents: return "multiple-components";
  }
  return "unknown";
}

bool MeshLoadResult::has(MeshWarningKind kind) const {
  return std::any_of(warnings.begin(), warnings.end(),
                     [kind](const MeshWarning& w) { return w.kind == kind; });
}

namespace {

using detail::RawMesh;
using Tri = Eigen::Vector3i;

std::string readFile(const fs::path& path) {
  std::error_code ec;
  if (!fs::exists(path, ec)) throw IoError(path.string() + ": no such file");
  if (fs::is_directory(path, ec)) throw IoError(path.string() + ": is a folder, not a mesh file");
  std::ifstream in(path, std::ios::binary);
  if (!in) throw IoError(path.string() + ": cannot open for reading");
  std::string data;
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size > 0) {
    data.resize(static_cast<std::size_t>(size));
    in.seekg(0, std::ios::beg);
    in.read(data.data(), size);
  }
  if (!in) throw IoError(path.string() + ": read error");
  return data;
}

enum class FileFormat { Obj, Ply, Off };

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

FileFormat detectFormat(const fs::path& path, std::string_view data) {
  const std::string ext = lower(path.extension().string());
  if (ext == ".obj") return FileFormat::Obj;
  if (ext == ".ply") return FileFormat::Ply;
  if (ext == ".off") return FileFormat::Off;
  if (data.substr(0, 4) == "ply\n" || data.substr(0, 5) == "ply\r\n") return FileFormat::Ply;
  std::string_view probe = data.substr(0, 64);
  const std::string_view first = detail::nextToken(probe);
  if (first.size() >= 3 && first.substr(first.size() - 3) == "OFF") return FileFormat::Off;
  if (first == "v" || first == "#" || first == "o" || first == "g" || first == "mtllib")
    return FileFormat::Obj;
  throw IoError(path.string() + ": unknown mesh format (expected .obj, .ply or .off)");
}

// ---- repair steps. Vertex and face numbers in messages are the file's.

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
    s << bad << " of " << raw.positions.size() << " vertices have NaN/inf coordinates (first: vertex "
      << first + raw.index_base << " = " << p.x() << " " << p.y() << " " << p.z() << ")";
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
    throw InvalidInputError(std::to_string(small) + " faces have fewer than 3 vertices (first: face " +
                            std::to_string(first_small + raw.index_base) + " with " +
                            std::to_string(small_size) + ")");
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
  auto bits = [](double d) { return std::bit_cast<std::uint64_t>(d == 0.0 ? 0.0 : d); };  // -0 == +0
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
                        "welded " + std::to_string(merged) + " vertices at duplicate positions (first: " +
                            s.v(first) + " onto " + s.v(rep[first]) + ")"});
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
  std::vector<int> poly, file_poly;
  for (int p = 0; p < raw.numPolygons(); ++p) {
    poly.clear();
    file_poly.clear();
    for (std::int64_t k = raw.offsets[p]; k < raw.offsets[p + 1]; ++k) {
      file_poly.push_back(static_cast<int>(raw.indices[k]));
      poly.push_back(rep[file_poly.back()]);
    }
    std::vector<int> sorted = poly;
    std::sort(sorted.begin(), sorted.end());
    if (std::adjacent_find(sorted.begin(), sorted.end()) != sorted.end()) {
      if (first_repeated < 0) first_repeated = p;
      ++repeated;
      continue;
    }
    for (std::size_t k = 1; k + 1 < poly.size(); ++k) {
      const Vec3 &a = s.positions[poly[0]], &b = s.positions[poly[k]], &c = s.positions[poly[k + 1]];
      const double longest = std::max({(b - a).squaredNorm(), (c - b).squaredNorm(), (a - c).squaredNorm()});
      if ((b - a).cross(c - a).norm() <= options.zero_area_tolerance * longest) {
        if (first_zero < 0) first_zero = p;
        ++zero;
        continue;
      }
      s.tris.emplace_back(poly[0], poly[k], poly[k + 1]);
      s.file_tris.emplace_back(file_poly[0], file_poly[k], file_poly[k + 1]);
      s.source_face.push_back(p);
    }
  }
  if (repeated > 0)
    warnings.push_back({MeshWarningKind::RepeatedVertexFace,
                        "dropped " + std::to_string(repeated) + " faces that repeat a vertex (first: " +
                            s.f(first_repeated) + ")"});
  if (zero > 0)
    warnings.push_back({MeshWarningKind::ZeroAreaFace, "dropped " + std::to_string(zero) +
                                                           " zero-area triangles (first: from " +
                                                           s.f(first_zero) + ")"});
  return s;
}

void dropDuplicates(Soup& s, std::vector<MeshWarning>& warnings) {
  struct Hash {
    std::size_t operator()(const std::array<int, 3>& k) const {
      return static_cast<std::size_t>((static_cast<std::uint64_t>(k[0]) * 0x9E3779B97F4A7C15ull) ^
                                      (static_cast<std::uint64_t>(k[1]) * 0xC2B2AE3D27D4EB4Full) ^
                                      (static_cast<std::uint64_t>(k[2]) * 0x165667B19E3779F9ull));
    }
  };
  std::unordered_map<std::array<int, 3>, int, Hash> seen;
  seen.reserve(s.tris.size() * 2);
  int dropped = 0, first = -1, first_of = -1;
  std::size_t out = 0;
  for (std::size_t t = 0; t < s.tris.size(); ++t) {
    std::array<int, 3> k{s.tris[t][0], s.tris[t][1], s.tris[t][2]};
    std::sort(k.begin(), k.end());
    auto [it, inserted] = seen.emplace(k, s.source_face[t]);
    if (!inserted) {
      if (first < 0) first = s.source_face[t], first_of = it->second;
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
                        "dropped " + std::to_string(dropped) + " duplicate faces (first: " + s.f(first) +
                            " repeats " + s.f(first_of) + ")"});
}

// Undirected edges with the triangles (and corners) that use them.
struct EdgeUse {
  int t0 = -1, c0 = -1, t1 = -1, c1 = -1, count = 0;
};

std::unordered_map<std::uint64_t, EdgeUse> collectEdges(const Soup& s) {
  std::unordered_map<std::uint64_t, EdgeUse> edges;
  edges.reserve(s.tris.size() * 3);
  for (int t = 0; t < static_cast<int>(s.tris.size()); ++t)
    for (int c = 0; c < 3; ++c) {
      const auto a = static_cast<std::uint32_t>(s.tris[t][c]);
      const auto b = static_cast<std::uint32_t>(s.tris[t][(c + 1) % 3]);
      const std::uint64_t key = (static_cast<std::uint64_t>(std::min(a, b)) << 32) | std::max(a, b);
      EdgeUse& e = edges[key];
      if (e.count == 0) e.t0 = t, e.c0 = c;
      else if (e.count == 1) e.t1 = t, e.c1 = c;
      ++e.count;
    }
  return edges;
}

void checkManifoldEdges(const Soup& s, const std::unordered_map<std::uint64_t, EdgeUse>& edges) {
  int bad = 0;
  std::uint64_t first = 0;
  int first_count = 0;
  for (const auto& [key, e] : edges)
    if (e.count > 2) {
      if (bad == 0 || key < first) first = key, first_count = e.count;
      ++bad;
    }
  if (bad > 0)
    throw InvalidInputError(std::to_string(bad) + " non-manifold edges (first: edge between " +
                            s.v(static_cast<std::int64_t>(first >> 32)) + " and " +
                            s.v(static_cast<std::int64_t>(first & 0xffffffffu)) + " is used by " +
                            std::to_string(first_count) + " faces)");
}

// Orients each edge-connected component consistently by BFS (flipping the
// smaller part), optionally turns closed inward-wound components outwards, and
// reports the number of components.
int orient(Soup& s, const std::unordered_map<std::uint64_t, EdgeUse>& edges,
           const MeshLoadOptions& options, std::vector<MeshWarning>& warnings) {
  const int m = static_cast<int>(s.tris.size());
  // Triangle adjacency through manifold interior edges: (neighbour, same direction?).
  std::vector<std::array<int, 3>> nb(m, {-1, -1, -1});
  std::vector<std::array<char, 3>> same(m, {0, 0, 0});
  for (const auto& [key, e] : edges) {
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
          throw InvalidInputError("non-orientable surface: the component containing " +
                                  s.f(s.source_face[seed]) +
                                  " cannot be oriented consistently (conflict at " +
                                  s.f(s.source_face[u]) + ")");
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
                            " faces to agree with their neighbours (first: " + s.f(first_flipped) + ")"});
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
  std::vector<int> start(n + 1, 0);
  for (const Tri& t : s.tris)
    for (int c = 0; c < 3; ++c) ++start[t[c] + 1];
  std::partial_sum(start.begin(), start.end(), start.begin());
  std::vector<int> corner(3 * static_cast<std::size_t>(m));
  std::vector<int> fill(start.begin(), start.end() - 1);
  for (int t = 0; t < m; ++t)
    for (int c = 0; c < 3; ++c) corner[fill[s.tris[t][c]]++] = 3 * t + c;

  std::vector<int> origin(n);
  std::iota(origin.begin(), origin.end(), 0);
  int split = 0, first = -1, first_fans = 0;
  std::vector<int> parent, fan_of, fan_file;
  std::unordered_map<int, int> other_seen, fan_index;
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
    other_seen.clear();
    for (int k = b; k < e; ++k) {
      const int t = corner[k] / 3, c = corner[k] % 3;
      for (int w : {s.tris[t][(c + 1) % 3], s.tris[t][(c + 2) % 3]}) {
        auto [it, inserted] = other_seen.emplace(w, k - b);
        if (!inserted) parent[root(k - b)] = root(it->second);
      }
    }
    fan_index.clear();
    fan_of.assign(e - b, 0);
    for (int k = b; k < e; ++k)
      fan_of[k - b] = fan_index.emplace(root(k - b), static_cast<int>(fan_index.size())).first->second;
    const int fans = static_cast<int>(fan_index.size());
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

MeshLoadResult loadMesh(const fs::path& path, const MeshLoadOptions& options) {
  const std::string name = path.string();
  const std::string data = readFile(path);
  MeshLoadResult result;
  try {
    std::string_view probe = data;
    if (detail::nextToken(probe).empty()) throw InvalidInputError("empty file");
    RawMesh raw;
    switch (detectFormat(path, data)) {
      case FileFormat::Obj: raw = detail::readObj(data); break;
      case FileFormat::Ply: raw = detail::readPly(data); break;
      case FileFormat::Off: raw = detail::readOff(data); break;
    }
    if (raw.positions.empty() && raw.numPolygons() == 0) throw InvalidInputError("no vertices and no faces");
    if (raw.numPolygons() == 0)
      throw InvalidInputError("no faces (" + std::to_string(raw.positions.size()) + " vertices)");
    if (raw.positions.size() > static_cast<std::size_t>(std::numeric_limits<int>::max() / 4))
      throw InvalidInputError("too many vertices (" + std::to_string(raw.positions.size()) + ")");
    checkCoordinates(raw);
    checkIndices(raw);
    auto& warnings = result.warnings;
    const std::vector<int> rep = weld(raw, options.weld);
    Soup soup = triangulate(raw, rep, options, warnings);
    dropDuplicates(soup, warnings);
    if (soup.tris.empty())
      throw InvalidInputError("no usable faces left (all " + std::to_string(raw.numPolygons()) +
                              " are degenerate)");
    const auto edges = collectEdges(soup);
    checkManifoldEdges(soup, edges);
    const int components = orient(soup, edges, options, warnings);
    std::vector<char> unwelded(raw.positions.size(), 0);
    std::vector<int> origin = splitNonManifoldVertices(soup, unwelded, warnings);
    reportWelds(soup, rep, unwelded, warnings);
    if (components > 1)
      warnings.push_back({MeshWarningKind::MultipleComponents,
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
                          "dropped " + std::to_string(unreferenced) + " vertices used by no face (first: " +
                              soup.v(first_unref) + ")"});
    for (Tri& t : soup.tris)
      for (int c = 0; c < 3; ++c) t[c] = remap[t[c]];
    if (!raw.vectors.empty())
      for (int v : source) result.vectors.push_back(raw.vectors[v]);
    if (!raw.colors.empty())
      for (int v : source) result.colors.push_back(raw.colors[v]);
    result.mesh = Mesh(std::move(positions), std::move(soup.tris), options.build);
  } catch (const InvalidInputError& e) {
    throw InvalidInputError(name + ": " + e.what());
  } catch (const IoError& e) {
    const std::string what = e.what();
    if (what.rfind(name, 0) == 0) throw;
    throw IoError(name + ": " + what);
  }
  return result;
}

// ---- PLY writer

namespace {

template <class T>
void putLE(std::string& out, T v) {
  char b[sizeof(T)];
  std::memcpy(b, &v, sizeof(T));
  if constexpr (std::endian::native == std::endian::big) std::reverse(b, b + sizeof(T));
  out.append(b, sizeof(T));
}

void appendDouble(std::string& out, double v) {
  char buf[32];
  const auto [ptr, ec] = std::to_chars(buf, buf + sizeof buf, v);  // shortest round-trip form
  out.append(buf, ptr);
}

}  // namespace

void savePly(const fs::path& path, const Mesh& mesh, const SavePlyOptions& options) {
  const std::size_t n = static_cast<std::size_t>(mesh.numVertices());
  if (!options.vectors.empty() && options.vectors.size() != n)
    throw InvalidInputError(path.string() + ": " + std::to_string(options.vectors.size()) +
                            " vectors for " + std::to_string(n) + " vertices");
  if (!options.colors.empty() && options.colors.size() != n)
    throw InvalidInputError(path.string() + ": " + std::to_string(options.colors.size()) +
                            " colours for " + std::to_string(n) + " vertices");
  const bool vec = !options.vectors.empty(), col = !options.colors.empty();
  std::string out;
  out += "ply\nformat ";
  out += options.binary ? "binary_little_endian" : "ascii";
  out += " 1.0\ncomment vfdesign\nelement vertex " + std::to_string(n) +
         "\nproperty double x\nproperty double y\nproperty double z\n";
  if (vec) out += "property double vx\nproperty double vy\nproperty double vz\n";
  if (col) out += "property uchar red\nproperty uchar green\nproperty uchar blue\n";
  out += "element face " + std::to_string(mesh.numFaces()) +
         "\nproperty list uchar int vertex_indices\nend_header\n";
  out.reserve(out.size() + n * (24 + (vec ? 24 : 0) + (col ? 3 : 0)) +
              static_cast<std::size_t>(mesh.numFaces()) * 13);
  for (std::size_t v = 0; v < n; ++v) {
    const Vec3& p = mesh.position(static_cast<int>(v));
    if (options.binary) {
      for (int k = 0; k < 3; ++k) putLE(out, p[k]);
      if (vec)
        for (int k = 0; k < 3; ++k) putLE(out, options.vectors[v][k]);
      if (col) out.append(reinterpret_cast<const char*>(options.colors[v].data()), 3);
    } else {
      for (int k = 0; k < 3; ++k) {
        if (k) out += ' ';
        appendDouble(out, p[k]);
      }
      if (vec)
        for (int k = 0; k < 3; ++k) {
          out += ' ';
          appendDouble(out, options.vectors[v][k]);
        }
      if (col)
        for (int k = 0; k < 3; ++k) out += ' ' + std::to_string(options.colors[v][k]);
      out += '\n';
    }
  }
  for (int f = 0; f < mesh.numFaces(); ++f) {
    const Tri& t = mesh.face(f);
    if (options.binary) {
      out += static_cast<char>(3);
      for (int c = 0; c < 3; ++c) putLE<std::int32_t>(out, t[c]);
    } else {
      out += "3 " + std::to_string(t[0]) + ' ' + std::to_string(t[1]) + ' ' + std::to_string(t[2]) + '\n';
    }
  }
  writeAtomically(path, [&](const fs::path& tmp) {
    std::ofstream file(tmp, std::ios::binary);
    file.write(out.data(), static_cast<std::streamsize>(out.size()));
    file.close();
    if (!file) throw IoError(path.string() + ": cannot write");
  });
}

}  // namespace vfd
