// The CLI's shared pieces, in process: progress bar, error prefixes, output checks.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <numbers>
#include <string>

#include "cli_common.hpp"
#include "cli_runner.hpp"

namespace vfd::cli {
namespace {

std::string contents(std::FILE* f) {
  std::fflush(f);
  std::rewind(f);
  std::string s;
  for (int c; (c = std::fgetc(f)) != EOF;) s += static_cast<char>(c);
  return s;
}

// --view: degrees, and the distance in bounding-box diagonals; the camera is
// then that many diagonals from the mesh's centre.
TEST(ParseView, DegreesAndDiagonals) {
  const CameraOptions c = parseView("90,-30,2.5");
  EXPECT_NEAR(c.azimuth, std::numbers::pi / 2, 1e-12);
  EXPECT_NEAR(c.elevation, -std::numbers::pi / 6, 1e-12);
  EXPECT_EQ(c.distance, 0.0);
  EXPECT_EQ(c.distance_diagonals, 2.5);
  const Mesh box({{0, 0, 0}, {3, 0, 0}, {0, 4, 0}, {0, 0, 12}}, {{0, 1, 2}, {0, 2, 3}});
  const Camera cam = makeCamera(box, 10, 10, c);
  EXPECT_NEAR((cam.eye - Vec3(1.5, 2, 6)).norm(), 2.5 * 13.0, 1e-9);
  EXPECT_EQ(parseView("10,20").distance_diagonals, 0.0);
  for (const char* bad : {"10", "10,90", "1,2,3,4", "a,b", "1,2,-1", "nan,1"})
    EXPECT_THROW(parseView(bad), InvalidInputError) << bad;
}

TEST(ProgressBar, DrawsFractionAndStageAndErasesItself) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressBar bar(f, true, std::chrono::milliseconds(0));
    const ProgressFn fn = bar.callback();
    fn(0.5, "separatrices");
    const std::string drawn = contents(f);
    EXPECT_NE(drawn.find(" 50% separatrices"), std::string::npos) << drawn;
    EXPECT_NE(drawn.find("[###############..............."), std::string::npos) << drawn;
    EXPECT_EQ(drawn.find('\n'), std::string::npos);  // one line, redrawn in place
    fn(1.0, "done");
    EXPECT_NE(contents(f).find("100% done"), std::string::npos);
  }
  EXPECT_EQ(contents(f).substr(contents(f).size() - 4), "\r\x1b[K");  // erased at the end
  std::fclose(f);
}

TEST(ProgressBar, SilentWhenDisabledOrForShortWork) {
  std::FILE* f = std::tmpfile();
  ASSERT_NE(f, nullptr);
  {
    ProgressBar off(f, false, std::chrono::milliseconds(0));
    off.callback()(0.5, "work");
    ProgressBar short_work(f, true, std::chrono::seconds(60));
    short_work.callback()(0.5, "work");
    short_work.callback()(1.0, "work");
  }
  EXPECT_TRUE(contents(f).empty());
  std::fclose(f);
}

TEST(CliCommon, ErrorMessagesNameTheFileOnce) {
  EXPECT_EQ(inFile("d.json", "elements[0].at: bad"), "d.json: elements[0].at: bad");
  EXPECT_EQ(inFile("d.json", "d.json: elements[0].at: bad"), "d.json: elements[0].at: bad");
  EXPECT_EQ(inFile("d.json", "m.ply: truncated", {"m.ply"}), "m.ply: truncated");
  EXPECT_EQ(inFile("d.json", "two\nlines"), "d.json: two lines");
}

TEST(CliCommon, WithFileKeepsTheExceptionType) {
  EXPECT_THROW(withFile("d.json", {}, [] { throw InvalidInputError("x"); }), InvalidInputError);
  EXPECT_THROW(withFile("d.json", {}, [] { throw IoError("x"); }), IoError);
  EXPECT_THROW(withFile("d.json", {}, [] { throw SolverError("x"); }), SolverError);
  try {
    withFile("d.json", {}, [] { throw EditError("edits[1]: no path"); });
  } catch (const EditError& e) {
    EXPECT_STREQ(e.what(), "d.json: edits[1]: no path");
  }
}

TEST(CliCommon, ExitCodes) {
  EXPECT_EQ(exitCodeOf(InvalidInputError("x")), kExitBadInput);
  EXPECT_EQ(exitCodeOf(IoError("x")), kExitBadInput);
  EXPECT_EQ(exitCodeOf(SolverError("x")), kExitFailure);
  EXPECT_EQ(exitCodeOf(EditError("x")), kExitFailure);
  EXPECT_EQ(exitCodeOf(std::runtime_error("x")), kExitFailure);
}

TEST(CliCommon, OutputChecks) {
  const test::TempDir dir("outputs");
  const fs::path in = dir / "in.json";
  test::writeFile(in, "{}");
  EXPECT_NO_THROW(checkOutputs({dir / "a.json", {}, dir / "b.png"}, {in}));
  EXPECT_THROW(checkOutputs({dir / "a.json", dir / "a.json"}, {in}), InvalidInputError);
  EXPECT_THROW(checkOutputs({in}, {in}), InvalidInputError);
  fs::create_directories(dir / "x");
  EXPECT_THROW(checkOutputs({dir / "x/../in.json"}, {in}), InvalidInputError);
  EXPECT_THROW(checkOutputs({dir / "missing/a.json"}, {in}), IoError);
  EXPECT_THROW(checkOutputs({dir.path()}, {in}), IoError);  // a folder
  // Nothing was created by the checks.
  EXPECT_EQ(dir.entries(), (std::vector<std::string>{"in.json", "x"}));
}

}  // namespace
}  // namespace vfd::cli
