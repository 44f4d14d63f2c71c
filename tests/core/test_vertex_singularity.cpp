// Issue 5: a singularity exactly at (or within rounding of) a vertex with
// non-zero angle defect. Its neighbourhood spans every face of the vertex's
// 1-ring, so it is classified from the Jacobian fitted in the vertex's
// tangent plane (normalized angles, §6.2.1), whichever face reports it.
#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <memory>
#include <string>

#include "element_types.hpp"
#include "linear_field.hpp"
#include "test_support.hpp"
#include "vfd/core/elements.hpp"
#include "vfd/core/face_quantities.hpp"
#include "vfd/core/generators.hpp"
#include "vfd/core/mesh_io.hpp"
#include "vfd/core/singularities.hpp"
#include "vfd/core/subdivision.hpp"
#include "vfd/core/surface_basis.hpp"

namespace vfd {
namespace {

using test::expectedType;

// Interior vertex of largest angle defect of the given sign up to 0.5 rad
// (the original vertices of a 4-fold subdivided mesh are the only
// non-Euclidean ones). At sharper vertices the designed basis fields are not
// of the element's type any more (the saddle's 1-ring winding is 0 at the
// cow's +0.99 rad vertex, the centers spiral at its most negative one): a
// polar-map matter, not one of classification.
int mostCurvedVertex(const Mesh& m, double sign) {
  int best = -1;
  for (int v = 0; v < m.numVertices(); ++v) {
    const double k = sign * m.gaussianCurvature(v);
    if (!m.isBoundaryVertex(v) && !m.isEuclidean(v) && k > 0 && k < 0.5 &&
        (best < 0 || k > sign * m.gaussianCurvature(best)))
      best = v;
  }
  return best;
}

// The element at vertex v (offset = 0) or within rounding of it: a surface
// point of one of its faces.
SurfaceElement elementAtVertex(const Mesh& m, int v, ElementType type, double decay, double offset) {
  SurfaceElement e;
  const int h = m.outgoing(v).front();
  Vec3 bary = Vec3::Constant(0.5 * offset);
  bary[Mesh::cornerOf(h)] = 1.0 - offset;
  e.at = SurfacePoint{Mesh::faceOf(h), bary};
  e.matrix = elementMatrix(type, 1.0);
  e.decay = decay;
  return e;
}

void expectOneSingularityOfTypeAt(const std::shared_ptr<const Mesh>& mesh, double sign, const char* name) {
  const int q = mostCurvedVertex(*mesh, sign);
  ASSERT_GE(q, 0) << name;
  ASSERT_GT(std::abs(mesh->gaussianCurvature(q)), 0.3) << name;
  ::testing::Test::RecordProperty(std::string(name) + "_angle_defect", std::to_string(mesh->gaussianCurvature(q)));
  PolarMapper mapper(mesh);
  const double d = mesh->bboxDiagonal();
  // The designed source on the cow turns by |Im| / |lambda| ~ 1e-3 in the
  // 1-ring (its polar angles are not exactly the normalized angles): a node
  // for this test, well below the 2e-2 that separates centers.
  SingularityOptions options;
  options.node_tolerance = 1e-2;
  for (double offset : {0.0, 1e-13})
  for (ElementType type : {ElementType::Source, ElementType::Sink, ElementType::Saddle,
                           ElementType::CwCenter, ElementType::CcwCenter}) {
    SCOPED_TRACE(std::string(name) + ": " + toString(expectedType(type)) + " at offset " + std::to_string(offset));
    const VectorField field =
        surfaceDesignField(mapper, {elementAtVertex(*mesh, q, type, 16.0 / (d * d), offset)});
    const auto sings = findSingularities(field, options);
    int at_q = 0, sum = 0;
    const double near = 1e-6 * mesh->meanEdgeLength();
    for (const auto& s : sings) {
      sum += s.index;
      if ((s.position - mesh->position(q)).norm() > near) continue;
      ++at_q;
      EXPECT_STREQ(toString(s.type), toString(expectedType(type)));
      EXPECT_EQ(s.index, type == ElementType::Saddle ? -1 : 1);
    }
    EXPECT_EQ(at_q, 1);
    EXPECT_EQ(sum, mesh->eulerCharacteristic());
    // Whichever incident face reports it, the type is the same.
    for (int h : mesh->outgoing(q)) {
      const int f = Mesh::faceOf(h);
      const Singularity s = makeSingularity(field, f, mesh->cornerLocal(f, Mesh::cornerOf(h)), 1, options);
      EXPECT_STREQ(toString(s.type), toString(expectedType(type))) << "reported by face " << f;
    }
  }
}

TEST(VertexSingularity, ElementsAtACurvedVertexOfASubdividedIcosphere) {
  expectOneSingularityOfTypeAt(std::make_shared<Mesh>(subdivide(makeIcosphere(1.0, 1), 1).mesh), 1.0,
                               "icosphere");
}

TEST(VertexSingularity, ElementsAtACurvedVertexOfTheSubdividedCow) {
  const auto path = test::sourceDir() / "meshes" / "cow.obj";
  expectOneSingularityOfTypeAt(std::make_shared<Mesh>(subdivide(loadMesh(path).mesh, 1).mesh), -1.0, "cow");
}

// On a flat 1-ring the fit is exact: a linear field's matrix, at interior and
// boundary vertices alike.
TEST(VertexSingularity, VertexJacobianOfALinearFieldIsExact) {
  const auto mesh = std::make_shared<Mesh>(makePlaneGrid(3.0, 2.0, 7, 5));
  const Mat2 a = (Mat2() << 0.7, -1.3, 0.4, -0.2).finished();
  const VectorField field = test::linearField(mesh, a, Vec2(0.3, -0.1));
  for (int v = 0; v < mesh->numVertices(); ++v)
    EXPECT_LT((vertexJacobian(field, v) - a).norm(), 1e-12 * a.norm()) << "vertex " << v;
}

}  // namespace
}  // namespace vfd
