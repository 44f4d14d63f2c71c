// `vfd studio` end to end under a display (CI runs the suite under Xvfb with
// Mesa llvmpipe): screenshots of a plane and a photo have the asked size and
// show the flow and the topology in the paper's colours; without a display the
// command fails with one line instead of hanging; bad input is refused before
// a window opens.
#include <gtest/gtest.h>
#include <signal.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>
#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdlib>
#include <string>
#include <vector>

#include "app/cli_runner.hpp"
#include "studio_fixtures.hpp"
#include "vfd/core/document/design_field.hpp"
#include "vfd/core/document/design_io.hpp"
#include "vfd/core/document/report_io.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/images/image_io.hpp"
#include "vfd/render/field_picture.hpp"
#include "vfd/render/rasterizer.hpp"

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

/// The view's rectangle in a screenshot of `width` x `height`: right of the
/// 330-pixel design panel, below the menu bar, above the status bar.
struct ViewRect {
  int x0 = 330, y0 = 21, x1 = 0, y1 = 0;
  ViewRect(int width, int height) : x1(width), y1(height - 27) {}
  int width() const { return x1 - x0; }
  int height() const { return y1 - y0; }
};

/// The mesh view's background colour (the window's clear colour).
bool isBackground(const Image& im, int x, int y) {
  const float bg[3] = {0.13f, 0.14f, 0.16f};
  for (int k = 0; k < 3; ++k)
    if (std::abs(im.at(x, y, k) - bg[k]) > 2.5f / 255) return false;
  return true;
}

TEST(StudioCli, MeshScreenshotShowsTheFlowOnTheSurfaceOnly) {
  VFD_REQUIRE_DISPLAY();
  test::TempDir dir("studio_mesh");
  const fs::path design = test::studioDesign("cow_mesh.json");
  const auto flow =
      runVfd({"studio", design.string(), "--screenshot", (dir / "m.png").string(), "--frames", "40",
              "--size", "640x400", "--view", "30,20", "--restore-autosave", "no"});
  ASSERT_EQ(flow.exit_code, 0) << flow.err;
  const auto flat = runVfd({"studio", design.string(), "--screenshot", (dir / "flat.png").string(),
                            "--frames", "2", "--size", "640x400", "--view", "30,20", "--no-flow",
                            "--restore-autosave", "no"});
  ASSERT_EQ(flat.exit_code, 0) << flat.err;
  const Image shot = readImage(dir / "m.png"), still = readImage(dir / "flat.png");
  ASSERT_EQ(shot.width, 640);
  ASSERT_EQ(shot.height, 400);
  // The silhouette the CPU rasteriser gives with the same camera (the GPU
  // view and render's camera agree) over the view's rectangle.
  const ViewRect view(640, 400);
  const DesignedField domain = buildDesignField(loadDesign(design));
  CameraOptions camera;
  camera.azimuth = 30 * M_PI / 180;
  camera.elevation = 20 * M_PI / 180;
  const GBuffer g =
      rasterize(*domain.mesh, makeCamera(*domain.mesh, view.width(), view.height(), camera));
  const auto covered = [&](int x, int y) {  // view pixel (x, y) on the CPU silhouette
    return x >= 0 && y >= 0 && x < g.width && y < g.height && g.covered(x, y);
  };
  const auto nearSilhouette = [&](int x, int y, int r) {
    for (int dy = -r; dy <= r; ++dy)
      for (int dx = -r; dx <= r; ++dx)
        if (covered(x + dx, y + dy)) return true;
    return false;
  };
  int both = 0, either = 0, cpu = 0, stray = 0;
  double steps = 0, still_steps = 0;
  int interior = 0;
  for (int y = 0; y < view.height(); ++y)
    for (int x = 0; x < view.width(); ++x) {
      const bool gpu = !isBackground(shot, view.x0 + x, view.y0 + y), c = covered(x, y);
      both += gpu && c;
      either += gpu || c;
      cpu += c;
      // Off the surface (beyond the markers' overhang) nothing is drawn.
      if (gpu && !nearSilhouette(x, y, 7)) ++stray;
      // Pairs of surface pixels, not under the overlays (coloured, or the
      // markers' dark rims: the shading is never that dark).
      const auto grey = [&](const Image& im, int px, int py) {
        const float r = im.at(px, py, 0), gr = im.at(px, py, 1), b = im.at(px, py, 2);
        return std::max({r, gr, b}) - std::min({r, gr, b}) < 0.1f &&
               (&im != &still || luminance(im, px, py) > 0.15);
      };
      const int sx = view.x0 + x, sy = view.y0 + y;
      if (c && covered(x + 1, y + 1) && covered(x - 1, y) && covered(x, y - 1) &&
          grey(still, sx, sy) && grey(still, sx + 1, sy + 1) && grey(shot, sx, sy) &&
          grey(shot, sx + 1, sy + 1)) {
        steps += std::abs(luminance(shot, sx, sy) - luminance(shot, sx + 1, sy + 1));
        still_steps += std::abs(luminance(still, sx, sy) - luminance(still, sx + 1, sy + 1));
        ++interior;
      }
    }
  // The cow covers a good share of the view, and the GPU's silhouette is
  // the CPU's up to the edge pixels and the overlay markers' overhang.
  EXPECT_GT(cpu, view.width() * view.height() / 8);
  EXPECT_GT(static_cast<double>(both) / either, 0.95) << both << " / " << either;
  EXPECT_EQ(stray, 0);
  // The flow is on the surface: neighbouring pixels differ a lot (streaks
  // of noise), where the still picture is smooth Lambert shading.
  ASSERT_GT(interior, 1000);
  EXPECT_GT(steps / interior, 0.08);
  EXPECT_LT(still_steps / interior, 0.04);
  EXPECT_GT(steps, 3 * still_steps);
}

