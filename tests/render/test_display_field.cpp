// The field flow pictures draw (render/display_field.hpp): unit vertex values
// in the field's directions, zeros kept, on the same mesh, and no underflow
// for the tiny values a design's decay gives far from its elements.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>
#include <vector>

#include "vfd/core/mesh/generators.hpp"
#include "vfd/render/display_field.hpp"

namespace vfd {
namespace {

TEST(DisplayField, UnitValuesInTheSameDirectionsZerosKept) {
  auto mesh = std::make_shared<const Mesh>(makePlaneGrid(2, 1, 2, 1));
  ASSERT_EQ(mesh->numVertices(), 6);
  const std::vector<Vec2> values = {{3, 4},           {0, 0},  {-2e-200, 0},
                                    {1e-160, 1e-160}, {0, -7}, {1e150, 1e150}};
  const VectorField field(mesh, values);
  const VectorField shown = displayField(field);
  EXPECT_EQ(&shown.mesh(), &field.mesh());
  ASSERT_EQ(shown.size(), 6);
  EXPECT_EQ(shown.value(0), Vec2(0.6, 0.8));
  EXPECT_EQ(shown.value(1), Vec2(0, 0));
  EXPECT_EQ(shown.value(2), Vec2(-1, 0));
  EXPECT_EQ(shown.value(4), Vec2(0, -1));
  for (int v : {3, 5}) {
    EXPECT_NEAR(shown.value(v).x(), std::sqrt(0.5), 1e-15);
    EXPECT_NEAR(shown.value(v).y(), std::sqrt(0.5), 1e-15);
  }
  EXPECT_EQ(field.value(0), Vec2(3, 4));  // the input is not changed
}

}  // namespace
}  // namespace vfd
