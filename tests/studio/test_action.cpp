// Actions (studio/action.hpp): each changes exactly what it names and the
// document's own checks refuse what the command line would refuse.
#include <gtest/gtest.h>

#include <string>

#include "studio_fixtures.hpp"
#include "vfd/core/document/design_io.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/studio/action.hpp"

namespace vfd::studio {
namespace {

Design topology() {
  return loadDesign(test::studioDesign("plane_topology.json"));
}

TEST(StudioAction, AddAppendsTheElementAndLeavesTheRest) {
  const Design d = topology();
  Element e;
  e.type = ElementType::Sink;
  e.at = Vec3(100, 400, 0);
  const Design after = applyAction(d, AddElement{e});
  ASSERT_EQ(after.elements.size(), 6u);
  EXPECT_EQ(after.elements[5].type, ElementType::Sink);
  EXPECT_EQ(after.elements[5].at, Vec3(100, 400, 0));
  // The first five are the same document text as before.
  Design first_five = after;
  first_five.elements.pop_back();
  EXPECT_EQ(designToText(first_five), designToText(d));
  EXPECT_EQ(describe(d, AddElement{e}), "add sink");
}

TEST(StudioAction, SetDeleteAndEditsChangeOnlyTheirTarget) {
  const Design d = topology();
  Element moved = d.elements[1];
  moved.at = Vec3(300, 200, 0);
  moved.rotation = 0.5;
  const Design set = applyAction(d, SetElement{1, moved});
  EXPECT_EQ(set.elements[1].at, Vec3(300, 200, 0));
  EXPECT_DOUBLE_EQ(set.elements[1].rotation, 0.5);
  EXPECT_EQ(set.elements[0].at, d.elements[0].at);
  EXPECT_EQ(describe(d, SetElement{1, moved}), "change saddle 1");

  const Design deleted = applyAction(d, DeleteElement{0});
  ASSERT_EQ(deleted.elements.size(), 4u);
  EXPECT_EQ(deleted.elements[0].type, ElementType::Saddle);
  EXPECT_EQ(describe(d, DeleteElement{0}), "delete source 0");

  Edit cancel;
  cancel.op = Edit::Op::Cancel;
  cancel.singularities = {Vec3(239.3, 262.4, 0), Vec3(385.1, 240.8, 0)};
  const Design edited = applyAction(d, AddEdit{cancel});
  ASSERT_EQ(edited.edits.size(), 1u);
  EXPECT_EQ(edited.edits[0].op, Edit::Op::Cancel);
  EXPECT_EQ(applyAction(edited, RemoveEdit{0}).edits.size(), 0u);
  EXPECT_EQ(designToText(applyAction(edited, RemoveEdit{0})), designToText(d));

  const Design decayed = applyAction(d, SetDecay{0.001});
  EXPECT_EQ(decayed.decay, 0.001);
  EXPECT_FALSE(applyAction(d, SetDecay{std::nullopt}).decay.has_value());
}

TEST(StudioAction, RefusesWhatTheDocumentRefuses) {
  const Design d = topology();
  Element outside = d.elements[0];
  outside.at = Vec3(600, 10, 0);
  try {
    applyAction(d, SetElement{0, outside});
    FAIL() << "an element outside the plane was accepted";
  } catch (const EditError& e) {
    const std::string m = e.what();
    EXPECT_NE(m.find("elements[0]"), std::string::npos) << m;
    EXPECT_NE(m.find("outside"), std::string::npos) << m;
  }
  Element weak = d.elements[0];
  weak.strength = -1;
  try {
    applyAction(d, SetElement{0, weak});
    FAIL() << "a negative strength was accepted";
  } catch (const EditError& e) {
    EXPECT_NE(std::string(e.what()).find("elements[0].strength"), std::string::npos) << e.what();
  }
  EXPECT_THROW(applyAction(d, DeleteElement{5}), EditError);
  EXPECT_THROW(applyAction(d, SetElement{-1, weak}), EditError);
  EXPECT_THROW(applyAction(d, RemoveEdit{0}), EditError);
  EXPECT_THROW(applyAction(d, SetDecay{0.0}), EditError);
}

}  // namespace
}  // namespace vfd::studio
