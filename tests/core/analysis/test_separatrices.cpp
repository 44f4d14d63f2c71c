#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <string>
#include <vector>

#include "core/linear_field.hpp"
#include "vfd/core/analysis/analysis.hpp"
#include "vfd/core/analysis/separatrices.hpp"
#include "vfd/core/document/design_field.hpp"
#include "vfd/core/document/design_io.hpp"
#include "vfd/core/mesh/generators.hpp"

namespace vfd {
namespace {

using test::linearField;

Element element(ElementType t, double x, double y) {
  Element e;
  e.type = t;
  e.at = Vec3(x, y, 0);
  return e;
}

// Saddle in the middle, sinks left and right on its outgoing axis, sources
// above and below on its incoming axis: the outgoing separatrices run along
// y = 256 into the sinks, the incoming ones along x = 256 from the sources.
// The decay keeps each element's own singularity within one triangle of its
// position (neighbours contribute e^-16 there).
TEST(Separatrices, SaddleSourceSinkConfigurationEndsWhereTheoryPredicts) {
  Design d;
  d.domain.size = Vec2(512, 512);
  d.domain.resolution = 128;
  d.elements = {element(ElementType::Saddle, 256, 256), element(ElementType::Sink, 128, 256),
                element(ElementType::Sink, 384, 256), element(ElementType::Source, 256, 128),
                element(ElementType::Source, 256, 384)};
  d.decay = 1e-3;
  const DesignedField df = buildDesignField(d);
  const FieldTopology t = analyze(df.field);
  int saddle = -1;
  for (const auto& s : t.singularities)
    if (s.type == SingularityType::Saddle && (s.position - Vec3(256, 256, 0)).norm() < 6)
      saddle = s.id;
  ASSERT_GE(saddle, 0);
  int checked = 0;
  for (const Separatrix& sep : t.separatrices) {
    if (sep.saddle != saddle) continue;
    ASSERT_EQ(sep.end, Separatrix::End::Singularity);
    const Singularity& end = t.singularities[sep.end_singularity];
    const Vec3 last = sep.points.back();
    EXPECT_EQ(last, end.position);
    if (sep.kind == Separatrix::Kind::Outgoing) {
      EXPECT_EQ(end.type, SingularityType::Sink);
      EXPECT_TRUE((end.position - Vec3(128, 256, 0)).norm() < 6 ||
                  (end.position - Vec3(384, 256, 0)).norm() < 6);
      for (const Vec3& p : sep.points) EXPECT_NEAR(p.y(), 256.0, 1.0);
    } else {
      EXPECT_EQ(end.type, SingularityType::Source);
      EXPECT_TRUE((end.position - Vec3(256, 128, 0)).norm() < 6 ||
                  (end.position - Vec3(256, 384, 0)).norm() < 6);
      for (const Vec3& p : sep.points) EXPECT_NEAR(p.x(), 256.0, 1.0);
    }
    EXPECT_GT(sep.length, 122.0);
    EXPECT_LT(sep.length, 134.0);
    ++checked;
  }
  EXPECT_EQ(checked, 4);
  // The two outgoing separatrices reach different sinks.
  std::vector<int> sinks;
  for (const Separatrix& sep : t.separatrices)
    if (sep.saddle == saddle && sep.kind == Separatrix::Kind::Outgoing)
      sinks.push_back(sep.end_singularity);
  ASSERT_EQ(sinks.size(), 2u);
  EXPECT_NE(sinks[0], sinks[1]);
}

// On the linear saddle V = (x, -y) (exact on the grid) trajectories keep
// x * y constant; every accepted RK45 step's error estimate stays below the
// stated tolerance.
TEST(Separatrices, Rk45ErrorStaysBelowToleranceAndFollowsHyperbolas) {
  auto mesh = std::make_shared<const Mesh>(makePlaneGrid(20, 20, 20, 20));
  Mat2 a;
  a << 1, 0, 0, -1;
  const Vec2 c(10, -10);  // frame coordinates of the saddle (10, 10)
  const VectorField f = linearField(mesh, a, -a * c);
  TraceOptions opt;
  opt.tolerance = 1e-7;
  const StreamlineTracer tracer(f, {}, opt);
  EXPECT_DOUBLE_EQ(tracer.absoluteTolerance(), 1e-7 * mesh->meanEdgeLength());
  const Vec2 start = Vec2(10.5, -16.3);  // frame position in face-local terms below
  int face = 0;
  Vec2 x = mesh->faceFrame(0).toLocal(Vec3(0, 0, 0) - mesh->position(mesh->face(0)[0]));
  ASSERT_TRUE(tracer.moveStraight(face, x, start));
  const Trajectory t = tracer.trace(face, x, true);
  EXPECT_EQ(t.end, Separatrix::End::Boundary);
  EXPECT_GT(t.accepted_steps, 10);
  EXPECT_LE(t.max_error, tracer.absoluteTolerance());
  EXPECT_GT(t.max_error, 0.0);
  const double invariant = (start.x() - c.x()) * (start.y() - c.y());
  for (const Vec3& p : t.points) {
    const Vec2 q(p.x() - 10, -p.y() + 10);
    EXPECT_NEAR(q.x() * q.y(), invariant, 1e-4);
  }
  // It leaves through the right side x = 20 (outgoing direction +x).
  EXPECT_NEAR(t.points.back().x(), 20.0, 1e-9);
}

// A linear center: the trace closes on itself (Loop) on a circle.
TEST(Separatrices, CenterOrbitClosesAsALoop) {
  auto mesh = std::make_shared<const Mesh>(makePlaneGrid(20, 20, 20, 20));
  Mat2 a;
  a << 0, -1, 1, 0;
  const Vec2 c(10.2, -9.7);
  const VectorField f = linearField(mesh, a, -a * c);
  const StreamlineTracer tracer(f, {});
  int face = 0;
  Vec2 x = Vec2::Zero();
  ASSERT_TRUE(tracer.moveStraight(face, x, Vec2(16.2, -9.7)));
  const Trajectory t = tracer.trace(face, x, false);
  EXPECT_EQ(t.end, Separatrix::End::Loop);
  for (const Vec3& p : t.points) EXPECT_NEAR(Vec2(p.x() - 10.2, -p.y() + 9.7).norm(), 6.0, 1e-5);
  // The loop closes at the first edge crossed again: within one edge of a turn.
  EXPECT_GE(t.length, 2 * std::numbers::pi * 6.0 - 1e-6);
  EXPECT_LE(t.length, 2 * std::numbers::pi * 6.0 + std::sqrt(2.0));
}

TEST(Separatrices, UniformFieldTraceEndsOnTheBoundary) {
  auto mesh = std::make_shared<const Mesh>(makePlaneGrid(10, 10, 10, 10));
  const VectorField f = linearField(mesh, Mat2::Zero(), Vec2(1, -0.3));
  const StreamlineTracer tracer(f, {});
  int face = 0;
  Vec2 x = Vec2::Zero();
  ASSERT_TRUE(tracer.moveStraight(face, x, Vec2(0.5, -5)));
  const Trajectory t = tracer.trace(face, x, true);
  EXPECT_EQ(t.end, Separatrix::End::Boundary);
  EXPECT_NEAR(t.points.back().x(), 10.0, 1e-9);
  EXPECT_NEAR(t.points.back().y(), 5 + 0.3 * 9.5, 1e-9);
  EXPECT_NEAR(t.length, 9.5 * std::sqrt(1 + 0.09), 1e-9);
  // Every recorded point lies on the straight line.
  for (const Vec3& p : t.points) EXPECT_NEAR(p.y() - 5 - 0.3 * (p.x() - 0.5), 0.0, 1e-9);
}

// A strip folded by 60 degrees along u = 2 (developable: every vertex is
// Euclidean). The field is the intrinsic constant +u direction, given at each
// vertex through the normalized angle of one of its half-edges. A trace must cross the
// fold by unfolding and stay on its line v = const, reaching u = 4 after
// exactly the unfolded distance.
TEST(Separatrices, TraceCrossesAFoldByUnfolding) {
  const int nu = 8, nv = 4;
  const double fold = std::numbers::pi / 3;
  std::vector<Vec3> pos;
  for (int j = 0; j <= nv; ++j)
    for (int i = 0; i <= nu; ++i) {
      const double u = 0.5 * i, v = 0.5 * j;
      pos.push_back(u <= 2 ? Vec3(u, v, 0)
                           : Vec3(2 + (u - 2) * std::cos(fold), v, (u - 2) * std::sin(fold)));
    }
  std::vector<Eigen::Vector3i> tris;
  auto id = [&](int i, int j) { return j * (nu + 1) + i; };
  for (int j = 0; j < nv; ++j)
    for (int i = 0; i < nu; ++i) {
      tris.emplace_back(id(i, j), id(i + 1, j), id(i, j + 1));
      tris.emplace_back(id(i + 1, j), id(i + 1, j + 1), id(i, j + 1));
    }
  auto mesh = std::make_shared<const Mesh>(std::move(pos), std::move(tris));
  ASSERT_FALSE(mesh->isPlanar());
  VectorField f(mesh);
  for (int v = 0; v < mesh->numVertices(); ++v) {
    // +u in the face of one outgoing half-edge, as an angle from that edge.
    const int h = mesh->outgoing(v).front();
    const int face = Mesh::faceOf(h);
    const Vec3 c = (mesh->position(mesh->face(face)[0]) + mesh->position(mesh->face(face)[1]) +
                    mesh->position(mesh->face(face)[2])) /
                   3.0;
    const Vec3 du = c.x() < 2 ? Vec3(1, 0, 0) : Vec3(std::cos(fold), 0, std::sin(fold));
    const Vec3 e = (mesh->position(mesh->head(h)) - mesh->position(v)).normalized();
    const double phi = std::atan2(e.cross(du).dot(mesh->faceNormal(face)), e.dot(du));
    const double angle = mesh->halfedgeAngle(h) + phi;
    f.setValue(v, Vec2(std::cos(angle), std::sin(angle)));
  }
  const StreamlineTracer tracer(f, {});
  // Start at (u, v) = (0.3, 0.7) in the first flat half.
  int face = 0;
  Vec2 x = Vec2::Zero();
  const Frame& fr = mesh->faceFrame(0);
  ASSERT_TRUE(tracer.moveStraight(
      face, x, fr.toLocal(Vec3(0.3, 0.7, 0) - mesh->position(mesh->face(0)[0]))));
  const Trajectory t = tracer.trace(face, x, true);
  EXPECT_EQ(t.end, Separatrix::End::Boundary);
  EXPECT_NEAR(t.length, 4.0 - 0.3, 1e-9);
  for (const Vec3& p : t.points) EXPECT_NEAR(p.y(), 0.7, 1e-9);
  const Vec3 end(2 + 2 * std::cos(fold), 0.7, 2 * std::sin(fold));
  EXPECT_NEAR((t.points.back() - end).norm(), 0.0, 1e-9);
  bool crossed = false;
  for (const Vec3& p : t.points) crossed |= p.z() > 0.5;
  EXPECT_TRUE(crossed);
}

// The point at fraction t of a polyline's arc length.
Vec3 alongPolyline(const std::vector<Vec3>& p, double t) {
  double total = 0;
  for (size_t i = 1; i < p.size(); ++i) total += (p[i] - p[i - 1]).norm();
  double want = t * total;
  for (size_t i = 1; i < p.size(); ++i) {
    const double l = (p[i] - p[i - 1]).norm();
    if (want <= l && l > 0) return p[i - 1] + (want / l) * (p[i] - p[i - 1]);
    want -= l;
  }
  return p.back();
}

// Landing on an edge by the secant (edge_landing, the default) against the
// earlier rule (edge_landing 0, which shortens to the chord's fraction and
// accepts the steps that stop short, until the step starts within 1e-9 of
// the edge): on the studio's cow design (the bundled cow subdivided once, 116
// separatrices) every separatrix ends at the same singularity the same way,
// with the same length within a hundredth of an edge and the same course
// within a twentieth (measured: 0.0027 and 0.013; the two are traces of one
// orbit within the step tolerance, the course apart most where separatrices
// pass saddles), and with fewer than 60 % of the points (measured 47 %: the
// short steps in front of every edge are gone).
TEST(Separatrices, EdgeLandingKeepsTheEarlierTraces) {
  Design d = loadDesign(std::string(VFD_SOURCE_DIR) + "/tests/studio/designs/cow_mesh.json");
  d.domain.subdivide = 1;
  const DesignedField f = buildDesignField(d);
  const std::vector<Singularity> sings = findSingularities(f.field);
  SeparatrixOptions falsi, earlier;
  earlier.trace.edge_landing = 0.0;
  const std::vector<Separatrix> a = traceSeparatrices(f.field, sings, falsi);
  const std::vector<Separatrix> b = traceSeparatrices(f.field, sings, earlier);
  ASSERT_EQ(a.size(), b.size());
  ASSERT_GT(a.size(), 40u);
  const double edge = f.mesh->meanEdgeLength();
  size_t points_a = 0, points_b = 0;
  double worst_length = 0, worst_course = 0;
  for (size_t i = 0; i < a.size(); ++i) {
    SCOPED_TRACE("separatrix " + std::to_string(i));
    EXPECT_EQ(a[i].saddle, b[i].saddle);
    EXPECT_EQ(a[i].end, b[i].end);
    EXPECT_EQ(a[i].end_singularity, b[i].end_singularity);
    worst_length = std::max(worst_length, std::abs(a[i].length - b[i].length) / edge);
    for (int k = 0; k <= 20; ++k)
      worst_course = std::max(
          worst_course,
          (alongPolyline(a[i].points, k / 20.0) - alongPolyline(b[i].points, k / 20.0)).norm() /
              edge);
    points_a += a[i].points.size();
    points_b += b[i].points.size();
  }
  std::printf(
      "[ landing ] %zu separatrices: %zu points (earlier rule %zu); length within %.2g, "
      "course within %.2g mean edges\n",
      a.size(), points_a, points_b, worst_length, worst_course);
  EXPECT_LT(worst_length, 0.01);
  EXPECT_LT(worst_course, 0.05);
  EXPECT_LT(static_cast<double>(points_a), 0.6 * static_cast<double>(points_b));
}

// A limit cycle: V = (1 - |p|^2 / R^2) p + J p around c, sampled on the grid.
// A trace from outside winds onto the attracting cycle and ends with Loop;
// periodicOrbitsOf turns its last turn into an attracting orbit of radius ~R.
TEST(Separatrices, TraceWindsOntoALimitCycle) {
  auto mesh = std::make_shared<const Mesh>(makePlaneGrid(40, 40, 80, 80));
  const Vec2 c(20, -20);
  const double R = 10;
  VectorField f(mesh);
  for (int v = 0; v < mesh->numVertices(); ++v) {
    const Vec2 p = mesh->vertexFrame(v).toLocal(mesh->position(v)) - c;
    f.setValue(v, (1 - p.squaredNorm() / (R * R)) * p + Vec2(-p.y(), p.x()));
  }
  const StreamlineTracer tracer(f, {});
  int face = 0;
  Vec2 x = Vec2::Zero();
  ASSERT_TRUE(tracer.moveStraight(face, x, c + Vec2(14, 0)));
  const Trajectory t = tracer.trace(face, x, true);
  ASSERT_EQ(t.end, Separatrix::End::Loop);
  Separatrix sep;
  sep.kind = Separatrix::Kind::Outgoing;
  sep.points = t.points;
  sep.end = t.end;
  const double edge = mesh->meanEdgeLength();
  const auto orbits = periodicOrbitsOf({sep, sep}, 1.01e-3 * edge, 0.5 * edge);
  ASSERT_EQ(orbits.size(), 1u);
  EXPECT_TRUE(orbits[0].attracting);
  ASSERT_GT(orbits[0].points.size(), 20u);
  for (const Vec3& p : orbits[0].points)
    EXPECT_NEAR(Vec2(p.x() - 20, -p.y() + 20).norm(), R, 0.05 * R);
  double turn = 0;
  for (size_t i = 1; i < orbits[0].points.size(); ++i)
    turn += (orbits[0].points[i] - orbits[0].points[i - 1]).norm();
  EXPECT_NEAR(turn, 2 * std::numbers::pi * R, 0.05 * 2 * std::numbers::pi * R);
}

// Fig. 3 (middle) in small: a repelling focus inside an attracting cycle
// (a narrow source and a wide sink at one point, plus rotation) and a saddle
// outside whose outgoing separatrices wind onto the cycle. analyze reports the
// cycle once, as attracting, at one radius.
TEST(Analysis, FindsTheLimitCycleSeparatricesWindOnto) {
  Design d;
  d.domain.size = Vec2(512, 512);
  d.domain.resolution = 128;
  auto el = [](ElementType t, double x, double y, double k, double decay) {
    Element e = element(t, x, y);
    e.strength = k;
    e.decay = decay;
    return e;
  };
  d.elements = {el(ElementType::Source, 256, 256, 1.0, 4e-4),
                el(ElementType::Sink, 256, 256, 0.25, 2e-5),
                el(ElementType::CcwCenter, 256, 256, 1.0, 5e-5),
                el(ElementType::Saddle, 420, 400, 4.0, 5e-4)};
  const FieldTopology t = analyze(buildDesignField(d).field);
  int loops = 0;
  for (const Separatrix& s : t.separatrices)
    if (s.end == Separatrix::End::Loop) {
      ++loops;
      EXPECT_EQ(s.kind, Separatrix::Kind::Outgoing);
    }
  EXPECT_EQ(loops, 2);
  ASSERT_EQ(t.periodic_orbits.size(), 1u);
  const PeriodicOrbit& o = t.periodic_orbits[0];
  EXPECT_TRUE(o.attracting);
  double rmin = 1e9, rmax = 0, arc = 0;
  for (size_t i = 0; i < o.points.size(); ++i) {
    const double r = (o.points[i] - Vec3(256, 256, 0)).norm();
    rmin = std::min(rmin, r);
    rmax = std::max(rmax, r);
    if (i > 0) arc += (o.points[i] - o.points[i - 1]).norm();
  }
  EXPECT_GT(rmin, 40.0);
  EXPECT_LT(rmax - rmin, 0.1);
  EXPECT_NEAR(arc, 2 * std::numbers::pi * 0.5 * (rmin + rmax), 0.5);
}

TEST(Analysis, EmptyFieldHasNoTopology) {
  Design d;
  const FieldTopology t = analyze(buildDesignField(d).field);
  EXPECT_TRUE(t.singularities.empty());
  EXPECT_TRUE(t.separatrices.empty());
  EXPECT_EQ(t.index_sum, 0);
}

}  // namespace
}  // namespace vfd
