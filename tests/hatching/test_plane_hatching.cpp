// Flat hatching of planes (plane_hatching.hpp; issue 15, the studio's hatching
// preview of a plane): the plane fills the picture in its aspect, pixels
// beside it are the paper, the edges the flow enters by look like the middle,
// a design's field far from its elements is streaked (not raw noise), and
// the bytes do not depend on the thread count.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "hatch_test_util.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/hatching/plane_hatching.hpp"

namespace vfd::test {
namespace {

/// A plane grid of w x h units with a uniform field along document x.
VectorField uniformPlaneField(double w, double h, int nx, int ny) {
  auto mesh = std::make_shared<const Mesh>(makePlaneGrid(w, h, nx, ny));
  return tangentField(mesh, [](const Vec3&) { return Vec3(1, 0, 0); });
}

HatchOptions smallStill(int width, int height) {
  HatchOptions o;
  o.width = width;
  o.height = height;
  o.steps = 48;
  o.threads = 1;
  return o;
}

bool isPaper(const Image& img, int x, int y, const Rgb& paper) {
  return img.at(x, y, 0) == paper.r && img.at(x, y, 1) == paper.g && img.at(x, y, 2) == paper.b;
}

/// Pixels of the n x n block at (x0, y0) clearly darker than the paper.
int graphiteIn(const Image& img, int x0, int y0, int n) {
  const float paper = hatchStyle(HatchPreset::Pencil).paper.r;
  int dark = 0;
  for (int y = y0; y < y0 + n; ++y)
    for (int x = x0; x < x0 + n; ++x) dark += img.at(x, y, 0) < paper - 0.1f;
  return dark;
}

/// Mean absolute luminance change over a lag of `lag` pixels along x and
/// along y, in columns x0 <= x < x1 (all rows but the last `lag`).
struct Change {
  double along_x = 0, along_y = 0;
};
Change changeIn(const Image& img, int x0, int x1, int lag) {
  const std::vector<double> l = luminance(img);
  Change c;
  int n = 0;
  for (int y = 0; y + lag < img.height; ++y)
    for (int x = x0; x < x1 && x + lag < img.width; ++x) {
      const double v = l[static_cast<size_t>(y) * img.width + x];
      c.along_x += std::abs(l[static_cast<size_t>(y) * img.width + x + lag] - v);
      c.along_y += std::abs(l[static_cast<size_t>(y + lag) * img.width + x] - v);
      ++n;
    }
  c.along_x /= n;
  c.along_y /= n;
  return c;
}

TEST(PlaneHatching, FillsAPictureOfItsAspect) {
  const VectorField field = uniformPlaneField(512, 256, 64, 32);
  PlaneHatcher hatcher(field, smallStill(240, 120));
  const PixelRect r = hatcher.plane();
  EXPECT_EQ(r.x0, 0);
  EXPECT_EQ(r.y0, 0);
  EXPECT_EQ(r.x1, 240);
  EXPECT_EQ(r.y1, 120);
  const Image img = hatcher.still();
  ASSERT_EQ(img.width, 240);
  ASSERT_EQ(img.height, 120);
  // Graphite in every 30 x 30 block, the corners and edges included: the
  // whole picture is hatched plane.
  for (int by = 0; by < 120; by += 30)
    for (int bx = 0; bx < 240; bx += 30)
      EXPECT_GT(graphiteIn(img, bx, by, 30), 0) << "block at " << bx << ", " << by;
}

TEST(PlaneHatching, BesideThePlaneIsThePaper) {
  const VectorField field = uniformPlaneField(256, 256, 32, 32);
  PlaneHatcher hatcher(field, smallStill(200, 100));
  const PixelRect r = hatcher.plane();
  EXPECT_EQ(r.x0, 50);
  EXPECT_EQ(r.x1, 150);
  EXPECT_EQ(r.y0, 0);
  EXPECT_EQ(r.y1, 100);
  const Image img = hatcher.still();
  const Rgb paper = hatchStyle(HatchPreset::Pencil).paper;
  for (int y = 0; y < 100; ++y)
    for (int x = 0; x < 200; ++x)
      if (x < 50 || x >= 150) ASSERT_TRUE(isPaper(img, x, y, paper)) << x << ", " << y;
  for (int by = 0; by < 100; by += 25)
    for (int bx = 50; bx < 150; bx += 25)
      EXPECT_GT(graphiteIn(img, bx, by, 25), 0) << "block at " << bx << ", " << by;
}

// A uniform flow along x enters at the left edge (and, for the still's
// backward half, at the right). IBFV streaks run along x: luminance changes
// little along x, and across x by the streaks' contrast. Where the flow
// enters a picture IBFV has no history: the first pixels hold their own noise
// and every streak starts there, as bars of the first pixels' values, whose
// contrast across the flow is about twice the interior's (the same plane
// hatched through a camera that frames it, without the band of virtual cells,
// shows it). With the band the edges look like the middle.
TEST(PlaneHatching, EdgesTheFlowEntersByLookLikeTheMiddle) {
  const VectorField field = uniformPlaneField(256, 256, 32, 32);
  const HatchOptions o = smallStill(256, 256);
  const Image img = PlaneHatcher(field, o).still();
  const Change left = changeIn(img, 0, 16, 4), right = changeIn(img, 240, 256, 4),
               middle = changeIn(img, 112, 144, 4);
  EXPECT_LT(middle.along_x, 0.5 * middle.along_y);  // streaks along the flow
  for (const Change& edge : {left, right}) {
    EXPECT_LT(edge.along_x, 0.5 * edge.along_y);
    EXPECT_GT(edge.along_y, 0.75 * middle.along_y);
    EXPECT_LT(edge.along_y, 1.3 * middle.along_y);
  }

  HatchOptions framed = o;
  framed.camera = CameraOptions{.azimuth = 0.0, .elevation = 0.0};
  framed.camera.distance = 128.0 / std::tan(0.5 * framed.camera.fov_y);
  const Image old = Hatcher(field, framed).still();
  EXPECT_GT(changeIn(old, 0, 16, 4).along_y, 1.5 * changeIn(old, 112, 144, 4).along_y);
}

// A design's field is a sum of basis fields weighted by exp(-d r^2): far from
// the one element here it is 1e-50 of its size near it, but its direction is
// clear (away from the source). The streaks follow it there as near the
// source (render/display_field.hpp); the field's length is not what slows them.
TEST(PlaneHatching, StreaksFarFromTheElementsFollowTheDirection) {
  auto mesh = std::make_shared<const Mesh>(makePlaneGrid(256, 256, 64, 64));
  const Vec3 c(40, 40, 0);
  const VectorField field = tangentField(
      mesh, [&](const Vec3& p) { return std::exp(-0.002 * (p - c).squaredNorm()) * (p - c); });
  const Image img = PlaneHatcher(field, smallStill(256, 256)).still();
  // In the far corner the flow runs along the diagonal (1, 1): little change
  // along it, the streaks' contrast across it.
  const std::vector<double> l = luminance(img);
  double along = 0, across = 0;
  for (int y = 196; y < 246; ++y)
    for (int x = 196; x < 246; ++x) {
      const double v = l[static_cast<size_t>(y) * 256 + x];
      along += std::abs(l[static_cast<size_t>(y + 3) * 256 + x + 3] - v);
      across += std::abs(l[static_cast<size_t>(y + 3) * 256 + x - 3] - v);
    }
  EXPECT_LT(along, 0.5 * across);
}

TEST(PlaneHatching, SameBytesForAnyThreadCount) {
  auto mesh = std::make_shared<const Mesh>(makePlaneGrid(300, 200, 48, 32));
  const VectorField field = tangentField(mesh, [](const Vec3& p) {
    return Vec3(-(p.y() - 100), p.x() - 150, 0);  // a centre
  });
  HatchOptions one = smallStill(150, 100), two = one;
  one.cross = two.cross = true;
  two.threads = 2;
  const Image a = PlaneHatcher(field, one).still(), b = PlaneHatcher(field, two).still();
  EXPECT_TRUE(a.pixels == b.pixels);
}

TEST(PlaneHatching, RefusesAMeshThatIsNotAPlaneGrid) {
  auto mesh = std::make_shared<const Mesh>(makeIcosphere(1));
  const VectorField field =
      tangentField(mesh, [](const Vec3& p) { return Vec3(-p.y(), p.x(), 0); });
  EXPECT_THROW(PlaneHatcher(field, smallStill(64, 64)), InvalidInputError);
}

TEST(PlaneHatching, PictureSizeInThePlanesAspect) {
  EXPECT_EQ(planePictureSize(600, 400, 1024), Eigen::Vector2i(1024, 683));
  EXPECT_EQ(planePictureSize(400, 600, 1024), Eigen::Vector2i(683, 1024));
  EXPECT_EQ(planePictureSize(512, 512, 300), Eigen::Vector2i(300, 300));
  EXPECT_EQ(planePictureSize(10000, 1, 100), Eigen::Vector2i(100, 1));
}

}  // namespace
}  // namespace vfd::test
