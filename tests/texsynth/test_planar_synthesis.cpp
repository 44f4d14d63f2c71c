// Planar synthesis (texsynth/planar_synthesis.hpp): the pattern turns with the
// field, circles a center, the fast search stays near the exact one,
// determinism over threads, coordinates that reproduce the colours, maps and
// bad input.
#include <gtest/gtest.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <vector>

#include "texsynth_test_util.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/images/image_io.hpp"
#include "vfd/texsynth/planar_synthesis.hpp"
#include "vfd/texsynth/stripe_exemplar.hpp"

namespace vfd::test {
namespace {

using namespace vfd::texsynth;
namespace fs = std::filesystem;

TEST(StripeExemplar, VariesAlongYOnly) {
  const Image s = stripeExemplar({64, 64, 16, 0.5});
  ASSERT_EQ(s.channels, 1);
  for (int y = 0; y < 64; ++y)
    for (int x = 1; x < 64; ++x) ASSERT_EQ(s.at(x, y, 0), s.at(0, y, 0));
  // Period 16: rows 16 apart are equal, dark and light both present.
  for (int y = 0; y + 16 < 64; ++y) EXPECT_FLOAT_EQ(s.at(0, y, 0), s.at(0, y + 16, 0));
  const auto [lo, hi] = std::minmax_element(s.pixels.begin(), s.pixels.end());
  EXPECT_NEAR(*lo, 0.1f, 1e-6f);
  EXPECT_NEAR(*hi, 0.9f, 1e-6f);
  // The exemplar itself: stripes along x.
  EXPECT_LT(orientationErrorDegrees(stripeAngle(s, [](int, int) { return true; }), 0), 0.01);
}

TEST(PlanarSynthesis, StripesFollowAUniformFieldWithin5Degrees) {
  const Image ex = stripeExemplar({64, 64, 16, 0.5});
  for (double deg : {0.0, 30.0, 45.0, 60.0, 90.0, 135.0, 160.0}) {
    PlanarSynthesisOptions o;
    o.seed = 7;
    const PlanarSynthesis r = synthesizePlanar(ex, uniformField(128, 128, deg), o);
    ASSERT_EQ(r.image.width, 128);
    ASSERT_EQ(r.image.height, 128);
    const double a =
        stripeAngle(r.image, [](int x, int y) { return x >= 8 && y >= 8 && x < 120 && y < 120; });
    EXPECT_LT(orientationErrorDegrees(a, deg * std::numbers::pi / 180), 5.0) << deg << " degrees";
  }
}

TEST(PlanarSynthesis, StripesCircleACenter) {
  const Image ex = stripeExemplar({64, 64, 12, 0.5});
  const int n = 192;
  const double c = n / 2.0;
  PlanarSynthesisOptions o;
  o.seed = 3;
  const PlanarSynthesis r = synthesizePlanar(ex, centerField(n, n, c, c), o);
  // Local structure tensors on 15 x 15 windows whose centres lie in the
  // annulus 30 <= r <= 85; error against the tangent direction there.
  std::vector<double> errors;
  for (int y = 8; y < n - 8; y += 6)
    for (int x = 8; x < n - 8; x += 6) {
      const double dx = x + 0.5 - c, dy = y + 0.5 - c, rad = std::hypot(dx, dy);
      if (rad < 30 || rad > 85) continue;
      const double a = stripeAngle(
          r.image, [&](int px, int py) { return std::abs(px - x) <= 7 && std::abs(py - y) <= 7; });
      errors.push_back(orientationErrorDegrees(a, std::atan2(dx, -dy)));
    }
  ASSERT_GT(errors.size(), 200u);
  std::sort(errors.begin(), errors.end());
  const double median = errors[errors.size() / 2];
  EXPECT_LT(median, 10.0);
  // Most windows agree; the few that do not sit on stripe breaks.
  EXPECT_LT(errors[errors.size() * 3 / 4], 20.0);
}

/// A crop of the bundled grass (a natural, non-periodic exemplar).
Image grassCrop(int side) {
  const Image g = readImage(fs::path(VFD_SOURCE_DIR) / "images/samples/grass_gray.png");
  Image c(side, side, g.channels, g.encoding);
  for (int y = 0; y < side; ++y)
    for (int x = 0; x < side; ++x)
      for (int k = 0; k < g.channels; ++k) c.at(x, y, k) = g.at(x + 40, y + 40, k);
  return c;
}

TEST(PlanarSynthesis, FastSearchErrorWithin1_3xOfExact) {
  const Image ex = grassCrop(40);
  const FieldGrid f = uniformField(64, 64, 30);
  PlanarSynthesisOptions o;
  o.seed = 11;
  const PlanarSynthesis fast = synthesizePlanar(ex, f, o);
  o.coherence_set = 0;  // plain coherence: no k-coherence sets, no kd-tree
  const PlanarSynthesis plain = synthesizePlanar(ex, f, o);
  o.exact = true;
  const PlanarSynthesis exact = synthesizePlanar(ex, f, o);
  ASSERT_GT(exact.mean_error, 0);
  EXPECT_LE(fast.mean_error, 1.3 * exact.mean_error)
      << "fast " << fast.mean_error << " exact " << exact.mean_error;
  // The k-coherence sets and the kd-tree fallback only add candidates.
  EXPECT_LE(fast.mean_error, plain.mean_error);
  std::printf("mean neighbourhood error: k-coherence %.6f, coherence %.6f, exact %.6f\n",
              fast.mean_error, plain.mean_error, exact.mean_error);
  RecordProperty("fast_error", std::to_string(fast.mean_error));
  RecordProperty("exact_error", std::to_string(exact.mean_error));
}

TEST(PlanarSynthesis, SameSeedSameResultForAnyThreads) {
  const Image ex = grassCrop(48);
  const FieldGrid f = centerField(96, 80, 40, 40);
  PlanarSynthesisOptions o;
  o.seed = 5;
  o.threads = 1;
  const PlanarSynthesis a = synthesizePlanar(ex, f, o);
  o.threads = 2;
  const PlanarSynthesis b = synthesizePlanar(ex, f, o);
  o.threads = 3;
  const PlanarSynthesis c = synthesizePlanar(ex, f, o);
  EXPECT_EQ(a.coords, b.coords);
  EXPECT_EQ(a.coords, c.coords);
  EXPECT_EQ(a.image.pixels, b.image.pixels);
  o.seed = 6;
  const PlanarSynthesis d = synthesizePlanar(ex, f, o);
  EXPECT_NE(a.coords, d.coords);
}

TEST(PlanarSynthesis, CoordinatesReproduceTheColoursAndCarryMaps) {
  Image ex(40, 36, 4);
  for (int y = 0; y < ex.height; ++y)
    for (int x = 0; x < ex.width; ++x) {
      ex.at(x, y, 0) = x / 40.f;
      ex.at(x, y, 1) = y / 36.f;
      ex.at(x, y, 2) = ((x * 7 + y * 13) % 17) / 17.f;
      ex.at(x, y, 3) = 0.5f + 0.5f * ((x + y) % 2);
    }
  const FieldGrid f = uniformField(50, 30, 20);
  const PlanarSynthesis r = synthesizePlanar(ex, f);
  ASSERT_EQ(r.image.channels, 4);
  ASSERT_EQ(r.coords.size(), 50u * 30u);
  for (int y = 0; y < 30; ++y)
    for (int x = 0; x < 50; ++x) {
      const ExemplarCoord q = r.coords[y * 50 + x];
      ASSERT_GE(q.x, 0);
      ASSERT_LT(q.x, 40);
      for (int k = 0; k < 4; ++k) ASSERT_EQ(r.image.at(x, y, k), ex.at(q.x, q.y, k));
    }
  // A map (one channel) follows the same coordinates.
  Image map(40, 36, 1);
  for (size_t i = 0; i < map.pixels.size(); ++i) map.pixels[i] = static_cast<float>(i % 97) / 97;
  const Image carried = transferMap(map, r.coords, 50, 30, 40, 36);
  for (int i = 0; i < 50 * 30; ++i)
    ASSERT_EQ(carried.pixels[i], map.at(r.coords[i].x, r.coords[i].y, 0));
  EXPECT_THROW(transferMap(Image(39, 36, 1), r.coords, 50, 30, 40, 36), InvalidInputError);
}

TEST(PlanarSynthesis, RejectsBadExemplarsAndOptions) {
  const FieldGrid f = uniformField(32, 32, 0);
  EXPECT_THROW(synthesizePlanar(Image(2, 2, 1), f), InvalidInputError);
  EXPECT_THROW(synthesizePlanar(Image(9, 64, 3), f), InvalidInputError);  // < 2K wide
  Image none;
  none.width = 32;
  none.height = 32;
  EXPECT_THROW(synthesizePlanar(none, f), InvalidInputError);
  PlanarSynthesisOptions o;
  o.neighborhood = 4;
  EXPECT_THROW(synthesizePlanar(stripeExemplar(), f, o), InvalidInputError);
  o.neighborhood = 5;
  o.levels = 6;  // a 64 x 64 exemplar allows fewer with K = 5
  EXPECT_THROW(synthesizePlanar(stripeExemplar(), f, o), InvalidInputError);
}

}  // namespace
}  // namespace vfd::test
