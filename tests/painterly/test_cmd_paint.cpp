// `vfd paint` end to end: runs the built binary on generated photos and
// designs and checks outputs, determinism, bit depth, alpha, the strokes file,
// the report, style overrides and that bad input gives exit 2 and no output.
#include <gtest/gtest.h>

#include <cmath>

#include <nlohmann/json.hpp>

#include "app/cli_runner.hpp"
#include "painterly_test_util.hpp"
#include "test_support.hpp"
#include "vfd/images/image_io.hpp"
#include "vfd/painterly/paint.hpp"

namespace vfd::test {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

/// A blob photo written as PNG (8- or 16-bit, RGB or RGBA).
fs::path writePhoto(const TempDir& dir, const std::string& name, int w, int h, int channels = 3,
                    BitDepth depth = BitDepth::U8) {
  const fs::path p = dir / name;
  WriteOptions o;
  o.depth = depth;
  writeImage(p, blobsPhoto(w, h, 10, 4, channels), o);
  return p;
}

/// A plane design of the given size with one center (ccw) at c.
fs::path writeCenterDesign(const TempDir& dir, const std::string& name, double w, double h,
                           double cx, double cy) {
  const json d = {{"version", 1},
                  {"domain", {{"kind", "plane"}, {"size", {w, h}}, {"resolution", 64}}},
                  {"elements", {{{"type", "ccw_center"}, {"at", {cx, cy}}}}}};
  writeFile(dir / name, d.dump());
  return dir / name;
}

TEST(PaintCli, PaintsWithAScaledPlaneDesign) {
  TempDir dir("paint_cli");
  const fs::path photo = writePhoto(dir, "p.png", 240, 120);
  // Designed on a 120 x 60 plane: scaled by 2, the center lands at (160, 60).
  const fs::path design = writeCenterDesign(dir, "d.json", 120, 60, 80, 30);
  // The paper's reference: its first layer covers every pixel (the author's
  // can leave the right and bottom edges to the finer layers).
  const CliResult r =
      runVfd({"paint", photo.string(), "--design", design.string(), "-o",
              (dir / "out.png").string(), "--strokes", (dir / "s.json").string(), "--report",
              (dir / "r.json").string(), "--quiet", "--reference", "paper"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  const ImageFileSpec spec = readImageSpec(dir / "out.png");
  EXPECT_EQ(spec.width, 240);
  EXPECT_EQ(spec.height, 120);
  EXPECT_EQ(spec.channels, 3);

  const json s = json::parse(readFile(dir / "s.json"));
  const json rep = json::parse(readFile(dir / "r.json"));
  ASSERT_EQ(rep["layers"].size(), 3u);
  long strokes = 0;
  for (const auto& l : rep["layers"]) strokes += l["strokes"].get<long>();
  ASSERT_EQ(s["strokes"].size(), static_cast<size_t>(strokes));
  EXPECT_EQ(rep["layers"][0]["uncovered_pixels"], 0);
  // Strokes circle the scaled center.
  double cosSum = 0;
  long n = 0;
  for (const auto& k : s["strokes"]) {
    ASSERT_TRUE(k.contains("layer") && k.contains("radius") && k.contains("color"));
    ASSERT_EQ(k["color"].size(), 3u);
    const auto& pts = k["points"];
    for (size_t i = 1; i < pts.size(); ++i) {
      const double ax = pts[i - 1][0], ay = pts[i - 1][1], bx = pts[i][0], by = pts[i][1];
      const double mx = 0.5 * (ax + bx) - 160, my = 0.5 * (ay + by) - 60;
      const double r0 = std::hypot(mx, my), len = std::hypot(bx - ax, by - ay);
      if (r0 < 3 * k["radius"].get<double>() || len == 0) continue;
      cosSum += std::abs((bx - ax) * -my + (by - ay) * mx) / (len * r0);
      ++n;
    }
  }
  ASSERT_GT(n, 200);
  EXPECT_GT(cosSum / n, 0.95);
}

TEST(PaintCli, SeedGivesTheBytesThreadsDoNot) {
  TempDir dir("paint_seed");
  const fs::path photo = writePhoto(dir, "p.png", 160, 100);
  const fs::path design = writeCenterDesign(dir, "d.json", 160, 100, 60, 50);
  const auto run = [&](const std::string& out, const std::string& seed,
                       const std::string& threads) {
    const CliResult r =
        runVfd({"paint", photo.string(), "--design", design.string(), "--style", "expressionist",
                "-o", (dir / out).string(), "--seed", seed, "--threads", threads, "--quiet"});
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return readFile(dir / out);
  };
  const std::string a = run("a.png", "5", "1"), b = run("b.png", "5", "2"),
                    c = run("c.png", "6", "2");
  EXPECT_FALSE(a.empty());
  EXPECT_EQ(a, b);
  EXPECT_NE(a, c);
}

TEST(PaintCli, KeepsDepthAndAlpha) {
  TempDir dir("paint_depth");
  const fs::path photo = writePhoto(dir, "p16.png", 96, 64, 4, BitDepth::U16);
  const CliResult r = runVfd({"paint", photo.string(), "--direction", "gradient", "-o",
                              (dir / "out.png").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const ImageFileSpec spec = readImageSpec(dir / "out.png");
  EXPECT_EQ(spec.depth, BitDepth::U16);
  EXPECT_EQ(spec.channels, 4);
  const Image in = readImage(photo), out = readImage(dir / "out.png");
  for (int y = 0; y < 64; y += 7)
    for (int x = 0; x < 96; x += 5) EXPECT_EQ(out.at(x, y, 3), in.at(x, y, 3));
  // JPEG cannot hold the alpha: refused before painting.
  expectBadInput(runVfd({"paint", photo.string(), "--direction", "gradient", "-o",
                         (dir / "out.jpg").string()}),
                 dir / "out.jpg");
}

TEST(PaintCli, StyleFromPresetFileAndFlags) {
  TempDir dir("paint_style");
  const fs::path photo = writePhoto(dir, "p.png", 120, 80);
  const fs::path design = writeCenterDesign(dir, "d.json", 120, 80, 60, 40);
  writeFile(dir / "preset.json", R"({"style": "colorist", "brushes": [10, 5], "threshold": 30})");
  const CliResult r =
      runVfd({"paint", photo.string(), "--design", design.string(), "--preset-file",
              (dir / "preset.json").string(), "--threshold", "40", "--jitter-hue", "0.2", "-o",
              (dir / "o.png").string(), "--report", (dir / "r.json").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  // Per-layer figures on stderr.
  EXPECT_NE(r.err.find("layer 1 radius 10"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("layer 2 radius 5"), std::string::npos) << r.err;
  const json rep = json::parse(readFile(dir / "r.json"));
  EXPECT_EQ(rep["style"]["threshold"], 40.0);
  EXPECT_EQ(rep["style"]["brushes"], json({10.0, 5.0}));
  EXPECT_EQ(rep["style"]["opacity"], 0.5);  // from the colorist base
  EXPECT_EQ(rep["style"]["jitter"]["hue"], 0.2);
  EXPECT_EQ(rep["layers"].size(), 2u);

  const CliResult b = runVfd({"paint", photo.string(), "--design", design.string(), "--brushes",
                              "6,3,1.5", "--min-length", "2", "-o", (dir / "b.png").string(),
                              "--report", (dir / "rb.json").string(), "--quiet"});
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const json rb = json::parse(readFile(dir / "rb.json"));
  EXPECT_EQ(rb["style"]["brushes"], json({6.0, 3.0, 1.5}));
  EXPECT_EQ(rb["style"]["min_length"], 2);
}

TEST(PaintCli, BadInputGivesExit2AndNoOutput) {
  TempDir dir("paint_bad");
  const fs::path photo = writePhoto(dir, "p.png", 120, 80);
  const fs::path design = writeCenterDesign(dir, "d.json", 120, 80, 60, 40);
  const fs::path out = dir / "out.png";
  const auto paintArgs = [&](const fs::path& ph, const fs::path& d) {
    return std::vector<std::string>{"paint",    ph.string(), "--design",
                                    d.string(), "-o",        out.string()};
  };
  const fs::path bad = testData() / "bad/images";
  for (const char* f : {"corrupt_data.png", "zero_width.png", "zero_byte.png"}) {
    SCOPED_TRACE(f);
    expectBadInput(runVfd(paintArgs(bad / f, design)), out);
  }
  expectBadInput(runVfd(paintArgs(dir / "missing.png", design)), out);
  // A damaged photo and a design that does not fit it: the photo is reported
  // at any thread count (with two, it is decoded beside the design's field).
  const fs::path tall = writeCenterDesign(dir, "tall.json", 10, 300, 5, 5);
  for (const char* threads : {"1", "2"}) {
    SCOPED_TRACE(threads);
    std::vector<std::string> a = paintArgs(bad / "corrupt_data.png", tall);
    a.insert(a.end(), {"--threads", threads});
    const CliResult both = runVfd(a);
    expectBadInput(both, out);
    EXPECT_NE(both.err.find("corrupt_data.png: cannot read the pixel data"), std::string::npos)
        << both.err;
    EXPECT_EQ(both.err.find("tall.json"), std::string::npos) << both.err;
  }

  // A plane of another aspect ratio.
  expectBadInput(runVfd(paintArgs(photo, writeCenterDesign(dir, "wide.json", 300, 80, 60, 40))),
                 out);
  // An image domain naming a photo of another size.
  const fs::path other = writePhoto(dir, "other.png", 100, 80);
  writeFile(dir / "img.json", json({{"version", 1},
                                    {"domain", {{"kind", "image"}, {"path", "other.png"}}},
                                    {"elements", json::array()}})
                                  .dump());
  const CliResult mm = runVfd(paintArgs(photo, dir / "img.json"));
  expectBadInput(mm, out);
  EXPECT_NE(mm.err.find("100x80"), std::string::npos) << mm.err;
  // ... while the same domain over its own photo paints.
  EXPECT_EQ(runVfd(paintArgs(other, dir / "img.json")).exit_code, 0);
  fs::remove(out);

  std::vector<std::string> args = paintArgs(photo, design);
  args.insert(args.end(), {"--style", "cubist"});
  expectBadInput(runVfd(args), out);
  args = paintArgs(photo, design);
  args.insert(args.end(), {"--direction", "sideways"});
  expectBadInput(runVfd(args), out);
  args = paintArgs(photo, design);
  args.insert(args.end(), {"--brushes", "2,4"});
  expectBadInput(runVfd(args), out);
  args = paintArgs(photo, design);
  args.insert(args.end(), {"--reference", "sketchbook"});
  expectBadInput(runVfd(args), out);
  args = paintArgs(photo, design);
  args.insert(args.end(), {"--texture", "-1"});
  expectBadInput(runVfd(args), out);
  args = paintArgs(photo, design);
  args.insert(args.end(), {"--texture", "1", "--light", "135,0"});
  expectBadInput(runVfd(args), out);
  args = paintArgs(photo, design);
  args.insert(args.end(), {"--rules", "blur,smudge"});
  const CliResult br = runVfd(args);
  expectBadInput(br, out);
  EXPECT_NE(br.err.find("smudge"), std::string::npos) << br.err;
  writeFile(dir / "bad_preset.json", R"({"treshold": 3})");
  args = paintArgs(photo, design);
  args.insert(args.end(), {"--preset-file", (dir / "bad_preset.json").string()});
  const CliResult bp = runVfd(args);
  expectBadInput(bp, out);
  EXPECT_NE(bp.err.find("/treshold"), std::string::npos) << bp.err;
  // The field needs a design.
  expectBadInput(runVfd({"paint", photo.string(), "-o", out.string()}), out);
  // Never over an input.
  expectBadInput(
      runVfd({"paint", photo.string(), "--design", design.string(), "-o", photo.string()}), out);
  EXPECT_TRUE(fs::exists(photo));
}

// --reference picks the bundle of rules (the author's by default), --rules a
// mix; the report names both, and the paper's bundle is what the library does
// by default.
TEST(PaintCli, ReferenceAndRulesReachThePainting) {
  TempDir dir("paint_ref");
  const fs::path photo = writePhoto(dir, "p.png", 160, 100);
  const auto run = [&](const std::vector<std::string>& extra, const std::string& name) {
    std::vector<std::string> args{"paint",       photo.string(),
                                  "--direction", "gradient",
                                  "-o",          (dir / (name + ".png")).string(),
                                  "--report",    (dir / (name + ".json")).string(),
                                  "--quiet"};
    args.insert(args.end(), extra.begin(), extra.end());
    const CliResult r = runVfd(args);
    EXPECT_EQ(r.exit_code, 0) << r.err;
    return json::parse(readFile(dir / (name + ".json")));
  };
  const json byDefault = run({}, "default");
  const json author = run({"--reference", "author"}, "author");
  const json paper = run({"--reference", "paper"}, "paper");
  const json mix = run({"--rules", "blur,window"}, "mix");
  const json lit = run({"--texture", "0.8", "--light", "45,30"}, "lit");
  EXPECT_EQ(lit["texture"]["strength"], 0.8);
  EXPECT_EQ(lit["texture"]["light_azimuth"], 45.0);
  EXPECT_EQ(lit["texture"]["light_elevation"], 30.0);
  EXPECT_NE(readFile(dir / "lit.png"), readFile(dir / "author.png"));
  run({"--texture", "0"}, "flat");
  EXPECT_EQ(readFile(dir / "flat.png"), readFile(dir / "author.png"));
  EXPECT_EQ(byDefault["reference"], "author");
  EXPECT_EQ(author["author_rules"],
            "blur,window,start,gradient,tracing,filter,brush,order,color,canvas");
  EXPECT_EQ(paper["reference"], "paper");
  EXPECT_EQ(paper["author_rules"], "");
  EXPECT_EQ(mix["reference"], "custom");
  EXPECT_EQ(mix["author_rules"], "blur,window");
  EXPECT_EQ(readFile(dir / "default.png"), readFile(dir / "author.png"));
  EXPECT_NE(readFile(dir / "author.png"), readFile(dir / "paper.png"));
  // The paper's bytes are the library's default painting.
  painterly::PaintOptions o;
  o.style = painterly::preset("impressionist");
  painterly::StrokeGuide g;
  g.direction = painterly::Direction::Gradient;
  ReadOptions ro;
  ro.encoding = Encoding::SRGB;
  const painterly::Painting p = painterly::paint(readImage(photo, ro), g, o);
  writeImage(dir / "library.png", p.image);
  EXPECT_EQ(readFile(dir / "library.png"), readFile(dir / "paper.png"));
}

}  // namespace
}  // namespace vfd::test
