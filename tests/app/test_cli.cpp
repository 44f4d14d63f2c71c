// CLI tests: run the built `vfd` binary and check exit codes, the single
// `error:` line, outputs and the refusal to overwrite inputs.
#include <gtest/gtest.h>

#include <cctype>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "test_support.hpp"

namespace vfd::test {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

fs::path goodDesigns() {
  return sourceDir() / "tests/app/designs";
}
fs::path badDesigns() {
  return testData() / "bad/designs";
}

/// Exactly one stderr line, "error: <file>: <expected...>".
void expectOneErrorLine(const CliResult& r, const std::string& file, const std::string& expected) {
  const auto lines = r.errLines();
  ASSERT_EQ(lines.size(), 1u) << "stderr:\n" << r.err;
  EXPECT_EQ(lines[0].rfind("error: " + file + ": ", 0), 0u) << lines[0];
  EXPECT_NE(lines[0].find(expected), std::string::npos)
      << "line: " << lines[0] << "\nexpected to contain: " << expected;
}

TEST(Cli, VersionAndHelp) {
  const CliResult v = runVfd({"--version"});
  EXPECT_EQ(v.exit_code, 0);
  EXPECT_EQ(v.out.rfind("vfd ", 0), 0u) << v.out;
  EXPECT_TRUE(v.err.empty());
  const CliResult h = runVfd({"--help"});
  EXPECT_EQ(h.exit_code, 0);
  EXPECT_NE(h.out.find("design"), std::string::npos);
  EXPECT_NE(h.out.find("demo"), std::string::npos);
  EXPECT_TRUE(h.err.empty());
}

TEST(Cli, EverySubcommandHasHelp) {
  const CliResult h = runVfd({"--help"});
  // Subcommand names are listed after "Subcommands:", one per line.
  const auto pos = h.out.find("Subcommands:");
  ASSERT_NE(pos, std::string::npos) << h.out;
  std::istringstream in(h.out.substr(pos));
  std::string line;
  std::getline(in, line);
  int count = 0;
  while (std::getline(in, line)) {
    std::istringstream words(line);
    std::string name;
    if (!(words >> name)) continue;
    SCOPED_TRACE(name);
    std::string summary;
    std::getline(words >> std::ws, summary);
    const CliResult sub = runVfd({name, "--help"});
    EXPECT_EQ(sub.exit_code, 0);
    // `vfd --help` lists the summary app/CMakeLists.txt gives (vfd_command);
    // the command's own help, from its module, starts with the one its
    // registerCommand gives: they must be the same.
    EXPECT_EQ(sub.out.rfind(summary + "\n", 0), 0u) << "summary: " << summary << "\n" << sub.out;
    EXPECT_NE(sub.out.find("Usage: vfd " + name), std::string::npos) << sub.out;
    EXPECT_NE(sub.out.find("--quiet"), std::string::npos);
    EXPECT_NE(sub.out.find("--seed"), std::string::npos);
    EXPECT_NE(sub.out.find("--threads"), std::string::npos);
    EXPECT_TRUE(sub.err.empty());
    ++count;
  }
  EXPECT_GE(count, 2);
}

TEST(Cli, BadUsageExitsTwoWithOneErrorLine) {
  const std::vector<std::vector<std::string>> cases = {
      {},
      {"frobnicate"},
      {"design"},
      {"design", "a.json", "--no-such-flag"},
      {"design", "a.json", "--threads", "-3"},
      {"design", "a.json", "--seed", "many"},
  };
  for (const auto& args : cases) {
    std::string joined;
    for (const auto& a : args) joined += a + " ";
    SCOPED_TRACE(joined);
    const CliResult r = runVfd(args);
    EXPECT_EQ(r.exit_code, 2);
    const auto lines = r.errLines();
    ASSERT_EQ(lines.size(), 1u) << r.err;
    EXPECT_EQ(lines[0].rfind("error: vfd", 0), 0u) << lines[0];
    EXPECT_TRUE(r.out.empty()) << r.out;
  }
}

TEST(Cli, MissingDesignFile) {
  const TempDir dir("missing");
  const CliResult r = runVfd({"design", "nothere.json", "--report", "r.json"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  expectOneErrorLine(r, "nothere.json", "no such file");
  EXPECT_TRUE(dir.entries().empty());
}

struct BadDesign {
  std::string file;
  std::string expected;  // what the error line contains after "error: <file>: "
};

/// tests/data/bad/designs/expected.tsv: file<TAB>expected[<TAB>run].
std::vector<BadDesign> badDesignManifest() {
  std::vector<BadDesign> cases;
  std::ifstream manifest(badDesigns() / "expected.tsv");
  for (std::string line; std::getline(manifest, line);) {
    if (line.empty() || line[0] == '#') continue;
    const auto tab = line.find('\t');
    if (tab == std::string::npos) continue;
    const auto tab2 = line.find('\t', tab + 1);
    cases.push_back(
        {line.substr(0, tab),
         line.substr(tab + 1, tab2 == std::string::npos ? std::string::npos : tab2 - tab - 1)});
  }
  return cases;
}

TEST(Cli, TheBadDesignManifestListsEveryFile) {
  const auto cases = badDesignManifest();
  std::set<std::string> listed;
  for (const auto& c : cases) listed.insert(c.file);
  EXPECT_EQ(listed.size(), cases.size()) << "a file is listed twice";
  std::set<std::string> present;
  for (const auto& entry : fs::directory_iterator(badDesigns()))
    if (entry.path().extension() == ".json") present.insert(entry.path().filename().string());
  EXPECT_EQ(listed, present);
  EXPECT_GE(present.size(), 25u);
}

class BadDesignCorpus : public testing::TestWithParam<BadDesign> {};

TEST_P(BadDesignCorpus, ExitsTwoWithOneErrorLineAndWritesNothing) {
  const BadDesign& c = GetParam();
  // Run in the corpus folder (documents may point to broken meshes next to it),
  // outputs into an empty folder.
  const TempDir out("bad");
  const CliResult r = runVfd({"design", c.file, "--report", (out / "report.json").string(),
                              "--field", (out / "field.ply").string()},
                             badDesigns());
  EXPECT_EQ(r.exit_code, 2) << r.err;
  const auto lines = r.errLines();
  ASSERT_EQ(lines.size(), 1u) << r.err;
  const std::string expected =
      c.expected.rfind("../", 0) == 0 ? c.expected : c.file + ": " + c.expected;
  EXPECT_EQ(lines[0].rfind("error: " + expected, 0), 0u)
      << "line: " << lines[0] << "\nexpected start: error: " << expected;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_TRUE(out.entries().empty()) << "an output was written";
}

INSTANTIATE_TEST_SUITE_P(Files, BadDesignCorpus, testing::ValuesIn(badDesignManifest()),
                         [](const testing::TestParamInfo<BadDesign>& param) {
                           std::string name =
                               param.param.file.substr(0, param.param.file.size() - 5);
                           for (char& ch : name)
                             if (!std::isalnum(static_cast<unsigned char>(ch))) ch = '_';
                           return name;
                         });

TEST(Cli, DesignWritesItsReport) {
  const TempDir dir("design");
  const CliResult r = runVfd({"design", (goodDesigns() / "plane_elements.json").string(),
                              "--report", (dir / "r.json").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;  // stderr is not a terminal: no progress bar
  EXPECT_NE(r.out.find("plane 400 x 300"), std::string::npos) << r.out;
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"r.json"});  // no temporary files left
  const json report = json::parse(readFile(dir / "r.json"));
  // 64 x 48 cells on a 400 x 300 plane.
  EXPECT_EQ(report["domain"]["vertices"], 65 * 49);
  EXPECT_EQ(report["domain"]["faces"], 2 * 64 * 48);
  EXPECT_EQ(report["domain"]["euler_characteristic"], 1);
  EXPECT_EQ(report["domain"]["boundary_loops"], 1);
  EXPECT_EQ(report["coordinates"], "document");
  // The field's singularities, in document coordinates (y down), each near
  // the element that makes it; the saddle's separatrices are traced.
  const json design = json::parse(readFile(goodDesigns() / "plane_elements.json"));
  ASSERT_EQ(report["singularities"].size(), 3u);
  EXPECT_EQ(report["index_sum"], 1);
  for (int i = 0; i < 3; ++i) {
    const json& element = design["elements"][i];
    bool found = false;
    for (const json& s : report["singularities"]) {
      if (s["type"] != element["type"]) continue;
      found = true;
      EXPECT_NEAR(s["position"][0].get<double>(), element["at"][0].get<double>(), 25.0) << s;
      EXPECT_NEAR(s["position"][1].get<double>(), element["at"][1].get<double>(), 25.0) << s;
      EXPECT_EQ(s["position"][2], 0.0);
    }
    EXPECT_TRUE(found) << "no " << element["type"] << " in the report";
  }
  EXPECT_EQ(report["separatrices"].size(), 4u);
}

TEST(Cli, FieldExrIsWritten) {
  const TempDir dir("exr");
  const CliResult r = runVfd({"design", (goodDesigns() / "plane_elements.json").string(), "--quiet",
                              "--field", (dir / "f.exr").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"f.exr"});
  EXPECT_EQ(readFile(dir / "f.exr").substr(0, 4), std::string("\x76\x2f\x31\x01"));  // EXR magic
}

TEST(Cli, PictureIsDrawnAtTheDomainSize) {
  const TempDir dir("picture");
  const CliResult r = runVfd({"design", (goodDesigns() / "plane_elements.json").string(), "--quiet",
                              "--picture", (dir / "p.png").string(), "--coloring", "curl"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const std::string png = readFile(dir / "p.png");
  ASSERT_GT(png.size(), 24u);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  // IHDR width and height (big endian) at bytes 16..23: the 400 x 300 plane.
  auto be32 = [&](size_t at) {
    return (static_cast<unsigned char>(png[at]) << 24) |
           (static_cast<unsigned char>(png[at + 1]) << 16) |
           (static_cast<unsigned char>(png[at + 2]) << 8) | static_cast<unsigned char>(png[at + 3]);
  };
  EXPECT_EQ(be32(16), 400);
  EXPECT_EQ(be32(20), 300);
  const CliResult bad = runVfd({"design", (goodDesigns() / "plane_elements.json").string(),
                                "--picture", (dir / "q.png").string(), "--coloring", "rainbow"});
  EXPECT_EQ(bad.exit_code, 2);
  EXPECT_EQ(bad.errLines().size(), 1u) << bad.err;
  EXPECT_FALSE(fs::exists(dir / "q.png"));
}

TEST(Cli, MeshDomainWithoutElementsDescribesTheMesh) {
  // A closed tetrahedron (chi = 2) written as OFF next to the document.
  const TempDir dir("mesh");
  writeFile(dir / "tet.off",
            "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n"
            "3 0 2 1\n3 0 1 3\n3 0 3 2\n3 1 2 3\n");
  writeFile(dir / "d.json",
            R"({"version": 1, "domain": {"kind": "mesh", "path": "tet.off", "subdivide": 1}})");
  const CliResult r =
      runVfd({"design", "d.json", "--report", "r.json", "--field", "f.ply"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const json report = json::parse(readFile(dir / "r.json"));
  EXPECT_EQ(report["coordinates"], "world");
  EXPECT_EQ(report["domain"]["faces"], 16);  // one level of 4-fold subdivision
  EXPECT_EQ(report["domain"]["vertices"], 10);
  EXPECT_EQ(report["domain"]["euler_characteristic"], 2);
  EXPECT_EQ(report["domain"]["boundary_loops"], 0);
  EXPECT_TRUE(report["singularities"].empty());
  const std::string ply = readFile(dir / "f.ply");
  EXPECT_EQ(ply.rfind("ply\n", 0), 0u);
  EXPECT_NE(ply.find("property double vx"), std::string::npos);
  // The written mesh is itself a valid domain.
  writeFile(dir / "d2.json",
            R"({"version": 1, "domain": {"kind": "mesh", "path": "f.ply", "subdivide": 0}})");
  const CliResult again = runVfd({"design", "d2.json"}, dir.path());
  ASSERT_EQ(again.exit_code, 0) << again.err;
  EXPECT_NE(again.out.find("16 faces"), std::string::npos) << again.out;
}

TEST(Cli, MeshPictureFollowsTheView) {
  // An octahedron with a source on one vertex: pictures from two views differ,
  // a bad view is bad input and writes nothing.
  const TempDir dir("meshview");
  writeFile(dir / "oct.off",
            "OFF\n6 8 0\n1 0 0\n-1 0 0\n0 1 0\n0 -1 0\n0 0 1\n0 0 -1\n"
            "3 0 2 4\n3 2 1 4\n3 1 3 4\n3 3 0 4\n"
            "3 2 0 5\n3 1 2 5\n3 3 1 5\n3 0 3 5\n");
  writeFile(dir / "d.json",
            R"({"version": 1, "domain": {"kind": "mesh", "path": "oct.off", "subdivide": 1},
    "elements": [{"type": "source", "at": [0.5, 0.5, 0.0]}]})");
  const CliResult a = runVfd({"design", "d.json", "--quiet", "--picture", "a.png"}, dir.path());
  ASSERT_EQ(a.exit_code, 0) << a.err;
  const CliResult b = runVfd(
      {"design", "d.json", "--quiet", "--picture", "b.png", "--view", "120,-30"}, dir.path());
  ASSERT_EQ(b.exit_code, 0) << b.err;
  const std::string pa = readFile(dir / "a.png"), pb = readFile(dir / "b.png");
  EXPECT_EQ(pa.substr(1, 3), "PNG");
  EXPECT_EQ(pb.substr(1, 3), "PNG");
  EXPECT_NE(pa, pb);
  for (const char* view : {"120", "10,95", "a,b", "10,10,-1"}) {
    const CliResult bad =
        runVfd({"design", "d.json", "--picture", "c.png", "--view", view}, dir.path());
    EXPECT_EQ(bad.exit_code, 2) << view;
    ASSERT_EQ(bad.errLines().size(), 1u) << bad.err;
    EXPECT_NE(bad.errLines()[0].find("--view"), std::string::npos) << bad.err;
    EXPECT_FALSE(fs::exists(dir / "c.png"));
  }
}

TEST(Cli, FieldFileKindsAreCheckedBeforeWork) {
  const TempDir dir("kinds");
  const std::string plane = (goodDesigns() / "plane_empty.json").string();
  const CliResult txt = runVfd({"design", plane, "--field", (dir / "f.txt").string()});
  EXPECT_EQ(txt.exit_code, 2);
  expectOneErrorLine(txt, (dir / "f.txt").string(), "--field writes .exr or .ply");
  const CliResult rep = runVfd({"design", plane, "--report", (dir / "r.txt").string()});
  EXPECT_EQ(rep.exit_code, 2);
  const CliResult same = runVfd({"design", plane, "--report", (dir / "a.json").string(), "--field",
                                 (dir / "a.json").string()});
  EXPECT_EQ(same.exit_code, 2);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(Cli, DomainChecksOfTheFieldBuilderAreBadInput) {
  // Checks only the built domain can make: the field builder names the JSON path.
  const TempDir dir("domain");
  writeFile(dir / "outside.json",
            R"({"version": 1, "domain": {"kind": "plane", "size": [512, 512], "resolution": 16},
                "elements": [{"type": "sink", "at": [1, 1]}, {"type": "sink", "at": [2, 2]},
                             {"type": "source", "at": [900, 10]}]})");
  const CliResult r = runVfd({"design", "outside.json", "--report", "r.json"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  expectOneErrorLine(r, "outside.json", "elements[2].at: ");
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"outside.json"});
}

TEST(Cli, QuietPrintsNothing) {
  const TempDir dir("quiet");
  const CliResult r = runVfd({"design", (goodDesigns() / "plane_empty.json").string(), "--quiet",
                              "--report", (dir / "r.json").string()});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.out.empty()) << r.out;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_TRUE(fs::exists(dir / "r.json"));
}

TEST(Cli, RefusesToOverwriteAnInput) {
  const TempDir dir("overwrite");
  fs::copy_file(goodDesigns() / "plane_empty.json", dir / "d.json");
  const std::string before = readFile(dir / "d.json");
  const CliResult r = runVfd({"design", "d.json", "--report", "d.json"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  expectOneErrorLine(r, "d.json", "refusing to overwrite an input");
  EXPECT_EQ(readFile(dir / "d.json"), before);
  // Also through another spelling of the same path.
  const CliResult r2 = runVfd({"design", "d.json", "--report", "./d.json"}, dir.path());
  EXPECT_EQ(r2.exit_code, 2);
  EXPECT_EQ(readFile(dir / "d.json"), before);
  EXPECT_EQ(dir.entries(), std::vector<std::string>{"d.json"});
}

TEST(Cli, OutputIntoAMissingFolderIsBadInput) {
  const TempDir dir("nofolder");
  const CliResult r = runVfd({"design", (goodDesigns() / "plane_empty.json").string(), "--report",
                              (dir / "no/such/r.json").string()});
  EXPECT_EQ(r.exit_code, 2);
  expectOneErrorLine(r, (dir / "no/such/r.json").string(), "does not exist");
}

TEST(Cli, ErrorsNameTheDocumentAsGiven) {
  const TempDir dir("relative");
  fs::create_directories(dir / "sub");
  fs::copy_file(badDesigns() / "unknown_type.json", dir / "sub/u.json");
  const CliResult r = runVfd({"design", "sub/u.json"}, dir.path());
  EXPECT_EQ(r.exit_code, 2);
  expectOneErrorLine(r, "sub/u.json", "elements[3].type: unknown type \"sorce\"");
}

// Issue 18: a report on a 150K-vertex mesh stays under 2 MB, its separatrices
// simplified to the stated tolerance (1e-3 of the bounding-box diagonal).
TEST(Cli, ReportOnA150kVertexMeshStaysUnderTwoMegabytes) {
  VFD_REQUIRE_SHARED_DATA();
  const TempDir dir("big_report");
  const fs::path mesh = sharedData() / "meshes/bunny_closed.obj";
  std::ofstream(dir / "bunny.json") << R"({"version": 1,
    "domain": {"kind": "mesh", "path": ")"
                                    << mesh.string() << R"(", "subdivide": 1},
    "elements": [{"type": "source", "at": [-0.2, 0.3, 0.1]}, {"type": "saddle", "at": [0, 0, 0.35]},
                 {"type": "sink", "at": [0.3, -0.2, -0.1]},
                 {"type": "regular", "at": [-0.3, -0.3, 0], "vector": [1, 0, 0]}]})";
  const CliResult r = runVfd({"design", "bunny.json", "--report", "r.json", "--quiet"}, dir.path());
  ASSERT_EQ(r.exit_code, 0) << r.err;
  const auto bytes = fs::file_size(dir / "r.json");
  const json report = json::parse(readFile(dir / "r.json"));
  EXPECT_EQ(report["domain"]["vertices"], 150818);
  EXPECT_LT(bytes, 2'000'000u);
  // bunny_closed spans 0.998 x 0.987 x 0.773 (subdivision may shrink it a little).
  const double diagonal =
      std::sqrt(0.998179 * 0.998179 + 0.987201 * 0.987201 + 0.772576 * 0.772576);
  EXPECT_NEAR(report["polyline_tolerance"].get<double>(), 1e-3 * diagonal, 0.02e-3 * diagonal);
  // The field has separatrices to simplify (64 of them when this was written).
  size_t points = 0;
  for (const json& s : report["separatrices"]) points += s["points"].size();
  EXPECT_GE(report["separatrices"].size(), 20u);
  EXPECT_GT(points, 10 * report["separatrices"].size());
  std::printf("report: %zu bytes, %zu separatrices, %zu points written\n",
              static_cast<size_t>(bytes), report["separatrices"].size(), points);
}

}  // namespace
}  // namespace vfd::test
