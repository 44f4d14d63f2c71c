// The texture scale the elements set (texsynth/texture_scale.hpp) and the
// synthesis following it (issue 13, item 1): the element scale's values, and
// measured stripe periods that differ by the scale's factor between two
// regions (and are equal without a scale), on the plane and on a plane mesh.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <memory>
#include <utility>
#include <vector>

#include "texsynth_test_util.hpp"
#include "vfd/core/document/design_field.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/images/image_io.hpp"
#include "vfd/texsynth/planar_synthesis.hpp"
#include "vfd/texsynth/stripe_exemplar.hpp"
#include "vfd/texsynth/surface_synthesis.hpp"
#include "vfd/texsynth/texture_scale.hpp"

namespace vfd::test {
namespace {

using namespace vfd::texsynth;

/// Two elements on a 256 x 128 plane at (64, 64) and (192, 64).
Design twoElementPlane(ElementType type, double a, double b, double decay) {
  Design d;
  d.domain.kind = Domain::Kind::Plane;
  d.domain.size = Vec2(256, 128);
  d.decay = decay;
  for (int k = 0; k < 2; ++k) {
    Element e;
    e.type = type;
    e.at = Vec3(k == 0 ? 64 : 192, 64, 0);
    if (type == ElementType::Regular)
      e.vector = Vec3(k == 0 ? a : b, 0, 0);
    else
      e.strength = k == 0 ? a : b;
    d.elements.push_back(e);
  }
  return d;
}

TEST(ElementScale, WeightedMeanOfTheElementsRelativeToTheirGeometricMean) {
  const DesignedField f = buildDesignField(twoElementPlane(ElementType::Regular, 1, 2, 1e-3));
  const std::vector<float> s = planarElementScale(f, 256, 128);
  ASSERT_EQ(s.size(), 256u * 128u);
  // At each element the other's weight is exp(-1e-3 * 128^2) = 8e-8.
  EXPECT_NEAR(s[64 * 256 + 64], 1 / std::sqrt(2.0), 1e-4);
  EXPECT_NEAR(s[64 * 256 + 192], std::sqrt(2.0), 1e-4);
  // Pixel 127's centre is 63.5 from the first element, 64.5 from the second:
  // weights 1 and exp(-0.128).
  const double w2 = std::exp(-1e-3 * (64.5 * 64.5 - 63.5 * 63.5));
  EXPECT_NEAR(s[64 * 256 + 127], (1 + 2 * w2) / (1 + w2) / std::sqrt(2.0), 1e-5);
  EXPECT_NEAR(s[64 * 256 + 128], (w2 + 2) / (1 + w2) / std::sqrt(2.0), 1e-5);
  // Singular elements: the strength k (sqrt |det| of k I).
  const DesignedField g = buildDesignField(twoElementPlane(ElementType::Source, 1, 4, 1e-3));
  const std::vector<float> t = planarElementScale(g, 256, 128);
  EXPECT_NEAR(t[64 * 256 + 64], 0.5, 1e-4);
  EXPECT_NEAR(t[64 * 256 + 192], 2.0, 1e-4);
  // Equal magnitudes: 1 everywhere; the clamp holds wide ratios.
  const DesignedField e = buildDesignField(twoElementPlane(ElementType::Saddle, 3, 3, 1e-3));
  for (float v : planarElementScale(e, 64, 32)) ASSERT_NEAR(v, 1.0f, 1e-6f);
  const DesignedField w = buildDesignField(twoElementPlane(ElementType::Regular, 1, 100, 1e-3));
  const std::vector<float> c = planarElementScale(w, 256, 128);
  EXPECT_FLOAT_EQ(c[64 * 256 + 64], 0.5f);
  EXPECT_FLOAT_EQ(c[64 * 256 + 192], 2.0f);
  TextureScaleOptions bad;
  bad.min_scale = 0;
  EXPECT_THROW(planarElementScale(f, 8, 8, bad), InvalidInputError);
  EXPECT_THROW(planarElementScale(f, 0, 8), InvalidInputError);
}

TEST(ElementScale, OnAMeshUsesGeodesicDecayWeights) {
  // A plane mesh domain (the mesh builder): the geodesic distance is the
  // Euclidean one, so the values match the planar case.
  Design d = twoElementPlane(ElementType::Regular, 1, 2, 1e-3);
  d.domain.kind = Domain::Kind::Mesh;
  auto m = std::make_shared<const Mesh>(makePlaneGrid(256, 128, 64, 32));
  const DesignedField f = buildMeshDesignField(d, m);
  const std::vector<double> s = meshElementScale(d, f);
  ASSERT_EQ(s.size(), static_cast<size_t>(m->numVertices()));
  for (int v = 0; v < m->numVertices(); ++v) {
    const Vec3& p = m->position(v);
    if (p.x() < 96) {
      ASSERT_NEAR(s[v], 1 / std::sqrt(2.0), 2e-3) << p.transpose();
    } else if (p.x() > 160) {
      ASSERT_NEAR(s[v], std::sqrt(2.0), 2e-3) << p.transpose();
    }
  }
  EXPECT_THROW(meshElementScale(twoElementPlane(ElementType::Regular, 1, 2, 1e-3), f),
               InvalidInputError);
}

/// Scale a on the left half, b on the right, of a w x h grid.
std::vector<float> halves(int w, int h, float a, float b) {
  std::vector<float> s(static_cast<size_t>(w) * h);
  for (int y = 0; y < h; ++y)
    for (int x = 0; x < w; ++x) s[static_cast<size_t>(y) * w + x] = x < w / 2 ? a : b;
  return s;
}

TEST(PlanarSynthesis, StripePeriodFollowsTheTextureScale) {
  // Period 16 stripes along a horizontal field; scale 0.75 on the left and
  // 1.5 on the right: periods 12 and 24.
  const Image ex = stripeExemplar({64, 64, 16, 0.5});
  const int w = 256, h = 192;
  PlanarSynthesisOptions o;
  o.seed = 4;
  o.scale = halves(w, h, 0.75f, 1.5f);
  // The period of each half, 16 px clear of the midline where the scale steps.
  auto halfPeriods = [&](const Image& image) {
    return std::pair{stripePeriod(image, 8, w / 2 - 16, 4, h - 4),
                     stripePeriod(image, w / 2 + 16, w - 8, 4, h - 4)};
  };
  const PlanarSynthesis r = synthesizePlanar(ex, uniformField(w, h, 0), o);
  const auto [left, right] = halfPeriods(r.image);
  std::printf("scaled periods: left %.2f right %.2f (expected 12, 24)\n", left, right);
  EXPECT_NEAR(left, 12.0, 1.2);
  EXPECT_NEAR(right, 24.0, 2.4);
  EXPECT_NEAR(right / left, 2.0, 0.2);
  // Off: both halves keep the exemplar's period.
  o.scale.clear();
  const PlanarSynthesis u = synthesizePlanar(ex, uniformField(w, h, 0), o);
  const auto [l0, r0] = halfPeriods(u.image);
  std::printf("unscaled periods: left %.2f right %.2f (expected 16, 16)\n", l0, r0);
  EXPECT_NEAR(l0, 16.0, 1.6);
  EXPECT_NEAR(r0, 16.0, 1.6);
  if (std::getenv("VFD_TEXSYNTH_DUMP")) {
    writeImage("/tmp/texsynth_scale_planar.png", r.image);
    writeImage("/tmp/texsynth_scale_planar_off.png", u.image);
  }
  // The same for any thread count; a scale of the wrong size is refused.
  o.scale = halves(w, h, 0.75f, 1.5f);
  o.threads = 1;
  const PlanarSynthesis one = synthesizePlanar(ex, uniformField(w, h, 0), o);
  o.threads = 3;
  EXPECT_EQ(one.coords, synthesizePlanar(ex, uniformField(w, h, 0), o).coords);
  EXPECT_EQ(one.coords, r.coords);
  o.scale.pop_back();
  EXPECT_THROW(synthesizePlanar(ex, uniformField(w, h, 0), o), InvalidInputError);
}

TEST(SurfaceSynthesis, StripePeriodFollowsTheTextureScale) {
  // A 192 x 144 plane mesh (spacing 1 at the finest level), a horizontal
  // field, scale 0.75 / 1.5 on the left / right half: periods 12 and 24.
  auto m = std::make_shared<const Mesh>(makePlaneGrid(192, 144, 96, 72));
  std::vector<Vec2> vals(m->numVertices());
  for (int v = 0; v < m->numVertices(); ++v) vals[v] = m->vertexFrame(v).toLocal(Vec3(1, 0, 0));
  const VectorField f(m, vals);
  std::vector<double> scale(m->numVertices());
  for (int v = 0; v < m->numVertices(); ++v) scale[v] = m->position(v).x() < 96 ? 0.75 : 1.5;
  SurfaceSynthesisOptions o;
  o.levels = 2;
  o.points = 27000;
  o.seed = 2;
  const Image ex = stripeExemplar({64, 64, 16, 0.5});
  auto picture = [&](const SurfaceSynthesis& r) {
    Image img(193, 145, 1);
    for (int v = 0; v < r.mesh->numVertices(); ++v) {
      const Vec3& p = r.mesh->position(v);
      img.pixels[std::lround(p.y()) * 193 + std::lround(p.x())] = r.colors[v];
    }
    return img;
  };
  o.scale = scale;
  const SurfaceSynthesis r = synthesizeSurface(ex, f, o);
  ASSERT_EQ(r.mesh->numVertices(), 193 * 145);
  const Image on = picture(r);
  o.scale.clear();
  const Image off = picture(synthesizeSurface(ex, f, o));
  if (std::getenv("VFD_TEXSYNTH_DUMP")) {
    writeImage("/tmp/texsynth_scale_surface.png", on);
    writeImage("/tmp/texsynth_scale_surface_off.png", off);
  }
  const double left = stripePeriod(on, 8, 80, 2, 143), right = stripePeriod(on, 112, 185, 2, 143);
  const double l0 = stripePeriod(off, 8, 80, 2, 143), r0 = stripePeriod(off, 112, 185, 2, 143);
  std::printf("surface periods: scaled %.2f / %.2f (12, 24), unscaled %.2f / %.2f (16, 16)\n", left,
              right, l0, r0);
  // The surface mode's period is noisier than the planar one's (unscaled,
  // seeds 1, 2, 3, 5 gave 16.1, 15.8, 20.8 and 13.3 for the exemplar's 16;
  // scaled, ratios 1.77, 1.68, 2.00, 1.80), so the factor is asserted within
  // 20 %, each scaled period within 15 %, and the unscaled halves equal.
  EXPECT_NEAR(right / left, 2.0, 0.4);
  EXPECT_NEAR(left, 12.0, 1.8);
  EXPECT_NEAR(right, 24.0, 3.6);
  EXPECT_NEAR(r0 / l0, 1.0, 0.1);
  std::vector<double> wrong(3, 1.0);
  o.scale = wrong;
  EXPECT_THROW(synthesizeSurface(ex, f, o), InvalidInputError);
}

}  // namespace
}  // namespace vfd::test
