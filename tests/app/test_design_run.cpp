// The design pipeline behind `vfd design`, in process.
#include <gtest/gtest.h>

#include "cli_runner.hpp"
#include "design_run.hpp"
#include "test_support.hpp"
#include "vfd/core/design_io.hpp"
#include "vfd/core/errors.hpp"
#include "vfd/core/sample_grid.hpp"
#include "vfd/images/image_io.hpp"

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
  Design d = parseDesign(R"({"version": 1, "domain": {"kind": "plane", "size": [100, 100], "resolution": 8},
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

TEST(DesignRun, SummaryCountsSingularitiesByType) {
  Topology t;
  t.singularities.resize(3);
  t.singularities[0].type = SingularityType::Saddle;
  t.singularities[1].type = SingularityType::Saddle;
  t.singularities[2].type = SingularityType::Source;
  t.index_sum = -1;
  EXPECT_EQ(singularityCounts(t), "3 singularities (2 saddle, 1 source), index sum -1");
}

}  // namespace
}  // namespace vfd::cli
