// `vfd texsynth` on a mesh end to end: the built binary on a generated sphere
// and a stripe exemplar: the PLY's colours and exemplar coordinates, the
// rendered picture, the same bytes for any --threads, and bad input (exit 2,
// one error line, no output).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <sstream>

#include <nlohmann/json.hpp>

#include "app/cli_runner.hpp"
#include "test_support.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/mesh/io/mesh_io.hpp"
#include "vfd/images/image_io.hpp"
#include "vfd/texsynth/stripe_exemplar.hpp"

namespace vfd::test {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

struct PlyVertex {
  double x = 0, y = 0, z = 0;
  std::uint8_t rgb[3] = {0, 0, 0};
  float u = 0, v = 0;
};

/// Reads the binary PLY vfd texsynth writes (x y z double, red green blue
/// uchar, u v float); checks the header names those properties in order.
std::vector<PlyVertex> readColouredPly(const fs::path& p) {
  const std::string data = readFile(p);
  const size_t end = data.find("end_header\n");
  EXPECT_NE(end, std::string::npos);
  const std::string header = data.substr(0, end);
  EXPECT_NE(header.find("format binary_little_endian 1.0"), std::string::npos);
  EXPECT_NE(header.find("property double z\nproperty uchar red\nproperty uchar green\nproperty "
                        "uchar blue\nproperty float u\nproperty float v\nelement face"),
            std::string::npos)
      << header;
  const size_t at = header.find("element vertex ");
  const int n = std::stoi(header.substr(at + 15));
  std::vector<PlyVertex> out(n);
  const char* b = data.data() + end + 11;
  for (int i = 0; i < n; ++i, b += 35) {
    std::memcpy(&out[i].x, b, 8);
    std::memcpy(&out[i].y, b + 8, 8);
    std::memcpy(&out[i].z, b + 16, 8);
    std::memcpy(out[i].rgb, b + 24, 3);
    std::memcpy(&out[i].u, b + 27, 4);
    std::memcpy(&out[i].v, b + 31, 4);
  }
  return out;
}

struct SphereCase {
  fs::path mesh, design, exemplar;
};

SphereCase writeSphereCase(const TempDir& dir) {
  SphereCase c{dir / "sphere.ply", dir / "d.json", dir / "stripes.png"};
  savePly(c.mesh, makeIcosphere(1.0, 2));
  const json d = {
      {"version", 1},
      {"domain", {{"kind", "mesh"}, {"path", "sphere.ply"}, {"subdivide", 0}}},
      {"elements",
       {{{"type", "source"}, {"at", {0, 0, 1}}}, {{"type", "sink"}, {"at", {0, 0, -1}}}}}};
  writeFile(c.design, d.dump());
  Image s = texsynth::stripeExemplar({64, 64, 8, 0.5});
  Image rgb(64, 64, 3);
  for (int y = 0; y < 64; ++y)
    for (int x = 0; x < 64; ++x)
      for (int k = 0; k < 3; ++k) rgb.at(x, y, k) = s.at(x, y, 0) * (1 - 0.3f * k) + 0.1f * k;
  writeImage(c.exemplar, rgb);
  return c;
}

TEST(TexsynthSurfaceCli, PlyColoursAreTheExemplarAtTheirUv) {
  TempDir dir("texsynth_surface_cli");
  const SphereCase c = writeSphereCase(dir);
  Image map(64, 64, 3);
  for (size_t i = 0; i < map.pixels.size(); ++i)
    map.pixels[i] = static_cast<float>((i * 37) % 256) / 255.f;
  writeImage(dir / "map.png", map);
  const CliResult r = runVfd({"texsynth",
                              "--design",
                              c.design.string(),
                              "--exemplar",
                              c.exemplar.string(),
                              "-o",
                              (dir / "out.ply").string(),
                              "--render",
                              (dir / "out.png").string(),
                              "--size",
                              "200x150",
                              "--view",
                              "30,20",
                              "--levels",
                              "2",
                              "--points",
                              "10000",
                              "--report",
                              (dir / "r.json").string(),
                              "--maps",
                              (dir / "map.png").string(),
                              "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::vector<PlyVertex> vs = readColouredPly(dir / "out.ply");
  // 162 vertices subdivided three times (the coarser level twice).
  ASSERT_EQ(vs.size(), 10242u);
  const Image ex = readImage(c.exemplar);
  int dark = 0, light = 0;
  for (size_t i = 0; i < vs.size(); ++i) {
    const PlyVertex& p = vs[i];
    // The domain's vertices come first and stay put; midpoints lie on its faces.
    const double radius = std::sqrt(p.x * p.x + p.y * p.y + p.z * p.z);
    if (i < 162)
      EXPECT_NEAR(radius, 1.0, 1e-9);
    else
      EXPECT_TRUE(radius > 0.98 && radius < 1.0) << radius;
    const int x = static_cast<int>(std::floor(p.u * ex.width));
    const int y = static_cast<int>(std::floor(p.v * ex.height));
    ASSERT_TRUE(x >= 0 && y >= 0 && x < ex.width && y < ex.height) << p.u << " " << p.v;
    EXPECT_NEAR(p.u * ex.width - x, 0.5, 1e-3);
    for (int k = 0; k < 3; ++k)
      ASSERT_EQ(p.rgb[k], static_cast<int>(std::lround(ex.at(x, y, k) * 255))) << k;
    (p.rgb[0] < 64 ? dark : light) += 1;
  }
  // The carried map: the same mesh and coordinates, the map's colours.
  const std::vector<PlyVertex> ms = readColouredPly(dir / "out_map.ply");
  ASSERT_EQ(ms.size(), vs.size());
  for (size_t i = 0; i < ms.size(); ++i) {
    ASSERT_EQ(ms[i].u, vs[i].u);
    ASSERT_EQ(ms[i].v, vs[i].v);
    const int x = static_cast<int>(std::floor(ms[i].u * 64)),
              y = static_cast<int>(std::floor(ms[i].v * 64));
    for (int k = 0; k < 3; ++k)
      ASSERT_EQ(ms[i].rgb[k], static_cast<int>(std::lround(map.at(x, y, k) * 255)));
  }
  // Both halves of the stripes are used.
  EXPECT_GT(dark, 2000);
  EXPECT_GT(light, 2000);
  const Image pic = readImage(dir / "out.png");
  EXPECT_EQ(pic.width, 200);
  EXPECT_EQ(pic.height, 150);
  const json rep = json::parse(readFile(dir / "r.json"));
  EXPECT_EQ(rep["level_vertices"], json({2562, 10242}));
  EXPECT_GT(rep["mean_neighborhood_error"].get<double>(), 0);
}

TEST(TexsynthSurfaceCli, SameSeedSameBytesForAnyThreads) {
  TempDir dir("texsynth_surface_cli");
  const SphereCase c = writeSphereCase(dir);
  std::vector<std::string> ply, png;
  for (const char* t : {"1", "2", "3"}) {
    const fs::path o = dir / (std::string("o") + t + ".ply");
    const fs::path p = dir / (std::string("o") + t + ".png");
    const CliResult r = runVfd({"texsynth",   c.mesh.string(),
                                "--design",   c.design.string(),
                                "--exemplar", c.exemplar.string(),
                                "-o",         o.string(),
                                "--render",   p.string(),
                                "--size",     "120x120",
                                "--levels",   "2",
                                "--points",   "3000",
                                "--threads",  t,
                                "--seed",     "5",
                                "--quiet"});
    ASSERT_EQ(r.exit_code, 0) << r.err;
    ply.push_back(readFile(o));
    png.push_back(readFile(p));
  }
  EXPECT_EQ(ply[0], ply[1]);
  EXPECT_EQ(ply[0], ply[2]);
  EXPECT_EQ(png[0], png[1]);
  EXPECT_EQ(png[0], png[2]);
}

TEST(TexsynthSurfaceCli, BadMeshExemplarOrDesignExit2WithNoOutput) {
  TempDir dir("texsynth_surface_cli");
  const SphereCase c = writeSphereCase(dir);
  const fs::path out = dir / "out.ply", pic = dir / "out.png";
  const auto run = [&](const fs::path& design, const fs::path& ex,
                       std::vector<std::string> extra = {}) {
    std::vector<std::string> args = {
        "texsynth", "--design",   design.string(), "--exemplar", ex.string(), "-o", out.string(),
        "--render", pic.string(), "--points",      "3000",       "--levels",  "2"};
    args.insert(args.end(), extra.begin(), extra.end());
    return runVfd(args);
  };
  const std::vector<fs::path> outputs = {out, pic};
  // Meshes: corrupt, missing, not a mesh.
  writeFile(dir / "corrupt.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
  expectBadInput(run(c.design, c.exemplar, {(dir / "corrupt.obj").string()}), outputs);
  expectBadInput(run(c.design, c.exemplar, {(dir / "missing.obj").string()}), outputs);
  // Exemplars: corrupt, 2x2, too small for the levels, 64K wide, missing.
  writeFile(dir / "corrupt.png", "\x89PNG\r\n\x1a\n garbage");
  expectBadInput(run(c.design, dir / "corrupt.png"), outputs);
  writeImage(dir / "tiny.png", Image(2, 2, 1));
  expectBadInput(run(c.design, dir / "tiny.png"), outputs);
  writeImage(dir / "small.png", Image(24, 24, 3));
  expectBadInput(run(c.design, dir / "small.png"), outputs);
  writeImage(dir / "wide.png", Image(65536, 12, 1));
  expectBadInput(run(c.design, dir / "wide.png"), outputs);
  expectBadInput(run(c.design, dir / "missing.png"), outputs);
  // Designs: an unknown element, invalid JSON, a missing mesh.
  writeFile(dir / "bad.json",
            "{\"version\": 1, \"domain\": {\"kind\": \"mesh\", \"path\": \"sphere.ply\"}, "
            "\"elements\": [{\"type\": \"nope\"}]}");
  expectBadInput(run(dir / "bad.json", c.exemplar), outputs);
  writeFile(dir / "notjson.json", "{");
  expectBadInput(run(dir / "notjson.json", c.exemplar), outputs);
  writeFile(dir / "nomesh.json",
            "{\"version\": 1, \"domain\": {\"kind\": \"mesh\", \"path\": \"none.ply\"}, "
            "\"elements\": []}");
  expectBadInput(run(dir / "nomesh.json", c.exemplar), outputs);
  // Options and output names.
  expectBadInput(run(c.design, c.exemplar, {"--neighborhood", "4"}), outputs);
  expectBadInput(run(c.design, c.exemplar, {"--view", "0,95"}), outputs);
  expectBadInput(run(c.design, c.exemplar, {"--uv", (dir / "uv.exr").string()}), outputs);
  const CliResult png_out = runVfd({"texsynth", "--design", c.design.string(), "--exemplar",
                                    c.exemplar.string(), "-o", (dir / "out2.png").string()});
  expectBadInput(png_out, {dir / "out2.png"});
  EXPECT_FALSE(fs::exists(dir / "uv.exr"));
}

}  // namespace
}  // namespace vfd::test
