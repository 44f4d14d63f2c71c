// The preview panes' jobs, headless (issue 15, item 5): each preview is the
// picture its command writes for the same design and settings, byte for byte;
// the worker reports increasing progress, a cancel really stops the job (the
// apps' cancel flags), a new request supersedes the running one, and the
// worker takes the next request after either.
#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <memory>
#include <numbers>
#include <sstream>
#include <string>
#include <thread>
#include <vector>

#include "app/cli_runner.hpp"
#include "design_run.hpp"
#include "painterly/painterly_test_util.hpp"
#include "studio_fixtures.hpp"
#include "vfd/images/image_io.hpp"
#include "vfd/studio/preview_jobs.hpp"
#include "vfd/texsynth/stripe_exemplar.hpp"

namespace vfd::test {
namespace {

using studio::PreviewKind;
using studio::PreviewRequest;
using studio::PreviewState;
using studio::PreviewWorker;

std::shared_ptr<const cli::DesignRun> previewRun(const std::filesystem::path& file) {
  cli::DesignRunOptions o;
  o.threads = 1;
  return std::make_shared<const cli::DesignRun>(
      cli::runDesign(cli::loadDesignInput(file), file, o));
}

/// The preview written as the command writes its output, and the file's bytes.
std::string previewBytes(const PreviewRequest& r, const std::filesystem::path& out) {
  writeImage(out, studio::computePreview(r));
  return readFile(out);
}

TEST(PreviewJobs, PaintIsTheBytesOfVfdPaint) {
  const TempDir dir("preview_paint");
  const auto photo = dir / "photo.png";
  writeImage(photo, blobsPhoto(128, 128, 10, 5));
  const auto design = studioDesign("plane_topology.json");
  const CliResult cli =
      runVfd({"paint", photo.string(), "--design", design.string(), "-o",
              (dir / "cli.png").string(), "--seed", "2", "--threads", "1", "--quiet"});
  ASSERT_EQ(cli.exit_code, 0) << cli.err;
  PreviewRequest r;
  r.run = previewRun(design);
  r.settings.kind = PreviewKind::Paint;
  r.settings.photo = photo;
  r.settings.seed = 2;
  EXPECT_TRUE(previewBytes(r, dir / "preview.png") == readFile(dir / "cli.png"));
}

TEST(PreviewJobs, HatchIsTheBytesOfVfdHatch) {
  const TempDir dir("preview_hatch");
  const auto design = studioDesign("cow_mesh.json");
  const CliResult cli =
      runVfd({"hatch", "--design", design.string(), "-o", (dir / "cli.png").string(), "--size",
              "160x120", "--view", "30,20", "--seed", "3", "--threads", "1", "--quiet"});
  ASSERT_EQ(cli.exit_code, 0) << cli.err;
  PreviewRequest r;
  r.run = previewRun(design);
  r.settings.kind = PreviewKind::Hatch;
  r.settings.width = 160;
  r.settings.height = 120;
  r.settings.camera = CameraOptions{.azimuth = 30 * std::numbers::pi / 180,
                                    .elevation = 20 * std::numbers::pi / 180};
  r.settings.seed = 3;
  EXPECT_TRUE(previewBytes(r, dir / "preview.png") == readFile(dir / "cli.png"));
}

// A plane is hatched flat (plane_hatching.hpp); the pane's size need not be
// the plane's aspect.
TEST(PreviewJobs, PlaneHatchIsTheBytesOfVfdHatch) {
  const TempDir dir("preview_plane_hatch");
  const auto design = studioDesign("plane_topology.json");
  const CliResult cli =
      runVfd({"hatch", "--design", design.string(), "-o", (dir / "cli.png").string(), "--size",
              "180x120", "--steps", "24", "--seed", "3", "--threads", "1", "--quiet"});
  ASSERT_EQ(cli.exit_code, 0) << cli.err;
  PreviewRequest r;
  r.run = previewRun(design);
  r.settings.kind = PreviewKind::Hatch;
  r.settings.width = 180;
  r.settings.height = 120;
  r.settings.steps = 24;
  r.settings.seed = 3;
  EXPECT_TRUE(previewBytes(r, dir / "preview.png") == readFile(dir / "cli.png"));
}

TEST(PreviewJobs, PlanarTexsynthIsTheBytesOfVfdTexsynth) {
  const TempDir dir("preview_texsynth");
  const auto exemplar = dir / "stripes.png";
  writeImage(exemplar, texsynth::stripeExemplar());
  const auto design = studioDesign("plane_topology.json");
  const CliResult cli = runVfd({"texsynth", "--design", design.string(), "--exemplar",
                                exemplar.string(), "-o", (dir / "cli.png").string(), "--size",
                                "96x96", "--seed", "4", "--threads", "1", "--quiet"});
  ASSERT_EQ(cli.exit_code, 0) << cli.err;
  PreviewRequest r;
  r.run = previewRun(design);
  r.settings.kind = PreviewKind::Texsynth;
  r.settings.exemplar = exemplar;
  r.settings.width = 96;
  r.settings.height = 96;
  r.settings.seed = 4;
  EXPECT_TRUE(previewBytes(r, dir / "preview.png") == readFile(dir / "cli.png"));
}

TEST(PreviewJobs, SurfaceTexsynthIsTheBytesOfVfdTexsynthsRender) {
  const TempDir dir("preview_texsynth_mesh");
  const auto exemplar = dir / "stripes.png";
  writeImage(exemplar, texsynth::stripeExemplar());
  // A small mesh (634 faces) and one regular element on its first vertex.
  const auto mesh = sourceDir() / "meshes/eight_genus2.obj";
  std::istringstream first(readFile(mesh).substr(readFile(mesh).find("\nv ") + 3));
  double x = 0, y = 0, z = 0;
  first >> x >> y >> z;
  const auto design = dir / "eight.json";
  writeFile(design, "{\"version\": 1, \"domain\": {\"kind\": \"mesh\", \"path\": \"" +
                        mesh.string() + "\"}, \"elements\": [{\"type\": \"regular\", \"at\": [" +
                        std::to_string(x) + ", " + std::to_string(y) + ", " + std::to_string(z) +
                        "], \"vector\": [1, 0, 0]}]}");
  const CliResult cli =
      runVfd({"texsynth", "--design", design.string(), "--exemplar", exemplar.string(), "-o",
              (dir / "cli.ply").string(), "--render", (dir / "cli.png").string(), "--size",
              "120x90", "--points", "1500", "--seed", "5", "--threads", "1", "--quiet"});
  ASSERT_EQ(cli.exit_code, 0) << cli.err;
  PreviewRequest r;
  r.run = previewRun(design);
  r.settings.kind = PreviewKind::Texsynth;
  r.settings.exemplar = exemplar;
  r.settings.width = 120;
  r.settings.height = 90;
  r.settings.points = 1500;
  r.settings.seed = 5;
  EXPECT_TRUE(previewBytes(r, dir / "preview.png") == readFile(dir / "cli.png"));
}

TEST(PreviewJobs, PainterlyOnAMeshIsRefusedWithItsReason) {
  PreviewRequest r;
  r.run = previewRun(studioDesign("cow_mesh.json"));
  r.settings.kind = PreviewKind::Paint;
  try {
    (void)studio::computePreview(r);
    FAIL() << "no error";
  } catch (const InvalidInputError& e) {
    EXPECT_STREQ(e.what(), "painterly paints a photo: the design's domain is a mesh");
  }
  PreviewWorker worker;
  worker.request(r);
  worker.waitIdle();
  EXPECT_EQ(worker.status().state, PreviewState::Failed);
  EXPECT_EQ(worker.status().error, "painterly paints a photo: the design's domain is a mesh");
  EXPECT_EQ(worker.status().image, nullptr);
}

/// A hatching of the plane that takes a few hundred milliseconds (one thread).
PreviewRequest slowHatch(const std::shared_ptr<const cli::DesignRun>& run) {
  PreviewRequest r;
  r.run = run;
  r.settings.kind = PreviewKind::Hatch;
  r.settings.width = 512;
  r.settings.height = 512;
  r.settings.steps = 400;
  return r;
}

/// Waits (up to 20 s) until pred(status) holds.
template <class P>
bool waitFor(const PreviewWorker& w, P pred) {
  const auto end = std::chrono::steady_clock::now() + std::chrono::seconds(20);
  while (std::chrono::steady_clock::now() < end) {
    if (pred(w.status())) return true;
    std::this_thread::sleep_for(std::chrono::milliseconds(2));
  }
  return false;
}

// Start, progress increasing, cancel (the job stops: Cancelled, no picture,
// within a sanity bound of wall time), then the next request completes.
TEST(PreviewWorkerTest, ProgressIncreasesAndCancelStopsTheJob) {
  const auto run = previewRun(studioDesign("plane_topology.json"));
  PreviewWorker worker;
  const std::uint64_t job = worker.request(slowHatch(run));
  EXPECT_EQ(job, 1u);
  std::vector<double> seen;
  ASSERT_TRUE(waitFor(worker, [&](const studio::PreviewStatus& s) {
    if (s.state == PreviewState::Running && (seen.empty() || s.fraction != seen.back()))
      seen.push_back(s.fraction);
    return s.fraction > 0.05;
  }));
  for (size_t i = 1; i < seen.size(); ++i) EXPECT_GE(seen[i], seen[i - 1]);
  const auto t0 = std::chrono::steady_clock::now();
  worker.cancel();
  worker.waitIdle();
  const double ms =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  EXPECT_EQ(worker.status().state, PreviewState::Cancelled);
  EXPECT_EQ(worker.status().image, nullptr);
  ASSERT_EQ(worker.outcomes().size(), 1u);
  EXPECT_EQ(worker.outcomes()[0].state, PreviewState::Cancelled);
  // A whole job is 2 x 400 IBFV steps at 512 x 512; a cancel waits for one.
  EXPECT_LT(ms, 1000.0);
  RecordProperty("cancel_wall_ms", std::to_string(ms));

  PreviewRequest small = slowHatch(run);
  small.settings.width = small.settings.height = 64;
  small.settings.steps = 8;
  small.revision = 7;
  EXPECT_EQ(worker.request(small), 2u);
  worker.waitIdle();
  const studio::PreviewStatus s = worker.status();
  EXPECT_EQ(s.state, PreviewState::Done);
  ASSERT_NE(s.image, nullptr);
  EXPECT_EQ(s.image->width, 64);
  EXPECT_EQ(s.image_job, 2u);
  EXPECT_EQ(s.image_revision, 7u);
  EXPECT_EQ(s.fraction, 1.0);
}

// A request while a job runs cancels it; the newest request's picture wins.
TEST(PreviewWorkerTest, ANewRequestSupersedesTheRunningOne) {
  const auto run = previewRun(studioDesign("plane_topology.json"));
  PreviewWorker worker;
  worker.request(slowHatch(run));
  ASSERT_TRUE(waitFor(worker, [](const studio::PreviewStatus& s) {
    return s.state == PreviewState::Running && s.fraction > 0.0;
  }));
  PreviewRequest second = slowHatch(run);
  second.settings.width = second.settings.height = 48;
  second.settings.steps = 4;
  PreviewRequest third = second;
  third.settings.width = 40;
  worker.request(second);  // queued, then dropped by the third
  const std::uint64_t last = worker.request(third);
  worker.waitIdle();
  const auto outcomes = worker.outcomes();
  ASSERT_EQ(outcomes.size(), 3u);
  const auto stateOf = [&](std::uint64_t job) {
    const auto it = std::find_if(outcomes.begin(), outcomes.end(),
                                 [&](const studio::PreviewOutcome& o) { return o.job == job; });
    return it == outcomes.end() ? PreviewState::Idle : it->state;
  };
  EXPECT_EQ(stateOf(1), PreviewState::Cancelled);  // the running one, stopped
  EXPECT_EQ(stateOf(2), PreviewState::Cancelled);  // queued, superseded by the third
  EXPECT_EQ(stateOf(last), PreviewState::Done);
  EXPECT_EQ(outcomes.back().job, last);
  const studio::PreviewStatus s = worker.status();
  EXPECT_EQ(s.state, PreviewState::Done);
  ASSERT_NE(s.image, nullptr);
  EXPECT_EQ(s.image->width, 40);
  EXPECT_EQ(s.image_job, last);
}

}  // namespace
}  // namespace vfd::test
