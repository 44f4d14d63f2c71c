#include <gtest/gtest.h>

#include <Eigen/Eigenvalues>
#include <Eigen/Geometry>
#include <Eigen/LU>
#include <cmath>
#include <memory>
#include <numbers>
#include <random>

#include "core/element_types.hpp"
#include "core/linear_field.hpp"
#include "vfd/core/analysis/poincare_index.hpp"
#include "vfd/core/analysis/singularities.hpp"
#include "vfd/core/analysis/surface_singularity.hpp"
#include "vfd/core/document/design_field.hpp"
#include "vfd/core/field/face_quantities.hpp"
#include "vfd/core/field/sample_grid.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/mesh/io/mesh_io.hpp"
#include "vfd/core/mesh/subdivision.hpp"
#include "vfd/core/utilities/errors.hpp"

namespace vfd {
namespace {

using test::expectedType;
using test::linearField;

TEST(Singularities, EachElementAloneGivesOneSingularityOfItsTypeAtItsPosition) {
  std::mt19937 rng(5);
  std::uniform_real_distribution<double> u(40, 472), k(0.3, 3.0), ang(-3, 3), sc(0.5, 2.0);
  const ElementType types[] = {ElementType::Source, ElementType::Sink, ElementType::Saddle,
                               ElementType::CwCenter, ElementType::CcwCenter};
  for (int trial = 0; trial < 20; ++trial) {
    for (ElementType t : types) {
      Design d;
      d.domain.size = Vec2(512, 512);
      d.domain.resolution = 64;
      Element e;
      e.type = t;
      e.at = Vec3(u(rng), u(rng), 0);
      e.strength = k(rng);
      e.rotation = ang(rng);
      // Anisotropic centers stay centers: trace(R M S R^T) = trace(M S) = 0.
      e.scale = Vec2(sc(rng), sc(rng));
      d.elements.push_back(e);
      const DesignedField df = buildDesignField(d);
      const auto s = findSingularities(df.field);
      ASSERT_EQ(s.size(), 1u) << toString(t) << " trial " << trial;
      EXPECT_EQ(s[0].type, expectedType(t)) << toString(t) << " trial " << trial;
      EXPECT_EQ(s[0].index, t == ElementType::Saddle ? -1 : 1);
      // Within one triangle: the cell diagonal.
      EXPECT_LE((s[0].position - e.at).norm(), 8.0 * std::sqrt(2.0)) << toString(t);
    }
  }
  Design reg;
  Element e;
  e.type = ElementType::Regular;
  e.at = Vec3(100, 100, 0);
  e.vector = Vec3(1, 2, 0);
  reg.elements.push_back(e);
  EXPECT_TRUE(findSingularities(buildDesignField(reg).field).empty());
}

// A linear field on the grid is represented exactly: the singularity is
// -A^-1 b and the Jacobian's eigenvalues are A's.
TEST(Singularities, LinearFieldGivesExactZeroAndEigenvalues) {
  auto mesh = std::make_shared<const Mesh>(makePlaneGrid(10, 10, 10, 10));
  struct Case {
    Mat2 a;
    SingularityType type;
  };
  const Case cases[] = {
      {(Mat2() << 1.3, 0.2, -0.1, 0.9).finished(), SingularityType::Source},
      {(Mat2() << -1.0, 0.5, 0.1, -2.0).finished(), SingularityType::Sink},
      {(Mat2() << 0.7, 1.1, 0.9, -0.8).finished(), SingularityType::Saddle},
      {(Mat2() << 0.2, -1.0, 1.0, 0.2).finished(), SingularityType::RepellingFocus},
      {(Mat2() << -0.3, 1.0, -1.2, -0.3).finished(), SingularityType::AttractingFocus},
      {(Mat2() << 0.0, -1.5, 1.5, 0.0).finished(), SingularityType::CcwCenter},
      {(Mat2() << 0.0, 0.8, -0.8, 0.0).finished(), SingularityType::CwCenter},
  };
  std::mt19937 rng(9);
  std::uniform_real_distribution<double> u(1.0, 9.0);
  for (const Case& c : cases) {
    for (int rep = 0; rep < 5; ++rep) {
      const Vec2 zero(u(rng), -u(rng));  // frame coordinates: y is negated
      const Vec2 b = -c.a * zero;
      const VectorField f = linearField(mesh, c.a, b);
      const auto s = findSingularities(f);
      ASSERT_EQ(s.size(), 1u);
      const Vec2 pos = mesh->faceFrame(s[0].point.face).toLocal(s[0].position);
      const Vec2 expect = -c.a.inverse() * b;
      EXPECT_NEAR((pos - expect).norm(), 0.0, 1e-9);
      EXPECT_NEAR((s[0].jacobian - c.a).norm(), 0.0, 1e-9);
      Eigen::EigenSolver<Mat2> es(c.a);
      std::complex<double> e0 = es.eigenvalues()[0], e1 = es.eigenvalues()[1];
      if (e0.real() < e1.real() || (e0.real() == e1.real() && e0.imag() < e1.imag()))
        std::swap(e0, e1);
      EXPECT_NEAR(std::abs(s[0].eigenvalues[0] - e0), 0.0, 1e-9);
      EXPECT_NEAR(std::abs(s[0].eigenvalues[1] - e1), 0.0, 1e-9);
      EXPECT_EQ(s[0].type, c.type);
    }
  }
}

TEST(Singularities, SaddleDirectionsAreTheEigenvectors) {
  auto mesh = std::make_shared<const Mesh>(makePlaneGrid(10, 10, 10, 10));
  Mat2 a;
  a << 0.7, 1.1, 0.9, -0.8;
  const VectorField f = linearField(mesh, a, -a * Vec2(4.3, -5.6));
  const auto s = findSingularities(f);
  ASSERT_EQ(s.size(), 1u);
  ASSERT_EQ(s[0].type, SingularityType::Saddle);
  const Frame& fr = mesh->faceFrame(s[0].point.face);
  const Vec2 out = fr.toLocal(s[0].outgoing), in = fr.toLocal(s[0].incoming);
  EXPECT_NEAR(out.norm(), 1.0, 1e-12);
  EXPECT_NEAR((a * out - s[0].eigenvalues[0].real() * out).norm(), 0.0, 1e-12);
  EXPECT_NEAR((a * in - s[0].eigenvalues[1].real() * in).norm(), 0.0, 1e-12);
  EXPECT_GT(s[0].eigenvalues[0].real(), 0);
  EXPECT_LT(s[0].eigenvalues[1].real(), 0);
}

// A zero exactly on an interior edge or vertex is found once.
TEST(Singularities, ZeroOnEdgeOrVertexFoundOnce) {
  auto mesh = std::make_shared<const Mesh>(makePlaneGrid(8, 8, 8, 8));
  const Mat2 a = Mat2::Identity();
  for (const Vec2& z : {Vec2(4, -4), Vec2(4.5, -4), Vec2(4, -4.5), Vec2(4.5, -4.5)}) {
    const auto s = findSingularities(linearField(mesh, a, -z));
    ASSERT_EQ(s.size(), 1u) << z.transpose();
    EXPECT_NEAR((mesh->faceFrame(s[0].point.face).toLocal(s[0].position) - z).norm(), 0, 1e-12);
    EXPECT_EQ(s[0].type, SingularityType::Source);
  }
}

TEST(Singularities, ClassificationTolerances) {
  SingularityOptions o;
  EXPECT_EQ(classifyJacobian(Mat2::Zero(), o), SingularityType::Degenerate);
  EXPECT_EQ(classifyJacobian((Mat2() << 1, 0, 0, 1e-12).finished(), o),
            SingularityType::Degenerate);
  EXPECT_EQ(classifyJacobian((Mat2() << 1, 0, 0, 1e-6).finished(), o), SingularityType::Source);
  // |Re| / |lambda| = 0.005 < 2e-2: center; 0.05: focus.
  EXPECT_EQ(classifyJacobian((Mat2() << 0.005, -1, 1, 0.005).finished(), o),
            SingularityType::CcwCenter);
  EXPECT_EQ(classifyJacobian((Mat2() << 0.05, -1, 1, 0.05).finished(), o),
            SingularityType::RepellingFocus);
  EXPECT_EQ(classifyJacobian((Mat2() << -0.05, 1, -1, -0.05).finished(), o),
            SingularityType::AttractingFocus);
  // An isotropic node turned by pi (rounding leaves 1e-16 of curl) stays a
  // node; a turn of 1e-4 is a focus.
  const Mat2 half_turn = Eigen::Rotation2Dd(std::numbers::pi).toRotationMatrix();
  EXPECT_EQ(classifyJacobian(half_turn * Mat2::Identity(), o), SingularityType::Sink);
  EXPECT_EQ(classifyJacobian(half_turn * -Mat2::Identity(), o), SingularityType::Source);
  const Mat2 small_turn = Eigen::Rotation2Dd(1e-4).toRotationMatrix();
  EXPECT_EQ(classifyJacobian(small_turn, o), SingularityType::RepellingFocus);
}

// Winding number of the field along the domain boundary, sampled densely and
// independently of the per-face index code (ccw about the normal: in frame
// coordinates (x, -y) the path (0,0) -> (0,H) -> (W,H) -> (W,0) in document
// coordinates is counter-clockwise).
int sampledBoundaryWinding(const VectorField& field, double w, double h) {
  const PlanarLocator loc(field.mesh());
  const Vec2 corners[] = {{0, 0}, {0, h}, {w, h}, {w, 0}, {0, 0}};
  const int n = 4000;
  double total = 0;
  Vec2 prev = Vec2::Zero();
  bool first = true;
  for (int side = 0; side < 4; ++side)
    for (int i = 0; i <= n; ++i) {
      const Vec2 p = corners[side] + (corners[side + 1] - corners[side]) * (double(i) / n);
      const SurfacePoint sp = loc.locate(p.x(), p.y());
      const Vec3 v = field.evaluateWorld(sp);
      const Vec2 fv(v.x(), -v.y());
      if (!first) total += std::atan2(prev.x() * fv.y() - prev.y() * fv.x(), prev.dot(fv));
      prev = fv;
      first = false;
    }
  return static_cast<int>(std::lround(total / (2 * std::numbers::pi)));
}

TEST(Singularities, IndexSumEqualsBoundaryWindingFor500RandomDesigns) {
  std::mt19937 rng(2026);
  std::uniform_real_distribution<double> pos(10, 502), k(0.2, 3), ang(-3.2, 3.2), sc(0.4, 2.5),
      dec(1e-5, 2e-3), vec(-2, 2), coin(0, 1);
  std::uniform_int_distribution<int> count(1, 12), type(0, 5);
  auto mesh = std::make_shared<const Mesh>(makePlaneGrid(512, 512, 40, 40));
  for (int trial = 0; trial < 500; ++trial) {
    Design d;
    d.domain.size = Vec2(512, 512);
    const int n = count(rng);
    for (int i = 0; i < n; ++i) {
      Element e;
      e.type = static_cast<ElementType>(type(rng));
      e.at = Vec3(pos(rng), pos(rng), 0);
      e.strength = k(rng);
      e.rotation = ang(rng);
      e.scale = Vec2(sc(rng), sc(rng));
      if (coin(rng) < 0.5) e.decay = dec(rng);
      e.vector = Vec3(vec(rng), vec(rng), 0) * 100;
      if (e.vector.squaredNorm() == 0) e.vector = Vec3(1, 0, 0);
      d.elements.push_back(e);
    }
    const DesignedField df = buildPlanarDesignField(d, mesh, Vec2(512, 512));
    const auto s = findSingularities(df.field);
    int sum = 0;
    for (const auto& x : s) sum += x.index;
    const PoincareIndexResult ref = poincareIndices(df.field);
    ASSERT_EQ(sum, ref.index_sum) << trial;
    ASSERT_EQ(s.size(), ref.singular_faces.size()) << trial;
    ASSERT_EQ(sum, sampledBoundaryWinding(df.field, 512, 512)) << "trial " << trial;
    for (const auto& x : s) {
      ASSERT_GE(x.point.bary.minCoeff(), 0.0);
      ASSERT_NEAR(x.point.bary.sum(), 1.0, 1e-12);
    }
  }
}

// The multithreaded index pass gives the same singularities for any thread
// count, and the same per-face indices as poincareIndices.
TEST(Singularities, ThreadCountDoesNotChangeTheResult) {
  Design d;
  d.domain.size = Vec2(512, 512);
  d.domain.resolution = 96;
  std::mt19937 rng(31);
  std::uniform_real_distribution<double> pos(20, 492), ang(-3, 3);
  for (int i = 0; i < 10; ++i) {
    Element e;
    e.type = static_cast<ElementType>(i % 5);
    e.at = Vec3(pos(rng), pos(rng), 0);
    e.rotation = ang(rng);
    d.elements.push_back(e);
  }
  d.decay = 2e-4;
  const DesignedField df = buildDesignField(d);
  const PoincareIndexResult ref = poincareIndices(df.field);
  const PoincareIndexResult fast1 = fastPoincareIndices(df.field, 1);
  const PoincareIndexResult fast2 = fastPoincareIndices(df.field, 2);
  EXPECT_EQ(fast1.face_index, ref.face_index);
  EXPECT_EQ(fast2.face_index, ref.face_index);
  EXPECT_EQ(fast2.singular_faces, ref.singular_faces);
  SingularityOptions one;
  one.threads = 1;
  SingularityOptions two;
  two.threads = 2;
  const auto a = findSingularities(df.field, one), b = findSingularities(df.field, two);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GE(a.size(), 5u);
  for (size_t i = 0; i < a.size(); ++i) {
    EXPECT_EQ(a[i].id, static_cast<int>(i));
    EXPECT_EQ(a[i].point.face, b[i].point.face);
    EXPECT_EQ(a[i].position, b[i].position);
    EXPECT_EQ(a[i].type, b[i].type);
  }
}

void expectSameSingularities(const std::vector<Singularity>& a, const std::vector<Singularity>& b) {
  ASSERT_EQ(a.size(), b.size());
  for (size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE(testing::Message() << "singularity " << i);
    EXPECT_EQ(a[i].id, b[i].id);
    EXPECT_EQ(a[i].type, b[i].type);
    EXPECT_EQ(a[i].index, b[i].index);
    EXPECT_EQ(a[i].point.face, b[i].point.face);
    EXPECT_EQ(a[i].point.bary, b[i].point.bary);
    EXPECT_EQ(a[i].position, b[i].position);
    EXPECT_EQ(a[i].jacobian, b[i].jacobian);
    EXPECT_EQ(a[i].eigenvalues[0], b[i].eigenvalues[0]);
    EXPECT_EQ(a[i].eigenvalues[1], b[i].eigenvalues[1]);
    EXPECT_EQ(a[i].incoming, b[i].incoming);
    EXPECT_EQ(a[i].outgoing, b[i].outgoing);
  }
}

// Random values on the vertices within `radius` of a random vertex (or, when
// zero_at_vertex, a zero placed exactly on it): the singularities appear,
// vanish and move there; updateSingularities must equal the full search.
void expectUpdateEqualsFullSearch(VectorField field, unsigned seed, double radius, int rounds) {
  const Mesh& m = field.mesh();
  std::mt19937 rng(seed);
  std::uniform_int_distribution<int> vertex(0, m.numVertices() - 1);
  std::normal_distribution<double> g;
  std::vector<Singularity> known = findSingularities(field);
  int created = 0;
  for (int round = 0; round < rounds; ++round) {
    SCOPED_TRACE(testing::Message() << "round " << round);
    const VectorField before = field;
    const Vec3 c = m.position(vertex(rng));
    for (int v = 0; v < m.numVertices(); ++v)
      if ((m.position(v) - c).norm() <= radius) field.setValue(v, Vec2(g(rng), g(rng)));
    if (round % 3 == 2) field.setValue(vertex(rng), Vec2(0, 0));  // a zero on a vertex
    const std::vector<int> changed = changedVertices(before, field);
    ASSERT_FALSE(changed.empty());
    const std::vector<Singularity> full = findSingularities(field);
    created += std::abs(static_cast<int>(full.size()) - static_cast<int>(known.size()));
    known = updateSingularities(field, known, changed);
    expectSameSingularities(known, full);
  }
  EXPECT_GT(created, 0);  // the rounds did change the singularities
}

TEST(Singularities, UpdateAfterALocalChangeEqualsTheFullSearchOnAPlane) {
  auto mesh = std::make_shared<const Mesh>(makePlaneGrid(512, 512, 64, 64));
  std::mt19937 rng(5);
  std::normal_distribution<double> g;
  VectorField f(mesh);
  for (int v = 0; v < mesh->numVertices(); ++v)
    f.setValue(v, Vec2(1.0 + 0.2 * g(rng), 0.2 * g(rng)));  // few singularities to start
  expectUpdateEqualsFullSearch(f, 11, 30.0, 12);
}

// Curved and subdivided: non-Euclidean vertices, whose singularities take the
// Jacobian of their whole 1-ring (a change one vertex away matters).
TEST(Singularities, UpdateAfterALocalChangeEqualsTheFullSearchOnTheBunny) {
  const Mesh base = loadMesh(std::string(VFD_SOURCE_DIR) + "/meshes/bunny_small.obj").mesh;
  for (int level : {0, 1}) {
    SCOPED_TRACE(testing::Message() << "subdivision level " << level);
    auto mesh = std::make_shared<const Mesh>(subdivide(base, level).mesh);
    std::mt19937 rng(9);
    std::normal_distribution<double> g;
    VectorField f(mesh);
    for (int v = 0; v < mesh->numVertices(); ++v) f.setValue(v, Vec2(g(rng), g(rng)));
    expectUpdateEqualsFullSearch(f, 13 + level, 2.5 * mesh->meanEdgeLength(), 12);
  }
}

// A zero exactly on a non-Euclidean vertex v takes the Jacobian of v's whole
// 1-ring: changing one neighbour of v changes that singularity even when the
// neighbour is not a corner of the face that reports it.
TEST(Singularities, UpdateAfterANeighbourOfAVertexSingularityChanges) {
  auto mesh = std::make_shared<const Mesh>(
      loadMesh(std::string(VFD_SOURCE_DIR) + "/meshes/bunny_small.obj").mesh);
  const Mesh& m = *mesh;
  std::mt19937 rng(21);
  std::normal_distribution<double> g;
  VectorField f(mesh);
  for (int v = 0; v < m.numVertices(); ++v) f.setValue(v, Vec2(g(rng), g(rng)));
  int tested = 0;
  for (int v : {100, 700, 1300}) {
    ASSERT_FALSE(m.isEuclidean(v));
    f.setValue(v, Vec2(0, 0));
    std::vector<Singularity> known = findSingularities(f);
    int at_v = -1;
    for (const Singularity& s : known)
      for (int c = 0; c < 3; ++c)
        if (m.face(s.point.face)[c] == v && s.point.bary[c] == 1.0) at_v = s.point.face;
    if (at_v < 0) continue;  // index 0 at v for this field
    for (int h : m.outgoing(v)) {
      const int u = m.face(Mesh::faceOf(h))[(Mesh::cornerOf(h) + 1) % 3];
      const auto& t = m.face(at_v);
      if (t[0] == u || t[1] == u || t[2] == u) continue;
      const VectorField before = f;
      f.setValue(u, 1.3 * f.value(u) + Vec2(0.1, 0));
      known = updateSingularities(f, known, changedVertices(before, f));
      expectSameSingularities(known, findSingularities(f));
      ++tested;
    }
  }
  EXPECT_GE(tested, 3);
}

TEST(Singularities, UpdateWithNothingChangedKeepsTheList) {
  auto mesh = std::make_shared<const Mesh>(makePlaneGrid(64, 64, 16, 16));
  std::mt19937 rng(3);
  std::normal_distribution<double> g;
  VectorField f(mesh);
  for (int v = 0; v < mesh->numVertices(); ++v) f.setValue(v, Vec2(g(rng), g(rng)));
  const auto full = findSingularities(f);
  ASSERT_GT(full.size(), 3u);
  EXPECT_TRUE(changedVertices(f, f).empty());
  expectSameSingularities(updateSingularities(f, full, {}), full);
  VectorField other(std::make_shared<const Mesh>(makePlaneGrid(64, 64, 8, 8)));
  EXPECT_THROW(changedVertices(f, other), InvalidInputError);
  const int outside[] = {mesh->numVertices()};
  EXPECT_THROW(updateSingularities(f, full, outside), InvalidInputError);
}

TEST(FaceQuantities, DivergenceAndCurlOfALinearFieldAreExact) {
  auto mesh = std::make_shared<const Mesh>(makePlaneGrid(7, 5, 9, 6));
  Mat2 a;
  a << 0.3, -1.7, 0.6, 1.1;
  const VectorField f = linearField(mesh, a, Vec2(0.4, -0.2));
  const auto dc = faceDivCurls(f, 2);
  for (int i = 0; i < mesh->numFaces(); ++i) {
    EXPECT_NEAR(dc[i].divergence, a.trace(), 1e-12);
    EXPECT_NEAR(dc[i].curl, a(1, 0) - a(0, 1), 1e-12);
  }
  // A ccw center has positive curl and no divergence.
  const VectorField c = linearField(mesh, (Mat2() << 0, -1, 1, 0).finished(), Vec2::Zero());
  EXPECT_NEAR(faceDivCurl(c, 3).curl, 2.0, 1e-12);
  EXPECT_NEAR(faceDivCurl(c, 3).divergence, 0.0, 1e-12);
}

// A cone (apex raised above a hexagon fan): the apex is non-Euclidean, its
// faces are non-linear, and the zero is found by locateSingularityNonlinear.
TEST(SurfaceSingularity, NonlinearFaceZeroIsAZero) {
  std::vector<Vec3> pos{Vec3(0, 0, 0.8)};
  for (int i = 0; i < 6; ++i) {
    const double t = 2 * std::numbers::pi * i / 6;
    pos.emplace_back(std::cos(t), std::sin(t), 0);
  }
  std::vector<Eigen::Vector3i> tris;
  for (int i = 0; i < 6; ++i) tris.emplace_back(0, 1 + i, 1 + (i + 1) % 6);
  auto mesh = std::make_shared<const Mesh>(std::move(pos), std::move(tris));
  ASSERT_FALSE(mesh->isEuclidean(0));
  ASSERT_FALSE(mesh->isLinearFace(0));
  // A field with a zero inside face 0: values of a source centred at a point
  // of face 0, each expressed in the vertex's own frame.
  const Vec3 center = 0.5 * mesh->position(0) + 0.25 * mesh->position(1) + 0.25 * mesh->position(2);
  VectorField field(mesh);
  for (int v = 0; v < mesh->numVertices(); ++v)
    field.setValue(v, mesh->vertexFrame(v).toLocal(mesh->position(v) - center));
  const auto idx = poincareIndices(field);
  ASSERT_EQ(idx.face_index[0], 1);
  const Vec2 x = locateSingularityNonlinear(field, 0);
  EXPECT_GE(barycentricOf(*mesh, 0, x).minCoeff(), -1e-12);
  const double scale = field.value(1).norm();
  EXPECT_LT(field.evaluateLocal(0, x).norm(), 1e-9 * scale);
  const auto s = findSingularities(field);
  int in_face0 = 0;
  for (const auto& si : s)
    if (si.point.face == 0) {
      ++in_face0;
      EXPECT_EQ(si.type, SingularityType::Source);
    }
  EXPECT_EQ(in_face0, 1);
}

}  // namespace
}  // namespace vfd
