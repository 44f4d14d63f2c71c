// Paint texture (Hertzmann, "Fast Paint Texture", NPAR 2002): the brush
// texture a stroke deposits, the lighting of the height field, and the
// painting with it.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "painterly_test_util.hpp"
#include "stroke_height.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/painterly/paint.hpp"

using namespace vfd;
using namespace vfd::painterly;
using vfd::test::blobsPhoto;
using vfd::test::discAndGradient;
using vfd::test::gradientGuide;

namespace {

double luminance(const std::vector<float>& rgb) {
  double s = 0;
  for (size_t i = 0; i + 2 < rgb.size(); i += 3)
    s += 0.299 * rgb[i] + 0.587 * rgb[i + 1] + 0.114 * rgb[i + 2];
  return s / (static_cast<double>(rgb.size()) / 3);
}

}  // namespace

// A straight stroke along x: no paint at its edge, grooves that run along it
// (the height changes across the stroke far more than along it) about 2.5 px
// apart.
TEST(PaintTexture, BristleGroovesRunAlongTheStroke) {
  const std::vector<Eigen::Vector2f> pts{
      {10.5f, 20.5f}, {18.5f, 20.5f}, {26.5f, 20.5f}, {34.5f, 20.5f}};
  painterly::detail::StrokeHeight h;
  h.points = pts.data();
  h.count = static_cast<int>(pts.size());
  h.radius = 8;
  h.phase = 0.3f;
  h.wobble = 0.6f;
  // Edge: pixel centres 8 or more from the centreline.
  EXPECT_EQ(h.at(20, 28), 0.0f);  // centre 28.5, 8 below
  EXPECT_EQ(h.at(20, 12), 0.0f);
  EXPECT_GT(h.at(20, 20), 0.3f);
  // Across: local maxima of the height over the 15 rows inside the stroke.
  int maxima = 0;
  double across = 0, along = 0;
  for (int y = 14; y <= 26; ++y) {
    const float a = h.at(22, y - 1), b = h.at(22, y), c = h.at(22, y + 1);
    maxima += b > a && b > c;
  }
  EXPECT_GE(maxima, 4);  // 13 rows / 2.5 px ~ 5 grooves
  EXPECT_LE(maxima, 6);
  for (int y = 14; y <= 26; ++y) {
    across += std::abs(h.at(22, y + 1) - h.at(22, y));
    along += std::abs(h.at(23, y) - h.at(22, y));
  }
  EXPECT_GT(across, 5 * along);
  // The same stroke drawn as a dab has its grooves straight too, not rings.
  painterly::detail::StrokeHeight dab = h;
  dab.count = 1;
  dab.wobble = 0;  // grooves along x
  double acrossDab = 0, alongDab = 0;
  for (int y = 16; y <= 24; ++y) {
    acrossDab += std::abs(dab.at(12, y + 1) - dab.at(12, y));
    alongDab += std::abs(dab.at(13, y) - dab.at(12, y));
  }
  EXPECT_GT(acrossDab, 2 * alongDab);
}

// The lighting keeps a flat surface's colour exactly; on a bump, the side
// facing the light is brighter and the far side darker, and turning the light
// around swaps them.
TEST(PaintTexture, LightingFollowsTheLight) {
  const int W = 40, H = 30;
  std::vector<float> flatRelief(static_cast<size_t>(W) * H, 0.7f);
  std::vector<float> colour(3 * static_cast<size_t>(W) * H, 100.0f);
  PaintTexture t;
  t.strength = 1;
  t.light_azimuth = 180;  // from the left
  t.light_elevation = 45;
  painterly::detail::shadeRows(colour.data(), flatRelief.data(), W, H, 0, H, t);
  for (float c : colour) EXPECT_FLOAT_EQ(c, 100.0f);

  std::vector<float> bump(static_cast<size_t>(W) * H);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x)
      bump[y * W + x] =
          4.0f * std::exp(-((x - 20.0f) * (x - 20.0f) + (y - 15.0f) * (y - 15.0f)) / 18.0f);
  const auto lit = [&](double azimuth, int x, int y) {
    std::vector<float> c(3 * static_cast<size_t>(W) * H, 100.0f);
    PaintTexture l = t;
    l.light_azimuth = azimuth;
    painterly::detail::shadeRows(c.data(), bump.data(), W, H, 0, H, l);
    return c[3 * (y * W + x)];
  };
  EXPECT_GT(lit(180, 17, 15), 100.0f);  // left slope, lit from the left
  EXPECT_LT(lit(180, 23, 15), 100.0f);  // right slope
  EXPECT_LT(lit(0, 17, 15), 100.0f);    // light from the right: swapped
  EXPECT_GT(lit(0, 23, 15), 100.0f);
  EXPECT_GT(lit(90, 20, 12), 100.0f);  // from the top: the upper slope (y down)
  EXPECT_LT(lit(90, 20, 18), 100.0f);
}

// Texture 0 is the flat painting byte for byte; a texture changes the
// picture by lighting only (mean brightness kept within 3%), the same bytes
// for any thread count, for both references.
TEST(PaintTexture, OffByDefaultDeterministicWhenOn) {
  const Image photo = blobsPhoto(120, 80, 10, 3);
  for (const Reference r : {Reference::Paper, Reference::Author}) {
    PaintOptions o;
    o.style = preset("expressionist");
    o.rules = rulesOf(r);
    o.threads = 1;
    const Painting flat = paint(photo, gradientGuide(), o);
    o.texture.light_azimuth = 30;  // a light alone changes nothing
    EXPECT_EQ(paint(photo, gradientGuide(), o).image.pixels, flat.image.pixels) << toString(r);
    o.texture.strength = 1;
    const Painting a = paint(photo, gradientGuide(), o);
    o.threads = 2;
    const Painting b = paint(photo, gradientGuide(), o);
    EXPECT_EQ(a.image.pixels, b.image.pixels) << toString(r);
    EXPECT_NE(a.image.pixels, flat.image.pixels) << toString(r);
    EXPECT_NEAR(luminance(a.image.pixels) / luminance(flat.image.pixels), 1.0, 0.03) << toString(r);
    // The layers' figures are the flat painting's.
    for (size_t l = 0; l < flat.layers.size(); ++l)
      EXPECT_EQ(a.layers[l].strokes, flat.layers[l].strokes);
  }
}

TEST(PaintTexture, RejectsBadValues) {
  const Image photo = discAndGradient(32, 24, 10, 12, 5, 20, 10);
  PaintOptions o;
  o.style = preset("impressionist");
  o.texture.strength = -1;
  EXPECT_THROW(paint(photo, gradientGuide(), o), InvalidInputError);
  o.texture.strength = 1;
  o.texture.light_elevation = 0;
  EXPECT_THROW(paint(photo, gradientGuide(), o), InvalidInputError);
  o.texture.light_elevation = 45;
  o.texture.light_azimuth = std::nan("");
  EXPECT_THROW(paint(photo, gradientGuide(), o), InvalidInputError);
}
