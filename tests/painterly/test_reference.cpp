// The two references (vfd/painterly/reference.hpp): the author's
// implementation reproduced to the byte, counts that follow each reference's
// definitions, and each rule changing only what it defines.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <string>

#include <opencv2/imgproc.hpp>

#include "painterly_test_util.hpp"
#include "vfd/images/image_io.hpp"
#include "vfd/painterly/paint.hpp"

using namespace vfd;
using namespace vfd::painterly;
using vfd::test::discAndGradient;
using vfd::test::gradientGuide;
using vfd::test::kDiscBackground;

namespace {

namespace fs = std::filesystem;

PaintOptions referenceOptions(const PaintStyle& style, Reference r, int threads = 2) {
  PaintOptions o;
  o.style = style;
  o.rules = rulesOf(r);
  o.threads = threads;
  return o;
}

/// The preset without its colour jitter (the author's jitter draws from an
/// unseeded generator, so only jitter-free runs can match his bytes).
PaintStyle withoutJitter(const std::string& name) {
  PaintStyle s = preset(name);
  s.jitter = ColorJitter{};
  return s;
}

/// Mean Euclidean RGB distance (0-255) and the number of differing pixels
/// between two 8-bit-valued images of the same size.
struct Difference {
  double mean = 0;
  long pixels = 0;
};
Difference difference(const Image& a, const Image& b) {
  Difference d;
  const size_t n = static_cast<size_t>(a.width) * a.height;
  for (size_t i = 0; i < n; ++i) {
    double s = 0;
    for (int k = 0; k < 3; ++k) {
      const double e = 255.0 * (a.pixels[i * a.channels + k] - b.pixels[i * b.channels + k]);
      s += e * e;
    }
    d.mean += std::sqrt(s);
    d.pixels += std::lround(std::sqrt(s)) > 0;
  }
  d.mean /= static_cast<double>(n);
  return d;
}

/// Error of pixel (x, y) against the flat background: the Euclidean RGB
/// distance on the 0-255 scale.
double errorToBackground(const Image& img, int x, int y) {
  double s = 0;
  for (int k = 0; k < 3; ++k) {
    const double e = std::lround(255.0 * img.at(x, y, k)) - kDiscBackground[k];
    s += e * e;
  }
  return std::sqrt(s);
}

}  // namespace

// The author's program (github.com/hertzmann/painterJava, driven by his Batch
// presets, jitter set to 0 where a preset has it) painted the 96 x 64 disc and
// gradient; its pictures are the goldens. Bound: not one pixel may differ
// (mean colour difference 0), and the per-layer counts are those it printed.
TEST(Reference, AuthorReproducesPainterJavaToTheByte) {
  const Image photo = discAndGradient(96, 64, 30, 36, 14, 52, 28);
  const struct {
    const char* style;
    std::vector<int> counts;  // as his program printed them
  } cases[] = {{"impressionist", {96, 109, 256}},
               {"expressionist", {96, 150, 465}},
               {"colorist", {96, 52, 184}},
               {"pointillist", {1536, 171}}};
  for (const auto& c : cases) {
    const Painting p =
        paint(photo, gradientGuide(), referenceOptions(withoutJitter(c.style), Reference::Author));
    ASSERT_EQ(p.layers.size(), c.counts.size()) << c.style;
    for (size_t l = 0; l < c.counts.size(); ++l)
      EXPECT_EQ(p.layers[l].strokes, c.counts[l]) << c.style << " layer " << l;
    const fs::path golden = fs::path(VFD_TEST_DATA) / "painterly" /
                            (std::string("painterjava_") + c.style + "_disc96.png");
    ReadOptions ro;
    ro.encoding = Encoding::SRGB;
    const Image his = readImage(golden, ro);
    ASSERT_EQ(his.width, 96);
    ASSERT_EQ(his.height, 64);
    const Difference d = difference(p.image, his);
    EXPECT_EQ(d.pixels, 0) << c.style;
    EXPECT_EQ(d.mean, 0.0) << c.style;
  }
}

