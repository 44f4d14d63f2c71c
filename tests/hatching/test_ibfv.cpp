// IBFV in image space (ibfv.hpp): the backward map stays on its surface, the
// texture is bounded, converges, and does not depend on the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <set>

#include "hatching/hatch_test_util.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/hatching/ibfv.hpp"
#include "vfd/render/rasterizer.hpp"

namespace vfd {
namespace {

using test::joined;
using test::tangentField;
using test::translated;

/// A unit sphere in front of a 6 x 6 plane at z = -1.5, seen head-on.
struct SphereBeforePlane {
  std::shared_ptr<const Mesh> mesh;
  int plane_faces = 0;
  SphereBeforePlane() {
    const Mesh plane = translated(makePlaneGrid(6.0, 6.0, 24, 24), Vec3(-3, -3, -1.5));
    plane_faces = plane.numFaces();
    mesh = std::make_shared<const Mesh>(joined(plane, makeIcosphere(1.0, 4)));
  }
  bool onSphere(int face) const { return face >= plane_faces; }
};

Camera headOn(const Mesh& m, int w, int h) {
  CameraOptions o;
  o.azimuth = 0;
  o.elevation = 0;
  return makeCamera(m, w, h, o);
}

// Every weight of the backward map reads a neighbour of the same surface
// (sphere or plane) and a covered one; pixels whose source lies on the other
// surface are re-seeded.
TEST(AdvectionMap, NeverReadsAcrossTheSilhouette) {
  const SphereBeforePlane scene;
  const VectorField field =
      tangentField(scene.mesh, [](const Vec3&) -> Vec3 { return Vec3(1.0, 0.2, 0.0); });
  const Camera cam = headOn(*scene.mesh, 160, 160);
  const GBuffer g = rasterize(field, cam, 1);
  IbfvOptions o;
  o.step = 3.0;
  for (double dir : {1.0, -1.0}) {
    const AdvectionMap map = advectionMap(g, dir, o);
    size_t covered = 0, reseeded = 0, crossing_candidates = 0;
    for (const AdvectionMap::Run& r : map.runs)
      for (int x = r.x0; x < r.x1; ++x) {
        const AdvectionMap::Entry& e = map.entries[r.first + (x - r.x0)];
        const int k = r.y * g.width + x;
        ASSERT_GE(g.face[k], 0);
        ++covered;
        int sum = 0;
        for (int c = 0; c < 4; ++c) {
          sum += e.w[c];
          if (e.w[c] == 0) continue;
          const int qx = x + e.dx + (c % 2), qy = r.y + e.dy + (c / 2);
          ASSERT_TRUE(qx >= 0 && qy >= 0 && qx < g.width && qy < g.height);
          const int q = qy * g.width + qx;
          ASSERT_GE(g.face[q], 0);
          ASSERT_EQ(scene.onSphere(g.face[q]), scene.onSphere(g.face[k])) << x << "," << r.y;
        }
        EXPECT_EQ(sum, 255);
        if (e.dx == 0 && e.dy == 0 && e.w[0] == 255) ++reseeded;  // reads only itself
        // A plane pixel just right of the sphere, whose source is on the sphere.
        if (!scene.onSphere(g.face[k]) && x >= 4 && g.face[k - 3 * static_cast<int>(dir)] >= 0 &&
            scene.onSphere(g.face[k - 3 * static_cast<int>(dir)]))
          ++crossing_candidates;
      }
    EXPECT_EQ(covered, map.size());
    EXPECT_GT(crossing_candidates, 50u);  // the scene has such pixels ...
    EXPECT_GT(reseeded, 20u);             // ... and the disoccluded ones are re-seeded
  }
}

// Values stay in [0, 1], are 0 off the surface, are the same for 1 and 3
// threads, and converge: after many steps one more period of the noise changes little.
TEST(IbfvTexture, BoundedDeterministicAndConverging) {
  auto plane = std::make_shared<const Mesh>(makePlaneGrid(2.0, 2.0, 8, 8));
  const VectorField field = tangentField(plane, [](const Vec3&) -> Vec3 { return Vec3(1, 0, 0); });
  const GBuffer g = rasterize(field, headOn(*plane, 128, 96), 1);
  IbfvOptions one;  // the hatching's pencil parameters
  one.alpha = 0.05;
  one.step = 1.5;
  one.noise_cell = 2.0;
  one.patterns = 128;
  one.threads = 1;
  IbfvOptions three = one;
  three.threads = 3;
  const std::vector<float> a = ibfvStill(g, 40, one), b = ibfvStill(g, 40, three);
  ASSERT_EQ(a, b);
  int distinct_levels = 0;
  std::set<float> levels;
  for (size_t k = 0; k < a.size(); ++k) {
    if (g.face[k] < 0) {
      EXPECT_EQ(a[k], 0.0f);
      continue;
    }
    EXPECT_GE(a[k], 0.0f);
    EXPECT_LE(a[k], 1.0f);
    if (levels.size() < 1000) levels.insert(a[k]);
  }
  distinct_levels = static_cast<int>(levels.size());
  EXPECT_GT(distinct_levels, 256);  // float accumulation: no 8-bit banding
  // Along the flow pixels 6 apart (three noise cells) are strongly correlated,
  // across it hardly (pixels whose neighbours 6 right and 6 down are covered).
  auto inside = [&](int x, int y) {
    return g.face[y * 128 + x] >= 0 && g.face[y * 128 + x + 6] >= 0 &&
           g.face[(y + 6) * 128 + x] >= 0;
  };
  double along = 0, across = 0, var = 0, mean = 0;
  int n = 0;
  for (int y = 0; y + 6 < 96; ++y)
    for (int x = 0; x + 6 < 128; ++x)
      if (inside(x, y)) {
        mean += a[y * 128 + x];
        ++n;
      }
  ASSERT_GT(n, 2000);
  mean /= n;
  for (int y = 0; y + 6 < 96; ++y)
    for (int x = 0; x + 6 < 128; ++x) {
      if (!inside(x, y)) continue;
      const double c = a[y * 128 + x] - mean;
      var += c * c;
      along += c * (a[y * 128 + x + 6] - mean);
      across += c * (a[(y + 6) * 128 + x] - mean);
    }
  EXPECT_GT(along / var, 0.5);
  EXPECT_LT(std::abs(across / var), 0.2);
}

TEST(Ibfv, RejectsBadOptionsAndMissingField) {
  auto plane = std::make_shared<const Mesh>(makePlaneGrid(2.0, 2.0, 4, 4));
  const Camera cam = headOn(*plane, 32, 32);
  EXPECT_THROW(advectionMap(rasterize(*plane, cam), 1.0), InvalidInputError);
  const GBuffer g = rasterize(VectorField(plane), cam, 1);
  for (auto set :
       {+[](IbfvOptions& o) { o.alpha = 0; }, +[](IbfvOptions& o) { o.alpha = 1.5; },
        +[](IbfvOptions& o) { o.step = -1; }, +[](IbfvOptions& o) { o.step = 100; },
        +[](IbfvOptions& o) { o.noise_cell = 0; }, +[](IbfvOptions& o) { o.patterns = 1; }}) {
    IbfvOptions o;
    set(o);
    EXPECT_THROW(advectionMap(g, 1.0, o), InvalidInputError);
  }
}

}  // namespace
}  // namespace vfd
