#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <random>

#include "core/linear_field.hpp"
#include "vfd/core/field/sample_grid.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/utilities/errors.hpp"

namespace vfd {
namespace {

using test::linearField;

// Document vector of that field at document point (x, y).
Vec2 docLinear(const Mat2& a, const Vec2& b, double x, double y) {
  const Vec2 v = a * Vec2(x, -y) + b;
  return {v.x(), -v.y()};
}

const Mat2 kA = (Mat2() << 0.3, -0.7, 0.5, 0.1).finished();
const Vec2 kB(0.2, -0.4);

TEST(SampleGrid, GridMeshSamplesTheLinearFieldExactly) {
  auto mesh = std::make_shared<const Mesh>(makePlaneGrid(64, 48, 16, 12));
  const VectorField f = linearField(mesh, kA, kB);
  EXPECT_TRUE(PlanarLocator(*mesh).isGrid());
  const FieldGrid g = sampleFieldGrid(f, 64, 48);
  ASSERT_EQ(g.width, 64);
  ASSERT_EQ(g.height, 48);
  for (int j = 0; j < 48; ++j)
    for (int i = 0; i < 64; ++i) {
      ASSERT_TRUE(g.valid[j * 64 + i]);
      const Vec2 e = docLinear(kA, kB, i + 0.5, j + 0.5);
      ASSERT_NEAR(g.at(i, j).x(), e.x(), 1e-5);
      ASSERT_NEAR(g.at(i, j).y(), e.y(), 1e-5);
    }
  // Half the resolution: pixels cover 2 x 2 units, vectors are scaled by 1/2.
  const FieldGrid h = sampleFieldGrid(f, 32, 24);
  const Vec2 e = docLinear(kA, kB, 2 * 5 + 1, 2 * 7 + 1) * 0.5;
  EXPECT_NEAR(h.at(5, 7).x(), e.x(), 1e-5);
  EXPECT_NEAR(h.at(5, 7).y(), e.y(), 1e-5);
}

// A mesh that is not in makePlaneGrid's layout (faces shuffled) goes through
// the uniform face index and gives the same samples; threads change nothing.
TEST(SampleGrid, GeneralMeshAndThreadsGiveTheSameSamples) {
  const Mesh grid = makePlaneGrid(64, 48, 16, 12);
  std::vector<Eigen::Vector3i> tris = grid.faces();
  std::mt19937 rng(4);
  std::shuffle(tris.begin(), tris.end(), rng);
  auto mesh = std::make_shared<const Mesh>(grid.positions(), tris);
  EXPECT_FALSE(PlanarLocator(*mesh).isGrid());
  const VectorField f = linearField(mesh, kA, kB);
  SampleGridOptions one;
  one.threads = 1;
  SampleGridOptions two;
  two.threads = 2;
  const FieldGrid a = sampleFieldGrid(f, 64, 48, one);
  const FieldGrid b = sampleFieldGrid(f, 64, 48, two);
  for (int j = 0; j < 48; ++j)
    for (int i = 0; i < 64; ++i) {
      ASSERT_TRUE(a.valid[j * 64 + i]);
      ASSERT_EQ(a.at(i, j), b.at(i, j));
      const Vec2 e = docLinear(kA, kB, i + 0.5, j + 0.5);
      ASSERT_NEAR(a.at(i, j).x(), e.x(), 1e-5);
      ASSERT_NEAR(a.at(i, j).y(), e.y(), 1e-5);
    }
}

// Each sample is VectorField::evaluateWorld at the pixel centre, scaled to
// pixels, bit for bit (the sampler keeps a face's corner values from pixel to
// pixel), on the grid layout and on a shuffled mesh, for a field that is not
// linear (random vertex values) and a pixel size that is not the cell size.
TEST(SampleGrid, SamplesAreEvaluateWorldBitForBit) {
  const Mesh grid = makePlaneGrid(64, 48, 16, 12);
  std::vector<Eigen::Vector3i> tris = grid.faces();
  std::mt19937 rng(7);
  std::shuffle(tris.begin(), tris.end(), rng);
  const std::shared_ptr<const Mesh> meshes[] = {
      std::make_shared<const Mesh>(makePlaneGrid(64, 48, 16, 12)),
      std::make_shared<const Mesh>(grid.positions(), tris)};
  std::uniform_real_distribution<double> u(-3.0, 3.0);
  for (const auto& mesh : meshes) {
    VectorField f(mesh);
    for (int v = 0; v < mesh->numVertices(); ++v) f.setValue(v, Vec2(u(rng), u(rng)));
    const int W = 101, H = 77;
    const FieldGrid g = sampleFieldGrid(f, W, H);
    const PlanarLocator loc(*mesh);
    const double sx = 64.0 / W, sy = 48.0 / H;
    int compared = 0;
    for (int j = 0; j < H; ++j)
      for (int i = 0; i < W; ++i) {
        const SurfacePoint p = loc.locate((i + 0.5) * sx, (j + 0.5) * sy);
        ASSERT_GE(p.face, 0);
        const Vec3 w = f.evaluateWorld(p);
        const Eigen::Vector2f e(static_cast<float>(w.x() * (1.0 / sx)),
                                static_cast<float>(w.y() * (1.0 / sy)));
        ASSERT_EQ(g.at(i, j), e) << i << "," << j;
        ++compared;
      }
    EXPECT_EQ(compared, W * H);
  }
}

// Points outside the mesh (a single triangle over half its bounding box) are
// invalid and zero.
TEST(SampleGrid, OutsidePointsAreInvalid) {
  auto mesh =
      std::make_shared<const Mesh>(std::vector<Vec3>{Vec3(0, 0, 0), Vec3(0, 10, 0), Vec3(10, 0, 0)},
                                   std::vector<Eigen::Vector3i>{Eigen::Vector3i(0, 1, 2)});
  const VectorField f = linearField(mesh, kA, kB);
  const FieldGrid g = sampleFieldGrid(f, 10, 10);
  for (int j = 0; j < 10; ++j)
    for (int i = 0; i < 10; ++i) {
      const bool inside = i + j <= 9;  // centres with i + j = 9 lie on the hypotenuse
      EXPECT_EQ(g.valid[j * 10 + i] != 0, inside) << i << "," << j;
      if (!inside) {
        EXPECT_EQ(g.at(i, j), Eigen::Vector2f::Zero());
      }
    }
  EXPECT_THROW(sampleFieldGrid(f, 0, 10), InvalidInputError);
}

}  // namespace
}  // namespace vfd
