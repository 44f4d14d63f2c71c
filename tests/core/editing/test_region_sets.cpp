// FaceRegion's bit-set representation and the one-pass regionStructure,
// checked against straightforward mask and set computations on random face
// sets (word boundaries, holes, several components, pinched vertices).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <random>
#include <set>
#include <utility>

#include "core/edit_fixtures.hpp"
#include "core/random_field.hpp"
#include "vfd/core/analysis/poincare_index.hpp"
#include "vfd/core/editing/conley.hpp"
#include "vfd/core/editing/region.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/utilities/errors.hpp"

namespace vfd {
namespace {

std::vector<char> randomMask(int n, double p, std::mt19937& rng) {
  std::bernoulli_distribution in(p);
  std::vector<char> m(n);
  for (auto& c : m) c = in(rng);
  return m;
}

std::vector<int> membersOf(const std::vector<char>& m) {
  std::vector<int> out;
  for (int f = 0; f < static_cast<int>(m.size()); ++f)
    if (m[f]) out.push_back(f);
  return out;
}

TEST(FaceRegionSets, MatchAMaskModel) {
  std::mt19937 rng(5);
  for (int n : {1, 63, 64, 65, 1000}) {
    for (double p : {0.0, 0.1, 0.5, 1.0}) {
      const std::vector<char> ma = randomMask(n, p, rng), mb = randomMask(n, 0.5, rng);
      const FaceRegion a = FaceRegion::fromMask(ma), b = FaceRegion::fromMask(mb);
      ASSERT_EQ(a.numMeshFaces(), n);
      EXPECT_EQ(a.mask(), ma);
      EXPECT_EQ(a.faces(), membersOf(ma));
      for (int f = 0; f < n; ++f) EXPECT_EQ(a.contains(f), ma[f] != 0) << f;
      for (int i = 0; i < a.size(); ++i) EXPECT_EQ(a.indexOf(a.faces()[i]), i);
      std::vector<char> both(n), only(n), either(n);
      for (int f = 0; f < n; ++f) {
        both[f] = ma[f] && mb[f];
        only[f] = ma[f] && !mb[f];
        either[f] = ma[f] || mb[f];
      }
      EXPECT_EQ(a.intersection(b).faces(), membersOf(both));
      EXPECT_EQ(a.minus(b).faces(), membersOf(only));
      EXPECT_EQ(a.united(b).faces(), membersOf(either));
      EXPECT_EQ(a.united(b), FaceRegion::fromMask(either));
      // A face list in any order with duplicates gives the same region.
      std::vector<int> list = a.faces();
      list.insert(list.end(), a.faces().begin(), a.faces().end());
      std::shuffle(list.begin(), list.end(), rng);
      EXPECT_EQ(FaceRegion(n, list), a);
      // insert keeps the list sorted and every index current.
      FaceRegion c = a;
      std::vector<char> mc = ma;
      for (int k = 0; k < 5; ++k) {
        const int f = static_cast<int>(rng() % n);
        c.insert(f);
        mc[f] = 1;
      }
      EXPECT_EQ(c, FaceRegion::fromMask(mc));
      for (int i = 0; i < c.size(); ++i) EXPECT_EQ(c.indexOf(c.faces()[i]), i);
      // erase likewise.
      for (int k = 0; k < 5; ++k) {
        const int f = static_cast<int>(rng() % n);
        c.erase(f);
        mc[f] = 0;
      }
      EXPECT_EQ(c, FaceRegion::fromMask(mc));
      EXPECT_EQ(c.faces(), membersOf(mc));
      for (int i = 0; i < c.size(); ++i) EXPECT_EQ(c.indexOf(c.faces()[i]), i);
    }
  }
  EXPECT_THROW(FaceRegion(10, {3, 10}), InvalidInputError);
  EXPECT_THROW(FaceRegion(10, {-1}), InvalidInputError);
  EXPECT_FALSE(FaceRegion() == FaceRegion(10));
  EXPECT_EQ(FaceRegion(10), FaceRegion::fromMask(std::vector<char>(10, 0)));
}

// Straightforward facts of a face set: edge-connected components by BFS over
// a per-mesh-face label array, V, E (as sets of vertex pairs) and F per
// component and overall, pinched vertices from the boundary loops' tails.
struct Reference {
  std::vector<int> label;  // per mesh face, -1 outside
  int count = 0;
  std::vector<int> component_euler;
  int euler = 0;
  bool pinched = false;
};

Reference reference(const Mesh& mesh, const FaceRegion& region) {
  Reference r;
  r.label.assign(mesh.numFaces(), -1);
  for (int f0 : region.faces()) {
    if (r.label[f0] >= 0) continue;
    std::vector<int> stack{f0};
    r.label[f0] = r.count;
    while (!stack.empty()) {
      const int f = stack.back();
      stack.pop_back();
      for (int c = 0; c < 3; ++c) {
        const int g = mesh.adjacentFace(3 * f + c);
        if (g >= 0 && region.contains(g) && r.label[g] < 0) {
          r.label[g] = r.count;
          stack.push_back(g);
        }
      }
    }
    ++r.count;
  }
  auto euler = [&](int k) {
    std::set<int> v;
    std::set<std::pair<int, int>> e;
    int faces = 0;
    for (int f : region.faces()) {
      if (k >= 0 && r.label[f] != k) continue;
      ++faces;
      const auto& t = mesh.face(f);
      for (int c = 0; c < 3; ++c) {
        v.insert(t[c]);
        e.insert(std::minmax(t[c], t[(c + 1) % 3]));
      }
    }
    return static_cast<int>(v.size()) - static_cast<int>(e.size()) + faces;
  };
  for (int k = 0; k < r.count; ++k) r.component_euler.push_back(euler(k));
  r.euler = euler(-1);
  std::vector<int> starts(mesh.numVertices(), 0);
  for (const auto& loop : regionBoundaryLoops(mesh, region))
    for (int h : loop)
      if (++starts[mesh.tail(h)] > 1) r.pinched = true;
  return r;
}

// Random face sets with holes, islands and corner contacts: unions and
// differences of random disks, sprinkled with single faces.
FaceRegion randomRegion(const Mesh& mesh, double size, std::mt19937& rng) {
  std::uniform_real_distribution<double> at(0, size), rad(0.5, size / 4);
  FaceRegion r(mesh.numFaces());
  for (int k = 0; k < 3; ++k)
    r = r.united(regionFromSpec(mesh, test::disk(at(rng), at(rng), rad(rng))));
  r = r.minus(regionFromSpec(mesh, test::disk(at(rng), at(rng), rad(rng) / 2)));
  for (int k = 0; k < 4; ++k) r.insert(static_cast<int>(rng() % mesh.numFaces()));
  return r;
}

void expectStructureMatches(const Mesh& mesh, const FaceRegion& region, const VectorField& field) {
  const Reference ref = reference(mesh, region);
  const RegionStructure s = regionStructure(mesh, region);
  ASSERT_EQ(s.components.count, ref.count);
  ASSERT_EQ(s.components.label.size(), region.faces().size());
  for (int i = 0; i < region.size(); ++i)
    EXPECT_EQ(s.components.label[i], ref.label[region.faces()[i]]);
  EXPECT_EQ(s.component_euler, ref.component_euler);
  EXPECT_EQ(s.topology.components, ref.count);
  EXPECT_EQ(s.topology.euler, ref.euler);
  EXPECT_EQ(s.topology.pinched, ref.pinched);
  EXPECT_EQ(s.loops, regionBoundaryLoops(mesh, region));
  ASSERT_EQ(s.loop_component.size(), s.loops.size());
  for (size_t l = 0; l < s.loops.size(); ++l)
    for (int h : s.loops[l]) EXPECT_EQ(ref.label[Mesh::faceOf(h)], s.loop_component[l]);
  EXPECT_EQ(s.topology.boundary_loops, static_cast<int>(s.loops.size()));
  const RegionTopology t = regionTopology(mesh, region);
  EXPECT_EQ(t.simplyConnected(), s.topology.simplyConnected());
  const ConleyIndex a = conleyIndex(field, region), b = conleyIndex(field, region, s);
  for (int i = 0; i < 3; ++i) EXPECT_EQ(a.betti[i], b.betti[i]);
  const std::vector<int> keep_out =
      region.empty() ? std::vector<int>{} : std::vector<int>{region.faces().front()};
  EXPECT_EQ(fillHoles(mesh, region, s, keep_out), fillHoles(mesh, region, keep_out));
  const PoincareIndexResult idx = poincareIndices(field);
  for (BlockKind kind : {BlockKind::Trivial, BlockKind::Source}) {
    const ConleyCheck c1 = checkConleyConditions(field, idx, region, keep_out, kind);
    const ConleyCheck c2 = checkConleyConditions(field, idx, region, s, keep_out, kind);
    EXPECT_EQ(c1.ok, c2.ok);
    EXPECT_EQ(c1.reason, c2.reason);
  }
  // Each component on its own, as the shared structure labels it.
  for (int k = 0; k < ref.count; ++k) {
    const FaceRegion part = connectedComponent(mesh, region, [&] {
      for (int f : region.faces())
        if (ref.label[f] == k) return f;
      return -1;
    }());
    std::vector<int> want;
    for (int f : region.faces())
      if (ref.label[f] == k) want.push_back(f);
    EXPECT_EQ(part.faces(), want);
  }
}

TEST(FaceRegionSets, StructureMatchesDirectCountsOnAPlane) {
  auto mesh = test::grid(24, 24);
  const VectorField field = test::randomField(mesh, 3);
  std::mt19937 rng(9);
  for (int i = 0; i < 60; ++i) expectStructureMatches(*mesh, randomRegion(*mesh, 24, rng), field);
  expectStructureMatches(*mesh, FaceRegion(mesh->numFaces()), field);
  // A connected region's structure from the known single component.
  for (int i = 0; i < 20; ++i) {
    const FaceRegion r = randomRegion(*mesh, 24, rng);
    const FaceRegion c = connectedComponent(*mesh, r, r.faces()[r.size() / 2]);
    const RegionStructure known =
        regionStructure(*mesh, c, ComponentLabels{std::vector<int>(c.faces().size(), 0), 1});
    const RegionStructure found = regionStructure(*mesh, c);
    EXPECT_EQ(known.components.label, found.components.label);
    EXPECT_EQ(known.component_euler, found.component_euler);
    EXPECT_EQ(known.loops, found.loops);
    EXPECT_EQ(known.topology.euler, found.topology.euler);
    EXPECT_EQ(known.topology.pinched, found.topology.pinched);
    EXPECT_EQ(found.components.count, 1);
  }
  expectStructureMatches(*mesh, regionFromSpec(*mesh, RegionSpec{}), field);
}

TEST(FaceRegionSets, StructureMatchesDirectCountsOnASphere) {
  auto mesh = std::make_shared<const Mesh>(makeIcosphere(1.0, 2));
  const VectorField field = test::randomField(mesh, 4);
  std::mt19937 rng(2);
  for (int i = 0; i < 30; ++i) {
    FaceRegion r(mesh->numFaces());
    for (int k = 0; k < 3; ++k) {
      RegionSpec d;
      d.kind = RegionSpec::Kind::Disk;
      d.center = mesh->position(static_cast<int>(rng() % mesh->numVertices()));
      d.radius = 0.2 + 0.1 * (rng() % 8);
      r = k == 2 ? r.minus(regionFromSpec(*mesh, d)) : r.united(regionFromSpec(*mesh, d));
    }
    expectStructureMatches(*mesh, r, field);
  }
}

// The planar disk test with its division-free reject, against the centroid
// test on every face: integer grid coordinates put many centroids exactly on
// the circles, and the scales range from tiny to large coordinates.
TEST(FaceRegionSets, PlanarDisksMatchTheCentroidTest) {
  std::mt19937 rng(6);
  for (double scale : {1e-6, 1.0, 3.0, 1e5}) {
    const Mesh mesh = makePlaneGrid(24 * scale, 18 * scale, 24, 18);
    std::uniform_real_distribution<double> at(-4 * scale, 28 * scale);
    for (int k = 0; k < 40; ++k) {
      std::vector<Vec3> centres;
      const int n = 1 + k % 3;
      for (int i = 0; i < n; ++i)
        centres.emplace_back(k % 2 ? std::round(at(rng)) : at(rng), at(rng), 0.0);
      const double radius = k % 4 == 0 ? std::sqrt(2.0 + k % 7) * scale : std::abs(at(rng)) / 3;
      std::vector<int> want;
      for (int f = 0; f < mesh.numFaces(); ++f) {
        const auto& t = mesh.face(f);
        const Vec3 c = (mesh.position(t[0]) + mesh.position(t[1]) + mesh.position(t[2])) / 3.0;
        for (const Vec3& o : centres) {
          const double dx = c.x() - o.x(), dy = c.y() - o.y();
          if (dx * dx + dy * dy <= radius * radius) {
            want.push_back(f);
            break;
          }
        }
      }
      EXPECT_EQ(planarDiskFaces(mesh, centres, radius).faces(), want) << scale << " " << k;
    }
    EXPECT_TRUE(planarDiskFaces(mesh, {Vec3(12 * scale, 9 * scale, 0)}, 0.0).empty());
    // The grid visits only the cells about the disks; the same triangles
    // built generically are scanned face by face: the same faces either way,
    // for disks inside, across and outside the domain and an infinite one.
    ASSERT_EQ(mesh.gridCells(), Eigen::Vector2i(24, 18));
    const Mesh generic(mesh.positions(), mesh.faces());
    ASSERT_EQ(generic.gridCells(), Eigen::Vector2i(0, 0));
    for (const double r : {0.3, 2.5, 40.0, std::numeric_limits<double>::infinity()})
      for (const Vec3& c : {Vec3(0, 0, 0), Vec3(11.5, 4.25, 0), Vec3(-30, 9, 0), Vec3(24, 18, 0)}) {
        const std::vector<Vec3> centres{scale * c, scale * (c + Vec3(3, 1, 0))};
        EXPECT_EQ(planarDiskFaces(mesh, centres, scale * r).faces(),
                  planarDiskFaces(generic, centres, scale * r).faces())
            << scale << " " << r << " " << c.transpose();
      }
  }
}

// Surface disks stop their edge-path search past three radii and test only
// the faces around the vertices it reached; the faces are those of the full
// search (here a plain Dijkstra over every vertex), on closed and open meshes.
TEST(FaceRegionSets, SurfaceDisksMatchTheFullSearch) {
  std::mt19937 rng(8);
  for (const Mesh& mesh :
       {makeIcosphere(1.0, 3), makeTorus(1.0, 0.3, 40, 16), makeOpenCylinder(1.0, 2.0, 24, 8)}) {
    for (int k = 0; k < 12; ++k) {
      const int src = static_cast<int>(rng() % mesh.numVertices());
      RegionSpec d;
      d.kind = RegionSpec::Kind::Disk;
      d.center = mesh.position(src);
      d.radius = 0.05 + 0.15 * k;
      std::vector<double> dist(mesh.numVertices(), std::numeric_limits<double>::infinity());
      std::vector<char> done(mesh.numVertices(), 0);
      dist[src] = 0;
      for (int it = 0; it < mesh.numVertices(); ++it) {
        int v = -1;
        for (int w = 0; w < mesh.numVertices(); ++w)
          if (!done[w] && (v < 0 || dist[w] < dist[v])) v = w;
        done[v] = 1;
        for (int h : mesh.outgoing(v))
          for (int w : {mesh.head(h), mesh.tail(Mesh::prev(h))})
            dist[w] = std::min(dist[w], dist[v] + (mesh.position(w) - mesh.position(v)).norm());
      }
      std::vector<int> want;
      for (int f = 0; f < mesh.numFaces(); ++f) {
        const auto& t = mesh.face(f);
        if ((dist[t[0]] + dist[t[1]] + dist[t[2]]) / 3.0 <= d.radius) want.push_back(f);
      }
      EXPECT_EQ(regionFromSpec(mesh, d).faces(), want) << k;
    }
  }
}

// Vertex sets and dilation over the region's faces only, against scans of
// every vertex and every face.
TEST(FaceRegionSets, VerticesAndDilationMatchFullScans) {
  auto mesh = test::grid(16, 16);
  std::mt19937 rng(4);
  for (int i = 0; i < 30; ++i) {
    const FaceRegion r = randomRegion(*mesh, 16, rng);
    std::vector<char> in_vertex(mesh->numVertices(), 0);
    for (int f : r.faces())
      for (int c = 0; c < 3; ++c) in_vertex[mesh->face(f)[c]] = 1;
    std::vector<int> verts, interior;
    for (int v = 0; v < mesh->numVertices(); ++v) {
      if (!in_vertex[v]) continue;
      verts.push_back(v);
      bool all = !mesh->isBoundaryVertex(v);
      for (int h : mesh->outgoing(v)) all = all && r.contains(Mesh::faceOf(h));
      if (all) interior.push_back(v);
    }
    EXPECT_EQ(regionVertices(*mesh, r), verts);
    EXPECT_EQ(interiorVertices(*mesh, r), interior);
    std::vector<char> grown = r.mask();
    for (int f = 0; f < mesh->numFaces(); ++f)
      for (int c = 0; c < 3; ++c)
        if (in_vertex[mesh->face(f)[c]]) grown[f] = 1;
    EXPECT_EQ(dilate(*mesh, r, 1), FaceRegion::fromMask(grown));
  }
}

}  // namespace
}  // namespace vfd
