// `vfd texsynth` end to end (planar mode): the built binary on generated
// exemplars and designs: orientation, bit depth and channels kept, --uv and
// --maps, determinism over --threads, and bad input (exit 2, one error line,
// no output).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>

#include <nlohmann/json.hpp>

#include "app/cli_runner.hpp"
#include "test_support.hpp"
#include "texsynth_test_util.hpp"
#include "vfd/images/image_io.hpp"
#include "vfd/texsynth/stripe_exemplar.hpp"

namespace vfd::test {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

fs::path writeDesign(const TempDir& dir, const std::string& name, const json& elements, int w = 128,
                     int h = 128) {
  const json d = {{"version", 1},
                  {"domain", {{"kind", "plane"}, {"size", {w, h}}, {"resolution", 64}}},
                  {"elements", elements}};
  writeFile(dir / name, d.dump());
  return dir / name;
}

fs::path writeStripes(const TempDir& dir, const std::string& name, BitDepth depth = BitDepth::U8,
                      int channels = 1) {
  const Image s = texsynth::stripeExemplar({64, 64, 16, 0.5});
  Image img(64, 64, channels);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      for (int k = 0; k < channels; ++k)
        img.at(x, y, k) = k == 3 ? 0.25f + 0.5f * (x % 2) : s.at(x, y, 0) * (1 - 0.2f * k);
  WriteOptions o;
  o.depth = depth;
  writeImage(dir / name, img, o);
  return dir / name;
}

TEST(TexsynthCli, UniformDesignTurnsTheStripes) {
  TempDir dir("texsynth_cli");
  const fs::path ex = writeStripes(dir, "s.png");
  // A regular element at 60 degrees (y down): the field is uniform.
  const double a = 60 * std::numbers::pi / 180;
  const fs::path d = writeDesign(
      dir, "d.json",
      {{{"type", "regular"}, {"at", {64, 64}}, {"vector", {std::cos(a), std::sin(a)}}}});
  const CliResult r =
      runVfd({"texsynth", "--design", d.string(), "--exemplar", ex.string(), "-o",
              (dir / "out.png").string(), "--report", (dir / "r.json").string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const Image out = readImage(dir / "out.png");
  ASSERT_EQ(out.width, 128);
  ASSERT_EQ(out.height, 128);
  EXPECT_EQ(out.channels, 1);
  const double got =
      stripeAngle(out, [](int x, int y) { return x > 8 && y > 8 && x < 120 && y < 120; });
  EXPECT_LT(orientationErrorDegrees(got, a), 5.0);
  const json rep = json::parse(readFile(dir / "r.json"));
  EXPECT_EQ(rep["size"], json({128, 128}));
  EXPECT_EQ(rep["search"], "k-coherence");
  EXPECT_GT(rep["mean_neighborhood_error"].get<double>(), 0);
}

TEST(TexsynthCli, SizeBitDepthChannelsUvAndMaps) {
  TempDir dir("texsynth_cli");
  const fs::path ex = writeStripes(dir, "s16.png", BitDepth::U16, 4);
  const fs::path map = writeStripes(dir, "normal.png", BitDepth::U8, 3);
  const fs::path d = writeDesign(dir, "d.json", {{{"type", "ccw_center"}, {"at", {64, 64}}}});
  const CliResult r = runVfd({"texsynth", "--design", d.string(), "--exemplar", ex.string(), "-o",
                              (dir / "out.png").string(), "--size", "90x70", "--uv",
                              (dir / "uv.exr").string(), "--maps", map.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(readImageSpec(dir / "out.png").depth, BitDepth::U16);
  const Image out = readImage(dir / "out.png");
  ASSERT_EQ(out.width, 90);
  ASSERT_EQ(out.height, 70);
  ASSERT_EQ(out.channels, 4);
  const Image exemplar = readImage(ex);
  const Image normal = readImage(map);
  const Image carried = readImage(dir / "out_normal.png");
  ASSERT_EQ(carried.channels, 3);
  const Image uv = readImage(dir / "uv.exr");
  ASSERT_EQ(uv.width, 90);
  for (int y = 0; y < 70; ++y)
    for (int x = 0; x < 90; ++x) {
      // The stored coordinate is an exemplar pixel centre: look it up.
      const int ux = static_cast<int>(std::floor(uv.at(x, y, 0) * 64));
      const int vy = static_cast<int>(std::floor(uv.at(x, y, 1) * 64));
      ASSERT_NEAR(uv.at(x, y, 0) * 64, ux + 0.5, 1e-3);
      for (int k = 0; k < 4; ++k)
        ASSERT_EQ(out.at(x, y, k), exemplar.at(ux, vy, k)) << x << "," << y;
      for (int k = 0; k < 3; ++k) ASSERT_EQ(carried.at(x, y, k), normal.at(ux, vy, k));
    }
}

TEST(TexsynthCli, SameSeedSameBytesForAnyThreads) {
  TempDir dir("texsynth_cli");
  const fs::path ex = writeStripes(dir, "s.png", BitDepth::U8, 3);
  const fs::path d = writeDesign(dir, "d.json", {{{"type", "saddle"}, {"at", {64, 64}}}});
  std::vector<std::string> bytes;
  for (const char* t : {"1", "2", "4"}) {
    const fs::path o = dir / (std::string("o") + t + ".png");
    const CliResult r = runVfd({"texsynth", "--design", d.string(), "--exemplar", ex.string(), "-o",
                                o.string(), "--threads", t, "--seed", "9", "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    bytes.push_back(readFile(o));
  }
  EXPECT_EQ(bytes[0], bytes[1]);
  EXPECT_EQ(bytes[0], bytes[2]);
}

TEST(TexsynthCli, ScaleLetsTheElementsSetTheStripePeriod) {
  // Two horizontal regular elements of lengths 1 and 2 (decay 1e-3: each
  // dominates its half): --scale gives texture scales 1/sqrt(2) and sqrt(2)
  // there, so the exemplar's period 16 becomes 11.3 and 22.6; without it both
  // halves keep 16.
  TempDir dir("texsynth_cli");
  const fs::path ex = writeStripes(dir, "s.png");
  json d = {{"version", 1},
            {"domain", {{"kind", "plane"}, {"size", {256, 192}}, {"resolution", 64}}},
            {"decay", 1e-3},
            {"elements",
             {{{"type", "regular"}, {"at", {64, 96}}, {"vector", {1, 0}}},
              {{"type", "regular"}, {"at", {192, 96}}, {"vector", {2, 0}}}}}};
  writeFile(dir / "d.json", d.dump());
  std::vector<Image> out;
  std::vector<std::string> bytes;
  for (const char* t : {"2", "1", "0"}) {
    const bool scaled = t[0] != '0';
    const fs::path o = dir / (std::string("o") + t + ".png");
    std::vector<std::string> args = {"texsynth",
                                     "--design",
                                     (dir / "d.json").string(),
                                     "--exemplar",
                                     ex.string(),
                                     "-o",
                                     o.string(),
                                     "--seed",
                                     "3",
                                     "--threads",
                                     scaled ? t : "2",
                                     "--report",
                                     (dir / "r.json").string(),
                                     "--quiet"};
    if (scaled) args.push_back("--scale");
    const CliResult r = runVfd(args);
    ASSERT_EQ(r.exit_code, 0) << r.err;
    out.push_back(readImage(o));
    bytes.push_back(readFile(o));
    const json rep = json::parse(readFile(dir / "r.json"));
    if (scaled) {
      EXPECT_NEAR(rep["texture_scale"][0].get<double>(), 1 / std::sqrt(2.0), 1e-3);
      EXPECT_NEAR(rep["texture_scale"][1].get<double>(), std::sqrt(2.0), 1e-3);
    } else {
      EXPECT_TRUE(rep["texture_scale"].is_null());
    }
  }
  EXPECT_EQ(bytes[0], bytes[1]);  // --threads 2 and 1
  const double left = stripePeriod(out[0], 8, 100, 4, 188);
  const double right = stripePeriod(out[0], 156, 248, 4, 188);
  const double l0 = stripePeriod(out[2], 8, 100, 4, 188);
  const double r0 = stripePeriod(out[2], 156, 248, 4, 188);
  std::printf("cli periods: --scale %.2f / %.2f (11.3, 22.6), off %.2f / %.2f (16, 16)\n", left,
              right, l0, r0);
  EXPECT_NEAR(right / left, 2.0, 0.2);
  EXPECT_NEAR(left, 16 / std::sqrt(2.0), 1.2);
  EXPECT_NEAR(l0, 16.0, 1.6);
  EXPECT_NEAR(r0, 16.0, 1.6);
  EXPECT_NEAR(r0 / l0, 1.0, 0.1);
}

TEST(TexsynthCli, BadExemplarsAndDesignsExit2WithNoOutput) {
  TempDir dir("texsynth_cli");
  const fs::path good = writeStripes(dir, "s.png");
  const fs::path d = writeDesign(dir, "d.json", {{{"type", "ccw_center"}, {"at", {64, 64}}}});
  const fs::path out = dir / "out.png";
  const auto run = [&](const fs::path& design, const fs::path& ex,
                       std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {"texsynth",   "--design",  design.string(),
                                     "--exemplar", ex.string(), "-o",
                                     out.string(), "--uv",      (dir / "uv.exr").string()};
    args.insert(args.end(), extra.begin(), extra.end());
    return runVfd(args);
  };
  writeFile(dir / "corrupt.png", "\x89PNG\r\n\x1a\n garbage");
  expectBadInput(run(d, dir / "corrupt.png"), out);
  writeImage(dir / "tiny.png", Image(2, 2, 1));
  expectBadInput(run(d, dir / "tiny.png"), out);
  writeImage(dir / "wide.png", Image(65536, 12, 1));
  expectBadInput(run(d, dir / "wide.png"), out);
  writeFile(dir / "empty.png", "");
  expectBadInput(run(d, dir / "empty.png"), out);
  expectBadInput(run(d, dir / "missing.png"), out);
  writeFile(
      dir / "bad.json",
      "{\"version\": 1, \"domain\": {\"kind\": \"plane\"}, \"elements\": [{\"type\": \"nope\"}]}");
  expectBadInput(run(dir / "bad.json", good), out);
  writeFile(dir / "notjson.json", "{");
  expectBadInput(run(dir / "notjson.json", good), out);
  expectBadInput(run(d, good, {"--size", "0x5"}), out);
  expectBadInput(run(d, good, {"--neighborhood", "4"}), out);
  EXPECT_FALSE(fs::exists(dir / "uv.exr"));
}

}  // namespace
}  // namespace vfd::test
