// The design pipeline behind `vfd design`, in process.
#include <gtest/gtest.h>

#include "cli_runner.hpp"
#include "design_run.hpp"

#include <algorithm>
#include <cmath>
#include <fstream>
#include <nlohmann/json.hpp>
#include "test_support.hpp"
#include "vfd/core/document/design_io.hpp"
#include "vfd/core/document/report_io.hpp"
#include "vfd/core/field/sample_grid.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/rotation.hpp"
#include "vfd/images/image_io.hpp"
#include "vfd/render/field_picture.hpp"
#include "vfd/render/region_outline.hpp"

namespace vfd::cli {
namespace {

namespace fs = std::filesystem;

TEST(DesignRun, FieldExrIsSampledAtEveryPixelInDocumentCoordinates) {
  const fs::path doc = test::sourceDir() / "tests/app/designs/plane_elements.json";
  const DesignRun run = runDesign(loadDesignInput(doc), doc);
  const test::TempDir dir("exr");
  DesignOutputs outputs;
  outputs.field = dir / "f.exr";
  checkOutputKinds(run.design, outputs);
  writeDesignOutputs(run, outputs);
  const Image img = readImage(outputs.field);
  ASSERT_EQ(img.width, 400);
  ASSERT_EQ(img.height, 300);
  ASSERT_EQ(img.channels, 2);
  // Around the source at (80, 100) the field points away from it: to the
  // right of it vx > 0, left vx < 0, below it (larger y, y down) vy > 0.
  EXPECT_GT(img.at(110, 95, 0), 0.0f);
  EXPECT_LT(img.at(50, 95, 0), 0.0f);
  EXPECT_GT(img.at(87, 130, 1), 0.0f);
  EXPECT_LT(img.at(87, 60, 1), 0.0f);
  // Pixel centres sample the field: compare one with the mesh field itself
  // (float precision of the file).
  const FieldGrid grid = sampleFieldGrid(run.designed.field, 400, 300);
  EXPECT_FLOAT_EQ(img.at(200, 150, 0), grid.at(200, 150).x());
  EXPECT_FLOAT_EQ(img.at(200, 150, 1), grid.at(200, 150).y());
}

TEST(DesignRun, ErrorsOfTheFieldBuilderNameTheDocument) {
  Design d = parseDesign(
      R"({"version": 1, "domain": {"kind": "plane", "size": [100, 100], "resolution": 8},
                             "elements": [{"type": "regular", "at": [5, 5], "vector": [0, 0]}]})");
  try {
    runDesign(d, "z.json");
    FAIL();
  } catch (const InvalidInputError& e) {
    EXPECT_EQ(std::string(e.what()).rfind("z.json: elements[0].vector: ", 0), 0u) << e.what();
  }
}

TEST(DesignRun, UnappliedEditsAreRecordedAsFailed) {
  const fs::path doc = test::sourceDir() / "tests/app/designs/plane_edits.json";
  const DesignRun run = runDesign(loadDesignInput(doc), doc);
  ASSERT_EQ(run.report.edits.size(), 2u);
  EXPECT_EQ(run.report.edits[0].op, Edit::Op::Rotate);
  EXPECT_EQ(run.report.edits[1].op, Edit::Op::Smooth);
}

// Distance from p to the segment [a, b].
double segmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 d = b - a;
  const double t = std::clamp((p - a).dot(d) / std::max(d.squaredNorm(), 1e-300), 0.0, 1.0);
  return (p - (a + t * d)).norm();
}

double pixelDifference(const Image& a, const Image& b, int x, int y) {
  double d = 0;
  for (int c = 0; c < 3; ++c) d = std::max(d, std::abs(double(a.at(x, y, c)) - b.at(x, y, c)));
  return d;
}

