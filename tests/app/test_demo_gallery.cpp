// `vfd demo`, the README's main job, run once for the whole suite: this test writes its gallery
// to VFD_DEMO_GALLERY (a folder of the build tree) and is the set-up of the CTest fixture
// vfd_demo_gallery, so vfd_schema_validation checks the same files instead of running the demo
// again (the demo is the suite's longest process, most of all under the sanitizers).
#include <gtest/gtest.h>

#include <filesystem>

#include <nlohmann/json.hpp>

#include "cli_runner.hpp"
#include "test_support.hpp"

namespace vfd::test {
namespace {

namespace fs = std::filesystem;
using json = nlohmann::json;

TEST(Cli, DemoWritesAGallery) {
  const fs::path dir = VFD_DEMO_GALLERY;
  fs::remove_all(dir);
  const CliResult r = runVfd({"demo", "-o", dir.string(), "--quiet"});
  ASSERT_EQ(r.exit_code, 0) << r.err;
  EXPECT_TRUE(r.err.empty()) << r.err;
  EXPECT_TRUE(r.out.empty());
  const std::string index = readFile(dir / "index.html");
  ASSERT_FALSE(index.empty());
  // Every file the gallery links exists, and every file written is linked.
  int links = 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    const std::string name = e.path().filename().string();
    if (name == "index.html") continue;
    EXPECT_NE(index.find("href=\"" + name + "\""), std::string::npos)
        << name << " not in the gallery";
    ++links;
  }
  EXPECT_GE(links, 5);
  EXPECT_NE(index.find("<img src=\"plane_field.png\""), std::string::npos);
  EXPECT_EQ(readFile(dir / "plane_field.png").substr(1, 3), "PNG");
  const json report = json::parse(readFile(dir / "plane_report.json"));
  EXPECT_EQ(report["domain"]["euler_characteristic"], 1);
  int saddles = 0;
  for (const json& s : report["singularities"]) saddles += s["type"] == "saddle";
  EXPECT_GE(saddles, 1);
  // The edited plane: both edits applied, exactly the cancelled pair gone.
  const json edited = json::parse(readFile(dir / "plane_edited_report.json"));
  ASSERT_EQ(edited["edits"].size(), 2u);
  for (const json& e : edited["edits"]) EXPECT_TRUE(e["ok"].get<bool>()) << e.dump();
  EXPECT_EQ(edited["singularities"].size() + 2, report["singularities"].size());
  EXPECT_NE(index.find("<img src=\"plane_edited.png\""), std::string::npos);
  // Surfaces: the torus of three regular elements has no singularity, the
  // bunny's indices sum to its Euler characteristic 2.
  const json torus = json::parse(readFile(dir / "mesh_torus_regular_report.json"));
  EXPECT_EQ(torus["singularities"].size(), 0u);
  EXPECT_EQ(torus["domain"]["euler_characteristic"], 0);
  const json bunny = json::parse(readFile(dir / "mesh_bunny_source_report.json"));
  EXPECT_EQ(bunny["index_sum"], 2);
  EXPECT_EQ(readFile(dir / "mesh_bunny_source.png").substr(1, 3), "PNG");
  // One source under both methods: the smoothest field has only the source
  // and the sink chi = 2 forces; the paper's has many more on both meshes.
  for (const char* stem : {"bunny", "cow"}) {
    SCOPED_TRACE(stem);
    const json paper =
        json::parse(readFile(dir / ("methods_" + std::string(stem) + "_paper_report.json")));
    const json smooth =
        json::parse(readFile(dir / ("methods_" + std::string(stem) + "_smoothest_report.json")));
    EXPECT_EQ(smooth["singularities"].size(), 2u);
    EXPECT_EQ(smooth["extra_count"], 1);
    EXPECT_EQ(smooth["forced_extra"], 1);
    EXPECT_EQ(smooth["index_sum"], 2);
    EXPECT_GT(paper["extra_count"].get<int>(), 5);
    EXPECT_EQ(paper["index_sum"], 2);
    EXPECT_EQ(readFile(dir / ("methods_" + std::string(stem) + "_smoothest.png")).substr(1, 3),
              "PNG");
  }
  // The bunny edited on the surface: two cancellations and a move applied,
  // exactly four singularities fewer, the index sum still 2, the source kept.
  const json bunny_edited = json::parse(readFile(dir / "mesh_bunny_edited_report.json"));
  ASSERT_EQ(bunny_edited["edits"].size(), 3u);
  for (const json& e : bunny_edited["edits"]) EXPECT_TRUE(e["ok"].get<bool>()) << e.dump();
  EXPECT_EQ(bunny_edited["singularities"].size() + 4, bunny["singularities"].size());
  EXPECT_EQ(bunny_edited["index_sum"], 2);
  int sources = 0;
  for (const json& s : bunny_edited["singularities"]) sources += s["type"] == "source";
  EXPECT_EQ(sources, 1);
  EXPECT_NE(index.find("<img src=\"mesh_bunny_edited.png\""), std::string::npos);
  // What the design did not ask for (issue 14): the one source is designed,
  // every other singularity is extra, chi = 2 forces one; the edits removed
  // four extras and kept the designed source.
  auto extras = [](const json& rep) {
    int n = 0;
    for (const json& s : rep["singularities"]) n += s["role"] == "extra";
    return n;
  };
  EXPECT_EQ(bunny["designed_count"], 1);
  EXPECT_EQ(bunny["forced_extra"], 1);
  EXPECT_EQ(bunny["extra_count"].get<int>() + 1, static_cast<int>(bunny["singularities"].size()));
  EXPECT_EQ(extras(bunny), bunny["extra_count"].get<int>());
  EXPECT_EQ(bunny_edited["designed_count"], 1);
  EXPECT_EQ(bunny_edited["extra_count"].get<int>() + 4, bunny["extra_count"].get<int>());
  EXPECT_EQ(extras(bunny_edited), bunny_edited["extra_count"].get<int>());
  EXPECT_EQ(torus["extra_count"], 0);
  EXPECT_EQ(torus["forced_extra"], 0);
  EXPECT_GT(torus["designed_radius"].get<double>(), 0.0);
  // The demo's design document is itself valid input.
  const CliResult again = runVfd({"design", (dir / "plane_design.json").string(), "--quiet"});
  EXPECT_EQ(again.exit_code, 0) << again.err;
}

}  // namespace
}  // namespace vfd::test
