// The "smoothest" design method (issue #14 item 3): exactly the designed and
// the chi-forced singularities, the designed one with the element's type in
// its element face's 1-ring.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <set>
#include <string>
#include <vector>

#include "vfd/core/analysis/singularities.hpp"
#include "vfd/core/document/design_field.hpp"
#include "vfd/core/document/singularity_roles.hpp"
#include "vfd/core/field/smoothest_field.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/mesh/io/mesh_io.hpp"
#include "vfd/core/mesh/subdivision.hpp"
#include "vfd/core/utilities/errors.hpp"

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

}  // namespace
}  // namespace vfd
