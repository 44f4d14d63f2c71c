#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <utility>

#include "painterly_test_util.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/rotation.hpp"
#include "vfd/painterly/paint.hpp"
#include "vfd/painterly/reference.hpp"

using namespace vfd;
using namespace vfd::painterly;
using vfd::test::blobsPhoto;
using vfd::test::centerField;
using vfd::test::fieldGuide;
using vfd::test::uniformField;

namespace {

PaintOptions optionsFor(const std::string& style, std::uint64_t seed = 1) {
  PaintOptions o;
  o.style = preset(style);
  o.seed = seed;
  o.record_strokes = true;
  return o;
}

/// |sin| of the angle between the segment a->b and the vector v.
double absSin(const Eigen::Vector2f& a, const Eigen::Vector2f& b, const Eigen::Vector2d& v) {
  const Eigen::Vector2d s = (b - a).cast<double>();
  const double n = s.norm() * v.norm();
  return n > 0 ? std::abs(s.x() * v.y() - s.y() * v.x()) / n : 0.0;
}

/// Orientation (radians, mod pi) of the painted strokes in a window, from the
/// structure tensor of the luminance: the strokes run across the dominant
/// gradient. Returns the coherence ((l1 - l2) / (l1 + l2)) in `coherence`.
double strokeOrientation(const Image& img, int x0, int y0, int x1, int y1, double& coherence) {
  const auto lum = [&](int x, int y) {
    return 0.299 * img.at(x, y, 0) + 0.587 * img.at(x, y, 1) + 0.114 * img.at(x, y, 2);
  };
  double jxx = 0, jxy = 0, jyy = 0;
  for (int y = std::max(1, y0); y < std::min(img.height - 1, y1); ++y)
    for (int x = std::max(1, x0); x < std::min(img.width - 1, x1); ++x) {
      const double gx = 0.5 * (lum(x + 1, y) - lum(x - 1, y));
      const double gy = 0.5 * (lum(x, y + 1) - lum(x, y - 1));
      jxx += gx * gx;
      jxy += gx * gy;
      jyy += gy * gy;
    }
  const double tr = jxx + jyy;
  const double diff = std::sqrt((jxx - jyy) * (jxx - jyy) + 4 * jxy * jxy);
  coherence = tr > 0 ? diff / tr : 0.0;
  return 0.5 * std::atan2(2 * jxy, jxx - jyy) + kPi / 2;
}

}  // namespace

TEST(Paint, StrokesFollowARegularElement) {
  const int W = 240, H = 160;
  const Image photo = blobsPhoto(W, H);
  const double angle = 0.6;
  const Eigen::Vector2d v(std::cos(angle), std::sin(angle));
  for (const char* style : {"impressionist", "expressionist"}) {
    const Painting p = paint(photo, fieldGuide(uniformField(W, H, angle)), optionsFor(style));
    double sum = 0;
    long n = 0;
    for (const Stroke& s : p.strokes)
      for (size_t i = 1; i < s.points.size(); ++i, ++n)
        sum += absSin(s.points[i - 1], s.points[i], v);
    ASSERT_GT(n, 1000) << style;
    EXPECT_LT(sum / n, 0.05) << style;
  }
}

TEST(Paint, StrokesCircleACenter) {
  const int W = 240, H = 240;
  const double cx = 120, cy = 120;
  const Image photo = blobsPhoto(W, H, 12, 3);
  const Painting p =
      paint(photo, fieldGuide(centerField(W, H, cx, cy)), optionsFor("impressionist"));
  // Tangential share: mean |cos| between each segment and the circle's tangent
  // at the segment's midpoint, away from the core (radius > 3R).
  double cosSum = 0;
  long n = 0;
  for (const Stroke& s : p.strokes)
    for (size_t i = 1; i < s.points.size(); ++i) {
      const Eigen::Vector2d m = 0.5 * (s.points[i - 1] + s.points[i]).cast<double>();
      const Eigen::Vector2d rad(m.x() - cx, m.y() - cy);
      if (rad.norm() < 3 * s.radius) continue;
      const Eigen::Vector2d tangent(-rad.y(), rad.x());
      cosSum +=
          std::sqrt(std::max(0.0, 1 - std::pow(absSin(s.points[i - 1], s.points[i], tangent), 2)));
      ++n;
    }
  ASSERT_GT(n, 500);
  EXPECT_GT(cosSum / n, 0.97);
}

