// The mouse tools (studio/tools.hpp) driven by synthetic pointer events
// through a view of known size, as the window drives them: each gesture gives
// the expected document; a failed topological edit says why and changes
// nothing (paper §5.3: cancellation, movement; §5.1: rotation keeps the
// topology; §5.2: smoothing changes only the region).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "app/cli_runner.hpp"
#include "studio_fixtures.hpp"
#include "vfd/core/document/design_io.hpp"
#include "vfd/studio/plane_view.hpp"
#include "vfd/studio/session.hpp"
#include "vfd/studio/tools.hpp"

namespace vfd::studio {
namespace {

namespace fs = std::filesystem;

struct ToolsTest : ::testing::Test {
  test::TempDir dir{"studio_tools"};
  fs::path file = dir / "plane.json";
  std::unique_ptr<Session> session;
  std::unique_ptr<ToolController> tools;
  PlaneView view;

  void SetUp() override {
    fs::copy_file(test::studioDesign("plane_topology.json"), file);
    session = std::make_unique<Session>(Session::open(file, SessionOptions{2, true}));
    tools = std::make_unique<ToolController>(*session);
    // The window's layout at 1280 x 800: the view right of the 330-pixel panel.
    view.fit(Vec2(512, 512), Vec2(330, 20), Vec2(950, 760));
    session->waitIdle();
  }
  Vec2 px(double x, double y) const { return view.project(Vec2(x, y)); }
  const FieldTopology& topology() {
    session->waitIdle();
    return session->snapshot()->run->report.topology;
  }
  /// The analysed singularity of `type` (the only one of its type).
  Vec3 singularity(SingularityType type) {
    for (const Singularity& s : topology().singularities)
      if (s.type == type) return s.position;
    ADD_FAILURE() << "no " << toString(type);
    return Vec3::Zero();
  }
};

TEST_F(ToolsTest, AddPlacesTheChosenElementWhereTheClickIs) {
  tools->setTool(Tool::Add);
  tools->setAddType(ElementType::Sink);
  tools->click(px(256, 256), view);
  ASSERT_EQ(session->design().elements.size(), 6u);
  const Element& e = session->design().elements[5];
  EXPECT_EQ(e.type, ElementType::Sink);
  EXPECT_NEAR(e.at.x(), 256, 1e-9);
  EXPECT_NEAR(e.at.y(), 256, 1e-9);
  EXPECT_EQ(session->selectedElement(), 5);
  Design expected = loadDesign(file);
  Element sink;
  sink.type = ElementType::Sink;
  sink.at = e.at;
  expected.elements.push_back(sink);
  EXPECT_EQ(session->text(), designToText(expected));
}

TEST_F(ToolsTest, DragMovesRotateTurnsScaleStretchesDeleteRemoves) {
  const std::string original = session->text();
  // Drag the saddle by +50 pixels in 30 moves: one undo step.
  tools->setTool(Tool::Select);
  const Vec2 start = px(260, 260);
  tools->pointerDown(start, view);
  for (int k = 1; k <= 30; ++k) tools->pointerMove(start + Vec2(50.0 * k / 30, 0), view);
  tools->pointerUp(start + Vec2(50, 0), view);
  EXPECT_NEAR(session->design().elements[1].at.x(), 260 + 50 / view.scale(), 1e-9);
  EXPECT_NEAR(session->design().elements[1].at.y(), 260, 1e-9);
  EXPECT_EQ(session->history().size(), 2u);
  session->undo();
  EXPECT_EQ(session->text(), original);

  // Rotate: from 40 px right of the source to 40 px above it is a quarter
  // turn counter-clockwise on screen.
  tools->setTool(Tool::Rotate);
  const Vec2 source = px(150, 250);
  tools->pointerDown(source + Vec2(40, 0), view);
  tools->pointerMove(source + Vec2(28, -28), view);
  tools->pointerUp(source + Vec2(0, -40), view);
  EXPECT_NEAR(session->design().elements[0].rotation, M_PI / 2, 1e-9);
  EXPECT_EQ(session->design().elements[0].at, Vec3(150, 250, 0));

  // Scale: from 20 to 50 pixels away is x2.5 on both axes.
  tools->setTool(Tool::Scale);
  tools->pointerDown(source + Vec2(20, 0), view);
  tools->pointerUp(source + Vec2(50, 0), view);
  EXPECT_NEAR(session->design().elements[0].scale.x(), 2.5, 1e-9);
  EXPECT_NEAR(session->design().elements[0].scale.y(), 2.5, 1e-9);

  tools->setTool(Tool::Delete);
  tools->click(px(380, 240), view);  // the sink
  ASSERT_EQ(session->design().elements.size(), 4u);
  EXPECT_EQ(session->design().elements[2].type, ElementType::CcwCenter);
  tools->click(px(20, 20), view);  // nothing there
  EXPECT_EQ(session->design().elements.size(), 4u);
}

TEST_F(ToolsTest, DraggingOffThePlaneIsRefusedAndKeepsTheLastGoodPosition) {
  tools->setTool(Tool::Select);
  tools->pointerDown(px(150, 250), view);
  tools->pointerMove(px(100, 250), view);
  tools->pointerMove(px(-30, 250), view);  // off the plane
  EXPECT_NE(session->message().find("outside"), std::string::npos) << session->message();
  tools->pointerUp(px(-30, 250), view);
  EXPECT_NEAR(session->design().elements[0].at.x(), 100, 1e-9);
  EXPECT_EQ(session->history().size(), 2u);
}

TEST_F(ToolsTest, SwitchingToolsMidDragEndsTheDragWhereItIs) {
  tools->setTool(Tool::Select);
  tools->pointerDown(px(150, 250), view);
  tools->pointerMove(px(120, 250), view);
  tools->setTool(Tool::Add);  // e.g. a key while the button is down
  tools->pointerMove(px(60, 250), view);
  tools->pointerUp(px(60, 250), view);  // no add either: the press belonged to the drag
  EXPECT_NEAR(session->design().elements[0].at.x(), 120, 1e-9);
  EXPECT_EQ(session->design().elements.size(), 5u);
  EXPECT_EQ(session->history().size(), 2u);
  EXPECT_FALSE(session->history().inGesture());
}

TEST_F(ToolsTest, ClickingTwoSingularitiesCancelsThem) {
  const Vec3 saddle = singularity(SingularityType::Saddle);
  const Vec3 sink = singularity(SingularityType::Sink);
  tools->setTool(Tool::Cancel);
  tools->click(px(saddle.x() + 3, saddle.y() - 2), view);  // a few pixels off is a hit
  EXPECT_EQ(tools->picked().size(), 1u);
  tools->click(px(sink.x(), sink.y()), view);
  EXPECT_TRUE(tools->picked().empty());
  EXPECT_EQ(session->message(), "");
  // The expected document: the file plus the edit naming the two
  // singularities where the analysis found them.
  Design expected = loadDesign(file);
  Edit cancel;
  cancel.op = Edit::Op::Cancel;
  cancel.singularities = {saddle, sink};
  expected.edits.push_back(cancel);
  EXPECT_EQ(session->text(), designToText(expected));
  // Paper §5.3.1: the pair is gone, the source and the focus stay, index sum 2.
  const FieldTopology& t = topology();
  ASSERT_EQ(t.singularities.size(), 2u);
  EXPECT_EQ(t.index_sum, 2);
  ASSERT_TRUE(session->snapshot()->run->report.edits.at(0).ok);
}

TEST_F(ToolsTest, AFailedCancelSaysWhyAndChangesNothing) {
  const Vec3 source = singularity(SingularityType::Source);
  const Vec3 sink = singularity(SingularityType::Sink);
  const std::string before = session->text();
  const std::size_t steps = session->history().size();
  tools->setTool(Tool::Cancel);
  tools->click(px(source.x(), source.y()), view);
  tools->click(px(sink.x(), sink.y()), view);
  EXPECT_NE(session->message().find("do not have Poincar"), std::string::npos)
      << session->message();
  EXPECT_EQ(session->message().rfind("edits[0] (cancel)", 0), 0u) << session->message();
  EXPECT_EQ(session->text(), before);
  EXPECT_EQ(session->history().size(), steps);
  EXPECT_EQ(topology().singularities.size(), 4u);
}

TEST_F(ToolsTest, OneSingularityCancelsWithTheAutomaticPartner) {
  const Vec3 saddle = singularity(SingularityType::Saddle);
  tools->setTool(Tool::Cancel);
  EXPECT_FALSE(tools->cancelWithPartner());  // nothing picked
  tools->click(px(saddle.x(), saddle.y()), view);
  ASSERT_TRUE(tools->cancelWithPartner()) << session->message();
  ASSERT_EQ(session->design().edits.size(), 1u);
  EXPECT_EQ(session->design().edits[0].singularities.size(), 1u);
  topology();
  const EditRecord& record = session->snapshot()->run->report.edits.at(0);
  ASSERT_TRUE(record.ok) << record.message;
  ASSERT_TRUE(record.partner.has_value());
  // plan-15 §2: the partner is the repelling focus at (255.09, 419.98).
  EXPECT_NEAR(record.partner->x(), 255.09, 0.05);
  EXPECT_NEAR(record.partner->y(), 419.98, 0.05);
}

TEST_F(ToolsTest, DraggingASingularityMovesItOrSaysWhyNot) {
  const Vec3 source = singularity(SingularityType::Source);
  const Vec3 sink = singularity(SingularityType::Sink);
  tools->setTool(Tool::MoveSingularity);
  // Towards the saddle: the region would hold the saddle too, so its Conley
  // index is not a source's (paper §5.3.2) and the move is refused.
  const std::string before = session->text();
  tools->pointerDown(px(source.x(), source.y()), view);
  tools->pointerUp(px(200, 300), view);
  EXPECT_NE(session->message().find("Conley index"), std::string::npos) << session->message();
  EXPECT_EQ(session->text(), before);
  // Away from it, the move is made.
  tools->pointerDown(px(source.x(), source.y()), view);
  tools->pointerMove(px(140, 280), view);
  ASSERT_TRUE(tools->moveTarget().has_value());
  tools->pointerUp(px(120, 300), view);
  ASSERT_EQ(session->design().edits.size(), 1u) << session->message();
  EXPECT_EQ(session->design().edits[0].op, Edit::Op::Move);
  EXPECT_NEAR(session->design().edits[0].to.x(), 120, 1e-9);
  EXPECT_NEAR(session->design().edits[0].to.y(), 300, 1e-9);
  // The source now sits within a cell (4 px) of the target; the sink,
  // outside the region, stays exactly where it was.
  bool moved = false, sink_kept = false;
  for (const Singularity& s : topology().singularities) {
    if (s.type == SingularityType::Source && (s.position - Vec3(120, 300, 0)).norm() < 4)
      moved = true;
    if (s.type == SingularityType::Sink && (s.position - sink).norm() < 1e-9) sink_kept = true;
  }
  EXPECT_TRUE(moved);
  EXPECT_TRUE(sink_kept);
}

TEST_F(ToolsTest, ALassoIsAPolygonRegionToSmooth) {
  tools->setTool(Tool::Lasso);
  EXPECT_FALSE(tools->smoothRegion());  // no lasso yet
  const Vec2 corners[4] = {{300, 300}, {480, 300}, {480, 480}, {300, 480}};
  tools->pointerDown(px(corners[0].x(), corners[0].y()), view);
  for (int side = 0; side < 4; ++side)
    for (int k = 1; k <= 20; ++k) {
      const Vec2 p = corners[side] + (corners[(side + 1) % 4] - corners[side]) * k / 20.0;
      tools->pointerMove(px(p.x(), p.y()), view);
    }
  tools->pointerUp(px(300, 300), view);
  ASSERT_TRUE(tools->lassoClosed());
  const RegionSpec region = tools->region();
  ASSERT_EQ(region.kind, RegionSpec::Kind::Polygon);
  ASSERT_EQ(region.polygon.size(), 4u);  // the straight sides simplify away
  for (int k = 0; k < 4; ++k)
    EXPECT_LT((region.polygon[static_cast<std::size_t>(k)].head<2>() - corners[k]).norm(), 0.5)
        << k;
  const VectorField before = session->snapshot()->run->designed.field;
  ASSERT_TRUE(tools->smoothRegion()) << session->message();
  ASSERT_EQ(session->design().edits.size(), 1u);
  EXPECT_EQ(session->design().edits[0].op, Edit::Op::Smooth);
  topology();
  const VectorField& after = session->snapshot()->run->designed.field;
  const Mesh& mesh = *session->snapshot()->run->designed.mesh;
  int changed_inside = 0, changed_outside = 0;
  for (int v = 0; v < mesh.numVertices(); ++v) {
    const Vec3 p = mesh.position(v);
    const bool inside = p.x() > 301 && p.x() < 479 && p.y() > 301 && p.y() < 479;
    const bool changed = before.value(v) != after.value(v);
    if (changed && inside) ++changed_inside;
    if (changed && !(p.x() >= 299 && p.x() <= 481 && p.y() >= 299 && p.y() <= 481))
      ++changed_outside;
  }
  EXPECT_GT(changed_inside, 100);
  EXPECT_EQ(changed_outside, 0);  // paper §5.2: outside the region bit for bit
}

TEST_F(ToolsTest, RotatingTheWholeFieldKeepsItsSingularities) {
  const FieldTopology before = topology();
  ASSERT_TRUE(tools->rotateRegion(M_PI / 2)) << session->message();
  ASSERT_EQ(session->design().edits.size(), 1u);
  EXPECT_EQ(session->design().edits[0].region.kind, RegionSpec::Kind::Whole);
  const FieldTopology& after = topology();
  // Paper §5.1: a rotation keeps the number, location and index of the singularities.
  ASSERT_EQ(after.singularities.size(), before.singularities.size());
  EXPECT_EQ(after.index_sum, before.index_sum);
  for (const Singularity& s : before.singularities) {
    double nearest = 1e9;
    for (const Singularity& t : after.singularities)
      nearest = std::min(nearest, (s.position - t.position).norm());
    EXPECT_LT(nearest, 1e-6);
  }
  // Reflecting is refused nowhere either; undo takes both back to the file.
  ASSERT_TRUE(tools->reflectRegion(0.3)) << session->message();
  session->undo();
  session->undo();
  EXPECT_EQ(session->text(), designToText(loadDesign(file)));
}

}  // namespace
}  // namespace vfd::studio
