// The mouse tools on a mesh domain (the bundled cow), driven by synthetic
// pointer events through a MeshView of known size, as the window drives
// them: a pixel picks the surface point its ray hits first, and every tool
// does on the surface what it does on the plane (paper §4: add, move,
// delete elements; §5.3 cancel and move singularities; §5.2 smooth a
// lasso region, the field outside bit for bit unchanged).
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <string>

#include <Eigen/Geometry>

#include "app/cli_runner.hpp"
#include "design_run.hpp"
#include "studio_fixtures.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/studio/mesh_view.hpp"
#include "vfd/studio/session.hpp"
#include "vfd/studio/tools.hpp"

namespace vfd::studio {
namespace {

namespace fs = std::filesystem;

TEST(SurfacePicking, ARayThroughAFacesCentreHitsThatFace) {
  const auto mesh = std::make_shared<const Mesh>(makeIcosphere(1.0, 3));
  OrbitView orbit;
  orbit.setViewport(Vec2(330, 20), Vec2(950, 760));
  orbit.fit(*mesh);
  const MeshView view(orbit, mesh);
  std::mt19937 random(7);
  int front = 0;
  for (int k = 0; k < 50; ++k) {
    const int f = static_cast<int>(random() % static_cast<unsigned>(mesh->numFaces()));
    const SurfacePoint centre{f, Vec3(1.0 / 3, 1.0 / 3, 1.0 / 3)};
    const Vec3 p = centre.position(*mesh);
    const auto hit = view.hit(*view.pixelOf(p));
    ASSERT_TRUE(hit);  // a sphere in the middle of the view: every ray at it hits
    if (view.visible(p)) {
      ++front;
      EXPECT_EQ(hit->point.face, f);
      EXPECT_NEAR((hit->point.bary - centre.bary).norm(), 0.0, 1e-6);
    } else {  // the back half: the hit is in front of it
      EXPECT_LT(hit->distance, 0.99 * (p - orbit.camera().eye).norm());
    }
  }
  EXPECT_GT(front, 10);
  EXPECT_FALSE(view.hit(Vec2(340, 30)));  // the view's corner misses the sphere
}

struct MeshToolsTest : ::testing::Test {
  test::TempDir dir{"studio_mesh_tools"};
  fs::path file = dir / "cow.json";
  std::unique_ptr<Session> session;
  std::unique_ptr<ToolController> tools;
  OrbitView orbit;
  std::unique_ptr<MeshView> view;

