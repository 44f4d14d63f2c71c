#include <gtest/gtest.h>

#include <Eigen/Geometry>
#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>

#include "vfd/core/analysis/analysis.hpp"
#include "vfd/core/editing/region.hpp"
#include "vfd/core/field/elements.hpp"
#include "vfd/core/field/surface_basis.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/mesh/subdivision.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/render/field_picture.hpp"
#include "vfd/render/mesh_picture.hpp"
#include "vfd/render/rasterizer.hpp"
#include "vfd/render/region_outline.hpp"

namespace vfd {
namespace {

// A unit sphere seen by the auto camera covers a disk whose radius follows
// from the projection of its silhouette; every covered pixel's barycentrics
// reconstruct a point on the sphere in front, at the G-buffer's depth.
TEST(Rasterizer, SphereCoverageDepthAndBarycentrics) {
  const Mesh mesh = makeIcosphere(1.0, 4);
  const Camera cam = makeCamera(mesh, 200, 160);
  const GBuffer g = rasterize(mesh, cam);
  const double dist = (cam.eye - Vec3::Zero()).norm();
  // Silhouette: tangent cone half-angle asin(1/dist).
  const double r_px = cam.focal * std::tan(std::asin(1.0 / dist));
  int covered = 0;
  for (int y = 0; y < g.height; ++y)
    for (int x = 0; x < g.width; ++x) {
      const size_t k = static_cast<size_t>(y) * g.width + x;
      if (g.face[k] < 0) continue;
      ++covered;
      const SurfacePoint sp{g.face[k], g.bary[k]};
      ASSERT_NEAR(g.bary[k].sum(), 1.0, 1e-12);
      ASSERT_GE(g.bary[k].minCoeff(), -1e-12);
      const Vec3 p = sp.position(mesh);
      EXPECT_NEAR(cam.depth(p), g.depth[k], 1e-5);
      // The visible point faces the camera.
      EXPECT_LT(mesh.faceNormal(g.face[k]).dot(cam.forward), 1e-9);
      const Vec2 s = cam.project(p);
      EXPECT_NEAR(s.x(), x + 0.5, 1e-6);
      EXPECT_NEAR(s.y(), y + 0.5, 1e-6);
    }
  const double expected = std::numbers::pi * r_px * r_px;
  EXPECT_NEAR(covered, expected, 0.03 * expected);
}

// The G-buffer's field is the derivative of the projection along the field
// at the visible point: on a plane seen head-on a uniform field keeps its
// direction (y flips: the image's y is down), and on a sphere it matches a
// finite difference of Camera::project; the thread count changes nothing.
TEST(Rasterizer, GBufferFieldIsTheProjectedSurfaceField) {
  auto plane = std::make_shared<const Mesh>(makePlaneGrid(2.0, 2.0, 8, 8));
  CameraOptions head_on;
  head_on.azimuth = 0;
  head_on.elevation = 0;
  const Camera cam = makeCamera(*plane, 64, 64, head_on);
  const VectorField uniform(plane, std::vector<Vec2>(plane->numVertices(), Vec2(0.6, 0.8)));
  const GBuffer g = rasterize(uniform, cam, 1);
  ASSERT_EQ(g.field.size(), g.face.size());
  // The camera looks down -z with +y up: world (x, y) shows as (x, -y).
  const Vec3 world = uniform.valueWorld(0).normalized();
  int covered = 0;
  for (size_t k = 0; k < g.face.size(); ++k) {
    if (g.face[k] < 0) {
      EXPECT_EQ(g.field[k], Vec2::Zero());
      continue;
    }
    ++covered;
    const Vec2 d = g.field[k].normalized();
    EXPECT_NEAR(d.x(), world.x(), 1e-9);
    EXPECT_NEAR(d.y(), -world.y(), 1e-9);
  }
  EXPECT_NEAR(std::abs(world.y()), 0.8, 1e-12);
  EXPECT_GT(covered, 1000);

  auto sphere = std::make_shared<const Mesh>(makeIcosphere(1.0, 3));
  std::vector<Vec2> values(sphere->numVertices());
  for (int v = 0; v < sphere->numVertices(); ++v)
    values[v] = sphere->vertexFrame(v).toLocal(Vec3::UnitY().cross(sphere->position(v)));
  const VectorField swirl(sphere, values);
  const Camera scam = makeCamera(*sphere, 96, 80);
  const GBuffer a = rasterize(swirl, scam, 1), b = rasterize(swirl, scam, 2);
  EXPECT_EQ(a.field, b.field);
  int checked = 0;
  for (size_t k = 0; k < a.face.size(); ++k) {
    if (a.face[k] < 0) continue;
    const SurfacePoint sp{a.face[k], a.bary[k]};
    const Vec3 p = sp.position(*sphere), v = swirl.evaluateWorld(sp);
    const double eps = 1e-6;
    const Vec2 fd = (scam.project(p + eps * v) - scam.project(p - eps * v)) / (2 * eps);
    ASSERT_NEAR((fd - a.field[k]).norm(), 0.0, 1e-4 * (1 + fd.norm()));
    ++checked;
  }
  EXPECT_GT(checked, 1000);
}

// Rasterising by bands of rows on several threads gives the serial scan's
// G-buffer bit for bit (faces crossing band borders, ties to the lower id),
// and the per-pixel field is exactly the projected Eq. 10 value, on meshes
// with linear faces (plane) and without (sphere).
TEST(Rasterizer, SameGBufferForAnyThreadCount) {
  auto sphere = std::make_shared<const Mesh>(subdivide(makeIcosphere(1.0, 3), 1).mesh);
  auto plane = std::make_shared<const Mesh>(makePlaneGrid(2.0, 2.0, 40, 40));
  for (const auto& mesh : {sphere, plane}) {
    std::vector<Vec2> values(mesh->numVertices());
    for (int v = 0; v < mesh->numVertices(); ++v)
      values[v] = mesh->vertexFrame(v).toLocal(Vec3(0.3, 1.0, 0.2).cross(mesh->position(v)) +
                                               Vec3(0.5, 0, 0));
    const VectorField field(mesh, values);
    CameraOptions o;
    o.azimuth = 0.3;
    o.elevation = 0.2;
    const Camera cam = makeCamera(*mesh, 203, 157, o);
    const GBuffer a = rasterize(field, cam, 1);
    for (int threads : {2, 3}) {
      const GBuffer b = rasterize(field, cam, threads);
      EXPECT_EQ(a.face, b.face);
      EXPECT_EQ(a.depth, b.depth);
      EXPECT_EQ(a.bary, b.bary);
      EXPECT_EQ(a.normal, b.normal);
      EXPECT_EQ(a.field, b.field);
    }
    int covered = 0;
    for (size_t k = 0; k < a.face.size(); ++k) {
      if (a.face[k] < 0) {
        EXPECT_EQ(a.field[k], Vec2::Zero());
        EXPECT_EQ(a.bary[k], Vec3::Zero());
        continue;
      }
      ++covered;
      const SurfacePoint sp{a.face[k], a.bary[k]};
      ASSERT_EQ(a.field[k], cam.projectVector(sp.position(*mesh), field.evaluateWorld(sp)));
    }
    EXPECT_GT(covered, 5000);
  }
}

// The nearer of two overlapping triangles wins, whatever the drawing order.
TEST(Rasterizer, NearerFaceWinsAndViewDirectionsFollowAzimuth) {
  std::vector<Vec3> p = {{-1, -1, 0},   {1, -1, 0},   {0, 1, 0},
                         {-1, -1, 0.5}, {1, -1, 0.5}, {0, 1, 0.5}};
  const Mesh mesh(p, {{0, 1, 2}, {3, 4, 5}});
  CameraOptions o;
  o.azimuth = 0;
  o.elevation = 0;
  const Camera front = makeCamera(mesh, 64, 64, o);  // eye on +z
  EXPECT_NEAR(front.forward.z(), -1.0, 1e-12);
  const GBuffer g = rasterize(mesh, front);
  EXPECT_EQ(g.face[32 * 64 + 32], 1);  // z = 0.5 is nearer to the eye on +z
  o.azimuth = std::numbers::pi;        // eye on -z
  const GBuffer back = rasterize(mesh, makeCamera(mesh, 64, 64, o));
  EXPECT_EQ(back.face[32 * 64 + 32], 0);
  o.azimuth = 0.5 * std::numbers::pi;  // eye on +x: both triangles edge-on
  const Camera side = makeCamera(mesh, 64, 64, o);
  EXPECT_NEAR(side.forward.x(), -1.0, 1e-12);
  EXPECT_THROW(makeCamera(mesh, 0, 64), InvalidInputError);
  o.elevation = 2.0;
  EXPECT_THROW(makeCamera(mesh, 64, 64, o), InvalidInputError);
}

// A dipole on a sphere: the picture is deterministic, the surface is
// textured (streaks: neighbours along the flow agree more than across it),
// and the source is drawn in the source colour where it is visible.
TEST(MeshPicture, DipoleOnSphere) {
  auto mesh = std::make_shared<Mesh>(subdivide(makeIcosphere(1.0, 3), 1).mesh);
  PolarMapper mapper(mesh);
  SurfaceElement e;
  MeshPictureOptions o;
  o.width = 240;
  o.height = 200;
  const Camera cam = makeCamera(*mesh, o.width, o.height, o.camera);
  e.at = closestSurfacePoint(*mesh, -cam.forward);  // facing the camera
  e.matrix = elementMatrix(ElementType::Source, 1.0);
  e.decay = 0.5;
  const VectorField field = surfaceDesignField(mapper, {e});
  AnalysisOptions ao;
  ao.threads = 1;
  const FieldTopology topo = analyze(field, ao);
  ASSERT_EQ(topo.singularities.size(), 2u);
  o.threads = 1;
  const Image a = meshFieldPicture(field, topo, o);
  o.threads = 3;  // the texture's rows in parallel: the same picture
  const Image b = meshFieldPicture(field, topo, o);
  ASSERT_EQ(a.width, 240);
  ASSERT_EQ(a.height, 200);
  EXPECT_EQ(a.pixels, b.pixels);
  const Singularity& src =
      topo.singularities[topo.singularities[0].type == SingularityType::Source ? 0 : 1];
  const Vec2 s = cam.project(src.position);
  const Rgb want = singularityColor(src.type);
  const int sx = static_cast<int>(s.x()), sy = static_cast<int>(s.y());
  EXPECT_NEAR(a.at(sx, sy, 0), want.r, 1e-6);
  EXPECT_NEAR(a.at(sx, sy, 1), want.g, 1e-6);
  EXPECT_NEAR(a.at(sx, sy, 2), want.b, 1e-6);
  // Streaks: the source's flow is radial on screen around it. Compare the
  // texture's variation along the radial direction with the variation across.
  double along = 0, across = 0;
  int cnt = 0;
  for (int r = 10; r < 50; r += 2)
    for (int k = 0; k < 16; ++k) {
      const double ang = 2 * std::numbers::pi * k / 16;
      const Vec2 u(std::cos(ang), std::sin(ang)), w(-u.y(), u.x());
      const Vec2 q = s + r * u;
      auto at = [&](const Vec2& z) {
        return a.at(static_cast<int>(z.x()), static_cast<int>(z.y()), 1);
      };
      along += std::abs(at(q + 2 * u) - at(q));
      across += std::abs(at(q + 2 * w) - at(q));
      ++cnt;
    }
  EXPECT_LT(along, 0.6 * across);
  o.camera.azimuth = 2.0;  // another view renders too, and differs
  EXPECT_NE(meshFieldPicture(field, topo, o).pixels, a.pixels);
}

// A region outline on a mesh picture: only pixels near the projected
// boundary edges change, and the outline shows in its colour.
TEST(MeshPicture, RegionOutlineFollowsTheRegionBoundary) {
  auto mesh = std::make_shared<Mesh>(makeIcosphere(1.0, 3));
  const VectorField field(mesh);
  MeshPictureOptions o;
  o.width = 200;
  o.height = 200;
  const Camera cam = makeCamera(*mesh, o.width, o.height, o.camera);
  RegionSpec disk;
  disk.kind = RegionSpec::Kind::Disk;
  disk.center = -cam.forward;  // the point of the sphere facing the camera
  disk.radius = 0.5;
  const FaceRegion region = regionFromSpec(*mesh, disk);
  ASSERT_GT(region.size(), 20);
  const Image plain = meshFieldPicture(field, FieldTopology{}, o);
  const Rgb color = regionOutlineColor(0);
  const RegionOutline outline = regionOutline(*mesh, region, color);
  ASSERT_EQ(outline.loops.size(), 1u);
  o.regions = {outline};
  const Image shown = meshFieldPicture(field, FieldTopology{}, o);
  std::vector<std::pair<Vec2, Vec2>> segs;
  const auto& loop = outline.loops[0];
  for (size_t i = 0; i < loop.size(); ++i)
    segs.emplace_back(cam.project(loop[i]), cam.project(loop[(i + 1) % loop.size()]));
  int changed = 0, exact = 0;
  for (int y = 0; y < o.height; ++y)
    for (int x = 0; x < o.width; ++x) {
      bool differs = false;
      for (int c = 0; c < 3; ++c) differs = differs || plain.at(x, y, c) != shown.at(x, y, c);
      if (!differs) continue;
      ++changed;
      const Vec2 p(x + 0.5, y + 0.5);
      double best = 1e300;
      for (const auto& [a, b] : segs) {
        const Vec2 d = b - a;
        const double t = std::clamp((p - a).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
        best = std::min(best, (p - (a + t * d)).norm());
      }
      ASSERT_LT(best, 0.5 * o.line_width + 0.5) << x << "," << y;
      exact += std::abs(shown.at(x, y, 0) - color.r) < 1e-6 &&
               std::abs(shown.at(x, y, 1) - color.g) < 1e-6 &&
               std::abs(shown.at(x, y, 2) - color.b) < 1e-6;
    }
  EXPECT_GT(changed, 100);
  EXPECT_GT(exact, 50);
}

}  // namespace
}  // namespace vfd
