// The mesh view's camera (studio/orbit_view.hpp): fitted it is render's
// makeCamera for the same viewport (the GPU view and the CPU rasteriser
// agree), rays go through the pixels points project to, and zooming about
// the cursor keeps the point under it.
#include <gtest/gtest.h>

#include <cmath>

#include "vfd/core/mesh/generators.hpp"
#include "vfd/studio/orbit_view.hpp"

namespace vfd::studio {
namespace {

Mesh testMesh() {
  return makeIcosphere(1.0, 2);
}

OrbitView fitted(const Mesh& mesh, const CameraOptions& options = {}) {
  OrbitView view;
  view.setViewport(Vec2(330, 21), Vec2(950, 752));
  view.fit(mesh, options);
  return view;
}

TEST(OrbitView, FittedItIsTheRasterisersCamera) {
  const Mesh mesh = testMesh();
  CameraOptions options;
  options.azimuth = 2.0;
  options.elevation = -0.4;
  for (const CameraOptions& o : {CameraOptions{}, options}) {
    const Camera expected = makeCamera(mesh, 950, 752, o);
    const Camera c = fitted(mesh, o).camera();
    EXPECT_EQ(c.width, 950);
    EXPECT_EQ(c.height, 752);
    EXPECT_NEAR((c.eye - expected.eye).norm(), 0.0, 1e-12);
    EXPECT_NEAR((c.forward - expected.forward).norm(), 0.0, 1e-12);
    EXPECT_NEAR((c.up - expected.up).norm(), 0.0, 1e-12);
    EXPECT_NEAR(c.focal, expected.focal, 1e-9);
  }
}

TEST(OrbitView, RaysGoThroughThePixelsPointsProjectTo) {
  const Mesh mesh = testMesh();
  const OrbitView view = fitted(mesh);
  for (int v = 0; v < mesh.numVertices(); v += 7) {
    const Vec3& p = mesh.position(v);
    const Vec2 pixel = view.project(p);
    const Ray r = view.ray(pixel);
    EXPECT_NEAR(r.direction.norm(), 1.0, 1e-12);
    const Vec3 to = p - r.origin;
    EXPECT_NEAR((to - to.dot(r.direction) * r.direction).norm(), 0.0, 1e-9) << v;
  }
  // The viewport's centre looks at the target.
  const Ray centre = view.ray(Vec2(330 + 475, 21 + 376));
  EXPECT_NEAR((centre.direction - view.camera().forward).norm(), 0.0, 1e-12);
}

TEST(OrbitView, ZoomKeepsThePointUnderTheCursorAndPanFollowsIt) {
  const Mesh mesh = testMesh();
  OrbitView view = fitted(mesh);
  const Vec2 cursor(500, 200);
  const Ray r = view.ray(cursor);
  const double d = view.distance();
  const Vec3 under = r.origin + r.direction * (d / r.direction.dot(view.camera().forward));
  view.zoom(1.6, cursor);
  EXPECT_NEAR(view.distance(), d / 1.6, 1e-12);
  EXPECT_NEAR((view.project(under) - cursor).norm(), 0.0, 1e-6);
  // Panning by a pixel delta moves a point at the target's depth by that delta.
  const Vec3 at_target = view.target();
  const Vec2 before = view.project(at_target);
  view.pan(Vec2(40, -25));
  EXPECT_NEAR((view.project(at_target) - (before + Vec2(40, -25))).norm(), 0.0, 1e-6);
  // Orbiting keeps the target and the distance; elevation stays below the pole.
  const Vec3 target = view.target();
  const double distance = view.distance();
  view.orbit(Vec2(120, 10000));
  EXPECT_NEAR((view.target() - target).norm(), 0.0, 1e-12);
  EXPECT_EQ(view.distance(), distance);
  EXPECT_LT(view.elevation(), 0.5 * M_PI);
  EXPECT_NEAR(view.camera().up.norm(), 1.0, 1e-12);
}

}  // namespace
}  // namespace vfd::studio