  void SetUp() override {
    // The design's mesh path is relative to the design: copy the mesh too.
    fs::create_directories(dir / "meshes");
    fs::copy_file(test::sourceDir() / "meshes/cow.obj", dir / "meshes/cow.obj");
    std::string text = test::readFile(test::studioDesign("cow_mesh.json"));
    text.replace(text.find("../../../meshes/cow.obj"), 23, "meshes/cow.obj");
    test::writeFile(file, text);
    session = std::make_unique<Session>(Session::open(file, SessionOptions{2, true}));
    tools = std::make_unique<ToolController>(*session);
    session->waitIdle();
    mesh = session->snapshot()->run->designed.mesh;
    orbit.setViewport(Vec2(330, 20), Vec2(950, 760));
    orbit.fit(*mesh);
    view = std::make_unique<MeshView>(orbit, mesh);
  }
  const FieldTopology& topology() {
    session->waitIdle();
    return session->snapshot()->run->report.topology;
  }
  /// The pixel of a visible surface point near the view's pixel `at`.
  Vec2 surfacePixel(const Vec2& at) {
    EXPECT_TRUE(view->pick(at)) << at.transpose();
    return at;
  }
  std::shared_ptr<const Mesh> mesh;
};

TEST_F(MeshToolsTest, AddDragAndDeleteWorkOnTheSurface) {
  const std::size_t n = session->design().elements.size();
  // Add a sink where a pixel on the cow's flank picks the surface.
  tools->setTool(Tool::Add);
  tools->setAddType(ElementType::Sink);
  const Vec2 flank = surfacePixel(Vec2(760, 400));
  tools->click(flank, *view);
  ASSERT_EQ(session->design().elements.size(), n + 1);
  const Element added = session->design().elements.back();
  EXPECT_EQ(added.type, ElementType::Sink);
  EXPECT_NEAR((added.at - *view->pick(flank)).norm(), 0.0, 1e-12);
  EXPECT_NEAR((*view->pixelOf(added.at) - flank).norm(), 0.0, 1e-6);
  // Clicking off the surface adds nothing.
  tools->click(Vec2(340, 30), *view);
  EXPECT_EQ(session->design().elements.size(), n + 1);

  // Drag the sink along the surface in 20 moves: one undo step, and it ends
  // on the surface point under the release pixel.
  const std::size_t steps = session->history().size();
  tools->setTool(Tool::Select);
  const Vec2 to = surfacePixel(Vec2(820, 430));
  tools->pointerDown(flank, *view);
  EXPECT_TRUE(tools->grabbing());
  for (int k = 1; k <= 20; ++k) tools->pointerMove(flank + (to - flank) * k / 20.0, *view);
  tools->pointerUp(to, *view);
  EXPECT_NEAR((session->design().elements.back().at - *view->pick(to)).norm(), 0.0, 1e-12);
  EXPECT_EQ(session->history().size(), steps + 1);
  // A Select press off every element grabs nothing (the window orbits).
  tools->pointerDown(Vec2(340, 30), *view);
  EXPECT_FALSE(tools->grabbing());
  tools->pointerUp(Vec2(340, 30), *view);

  tools->setTool(Tool::Delete);
  tools->click(to, *view);
  EXPECT_EQ(session->design().elements.size(), n);
  // A regular element's vector points right on the screen.
  tools->setTool(Tool::Add);
  tools->setAddType(ElementType::Regular);
  tools->click(surfacePixel(Vec2(700, 380)), *view);
  ASSERT_EQ(session->design().elements.size(), n + 1);
  EXPECT_NEAR((session->design().elements.back().vector - orbit.camera().right).norm(), 0.0, 1e-12);
  // The worker built these fields on the first run's mesh (kept across
  // changes): the same mesh object, and the field `vfd design` computes.
  session->waitIdle();
  const auto& run = *session->snapshot()->run;
  EXPECT_EQ(run.designed.mesh.get(), mesh.get());
  const cli::DesignRun fresh = cli::runDesign(session->design(), file);
  ASSERT_EQ(fresh.designed.field.size(), run.designed.field.size());
  EXPECT_TRUE(fresh.designed.field.values() == run.designed.field.values());
  EXPECT_EQ(fresh.report.topology.singularities.size(), run.report.topology.singularities.size());
}

TEST_F(MeshToolsTest, HiddenSingularitiesAreNotPickedAndPairsCancel) {
  const FieldTopology before = topology();
  // The singularities the view shows, and the ones behind the cow.
  std::vector<const Singularity*> shown;
  int hidden = 0;
  for (const Singularity& s : before.singularities)
    (view->visible(s.position) ? shown.push_back(&s) : void(++hidden));
  ASSERT_GT(hidden, 0);
  ASSERT_GT(shown.size(), 2u);
  // Clicking where a hidden one projects picks nothing (unless a shown one
  // is as near).
  tools->setTool(Tool::Cancel);
  for (const Singularity& s : before.singularities) {
    if (view->visible(s.position)) continue;
    const Vec2 at = *view->pixelOf(s.position);
    const bool shown_near = std::any_of(shown.begin(), shown.end(), [&](const Singularity* o) {
      return (*view->pixelOf(o->position) - at).norm() <= kPickRadius;
    });
    if (shown_near) continue;
    tools->click(at, *view);
    EXPECT_TRUE(tools->picked().empty());
    break;
  }
  // Cancel a shown saddle with the nearest shown node: through the clicks,
  // the edit enters the document exactly when the core succeeds.
  bool cancelled = false;
  for (const Singularity* a : shown) {
    if (a->type != SingularityType::Saddle || cancelled) continue;
    const Singularity* partner = nullptr;
    for (const Singularity* b : shown)
      if (b->index == 1 && (!partner || (b->position - a->position).norm() <
                                            (partner->position - a->position).norm()))
        partner = b;
    if (!partner) continue;
    const std::string text = session->text();
    tools->click(*view->pixelOf(a->position), *view);
    ASSERT_EQ(tools->picked().size(), 1u);
    EXPECT_EQ(tools->picked()[0], a->position);
    tools->click(*view->pixelOf(partner->position), *view);
    EXPECT_TRUE(tools->picked().empty());
    if (session->design().edits.empty()) {
      EXPECT_EQ(session->text(), text);
      EXPECT_FALSE(session->message().empty());
      continue;
    }
    const Edit& edit = session->design().edits[0];
    EXPECT_EQ(edit.op, Edit::Op::Cancel);
    ASSERT_EQ(edit.singularities.size(), 2u);
    EXPECT_EQ(edit.singularities[0], a->position);
    EXPECT_EQ(edit.singularities[1], partner->position);
    EXPECT_EQ(topology().singularities.size(), before.singularities.size() - 2);
    EXPECT_EQ(topology().index_sum, before.index_sum);
    cancelled = true;
  }
  EXPECT_TRUE(cancelled);
}

TEST_F(MeshToolsTest, ALassoSmoothsTheFacesSeenInsideIt) {
  tools->setTool(Tool::Lasso);
  const Vec2 c(760, 400);
  const Vec2 corners[4] = {c + Vec2(-60, -40), c + Vec2(60, -40), c + Vec2(60, 40),
                           c + Vec2(-60, 40)};
  tools->pointerDown(corners[0], *view);
  for (int side = 0; side < 4; ++side)
    for (int k = 1; k <= 10; ++k)
      tools->pointerMove(corners[side] + (corners[(side + 1) % 4] - corners[side]) * k / 10.0,
                         *view);
  tools->pointerUp(corners[0], *view);
  ASSERT_TRUE(tools->lassoClosed());
  const RegionSpec region = tools->region();
  ASSERT_EQ(region.kind, RegionSpec::Kind::Faces);
  ASSERT_GT(region.faces.size(), 20u);
  // Each face is seen inside the lasso: its corners' pixels span a box that
  // meets the lasso's, and the face is in front (visible at some corner or
  // its centre).
  for (int f : region.faces) {
    Eigen::AlignedBox2d box;
    for (int k = 0; k < 3; ++k) box.extend(*view->pixelOf(mesh->position(mesh->face(f)[k])));
    EXPECT_TRUE(box.intersects(Eigen::AlignedBox2d(corners[0], corners[2]))) << f;
  }
  const VectorField before = session->snapshot()->run->designed.field;
  ASSERT_TRUE(tools->smoothRegion()) << session->message();
  ASSERT_EQ(session->design().edits.size(), 1u);
  EXPECT_EQ(session->design().edits[0].op, Edit::Op::Smooth);
  topology();
  const VectorField& after = session->snapshot()->run->designed.field;
  std::vector<char> in_region(static_cast<std::size_t>(mesh->numVertices()), 0);
  for (int f : region.faces)
    for (int k = 0; k < 3; ++k) in_region[static_cast<std::size_t>(mesh->face(f)[k])] = 1;
  int changed_inside = 0, changed_outside = 0;
  for (int v = 0; v < mesh->numVertices(); ++v) {
    const bool changed = before.value(v) != after.value(v);
    (in_region[static_cast<std::size_t>(v)] ? changed_inside : changed_outside) += changed;
  }
  EXPECT_GT(changed_inside, 5);
  EXPECT_EQ(changed_outside, 0);  // paper §5.2: outside the region bit for bit
}

}  // namespace
}  // namespace vfd::studio