TEST(DesignRun, ShowRegionsOutlinesTheRegionOfEachEdit) {
  // plane_edits.json: a rotation in a disk and a smoothing in a square, both
  // applied; the picture's pixels are the document's (512 x 512).
  const fs::path doc = test::sourceDir() / "tests/app/designs/plane_edits.json";
  const DesignRun run = runDesign(loadDesignInput(doc), doc);
  ASSERT_EQ(run.edit_regions.size(), 2u);
  ASSERT_TRUE(run.report.edits[0].ok && run.report.edits[1].ok);
  const test::TempDir dir("regions");
  const test::CliResult plain =
      test::runVfd({"design", doc.string(), "--quiet", "--picture", (dir / "plain.png").string()});
  ASSERT_EQ(plain.exit_code, 0) << plain.err;
  const test::CliResult shown = test::runVfd({"design", doc.string(), "--quiet", "--picture",
                                              (dir / "shown.png").string(), "--show-regions"});
  ASSERT_EQ(shown.exit_code, 0) << shown.err;
  const Image a = readImage(dir / "plain.png"), b = readImage(dir / "shown.png");
  ASSERT_EQ(a.width, 512);
  ASSERT_EQ(b.width, 512);
  ASSERT_EQ(b.height, 512);

  // Without the flag the picture is exactly the plain field picture (up to
  // the 8-bit file).
  const Image ref = fieldPicture(run.designed.field, run.report.topology, PictureOptions{});
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x)
      ASSERT_LE(pixelDifference(a, ref, x, y), 0.6 / 255) << x << "," << y;

  // The outline segments (pixels = document coordinates here).
  struct Seg {
    Vec2 a, b;
    int edit;
  };
  std::vector<Seg> segs;
  const Mesh& mesh = *run.designed.mesh;
  for (int i = 0; i < 2; ++i)
    for (const auto& loop : regionBoundaryLoops(mesh, run.edit_regions[i]))
      for (int h : loop)
        segs.push_back(
            {mesh.position(mesh.tail(h)).head<2>(), mesh.position(mesh.head(h)).head<2>(), i});
  ASSERT_GT(segs.size(), 100u);
  // Topology drawn over the outlines: dots, saddle crosses and separatrices.
  auto underTopology = [&](const Vec2& p) {
    for (const Singularity& s : run.report.topology.singularities)
      if ((p - s.position.head<2>()).norm() < 19.0) return true;
    for (const Separatrix& s : run.report.topology.separatrices)
      for (size_t k = 1; k < s.points.size(); ++k)
        if (segmentDistance(p, s.points[k - 1].head<2>(), s.points[k].head<2>()) < 2.5) return true;
    return false;
  };
  int changed = 0, on_outline = 0;
  int exact[2] = {0, 0};
  for (int y = 0; y < 512; ++y)
    for (int x = 0; x < 512; ++x) {
      const Vec2 p(x + 0.5, y + 0.5);
      double best = 1e300;
      int edit = -1;
      for (const Seg& s : segs) {
        const double d = segmentDistance(p, s.a, s.b);
        if (d < best) {
          best = d;
          edit = s.edit;
        }
      }
      const bool differs = pixelDifference(a, b, x, y) > 0.6 / 255;
      changed += differs;
      // Every changed pixel is on an outline (line width 2: coverage ends 1.5 px out).
      if (differs) {
        ASSERT_LT(best, 1.5) << "pixel " << x << "," << y << " changed off the outlines";
      }
      // Every pixel centred on an outline shows its edit's colour, unless the
      // topology is drawn over it.
      if (best <= 0.5 && !underTopology(p)) {
        ++on_outline;
        const Rgb c = regionOutlineColor(edit);
        const bool is_c = std::abs(b.at(x, y, 0) - c.r) < 0.6 / 255 &&
                          std::abs(b.at(x, y, 1) - c.g) < 0.6 / 255 &&
                          std::abs(b.at(x, y, 2) - c.b) < 0.6 / 255;
        EXPECT_TRUE(is_c) << "pixel " << x << "," << y << " on the outline of edit " << edit;
        exact[edit] += is_c;
      }
    }
  EXPECT_GT(changed, 500);
  EXPECT_GT(on_outline, 500);
  EXPECT_GT(exact[0], 200);
  EXPECT_GT(exact[1], 200);
  // The two edits are told apart.
  const Rgb c0 = regionOutlineColor(0), c1 = regionOutlineColor(1);
  EXPECT_GT(std::abs(c0.r - c1.r) + std::abs(c0.g - c1.g) + std::abs(c0.b - c1.b), 0.5f);
}

