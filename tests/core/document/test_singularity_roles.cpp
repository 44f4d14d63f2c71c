// Designed and extra singularities (issue #14 item 1): counts on planar
// designs and on the bundled meshes.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "vfd/core/analysis/singularities.hpp"
#include "vfd/core/document/design_field.hpp"
#include "vfd/core/document/edits.hpp"
#include "vfd/core/document/singularity_roles.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/mesh/io/mesh_io.hpp"
#include "vfd/core/utilities/errors.hpp"

namespace vfd {
namespace {

Design plane() {
  Design d;
  d.domain.kind = Domain::Kind::Plane;
  d.domain.size = Vec2(512, 512);
  d.domain.resolution = 128;
  return d;
}

Element element(ElementType t, const Vec3& at) {
  Element e;
  e.type = t;
  e.at = at;
  if (t == ElementType::Regular) e.vector = Vec3(1, 0.3, 0.2);
  return e;
}

struct Counted {
  std::vector<Singularity> singularities;
  SingularityRoles roles;
};

Counted count(const Design& design) {
  const DesignedField d = buildDesignField(design);
  Counted c;
  c.singularities = findSingularities(d.field);
  RoleOptions o;
  o.decay = d.decay;
  c.roles = classifySingularities(*d.mesh, c.singularities, placeElements(design, *d.mesh), o);
  int designed = 0;
  for (int e : c.roles.element) designed += e >= 0;
  EXPECT_EQ(c.roles.designed_count, designed);
  EXPECT_EQ(c.roles.designed_count + c.roles.extra_count, static_cast<int>(c.singularities.size()));
  EXPECT_GE(c.roles.extra_count, c.roles.forced_extra);
  return c;
}

TEST(SingularityRoles, DefaultRadiusOnThePlane) {
  const Mesh m = makePlaneGrid(512, 512, 128, 128);
  const double diagonal = std::sqrt(2.0) * 512;
  // 3 % of the 724 px diagonal beats 3 mean edge lengths (about 14 px)...
  EXPECT_NEAR(defaultDesignedRadius(m, 0.0), 0.03 * diagonal, 1e-9);
  EXPECT_NEAR(defaultDesignedRadius(m, 1e-3), 0.03 * diagonal, 1e-9);
  // ... and the default decay's length 0.3 D / 4 beats both.
  EXPECT_NEAR(defaultDesignedRadius(m, defaultDecay(diagonal)), 0.075 * diagonal, 1e-9);
}

TEST(SingularityRoles, TheNearerOfTwoSourcesIsDesigned) {
  const Mesh m = makePlaneGrid(512, 512, 128, 128);
  std::vector<Singularity> s(3);
  s[0].index = 1;
  s[0].position = Vec3(110, 100, 0);
  s[1].index = 1;
  s[1].position = Vec3(104, 100, 0);
  s[2].index = -1;
  s[2].position = Vec3(100, 101, 0);  // a saddle on a source element: extra
  const std::vector<PlacedElement> placed{{Vec3(100, 100, 0), 1, 0}};
  const SingularityRoles r = classifySingularities(m, s, placed);
  EXPECT_EQ(r.element, (std::vector<int>{-1, 0, -1}));
  EXPECT_EQ(r.designed_count, 1);
  EXPECT_EQ(r.extra_count, 2);
  EXPECT_EQ(r.forced_extra, 0);  // the plane has a boundary
  // Out of a stated radius nothing is designed.
  RoleOptions tight;
  tight.designed_radius = 3.0;
  EXPECT_EQ(classifySingularities(m, s, placed, tight).designed_count, 0);
}

// A source and a sink far apart: both designed, nothing extra, though the
// superposition pushes each zero 40 px away from its element (the default
// decay's radius allows for that). Two sources of a short decay: the saddle
// between them is extra (the plane forces none: its boundary takes the
// index); with the default decay the two merge into one source between them,
// 105 px from each element, which is then extra too.
TEST(SingularityRoles, PlanarDesigns) {
  Design a = plane();
  a.elements = {element(ElementType::Source, Vec3(150, 256, 0)),
                element(ElementType::Sink, Vec3(360, 256, 0))};
  const Counted ca = count(a);
  ASSERT_EQ(ca.singularities.size(), 2u);
  EXPECT_NEAR(ca.singularities[0].position.x(), 110.75, 0.01);
  EXPECT_NEAR(ca.singularities[1].position.x(), 399.25, 0.01);
  EXPECT_EQ(ca.roles.designed_count, 2);
  EXPECT_EQ(ca.roles.extra_count, 0);
  EXPECT_EQ(ca.roles.forced_extra, 0);
  // At a stated radius of 20 px both are extra.
  RoleOptions tight;
  tight.designed_radius = 20;
  EXPECT_EQ(classifySingularities(makePlaneGrid(512, 512, 128, 128), ca.singularities,
                                  placeElements(a, makePlaneGrid(512, 512, 128, 128)), tight)
                .extra_count,
            2);

  Design merged = plane();
  merged.elements = {element(ElementType::Source, Vec3(150, 256, 0)),
                     element(ElementType::Source, Vec3(360, 256, 0))};
  const Counted cm = count(merged);
  ASSERT_EQ(cm.singularities.size(), 1u);
  EXPECT_EQ(cm.roles.designed_count, 0);
  EXPECT_EQ(cm.roles.extra_count, 1);

  Design b = plane();
  b.decay = 1e-3;
  b.elements = {element(ElementType::Source, Vec3(150, 256, 0)),
                element(ElementType::Source, Vec3(360, 256, 0))};
  const Counted cb = count(b);
  ASSERT_EQ(cb.singularities.size(), 3u);
  EXPECT_EQ(cb.roles.designed_count, 2);
  EXPECT_EQ(cb.roles.extra_count, 1);
  for (size_t i = 0; i < cb.singularities.size(); ++i)
    EXPECT_EQ(cb.roles.element[i] < 0, cb.singularities[i].index == -1);
}

// A successful move carries the element's expectation to the target; a
// successful cancel of a designed pair removes both expectations.
TEST(SingularityRoles, ExpectationsFollowEdits) {
  Design d = plane();
  d.elements = {element(ElementType::Source, Vec3(150, 256, 0)),
                element(ElementType::Sink, Vec3(360, 256, 0))};
  Edit move;
  move.op = Edit::Op::Move;
  move.singularities = {Vec3(150, 256, 0)};
  move.to = Vec3(215.3, 240.6, 0);
  d.edits = {move};
  const DesignedField f = buildDesignField(d);
  const AppliedEdits edited = applyEdits(f.field, d);
  ASSERT_TRUE(edited.results[0].ok) << edited.results[0].message;
  const std::vector<Singularity> s = findSingularities(edited.field);
  ASSERT_EQ(s.size(), 2u);
  const double radius = defaultDesignedRadius(*f.mesh, f.decay);
  RoleOptions o;
  o.decay = f.decay;
  const std::vector<PlacedElement> placed =
      followEdits(placeElements(d, *f.mesh), d, edited.results, *f.mesh, radius);
  EXPECT_NEAR((placed[0].position - move.to).norm(), 0, 1e-12);
  const SingularityRoles r = classifySingularities(*f.mesh, s, placed, o);
  EXPECT_EQ(r.designed_count, 2);
  EXPECT_EQ(r.extra_count, 0);
  // Without following the move the moved source (67 px from its element) is
  // extra.
  EXPECT_EQ(classifySingularities(*f.mesh, s, placeElements(d, *f.mesh), o).extra_count, 1);

  Edit cancel;
  cancel.op = Edit::Op::Cancel;
  cancel.singularities = {Vec3(150, 256, 0), Vec3(360, 256, 0)};
  Design c = d;
  c.edits = {cancel};
  EditRecord ok;
  ok.op = Edit::Op::Cancel;
  ok.ok = true;
  EXPECT_TRUE(followEdits(placeElements(c, *f.mesh), c, {ok}, *f.mesh, radius).empty());
}

// Forced extras on closed meshes: |chi - sum of the designed indices|.
TEST(SingularityRoles, ForcedExtrasOnClosedMeshes) {
  const Mesh sphere = makeIcosphere(1.0, 3);
  const std::vector<Singularity> none;
  EXPECT_EQ(classifySingularities(sphere, none, {{Vec3(0, 0, 1), 1, 0}}).forced_extra, 1);
  EXPECT_EQ(classifySingularities(sphere, none, {{Vec3(0, 0, 1), 0, 0}}).forced_extra, 2);
  EXPECT_EQ(classifySingularities(sphere, none, {{Vec3(0, 0, 1), -1, 0}}).forced_extra, 3);
  EXPECT_EQ(classifySingularities(sphere, none, {{Vec3(0, 0, 1), 1, 0}, {Vec3(0, 0, -1), 1, 1}})
                .forced_extra,
            0);
  const Mesh torus = makeTorus(1.0, 0.3, 32, 16);
  EXPECT_EQ(classifySingularities(torus, none, {{Vec3(1, 0, 0), 0, 0}}).forced_extra, 0);
  EXPECT_EQ(classifySingularities(torus, none, {{Vec3(1, 0, 0), 1, 0}}).forced_extra, 1);
}

Design meshDesign(const std::string& name, int subdivide) {
  Design d;
  d.domain.kind = Domain::Kind::Mesh;
  d.domain.path = std::string(VFD_SOURCE_DIR) + "/meshes/" + name;
  d.domain.subdivide = subdivide;
  return d;
}

// The input OBJ's vertex floor(frac * n), as the planning session's mk.py.
Vec3 inputVertex(const Design& d, double frac) {
  const Mesh m = loadMesh(d.resolvedPath()).mesh;
  return m.position(static_cast<int>(std::floor(frac * m.numVertices())) % m.numVertices());
}

struct MeshCase {
  const char* mesh;
  ElementType type;
  int singularities, designed, extra, forced;
  Transport transport = Transport::ShortestPath;
};

// Real counts of the paper's method on the bundled meshes (subdivided once):
// one element at the input vertex n/3. The designed singularity is found at
// its element; the many extras sit at critical points of the geodesic
// distance from it and on the shortest-path transport's cut locus (plan-14
// §1.2), where chi forces 1 (a source) or 2 (a regular element).
TEST(SingularityRoles, BundledMeshes) {
  const std::vector<MeshCase> cases{
      {"bunny_small.obj", ElementType::Source, 12, 1, 11, 1},
      {"bunny_small.obj", ElementType::Regular, 20, 0, 20, 2},
      {"cow.obj", ElementType::Source, 38, 1, 37, 1},
      {"cow.obj", ElementType::Regular, 44, 0, 44, 2},
      {"torus.obj", ElementType::Source, 4, 1, 3, 1},
      {"torus.obj", ElementType::Regular, 6, 0, 6, 0},
      {"eight_genus2.obj", ElementType::Source, 10, 1, 9, 3},
      // The vector heat method's log map and transport (the document's
      // "transport": "vector_heat"): fewer extras on the bunny, more than
      // twice as many on the cow (not understood yet; see the closing note
      // of issue 14).
      {"bunny_small.obj", ElementType::Source, 8, 1, 7, 1, Transport::VectorHeat},
      {"bunny_small.obj", ElementType::Regular, 8, 0, 8, 2, Transport::VectorHeat},
      {"cow.obj", ElementType::Source, 86, 1, 85, 1, Transport::VectorHeat},
      {"cow.obj", ElementType::Regular, 70, 0, 70, 2, Transport::VectorHeat},
  };
  for (const MeshCase& c : cases) {
    SCOPED_TRACE(std::string(c.mesh) + " " + toString(c.type) + " " + toString(c.transport));
    Design d = meshDesign(c.mesh, 1);
    d.transport = c.transport;
    d.elements = {element(c.type, inputVertex(d, 1.0 / 3.0))};
    const Counted r = count(d);
    std::printf("[ roles ] %s, one %s, %s: %zu singularities, %d designed, %d extra, %d forced\n",
                c.mesh, toString(c.type), toString(c.transport), r.singularities.size(),
                r.roles.designed_count, r.roles.extra_count, r.roles.forced_extra);
    EXPECT_EQ(static_cast<int>(r.singularities.size()), c.singularities);
    EXPECT_EQ(r.roles.designed_count, c.designed);
    EXPECT_EQ(r.roles.extra_count, c.extra);
    EXPECT_EQ(r.roles.forced_extra, c.forced);
  }
}

// A mesh build's snapped element points place the elements exactly where
// snapping them again would (runDesign uses them instead of a second linear
// scan per element); a count that does not match the elements is refused.
TEST(SingularityRoles, SnappedPointsPlaceAsSnappingAgain) {
  Design d;
  d.domain.kind = Domain::Kind::Mesh;
  d.elements = {element(ElementType::Source, Vec3(1.1, 0.1, 0.2)),
                element(ElementType::Saddle, Vec3(-0.2, 0.9, 0.1)),
                element(ElementType::Regular, Vec3(0.1, -0.3, 1.2))};
  const auto mesh = std::make_shared<const Mesh>(makeIcosphere(1.0, 3));
  const DesignedField f = buildMeshDesignField(d, mesh);
  ASSERT_EQ(f.element_points.size(), d.elements.size());
  const std::vector<PlacedElement> again = placeElements(d, *mesh);
  const std::vector<PlacedElement> reused = placeElements(d, *mesh, f.element_points);
  ASSERT_EQ(reused.size(), again.size());
  for (size_t i = 0; i < again.size(); ++i) {
    EXPECT_EQ(reused[i].position, again[i].position) << i;
    EXPECT_EQ(reused[i].index, again[i].index) << i;
    EXPECT_EQ(reused[i].element, again[i].element) << i;
  }
  EXPECT_EQ(reused[1].index, -1);
  EXPECT_EQ(reused[2].index, 0);
  EXPECT_THROW(placeElements(d, *mesh, {f.element_points[0]}), InvalidInputError);
  // Planes keep the document points: no surface points are recorded.
  Design p = plane();
  p.elements = {element(ElementType::Source, Vec3(100, 200, 0))};
  EXPECT_TRUE(buildDesignField(p).element_points.empty());
}

}  // namespace
}  // namespace vfd
