// "method": "smoothest" on plane and image domains (issue #14 item 3): the
// boundary absorbs index, so the field has exactly the designed
// singularities; the index sum is the field's winding along the boundary
// (Poincaré–Hopf with boundary); edits work on it as on any field.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <string>
#include <vector>

#include "vfd/core/analysis/field_topology.hpp"
#include "vfd/core/analysis/singularities.hpp"
#include "vfd/core/document/design_field.hpp"
#include "vfd/core/document/edits.hpp"
#include "vfd/core/document/singularity_roles.hpp"
#include "vfd/core/field/surface_basis.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/rotation.hpp"

namespace vfd {
namespace {

// 512 x 512 px at 64 cells (8 px each): 4,225 vertices.
Design smoothestPlane() {
  Design d;
  d.domain.kind = Domain::Kind::Plane;
  d.domain.size = Vec2(512, 512);
  d.domain.resolution = 64;
  d.method = Method::Smoothest;
  return d;
}

Element planarElement(ElementType t, const Vec3& at, double rotation = 0.0,
                      const Vec2& scale = Vec2(1, 1)) {
  Element e;
  e.type = t;
  e.at = at;
  e.rotation = rotation;
  e.scale = scale;
  if (t == ElementType::Regular) e.vector = Vec3(1, 0.3, 0);
  return e;
}

SingularityRoles rolesOf(const Design& d, const DesignedField& f,
                         const std::vector<Singularity>& s) {
  RoleOptions o;
  o.decay = f.decay;
  return classifySingularities(*f.mesh, s, placeElements(d, *f.mesh), o);
}

// Turns of the field along the mesh's boundary loop, counted in the plane
// frame (one frame for every vertex of a plane grid), in the loop's order.
double planeBoundaryTurns(const VectorField& field) {
  const Mesh& m = field.mesh();
  const std::vector<std::vector<int>> loops = m.boundaryLoops();
  EXPECT_EQ(loops.size(), 1u);
  double turn = 0.0;
  const std::vector<int>& loop = loops[0];
  for (size_t i = 0; i < loop.size(); ++i) {
    const Vec2 a = field.value(loop[i]);
    const Vec2 b = field.value(loop[(i + 1) % loop.size()]);
    EXPECT_GT(a.norm(), 0.0);
    turn += wrapToPi(std::atan2(b.y(), b.x()) - std::atan2(a.y(), a.x()));
  }
  return turn / (2 * kPi);
}

// One element of each singular type, rotated and anisotropic, at sites over
// the plane: exactly one singularity, the element's type, at the element
// point; nothing forced, nothing extra.
TEST(PlanarSmoothest, OneElementGivesExactlyItsSingularity) {
  struct Case {
    ElementType type;
    Vec3 at;
    double rotation;
    Vec2 scale;
  };
  const std::vector<Case> cases{{ElementType::Source, Vec3(256, 256, 0), 0.0, Vec2(1, 1)},
                                {ElementType::Source, Vec3(101.3, 377.7, 0), 0.4, Vec2(2, 0.5)},
                                {ElementType::Sink, Vec3(402.9, 150.2, 0), 0.0, Vec2(1, 1)},
                                {ElementType::Saddle, Vec3(250.1, 120.6, 0), 0.7, Vec2(1, 1)},
                                {ElementType::CcwCenter, Vec3(180.4, 300.9, 0), 0.0, Vec2(1, 1)},
                                {ElementType::CwCenter, Vec3(330.7, 333.3, 0), 0.0, Vec2(1, 1)}};
  for (const Case& c : cases) {
    SCOPED_TRACE(std::string(toString(c.type)) + " at " + std::to_string(c.at.x()));
    Design d = smoothestPlane();
    d.elements = {planarElement(c.type, c.at, c.rotation, c.scale)};
    const DesignedField f = buildDesignField(d);
    const std::vector<Singularity> s = findSingularities(f.field);
    ASSERT_EQ(s.size(), 1u);
    EXPECT_STREQ(toString(s[0].type), toString(c.type));
    EXPECT_NEAR((s[0].position - c.at).norm(), 0.0, 1e-9 * 512);
    const SingularityRoles r = rolesOf(d, f, s);
    EXPECT_EQ(r.designed_count, 1);
    EXPECT_EQ(r.extra_count, 0);
    EXPECT_EQ(r.forced_extra, 0);
    EXPECT_TRUE(f.blend_dropped.empty());
    EXPECT_NEAR(planeBoundaryTurns(f.field), s[0].index, 1e-9);
  }
  // A regular element alone: no singularity at all, winding 0.
  Design reg = smoothestPlane();
  reg.elements = {planarElement(ElementType::Regular, Vec3(200, 300, 0))};
  const DesignedField fr = buildDesignField(reg);
  EXPECT_TRUE(findSingularities(fr.field).empty());
  EXPECT_NEAR(planeBoundaryTurns(fr.field), 0.0, 1e-9);
  // The regular element's direction holds at its face: (1, 0.3) in document
  // coordinates (y down) is (1, -0.3) in the plane frame.
  const int v = fr.mesh->face(closestSurfacePoint(*fr.mesh, Vec3(200, 300, 0)).face)[0];
  EXPECT_NEAR(
      wrapToPi(std::atan2(fr.field.value(v).y(), fr.field.value(v).x()) - std::atan2(-0.3, 1.0)),
      0.0, 1e-9);
}

// An image domain is a plane of the photo's size.
TEST(PlanarSmoothest, ImageDomain) {
  Design d;
  d.domain.kind = Domain::Kind::Image;
  d.domain.path = "photo.png";
  d.domain.resolution = 96;
  d.method = Method::Smoothest;
  d.elements = {planarElement(ElementType::Sink, Vec3(120.5, 200.25, 0)),
                planarElement(ElementType::Saddle, Vec3(480.5, 150.75, 0))};
  DesignFieldOptions o;
  o.image_size = [](const std::filesystem::path&) { return Vec2(640, 360); };
  const DesignedField f = buildDesignField(d, o);
  const std::vector<Singularity> s = findSingularities(f.field);
  ASSERT_EQ(s.size(), 2u);
  const SingularityRoles r = rolesOf(d, f, s);
  EXPECT_EQ(r.designed_count, 2);
  EXPECT_EQ(r.extra_count, 0);
  EXPECT_NEAR(planeBoundaryTurns(f.field), 0.0, 1e-9);  // +1 - 1
}

// Random designs of 1-5 elements (types, strengths, rotations, scales as a
// user places them, at least 80 px apart): the index sum equals the field's
// winding along the boundary for both methods, and the smoothest field has
// exactly the designed singularities.
TEST(PlanarSmoothest, IndexSumRuleAndOnlyDesignedSingularities) {
  std::mt19937_64 rng(1414);
  std::uniform_real_distribution<double> pos(70, 442), unit(0, 1);
  const ElementType types[] = {ElementType::Source,   ElementType::Sink,      ElementType::Saddle,
                               ElementType::CwCenter, ElementType::CcwCenter, ElementType::Regular};
  const int designs = 30;
  int exact = 0, paper_extra = 0;
  for (int t = 0; t < designs; ++t) {
    Design d = smoothestPlane();
    const int n = 1 + static_cast<int>(unit(rng) * 5);
    int designed_index = 0, singular = 0;
    while (static_cast<int>(d.elements.size()) < n) {
      const Vec3 at(pos(rng), pos(rng), 0);
      bool apart = true;
      for (const Element& e : d.elements) apart = apart && (e.at - at).norm() >= 80;
      if (!apart) continue;
      const ElementType type = types[static_cast<int>(unit(rng) * 6) % 6];
      Element e = planarElement(type, at, (unit(rng) - 0.5) * 6,
                                Vec2(0.5 + 1.5 * unit(rng), 0.5 + 1.5 * unit(rng)));
      e.strength = 0.5 + 1.5 * unit(rng);
      if (type == ElementType::Regular)
        e.vector = Vec3(std::cos(6 * unit(rng)), std::sin(6 * unit(rng)), 0);
      else
        ++singular, designed_index += type == ElementType::Saddle ? -1 : 1;
      d.elements.push_back(e);
    }
    SCOPED_TRACE("design " + std::to_string(t));
    for (const Method method : {Method::Paper, Method::Smoothest}) {
      d.method = method;
      const DesignedField f = buildDesignField(d);
      const std::vector<Singularity> s = findSingularities(f.field);
      int index_sum = 0;
      for (const Singularity& x : s) index_sum += x.index;
      EXPECT_NEAR(planeBoundaryTurns(f.field), index_sum, 1e-9) << toString(method);
      const SingularityRoles r = rolesOf(d, f, s);
      if (method == Method::Paper) {
        paper_extra += r.extra_count;
        continue;
      }
      EXPECT_EQ(index_sum, designed_index);
      EXPECT_EQ(static_cast<int>(s.size()), singular);
      EXPECT_EQ(r.extra_count, 0);
      exact += static_cast<int>(s.size()) == singular && r.extra_count == 0;
    }
  }
  std::printf(
      "[ planar smoothest ] %d random designs of 1-5 elements on 512^2 (64 cells): exactly the "
      "designed "
      "singularities in %d (paper method on the same designs: %d extra in all)\n",
      designs, exact, paper_extra);
}

// Editing works on a smoothest planar field: a source-saddle pair that a
// separatrix connects cancels, and a sink moved along its own trajectory
// arrives as an attractor.
TEST(PlanarSmoothest, EditsWork) {
  Design d = smoothestPlane();
  d.elements = {planarElement(ElementType::Source, Vec3(170, 256, 0)),
                planarElement(ElementType::Saddle, Vec3(290, 256, 0)),
                planarElement(ElementType::Sink, Vec3(380, 380, 0))};
  const DesignedField f = buildDesignField(d);
  const std::vector<Singularity> s = findSingularities(f.field);
  ASSERT_EQ(s.size(), 3u);
  Edit cancel;
  cancel.op = Edit::Op::Cancel;
  cancel.singularities = {Vec3(170, 256, 0), Vec3(290, 256, 0)};
  Edit move;
  move.op = Edit::Op::Move;
  move.singularities = {Vec3(380, 380, 0)};
  move.to = Vec3(365, 360, 0);
  d.edits = {cancel, move};
  const AppliedEdits edited = applyEdits(f.field, d);
  ASSERT_EQ(edited.results.size(), 2u);
  EXPECT_TRUE(edited.results[0].ok) << edited.results[0].message;
  EXPECT_TRUE(edited.results[1].ok) << edited.results[1].message;
  const std::vector<Singularity> after = findSingularities(edited.field);
  ASSERT_EQ(after.size(), 1u);
  EXPECT_EQ(conleyClass(after[0].type), ConleyClass::Attractor);
  EXPECT_NEAR((after[0].position - move.to).norm(), 0.0, 3.0);
}

TEST(PlanarSmoothest, SupportRingsAreValidated) {
  Design d = smoothestPlane();
  d.elements = {planarElement(ElementType::Source, Vec3(256, 256, 0))};
  std::vector<VectorField> fields;
  for (int rings : {0, 4}) {
    d.smoothest.support_rings = rings;
    fields.push_back(buildDesignField(d).field);
    EXPECT_EQ(findSingularities(fields.back()).size(), 1u) << rings;
  }
  // The wider support carries the source's own (radial) field further out:
  // the fields differ outside the hard 1-ring.
  int differ = 0;
  for (int v = 0; v < fields[0].size(); ++v) differ += fields[0].value(v) != fields[1].value(v);
  EXPECT_GT(differ, 0);
  d.smoothest.support_rings = -1;
  EXPECT_THROW(buildDesignField(d), InvalidInputError);
  d.smoothest.support_rings = kMaxSupportRings + 1;
  EXPECT_THROW(buildDesignField(d), InvalidInputError);
}

}  // namespace
}  // namespace vfd
