#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <memory>
#include <numbers>
#include <random>

#include "core/edit_fixtures.hpp"
#include "vfd/core/analysis/poincare_index.hpp"
#include "vfd/core/analysis/singularities.hpp"
#include "vfd/core/editing/cancellation.hpp"
#include "vfd/core/editing/matrix_actions.hpp"
#include "vfd/core/field/elements.hpp"
#include "vfd/core/field/surface_basis.hpp"
#include "vfd/core/geodesics/polar_map.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/rotation.hpp"

namespace vfd {
namespace {

// The guarantees of a successful cancellation of singularities a and b.
void expectCancelled(const VectorField& before, const std::vector<Singularity>& sb, int a, int b,
                     const TopologicalEditResult& e) {
  ASSERT_TRUE(e.ok) << e.message;
  const std::vector<Singularity> sa = findSingularities(e.field);
  ASSERT_EQ(sa.size() + 2, sb.size());
  // Every other singularity keeps its type and position.
  for (int i = 0; i < static_cast<int>(sb.size()); ++i) {
    if (i == a || i == b) continue;
    const int j = nearestSingularity(sa, sb[i].position);
    ASSERT_GE(j, 0);
    EXPECT_EQ(sa[j].type, sb[i].type);
    EXPECT_NEAR((sa[j].position - sb[i].position).norm(), 0, 1e-12);
    EXPECT_FALSE(e.region.contains(sb[i].point.face));
  }
  // The pair is gone: no singularity left in the region.
  for (const auto& s : sa) EXPECT_FALSE(e.region.contains(s.point.face));
  // Outside the region's interior, every value is bit-for-bit the same.
  std::vector<char> changed(before.size(), 0);
  for (int v : e.changed_vertices) changed[v] = 1;
  EXPECT_EQ(e.changed_vertices, interiorVertices(before.mesh(), e.region));
  for (int v = 0; v < before.size(); ++v) {
    if (!changed[v]) {
      ASSERT_EQ(e.field.value(v), before.value(v)) << v;
    }
  }
}

struct Scene {
  VectorField field;
  std::vector<Singularity> sings;
  int find(SingularityType t) const {
    for (int i = 0; i < static_cast<int>(sings.size()); ++i)
      if (sings[i].type == t) return i;
    return -1;
  }
  int nearest(int index, const Vec3& p) const { return test::nearestOfIndex(sings, index, p); }
};

Scene scene(int cells, std::vector<test::LinearElement> elems, double decay) {
  Scene s{test::elementField(test::grid(64, cells), elems, decay), {}};
  s.sings = findSingularities(s.field);
  return s;
}

TEST(Cancellation, SourceSaddle) {
  // Source feeding a saddle along its incoming axis, plus a sink and a second
  // saddle that must survive.
  const Scene s = scene(64,
                        {{{20, 30}, test::sourceJ()},
                         {{34, 30}, Mat2(-test::saddleJ())},
                         {{50, 52}, test::sinkJ()},
                         {{12, 54}, test::saddleJ()}},
                        0.006);
  const int src = s.nearest(1, Vec3(20, 30, 0));
  ASSERT_GE(src, 0);
  const int sad = s.nearest(-1, s.sings[src].position);
  EXPECT_TRUE(hasConnectingOrbit(s.field, s.sings, src, sad));
  const TopologicalEditResult e = cancelPair(s.field, s.sings, src, sad);
  expectCancelled(s.field, s.sings, src, sad, e);
  // The source-making rotation of a near-source is small (curl ~ 0).
  EXPECT_EQ(e.rotation, sourceRotationAngle(s.sings[src].jacobian));
  EXPECT_LT(std::abs(e.rotation), 0.1);
  EXPECT_GT(e.region.size(), 20);
}

TEST(Cancellation, SinkSaddleByHalfTurn) {
  // The saddle's outgoing axis is horizontal: it drains into the sink.
  const Scene s = scene(64, {{{20, 30}, test::sinkJ()}, {{34, 30}, test::saddleJ()}}, 0.006);
  const int snk = s.nearest(1, Vec3(20, 30, 0)), sad = s.find(SingularityType::Saddle);
  ASSERT_EQ(s.sings[snk].type, SingularityType::Sink);
  ASSERT_GE(sad, 0);
  const TopologicalEditResult e = cancelPair(s.field, s.sings, sad, snk);
  expectCancelled(s.field, s.sings, snk, sad, e);
  EXPECT_EQ(e.rotation, sourceRotationAngle(s.sings[snk].jacobian));
  EXPECT_NEAR(std::abs(e.rotation), kPi, 0.01);  // a sink turns into a source by a half turn
}

// Fig. 10: a strong center next to a saddle has no connecting orbit; the
// quarter turn makes the center a source, which then cancels.
TEST(Cancellation, HighCurlCenterAndFocus) {
  for (const Mat2& J : {test::ccwCenterJ(3.0), test::focusJ(0.2, 3.0), test::focusJ(-0.3, -2.5)}) {
    const Scene s = scene(64, {{{22, 30}, J}, {{36, 31}, test::saddleJ()}}, 0.006);
    const int sad = s.find(SingularityType::Saddle);
    ASSERT_GE(sad, 0);
    const int plus = sad == 0 ? 1 : 0;
    ASSERT_EQ(s.sings.size(), 2u);
    const TopologicalEditResult e = cancelPair(s.field, s.sings, plus, sad);
    expectCancelled(s.field, s.sings, plus, sad, e);
    EXPECT_GT(std::abs(e.rotation), 0.5);
  }
}

TEST(Cancellation, AutomaticPartnerIsReported) {
  const Scene s = scene(
      64,
      {{{20, 30}, test::sourceJ()}, {{34, 30}, Mat2(-test::saddleJ())}, {{52, 12}, test::sinkJ()}},
      0.006);
  const int src = s.nearest(1, Vec3(20, 30, 0));
  const TopologicalEditResult e = cancelWithPartner(s.field, s.sings, src);
  ASSERT_TRUE(e.ok) << e.message;
  ASSERT_GE(e.partner, 0);
  EXPECT_EQ(s.sings[e.partner].index, -1);
  expectCancelled(s.field, s.sings, src, e.partner, e);
}

TEST(Cancellation, FailuresLeaveTheFieldAndSayWhy) {
  const Scene s = scene(32, {{{20, 30}, test::sourceJ()}, {{44, 34}, test::sinkJ()}}, 0.006);
  ASSERT_EQ(s.sings.size(), 2u);
  const TopologicalEditResult e = cancelPair(s.field, s.sings, 0, 1);
  EXPECT_FALSE(e.ok);
  EXPECT_NE(e.message.find("indices +1 and -1"), std::string::npos) << e.message;
  for (int v = 0; v < s.field.size(); ++v) ASSERT_EQ(e.field.value(v), s.field.value(v));
  EXPECT_THROW(cancelPair(s.field, s.sings, 0, 5), InvalidInputError);
  const TopologicalEditResult n = cancelWithPartner(s.field, s.sings, 0);
  EXPECT_FALSE(n.ok);
  EXPECT_NE(n.message.find("no singularity of index -1"), std::string::npos) << n.message;
}

// Pair cancellation on a curved mesh (rotations only, so no shared frame is
// needed): on an icosphere, a saddle and its nearest source cancel with the
// same guarantees as on the plane, and the index sum stays 2.
TEST(Cancellation, SaddleAndSourceOnASphere) {
  auto mesh = std::make_shared<const Mesh>(makeIcosphere(1.0, 4));
  const PolarMapper mapper(mesh);
  auto element = [&](ElementType t, const Vec3& p) {
    SurfaceElement e;
    e.at = closestSurfacePoint(*mesh, p.normalized());
    e.matrix = elementMatrix(t, 1.0);
    e.decay = 2.0;
    return e;
  };
  const VectorField field = surfaceDesignField(
      mapper,
      {element(ElementType::Source, Vec3(0, 0, 1)),
       element(ElementType::Saddle, Vec3(std::sin(0.6), 0, std::cos(0.6))),
       element(ElementType::Sink, Vec3(0, 0, -1)), element(ElementType::Source, Vec3(0, 1, 0.2))});
  const std::vector<Singularity> s = findSingularities(field);
  ASSERT_EQ(poincareIndices(field).index_sum, 2);
  int saddle = -1;
  for (int i = 0; i < static_cast<int>(s.size()); ++i)
    if (s[i].index == -1) saddle = i;
  ASSERT_GE(saddle, 0);
  const int source = test::nearestOfIndex(s, 1, s[saddle].position);
  ASSERT_EQ(s[source].type, SingularityType::Source);
  const TopologicalEditResult e = cancelPair(field, s, source, saddle);
  expectCancelled(field, s, source, saddle, e);
  EXPECT_GT(e.region.size(), 20);
  EXPECT_EQ(poincareIndices(e.field).index_sum, 2);
}

// Over 300 random designs, every saddle is cancelled with its nearest index +1
// singularity wherever a connecting orbit exists (after the source-making
// rotation). Every success must keep the guarantees; the success rate is
// reported and must be high.
TEST(Cancellation, RandomDesignsSuccessRate) {
  auto mesh = test::grid(64, 32);
  std::mt19937 rng(7);
  std::uniform_real_distribution<double> pos(8, 56), ang(0, 2 * kPi), k(0.5, 2);
  int with_orbit = 0, ok = 0, pairs = 0;
  for (int d = 0; d < 300; ++d) {
    std::vector<test::LinearElement> el;
    const int ne = 2 + static_cast<int>(rng() % 4);
    for (int i = 0; i < ne; ++i) {
      const Mat2 kinds[5] = {test::sourceJ(), test::sinkJ(), test::saddleJ(), test::ccwCenterJ(),
                             Mat2(-test::ccwCenterJ())};
      const int t = static_cast<int>(rng() % 5);
      const Mat2 R = rotationMatrix(ang(rng));
      el.push_back({{pos(rng), pos(rng)}, k(rng) * R * kinds[t] * R.transpose()});
    }
    const VectorField f = test::elementField(mesh, el, 0.004);
    const std::vector<Singularity> s = findSingularities(f);
    for (int i = 0; i < static_cast<int>(s.size()); ++i) {
      if (s[i].index != -1) continue;
      const int best = test::nearestOfIndex(s, 1, s[i].position);
      if (best < 0) continue;
      ++pairs;
      if (!hasConnectingOrbit(f, s, best, i)) continue;
      ++with_orbit;
      const TopologicalEditResult e = cancelPair(f, s, best, i);
      if (!e.ok) continue;
      ++ok;
      expectCancelled(f, s, best, i, e);
    }
  }
  const double rate = static_cast<double>(ok) / with_orbit;
  std::printf(
      "random designs: %d saddle/+1 pairs, %d with a connecting orbit, %d cancelled "
      "(%.1f%%)\n",
      pairs, with_orbit, ok, 100 * rate);
  RecordProperty("success_rate_percent", std::to_string(100 * rate));
  EXPECT_GT(with_orbit, 100);
  EXPECT_GE(rate, 0.85);
}

}  // namespace
}  // namespace vfd