TEST(Paint, PaintedImageShowsTheFieldToAStructureTensor) {
  // Smooth blobs have weak gradients of their own, so the painted stroke
  // edges dominate the structure tensor.
  const int W = 256, H = 256;
  const Image photo = blobsPhoto(W, H, 16, 11);
  {
    const double angle = -0.9;
    PaintOptions o = optionsFor("impressionist");
    o.style.threshold = 10;  // more, shorter strokes: more edges to measure
    const Painting p = paint(photo, fieldGuide(uniformField(W, H, angle)), o);
    double coh;
    const double phi = strokeOrientation(p.image, 0, 0, W, H, coh);
    const double err = std::abs(std::sin(phi - angle));
    EXPECT_LT(err, std::sin(10 * kPi / 180)) << "orientation " << phi << " vs " << angle;
    EXPECT_GT(coh, 0.2);
  }
  {
    const double cx = 128, cy = 128;
    PaintOptions o = optionsFor("impressionist");
    o.style.threshold = 10;
    const Painting p = paint(photo, fieldGuide(centerField(W, H, cx, cy)), o);
    // Local tensors in 24x24 windows on rings around the center.
    double sinSum = 0, wSum = 0;
    for (int wy = 0; wy + 24 <= H; wy += 24)
      for (int wx = 0; wx + 24 <= W; wx += 24) {
        const double mx = wx + 12 - cx, my = wy + 12 - cy, r = std::hypot(mx, my);
        if (r < 40 || r > 120) continue;
        double coh;
        const double phi = strokeOrientation(p.image, wx, wy, wx + 24, wy + 24, coh);
        const double tangent = std::atan2(mx, -my);
        sinSum += coh * std::abs(std::sin(phi - tangent));
        wSum += coh;
      }
    ASSERT_GT(wSum, 0);
    EXPECT_LT(sinSum / wSum, 0.3);
  }
}

TEST(Paint, FirstLayerCoversEveryPixelAndErrorDecreases) {
  const int W = 173, H = 121;  // not multiples of any grid step
  Image photo = blobsPhoto(W, H, 20, 5);
  // Add fine detail the finer brushes must pick up: a black and white checkered patch.
  for (int y = 30; y < 90; ++y)
    for (int x = 40; x < 130; ++x)
      for (int k = 0; k < 3; ++k) photo.at(x, y, k) = ((x / 6) + (y / 6)) % 2 ? 0.95f : 0.05f;
  for (const auto& style : styleNames()) {
    const Painting p = paint(photo, fieldGuide(uniformField(W, H, 0.3)), optionsFor(style));
    ASSERT_EQ(p.layers.size(), preset(style).brushes.size());
    EXPECT_EQ(p.layers[0].uncovered_pixels, 0) << style;
    EXPECT_EQ(p.layers[0].cell_share, 1.0) << style;
    for (size_t l = 0; l < p.layers.size(); ++l) {
      const LayerStats& s = p.layers[l];
      EXPECT_EQ(s.radius, preset(style).brushes[l]);
      int n = 0;
      for (const Stroke& k : p.strokes) n += k.layer == static_cast<int>(l);
      EXPECT_EQ(n, s.strokes);
      // A layer that paints nothing leaves the canvas as it was; one that
      // paints (without jitter) brings it closer to the photo.
      if (l > 0 && s.strokes == 0) {
        EXPECT_EQ(s.mean_error, p.layers[l - 1].mean_error) << style;
      }
      if (l > 0 && s.strokes > 0 && !preset(style).jitter.any()) {
        EXPECT_LT(s.mean_error, p.layers[l - 1].mean_error) << style << " layer " << l;
      }
    }
  }
  // Without jitter the mean error drops on every layer, by over 10% in all.
  const Painting p = paint(photo, fieldGuide(uniformField(W, H, 0.3)), optionsFor("impressionist"));
  EXPECT_LT(p.layers.back().mean_error, 0.9 * p.layers.front().mean_error);
}

