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
      {"--design", "plane.json", "-o", "o.png"},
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
