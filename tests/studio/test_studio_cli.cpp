// `vfd studio` end to end under a display (CI runs the suite under Xvfb with
// Mesa llvmpipe): screenshots of a plane and a photo have the asked size and
// show the flow and the topology in the paper's colours; without a display the
// command fails with one line instead of hanging; bad input is refused before
// a window opens.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/cli_runner.hpp"
#include "studio_fixtures.hpp"
#include "vfd/images/image_io.hpp"
#include "vfd/render/field_picture.hpp"

namespace vfd {
namespace {

namespace fs = std::filesystem;
using test::runVfd;

#define VFD_REQUIRE_DISPLAY()                                                       \
  do {                                                                              \
    const char* display = std::getenv("DISPLAY");                                   \
    if (!display || !*display)                                                      \
      GTEST_SKIP() << "no display: run the suite under xvfb-run -a -s \"-screen 0 " \
                      "1280x1024x24\" (scripts/setup.sh test does)";                \
  } while (0)

double luminance(const Image& im, int x, int y) {
  return 0.2126 * im.at(x, y, 0) + 0.7152 * im.at(x, y, 1) + 0.0722 * im.at(x, y, 2);
}

/// Standard deviation of the luminance over a rectangle.
double spread(const Image& im, int x0, int y0, int x1, int y1) {
  double s = 0, s2 = 0;
  int n = 0;
  for (int y = y0; y < y1; ++y)
    for (int x = x0; x < x1; ++x) {
      const double l = luminance(im, x, y);
      s += l;
      s2 += l * l;
      ++n;
    }
  const double mean = s / n;
  return std::sqrt(std::max(0.0, s2 / n - mean * mean));
}

/// Pixels of `colour` (within 10/255 per channel) in the image.
std::vector<Vec2> pixelsOf(const Image& im, const Rgb& colour) {
  std::vector<Vec2> found;
  const float c[3] = {colour.r, colour.g, colour.b};
  for (int y = 0; y < im.height; ++y)
    for (int x = 0; x < im.width; ++x) {
      bool same = true;
      for (int k = 0; k < 3; ++k) same = same && std::abs(im.at(x, y, k) - c[k]) <= 10.0f / 255;
      if (same) found.emplace_back(x, y);
    }
  return found;
}

TEST(StudioCli, PlaneScreenshotShowsTheFlowAndTheTopology) {
  VFD_REQUIRE_DISPLAY();
  test::TempDir dir("studio_shot");
  const auto r = runVfd({"studio", test::studioDesign("plane_topology.json").string(),
                         "--screenshot", (dir / "p.png").string(), "--frames", "40"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Image shot = readImage(dir / "p.png");
  ASSERT_EQ(shot.width, 1280);
  ASSERT_EQ(shot.height, 800);
  ASSERT_EQ(shot.channels, 3);
  // The view (right of the 330-pixel design panel) holds the animated flow:
  // its centre region is far from flat.
  EXPECT_GT(spread(shot, 700, 300, 900, 500), 0.15);
  // The domain is fitted into the view: 512 units over the view's height
  // less 5% margins. The analysed singularities are drawn as dots in the
  // paper's colours near where the plane's 512 x 512 maps them; the view
  // rectangle starts below the menu bar and ends above the status bar, so
  // the dots are found within a few pixels of the estimate.
  const double view_top = 21, view_bottom = 800 - 27;
  const double scale = 0.9 * (view_bottom - view_top) / 512;
  const Vec2 origin(330 + 0.5 * (950 - scale * 512), view_top + 0.05 * (view_bottom - view_top));
  struct Expected {
    SingularityType type;
    Vec2 at;
  };
  for (const Expected& e : {Expected{SingularityType::Source, {167.2, 247.7}},
                            Expected{SingularityType::Sink, {385.1, 240.8}},
                            Expected{SingularityType::Saddle, {239.3, 262.4}}}) {
    const Vec2 expected = origin + scale * e.at;
    int near = 0;
    for (const Vec2& p : pixelsOf(shot, singularityColor(e.type)))
      if ((p - expected).norm() < 14) ++near;
    EXPECT_GE(near, 20) << toString(e.type) << " dot near " << expected.transpose();
  }
}

TEST(StudioCli, ScreenshotsHaveTheAskedSizeAndThePhotoShows) {
  VFD_REQUIRE_DISPLAY();
  test::TempDir dir("studio_photo");
  const auto r =
      runVfd({"studio", (test::sourceDir() / "painterly/designs/cat_chelsea.json").string(),
              "--screenshot", (dir / "cat.png").string(), "--frames", "10", "--size", "640x400",
              "--no-flow"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Image shot = readImage(dir / "cat.png");
  ASSERT_EQ(shot.width, 640);
  ASSERT_EQ(shot.height, 400);
  // With the flow off the photo is drawn as it is: its picture region
  // correlates with the photo resized to where the view puts it (not
  // perfectly: the elements, dots and separatrices cover part of it).
  const Image photo = readImage(test::sourceDir() / "images/samples/cat_chelsea.png");
  const double view_top = 21, view_bottom = 400 - 27, view_w = 640 - 330;
  const double m = 0.05 * std::min(view_w, view_bottom - view_top);
  const double scale =
      std::min((view_w - 2 * m) / photo.width, (view_bottom - view_top - 2 * m) / photo.height);
  const Vec2 origin(330 + 0.5 * (view_w - scale * photo.width),
                    view_top + 0.5 * (view_bottom - view_top - scale * photo.height));
  double sa = 0, sb = 0, saa = 0, sbb = 0, sab = 0;
  int n = 0;
  for (int y = 4; y + 4 < photo.height; y += 3)
    for (int x = 4; x + 4 < photo.width; x += 3) {
      const Vec2 p = origin + scale * Vec2(x + 0.5, y + 0.5);
      const double a = luminance(photo, x, y);
      const double b = luminance(shot, static_cast<int>(p.x()), static_cast<int>(p.y()));
      sa += a, sb += b, saa += a * a, sbb += b * b, sab += a * b, ++n;
    }
  const double cov = sab / n - sa / n * sb / n;
  const double corr = cov / std::sqrt((saa / n - sa / n * sa / n) * (sbb / n - sb / n * sb / n));
  EXPECT_GT(corr, 0.6);
}

TEST(StudioCli, WithoutADisplayItFailsWithOneLine) {
  test::TempDir dir("studio_nodisplay");
  test::ScopedEnv display("DISPLAY", std::nullopt);
  test::ScopedEnv wayland("WAYLAND_DISPLAY", std::nullopt);
  const auto r = runVfd({"studio", test::studioDesign("plane_topology.json").string(),
                         "--screenshot", (dir / "p.png").string(), "--frames", "2"});
  EXPECT_EQ(r.exit_code, 1);
  ASSERT_EQ(r.errLines().size(), 1u) << r.err;
  EXPECT_NE(r.err.find("error: studio: cannot open a window"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("xvfb-run"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir / "p.png"));
  EXPECT_TRUE(dir.entries().empty());
}

TEST(StudioCli, BadInputIsRefusedBeforeAWindowOpens) {
  test::TempDir dir("studio_bad");
  test::ScopedEnv display("DISPLAY", std::nullopt);  // a window would fail with exit 1
  test::writeFile(dir / "bad.json",
                  "{\"version\": 1, \"domain\": {\"kind\": \"plane\", \"size\": [64, 64]}, "
                  "\"elements\": [{\"type\": \"sorce\", \"at\": [1, 2]}]}");
  auto r = runVfd({"studio", (dir / "bad.json").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  ASSERT_EQ(r.errLines().size(), 1u) << r.err;
  EXPECT_NE(r.err.find("elements[0].type"), std::string::npos) << r.err;
  // The screenshot may not overwrite the design.
  fs::copy_file(test::studioDesign("plane_topology.json"), dir / "d.json");
  const std::string before = test::readFile(dir / "d.json");
  r = runVfd({"studio", (dir / "d.json").string(), "--screenshot", (dir / "d.json").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_EQ(test::readFile(dir / "d.json"), before);
  r = runVfd({"studio", (dir / "d.json").string(), "--screenshot", (dir / "d.jpg").string()});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  r = runVfd({"studio", (dir / "d.json").string(), "--size", "20x3000"});
  EXPECT_EQ(r.exit_code, 2) << r.err;
  EXPECT_NE(r.err.find("--size"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace vfd