TEST(Paint, StrokeLengthsRespectTheLimits) {
  const int W = 160, H = 200;
  const Image photo = blobsPhoto(W, H);
  const Painting p = paint(photo, fieldGuide(uniformField(W, H, 1.1)), optionsFor("impressionist"));
  const PaintStyle s = preset("impressionist");
  long interior = 0, full = 0;
  for (const Stroke& k : p.strokes) {
    ASSERT_GE(k.points.size(), 1u);
    EXPECT_LE(k.points.size(), static_cast<size_t>(s.max_length + 1));
    for (size_t i = 1; i < k.points.size(); ++i)
      EXPECT_NEAR((k.points[i] - k.points[i - 1]).norm(), k.radius, 1e-3);
    for (const auto& q : k.points) {
      EXPECT_GE(q.x(), 0);
      EXPECT_LT(q.x(), W);
      EXPECT_GE(q.y(), 0);
      EXPECT_LT(q.y(), H);
    }
    if (k.layer == 0) {
      ++interior;
      // On the bare canvas only the border or maxL ends a stroke.
      const Eigen::Vector2f next =
          k.points.back() + k.radius * Eigen::Vector2f(std::cos(1.1f), std::sin(1.1f));
      const bool leaves = next.x() < 0 || next.y() < 0 || next.x() >= W || next.y() >= H;
      if (!leaves) {
        EXPECT_EQ(k.points.size(), static_cast<size_t>(s.max_length + 1));
        ++full;
      }
    }
  }
  EXPECT_GT(full, 0);
  EXPECT_GT(interior, 0);
  // Pointillism: dots only.
  const Painting d = paint(photo, fieldGuide(uniformField(W, H, 1.1)), optionsFor("pointillist"));
  for (const Stroke& k : d.strokes) EXPECT_EQ(k.points.size(), 1u);
}

TEST(Paint, VanishingFieldGivesDabs) {
  const int W = 64, H = 48;
  const Image photo = blobsPhoto(W, H);
  const Painting p = paint(photo, fieldGuide(FieldGrid(W, H)), optionsFor("impressionist"));
  for (const Stroke& k : p.strokes) EXPECT_EQ(k.points.size(), 1u);
  EXPECT_EQ(p.layers[0].uncovered_pixels, 0);
}

TEST(Paint, GradientDirectionRunsAlongEdges) {
  // Luminance varies with x only: the gradient is horizontal, strokes vertical.
  const int W = 160, H = 120;
  Image photo(W, H, 3);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) {
      const float t = 0.5f + 0.4f * std::sin(x * 0.07f);
      photo.at(x, y, 0) = t;
      photo.at(x, y, 1) = 0.6f * t;
      photo.at(x, y, 2) = 0.3f;
    }
  StrokeGuide g;
  g.direction = Direction::Gradient;
  const Painting p = paint(photo, g, optionsFor("impressionist"));
  double sum = 0;
  long n = 0;
  for (const Stroke& s : p.strokes)
    for (size_t i = 1; i < s.points.size(); ++i, ++n)
      sum += absSin(s.points[i - 1], s.points[i], Eigen::Vector2d(0, 1));
  ASSERT_GT(n, 100);
  EXPECT_LT(sum / n, 0.05);
}

TEST(Paint, BlendWithFullWeightIsTheField) {
  const int W = 120, H = 90;
  const Image photo = blobsPhoto(W, H);
  const FieldGrid f = centerField(W, H, 50, 40);
  StrokeGuide b = fieldGuide(f);
  b.direction = Direction::Blend;
  b.weight.assign(static_cast<size_t>(W) * H, 1.0f);
  const Painting pf = paint(photo, fieldGuide(f), optionsFor("impressionist"));
  const Painting pb = paint(photo, b, optionsFor("impressionist"));
  ASSERT_EQ(pf.strokes.size(), pb.strokes.size());
  for (size_t i = 0; i < pf.strokes.size(); ++i) {
    ASSERT_EQ(pf.strokes[i].points.size(), pb.strokes[i].points.size());
    for (size_t k = 0; k < pf.strokes[i].points.size(); ++k)
      EXPECT_LT((pf.strokes[i].points[k] - pb.strokes[i].points[k]).norm(), 1e-2);
  }
  // Zero weight follows the gradient normal (up to the sign of travel).
  b.weight.assign(b.weight.size(), 0.0f);
  StrokeGuide g;
  g.direction = Direction::Gradient;
  const Painting pg = paint(photo, g, optionsFor("impressionist"));
  const Painting p0 = paint(photo, b, optionsFor("impressionist"));
  ASSERT_GT(pg.strokes.size(), 0u);
  EXPECT_EQ(pg.layers[0].strokes, p0.layers[0].strokes);
}

