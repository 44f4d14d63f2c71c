// `vfd hatch` end to end: writes the still and the frames, applies the
// design's edits, gives the same bytes for any --threads, and refuses bad
// meshes, designs and flags with exit 2, one error line and no output.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "app/cli_runner.hpp"
#include "test_support.hpp"
#include "vfd/images/image_io.hpp"

namespace vfd::test {
namespace {

using json = nlohmann::json;
namespace fs = std::filesystem;

json bunnyDesign(bool with_edit) {
  const std::string mesh = (sourceDir() / "meshes/bunny_small.obj").string();
  json doc = {{"version", 1},
              {"domain", {{"kind", "mesh"}, {"path", mesh}, {"subdivide", 0}}},
              {"elements", json::parse(R"([{"type": "source", "at": [-1.5, 5, 1.5]},
                                           {"type": "saddle", "at": [2.0, 4.0, 2.0]}])")}};
  if (with_edit) doc["edits"] = json::parse(R"([{"op": "rotate", "angle": 1.0471975511965976}])");
  return doc;
}

TEST(CmdHatch, WritesStillAndFramesDeterministically) {
  const TempDir dir("hatch_cli");
  writeFile(dir / "d.json", bunnyDesign(false).dump());
  const CliResult one = runVfd({"hatch", "--design", "d.json", "-o", "a.png", "--size", "160x120",
                                "--steps", "24", "--threads", "1", "--quiet"},
                               dir.path());
  ASSERT_EQ(one.exit_code, 0) << one.err;
  const CliResult two = runVfd({"hatch", "--design", "d.json", "-o", "b.png", "--size", "160x120",
                                "--steps", "24", "--threads", "2", "--quiet"},
                               dir.path());
  ASSERT_EQ(two.exit_code, 0) << two.err;
  EXPECT_EQ(readFile(dir / "a.png").substr(1, 3), "PNG");
  EXPECT_EQ(readFile(dir / "a.png"), readFile(dir / "b.png"));
  const CliResult seed = runVfd({"hatch", "--design", "d.json", "-o", "c.png", "--size", "160x120",
                                 "--steps", "24", "--seed", "7", "--quiet"},
                                dir.path());
  ASSERT_EQ(seed.exit_code, 0) << seed.err;
  EXPECT_NE(readFile(dir / "a.png"), readFile(dir / "c.png"));
  // The positional mesh replaces the domain's; presets, cross, view.
  const CliResult ink = runVfd({"hatch", (sourceDir() / "meshes/bunny_small.obj").string(),
                                "--design", "d.json", "-o", "i.png", "--size", "100x100",
                                "--preset", "ink", "--cross", "--view", "30,10,2", "--steps", "8"},
                               dir.path());
  ASSERT_EQ(ink.exit_code, 0) << ink.err;
  EXPECT_NE(ink.out.find("ink cross-hatched"), std::string::npos) << ink.out;
  // Frames: N pictures one step apart, all different.
  const CliResult frames = runVfd({"hatch", "--design", "d.json", "--frames", "seq", "--count", "3",
                                   "--size", "80x60", "--steps", "8", "--quiet"},
                                  dir.path());
  ASSERT_EQ(frames.exit_code, 0) << frames.err;
  const std::vector<std::string> expected = {"frame_0000.png", "frame_0001.png", "frame_0002.png"};
  std::vector<std::string> got;
  for (const auto& e : fs::directory_iterator(dir / "seq")) got.push_back(e.path().filename());
  std::sort(got.begin(), got.end());
  EXPECT_EQ(got, expected);
  EXPECT_NE(readFile(dir / "seq/frame_0000.png"), readFile(dir / "seq/frame_0001.png"));
}

// The edits change the field, so they change the hatch.
TEST(CmdHatch, AppliesTheDesignsEdits) {
  const TempDir dir("hatch_edits");
  writeFile(dir / "plain.json", bunnyDesign(false).dump());
  writeFile(dir / "edited.json", bunnyDesign(true).dump());
  for (const char* name : {"plain", "edited"}) {
    const CliResult r =
        runVfd({"hatch", "--design", std::string(name) + ".json", "-o", std::string(name) + ".png",
                "--size", "120x120", "--steps", "16", "--quiet"},
               dir.path());
    ASSERT_EQ(r.exit_code, 0) << r.err;
  }
  EXPECT_NE(readFile(dir / "plain.png"), readFile(dir / "edited.png"));
}

// A plane design is hatched flat: by default in the plane's aspect, 1024
// pixels on its longer side; with --size the plane fits in, centred.
TEST(CmdHatch, APlaneIsHatchedFlatInItsAspect) {
  const TempDir dir("hatch_plane");
  writeFile(dir / "p.json", R"({"version": 1, "domain": {"kind": "plane", "size": [600, 400],
      "resolution": 48}, "elements": [{"type": "source", "at": [200, 200]},
      {"type": "regular", "at": [450, 100], "vector": [0, 1]}]})");
  const CliResult r =
      runVfd({"hatch", "--design", "p.json", "-o", "a.png", "--steps", "8"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_NE(r.out.find("p.json: plane"), std::string::npos) << r.out;
  const Image a = readImage(dir / "a.png");
  EXPECT_EQ(a.width, 1024);
  EXPECT_EQ(a.height, 683);
  const CliResult sized = runVfd(
      {"hatch", "--design", "p.json", "-o", "b.png", "--size", "90x90", "--steps", "8", "--quiet"},
      dir.path());
  ASSERT_EQ(sized.exit_code, 0) << sized.err;
  const Image b = readImage(dir / "b.png");
  EXPECT_EQ(b.width, 90);
  EXPECT_EQ(b.height, 90);
  // 90 x 60 of plane, centred: rows 0-14 and 75-89 are all the paper's one
  // colour, the rows between are hatched.
  int differ_outside = 0, differ_inside = 0;
  for (int y = 0; y < 90; ++y)
    for (int x = 0; x < 90; ++x) {
      const bool paper = b.at(x, y, 0) == b.at(0, 0, 0) && b.at(x, y, 1) == b.at(0, 0, 1);
      if (y < 15 || y >= 75)
        differ_outside += !paper;
      else
        differ_inside += !paper;
    }
  EXPECT_EQ(differ_outside, 0);
  EXPECT_GT(differ_inside, 90 * 60 / 4);
  // A photo domain takes the photo's aspect (its size is the photo's).
  writeImage(dir / "photo.png", Image(80, 40, 3));
  writeFile(dir / "photo.json", R"({"version": 1, "domain": {"kind": "image", "path": "photo.png",
      "resolution": 16}, "elements": [{"type": "source", "at": [30, 20]}]})");
  const CliResult photo = runVfd(
      {"hatch", "--design", "photo.json", "-o", "c.png", "--steps", "4", "--quiet"}, dir.path());
  ASSERT_EQ(photo.exit_code, 0) << photo.err;
  const Image c = readImage(dir / "c.png");
  EXPECT_EQ(c.width, 1024);
  EXPECT_EQ(c.height, 512);
}

TEST(CmdHatch, BadInputExit2OneErrorLineNoOutput) {
  const TempDir dir("hatch_bad");
  writeFile(dir / "d.json", bunnyDesign(false).dump());
  writeFile(dir / "broken.obj", "v 0 0 0\nv 1 0 0\nf 1 2 7\n");
  json bad_mesh = bunnyDesign(false);
  bad_mesh["domain"]["path"] = (dir / "broken.obj").string();
  writeFile(dir / "bad_mesh.json", bad_mesh.dump());
  writeFile(dir / "plane.json",
            R"({"version": 1, "domain": {"kind": "plane", "size": [64, 64]}, "elements": []})");
  writeFile(dir / "garbage.json", "{ not json");
  const std::vector<std::vector<std::string>> cases = {
      {"--design", "d.json", "-o", "o.png", "--size", "0x5"},
      {"--design", "d.json", "-o", "o.png", "--size", "12"},
      {"--design", "d.json", "-o", "o.png", "--steps", "-1"},
      {"--design", "d.json", "-o", "o.png", "--preset", "crayon"},
      {"--design", "d.json", "-o", "o.png", "--view", "0,95"},
      {"--design", "d.json", "-o", "o.jpg"},
      {"--design", "d.json"},
      {"--design", "d.json", "--frames", "seq"},
      {"--design", "bad_mesh.json", "-o", "o.png"},
      {"--design", "plane.json", "-o", "o.png", "--view", "0,10"},
      {"broken.obj", "--design", "plane.json", "-o", "o.png"},
      {"--design", "garbage.json", "-o", "o.png"},
      {"--design", "missing.json", "-o", "o.png"},
      {"broken.obj", "--design", "d.json", "-o", "o.png"},
      {"--design", "d.json", "-o", "d.json"},
  };
  for (const auto& args : cases) {
    std::vector<std::string> full = {"hatch"};
    full.insert(full.end(), args.begin(), args.end());
    const CliResult r = runVfd(full, dir.path());
    std::string joined;
    for (const auto& a : args) joined += a + " ";
    EXPECT_EQ(r.exit_code, 2) << joined << r.err;
    ASSERT_EQ(r.errLines().size(), 1u) << joined << r.err;
    EXPECT_EQ(r.errLines()[0].rfind("error: ", 0), 0u) << joined << r.err;
    EXPECT_FALSE(fs::exists(dir / "o.png")) << joined;
    EXPECT_FALSE(fs::exists(dir / "seq")) << joined;
  }
  EXPECT_EQ(readFile(dir / "d.json"), bunnyDesign(false).dump());
  const std::vector<std::string> files = dir.entries();
  EXPECT_EQ(files.size(), 5u);  // the five inputs, nothing else
}

}  // namespace
}  // namespace vfd::test
