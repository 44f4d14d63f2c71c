// The session (studio/session.hpp): scripted action sequences through the
// same calls the window makes, compared with expected documents; refusals
// change nothing; files, title, autosave and the analysis snapshot.
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "app/cli_runner.hpp"
#include "studio_fixtures.hpp"
#include "vfd/core/document/design_io.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/studio/autosave.hpp"
#include "vfd/studio/session.hpp"

namespace vfd::studio {
namespace {

namespace fs = std::filesystem;

/// A copy of plane_topology.json in a fresh folder (autosave writes beside it).
struct Copy {
  test::TempDir dir{"studio_session"};
  fs::path file = dir / "plane.json";
  Copy() { fs::copy_file(test::studioDesign("plane_topology.json"), file); }
};

Element source(double x, double y) {
  Element e;
  e.type = ElementType::Source;
  e.at = Vec3(x, y, 0);
  return e;
}

TEST(StudioSession, ScriptedActionsGiveTheExpectedDocumentAndUndoRestoresTheFile) {
  Copy copy;
  Session session = Session::open(copy.file);
  const std::string original = session.text();
  EXPECT_EQ(original, designToText(loadDesign(copy.file)));
  EXPECT_FALSE(session.dirty());
  EXPECT_EQ(session.windowTitle(), "plane.json \u2014 vfd studio");

  ASSERT_TRUE(session.dispatch(AddElement{source(100, 100)}));
  Element saddle = session.design().elements[1];
  session.beginGesture();
  for (int k = 1; k <= 30; ++k) {  // a drag of 30 mouse moves
    saddle.at = Vec3(260 + k, 260 - k, 0);
    ASSERT_TRUE(session.dispatch(SetElement{1, saddle}));
  }
  session.endGesture();
  ASSERT_TRUE(session.dispatch(DeleteElement{3}));

  // The expected document, written out by hand from the original.
  Design expected = loadDesign(copy.file);
  expected.elements.push_back(source(100, 100));
  expected.elements[1].at = Vec3(290, 230, 0);
  expected.elements.erase(expected.elements.begin() + 3);
  EXPECT_EQ(session.text(), designToText(expected));
  EXPECT_TRUE(session.dirty());
  EXPECT_EQ(session.windowTitle(), "plane.json* \u2014 vfd studio");
  EXPECT_EQ(session.history().size(), 4u);  // open, add, the drag, delete

  session.undo();
  session.undo();
  session.undo();
  EXPECT_EQ(session.text(), original);
  EXPECT_FALSE(session.dirty());
  EXPECT_EQ(designToText(session.design()), original);
  session.redo();
  EXPECT_EQ(session.design().elements.size(), 6u);
}

TEST(StudioSession, ARefusedChangeSaysWhyAndChangesNothing) {
  Copy copy;
  Session session = Session::open(copy.file);
  ASSERT_TRUE(session.dispatch(AddElement{source(100, 100)}));
  const std::string before = session.text();
  const std::size_t steps = session.history().size();
  const std::uint64_t revision = session.revision();
  Element off = session.design().elements[0];
  off.at = Vec3(-20, 100, 0);  // dragged off the plane
  EXPECT_FALSE(session.dispatch(SetElement{0, off}));
  EXPECT_NE(session.message().find("elements[0].at"), std::string::npos) << session.message();
  EXPECT_NE(session.message().find("outside"), std::string::npos) << session.message();
  EXPECT_EQ(session.text(), before);
  EXPECT_EQ(designToText(session.design()), before);
  EXPECT_EQ(session.history().size(), steps);
  EXPECT_EQ(session.revision(), revision);
  EXPECT_FALSE(session.dispatch(DeleteElement{42}));
  EXPECT_EQ(session.text(), before);
  // The next good change clears the message.
  EXPECT_TRUE(session.dispatch(DeleteElement{5}));
  EXPECT_EQ(session.message(), "");
}

TEST(StudioSession, AutosaveFollowsEveryChangeAndSaveRemovesIt) {
  Copy copy;
  const fs::path side = autosavePath(copy.file);
  EXPECT_EQ(side, copy.dir / ".plane.json.autosave.json");
  Session session = Session::open(copy.file);
  EXPECT_FALSE(fs::exists(side));
  ASSERT_TRUE(session.dispatch(AddElement{source(100, 100)}));
  ASSERT_TRUE(fs::exists(side));
  EXPECT_EQ(test::readFile(side), session.text());
  EXPECT_EQ(designToText(loadDesign(side)), session.text());  // a plain design document
  // What a crash leaves: the original file plus the side file.
  const std::string on_disk = designToText(loadDesign(copy.file));
  const auto pending = pendingRestore(copy.file, on_disk);
  ASSERT_TRUE(pending.has_value());
  EXPECT_EQ(*pending, session.text());
  // Undo back to the file's text: nothing is pending any more.
  session.undo();
  EXPECT_FALSE(pendingRestore(copy.file, on_disk).has_value());
  session.redo();
  session.save();
  EXPECT_FALSE(fs::exists(side));
  EXPECT_FALSE(session.dirty());
  EXPECT_EQ(test::readFile(copy.file), session.text());  // saved bytes = canonical text
}

TEST(StudioSession, ARestoredAutosaveIsOneUndoableChange) {
  Copy copy;
  std::string crashed;
  {
    Session before_crash = Session::open(copy.file);
    ASSERT_TRUE(before_crash.dispatch(AddElement{source(100, 100)}));
    crashed = before_crash.text();
  }  // (the process "dies": the side file stays)
  Session session = Session::open(copy.file);
  const std::string original = session.text();
  const auto pending = pendingRestore(copy.file, session.text());
  ASSERT_TRUE(pending.has_value());
  session.offerRestore(*pending);
  session.answerRestore(true);
  EXPECT_EQ(session.text(), crashed);
  EXPECT_TRUE(session.dirty());
  session.undo();
  EXPECT_EQ(session.text(), original);
  // Discarding removes the side file.
  session.offerRestore(crashed);
  session.answerRestore(false);
  EXPECT_FALSE(fs::exists(autosavePath(copy.file)));
}

TEST(StudioSession, SaveAsMovesTheDocumentAndKeepsItsPhotoResolving) {
  test::TempDir dir("studio_saveas");
  fs::create_directories(dir / "sub");
  const fs::path photo = test::sourceDir() / "images/samples/cat_chelsea.png";
  Design d = loadDesign(test::sourceDir() / "painterly/designs/cat_chelsea.json");
  Session session(d, test::sourceDir() / "painterly/designs/cat_chelsea.json",
                  SessionOptions{1, false});
  session.saveAs(dir / "sub/cat.json");
  EXPECT_EQ(session.file().path(), dir / "sub/cat.json");
  EXPECT_EQ(session.windowTitle(), "cat.json \u2014 vfd studio");
  EXPECT_EQ(fs::weakly_canonical(session.design().resolvedPath()), fs::weakly_canonical(photo));
  EXPECT_EQ(test::readFile(dir / "sub/cat.json"), session.text());
  EXPECT_EQ(fs::weakly_canonical(loadDesign(dir / "sub/cat.json").resolvedPath()),
            fs::weakly_canonical(photo));
  Session untitled(Design{}, {}, SessionOptions{1, false});
  EXPECT_EQ(untitled.windowTitle(), "untitled \u2014 vfd studio");
  EXPECT_THROW(untitled.save(), InvalidInputError);
}

TEST(StudioSession, TheSnapshotHoldsTheTopologyTheCommandLineReports) {
  Copy copy;
  Session session = Session::open(copy.file, SessionOptions{2, true});
  session.waitIdle();
  auto snapshot = session.snapshot();
  ASSERT_TRUE(snapshot && snapshot->run) << (snapshot ? snapshot->error : "none");
  EXPECT_EQ(snapshot->revision, session.revision());
  const FieldTopology& t = snapshot->run->report.topology;
  // plan-15 §2: sink (385.1, 240.8), source (167.2, 247.7), saddle (239.3, 262.4),
  // repelling focus (255.1, 420.0), index sum 2.
  ASSERT_EQ(t.singularities.size(), 4u);
  EXPECT_EQ(t.index_sum, 2);
  EXPECT_EQ(t.separatrices.size(), 4u);
  bool saw_saddle = false;
  for (const Singularity& s : t.singularities)
    if (s.type == SingularityType::Saddle) {
      saw_saddle = true;
      EXPECT_NEAR(s.position.x(), 239.3, 0.1);
      EXPECT_NEAR(s.position.y(), 262.4, 0.1);
    }
  EXPECT_TRUE(saw_saddle);
  // The flow grid covers the domain with its aspect ratio.
  EXPECT_EQ(snapshot->grid.width, Snapshot::kFlowGridSize);
  EXPECT_EQ(snapshot->grid.height, Snapshot::kFlowGridSize);
  EXPECT_GT(snapshot->grid_median, 0.0);

  // Changes faster than the analysis: the newest revision wins, and its
  // topology is what `vfd design` computes for the same document.
  ASSERT_TRUE(session.dispatch(DeleteElement{2}));
  ASSERT_TRUE(session.dispatch(DeleteElement{1}));
  session.waitIdle();
  snapshot = session.snapshot();
  ASSERT_TRUE(snapshot && snapshot->run);
  EXPECT_EQ(snapshot->revision, session.revision());
  const cli::DesignRun cli_run = cli::runDesign(session.design(), copy.file);
  const FieldTopology& expected = cli_run.report.topology;
  const FieldTopology& got = snapshot->run->report.topology;
  ASSERT_EQ(got.singularities.size(), expected.singularities.size());
  EXPECT_EQ(got.index_sum, expected.index_sum);
  for (std::size_t k = 0; k < got.singularities.size(); ++k) {
    EXPECT_EQ(got.singularities[k].type, expected.singularities[k].type);
    EXPECT_LT((got.singularities[k].position - expected.singularities[k].position).norm(), 1e-12);
  }
}

}  // namespace
}  // namespace vfd::studio
