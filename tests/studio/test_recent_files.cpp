// Recent files (studio/recent_files.hpp) and the plane view's mapping
// (studio/plane_view.hpp).
#include <gtest/gtest.h>

#include <string>

#include "app/cli_runner.hpp"
#include "studio_fixtures.hpp"
#include "vfd/studio/plane_view.hpp"
#include "vfd/studio/recent_files.hpp"

namespace vfd::studio {
namespace {

namespace fs = std::filesystem;

TEST(StudioRecentFiles, TenNewestFirstWithoutDuplicatesAndSurvivesAReload) {
  test::TempDir dir("studio_recent");
  test::ScopedEnv config("XDG_CONFIG_HOME", dir.path().string());
  EXPECT_EQ(RecentFiles::defaultFile(), dir / "vfd/studio.json");
  RecentFiles recent;
  EXPECT_TRUE(recent.entries().empty());
  for (int k = 0; k < 12; ++k) recent.add(dir / ("d" + std::to_string(k) + ".json"));
  recent.add(dir / "sub/../d5.json");  // the same file as d5
  ASSERT_EQ(recent.entries().size(), RecentFiles::kMaxEntries);
  EXPECT_EQ(recent.entries()[0], dir / "d5.json");
  EXPECT_EQ(recent.entries()[1], dir / "d11.json");
  EXPECT_EQ(recent.entries()[9], dir / "d2.json");  // d0, d1 dropped; d5 moved up
  const RecentFiles reloaded;
  EXPECT_EQ(reloaded.entries(), recent.entries());
  test::writeFile(dir / "vfd/studio.json", "{\"recent\": [1, 2");  // corrupt
  EXPECT_TRUE(RecentFiles().entries().empty());
}

TEST(StudioPlaneView, FitCentresTheDomainAndZoomKeepsThePointUnderTheCursor) {
  PlaneView view;
  view.fit(Vec2(512, 512), Vec2(330, 20), Vec2(950, 760));
  // 5% of the shorter side on each side: 760 - 76 = 684 pixels for 512 units.
  EXPECT_DOUBLE_EQ(view.scale(), 684.0 / 512.0);
  const Vec2 centre = view.project(Vec2(256, 256));
  EXPECT_NEAR(centre.x(), 330 + 475, 1e-9);
  EXPECT_NEAR(centre.y(), 20 + 380, 1e-9);
  // Document y down is window y down.
  EXPECT_GT(view.project(Vec2(0, 500)).y(), view.project(Vec2(0, 10)).y());
  const Vec2 p(123.25, 456.5);
  EXPECT_LT((view.unproject(view.project(p)) - p).norm(), 1e-9);
  const Vec2 cursor(700, 300);
  const Vec2 under = view.unproject(cursor);
  view.zoom(1.7, cursor);
  EXPECT_LT((view.unproject(cursor) - under).norm(), 1e-9);
  view.pan(Vec2(10, -5));
  EXPECT_LT((view.unproject(cursor + Vec2(10, -5)) - under).norm(), 1e-9);
}

}  // namespace
}  // namespace vfd::studio
