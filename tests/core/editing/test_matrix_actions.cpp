#include <gtest/gtest.h>

#include <numbers>
#include <random>

#include "core/edit_fixtures.hpp"
#include "vfd/core/analysis/poincare_index.hpp"
#include "vfd/core/document/edits.hpp"
#include "vfd/core/editing/matrix_actions.hpp"
#include "vfd/core/editing/region.hpp"
#include "vfd/core/field/elements.hpp"
#include "vfd/core/field/face_quantities.hpp"
#include "vfd/core/field/surface_basis.hpp"
#include "vfd/core/geodesics/polar_map.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/core/utilities/rotation.hpp"

namespace vfd {
namespace {

using test::LinearElement;

VectorField busyField(std::shared_ptr<const Mesh> mesh) {
  return test::elementField(mesh,
                            {{{20, 20}, test::sourceJ()},
                             {{44, 24}, test::saddleJ()},
                             {{30, 44}, test::ccwCenterJ()},
                             {{50, 50}, test::focusJ(-0.3, 1.0)}},
                            0.004);
}

TEST(MatrixActions, MatricesMatchThePaper) {
  EXPECT_TRUE(rotationMatrix(0).isApprox(Mat2::Identity()));
  const Mat2 F0 = paperReflectionMatrix(0);
  EXPECT_EQ(F0(0, 0), 1.0);
  EXPECT_EQ(F0(1, 1), -1.0);
  EXPECT_EQ(F0(0, 1), 0.0);
  for (double t : {0.3, 1.2, -2.5}) {
    const Mat2 F = paperReflectionMatrix(t);
    EXPECT_NEAR((F * F - Mat2::Identity()).norm(), 0, 1e-15);
    EXPECT_NEAR(F.determinant(), -1.0, 1e-15);
    // F_theta fixes the line at angle -theta/2 and negates its normal.
    const Vec2 axis(std::cos(-t / 2), std::sin(-t / 2));
    EXPECT_NEAR((F * axis - axis).norm(), 0, 1e-15);
    EXPECT_NEAR((F * Vec2(-axis.y(), axis.x()) + Vec2(-axis.y(), axis.x())).norm(), 0, 1e-15);
    EXPECT_NEAR(rotationMatrix(t).determinant(), 1.0, 1e-15);
  }
  // mirrorMatrix(axis) fixes the line at +axis.
  const double a = 0.7;
  const Vec2 d(std::cos(a), std::sin(a));
  EXPECT_NEAR((mirrorMatrix(a) * d - d).norm(), 0, 1e-15);
}

// Document conventions on a plane (frames e1 = +x, e2 = -y): a quarter turn
// takes a rightward vector to an upward one on screen; the mirror with axis
// pi/2 (vertical line) flips left and right.
TEST(MatrixActions, DocumentConventionsOnThePlane) {
  auto mesh = test::grid(4, 2);
  VectorField field(mesh, std::vector<Vec2>(mesh->numVertices(), Vec2(1, 0)));
  const FaceRegion all = regionFromSpec(*mesh, RegionSpec{});
  const VectorField r = rotateField(field, kPi / 2, all);
  const Vec3 up = r.valueWorld(0);
  EXPECT_NEAR(up.x(), 0, 1e-15);
  EXPECT_NEAR(up.y(), -1, 1e-15);  // y down: up on screen is -y
  const VectorField m = reflectField(field, kPi / 2, all);
  EXPECT_NEAR(m.valueWorld(0).x(), -1, 1e-15);
  // axis 0 (horizontal): a downward vector becomes an upward one.
  VectorField down(mesh, std::vector<Vec2>(mesh->numVertices(), Vec2(0, -1)));  // frame -y = down
  EXPECT_NEAR(reflectField(down, 0.0, all).valueWorld(0).y(), -1, 1e-15);
}

TEST(MatrixActions, RotationKeepsEquationSixAndSingularities) {
  auto mesh = test::grid(64, 32);
  const VectorField field = busyField(mesh);
  const auto before = poincareIndices(field);
  ASSERT_GE(before.singular_faces.size(), 3u);
  const FaceRegion all = regionFromSpec(*mesh, RegionSpec{});
  for (double theta : {0.4, kPi / 2, 2.9, -1.3}) {
    const VectorField rot = rotateField(field, theta, all);
    for (int f = 0; f < mesh->numFaces(); ++f) {
      const FaceDivCurl a = faceDivCurl(field, f), b = faceDivCurl(rot, f);
      const double s = a.divergence * a.divergence + a.curl * a.curl;
      EXPECT_NEAR(b.divergence * b.divergence + b.curl * b.curl, s, 1e-12 * std::max(1.0, s));
    }
    const auto after = poincareIndices(rot);
    ASSERT_EQ(after.singular_faces, before.singular_faces);
    for (int f : before.singular_faces) {
      EXPECT_EQ(after.face_index[f], before.face_index[f]);
      EXPECT_NEAR((test::faceZero(rot, f) - test::faceZero(field, f)).norm(), 0, 1e-10);
    }
  }
}

TEST(MatrixActions, ReflectionNegatesIndicesAndKeepsPositions) {
  auto mesh = test::grid(64, 32);
  const VectorField field = busyField(mesh);
  const auto before = poincareIndices(field);
  const FaceRegion all = regionFromSpec(*mesh, RegionSpec{});
  for (double axis : {0.0, 0.8, kPi / 2}) {
    const VectorField ref = reflectField(field, axis, all);
    const auto after = poincareIndices(ref);
    ASSERT_EQ(after.singular_faces, before.singular_faces);
    EXPECT_EQ(after.index_sum, -before.index_sum);
    for (int f : before.singular_faces) {
      EXPECT_EQ(after.face_index[f], -before.face_index[f]);
      EXPECT_NEAR((test::faceZero(ref, f) - test::faceZero(field, f)).norm(), 0, 1e-10);
    }
  }
}

// The +1 singularity rotated by sourceRotationAngle has zero curl and positive
// divergence: a center becomes a source, a sink too (by pi).
TEST(MatrixActions, SourceRotationAngle) {
  for (const Mat2& J : {test::ccwCenterJ(2), test::sinkJ(), test::focusJ(-0.2, 3.0),
                        test::focusJ(0.5, -1.0), test::sourceJ()}) {
    const Mat2 K = rotationMatrix(sourceRotationAngle(J)) * J;
    EXPECT_NEAR(K(1, 0) - K(0, 1), 0, 1e-12);
    EXPECT_GT(K.trace(), 0);
    EXPECT_GT(K.determinant(), 0);
  }
  EXPECT_NEAR(std::abs(sourceRotationAngle(test::sinkJ())), kPi, 1e-15);
  EXPECT_EQ(sourceRotationAngle(test::sourceJ()), 0.0);
}

TEST(MatrixActions, RegionActionChangesOnlyTheRegion) {
  auto mesh = test::grid(64, 32);
  const VectorField field = busyField(mesh);
  RegionSpec disk;
  disk.kind = RegionSpec::Kind::Disk;
  disk.center = Vec3(30, 44, 0);
  disk.radius = 12;
  const FaceRegion region = regionFromSpec(*mesh, disk);
  const auto verts = regionVertices(*mesh, region);
  std::vector<char> in(mesh->numVertices(), 0);
  for (int v : verts) in[v] = 1;
  const VectorField rot = rotateField(field, 1.0, region);
  int changed = 0;
  for (int v = 0; v < mesh->numVertices(); ++v) {
    if (in[v]) {
      changed += rot.value(v) != field.value(v);
    } else {
      EXPECT_EQ(rot.value(v), field.value(v)) << v;  // bit for bit
    }
  }
  EXPECT_GT(changed, 0);
  // The center inside keeps its face, index and position.
  const auto before = poincareIndices(field), after = poincareIndices(rot);
  int inside = 0;
  for (int f : before.singular_faces) {
    if (!region.contains(f)) continue;
    bool face_inside = true;
    for (int c = 0; c < 3; ++c) face_inside = face_inside && in[mesh->face(f)[c]];
    if (!face_inside) continue;
    ++inside;
    EXPECT_EQ(after.face_index[f], before.face_index[f]);
    EXPECT_NEAR((test::faceZero(rot, f) - test::faceZero(field, f)).norm(), 0, 1e-10);
  }
  EXPECT_EQ(inside, 1);
}

// On a sphere a disk region is mirrored in a frame transported from its
// center: the source inside becomes index -1 (det F = -1) next to where it
// was, everything outside the region's vertices is untouched, the mirror is
// an involution, and the index sum stays the Euler characteristic.
TEST(MatrixActions, RegionReflectionOnASphereUsesATransportedFrame) {
  auto mesh = std::make_shared<const Mesh>(makeIcosphere(1.0, 4));
  const PolarMapper mapper(mesh);
  SurfaceElement e;
  e.at = closestSurfacePoint(*mesh, Vec3(0, 0, 1));
  e.matrix = elementMatrix(ElementType::Source, 1.0);
  e.decay = 0.5;
  const VectorField field = surfaceDesignField(mapper, {e});
  RegionSpec disk;
  disk.kind = RegionSpec::Kind::Disk;
  disk.center = Vec3(0, 0, 1);
  disk.radius = 0.6;
  const FaceRegion region = regionFromSpec(*mesh, disk);
  ASSERT_TRUE(regionTopology(*mesh, region).simplyConnected());
  const VectorField ref = reflectField(field, 0.3, region);

  std::vector<char> in_region(mesh->numVertices(), 0);
  for (int v : regionVertices(*mesh, region)) in_region[v] = 1;
  int changed = 0;
  for (int v = 0; v < mesh->numVertices(); ++v) {
    if (!in_region[v]) {
      ASSERT_EQ(ref.value(v), field.value(v)) << v;
    } else {
      EXPECT_NEAR(ref.value(v).norm(), field.value(v).norm(), 1e-12);
      changed += ref.value(v) != field.value(v);
    }
  }
  EXPECT_GT(changed, 50);
  const VectorField back = reflectField(ref, 0.3, region);
  for (int v = 0; v < mesh->numVertices(); ++v)
    ASSERT_NEAR((back.value(v) - field.value(v)).norm(), 0, 1e-12) << v;

  const PoincareIndexResult before = poincareIndices(field);
  const PoincareIndexResult after = poincareIndices(ref);
  EXPECT_EQ(before.index_sum, 2);
  EXPECT_EQ(after.index_sum, 2);
  // Faces well inside the region (every vertex interior): indices negated.
  std::vector<char> interior(mesh->numVertices(), 0);
  for (int v : interiorVertices(*mesh, region)) interior[v] = 1;
  int sum_before = 0, sum_after = 0, saddles = 0;
  for (int f : region.faces()) {
    const auto& t = mesh->face(f);
    if (!interior[t[0]] || !interior[t[1]] || !interior[t[2]]) continue;
    sum_before += before.face_index[f];
    sum_after += after.face_index[f];
    if (after.face_index[f] == -1) {
      ++saddles;
      const Vec3 c = SurfacePoint{f}.position(*mesh);
      EXPECT_LT((c - e.at.position(*mesh)).norm(), 2.0 * mesh->meanEdgeLength());
    }
  }
  EXPECT_EQ(sum_before, 1);
  EXPECT_EQ(sum_after, -1);
  EXPECT_EQ(saddles, 1);

  // As a design edit: a disk works, the whole sphere is refused and says why.
  Edit edit;
  edit.op = Edit::Op::Reflect;
  edit.axis = 0.3;
  edit.region = disk;
  const AppliedEdits ok = applyEdit(field, edit, 0);
  ASSERT_TRUE(ok.results[0].ok) << ok.results[0].message;
  for (int v = 0; v < mesh->numVertices(); ++v) ASSERT_EQ(ok.field.value(v), ref.value(v));
  edit.region = RegionSpec{};
  const AppliedEdits whole = applyEdit(field, edit, 3);
  EXPECT_FALSE(whole.results[0].ok);
  EXPECT_NE(whole.results[0].message.find("edits[3] (reflect)"), std::string::npos);
  EXPECT_NE(whole.results[0].message.find("disk"), std::string::npos) << whole.results[0].message;
  for (int v = 0; v < mesh->numVertices(); ++v) ASSERT_EQ(whole.field.value(v), field.value(v));
}

TEST(MatrixActions, MirrorsOnAClosedSurfaceNeedADiskRegion) {
  std::vector<Vec3> pos{{0, 0, 0}, {1, 0, 0}, {0, 1, 0}, {0, 0, 1}};
  std::vector<Eigen::Vector3i> tri{{0, 2, 1}, {0, 1, 3}, {0, 3, 2}, {1, 2, 3}};
  auto tet = std::make_shared<const Mesh>(pos, tri);
  VectorField field(tet, std::vector<Vec2>(4, Vec2(1, 0)));
  const FaceRegion all = regionFromSpec(*tet, RegionSpec{});
  EXPECT_THROW(reflectField(field, 0.0, all), InvalidInputError);
  // Rotation works on surfaces: each value turns in its own tangent plane.
  const VectorField r = rotateField(field, kPi / 2, all);
  for (int v = 0; v < 4; ++v) EXPECT_NEAR((r.value(v) - Vec2(0, 1)).norm(), 0, 1e-15);
  EXPECT_THROW(applyMatrix(field, Mat2::Identity(), {7}), InvalidInputError);
}

}  // namespace
}  // namespace vfd
