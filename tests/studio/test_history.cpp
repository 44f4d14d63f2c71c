// The undo stack (studio/history.hpp): undo restores the previous document
// byte for byte, redo the next; a gesture is one step; capacity drops the oldest.
#include <gtest/gtest.h>

#include <random>
#include <string>
#include <vector>

#include "studio_fixtures.hpp"
#include "vfd/core/document/design_io.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/studio/action.hpp"
#include "vfd/studio/history.hpp"

namespace vfd::studio {
namespace {

/// A random valid action on d (positions inside the 512 x 512 plane).
Action randomAction(const Design& d, std::mt19937& rng) {
  std::uniform_real_distribution<double> pos(5, 507), unit(0, 1);
  const int kind = static_cast<int>(rng() % 5);
  const int n = static_cast<int>(d.elements.size());
  if (kind == 0 || n < 2) {
    Element e;
    e.type = static_cast<ElementType>(rng() % 5);
    e.at = Vec3(pos(rng), pos(rng), 0);
    return AddElement{e};
  }
  const int i = static_cast<int>(rng() % static_cast<unsigned>(n));
  Element e = d.elements[static_cast<std::size_t>(i)];
  switch (kind) {
    case 1:
      e.at = Vec3(pos(rng), pos(rng), 0);
      return SetElement{i, e};
    case 2:
      e.rotation = 6 * unit(rng) - 3;
      e.scale = Vec2(0.5 + unit(rng), 0.5 + unit(rng));
      return SetElement{i, e};
    case 3:
      return DeleteElement{i};
    default:
      return SetDecay{1e-4 + 1e-3 * unit(rng)};
  }
}

TEST(StudioHistory, TwoHundredRandomActionsUndoAndRedoByteForByte) {
  Design d = loadDesign(test::studioDesign("plane_topology.json"));
  const std::string original = designToText(d);
  History history(original);
  std::vector<std::string> texts = {original};
  std::mt19937 rng(15);
  for (int step = 0; step < 200; ++step) {
    const Action a = randomAction(d, rng);
    d = applyAction(d, a);
    texts.push_back(designToText(d));
    history.push(texts.back(), describe(d, a));
    // One step back is exactly the previous text, one forward the new one.
    ASSERT_EQ(history.undo(), texts[texts.size() - 2]) << "step " << step;
    ASSERT_EQ(history.redo(), texts.back()) << "step " << step;
  }
  EXPECT_EQ(history.size(), texts.size());
  for (std::size_t k = texts.size() - 1; k-- > 0;) ASSERT_EQ(history.undo(), texts[k]);
  EXPECT_FALSE(history.canUndo());
  EXPECT_EQ(history.current(), original);
  for (std::size_t k = 1; k < texts.size(); ++k) ASSERT_EQ(history.redo(), texts[k]);
  EXPECT_FALSE(history.canRedo());
  EXPECT_EQ(history.current(), texts.back());
  // And the restored text is a document that parses back to the same text.
  EXPECT_EQ(designToText(parseDesign(history.current())), texts.back());
}

TEST(StudioHistory, AGestureIsOneStepAndAPushDropsTheRedoEntries) {
  History history("a");
  history.push("b", "first");
  history.beginGesture();
  for (int k = 0; k < 30; ++k) history.push("move " + std::to_string(k), "drag");
  history.endGesture();
  EXPECT_EQ(history.size(), 3u);
  EXPECT_EQ(history.current(), "move 29");
  EXPECT_EQ(history.undoLabel(), "drag");
  EXPECT_EQ(history.undo(), "b");
  EXPECT_EQ(history.redoLabel(), "drag");
  history.push("c", "other");  // the drag's entry is gone
  EXPECT_FALSE(history.canRedo());
  EXPECT_EQ(history.size(), 3u);
  EXPECT_EQ(history.undo(), "b");
  // The same text twice is one entry.
  history.push("b", "nothing");
  EXPECT_TRUE(history.canRedo());
  EXPECT_THROW(History("x").undo(), std::logic_error);
}

TEST(StudioHistory, CapacityDropsTheOldestSteps) {
  History history("0", 5);
  for (int k = 1; k <= 12; ++k) history.push(std::to_string(k), "step");
  EXPECT_EQ(history.size(), 6u);
  int undone = 0;
  while (history.canUndo()) {
    history.undo();
    ++undone;
  }
  EXPECT_EQ(undone, 5);
  EXPECT_EQ(history.current(), "7");
}

}  // namespace
}  // namespace vfd::studio