// A preview pane opened through the action path (the script's preview step is
// the Render button's call): the screenshot shows the pane with the hatching
// `vfd hatch` makes for the same design and settings, at 1:1, to within 2/255
// mean absolute difference (the texture is drawn at texel centres).
TEST(StudioCli, APreviewPaneShowsTheCommandsPicture) {
  VFD_REQUIRE_DISPLAY();
  test::TempDir dir("studio_preview");
  const fs::path design = test::studioDesign("cow_mesh.json");
  auto r = runVfd({"hatch", "--design", design.string(), "-o", (dir / "cli.png").string(), "--size",
                   "200x150", "--steps", "16", "--threads", "1", "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  test::writeFile(dir / "preview.json",
                  R"([{"wait": true},
                      {"preview": "hatching", "settings": {"size": [200, 150], "steps": 16}},
                      {"wait_preview": "hatching"}])");
  r = runVfd({"studio", design.string(), "--script", (dir / "preview.json").string(),
              "--screenshot", (dir / "s.png").string(), "--frames", "6", "--size", "1280x800",
              "--no-flow", "--restore-autosave", "no"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Image shot = readImage(dir / "s.png"), cli = readImage(dir / "cli.png");
  ASSERT_EQ(shot.width, 1280);
  ASSERT_EQ(cli.width, 200);
  // Where the picture is: the offset whose 64 sample pixels match best.
  std::vector<std::pair<int, int>> samples;
  for (int k = 0; k < 64; ++k) samples.emplace_back((k * 37) % 200, (k * 53) % 150);
  const auto differenceAt = [&](int ox, int oy, const std::vector<std::pair<int, int>>& at) {
    double d = 0;
    for (const auto& [x, y] : at)
      for (int c = 0; c < 3; ++c) d += std::abs(shot.at(ox + x, oy + y, c) - cli.at(x, y, c));
    return d / (3.0 * at.size());
  };
  double best = 1e9;
  int bx = -1, by = -1;
  for (int oy = 0; oy + 150 <= shot.height; ++oy)
    for (int ox = 640; ox + 200 <= shot.width; ++ox) {
      const double d = differenceAt(ox, oy, samples);
      if (d < best) {
        best = d;
        bx = ox;
        by = oy;
      }
    }
  std::vector<std::pair<int, int>> every;
  for (int y = 0; y < 150; ++y)
    for (int x = 0; x < 200; ++x) every.emplace_back(x, y);
  ASSERT_GE(bx, 0);
  EXPECT_LT(differenceAt(bx, by, every), 2.0 / 255) << "at " << bx << ", " << by;
  // Not blank: the hatching has paper and graphite.
  EXPECT_GT(spread(shot, bx, by, bx + 200, by + 150), 0.05);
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

/// Pixels whose whole 3 x 3 neighbourhood has `colour`: the cores of the
/// filled singularity dots (element boxes and lines are too thin to have any).
std::vector<Vec2> dotCores(const Image& im, const Rgb& colour) {
  const float c[3] = {colour.r, colour.g, colour.b};
  auto same = [&](int x, int y) {
    for (int k = 0; k < 3; ++k)
      if (std::abs(im.at(x, y, k) - c[k]) > 10.0f / 255) return false;
    return true;
  };
  std::vector<Vec2> found;
  for (int y = 1; y + 1 < im.height; ++y)
    for (int x = 1; x + 1 < im.width; ++x) {
      bool all = true;
      for (int dy = -1; dy <= 1 && all; ++dy)
        for (int dx = -1; dx <= 1 && all; ++dx) all = same(x + dx, y + dy);
      if (all) found.emplace_back(x, y);
    }
  return found;
}

/// Where the window's 1280 x 800 layout draws document point p of a 512 x 512
/// plane (the view right of the 330-pixel panel, between the menu and status
/// bars, 5% margins), within a few pixels.
Vec2 onScreen(const Vec2& p) {
  const double top = 21, bottom = 800 - 27;
  const double scale = 0.9 * (bottom - top) / 512;
  return Vec2(330 + 0.5 * (950 - scale * 512), top + 0.05 * (bottom - top)) + scale * p;
}

TEST(StudioCli, AScriptedCancelIsSavedAndShown) {
  VFD_REQUIRE_DISPLAY();
  test::TempDir dir("studio_cancel");
  fs::copy_file(test::studioDesign("plane_topology.json"), dir / "d.json");
  // Where `vfd design` finds the saddle and the sink.
  auto r =
      runVfd({"design", (dir / "d.json").string(), "--report", (dir / "r.json").string(), "-q"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Report report = reportFromJson(nlohmann::json::parse(test::readFile(dir / "r.json")));
  Vec3 saddle = Vec3::Zero(), sink = Vec3::Zero();
  for (const Singularity& s : report.topology.singularities) {
    if (s.type == SingularityType::Saddle) saddle = s.position;
    if (s.type == SingularityType::Sink) sink = s.position;
  }
  // The clicks land a little off the dots, as a hand's would.
  test::writeFile(dir / "cancel.json",
                  "[{\"tool\": \"cancel\"}, {\"click\": [" + std::to_string(saddle.x() + 1.5) +
                      ", " + std::to_string(saddle.y() - 1) + "]}, {\"click\": [" +
                      std::to_string(sink.x() - 1) + ", " + std::to_string(sink.y() + 1.5) +
                      "]}, {\"wait\": true}, {\"save_as\": \"out.json\"}]");
  r = runVfd({"studio", (dir / "d.json").string(), "--script", (dir / "cancel.json").string(),
              "--screenshot", (dir / "s.png").string(), "--frames", "5", "--no-flow"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // The saved document is the original plus the cancel edit naming the two
  // singularities where the analysis found them.
  Design expected = loadDesign(dir / "d.json");
  Edit cancel;
  cancel.op = Edit::Op::Cancel;
  cancel.singularities = {saddle, sink};
  expected.edits.push_back(cancel);
  const Design saved = loadDesign(dir / "out.json");
  ASSERT_EQ(saved.edits.size(), 1u);
  ASSERT_EQ(saved.edits[0].singularities.size(), 2u);
  // Positions through the report's JSON (17 significant digits) and back.
  EXPECT_LT((saved.edits[0].singularities[0] - saddle).norm(), 1e-9);
  EXPECT_LT((saved.edits[0].singularities[1] - sink).norm(), 1e-9);
  expected.edits[0].singularities = saved.edits[0].singularities;
  EXPECT_EQ(test::readFile(dir / "out.json"), designToText(expected));
  // The picture shows the topology after the cancellation: no saddle or sink
  // dot, the source's and the focus's green dots where they were.
  const Image shot = readImage(dir / "s.png");
  ASSERT_EQ(shot.width, 1280);
  EXPECT_TRUE(dotCores(shot, singularityColor(SingularityType::Saddle)).empty());
  EXPECT_TRUE(dotCores(shot, singularityColor(SingularityType::Sink)).empty());
  int near_source = 0, near_focus = 0;
  for (const Vec2& p : dotCores(shot, singularityColor(SingularityType::Source)))
    if ((p - onScreen(Vec2(167.2, 247.7))).norm() < 12) ++near_source;
  // The focus's dot is a green ring round a white core: no 3 x 3 core, so
  // its green pixels are counted (no green separatrix is left to add any).
  for (const Vec2& p : pixelsOf(shot, singularityColor(SingularityType::RepellingFocus)))
    if ((p - onScreen(Vec2(255.1, 420.0))).norm() < 12) ++near_focus;
  EXPECT_GE(near_source, 9);
  EXPECT_GE(near_focus, 20);
}

TEST(StudioCli, AnAutosaveOutlivesAKilledProcess) {
  VFD_REQUIRE_DISPLAY();
  test::TempDir dir("studio_kill");
  fs::copy_file(test::studioDesign("plane_topology.json"), dir / "d.json");
  const std::string original = test::readFile(dir / "d.json");
  test::writeFile(dir / "add.json",
                  R"([{"tool": "add"}, {"type": "source"}, {"click": [100, 100]}])");
  const fs::path side = dir / ".d.json.autosave.json";
  // A session that never ends by itself, killed once its change is autosaved.
  const std::string vfd = VFD_CLI_PATH;
  std::vector<std::string> args = {vfd,
                                   "studio",
                                   (dir / "d.json").string(),
                                   "--script",
                                   (dir / "add.json").string(),
                                   "--screenshot",
                                   (dir / "never.png").string(),
                                   "--frames",
                                   "100000"};
  std::vector<char*> argv;
  for (auto& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  pid_t pid = 0;
  ASSERT_EQ(posix_spawn(&pid, vfd.c_str(), nullptr, nullptr, argv.data(), environ), 0);
  bool saved = false;
  for (int k = 0; k < 400 && !saved; ++k) {
    usleep(50000);
    std::error_code ec;
    if (fs::exists(side, ec)) {
      try {
        saved = loadDesign(side).elements.size() == 6;
      } catch (const Error&) {  // (written atomically: never half a file)
      }
    }
  }
  kill(pid, SIGKILL);
  int status = 0;
  waitpid(pid, &status, 0);
  ASSERT_TRUE(saved) << "no autosave with the added source within 20 s";
  EXPECT_EQ(test::readFile(dir / "d.json"), original);  // the document itself is untouched
  // The next session restores it; saving writes it to the document.
  test::writeFile(dir / "save.json", R"([{"save": true}])");
  auto r = runVfd({"studio", (dir / "d.json").string(), "--restore-autosave", "yes", "--script",
                   (dir / "save.json").string(), "--screenshot", (dir / "s.png").string(),
                   "--frames", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  Design expected = loadDesign(test::studioDesign("plane_topology.json"));
  Element source;
  source.type = ElementType::Source;
  const Design restored = loadDesign(dir / "d.json");
  ASSERT_EQ(restored.elements.size(), 6u);
  // The click went through the view's projection: (100, 100) within 1e-9.
  EXPECT_LT((restored.elements[5].at - Vec3(100, 100, 0)).norm(), 1e-9);
  source.at = restored.elements[5].at;
  expected.elements.push_back(source);
  EXPECT_EQ(test::readFile(dir / "d.json"), designToText(expected));
  EXPECT_FALSE(fs::exists(side));
  // --restore-autosave no discards a leftover autosave and keeps the document.
  const std::string kept = test::readFile(dir / "d.json");
  test::writeFile(side, original);
  r = runVfd({"studio", (dir / "d.json").string(), "--restore-autosave", "no", "--screenshot",
              (dir / "s.png").string(), "--frames", "2"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(test::readFile(dir / "d.json"), kept);
  EXPECT_FALSE(fs::exists(side));
}

}  // namespace
}  // namespace vfd
