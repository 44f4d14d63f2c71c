// The far field of a surface design (plan-14 §0.4, issue #14 item 2): with a
// large decay every weight exp(-d rho^2) underflows to an exact zero far from
// the elements, and the analysis gave those vertices no direction. The sum is
// now formed relative to the largest weight there.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "vfd/core/analysis/singularities.hpp"
#include "vfd/core/document/design_field.hpp"
#include "vfd/core/field/surface_basis.hpp"
#include "vfd/core/geodesics/polar_map.hpp"
#include "vfd/core/mesh/io/mesh_io.hpp"
#include "vfd/core/mesh/subdivision.hpp"

namespace vfd {
namespace {

std::shared_ptr<const Mesh> bunnySubdivided() {
  const Mesh m = loadMesh(std::string(VFD_SOURCE_DIR) + "/meshes/bunny_small.obj").mesh;
  return std::make_shared<const Mesh>(subdivide(m, 1).mesh);
}

Vec3 inputVertex(double frac) {
  const Mesh m = loadMesh(std::string(VFD_SOURCE_DIR) + "/meshes/bunny_small.obj").mesh;
  return m.position(static_cast<int>(std::floor(frac * m.numVertices())));
}

SurfaceElement source(const Mesh& m, const Vec3& at, double decay) {
  SurfaceElement e;
  e.at = closestSurfacePoint(m, at);
  e.matrix = elementMatrix(ElementType::Source, 1.0);
  e.decay = decay;
  return e;
}

// One source on bunny_small (subdivided once, at input vertex 0.33 n) with
// 50 and 200 times the default decay: no vertex is left without a direction
// (only the element's own vertex, where its field is exactly zero, could
// be), no singularity sits on a face whose values collapsed, and the
// singularities are those of the default decay (18). Before the fix the
// same designs gave 21 and 10 singularities (plan-14 §1.3: 7 of them on
// faces touching exactly-zero vertices).
TEST(FarField, LargeDecaysLeaveNoVertexWithoutDirection) {
  const auto mesh = bunnySubdivided();
  const Mesh& m = *mesh;
  const PolarMapper mapper(mesh);
  const double base = defaultDecay(m.bboxDiagonal());
  // One element's decay only scales its field's magnitude: its directions,
  // hence its singularities, are those of any decay.
  const std::vector<Singularity> reference =
      findSingularities(surfaceDesignField(mapper, {source(m, inputVertex(0.33), base)}));
  for (const double factor : {50.0, 200.0}) {
    SCOPED_TRACE(factor);
    const SurfaceElement e = source(m, inputVertex(0.33), factor * base);
    const VectorField f = surfaceDesignField(mapper, {e});
    int zeros = 0;
    for (int v = 0; v < f.size(); ++v) zeros += f.value(v) == Vec2::Zero();
    EXPECT_LE(zeros, 1);
    const std::vector<Singularity> s = findSingularities(f);
    ASSERT_EQ(s.size(), reference.size());
    for (size_t i = 0; i < s.size(); ++i) {
      EXPECT_EQ(s[i].point.face, reference[i].point.face);
      EXPECT_EQ(s[i].index, reference[i].index);
      // Only the magnitude changed: a star node's node/focus call rests on
      // rounding (SingularityOptions::node_tolerance), its Conley class not.
      EXPECT_EQ(conleyClass(s[i].type), conleyClass(reference[i].type));
    }
    int touching = 0;
    for (const Singularity& x : s)
      for (int c = 0; c < 3; ++c) touching += f.value(m.face(x.point.face)[c]) == Vec2::Zero();
    EXPECT_LE(touching, 1);  // at most the designed source at its own vertex
    // The directions are the basis field's wherever its weight is a normal
    // number (denormal weights lose digits), and the vertices where it
    // underflowed to zero now have one.
    const std::vector<Vec2> one = surfaceBasisField(mapper.compute(e.at), e);
    int underflowed = 0;
    for (int v = 0; v < f.size(); ++v) {
      if (one[v] == Vec2::Zero()) {
        underflowed += f.value(v) != Vec2::Zero();
        continue;
      }
      if (one[v].norm() < 1e-290) continue;
      ASSERT_NEAR(std::atan2(f.value(v).y(), f.value(v).x()), std::atan2(one[v].y(), one[v].x()),
                  1e-12)
          << v;
    }
    std::printf(
        "[ far field ] decay x%g: %d vertices whose weight underflowed to zero, %d zero "
        "vertices now, %zu singularities, %d touching a zero vertex\n",
        factor, underflowed, zeros, s.size(), touching);
    if (factor == 200.0) {
      EXPECT_GT(underflowed, 1000);
    }
  }
}

// With the default decay nothing underflows on the bundled meshes: the design
// field is exactly the element-order sum of the basis fields, bit for bit.
TEST(FarField, DefaultDecayFieldIsThePlainSum) {
  const auto mesh = bunnySubdivided();
  const Mesh& m = *mesh;
  const PolarMapper mapper(mesh);
  const double d = defaultDecay(m.bboxDiagonal());
  std::vector<SurfaceElement> els{source(m, inputVertex(0.1), d), source(m, inputVertex(0.5), d),
                                  source(m, inputVertex(0.77), 2 * d)};
  els[1].matrix = elementMatrix(ElementType::Saddle, 1.5);
  const VectorField f = surfaceDesignField(mapper, els);
  std::vector<Vec2> sum(m.numVertices(), Vec2::Zero());
  for (const SurfaceElement& e : els) {
    const std::vector<Vec2> one = surfaceBasisField(mapper.compute(e.at), e);
    for (int v = 0; v < m.numVertices(); ++v) sum[v] += one[v];
  }
  for (int v = 0; v < m.numVertices(); ++v) ASSERT_EQ(f.value(v), sum[v]) << v;
}

}  // namespace
}  // namespace vfd