TEST(Paint, SeedDeterminesTheBytesThreadsDoNot) {
  const int W = 150, H = 100;
  const Image photo = blobsPhoto(W, H, 10, 9);
  const StrokeGuide g = fieldGuide(centerField(W, H, 70, 45));
  for (const char* style : {"impressionist", "expressionist"}) {
    PaintOptions o = optionsFor(style, 42);
    o.threads = 1;
    const Painting a = paint(photo, g, o);
    o.threads = 2;
    const Painting b = paint(photo, g, o);
    EXPECT_EQ(a.image.pixels, b.image.pixels) << style;
    o.seed = 43;
    const Painting c = paint(photo, g, o);
    EXPECT_NE(a.image.pixels, c.image.pixels) << style;
  }
}

TEST(Paint, AMovedPhotoPaintsTheSameBytesInItsOwnStorage) {
  const int W = 150, H = 100;
  const StrokeGuide g = fieldGuide(centerField(W, H, 70, 45));
  for (const int channels : {3, 1, 4})
    for (const Reference ref : {Reference::Author, Reference::Paper}) {
      const Image photo = blobsPhoto(W, H, 10, 9, std::max(channels, 3));
      Image source = photo;
      if (channels == 1) {  // grey: the first channel
        source = Image(W, H, 1);
        for (int y = 0; y < H; ++y)
          for (int x = 0; x < W; ++x) source.at(x, y, 0) = photo.at(x, y, 0);
      }
      PaintOptions o = optionsFor("impressionist", 5);
      o.rules = rulesOf(ref);
      const Painting a = paint(source, g, o);
      Image moved = source;
      const float* storage = moved.pixels.data();
      const Painting b = paint(std::move(moved), g, o);
      EXPECT_EQ(a.image.pixels, b.image.pixels) << channels << " channels";
      EXPECT_EQ(a.image.channels, b.image.channels);
      ASSERT_EQ(a.layers.size(), b.layers.size());
      for (size_t l = 0; l < a.layers.size(); ++l)
        EXPECT_EQ(a.layers[l].strokes, b.layers[l].strokes);
      // An RGB photo's storage is the painting's; others need their own.
      EXPECT_EQ(b.image.pixels.data() == storage, channels == 3) << channels << " channels";
    }
}

TEST(Paint, KeepsAlphaAndPaintsGrey) {
  const int W = 64, H = 40;
  const Image rgba = blobsPhoto(W, H, 6, 2, 4);
  const Painting p = paint(rgba, fieldGuide(uniformField(W, H, 0)), optionsFor("impressionist"));
  ASSERT_EQ(p.image.channels, 4);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) EXPECT_EQ(p.image.at(x, y, 3), rgba.at(x, y, 3));
  Image grey(W, H, 1);
  for (int y = 0; y < H; ++y)
    for (int x = 0; x < W; ++x) grey.at(x, y, 0) = static_cast<float>(x) / W;
  const Painting q = paint(grey, fieldGuide(uniformField(W, H, 0)), optionsFor("impressionist"));
  ASSERT_EQ(q.image.channels, 3);
  for (size_t i = 0; i < q.image.pixels.size(); i += 3) {
    EXPECT_EQ(q.image.pixels[i], q.image.pixels[i + 1]);
    EXPECT_EQ(q.image.pixels[i], q.image.pixels[i + 2]);
  }
}

TEST(Paint, RejectsBadInput) {
  const PaintOptions o = optionsFor("impressionist");
  EXPECT_THROW(paint(Image(), fieldGuide(FieldGrid(0, 0)), o), InvalidInputError);
  const Image photo = blobsPhoto(32, 24);
  EXPECT_THROW(paint(photo, fieldGuide(FieldGrid(24, 32)), o), InvalidInputError);
  StrokeGuide b = fieldGuide(FieldGrid(32, 24));
  b.direction = Direction::Blend;
  EXPECT_THROW(paint(photo, b, o), InvalidInputError);
  PaintOptions bad = o;
  bad.style.brushes = {2, 4};
  EXPECT_THROW(paint(photo, fieldGuide(FieldGrid(32, 24)), bad), InvalidInputError);
  EXPECT_THROW(directionFromString("sideways"), InvalidInputError);
}
