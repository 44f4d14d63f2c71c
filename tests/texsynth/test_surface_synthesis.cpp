// Surface texture synthesis (issue 13, item 2): walks in tangent planes, the
// stripe direction against the field on a plane, a sphere and the bunny,
// determinism across threads.
#include <gtest/gtest.h>

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <nlohmann/json.hpp>
#include <numbers>
#include <string>
#include <vector>

#include "test_support.hpp"
#include "vfd/core/document/design_field.hpp"
#include "vfd/core/document/design_io.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/images/image_io.hpp"
#include "vfd/render/vertex_color_picture.hpp"
#include "vfd/texsynth/stripe_exemplar.hpp"
#include "vfd/texsynth/surface_synthesis.hpp"
#include "vfd/texsynth/tangent_walk.hpp"

namespace vfd::test {
namespace {

using texsynth::SurfaceSynthesis;
using texsynth::SurfaceSynthesisOptions;

constexpr double kPi = std::numbers::pi;

/// Per vertex of the result (every `stride`-th; where the pattern has contrast): the angle in
/// degrees, in [0, 90], between the stripes, from a structure tensor of the
/// colours sampled on a 9 x 9 grid in the vertex's tangent plane (one finest
/// spacing apart, laid out along the field), and the field.
std::vector<double> stripeErrors(const SurfaceSynthesis& r, int stride = 1, int* flat = nullptr) {
  const Mesh& m = *r.mesh;
  const double h = m.meanEdgeLength();
  const int c = r.channels;
  std::vector<double> errors;
  auto colourAt = [&](const SurfacePoint& p) {
    const Eigen::Vector3i& t = m.face(p.face);
    double s = 0;
    for (int k = 0; k < 3; ++k) s += p.bary[k] * r.colors[static_cast<size_t>(t[k]) * c];
    return s;
  };
  const int R = 4;
  // (i, j): along the field and its counter-clockwise perpendicular.
  std::vector<texsynth::WalkFan::Stop> stops;
  for (int j = -R; j <= R; ++j)
    for (int i = -R; i <= R; ++i)
      stops.push_back({std::atan2(static_cast<double>(j), i), std::hypot(i, j)});
  const texsynth::WalkFan fan(stops);
  std::vector<SurfacePoint> points(stops.size());
  for (int v = 0; v < m.numVertices(); v += stride) {
    if (m.isBoundaryVertex(v)) continue;
    fan.walk(m, v, r.angle[v], h, points.data());
    double g[2 * R + 1][2 * R + 1];
    for (int j = -R; j <= R; ++j)
      for (int i = -R; i <= R; ++i)
        g[j + R][i + R] = colourAt(points[(j + R) * (2 * R + 1) + i + R]);
    double jxx = 0, jxy = 0, jyy = 0;
    for (int j = -R + 1; j < R; ++j)
      for (int i = -R + 1; i < R; ++i) {
        const double gx = 0.5 * (g[j + R][i + R + 1] - g[j + R][i + R - 1]);
        const double gy = 0.5 * (g[j + R + 1][i + R] - g[j + R - 1][i + R]);
        jxx += gx * gx;
        jxy += gx * gy;
        jyy += gy * gy;
      }
    if (jxx + jyy < 1e-3) {  // flat: no direction to measure
      if (flat) ++*flat;
      continue;
    }
    // Stripes run perpendicular to the dominant gradient; the field is at 0.
    double d = std::fmod(std::abs(0.5 * std::atan2(2 * jxy, jxx - jyy) + kPi / 2), kPi);
    if (d > kPi / 2) d = kPi - d;
    errors.push_back(d * 180 / kPi);
  }
  return errors;
}

double median(std::vector<double> v) {
  if (v.empty()) return 1e9;
  std::nth_element(v.begin(), v.begin() + v.size() / 2, v.end());
  return v[v.size() / 2];
}

Image stripes(int side = 64, double period = 8) {
  texsynth::StripeExemplarOptions so;
  so.width = so.height = side;
  so.period = period;
  return texsynth::stripeExemplar(so);
}

/// With VFD_TEXSYNTH_DUMP set, a picture of the result in /tmp (to look at).
void dump(const SurfaceSynthesis& r, const std::string& name) {
  if (!std::getenv("VFD_TEXSYNTH_DUMP")) return;
  std::vector<Vec3> c(r.coords.size());
  for (size_t v = 0; v < c.size(); ++v) c[v] = Vec3::Constant(r.colors[v * r.channels]);
  VertexColorPictureOptions po;
  po.width = po.height = 400;
  writeImage("/tmp/texsynth_" + name + ".png", vertexColorPicture(*r.mesh, c, po));
}

/// A field from a 3D vector function of the position, in each vertex frame.
template <class F>
VectorField fieldOf(std::shared_ptr<const Mesh> m, F f) {
  std::vector<Vec2> vals(m->numVertices());
  for (int v = 0; v < m->numVertices(); ++v) vals[v] = m->vertexFrame(v).toLocal(f(m->position(v)));
  return VectorField(m, vals);
}

TEST(TangentWalk, PlaneWalksAreStraightAndOfTheirLength) {
  const Mesh m = makePlaneGrid(10, 10, 10, 10);
  const int v = 5 * 11 + 5;
  const int h0 = m.outgoing(v)[0];
  const Vec3 e0 = (m.position(m.head(h0)) - m.position(v)).normalized();
  for (int k = 0; k < 16; ++k) {
    const double a = 2 * kPi * k / 16;
    const Vec3 q = texsynth::walkFromVertex(m, v, a, 2.7).position(m);
    EXPECT_NEAR((q - m.position(v)).norm(), 2.7, 1e-6);
    // The direction turns counter-clockwise about the normal from the first edge.
    const Vec3 d = (q - m.position(v)).normalized();
    const Vec3 n = m.vertexNormal(v);
    const double got = std::atan2(e0.cross(d).dot(n), e0.dot(d));
    EXPECT_NEAR(std::remainder(got - a, 2 * kPi), 0.0, 1e-6) << k;
  }
  // Off the boundary: the walk stops on it.
  const Vec3 q = texsynth::walkFromVertex(m, v, 0.3, 50).position(m);
  const bool on_boundary = std::abs(q.x()) < 1e-9 || std::abs(q.y()) < 1e-9 ||
                           std::abs(q.x() - 10) < 1e-9 || std::abs(q.y() - 10) < 1e-9;
  EXPECT_TRUE(on_boundary) << q.transpose();
}

TEST(TangentWalk, SphereWalksFollowGreatCircles) {
  const Mesh m = makeIcosphere(1.0, 4);
  for (int v : {0, 17, 400}) {
    for (int k = 0; k < 8; ++k) {
      const double a = 2 * kPi * k / 8 + 0.1;
      const Vec3 p = m.position(v), q = texsynth::walkFromVertex(m, v, a, 0.6).position(m);
      // Geodesic distance on the unit sphere: the angle between the points.
      const double arc = std::acos(std::clamp(p.normalized().dot(q.normalized()), -1.0, 1.0));
      EXPECT_NEAR(arc, 0.6, 0.02) << v << " " << k;
    }
    // Opposite directions end on opposite sides.
    const Vec3 p = m.position(v);
    const Vec3 q1 = texsynth::walkFromVertex(m, v, 0.4, 0.3).position(m) - p;
    const Vec3 q2 = texsynth::walkFromVertex(m, v, 0.4 + kPi, 0.3).position(m) - p;
    EXPECT_LT(q1.normalized().dot(q2.normalized()), -0.95);
  }
}

TEST(TangentWalk, AFanGivesEveryStopTheWalksPointBitForBit) {
  // Stops sharing rays (a 9 x 9 grid, a coarse grid at twice the spacing,
  // a scale that is not a power of two), a zero-length stop, and on the
  // plane rays that reach the boundary.
  std::vector<texsynth::WalkFan::Stop> stops;
  for (int j = -4; j <= 4; ++j)
    for (int i = -4; i <= 4; ++i) stops.push_back({std::atan2(-j * 1.0, i), std::hypot(i, j)});
  for (int j = -2; j <= 2; ++j)
    for (int i = -2; i <= 2; ++i)
      if (i || j) stops.push_back({std::atan2(-j * 1.0, i), std::hypot(i, j), 2});
  stops.push_back({0.25, 3.0, 0.7});
  stops.push_back({0.25, 1.0, 0.7});
  const texsynth::WalkFan fan(stops);
  ASSERT_EQ(fan.size(), stops.size());
  int compared = 0;
  const Mesh plane = makePlaneGrid(10, 10, 10, 10);
  const Mesh sphere = makeIcosphere(1.0, 3);
  for (const Mesh* m : {&plane, &sphere}) {
    // With the precomputed edge directions the walk is bit for bit the same.
    const texsynth::EdgeDirections directions(*m, 2);
    for (int v = 0; v < m->numVertices(); v += 7) {
      const double base = 0.37 * v, step = m == &plane ? 0.9 : 0.05;
      std::vector<SurfacePoint> got(fan.size()), fast(fan.size());
      fan.walk(*m, v, base, step, got.data());
      fan.walk(*m, v, base, step, fast.data(), &directions);
      for (size_t k = 0; k < stops.size(); ++k) {
        const SurfacePoint want = texsynth::walkFromVertex(
            *m, v, base + stops[k].angle, (stops[k].scale * step) * stops[k].length);
        ASSERT_EQ(got[k].face, want.face) << v << " " << k;
        ASSERT_EQ(got[k].bary, want.bary) << v << " " << k;
        ASSERT_EQ(fast[k].face, want.face) << v << " " << k;
        ASSERT_EQ(fast[k].bary, want.bary) << v << " " << k;
        ++compared;
      }
    }
  }
  EXPECT_GT(compared, 10000);
}

TEST(SurfaceSynthesis, StripesFollowAUniformFieldOnAPlaneMesh) {
  for (double deg : {0.0, 35.0, 90.0}) {
    const double a = deg * kPi / 180;
    auto m = std::make_shared<const Mesh>(makePlaneGrid(48, 48, 24, 24));
    const VectorField f =
        fieldOf(m, [&](const Vec3&) { return Vec3(std::cos(a), std::sin(a), 0); });
    SurfaceSynthesisOptions o;
    o.levels = 2;
    o.points = 2300;
    const SurfaceSynthesis r = texsynth::synthesizeSurface(stripes(), f, o);
    ASSERT_EQ(r.levels, 2);
    ASSERT_EQ(r.level_vertices, (std::vector<int>{625, 2401}));
    if (std::getenv("VFD_TEXSYNTH_DUMP")) {
      Image img(49, 49, 1);
      for (int v = 0; v < r.mesh->numVertices(); ++v) {
        const Vec3& p = r.mesh->position(v);
        img.pixels[std::lround(p.y()) * 49 + std::lround(p.x())] = r.colors[v];
      }
      writeImage("/tmp/ts/plane_" + std::to_string(static_cast<int>(deg)) + ".png", img);
    }
    const std::vector<double> e = stripeErrors(r);
    ASSERT_GT(e.size(), 1000u);
    EXPECT_LT(median(e), 10.0) << deg;
  }
}

TEST(SurfaceSynthesis, StripesFollowTheFieldOnASphere) {
  // Along the parallels (a center at each pole) and along the meridians (a
  // source and a sink).
  auto m = std::make_shared<const Mesh>(makeIcosphere(1.0, 3));
  const VectorField parallels = fieldOf(m, [](const Vec3& p) { return Vec3(-p.y(), p.x(), 0); });
  const VectorField meridians =
      fieldOf(m, [](const Vec3& p) { return Vec3(Vec3::UnitZ() - p.z() * p.normalized()); });
  for (const VectorField* f : {&parallels, &meridians}) {
    SurfaceSynthesisOptions o;
    o.levels = 3;
    o.points = 20000;
    const SurfaceSynthesis r = texsynth::synthesizeSurface(stripes(), *f, o);
    ASSERT_EQ(r.levels, 3);
    EXPECT_EQ(r.mesh->numVertices(), 40962);
    dump(r, f == &parallels ? "sphere_parallels" : "sphere_meridians");
    int flat = 0;
    const std::vector<double> e = stripeErrors(r, 3, &flat);
    // The pattern covers the sphere (no constant patches) and follows the field.
    EXPECT_LT(flat, static_cast<int>(e.size()) / 5);
    EXPECT_LT(median(e), 15.0);
    std::printf("sphere: median stripe error %.2f deg over %zu vertices, %d flat\n", median(e),
                e.size(), flat);
  }
}

TEST(SurfaceSynthesis, StripesFollowTheDesignedFieldOnTheBunny) {
  // The paper's Fig. 2 design: a source on the forehead, a sink at the tail.
  const Design d = designFromJson(nlohmann::json::parse(R"({"version": 1,
      "domain": {"kind": "mesh", "path": "meshes/bunny_small.obj"},
      "elements": [{"type": "source", "at": [-3.2, 7.0, 1.0]},
                   {"type": "sink", "at": [4.6, 3.0, -0.5]}]})"),
                                  sourceDir());
  const DesignedField df = buildDesignField(d);
  SurfaceSynthesisOptions o;
  o.levels = 3;
  o.points = 100000;
  const SurfaceSynthesis r = texsynth::synthesizeSurface(stripes(128, 16), df.field, o);
  EXPECT_EQ(r.levels, 3);
  EXPECT_GT(r.mesh->numVertices(), 100000);
  dump(r, "bunny");
  int flat = 0;
  const std::vector<double> e = stripeErrors(r, 7, &flat);
  EXPECT_LT(flat, static_cast<int>(e.size()) / 5);
  EXPECT_LT(median(e), 15.0);
  std::printf("bunny: median stripe error %.2f deg over %zu vertices, %d flat\n", median(e),
              e.size(), flat);
}

TEST(SurfaceSynthesis, SameSeedSameResultForAnyThreads) {
  auto m = std::make_shared<const Mesh>(makeIcosphere(1.0, 2));
  const VectorField f = fieldOf(m, [](const Vec3& p) { return Vec3(-p.y(), p.x(), 0); });
  SurfaceSynthesisOptions o;
  o.levels = 2;
  o.points = 2000;
  std::vector<std::vector<texsynth::ExemplarCoord>> runs;
  for (int t : {1, 2, 3}) {
    o.threads = t;
    runs.push_back(texsynth::synthesizeSurface(stripes(), f, o).coords);
  }
  EXPECT_EQ(runs[0], runs[1]);
  EXPECT_EQ(runs[0], runs[2]);
  o.seed = 2;
  EXPECT_NE(texsynth::synthesizeSurface(stripes(), f, o).coords, runs[0]);
}

TEST(SurfaceSynthesis, FastSearchErrorWithin1_3xOfExact) {
  auto m = std::make_shared<const Mesh>(makeIcosphere(1.0, 2));
  const VectorField f = fieldOf(m, [](const Vec3& p) { return Vec3(-p.y(), p.x(), 0); });
  SurfaceSynthesisOptions o;
  o.levels = 2;
  o.points = 2500;
  o.seed = 3;
  const SurfaceSynthesis fast = texsynth::synthesizeSurface(stripes(), f, o);
  o.coherence_set = 0;
  const SurfaceSynthesis plain = texsynth::synthesizeSurface(stripes(), f, o);
  o.exact = true;
  const SurfaceSynthesis exact = texsynth::synthesizeSurface(stripes(), f, o);
  ASSERT_EQ(fast.coords.size(), exact.coords.size());
  ASSERT_GT(exact.mean_error, 0);
  EXPECT_LE(fast.mean_error, 1.3 * exact.mean_error);
  std::printf("surface mean neighbourhood error: k-coherence %.6f, coherence %.6f, exact %.6f\n",
              fast.mean_error, plain.mean_error, exact.mean_error);
}

TEST(SurfaceSynthesis, ColoursAreTheExemplarsAtTheCoordinates) {
  auto m = std::make_shared<const Mesh>(makeIcosphere(1.0, 2));
  const VectorField f = fieldOf(m, [](const Vec3& p) { return Vec3(-p.y(), p.x(), 0); });
  Image ex(48, 40, 4);
  for (size_t i = 0; i < ex.pixels.size(); ++i)
    ex.pixels[i] = static_cast<float>((i * 2654435761u) % 251) / 250.f;
  SurfaceSynthesisOptions o;
  o.levels = 1;
  o.neighborhood = 5;
  o.points = 600;
  const SurfaceSynthesis r = texsynth::synthesizeSurface(ex, f, o);
  ASSERT_EQ(r.channels, 4);
  ASSERT_EQ(r.colors.size(), r.coords.size() * 4);
  for (size_t v = 0; v < r.coords.size(); ++v)
    for (int k = 0; k < 4; ++k)
      ASSERT_EQ(r.colors[v * 4 + k], ex.at(r.coords[v].x, r.coords[v].y, k));
}

TEST(SurfaceSynthesis, RefusesBadInput) {
  auto m = std::make_shared<const Mesh>(makeIcosphere(1.0, 1));
  const VectorField f(m);
  SurfaceSynthesisOptions o;
  EXPECT_THROW(texsynth::synthesizeSurface(Image(8, 8, 1), f, o), InvalidInputError);
  EXPECT_THROW(texsynth::synthesizeSurface(Image(64, 64, 0), f, o), InvalidInputError);
  o.neighborhood = 4;
  EXPECT_THROW(texsynth::synthesizeSurface(stripes(), f, o), InvalidInputError);
  o.neighborhood = 7;
  o.levels = 0;
  EXPECT_THROW(texsynth::synthesizeSurface(stripes(), f, o), InvalidInputError);
}

}  // namespace
}  // namespace vfd::test
