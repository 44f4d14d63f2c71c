// DesignFieldCache (issue 15: the studio's drags): a build that reuses the
// polar maps of unchanged elements and the smoothest factorisation gives the
// field of a build without the cache, bit for bit, through a sequence of
// drags, turns, additions and removals; and it computes maps only for the
// points it has not seen.
#include <gtest/gtest.h>

#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "vfd/core/document/design_field.hpp"
#include "vfd/core/document/design_field_cache.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/mesh/subdivision.hpp"

namespace vfd {
namespace {

// The designs an interactive session goes through: three elements, then the
// second dragged, the first turned, the second dragged back, a fourth added
// and the first removed. Positions are 3D points near the unit sphere.
std::vector<Design> dragSequence(Method method, std::optional<Transport> transport) {
  Design d;
  d.domain.kind = Domain::Kind::Mesh;
  d.method = method;
  d.transport = transport;
  auto element = [](ElementType t, const Vec3& at) {
    Element e;
    e.type = t;
    e.at = at;
    e.vector = Vec3(0, 0, 1);
    return e;
  };
  d.elements = {element(ElementType::Source, Vec3(1, 0.1, 0.2)),
                element(ElementType::Saddle, Vec3(-0.2, 1, 0.1)),
                element(ElementType::Regular, Vec3(0.1, -0.3, 1))};
  std::vector<Design> out{d};
  d.elements[1].at = Vec3(-0.25, 1, 0.15);
  out.push_back(d);
  d.elements[0].rotation = 0.7;
  d.elements[0].strength = 1.5;
  out.push_back(d);
  d.elements[1].at = Vec3(-0.2, 1, 0.1);
  out.push_back(d);
  d.elements.push_back(element(ElementType::Sink, Vec3(-1, -0.2, -0.1)));
  out.push_back(d);
  d.elements.erase(d.elements.begin());
  out.push_back(d);
  return out;
}

void expectSameFields(Method method, std::optional<Transport> transport, const char* name) {
  SCOPED_TRACE(name);
  const auto mesh = std::make_shared<const Mesh>(subdivide(makeIcosphere(1.0, 2), 1).mesh);
  DesignFieldCache cache;
  DesignFieldOptions cached;
  cached.cache = &cache;
  for (const Design& d : dragSequence(method, transport)) {
    const DesignedField plain = buildMeshDesignField(d, mesh);
    const DesignedField kept = buildMeshDesignField(d, mesh, cached);
    ASSERT_EQ(kept.field.values().size(), plain.field.values().size());
    for (int v = 0; v < mesh->numVertices(); ++v)
      ASSERT_EQ(kept.field.value(v), plain.field.value(v)) << "vertex " << v;
    EXPECT_EQ(kept.blend_dropped, plain.blend_dropped);
    EXPECT_EQ(kept.max_blend_angle, plain.max_blend_angle);
  }
  if (method == Method::Paper) {
    // 3 maps, then 1 (the drag), 0 (the turn), 1 (back), 1 (the sink), 0.
    EXPECT_EQ(cache.mapsComputed(), 6);
    EXPECT_EQ(cache.mapsReused(), 2 + 3 + 2 + 3 + 3);
  } else {
    EXPECT_EQ(cache.mapsComputed(), 0);
  }
}

TEST(DesignFieldCache, PaperShortestPathFieldsAreTheUncachedOnes) {
  expectSameFields(Method::Paper, std::nullopt, "paper, shortest_path");
}

TEST(DesignFieldCache, PaperVectorHeatFieldsAreTheUncachedOnes) {
  expectSameFields(Method::Paper, Transport::VectorHeat, "paper, vector_heat");
}

TEST(DesignFieldCache, SmoothestFieldsAreTheUncachedOnes) {
  expectSameFields(Method::Smoothest, std::nullopt, "smoothest");
}

// A different mesh replaces what was kept (the maps are of the old mesh).
TEST(DesignFieldCache, AnotherMeshStartsAfresh) {
  const auto a = std::make_shared<const Mesh>(makeIcosphere(1.0, 2));
  const auto b = std::make_shared<const Mesh>(makeIcosphere(1.0, 3));
  DesignFieldCache cache;
  DesignFieldOptions cached;
  cached.cache = &cache;
  const Design d = dragSequence(Method::Paper, std::nullopt).front();
  buildMeshDesignField(d, a, cached);
  const DesignedField on_b = buildMeshDesignField(d, b, cached);
  EXPECT_EQ(cache.mapsComputed(), 6);
  EXPECT_EQ(cache.mapsReused(), 0);
  const DesignedField plain = buildMeshDesignField(d, b);
  for (int v = 0; v < b->numVertices(); ++v) ASSERT_EQ(on_b.field.value(v), plain.field.value(v));
}

}  // namespace
}  // namespace vfd