// Counts derived from the definitions alone. Layer 1 has one cell (a 64 px
// grid on a 64 x 64 picture), so one dab of radius 64 paints the whole canvas
// with the colour of its start pixel: the paper's bare pixel nearest the
// cell centre (31, 31), the author's first pixel of the window (0, 0); both
// are background. With no blur, layer 2's error at a pixel is then its
// distance to the background, and a cell gets a stroke exactly when that
// error summed over the paper's 4 x 4 cell, or over the author's 5 x 5 window
// centred on the grid point (4i, 4j), exceeds T*g^2 = 100*16.
TEST(Reference, CountsFollowEachReferencesDefinitions) {
  const int W = 64, H = 64, g = 4;
  const Image photo = discAndGradient(W, H, 20, 40, 10, 36, 24);
  PaintStyle style = preset("impressionist");
  style.brushes = {64, 4};
  style.blur = 0;
  style.min_length = 0;
  style.max_length = 0;
  const double limit = style.threshold * g * g;
  int paperCount = 0, authorCount = 0;
  for (int cy = 0; cy < H / g; ++cy)
    for (int cx = 0; cx < W / g; ++cx) {
      double paper = 0, author = 0;
      for (int y = cy * g; y < cy * g + g; ++y)
        for (int x = cx * g; x < cx * g + g; ++x) paper += errorToBackground(photo, x, y);
      for (int x = std::max(0, cx * g - g / 2); x <= std::min(W - 1, cx * g + g / 2); ++x)
        for (int y = std::max(0, cy * g - g / 2); y <= std::min(H - 1, cy * g + g / 2); ++y)
          author += errorToBackground(photo, x, y);
      // Well posed: no sum within rounding of the threshold.
      ASSERT_GT(std::abs(paper - limit), 0.5) << cx << "," << cy;
      ASSERT_GT(std::abs(author - limit), 0.5) << cx << "," << cy;
      paperCount += paper > limit;
      authorCount += author > limit;
    }
  ASSERT_NE(paperCount, authorCount);  // the windows differ where it shows
  RecordProperty("paper_layer2_strokes", paperCount);
  RecordProperty("author_layer2_strokes", authorCount);

  for (const Reference r : {Reference::Paper, Reference::Author}) {
    PaintOptions o = referenceOptions(style, r);
    o.record_strokes = true;
    const Painting p = paint(photo, gradientGuide(), o);
    ASSERT_EQ(p.layers.size(), 2u);
    EXPECT_EQ(p.layers[0].strokes, 1) << toString(r);
    EXPECT_EQ(p.layers[0].uncovered_pixels, 0) << toString(r);
    EXPECT_EQ(p.layers[1].grid_step, g);
    EXPECT_EQ(p.layers[1].cells, (W / g) * (H / g));
    EXPECT_EQ(p.layers[1].strokes, r == Reference::Paper ? paperCount : authorCount) << toString(r);
    ASSERT_FALSE(p.strokes.empty());
    const Eigen::Vector2f start = p.strokes.front().points.front();
    const float s = r == Reference::Paper ? 31.5f : 0.5f;
    EXPECT_EQ(start, Eigen::Vector2f(s, s)) << toString(r);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(p.strokes.front().color[k], kDiscBackground[k], 1e-3);
  }
}

// The grid step: the paper rounds f_g*R, the author truncates (and only the
// window rule says so).
TEST(Reference, GridStepRoundsOrTruncates) {
  const Image photo = discAndGradient(64, 48, 20, 24, 10, 36, 20);
  PaintStyle style = preset("impressionist");
  style.brushes = {4};
  style.grid = 0.375;  // f_g*R = 1.5
  for (const bool window : {false, true}) {
    PaintOptions o = referenceOptions(style, Reference::Paper);
    o.rules.window = window;
    const Painting p = paint(photo, gradientGuide(), o);
    const int g = window ? 1 : 2;
    EXPECT_EQ(p.layers[0].grid_step, g);
    EXPECT_EQ(p.layers[0].cells, (64 / g) * (48 / g));
    EXPECT_EQ(p.layers[0].strokes, p.layers[0].cells);  // every cell of the bare canvas
  }
}

