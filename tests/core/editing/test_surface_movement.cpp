// Singularity movement on curved meshes (paper §5.3.2 with §6): sources,
// sinks and centers move through a rotation, saddles through a reflection in
// a disk about them and the target.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>

#include "core/edit_fixtures.hpp"
#include "vfd/core/analysis/poincare_index.hpp"
#include "vfd/core/analysis/singularities.hpp"
#include "vfd/core/document/design_field.hpp"
#include "vfd/core/document/edits.hpp"
#include "vfd/core/editing/cancellation.hpp"
#include "vfd/core/editing/movement.hpp"
#include "vfd/core/field/elements.hpp"
#include "vfd/core/field/surface_basis.hpp"
#include "vfd/core/geodesics/polar_map.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/mesh/io/mesh_io.hpp"
#include "vfd/core/mesh/subdivision.hpp"
#include "vfd/core/utilities/errors.hpp"

namespace vfd {
namespace {

struct Placed {
  ElementType type;
  Vec3 at;  // snapped to the surface
};

VectorField surfaceField(const std::shared_ptr<const Mesh>& mesh, const std::vector<Placed>& els,
                         double decay) {
  const PolarMapper mapper(mesh);
  std::vector<SurfaceElement> elements;
  for (const Placed& p : els) {
    SurfaceElement e;
    e.at = closestSurfacePoint(*mesh, p.at);
    e.matrix = elementMatrix(p.type, 1.0);
    e.decay = decay;
    elements.push_back(e);
  }
  return surfaceDesignField(mapper, elements);
}

// The guarantees of a successful movement of singularity `which` to the
// surface point nearest `target` (see movement.hpp).
void expectMovedOnSurface(const VectorField& before, const std::vector<Singularity>& sb, int which,
                          const Vec3& target, const TopologicalEditResult& e) {
  ASSERT_TRUE(e.ok) << e.message;
  const Mesh& m = before.mesh();
  const SurfacePoint snapped = closestSurfacePoint(m, target);
  const int T = snapped.face;
  const std::vector<Singularity> sa = findSingularities(e.field);
  ASSERT_EQ(sa.size(), sb.size());
  EXPECT_TRUE(e.region.contains(sb[which].point.face));
  EXPECT_TRUE(e.region.contains(T));
  int in_t = 0;
  for (const auto& s : sa) {
    if (s.point.face == T) {
      ++in_t;
      // The original type, or another of its Conley class, said in arrived_as.
      if (s.type == sb[which].type) {
        EXPECT_FALSE(e.arrived_as.has_value());
      } else {
        EXPECT_EQ(conleyClass(s.type), conleyClass(sb[which].type)) << toString(s.type);
        EXPECT_TRUE(e.arrived_as && *e.arrived_as == s.type);
      }
      EXPECT_EQ(s.index, sb[which].index);
      // At the snapped target, or, when that is within target_margin
      // (barycentric) of T's boundary, pulled towards T's centroid just far
      // enough to be target_margin inside.
      const double margin = MoveOptions{}.target_margin;
      if (snapped.bary.minCoeff() >= margin) {
        EXPECT_NEAR((s.position - snapped.position(m)).norm(), 0, 1e-9 * m.meanEdgeLength());
      } else {
        EXPECT_NEAR(s.point.bary.minCoeff(), margin, 1e-9);
        const Vec3 centroid = SurfacePoint{T}.position(m);
        const Vec3 pull = centroid - snapped.position(m);
        const Vec3 got = s.position - snapped.position(m);
        EXPECT_NEAR(got.cross(pull).norm(), 0, 1e-9 * pull.squaredNorm());  // along the pull
        EXPECT_GT(got.dot(pull), 0);
        EXPECT_LT(got.norm(), pull.norm());
      }
    } else {
      // No other singularity in the region.
      EXPECT_FALSE(e.region.contains(s.point.face)) << s.point.face;
    }
  }
  EXPECT_EQ(in_t, 1);
  // Every other singularity keeps its face, type and position.
  for (int i = 0; i < static_cast<int>(sb.size()); ++i) {
    if (i == which) continue;
    const int j = nearestSingularity(sa, sb[i].position);
    EXPECT_EQ(sa[j].point.face, sb[i].point.face);
    EXPECT_EQ(sa[j].type, sb[i].type);
    EXPECT_NEAR((sa[j].position - sb[i].position).norm(), 0, 1e-12);
  }
  // Only the changed vertices changed, all of them inside the region.
  std::vector<char> changed(before.size(), 0);
  for (int v : e.changed_vertices) changed[v] = 1;
  const std::vector<int> inside = regionVertices(m, e.region);
  for (int v : e.changed_vertices) EXPECT_TRUE(std::binary_search(inside.begin(), inside.end(), v));
  for (int v = 0; v < before.size(); ++v)
    if (!changed[v]) {
      ASSERT_EQ(e.field.value(v), before.value(v)) << v;
    }
  // The index sum is kept (Poincaré-Hopf: the Euler characteristic on a
  // closed surface).
  const int sum = poincareIndices(e.field).index_sum;
  EXPECT_EQ(sum, poincareIndices(before).index_sum);
  if (m.boundaryLoops().empty()) {
    EXPECT_EQ(sum, m.eulerCharacteristic());
  }
}

// A point `edges` mean edge lengths from p in the tangent plane of face f,
// in direction k of 8 (45 degrees apart); moveSingularity snaps it.
Vec3 tangentTarget(const Mesh& m, int f, const Vec3& p, double edges, int k) {
  const Vec3 n = m.faceNormal(f);
  const Vec3 t1 = n.unitOrthogonal(), t2 = n.cross(t1);
  const double a = k * std::numbers::pi / 4;
  return p + edges * m.meanEdgeLength() * (std::cos(a) * t1 + std::sin(a) * t2);
}

// One element of each kind on a unit icosphere (2562 vertices, every vertex
// non-Euclidean): the field has these four singularities and one more
// source-saddle pair where the elements' fields meet.
struct Sphere {
  std::shared_ptr<const Mesh> mesh = std::make_shared<const Mesh>(makeIcosphere(1.0, 4));
  VectorField field = surfaceField(mesh,
                                   {{ElementType::Source, Vec3(0, 0, 1)},
                                    {ElementType::Sink, Vec3(0, 0, -1)},
                                    {ElementType::CcwCenter, Vec3(1, 0, 0)},
                                    {ElementType::Saddle, Vec3(0, 1, 0)}},
                                   3.0);
  std::vector<Singularity> sings = findSingularities(field);
  Sphere() { EXPECT_EQ(sings.size(), 6u); }
  int at(const Vec3& p, SingularityType type) const {
    const int i = nearestSingularity(sings, p);
    EXPECT_EQ(sings[i].type, type);
    EXPECT_LT((sings[i].position - p).norm(), 0.01);
    return i;
  }
};

const Sphere& sphere() {
  static const Sphere s;
  return s;
}

TEST(SurfaceMovement, SourceSinkCenterAndSaddleOnAnIcosphere) {
  const Sphere& sp = sphere();
  ASSERT_EQ(poincareIndices(sp.field).index_sum, 2);
  const int src = sp.at(Vec3(0, 0, 1), SingularityType::Source);
  const int snk = sp.at(Vec3(0, 0, -1), SingularityType::Sink);
  const int cen = sp.at(Vec3(1, 0, 0), SingularityType::CcwCenter);
  const int sad = sp.at(Vec3(0, 1, 0), SingularityType::Saddle);
  // About 0.25 (3.3 mean edges) from each.
  const Vec3 t_src(0.25, 0.1, 1), t_snk(-0.2, 0.15, -1), t_cen(1, 0.2, 0.15), t_sad(0.2, 1, -0.1);
  const TopologicalEditResult a = moveSingularity(sp.field, sp.sings, src, t_src);
  expectMovedOnSurface(sp.field, sp.sings, src, t_src, a);
  EXPECT_FALSE(a.reflected);
  EXPECT_LT(std::abs(a.rotation), 0.1);
  const TopologicalEditResult b = moveSingularity(sp.field, sp.sings, snk, t_snk);
  expectMovedOnSurface(sp.field, sp.sings, snk, t_snk, b);
  EXPECT_NEAR(std::abs(b.rotation), std::numbers::pi, 0.1);  // a half turn
  const TopologicalEditResult c = moveSingularity(sp.field, sp.sings, cen, t_cen);
  expectMovedOnSurface(sp.field, sp.sings, cen, t_cen, c);
  EXPECT_NEAR(c.rotation, -std::numbers::pi / 2, 0.1);  // a quarter turn
  // The saddle: reflected in a disk about it and the target (Fig. 12).
  const TopologicalEditResult d = moveSingularity(sp.field, sp.sings, sad, t_sad);
  expectMovedOnSurface(sp.field, sp.sings, sad, t_sad, d);
  EXPECT_TRUE(d.reflected);
  // A region around the pair, not the whole sphere.
  for (const TopologicalEditResult* e : {&a, &b, &c, &d}) {
    EXPECT_GT(e->region.size(), 30);
    EXPECT_LT(e->region.size(), sp.mesh->numFaces() / 10);
  }
}

// Every singularity of the scene moved 2.5 and 4 edges in 8 directions: the
// success rate is reported and must be high (a move fails where the block
// would hold a neighbour), and every success keeps the guarantees.
TEST(SurfaceMovement, IcosphereInEveryDirection) {
  const Sphere& sp = sphere();
  const Mesh& m = *sp.mesh;
  int ok = 0, tried = 0;
  for (const Singularity& s : sp.sings) {
    for (double edges : {2.5, 4.0}) {
      for (int k = 0; k < 8; ++k) {
        const Vec3 target = tangentTarget(m, s.point.face, s.position, edges, k);
        SCOPED_TRACE(testing::Message()
                     << toString(s.type) << " " << edges << " edges, direction " << k);
        const TopologicalEditResult e = moveSingularity(sp.field, sp.sings, s.id, target);
        ++tried;
        if (!e.ok) continue;
        ++ok;
        expectMovedOnSurface(sp.field, sp.sings, s.id, target, e);
      }
    }
  }
  std::printf("surface movement on an icosphere: %d of %d moves succeeded\n", ok, tried);
  EXPECT_GE(ok, tried * 9 / 10);
}

// A lone singularity of each kind (with the partner the sphere forces on it)
// moves 2, 4 and 6 edges in every direction.
TEST(SurfaceMovement, LoneSingularitiesInEveryDirection) {
  const std::shared_ptr<const Mesh> mesh = sphere().mesh;
  const Mesh& m = *mesh;
  int moved = 0, tried = 0;
  for (ElementType t : {ElementType::Source, ElementType::CcwCenter, ElementType::Saddle}) {
    std::vector<Placed> els{{t, Vec3(1, 0, 0)}};
    if (t == ElementType::Saddle) els.push_back({ElementType::Source, Vec3(-1, 0, 0)});
    const VectorField f = surfaceField(mesh, els, 1.0);
    const auto s = findSingularities(f);
    const int i = nearestSingularity(s, Vec3(1, 0, 0));
    ASSERT_EQ(s[i].index, t == ElementType::Saddle ? -1 : 1);
    for (double edges : {2.0, 4.0, 6.0}) {
      for (int k = 0; k < 8; ++k) {
        SCOPED_TRACE(testing::Message()
                     << toString(t) << " " << edges << " edges, direction " << k);
        const Vec3 target = tangentTarget(m, s[i].point.face, s[i].position, edges, k);
        const TopologicalEditResult e = moveSingularity(f, s, i, target);
        ++tried;
        moved += e.ok;
        expectMovedOnSurface(f, s, i, target, e);
      }
    }
  }
  EXPECT_EQ(moved, tried);
}

// A bundled mesh as loaded (faces with up to three non-Euclidean vertices:
// T's zero is placed by the Newton fallback of the nonlinear search) and
// after one level of the paper's 4-fold subdivision (one non-Euclidean vertex
// per face: the paper's search along rays): a saddle and an attracting focus
// move 3 edges in every direction.
TEST(SurfaceMovement, BunnyRawAndSubdivided) {
  const Mesh base = loadMesh(std::string(VFD_SOURCE_DIR) + "/meshes/bunny_small.obj").mesh;
  for (int level : {0, 1}) {
    SCOPED_TRACE(testing::Message() << "subdivision level " << level);
    auto mesh = std::make_shared<const Mesh>(subdivide(base, level).mesh);
    const Mesh& m = *mesh;
    ASSERT_EQ(m.eulerCharacteristic(), 2);
    const Vec3 lo = m.bboxMin(), hi = m.bboxMax();
    auto at = [&](double a, double b, double c) {
      return closestSurfacePoint(m, Vec3(lo + Vec3(a, b, c).cwiseProduct(hi - lo))).position(m);
    };
    const VectorField f = surfaceField(mesh,
                                       {{ElementType::Source, at(0.5, 0.9, 0.5)},
                                        {ElementType::Sink, at(0.2, 0.2, 0.5)},
                                        {ElementType::CcwCenter, at(0.8, 0.3, 0.5)},
                                        {ElementType::Saddle, at(0.5, 0.5, 1.0)}},
                                       defaultDecay(m.bboxDiagonal()));
    const auto s = findSingularities(f);
    ASSERT_EQ(poincareIndices(f).index_sum, 2);
    const int sad = nearestSingularity(s, at(0.5, 0.5, 1.0));
    ASSERT_EQ(s[sad].type, SingularityType::Saddle);
    const int foc = nearestSingularity(s, Vec3(3.5, 3.1, -0.75));
    ASSERT_EQ(s[foc].type, SingularityType::AttractingFocus);
    for (int k = 0; k < 8; ++k) {
      SCOPED_TRACE(testing::Message() << "direction " << k);
      const Vec3 t1 = tangentTarget(m, s[sad].point.face, s[sad].position, 3, k);
      expectMovedOnSurface(f, s, sad, t1, moveSingularity(f, s, sad, t1));
      const Vec3 t2 = tangentTarget(m, s[foc].point.face, s[foc].position, 3, k);
      expectMovedOnSurface(f, s, foc, t2, moveSingularity(f, s, foc, t2));
    }
  }
}

TEST(SurfaceMovement, FailuresLeaveTheFieldAndSayWhy) {
  const Sphere& sp = sphere();
  auto unchanged = [&](const TopologicalEditResult& e) {
    EXPECT_FALSE(e.ok);
    EXPECT_TRUE(e.region.empty());
    EXPECT_TRUE(e.changed_vertices.empty());
    for (int v = 0; v < sp.field.size(); ++v) ASSERT_EQ(e.field.value(v), sp.field.value(v));
  };
  const int src = sp.at(Vec3(0, 0, 1), SingularityType::Source);
  // Next to the sink on the far side of the sphere: out of reach.
  const TopologicalEditResult far = moveSingularity(sp.field, sp.sings, src, Vec3(0.1, 0, -1));
  unchanged(far);
  EXPECT_NE(far.message.find("cannot move the source"), std::string::npos) << far.message;
  // A saddle whose reflection disk would cover the whole sphere.
  MoveOptions wide;
  wide.max_region_radius = 50;
  const int sad = sp.at(Vec3(0, 1, 0), SingularityType::Saddle);
  const TopologicalEditResult disk =
      moveSingularity(sp.field, sp.sings, sad, Vec3(0.2, 1, 0), wide);
  unchanged(disk);
  EXPECT_NE(disk.message.find("not simply connected"), std::string::npos) << disk.message;
  const TopologicalEditResult nan =
      moveSingularity(sp.field, sp.sings, src, Vec3(std::nan(""), 0, 1));
  unchanged(nan);
  EXPECT_NE(nan.message.find("not a finite point"), std::string::npos) << nan.message;
  EXPECT_THROW(moveSingularity(sp.field, sp.sings, 99, Vec3(0, 0, 1)), InvalidInputError);
}

// The design document's move edit on a mesh: the singularity nearest a 3D
// position goes to the surface point nearest `to`.
TEST(SurfaceMovement, MoveEditOnAMesh) {
  const Sphere& sp = sphere();
  Edit move;
  move.op = Edit::Op::Move;
  move.singularities = {Vec3(0.9, 0, 0.1)};  // the center
  move.to = Vec3(1.2, 0.24, 0.18);           // off the surface: snapped
  const AppliedEdits out = applyEdit(sp.field, move, 0);
  ASSERT_EQ(out.results.size(), 1u);
  ASSERT_TRUE(out.results[0].ok) << out.results[0].message;
  const int cen = sp.at(Vec3(1, 0, 0), SingularityType::CcwCenter);
  TopologicalEditResult e;
  e.ok = true;
  e.field = out.field;
  e.region = out.regions[0];
  for (int v = 0; v < sp.field.size(); ++v)
    if (out.field.value(v) != sp.field.value(v)) e.changed_vertices.push_back(v);
  EXPECT_EQ(out.results[0].changed_vertices, static_cast<int>(e.changed_vertices.size()));
  expectMovedOnSurface(sp.field, sp.sings, cen, move.to, e);
  // A failed move keeps the field and says why.
  move.to = Vec3(0, 0, -1);
  const AppliedEdits bad = applyEdit(sp.field, move, 3);
  EXPECT_FALSE(bad.results[0].ok);
  EXPECT_EQ(bad.results[0].message.rfind("edits[3] (move): cannot move the ccw_center", 0), 0u)
      << bad.results[0].message;
  for (int v = 0; v < sp.field.size(); ++v) ASSERT_EQ(bad.field.value(v), sp.field.value(v));
}

// Other topologies: on a torus (chi = 0) a focus, a saddle and a center each
// move 3 edges in every direction; on an open cylinder (boundary: the index
// sum is kept, not chi) most moves succeed, and a target in a triangle on the
// boundary is refused.
TEST(SurfaceMovement, TorusAndOpenCylinder) {
  for (const bool torus : {true, false}) {
    SCOPED_TRACE(torus ? "torus" : "open cylinder");
    auto mesh = torus ? std::make_shared<const Mesh>(makeTorus(1.0, 0.4, 64, 32))
                      : std::make_shared<const Mesh>(makeOpenCylinder(1.0, 2.0, 48, 24));
    const Mesh& m = *mesh;
    const std::vector<Placed> els =
        torus ? std::vector<Placed>{{ElementType::Source, Vec3(1.4, 0, 0)},
                                    {ElementType::Saddle, Vec3(-1.4, 0, 0)},
                                    {ElementType::CcwCenter, Vec3(0, 1.4, 0)}}
              : std::vector<Placed>{{ElementType::Source, Vec3(1, 0, 1)},
                                    {ElementType::CcwCenter, Vec3(-1, 0, 1)},
                                    {ElementType::Saddle, Vec3(0, 1, 1)}};
    const VectorField f = surfaceField(mesh, els, 1.0);
    const auto s = findSingularities(f);
    if (torus) {
      EXPECT_EQ(poincareIndices(f).index_sum, 0);
    }
    int ok = 0, tried = 0;
    for (const Placed& p : els) {
      const int i = nearestSingularity(s, p.at);
      for (int k = 0; k < 8; ++k) {
        SCOPED_TRACE(testing::Message() << toString(s[i].type) << " direction " << k);
        const Vec3 target = tangentTarget(m, s[i].point.face, s[i].position, 3, k);
        const TopologicalEditResult e = moveSingularity(f, s, i, target);
        ++tried;
        if (!e.ok) continue;
        ++ok;
        expectMovedOnSurface(f, s, i, target, e);
      }
    }
    if (torus) {
      EXPECT_EQ(ok, tried);
    } else {
      EXPECT_GE(ok, tried * 2 / 3);
      const TopologicalEditResult edge =
          moveSingularity(f, s, nearestSingularity(s, Vec3(1, 0, 1)), Vec3(1, 0, -0.5));
      EXPECT_FALSE(edge.ok);
      EXPECT_NE(edge.message.find("on the domain boundary"), std::string::npos) << edge.message;
      for (int v = 0; v < f.size(); ++v) ASSERT_EQ(edge.field.value(v), f.value(v));
    }
  }
}

}  // namespace
}  // namespace vfd
