// Where the paper method's extra singularities come from (issue #14 item 2):
// cut-locus jumps of the shortest-path transport, the far field, the
// projection disk, regular elements (extras_by_cause.hpp).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <string>
#include <vector>

#include "core/field/extras_by_cause.hpp"
#include "vfd/core/analysis/singularities.hpp"
#include "vfd/core/document/singularity_roles.hpp"
#include "vfd/core/field/elements.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/mesh/io/mesh_io.hpp"
#include "vfd/core/mesh/subdivision.hpp"

namespace vfd {
namespace {

struct CauseCase {
  std::vector<Singularity> singularities;
  SingularityRoles roles;
  test::ExtrasByCause causes;
};

// One element (a source, or a regular element with V0 = e1 of its face) at
// `at`, summed with the given transport; roles and causes of its field.
CauseCase oneElement(std::shared_ptr<const Mesh> mesh, const SurfacePoint& at, bool regular,
                     PolarMapMethod method, double decay_factor = 1.0) {
  const Mesh& m = *mesh;
  SurfaceElement e;
  e.at = at;
  e.regular = regular;
  e.vector = Vec2(1, 0);
  e.decay = decay_factor * 16.0 / (m.bboxDiagonal() * m.bboxDiagonal());
  PolarMapOptions o;
  o.method = method;
  const PolarMapper mapper(mesh, o);
  const VectorField field = surfaceDesignField(mapper, {e});
  CauseCase c;
  c.singularities = findSingularities(field);
  const std::vector<PlacedElement> placed{{at.position(m), regular ? 0 : 1, 0}};
  RoleOptions ro;
  ro.decay = e.decay;
  c.roles = classifySingularities(m, c.singularities, placed, ro);
  std::vector<bool> extra;
  for (int el : c.roles.element) extra.push_back(el < 0);
  c.causes = test::extrasByCause(field, c.singularities, extra, {e});
  EXPECT_EQ(c.causes.extra, c.roles.extra_count);
  EXPECT_EQ(c.causes.far_field + c.causes.cut_locus + c.causes.disk + c.causes.other,
            c.causes.extra);
  return c;
}

// The connection the cut-locus test compares with: a parallel field (the
// transport of a smooth map) has no jump away from the cut locus. On a
// sphere the cut locus of a point is its antipode: one source's only extra
// is the antipodal sink, on the cut locus.
TEST(ExtrasByCause, SphereDipole) {
  auto mesh = std::make_shared<const Mesh>(subdivide(makeIcosphere(1.0, 3), 1).mesh);
  const CauseCase c = oneElement(mesh, {17, Vec3(0.2, 0.3, 0.5)}, false, PolarMapMethod::TwoRegion);
  ASSERT_EQ(c.singularities.size(), 2u);
  EXPECT_EQ(c.causes.extra, 1);
  EXPECT_EQ(c.causes.cut_locus, 1);
  EXPECT_EQ(c.causes.regular, 0);
  // The jump test flags only faces around the antipode, not the smooth rest.
  const PolarMapper mapper(mesh);
  const PolarMap map = mapper.compute({17, Vec3(0.2, 0.3, 0.5)});
  const std::vector<char> jumps = test::transportJumpFaces(*mesh, map.transport);
  const Vec3 antipode = -SurfacePoint{17, Vec3(0.2, 0.3, 0.5)}.position(*mesh);
  int flagged = 0, far_from_antipode = 0;
  for (int f = 0; f < mesh->numFaces(); ++f) {
    if (!jumps[f]) continue;
    ++flagged;
    Vec3 centroid = Vec3::Zero();
    for (int k = 0; k < 3; ++k) centroid += mesh->position(mesh->face(f)[k]) / 3.0;
    far_from_antipode += (centroid - antipode).norm() > 4 * mesh->meanEdgeLength();
  }
  std::printf(
      "[ causes ] icosphere s1: %d of %d faces flagged, %d of them farther than 4 edges "
      "from the antipode\n",
      flagged, mesh->numFaces(), far_from_antipode);
  EXPECT_GT(flagged, 0);
  EXPECT_EQ(far_from_antipode, 0);
}

// One regular element on a torus: chi forces nothing, every extra sits where
// the shortest-path transport of V0 jumps (plan-14 §1.2: 4-6 on torus.obj).
TEST(ExtrasByCause, RegularElementOnATorus) {
  auto mesh = std::make_shared<const Mesh>(makeTorus(1.0, 0.35, 48, 24));
  for (int face : {100, 1001, 1777}) {
    SCOPED_TRACE(face);
    const CauseCase c =
        oneElement(mesh, {face, Vec3(0.3, 0.3, 0.4)}, true, PolarMapMethod::TwoRegion);
    EXPECT_EQ(c.roles.forced_extra, 0);
    EXPECT_GT(c.causes.extra, 0);
    EXPECT_EQ(c.causes.cut_locus, c.causes.extra);
    EXPECT_EQ(c.causes.regular, c.causes.extra);
    EXPECT_EQ(c.causes.far_field, 0);
    const PolarMapper mapper(mesh);
    const std::vector<char> jumps =
        test::transportJumpFaces(*mesh, mapper.compute({face, Vec3(0.3, 0.3, 0.4)}).transport);
    int flagged = 0;
    for (char j : jumps) flagged += j;
    std::printf(
        "[ causes ] torus 48x24, regular element at face %d: %d extra, %d at the cut "
        "locus (%d of %d faces flagged)\n",
        face, c.causes.extra, c.causes.cut_locus, flagged, mesh->numFaces());
    EXPECT_LT(flagged, mesh->numFaces() / 10);
  }
}

std::shared_ptr<const Mesh> bundledS1(const char* name) {
  return std::make_shared<const Mesh>(
      subdivide(loadMesh(std::string(VFD_SOURCE_DIR) + "/meshes/" + name).mesh, 1).mesh);
}

// The far field no longer makes extras (surfaceDesignField keeps every
// vertex's direction): at 200 times the default decay, where the weights
// underflow over most of bunny_small, no singular face touches a zero vertex.
TEST(ExtrasByCause, NoFarFieldExtras) {
  auto mesh = bundledS1("bunny_small.obj");
  const SurfacePoint at = closestSurfacePoint(*mesh, mesh->position(mesh->numVertices() / 3));
  const CauseCase base = oneElement(mesh, at, false, PolarMapMethod::TwoRegion);
  const CauseCase far = oneElement(mesh, at, false, PolarMapMethod::TwoRegion, 200.0);
  EXPECT_EQ(far.causes.far_field, 0);
  EXPECT_EQ(far.causes.extra, base.causes.extra);
}

// The measured table on the bundled meshes (subdivided once, one element at
// input vertex n/3), both transports.
TEST(ExtrasByCause, BundledMeshes) {
  for (const char* name : {"bunny_small.obj", "cow.obj"}) {
    const Mesh input = loadMesh(std::string(VFD_SOURCE_DIR) + "/meshes/" + name).mesh;
    auto mesh = std::make_shared<const Mesh>(subdivide(input, 1).mesh);
    const SurfacePoint at =
        closestSurfacePoint(*mesh, input.position(static_cast<int>(0.33 * input.numVertices())));
    {
      const PolarMapper mapper(mesh);
      int flagged = 0;
      for (char j : test::transportJumpFaces(*mesh, mapper.compute(at).transport)) flagged += j;
      std::printf("[ causes ] %s s1: the shortest-path transport jumps on %d of %d faces\n", name,
                  flagged, mesh->numFaces());
      EXPECT_LT(flagged, mesh->numFaces() / 10);
    }
    for (const PolarMapMethod method : {PolarMapMethod::TwoRegion, PolarMapMethod::VectorHeat})
      for (bool regular : {false, true}) {
        const CauseCase c = oneElement(mesh, at, regular, method);
        const test::ExtrasByCause& k = c.causes;
        std::printf(
            "[ causes ] %s s1, %s, %s: %d extra (forced %d): cut locus %d, far field "
            "%d, disk %d, other %d; regular element %d\n",
            name, method == PolarMapMethod::TwoRegion ? "shortest_path" : "vector_heat",
            regular ? "regular" : "source", k.extra, c.roles.forced_extra, k.cut_locus, k.far_field,
            k.disk, k.other, k.regular);
        EXPECT_EQ(k.far_field, 0);
        if (method == PolarMapMethod::TwoRegion) {
          EXPECT_GE(k.cut_locus, 0.7 * k.extra);
        }
      }
  }
}

}  // namespace
}  // namespace vfd