// Each of the three rules the counts hinge on, switched on alone over the
// paper: it changes what its definition says and leaves the rest.
TEST(Reference, BlurWindowAndStartEachChangeOnlyTheirDefinition) {
  const int W = 96, H = 64;
  const Image photo = discAndGradient(W, H, 30, 36, 14, 52, 28);
  PaintOptions base = referenceOptions(preset("impressionist"), Reference::Paper);
  base.record_strokes = true;
  const Painting paper = paint(photo, gradientGuide(), base);
  const auto firstLayerStarts = [](const Painting& p) {
    std::vector<Eigen::Vector2f> s;
    for (const Stroke& k : p.strokes)
      if (k.layer == 0) s.push_back(k.points.front());
    std::sort(s.begin(), s.end(), [](const auto& a, const auto& b) {
      return a.y() != b.y() ? a.y() < b.y() : a.x() < b.x();
    });
    return s;
  };
  const std::vector<Eigen::Vector2f> paperStarts = firstLayerStarts(paper);
  ASSERT_EQ(paperStarts.size(), 96u);
  // The paper: the pixel nearest the centre of the 8 x 8 cell, (8i+3, 8j+3).
  for (const auto& s : paperStarts) {
    EXPECT_EQ(std::fmod(s.x() - 3.5f, 8.0f), 0.0f);
    EXPECT_EQ(std::fmod(s.y() - 3.5f, 8.0f), 0.0f);
  }
  const auto with = [&](const char* rule) {
    PaintOptions o = base;
    setRule(o.rules, rule, true);
    return paint(photo, gradientGuide(), o);
  };
  {
    // Blur: the reference changes (stroke colours and where strokes go), the
    // grid and the first layer's starts do not.
    const Painting p = with("blur");
    EXPECT_EQ(firstLayerStarts(p), paperStarts);
    for (size_t l = 0; l < p.layers.size(); ++l) {
      EXPECT_EQ(p.layers[l].grid_step, paper.layers[l].grid_step);
      EXPECT_EQ(p.layers[l].cells, paper.layers[l].cells);
    }
    EXPECT_EQ(p.layers[0].strokes, paper.layers[0].strokes);
    int colourChanged = 0;
    for (size_t i = 0; i < 96; ++i) colourChanged += p.strokes[i].color != paper.strokes[i].color;
    EXPECT_GT(colourChanged, 0);
    EXPECT_NE(p.layers[1].strokes, paper.layers[1].strokes);
  }
  {
    // Start: only where a first-layer stroke begins: the cell's first pixel.
    const Painting p = with("start");
    const std::vector<Eigen::Vector2f> starts = firstLayerStarts(p);
    ASSERT_EQ(starts.size(), paperStarts.size());
    for (size_t i = 0; i < starts.size(); ++i)
      EXPECT_EQ(starts[i], paperStarts[i] - Eigen::Vector2f(3, 3));
    EXPECT_EQ(p.layers[0].strokes, paper.layers[0].strokes);
    for (size_t l = 0; l < p.layers.size(); ++l)
      EXPECT_EQ(p.layers[l].cells, paper.layers[l].cells);
  }
  {
    // Window: the first layer starts at the grid points (the bare pixel
    // nearest (8i, 8j) is the grid point itself), and the error is summed
    // over other pixels, so the later counts move; the grid is the same
    // (f_g*R is an integer).
    const Painting p = with("window");
    const std::vector<Eigen::Vector2f> starts = firstLayerStarts(p);
    ASSERT_EQ(starts.size(), paperStarts.size());
    for (size_t i = 0; i < starts.size(); ++i)
      EXPECT_EQ(starts[i], paperStarts[i] - Eigen::Vector2f(3, 3));
    for (size_t l = 0; l < p.layers.size(); ++l)
      EXPECT_EQ(p.layers[l].cells, paper.layers[l].cells);
    EXPECT_NE(p.layers[1].strokes, paper.layers[1].strokes);
  }
}

// Same seed, same bytes, whatever the thread count, for every style and both
// references, with and without paint texture; another seed changes the
// painting.
TEST(Reference, SeedGivesTheBytesThreadsDoNot) {
  const Image photo = discAndGradient(96, 64, 30, 36, 14, 52, 28);
  for (const auto& style : styleNames())
    for (const Reference r : {Reference::Paper, Reference::Author})
      for (const double texture : {0.0, 1.0}) {
        SCOPED_TRACE(style + " " + toString(r) + " texture " + std::to_string(texture));
        PaintOptions o = referenceOptions(preset(style), r, 1);
        o.seed = 5;
        o.texture.strength = texture;
        const Painting a = paint(photo, gradientGuide(), o);
        o.threads = 2;
        const Painting b = paint(photo, gradientGuide(), o);
        EXPECT_EQ(a.image.pixels, b.image.pixels);
        o.seed = 6;
        const Painting c = paint(photo, gradientGuide(), o);
        EXPECT_NE(a.image.pixels, c.image.pixels);
      }
}

// The measurement: the 1280 x 850 raccoon (OpenCV INTER_CUBIC from
// the 1024 x 768 photo), impressionist, gradient directions. His program
// painted 17,120 / 21,632 / 96,291 strokes; so does the author reference.
TEST(Reference, RaccoonCountsAreTheAuthors) {
  const fs::path path = fs::path(VFD_SHARED_DATA) / "photos" / "raccoon.png";
  if (!fs::exists(path)) GTEST_SKIP() << "shared data not found: " << path;
  ReadOptions ro;
  ro.encoding = Encoding::SRGB;
  const Image small = readImage(path, ro);
  cv::Mat in(small.height, small.width, CV_8UC3), out;
  for (int y = 0; y < small.height; ++y)
    for (int x = 0; x < small.width; ++x)
      for (int k = 0; k < 3; ++k)
        in.at<cv::Vec3b>(y, x)[k] =
            static_cast<unsigned char>(std::lround(255 * small.at(x, y, k)));
  cv::resize(in, out, cv::Size(1280, 850), 0, 0, cv::INTER_CUBIC);
  Image photo(1280, 850, 3);
  for (int y = 0; y < 850; ++y)
    for (int x = 0; x < 1280; ++x)
      for (int k = 0; k < 3; ++k) photo.at(x, y, k) = out.at<cv::Vec3b>(y, x)[k] / 255.0f;
  const Painting p =
      paint(photo, gradientGuide(), referenceOptions(preset("impressionist"), Reference::Author));
  ASSERT_EQ(p.layers.size(), 3u);
  EXPECT_EQ(p.layers[0].strokes, 17120);
  EXPECT_EQ(p.layers[1].strokes, 21632);
  EXPECT_EQ(p.layers[2].strokes, 96291);
}
