#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <memory>
#include <numbers>
#include <random>

#include "core/random_field.hpp"
#include "core/surface_test_meshes.hpp"
#include "test_support.hpp"
#include "vfd/core/analysis/poincare_index.hpp"
#include "vfd/core/analysis/separatrices.hpp"
#include "vfd/core/analysis/singularities.hpp"
#include "vfd/core/document/design_field.hpp"
#include "vfd/core/field/elements.hpp"
#include "vfd/core/field/surface_basis.hpp"
#include "vfd/core/mesh/corner_transport.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/mesh/io/mesh_io.hpp"
#include "vfd/core/mesh/subdivision.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/rotation.hpp"

namespace vfd {
namespace {

SurfaceElement singular(const Mesh& m, ElementType type, const Vec3& at, double decay,
                        double strength = 1.0) {
  SurfaceElement e;
  e.at = closestSurfacePoint(m, at);
  e.matrix = elementMatrix(type, strength);
  e.decay = decay;
  return e;
}

SurfaceElement regular(const Mesh& m, const Vec3& at, const Vec3& v, double decay) {
  SurfaceElement e;
  e.at = closestSurfacePoint(m, at);
  e.regular = true;
  e.vector = projectToFace(m, e.at.face, v);
  e.decay = decay;
  return e;
}

// A curved mesh with Euclidean and non-Euclidean vertices: the paper's 4-fold
// subdivision of an icosphere (§6.2.1).
std::shared_ptr<Mesh> subdividedSphere(int levels) {
  return std::make_shared<Mesh>(subdivide(makeIcosphere(1.0, levels), 1).mesh);
}

std::vector<SurfaceElement> randomDesign(const Mesh& m, std::mt19937& rng) {
  std::uniform_int_distribution<int> count(1, 4), face(0, m.numFaces() - 1), type(0, 5);
  std::uniform_real_distribution<double> u(0, 1);
  const double D = m.bboxDiagonal();
  std::vector<SurfaceElement> out;
  const int k = count(rng);
  for (int i = 0; i < k; ++i) {
    SurfaceElement e;
    Vec3 b(u(rng) + 1e-3, u(rng) + 1e-3, u(rng) + 1e-3);
    e.at = SurfacePoint{face(rng), b / b.sum()};
    const auto t = static_cast<ElementType>(type(rng));
    e.regular = t == ElementType::Regular;
    e.matrix = transformedElementMatrix(t, 0.5 + 1.5 * u(rng), kPi * (2 * u(rng) - 1),
                                        Vec2(0.5 + 1.5 * u(rng), 0.5 + 1.5 * u(rng)));
    e.vector = (0.5 + u(rng)) * Vec2(std::cos(7 * u(rng)), std::sin(7 * u(rng)));
    e.decay = (0.5 + 15.0 * u(rng)) / (D * D);
    out.push_back(e);
  }
  return out;
}

// Poincaré-Hopf: the index sum equals the Euler characteristic for every
// random design (the rate must be 100 %).
void expectPoincareHopf(std::shared_ptr<const Mesh> mesh, PolarMapMethod method, int designs,
                        const char* name) {
  PolarMapOptions o;
  o.method = method;
  PolarMapper mapper(mesh, o);
  std::mt19937 rng(2024);
  int ok = 0;
  for (int i = 0; i < designs; ++i) {
    const VectorField field = surfaceDesignField(mapper, randomDesign(*mesh, rng));
    const int sum = poincareIndices(field).index_sum;
    if (sum == mesh->eulerCharacteristic()) ++ok;
  }
  EXPECT_EQ(ok, designs) << name;
  ::testing::Test::RecordProperty(std::string(name) + "_rate",
                                  std::to_string(100.0 * ok / designs) + "%");
}

TEST(SurfaceField, PoincareHopfOnIcosphere) {
  expectPoincareHopf(std::make_shared<Mesh>(makeIcosphere(1.0, 3)), PolarMapMethod::TwoRegion, 200,
                     "icosphere");
}

TEST(SurfaceField, PoincareHopfOnTorus) {
  expectPoincareHopf(std::make_shared<Mesh>(makeTorus(1.0, 0.35, 40, 20)),
                     PolarMapMethod::TwoRegion, 200, "torus");
}

TEST(SurfaceField, PoincareHopfOnGenus2) {
  expectPoincareHopf(std::make_shared<Mesh>(makeGenus2(2)), PolarMapMethod::TwoRegion, 200,
                     "genus2");
}

TEST(SurfaceField, PoincareHopfOnSubdividedIcosphere) {
  expectPoincareHopf(subdividedSphere(2), PolarMapMethod::TwoRegion, 200, "icosphere_subdivided");
}

// The team's real closed meshes: 200 designs on those under 2.5K vertices,
// fewer on the larger ones to keep the suite fast.
TEST(SurfaceField, PoincareHopfOnRealClosedMeshes) {
  VFD_REQUIRE_SHARED_DATA();
  const auto dir = test::sharedData() / "meshes";
  for (const char* name : {"bunny_small.obj", "cow.obj", "eight_genus2.obj", "torus.obj",
                           "trefoil_knot.obj", "fandisk.obj", "bunny_closed.obj"}) {
    if (!std::filesystem::exists(dir / name)) continue;
    auto mesh = std::make_shared<Mesh>(loadMesh(dir / name).mesh);
    ASSERT_TRUE(mesh->boundaryLoops().empty()) << name;
    const int v = mesh->numVertices();
    const int designs = v < 2500 ? 200 : v < 4000 ? 60 : v < 10000 ? 30 : 8;
    expectPoincareHopf(mesh, PolarMapMethod::TwoRegion, designs, name);
  }
}

// The same for the vector heat transport ("transport": "vector_heat"), 100
// designs on each generated closed mesh (genus 0, 1, 2).
TEST(SurfaceField, PoincareHopfWithVectorHeatLogMap) {
  expectPoincareHopf(std::make_shared<Mesh>(makeTorus(1.0, 0.35, 32, 16)),
                     PolarMapMethod::VectorHeat, 100, "torus_vector_heat");
  expectPoincareHopf(std::make_shared<Mesh>(makeIcosphere(1.0, 3)), PolarMapMethod::VectorHeat, 100,
                     "icosphere_vector_heat");
  expectPoincareHopf(std::make_shared<Mesh>(makeGenus2(2)), PolarMapMethod::VectorHeat, 100,
                     "genus2_vector_heat");
}

// Fig. 14 left: one source on a sphere gives a dipole: exactly one source and
// one sink (and nothing else).
TEST(SurfaceField, SingleSourceOnSphereIsADipole) {
  auto mesh = std::make_shared<Mesh>(makeIcosphere(1.0, 4));
  for (PolarMapMethod method : {PolarMapMethod::TwoRegion, PolarMapMethod::VectorHeat}) {
    PolarMapOptions o;
    o.method = method;
    PolarMapper mapper(mesh, o);
    const VectorField field = surfaceDesignField(
        mapper, {singular(*mesh, ElementType::Source, Vec3(0.3, 0.5, 0.8).normalized(), 0.5)});
    const auto sings = findSingularities(field);
    ASSERT_EQ(sings.size(), 2u);
    int sources = 0, sinks = 0;
    for (const auto& s : sings) {
      sources += s.type == SingularityType::Source || s.type == SingularityType::RepellingFocus;
      sinks += s.type == SingularityType::Sink || s.type == SingularityType::AttractingFocus;
    }
    EXPECT_EQ(sources, 1);
    EXPECT_EQ(sinks, 1);
    // The source sits at the element; the sink near the antipode.
    for (const auto& s : sings) {
      const double z = s.position.normalized().dot(Vec3(0.3, 0.5, 0.8).normalized());
      if (s.type == SingularityType::Source)
        EXPECT_GT(z, 0.999);
      else
        EXPECT_LT(z, -0.9);
    }
  }
}

// Fig. 14 middle: three regular elements along the torus ring give a field
// without singularities.
TEST(SurfaceField, ThreeRegularElementsOnTorusAreSingularityFree) {
  auto mesh = std::make_shared<Mesh>(makeTorus(1.0, 0.35, 48, 24));
  PolarMapper mapper(mesh);
  std::vector<SurfaceElement> els;
  for (int k = 0; k < 3; ++k) {
    const double a = 2 * kPi * k / 3;
    els.push_back(regular(*mesh, Vec3(1.35 * std::cos(a), 1.35 * std::sin(a), 0),
                          Vec3(-std::sin(a), std::cos(a), 0), 1.0));
  }
  const VectorField field = surfaceDesignField(mapper, els);
  const auto idx = poincareIndices(field);
  EXPECT_EQ(idx.index_sum, 0);
  EXPECT_TRUE(idx.singular_faces.empty()) << idx.singular_faces.size() << " singular faces";
}

// The elements' polar maps run concurrently when there are workers to spare;
// the summed field is bit-for-bit the same for any thread count (a source, a
// centre and two regular elements: maps of both kinds).
TEST(SurfaceField, SameFieldForAnyThreadCount) {
  auto mesh = std::make_shared<Mesh>(makeTorus(1.0, 0.35, 48, 24));
  std::vector<SurfaceElement> els;
  for (int k = 0; k < 2; ++k) {
    const double a = 2 * kPi * k / 3;
    els.push_back(regular(*mesh, Vec3(1.35 * std::cos(a), 1.35 * std::sin(a), 0),
                          Vec3(-std::sin(a), std::cos(a), 0), 1.0));
  }
  els.push_back(singular(*mesh, ElementType::Source, Vec3(-1.35, 0, 0), 2.0));
  els.push_back(singular(*mesh, ElementType::CwCenter, Vec3(0, -1.35, 0), 2.0));
  std::vector<std::vector<Vec2>> results;
  for (int threads : {1, 2, 3}) {
    PolarMapOptions o;
    o.threads = threads;
    const PolarMapper mapper(mesh, o);
    results.push_back(surfaceDesignField(mapper, els).values());
  }
  ASSERT_EQ(results[0].size(), static_cast<size_t>(mesh->numVertices()));
  EXPECT_EQ(results[0], results[1]);
  EXPECT_EQ(results[0], results[2]);
  // And it is the sum of the elements' basis fields taken one at a time.
  const PolarMapper serial(mesh);
  std::vector<Vec2> sum(mesh->numVertices(), Vec2::Zero());
  for (const SurfaceElement& e : els) {
    const std::vector<Vec2> w = surfaceBasisField(serial.compute(e.at), e, 1);
    for (int v = 0; v < mesh->numVertices(); ++v) sum[v] += w[v];
  }
  EXPECT_EQ(results[0], sum);
}

// Fig. 14 right: a clockwise and a counter-clockwise center on the (4-fold
// subdivided) torus: both appear at their elements with their rotation sense,
// with two saddles between them; the index sum is 0.
TEST(SurfaceField, TwoCentersOnTorus) {
  auto mesh = std::make_shared<Mesh>(subdivide(makeTorus(1.0, 0.35, 48, 24), 1).mesh);
  PolarMapper mapper(mesh);
  const Vec3 a(1.35, 0, 0), b(-1.35, 0, 0);
  const VectorField field =
      surfaceDesignField(mapper, {singular(*mesh, ElementType::CwCenter, a, 2.0),
                                  singular(*mesh, ElementType::CcwCenter, b, 2.0)});
  const auto sings = findSingularities(field);
  int sum = 0;
  bool cw = false, ccw = false;
  for (const auto& s : sings) {
    sum += s.index;
    if ((s.position - a).norm() < 0.05) cw = s.type == SingularityType::CwCenter;
    if ((s.position - b).norm() < 0.05) ccw = s.type == SingularityType::CcwCenter;
  }
  EXPECT_EQ(sum, 0);
  EXPECT_TRUE(cw);
  EXPECT_TRUE(ccw);
  EXPECT_EQ(sings.size(), 4u);
}

// ---- Eq. 10 on curved meshes

using test::randomField;

// Vector in face f's frame -> (along edge h, perpendicular into f's side).
Vec2 edgeCoordinates(const Vec2& dir, const Vec2& v) {
  return {v.dot(dir), dir.x() * v.y() - dir.y() * v.x()};
}

TEST(SurfaceField, InterpolationIsContinuousAcrossEveryEdge) {
  for (auto mesh : {subdividedSphere(1), std::make_shared<Mesh>(makeTorus(1, 0.4, 16, 8))}) {
    const VectorField field = randomField(mesh, 5);
    double worst = 0;
    for (int h = 0; h < mesh->numHalfedges(); ++h) {
      const int tw = mesh->twin(h);
      if (tw < 0) continue;
      const int f = Mesh::faceOf(h), g = Mesh::faceOf(tw);
      const int c = Mesh::cornerOf(h), k = Mesh::cornerOf(tw);
      const Vec2 a = mesh->cornerLocal(f, c), b = mesh->cornerLocal(f, (c + 1) % 3);
      const Vec2 ga = mesh->cornerLocal(g, (k + 1) % 3), gb = mesh->cornerLocal(g, k);
      const Vec2 df = (b - a).normalized(), dg = (gb - ga).normalized();
      for (double t : {1e-4, 0.1, 0.37, 0.5, 0.81, 1.0 - 1e-4}) {
        const Vec2 vf = field.evaluateLocal(f, a + t * (b - a));
        const Vec2 vg = field.evaluateLocal(g, ga + t * (gb - ga));
        // The unfolding through the edge maps df to dg and keeps the sides.
        const Vec2 jump = edgeCoordinates(df, vf) - edgeCoordinates(dg, vg);
        worst = std::max(worst, jump.norm());
      }
    }
    EXPECT_LT(worst, 1e-12);
  }
}

// At a vertex, the field approached along any ray of any incident face tends
// to the vertex value (compared in the vertex's tangent space through the
// normalized angles, Fig. 16), with a jump bounded by K * distance.
TEST(SurfaceField, InterpolationIsContinuousAtVertices) {
  auto mesh = subdividedSphere(1);
  const VectorField field = randomField(mesh, 9);
  const double h = mesh->meanEdgeLength();
  for (double eps : {1e-3, 1e-6}) {
    double worst = 0;
    for (int f = 0; f < mesh->numFaces(); ++f)
      for (int c = 0; c < 3; ++c) {
        const Vec2 p = mesh->cornerLocal(f, c);
        const Vec2 e1 = mesh->cornerLocal(f, (c + 1) % 3) - p;
        const Vec2 e2 = mesh->cornerLocal(f, (c + 2) % 3) - p;
        for (double s : {0.1, 0.5, 0.9}) {
          const Vec2 dir = ((1 - s) * e1.normalized() + s * e2.normalized()).normalized();
          const Vec2 x = p + eps * h * dir;
          const double beta = cornerRayAngle(*mesh, f, c, x);
          const Vec2 back = faceToVertexFrame(*mesh, f, c, field.evaluateLocal(f, x), beta);
          const int v = mesh->face(f)[c];
          worst = std::max(worst, (back - field.value(v)).norm() / (eps * h));
        }
      }
    // Lipschitz: the jump per unit distance stays bounded as eps shrinks.
    EXPECT_LT(worst * h, 50.0) << eps;
  }
}

// The planar engine and the surface engine are one code path: on a planar
// mesh a surface basis field evaluated by Eq. 10 is the barycentric blend of
// its vertex values, bit for bit.
TEST(SurfaceField, PlanarMeshReducesToPiecewiseLinear) {
  auto mesh = std::make_shared<Mesh>(makePlaneGrid(4, 4, 8, 8));
  PolarMapper mapper(mesh);
  const VectorField field =
      surfaceDesignField(mapper, {singular(*mesh, ElementType::Saddle, Vec3(1.3, 2.1, 0), 0.3)});
  for (int f = 0; f < mesh->numFaces(); ++f) {
    ASSERT_TRUE(mesh->isLinearFace(f));
    for (int c = 0; c < 3; ++c) {
      ASSERT_EQ(mesh->cornerTransport(f, c), 0.0);
      ASSERT_EQ(mesh->angleScale(mesh->face(f)[c]), 1.0);
    }
    const SurfacePoint p{f, Vec3(0.25, 0.35, 0.4)};
    const auto& t = mesh->face(f);
    EXPECT_EQ(field.evaluate(p),
              Vec2(0.25 * field.value(t[0]) + 0.35 * field.value(t[1]) + 0.4 * field.value(t[2])));
  }
}

// Fig. 15: a non-Euclidean vertex O whose neighbours have zero vectors and
// whose own vector points towards C. Trajectories traced in O's 1-ring with
// the interpolated field never cross each other.
TEST(SurfaceField, TrajectoriesInAOneRingNeverCross) {
  // Pyramid fan: O above a square A, B, C, D (total angle at O < 2 pi).
  std::vector<Vec3> p = {{0, 0, 0.6}, {1, 0, 0}, {0, 1, 0}, {-1, 0, 0}, {0, -1, 0}};
  std::vector<Eigen::Vector3i> f = {{0, 1, 2}, {0, 2, 3}, {0, 3, 4}, {0, 4, 1}};
  auto mesh = std::make_shared<Mesh>(std::move(p), std::move(f));
  ASSERT_FALSE(mesh->isBoundaryVertex(0));
  ASSERT_LT(mesh->angleScale(0), 1.0);  // positive curvature at O
  VectorField field(mesh);
  const Vec3 oc = mesh->position(3) - mesh->position(0);
  field.setValue(0, mesh->vertexFrame(0).toLocal(oc).normalized());
  // Short steps: the polyline's chords must follow the curved trajectories
  // closely enough for a chord test to be meaningful.
  TraceOptions topt;
  topt.max_step = 0.01;
  topt.initial_step = 0.01;
  const std::vector<Singularity> none;
  StreamlineTracer tracer(field, none, topt);
  std::vector<Trajectory> trajs;
  // Seeds on the transversal B-O-D (the flow runs from A's side to C's), each
  // traced forwards and backwards, so distinct seeds give distinct
  // trajectories.
  for (int face : {1, 3})
    for (int i = 0; i < 8; ++i) {
      const double t = (i + 0.5) / 8;
      const SurfacePoint sp{face, Vec3(1 - t - 1e-7, t, 1e-7)};  // just inside, on O-B / O-D
      for (bool forward : {true, false})
        trajs.push_back(tracer.trace(sp.face, sp.local(*mesh), forward));
    }
  // Pairwise segment intersections inside each face (face-local coordinates).
  auto local = [&](int face, const Vec3& x) {
    return mesh->faceFrame(face).toLocal(x - mesh->position(mesh->face(face)[0]));
  };
  auto cross2 = [](const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); };
  int crossings = 0;
  for (size_t i = 0; i < trajs.size(); ++i)
    for (size_t j = i + 1; j < trajs.size(); ++j)
      for (size_t a = 1; a < trajs[i].points.size(); ++a)
        for (size_t b = 1; b < trajs[j].points.size(); ++b) {
          if (trajs[i].faces[a] != trajs[j].faces[b] ||
              trajs[i].faces[a - 1] != trajs[i].faces[a] ||
              trajs[j].faces[b - 1] != trajs[j].faces[b])
            continue;
          const int face = trajs[i].faces[a];
          const Vec2 p0 = local(face, trajs[i].points[a - 1]), p1 = local(face, trajs[i].points[a]);
          const Vec2 q0 = local(face, trajs[j].points[b - 1]), q1 = local(face, trajs[j].points[b]);
          const double d1 = cross2(p1 - p0, q0 - p0), d2 = cross2(p1 - p0, q1 - p0);
          const double d3 = cross2(q1 - q0, p0 - q0), d4 = cross2(q1 - q0, p1 - q0);
          if (d1 * d2 < 0 && d3 * d4 < 0) {
            if (crossings < 3)
              ADD_FAILURE() << "trajectories " << i << " and " << j << " cross in face " << face
                            << " at segments " << a << "/" << trajs[i].points.size() << ", " << b
                            << "/" << trajs[j].points.size() << " p0 " << p0.transpose() << " p1 "
                            << p1.transpose() << " q0 " << q0.transpose() << " q1 "
                            << q1.transpose();
            ++crossings;
          }
        }
  EXPECT_EQ(crossings, 0);
  size_t points = 0;
  for (const auto& t : trajs) points += t.points.size();
  EXPECT_GT(points, 32u * 20);
}

// The design document's mesh domain: load, subdivide, snap, project, sum.
TEST(MeshDesignField, SourceOnASphereFileGivesADipoleAndBadVectorsAreRejected) {
  const auto dir = std::filesystem::temp_directory_path() / "vfd_mesh_design_field_test";
  std::filesystem::create_directories(dir);
  savePly(dir / "ball.ply", makeIcosphere(2.0, 3));
  Design d;
  d.domain.kind = Domain::Kind::Mesh;
  d.domain.path = "ball.ply";
  d.domain.subdivide = 1;
  d.base_dir = dir;
  Element e;
  e.type = ElementType::Source;
  e.at = Vec3(0.05, 0.03, 2.5);  // off the surface: snapped next to the north pole
  d.elements.push_back(e);
  const DesignedField df = buildDesignField(d);
  EXPECT_EQ(df.mesh->numFaces(), 1280 * 4);
  EXPECT_NEAR(df.decay, 16.0 / df.mesh->bboxDiagonal() / df.mesh->bboxDiagonal(), 1e-15);
  const auto sings = findSingularities(df.field);
  ASSERT_EQ(sings.size(), 2u);
  for (const auto& s : sings) {
    if (s.position.z() > 0)
      EXPECT_GT(s.position.z(), 1.99) << toString(s.type);
    else
      EXPECT_LT(s.position.z(), -1.9) << toString(s.type);
    EXPECT_TRUE(s.type == SingularityType::Source || s.type == SingularityType::Sink)
        << toString(s.type) << " at " << s.position.transpose();
  }
  // A regular element whose vector is normal to the surface has no tangent part.
  Element r;
  r.type = ElementType::Regular;
  r.at = Vec3(0.3, 0.2, 2);
  r.vector = df.mesh->faceNormal(closestSurfacePoint(*df.mesh, r.at).face);
  d.elements = {r};
  try {
    buildDesignField(d);
    ADD_FAILURE() << "expected InvalidInputError";
  } catch (const InvalidInputError& err) {
    EXPECT_NE(std::string(err.what()).find("elements[0].vector"), std::string::npos) << err.what();
  }
  std::filesystem::remove_all(dir);
}

}  // namespace
}  // namespace vfd
