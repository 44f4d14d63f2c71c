// Movement keeps the Conley class (paper §5.3; issue #14 item 4): a source or
// sink moved along its own trajectory arrives at the target as a singularity
// of the same stability, preferably of the same linear type.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstdio>
#include <numbers>
#include <random>
#include <string>
#include <vector>

#include "core/edit_fixtures.hpp"
#include "vfd/core/analysis/separatrices.hpp"
#include "vfd/core/analysis/singularities.hpp"
#include "vfd/core/document/design_field.hpp"
#include "vfd/core/editing/movement.hpp"
#include "vfd/core/editing/region.hpp"

namespace vfd {
namespace {

TEST(ConleyClass, NodesAndFociOfOneStabilityShareAClass) {
  EXPECT_EQ(conleyClass(SingularityType::Source), ConleyClass::Repeller);
  EXPECT_EQ(conleyClass(SingularityType::RepellingFocus), ConleyClass::Repeller);
  EXPECT_EQ(conleyClass(SingularityType::Sink), ConleyClass::Attractor);
  EXPECT_EQ(conleyClass(SingularityType::AttractingFocus), ConleyClass::Attractor);
  EXPECT_EQ(conleyClass(SingularityType::Saddle), ConleyClass::Saddle);
  EXPECT_EQ(conleyClass(SingularityType::CwCenter), ConleyClass::Rotation);
  EXPECT_EQ(conleyClass(SingularityType::CcwCenter), ConleyClass::Rotation);
  EXPECT_EQ(conleyClass(SingularityType::Degenerate), ConleyClass::Degenerate);
  EXPECT_STREQ(toString(ConleyClass::Repeller), "repeller");
}

// Uniform in [lo, hi) from the 53 high bits (the same numbers with every
// standard library, unlike std::uniform_real_distribution).
double uniform(std::mt19937_64& rng, double lo, double hi) {
  return lo + (hi - lo) * static_cast<double>(rng() >> 11) * 0x1.0p-53;
}

struct Case {
  Design design;
  Vec3 start;  // the element position
  double direction = 0;
};

// The cases of the planning session's mv.py: a 512^2 plane at resolution 128,
// a source or sink of random strength (0.5-2), rotation and anisotropic scale
// (0.5-2 per axis) at a random point of [150, 360]^2, and an element of the
// opposite stability at least 150 px away.
Case randomCase(std::mt19937_64& rng) {
  Case c;
  c.design.domain.kind = Domain::Kind::Plane;
  c.design.domain.size = Vec2(512, 512);
  c.design.domain.resolution = 128;
  Element e;
  e.type = rng() % 2 ? ElementType::Source : ElementType::Sink;
  e.at = Vec3(uniform(rng, 150, 360), uniform(rng, 150, 360), 0);
  e.strength = uniform(rng, 0.5, 2);
  e.rotation = uniform(rng, -3, 3);
  e.scale = Vec2(uniform(rng, 0.5, 2), uniform(rng, 0.5, 2));
  Element other;
  other.type = e.type == ElementType::Source ? ElementType::Sink : ElementType::Source;
  do {
    other.at = Vec3(uniform(rng, 40, 470), uniform(rng, 40, 470), 0);
  } while ((other.at - e.at).norm() < 150);
  c.design.elements = {e, other};
  c.start = e.at;
  c.direction = uniform(rng, 0, 2 * std::numbers::pi);
  return c;
}

struct Outcome {
  bool ok = false;
  bool exact_type = false;
};

// Moves the case's singularity 30 px along its own trajectory (from 0.5 mean
// edge lengths off it in the case's direction, forward from a source and
// backward into a sink) and checks every guarantee of a successful move.
Outcome moveAlongTrajectory(const Case& c, const VectorField& field, const MoveOptions& options) {
  Outcome out;
  const Mesh& m = field.mesh();
  const std::vector<Singularity> sb = findSingularities(field);
  const int which = test::nearestOfIndex(sb, 1, c.start);
  EXPECT_GE(which, 0);
  if (which < 0) return out;
  const Singularity& s = sb[which];
  const bool repeller = conleyClass(s.type) == ConleyClass::Repeller;
  EXPECT_TRUE(repeller || conleyClass(s.type) == ConleyClass::Attractor) << toString(s.type);
  const Vec3 off =
      s.position + 0.5 * m.meanEdgeLength() * Vec3(std::cos(c.direction), std::sin(c.direction), 0);
  const int f0 = locatePlanarFace(m, off);
  EXPECT_GE(f0, 0);
  if (f0 < 0) return out;
  TraceOptions trace;
  trace.max_length = 30.0;
  const StreamlineTracer tracer(field, sb, trace);
  const Trajectory along =
      tracer.trace(f0, m.faceFrame(f0).toLocal(off - m.position(m.face(f0)[0])), repeller, which);
  EXPECT_FALSE(along.points.empty());
  if (along.points.empty()) return out;
  const Vec3 target = along.points.back();

  const TopologicalEditResult e = moveSingularity(field, sb, which, target, options);
  if (!e.ok) return out;
  out.ok = true;
  // Outside the changed vertices the field is bit-for-bit the input's.
  std::vector<char> changed(field.size(), 0);
  for (int v : e.changed_vertices) changed[v] = 1;
  int differing = 0;
  for (int v = 0; v < field.size(); ++v)
    if (!changed[v] && !(e.field.value(v) == field.value(v))) ++differing;
  EXPECT_EQ(differing, 0);
  // At the target exactly one singularity, of the original Conley class, and
  // arrived_as says when its linear type differs.
  const std::vector<Singularity> sa = findSingularities(e.field);
  EXPECT_EQ(sa.size(), sb.size());
  const int T = locatePlanarFace(m, target);
  int in_t = 0;
  for (const Singularity& x : sa) {
    if (x.point.face != T) continue;
    ++in_t;
    EXPECT_EQ(conleyClass(x.type), conleyClass(s.type)) << toString(x.type);
    EXPECT_EQ(x.index, 1);
    const Vec3 b = barycentricOf(m, T, m.faceFrame(T).toLocal(target - m.position(m.face(T)[0])));
    if (b.minCoeff() >= options.target_margin) {
      EXPECT_NEAR((x.position - target).norm(), 0, 1e-9);
    } else {
      EXPECT_LE((x.position - target).norm(), 2 * options.target_margin * m.meanEdgeLength());
    }
    out.exact_type = x.type == s.type;
    if (out.exact_type) {
      EXPECT_FALSE(e.arrived_as.has_value());
    } else {
      EXPECT_TRUE(e.arrived_as.has_value() && *e.arrived_as == x.type);
    }
  }
  EXPECT_EQ(in_t, 1);
  // Every other singularity keeps its face and position.
  for (int i = 0; i < static_cast<int>(sb.size()); ++i) {
    if (i == which) continue;
    bool kept = false;
    for (const Singularity& x : sa)
      kept = kept || (x.point.face == sb[i].point.face && x.type == sb[i].type &&
                      (x.position - sb[i].position).norm() <= 1e-12);
    EXPECT_TRUE(kept) << toString(sb[i].type) << " at " << sb[i].position.transpose();
  }
  return out;
}

// The test: at least 95 % of random moves along the trajectory
// succeed, and each leaves a singularity of the same stability at the target.
// keep_type = true (the former behaviour, exact type required) runs on the
// same cases for comparison.
TEST(MovementConleyClass, PlanarMovesAlongTheTrajectorySucceed) {
  constexpr int kCases = 120;
  std::mt19937_64 rng(14);
  int ok = 0, exact = 0, ok_strict = 0;
  MoveOptions strict;
  strict.keep_type = true;
  for (int i = 0; i < kCases; ++i) {
    const Case c = randomCase(rng);
    SCOPED_TRACE(testing::Message()
                 << "case " << i << ": " << toString(c.design.elements[0].type) << " at "
                 << c.start.transpose() << ", strength " << c.design.elements[0].strength
                 << ", rotation " << c.design.elements[0].rotation << ", scale "
                 << c.design.elements[0].scale.transpose() << ", direction " << c.direction);
    const DesignedField d = buildDesignField(c.design);  // both options move on the same field
    const Outcome a = moveAlongTrajectory(c, d.field, MoveOptions{});
    ok += a.ok;
    exact += a.ok && a.exact_type;
    const Outcome b = moveAlongTrajectory(c, d.field, strict);
    ok_strict += b.ok;
    // keep_type only ever refuses more.
    EXPECT_TRUE(a.ok || !b.ok);
    if (b.ok) {
      EXPECT_TRUE(b.exact_type);
    }
  }
  std::printf(
      "[ movement ] %d of %d moves along the trajectory succeed (%.1f %%), %d of them as the "
      "original type; keep_type: %d of %d (%.1f %%)\n",
      ok, kCases, 100.0 * ok / kCases, exact, ok_strict, kCases, 100.0 * ok_strict / kCases);
  EXPECT_GE(ok, static_cast<int>(std::ceil(0.95 * kCases)));
  EXPECT_GE(exact, static_cast<int>(std::ceil(0.9 * ok)));
}

}  // namespace
}  // namespace vfd
