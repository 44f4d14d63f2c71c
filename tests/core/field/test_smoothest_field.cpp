// The "smoothest" design method (issue #14 item 3): exactly the designed and
// the chi-forced singularities, the designed one with the element's type in
// its element face's 1-ring.
#include <gtest/gtest.h>

#include <Eigen/LU>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <random>
#include <set>
#include <string>
#include <vector>

#include "vfd/core/analysis/singularities.hpp"
#include "vfd/core/document/design_field.hpp"
#include "vfd/core/document/singularity_roles.hpp"
#include "vfd/core/editing/cancellation.hpp"
#include "vfd/core/editing/region.hpp"
#include "vfd/core/field/smoothest_field.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/mesh/io/mesh_io.hpp"
#include "vfd/core/mesh/subdivision.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/rotation.hpp"

namespace vfd {
namespace {

// Faces sharing a vertex with face f.
std::set<int> faceOneRing(const Mesh& m, int f) {
  std::set<int> ring;
  for (int c = 0; c < 3; ++c)
    for (int h : m.outgoing(m.face(f)[c])) ring.insert(Mesh::faceOf(h));
  return ring;
}

struct SiteResult {
  std::vector<Singularity> singularities;
  SingularityRoles roles;
  int element_face = -1;
};

// One element of `type` at `at` through the document path (method smoothest).
SiteResult designOne(std::shared_ptr<const Mesh> mesh, ElementType type, const Vec3& at) {
  Design d;
  d.domain.kind = Domain::Kind::Mesh;
  d.method = Method::Smoothest;
  Element e;
  e.type = type;
  e.at = at;
  if (type == ElementType::Regular) e.vector = Vec3(1, 0.3, 0.2);
  d.elements = {e};
  const DesignedField f = buildMeshDesignField(d, mesh);
  SiteResult r;
  r.singularities = findSingularities(f.field);
  RoleOptions o;
  o.decay = f.decay;
  r.roles = classifySingularities(*mesh, r.singularities, placeElements(d, *mesh), o);
  r.element_face = closestSurfacePoint(*mesh, at).face;
  return r;
}

struct SiteMesh {
  std::string name;
  Mesh input;  // the element sites are its vertices
  std::shared_ptr<const Mesh> domain;
};

SiteMesh bundledDomain(const std::string& name) {
  SiteMesh d;
  d.name = name + " s1";
  d.input = loadMesh(std::string(VFD_SOURCE_DIR) + "/meshes/" + name).mesh;
  d.domain = std::make_shared<const Mesh>(subdivide(d.input, 1).mesh);
  return d;
}

// One source (then one sink) at 5 sites on every closed genus-0 mesh: the
// designed singularity and the one chi forces, nothing else.
TEST(SmoothestField, ExactlyTwoSingularitiesOnGenusZero) {
  std::vector<SiteMesh> domains;
  {
    SiteMesh ico;
    ico.name = "icosphere s1";
    ico.input = makeIcosphere(1.0, 3);
    ico.domain = std::make_shared<const Mesh>(subdivide(ico.input, 1).mesh);
    domains.push_back(std::move(ico));
  }
  domains.push_back(bundledDomain("bunny_small.obj"));
  domains.push_back(bundledDomain("cow.obj"));
  for (const SiteMesh& dom : domains) {
    ASSERT_EQ(dom.domain->eulerCharacteristic(), 2);
    for (ElementType type : {ElementType::Source, ElementType::Sink}) {
      int exact = 0;
      for (double frac : {0.1, 0.3, 0.5, 0.7, 0.9}) {
        SCOPED_TRACE(dom.name + " " + toString(type) + " at " + std::to_string(frac));
        const int n = dom.input.numVertices();
        const Vec3 at = dom.input.position(static_cast<int>(std::floor(frac * n)) % n);
        const SiteResult r = designOne(dom.domain, type, at);
        ASSERT_EQ(r.singularities.size(), 2u);
        int index_sum = 0;
        for (const Singularity& s : r.singularities) index_sum += s.index;
        EXPECT_EQ(index_sum, 2);
        const std::set<int> ring = faceOneRing(*dom.domain, r.element_face);
        int designed = -1;
        for (size_t i = 0; i < r.singularities.size(); ++i)
          if (ring.count(r.singularities[i].point.face)) designed = static_cast<int>(i);
        ASSERT_GE(designed, 0) << "no singularity in the element face's 1-ring";
        EXPECT_STREQ(toString(r.singularities[designed].type), toString(type));
        EXPECT_EQ(r.singularities[1 - designed].index, 1);
        EXPECT_EQ(r.roles.element[designed], 0);
        EXPECT_EQ(r.roles.extra_count, 1);
        EXPECT_EQ(r.roles.forced_extra, 1);
        exact += r.singularities[designed].point.face == r.element_face;
      }
      std::printf(
          "[ smoothest ] %s, one %s at 5 sites: 2 singularities each, %d of 5 in the "
          "element's own face\n",
          dom.name.c_str(), toString(type), exact);
    }
  }
}

// Meshes with boundary absorb index: one source gives exactly one singularity.
TEST(SmoothestField, OneSingularityOnMeshesWithBoundary) {
  const std::vector<std::pair<std::string, std::shared_ptr<const Mesh>>> meshes{
      {"open cylinder", std::make_shared<const Mesh>(makeOpenCylinder(1.0, 2.0, 48, 24))},
      {"disk with hole", std::make_shared<const Mesh>(makeDiskWithHole(0.5, 1.0, 12, 64))},
      {"plane", std::make_shared<const Mesh>(makePlaneGrid(4, 3, 32, 24))}};
  for (const auto& [name, mesh] : meshes) {
    SCOPED_TRACE(name);
    SmoothestDesigner designer(mesh);
    for (int site : {1, 2, 3}) {
      // An interior point away from the boundary: the vertex at a quarter of
      // the way through the interior vertices.
      std::vector<int> interior;
      for (int v = 0; v < mesh->numVertices(); ++v)
        if (!mesh->isBoundaryVertex(v)) interior.push_back(v);
      const int v = interior[interior.size() * site / 4];
      SurfaceElement e;
      e.at = closestSurfacePoint(
          *mesh, mesh->position(v) + 1e-3 * mesh->meanEdgeLength() * mesh->vertexFrame(v).e1);
      e.matrix = Mat2::Identity();
      const SmoothestResult r = designer.design({e});
      EXPECT_TRUE(r.forced_vertices.empty());
      const std::vector<Singularity> s = findSingularities(r.field);
      ASSERT_EQ(s.size(), 1u) << "site " << site;
      EXPECT_EQ(s[0].type, SingularityType::Source);
      EXPECT_TRUE(faceOneRing(*mesh, e.at.face).count(s[0].point.face));
    }
    EXPECT_EQ(designer.solver().factorisations(), 1);
  }
}

TEST(SmoothestField, RejectsBadElements) {
  auto mesh = std::make_shared<const Mesh>(makeIcosphere(1.0, 2));
  SmoothestDesigner designer(mesh);
  SurfaceElement e;
  e.at.face = mesh->numFaces();
  EXPECT_THROW(designer.design({e}), InvalidInputError);
  e.at.face = 0;
  e.matrix = Mat2::Zero();
  EXPECT_THROW(designer.design({e}), InvalidInputError);
  SmoothestOptions o;
  o.support_rings = -1;
  EXPECT_THROW(SmoothestDesigner(mesh, o), InvalidInputError);
}

std::shared_ptr<const Mesh> bundledSubdivided(const std::string& name) {
  return std::make_shared<const Mesh>(
      subdivide(loadMesh(std::string(VFD_SOURCE_DIR) + "/meshes/" + name).mesh, 1).mesh);
}

SurfaceElement surfaceElement(ElementType type, const SurfacePoint& at, double strength = 1.0,
                              double rotation = 0.0, const Vec2& scale = Vec2(1, 1)) {
  SurfaceElement e;
  e.at = at;
  e.regular = type == ElementType::Regular;
  if (e.regular)
    e.vector = rotationMatrix(rotation) * Vec2(1, 0);
  else
    e.matrix = transformedElementMatrix(type, strength, rotation, scale);
  return e;
}

int nearestOfIndexPlusOne(const std::vector<Singularity>& s, const Vec3& p) {
  int best = -1;
  for (int i = 0; i < static_cast<int>(s.size()); ++i)
    if (s[i].index == 1 && (best < 0 || (s[i].position - p).norm() < (s[best].position - p).norm()))
      best = i;
  return best;
}

// The singularity (if any) in the face 1-ring of the element's face.
int singularityNear(const Mesh& m, const std::vector<Singularity>& s, const SurfacePoint& at) {
  const std::set<int> ring = faceOneRing(m, at.face);
  int found = -1;
  double best = 1e300;
  for (size_t i = 0; i < s.size(); ++i) {
    if (!ring.count(s[i].point.face)) continue;
    const double d = (s[i].position - at.position(m)).norm();
    if (d < best) best = d, found = static_cast<int>(i);
  }
  return found;
}

// Handles: a regular element leaves no singularity on a torus; a source on
// genus 2 gets the three saddles chi = -2 forces, nothing else.
TEST(SmoothestField, HandlesGetOnlyTheForcedSingularities) {
  const std::vector<std::pair<std::string, std::shared_ptr<const Mesh>>> tori{
      {"torus 48x24", std::make_shared<const Mesh>(makeTorus(1.0, 0.35, 48, 24))},
      {"torus.obj s1", bundledSubdivided("torus.obj")}};
  for (const auto& [name, mesh] : tori) {
    SCOPED_TRACE(name);
    ASSERT_EQ(mesh->eulerCharacteristic(), 0);
    SmoothestDesigner designer(mesh);
    EXPECT_EQ(designer.solver().generators().size(), 2u);
    for (int site : {1, 2, 3}) {
      const SurfacePoint at{mesh->numFaces() * site / 4, Vec3(0.2, 0.3, 0.5)};
      const SmoothestResult r =
          designer.design({surfaceElement(ElementType::Regular, at, 1, 0.4 * site)});
      EXPECT_TRUE(r.forced_vertices.empty());
      EXPECT_EQ(findSingularities(r.field).size(), 0u) << "site " << site;
    }
  }
  const std::vector<std::pair<std::string, std::shared_ptr<const Mesh>>> genus2{
      {"makeGenus2", std::make_shared<const Mesh>(makeGenus2(2))},
      {"eight_genus2.obj s1", bundledSubdivided("eight_genus2.obj")}};
  for (const auto& [name, mesh] : genus2) {
    SCOPED_TRACE(name);
    ASSERT_EQ(mesh->eulerCharacteristic(), -2);
    SmoothestDesigner designer(mesh);
    EXPECT_EQ(designer.solver().generators().size(), 4u);
    for (int site : {1, 2, 3}) {
      const SurfacePoint at{mesh->numFaces() * site / 4, Vec3(0.2, 0.3, 0.5)};
      const SmoothestResult r = designer.design({surfaceElement(ElementType::Source, at)});
      EXPECT_EQ(r.forced_vertices.size(), 3u);
      const std::vector<Singularity> s = findSingularities(r.field);
      ASSERT_EQ(s.size(), 4u) << "site " << site;
      const int d = singularityNear(*mesh, s, at);
      ASSERT_GE(d, 0);
      EXPECT_EQ(s[d].type, SingularityType::Source);
      for (size_t i = 0; i < s.size(); ++i)
        if (static_cast<int>(i) != d) {
          EXPECT_EQ(s[i].type, SingularityType::Saddle);
        }
    }
  }
}

// Several elements: each keeps its type in its own 1-ring (the phases are
// imposed by twists), and nothing else appears when chi forces nothing.
TEST(SmoothestField, SeveralElementsWithTheirPhases) {
  for (const char* name : {"bunny_small.obj", "cow.obj"}) {
    SCOPED_TRACE(name);
    const Mesh input = loadMesh(std::string(VFD_SOURCE_DIR) + "/meshes/" + name).mesh;
    auto mesh = std::make_shared<const Mesh>(subdivide(input, 1).mesh);
    SmoothestDesigner designer(mesh);
    const std::vector<ElementType> types{ElementType::Source, ElementType::Sink,
                                         ElementType::Saddle, ElementType::CcwCenter};
    const std::vector<double> fracs{0.1, 0.35, 0.6, 0.85};
    std::vector<SurfaceElement> els;
    for (size_t i = 0; i < types.size(); ++i) {
      const int v = static_cast<int>(fracs[i] * input.numVertices());
      els.push_back(
          surfaceElement(types[i], closestSurfacePoint(*mesh, input.position(v)), 1, 0.3 * i));
    }
    const SmoothestResult r = designer.design(els);
    EXPECT_TRUE(r.forced_vertices.empty());  // 1 + 1 - 1 + 1 = chi
    const std::vector<Singularity> s = findSingularities(r.field);
    std::printf(
        "[ smoothest ] %s s1, source + sink + saddle + ccw center: %zu singularities, "
        "largest blend angle %.2f rad, largest |u| %.2f rad\n",
        name, s.size(), r.max_blend_angle, r.max_adjustment);
    EXPECT_EQ(s.size(), 4u);
    for (size_t i = 0; i < els.size(); ++i) {
      const int d = singularityNear(*mesh, s, els[i].at);
      ASSERT_GE(d, 0) << "element " << i;
      EXPECT_STREQ(toString(s[d].type), toString(types[i])) << "element " << i;
      EXPECT_FALSE(r.blend_dropped[i]);
    }
  }
}

// The designed singularity is the element's own linear field: its type, its
// position (in a face with three Euclidean vertices, where the interpolation
// is exactly affine) and a Jacobian that is a positive multiple of M.
TEST(SmoothestField, ElementKeepsItsForm) {
  auto mesh = bundledSubdivided("bunny_small.obj");
  SmoothestDesigner designer(mesh);
  const Mesh& m = *mesh;
  std::vector<int> linear;
  for (int f = 0; f < m.numFaces(); ++f)
    if (m.isLinearFace(f)) linear.push_back(f);
  ASSERT_GT(linear.size(), 1000u);
  struct Form {
    ElementType type;
    double rotation;
    Vec2 scale;
    SingularityType expected;
  };
  const std::vector<Form> forms{
      {ElementType::Source, 0.0, {1, 1}, SingularityType::Source},
      {ElementType::Sink, 0.0, {1, 1}, SingularityType::Sink},
      {ElementType::Saddle, 0.7, {1, 1}, SingularityType::Saddle},
      {ElementType::CwCenter, 0.0, {1, 1}, SingularityType::CwCenter},
      {ElementType::CcwCenter, 0.0, {1, 1}, SingularityType::CcwCenter},
      {ElementType::Source, 0.5, {2, 0.5}, SingularityType::Source},
  };
  std::mt19937 rng(14);
  std::uniform_real_distribution<double> u(0.05, 1.0);
  const double h = m.meanEdgeLength();
  for (size_t i = 0; i < forms.size() + 1; ++i) {
    const int f = linear[(i * 997 + 31) % linear.size()];
    const Vec3 b(u(rng), u(rng), u(rng));
    SurfaceElement e;
    SingularityType expected;
    if (i < forms.size()) {
      e = surfaceElement(forms[i].type, {f, b / b.sum()}, 1.3, forms[i].rotation, forms[i].scale);
      expected = forms[i].expected;
    } else {  // a focus-like matrix (not one of the element types)
      e.at = {f, b / b.sum()};
      e.matrix << 0.4, -1.0, 1.0, 0.4;
      expected = SingularityType::RepellingFocus;
    }
    SCOPED_TRACE("form " + std::to_string(i));
    const std::vector<Singularity> s = findSingularities(designer.design({e}).field);
    const int k = e.matrix.determinant() > 0 ? 1 : -1;
    ASSERT_EQ(static_cast<int>(s.size()), 1 + std::abs(2 - k));  // and the forced ones
    const int d = singularityNear(m, s, e.at);
    ASSERT_GE(d, 0);
    EXPECT_EQ(s[d].type, expected);
    EXPECT_EQ(s[d].point.face, f);
    EXPECT_LT((s[d].position - e.at.position(m)).norm(), 1e-9 * h);
    const Mat2 J = s[d].jacobian;
    const double scale = J.norm() / e.matrix.norm();
    EXPECT_GT(scale, 0);
    EXPECT_LT((J / scale - e.matrix).norm(), 1e-6 * e.matrix.norm());
  }
}

// Random designs of 1-6 elements on the bundled closed meshes and the
// icosphere: the extras are (nearly) only the forced ones.
TEST(SmoothestField, RandomDesignsHaveFewExtras) {
  std::vector<std::pair<std::string, std::shared_ptr<const Mesh>>> meshes{
      {"icosphere s1", std::make_shared<const Mesh>(subdivide(makeIcosphere(1.0, 3), 1).mesh)},
      {"bunny_small s1", bundledSubdivided("bunny_small.obj")},
      {"cow s1", bundledSubdivided("cow.obj")}};
  std::mt19937 rng(1414);
  for (const auto& [name, mesh] : meshes) {
    const Mesh& m = *mesh;
    SmoothestDesigner designer(mesh);
    std::uniform_int_distribution<int> count(1, 6), face(0, m.numFaces() - 1), type(0, 5);
    std::uniform_real_distribution<double> u(0, 1);
    std::vector<int> extra, forced;
    int exact = 0, index_ok = 0;
    const int designs = 40;
    for (int d = 0; d < designs; ++d) {
      std::vector<SurfaceElement> els;
      std::vector<PlacedElement> placed;
      const int k = count(rng);
      for (int i = 0; i < k; ++i) {
        const Vec3 b(u(rng) + 1e-3, u(rng) + 1e-3, u(rng) + 1e-3);
        const auto t = static_cast<ElementType>(type(rng));
        const SurfacePoint at{face(rng), b / b.sum()};
        els.push_back(surfaceElement(t, at, 0.5 + 1.5 * u(rng), 2 * std::acos(-1.0) * u(rng),
                                     Vec2(0.5 + 1.5 * u(rng), 0.5 + 1.5 * u(rng))));
        placed.push_back({at.position(m),
                          t == ElementType::Regular  ? 0
                          : t == ElementType::Saddle ? -1
                                                     : 1,
                          i});
      }
      const std::vector<Singularity> s = findSingularities(designer.design(els).field);
      int sum = 0;
      for (const Singularity& x : s) sum += x.index;
      index_ok += sum == m.eulerCharacteristic();
      const SingularityRoles roles = classifySingularities(m, s, placed);
      extra.push_back(roles.extra_count);
      forced.push_back(roles.forced_extra);
      exact += roles.extra_count == roles.forced_extra;
    }
    std::sort(extra.begin(), extra.end());
    std::sort(forced.begin(), forced.end());
    std::printf(
        "[ smoothest ] %s, %d random designs of 1-6 elements: median extra %d, median "
        "forced %d, extra == forced in %d (%.0f%%), index sum chi in %d\n",
        name.c_str(), designs, extra[designs / 2], forced[designs / 2], exact,
        100.0 * exact / designs, index_ok);
    EXPECT_EQ(index_ok, designs) << name;
    EXPECT_LE(extra[designs / 2], forced[designs / 2] + 2) << name;
  }
}

// Poincaré–Hopf for the smoothest method: the index sum equals chi for 100
// random designs of 1-6 elements (types, strengths, rotations, scales and
// positions at random) on each generated closed mesh, genus 0, 1 and 2.
TEST(SmoothestField, PoincareHopfOnGeneratedMeshes) {
  const std::vector<std::pair<std::string, std::shared_ptr<const Mesh>>> meshes{
      {"icosphere", std::make_shared<const Mesh>(makeIcosphere(1.0, 3))},
      {"torus", std::make_shared<const Mesh>(makeTorus(1.0, 0.35, 32, 16))},
      {"genus 2", std::make_shared<const Mesh>(makeGenus2(2))}};
  std::mt19937 rng(2026);
  for (const auto& [name, mesh] : meshes) {
    const Mesh& m = *mesh;
    SmoothestDesigner designer(mesh);
    std::uniform_int_distribution<int> count(1, 6), face(0, m.numFaces() - 1), type(0, 5);
    std::uniform_real_distribution<double> u(0, 1);
    const int designs = 100;
    int ok = 0, singularities = 0;
    for (int d = 0; d < designs; ++d) {
      std::vector<SurfaceElement> els;
      const int k = count(rng);
      for (int i = 0; i < k; ++i) {
        const Vec3 b(u(rng) + 1e-3, u(rng) + 1e-3, u(rng) + 1e-3);
        els.push_back(surfaceElement(static_cast<ElementType>(type(rng)),
                                     SurfacePoint{face(rng), b / b.sum()}, 0.5 + 1.5 * u(rng),
                                     2 * std::acos(-1.0) * u(rng),
                                     Vec2(0.5 + 1.5 * u(rng), 0.5 + 1.5 * u(rng))));
      }
      const std::vector<Singularity> s = findSingularities(designer.design(els).field);
      int sum = 0;
      for (const Singularity& x : s) sum += x.index;
      ok += sum == m.eulerCharacteristic();
      singularities += static_cast<int>(s.size());
    }
    std::printf(
        "[ smoothest ] %s (chi %d): index sum chi in %d of %d random designs (%d "
        "singularities in all)\n",
        name.c_str(), m.eulerCharacteristic(), ok, designs, singularities);
    EXPECT_EQ(ok, designs) << name;
  }
}

// Two elements in one face (their supports cannot be separated) share one
// phase instead of making the phase constraints dependent: the design of
// random torus design 0 above threw "the path constraints are dependent".
TEST(SmoothestField, TwoElementsInOneFace) {
  for (const auto& mesh : {std::make_shared<const Mesh>(makeTorus(1.0, 0.35, 32, 16)),
                           std::make_shared<const Mesh>(makeIcosphere(1.0, 3))}) {
    const Mesh& m = *mesh;
    SmoothestDesigner designer(mesh);
    const int f = m.numFaces() / 3;
    const std::vector<SurfaceElement> els{
        surfaceElement(ElementType::Regular, {f, Vec3(0.4, 0.2, 0.4)}),
        surfaceElement(ElementType::Source, {m.numFaces() / 2, Vec3(0.2, 0.3, 0.5)}),
        surfaceElement(ElementType::Saddle, {f, Vec3(0.45, 0.15, 0.4)}, 1.0, 0.3)};
    const SmoothestResult r = designer.design(els);
    const std::vector<Singularity> s = findSingularities(r.field);
    int sum = 0;
    for (const Singularity& x : s) sum += x.index;
    EXPECT_EQ(sum, m.eulerCharacteristic());
    // The saddle is kept, within two rings of its face (it shares its hard
    // ring with the regular element's field, which contradicts it there: on
    // the torus that leaves one more saddle and +1 pair, 4 singularities).
    const std::set<int> near = faceOneRing(m, f);
    std::set<int> near2;
    for (int g : near)
      for (int h : faceOneRing(m, g)) near2.insert(h);
    int saddles_near = 0;
    for (const Singularity& x : s) saddles_near += x.index == -1 && near2.count(x.point.face);
    EXPECT_GE(saddles_near, 1);
    EXPECT_LE(static_cast<int>(s.size()), 4 + std::abs(m.eulerCharacteristic() - 0));
    std::printf(
        "[ smoothest ] a regular element and a saddle in one face, a source elsewhere: "
        "%zu singularities (chi %d)\n",
        s.size(), m.eulerCharacteristic());
  }
}

// Editing works on smoothest fields: every saddle/source pair that a
// separatrix connects cancels, with the cancellation's guarantees.
TEST(SmoothestField, CancellationOfConnectedPairs) {
  std::vector<std::pair<std::string, std::shared_ptr<const Mesh>>> meshes{
      {"icosphere s1", std::make_shared<const Mesh>(subdivide(makeIcosphere(1.0, 3), 1).mesh)},
      {"bunny_small s1", bundledSubdivided("bunny_small.obj")}};
  std::mt19937 rng(1515);
  int tried = 0, ok = 0;
  for (const auto& [name, mesh] : meshes) {
    const Mesh& m = *mesh;
    SmoothestDesigner designer(mesh);
    std::uniform_int_distribution<int> face(0, m.numFaces() - 1), type(0, 5), extra_count(0, 4);
    std::uniform_real_distribution<double> u(0, 1);
    // 40 designs per mesh: with 20 the rate moved across 90 % between the GCC and
    // the clang sanitizer build (41 of 45 and 41 of 46), floating-point noise in
    // which pairs qualify; with 40, 85 of 94 (90.4 %) and 90 of 96 (93.8 %)
    // before cancelPair tried disks about the pair (pairs a face apart, and
    // orbits that leave the growth's disk), 87 of 94 (92.6 %) after, and 86 of
    // 90 (95.6 %) once elements whose hard rings touch are no longer phased
    // against each other (over 160 designs per mesh: 337 of 375, 89.9 %,
    // before that; 330 of 352, 93.8 %, after). Connecting orbits are traced
    // to their end within the pair's growth disk rather than to 4 times the
    // pair's distance: 24 more pairs count as connected (orbits spiralling
    // out of a center or focus), 16 of them cancelled, 103 of 114 (90.4 %).
    for (int d = 0; d < 40; ++d) {
      std::vector<SurfaceElement> els;
      // A saddle and a source a few rings apart: a separatrix joins them.
      const int f = face(rng);
      const SurfacePoint a{f, Vec3(0.3, 0.3, 0.4)};
      const Vec3 pa = a.position(m);
      const Frame& fr = m.faceFrame(f);
      const double ang = 2 * std::acos(-1.0) * u(rng);
      const Vec3 pb = pa + 6 * m.meanEdgeLength() * (std::cos(ang) * fr.e1 + std::sin(ang) * fr.e2);
      els.push_back(surfaceElement(ElementType::Source, a));
      els.push_back(surfaceElement(ElementType::Saddle, closestSurfacePoint(m, pb), 1, ang));
      const int more = extra_count(rng);
      for (int i = 0; i < more; ++i) {
        const Vec3 b(u(rng) + 1e-3, u(rng) + 1e-3, u(rng) + 1e-3);
        els.push_back(surfaceElement(static_cast<ElementType>(type(rng)), {face(rng), b / b.sum()},
                                     1, 2 * std::acos(-1.0) * u(rng)));
      }
      const VectorField field = designer.design(els).field;
      const std::vector<Singularity> s = findSingularities(field);
      // Each saddle with its nearest index +1 singularity, as the planar
      // success-rate test does.
      for (int i = 0; i < static_cast<int>(s.size()); ++i) {
        if (s[i].index != -1) continue;
        const int j = nearestOfIndexPlusOne(s, s[i].position);
        {
          if (j < 0 || !hasConnectingOrbit(field, s, j, i)) continue;
          ++tried;
          const TopologicalEditResult e = cancelPair(field, s, j, i);
          if (!e.ok) {
            std::printf("[ smoothest ] %s design %d: cancelling %d and %d failed: %s\n",
                        name.c_str(), d, j, i, e.message.c_str());
            continue;
          }
          ++ok;
          const std::vector<Singularity> after = findSingularities(e.field);
          ASSERT_EQ(after.size() + 2, s.size());
          for (int k = 0; k < static_cast<int>(s.size()); ++k) {
            if (k == i || k == j) continue;
            bool kept = false;
            for (const Singularity& x : after)
              kept |= x.point.face == s[k].point.face && x.type == s[k].type &&
                      (x.position - s[k].position).norm() < 1e-12;
            EXPECT_TRUE(kept) << "singularity " << k;
          }
          EXPECT_EQ(e.changed_vertices, interiorVertices(m, e.region));
          std::vector<char> changed(m.numVertices(), 0);
          for (int v : e.changed_vertices) changed[v] = 1;
          for (int v = 0; v < m.numVertices(); ++v)
            if (!changed[v]) {
              ASSERT_EQ(e.field.value(v), field.value(v)) << v;
            }
        }
      }
    }
  }
  std::printf(
      "[ smoothest ] cancellation of separatrix-connected saddle/+1 pairs on smoothest "
      "fields: %d of %d (%.1f%%)\n",
      ok, tried, 100.0 * ok / std::max(tried, 1));
  EXPECT_GT(tried, 20);
  EXPECT_GE(ok, 0.9 * tried);
}

}  // namespace
}  // namespace vfd