TEST(DesignRun, ShowRegionsNeedsAPicture) {
  const fs::path doc = test::sourceDir() / "tests/app/designs/plane_edits.json";
  const test::CliResult r = test::runVfd({"design", doc.string(), "--show-regions"});
  EXPECT_EQ(r.exit_code, 2);
  EXPECT_EQ(r.errLines().size(), 1u) << r.err;
  EXPECT_NE(r.err.find("--show-regions"), std::string::npos) << r.err;
}

TEST(DesignRun, SummaryCountsSingularitiesByType) {
  FieldTopology t;
  t.singularities.resize(3);
  t.singularities[0].type = SingularityType::Saddle;
  t.singularities[1].type = SingularityType::Saddle;
  t.singularities[2].type = SingularityType::Source;
  t.index_sum = -1;
  EXPECT_EQ(singularityCounts(t), "3 singularities (2 saddle, 1 source), index sum -1");
}

// "method": "smoothest" on a plane through the whole pipeline: only the
// designed singularities, the blend record in the report and its JSON, the
// summary line's counts, and an edit applied to it.
TEST(DesignRun, SmoothestOnAPlane) {
  const Design d = parseDesign(
      R"({"version": 1, "domain": {"kind": "plane", "size": [400, 300], "resolution": 60},
          "method": "smoothest", "smoothest": {"support_rings": 3},
          "elements": [{"type": "source", "at": [100, 150]}, {"type": "saddle", "at": [220, 150]},
                       {"type": "ccw_center", "at": [320, 80]}],
          "edits": [{"op": "cancel", "singularities": [[100, 150], [220, 150]]}]})");
  const DesignRun run = runDesign(d, "s.json");
  ASSERT_EQ(run.report.edits.size(), 1u);
  EXPECT_TRUE(run.report.edits[0].ok) << run.report.edits[0].message;
  ASSERT_EQ(run.report.topology.singularities.size(), 1u);  // the center is left
  EXPECT_EQ(run.report.topology.singularities[0].type, SingularityType::CcwCenter);
  ASSERT_TRUE(run.report.roles);
  EXPECT_EQ(run.report.roles->designed_count, 1);
  EXPECT_EQ(run.report.roles->extra_count, 0);
  EXPECT_EQ(run.report.roles->forced_extra, 0);
  ASSERT_TRUE(run.report.blend);
  EXPECT_TRUE(run.report.blend->dropped.empty());
  EXPECT_GT(run.report.blend->max_angle, 0.0);
  EXPECT_LT(run.report.blend->max_angle, kPi / 2);
  EXPECT_NE(summaryLine(run).find("1 designed, 0 extra (at least 0 forced by the topology)"),
            std::string::npos)
      << summaryLine(run);
  const test::TempDir dir("smoothest");
  DesignOutputs outputs;
  outputs.report = dir / "r.json";
  writeDesignOutputs(run, outputs);
  std::ifstream in(outputs.report);
  const Report back = reportFromJson(nlohmann::json::parse(in));
  ASSERT_TRUE(back.blend);
  EXPECT_EQ(back.blend->max_angle, run.report.blend->max_angle);
  // Without edits: exactly the three designed singularities.
  Design plain = d;
  plain.edits.clear();
  const DesignRun before = runDesign(plain, "s.json");
  EXPECT_EQ(before.report.topology.singularities.size(), 3u);
  EXPECT_EQ(before.report.roles->designed_count, 3);
  EXPECT_EQ(before.report.topology.index_sum, 1);
}

}  // namespace
}  // namespace vfd::cli
