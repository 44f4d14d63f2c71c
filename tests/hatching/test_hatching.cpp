// Hatching (hatching.hpp): streaks follow the projected field (structure
// tensor), nothing is drawn off the surface, streaks do not cross a
// silhouette, tone rises with 1 - N.L, the presets and cross-hatching look
// as named, and the same seed gives the same bytes for any thread count.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <memory>
#include <numbers>
#include <vector>

#include "hatching/hatch_test_util.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/hatching/feature_lines.hpp"
#include "vfd/hatching/hatching.hpp"
#include "vfd/hatching/paper_grain.hpp"
#include "vfd/hatching/tone.hpp"

namespace vfd {
namespace {

using test::lineAngle;
using test::luminance;
using test::orientationError;
using test::structureTensor;
using test::tangentField;

constexpr double kDeg = std::numbers::pi / 180;

HatchOptions small(int w, int h) {
  HatchOptions o;
  o.width = w;
  o.height = h;
  o.threads = 1;
  return o;
}

/// Measured streak angle on a head-on plane with a uniform field at `angle`
/// (world, radians from +x towards +y).
double planeStreakAngle(double angle, double* coherence = nullptr) {
  auto plane = std::make_shared<const Mesh>(makePlaneGrid(2.0, 2.0, 16, 16));
  const VectorField field = tangentField(
      plane, [&](const Vec3&) -> Vec3 { return Vec3(std::cos(angle), std::sin(angle), 0.0); });
  HatchOptions o = small(256, 256);
  o.style.tone = {0.5, 0.5, 1.0};  // mid tone everywhere: dense strokes
  Hatcher h(field, o);
  const Image img = h.still();
  const GBuffer& g = h.gbuffer();
  const std::vector<double> lum = luminance(img);
  // Interior pixels only (away from the outline drawn along the edge).
  const auto t = structureTensor(lum, 256, 256, [&](int x, int y) {
    for (int dy = -6; dy <= 6; dy += 6)
      for (int dx = -6; dx <= 6; dx += 6) {
        const int qx = std::clamp(x + dx, 0, 255), qy = std::clamp(y + dy, 0, 255);
        if (g.face[qy * 256 + qx] < 0) return false;
      }
    return true;
  });
  if (coherence) *coherence = t.coherence();
  return t.streakAngle();
}

// Head-on, world angle a shows as screen angle -a (the image's y is down).
TEST(Hatching, PlaneStreaksFollowTheFieldAndTurnWithIt) {
  for (double a : {0.0, 30 * kDeg, 75 * kDeg, 120 * kDeg}) {
    double coherence = 0;
    const double measured = planeStreakAngle(a, &coherence);
    const double expected = lineAngle(Vec2(std::cos(a), -std::sin(a)));
    EXPECT_LT(orientationError(measured, expected), 5 * kDeg)
        << a / kDeg << " measured " << measured / kDeg << " expected " << expected / kDeg;
    EXPECT_GT(coherence, 0.3) << a / kDeg;
    const double turned = planeStreakAngle(a + 0.5 * std::numbers::pi);
    EXPECT_LT(orientationError(turned, lineAngle(Vec2(std::sin(a), std::cos(a)))), 5 * kDeg);
    // Rotating the field by pi/2 rotates the measured orientation by pi/2.
    EXPECT_NEAR(orientationError(turned, measured), 0.5 * std::numbers::pi, 5 * kDeg);
  }
}

// On a sphere with a swirl about a tilted axis, the streak orientation of
// each pixel with visible streaks (structure tensor over a 9 x 9 window)
// matches the projected field: median error under 10 degrees.
TEST(Hatching, CurvedMeshStreaksFollowTheProjectedField) {
  auto sphere = std::make_shared<const Mesh>(makeIcosphere(1.0, 4));
  const Vec3 axis = Vec3(0.3, 1.0, 0.2).normalized();
  const VectorField field = tangentField(
      sphere, [&](const Vec3& p) -> Vec3 { return axis.cross(p) + 0.3 * p.cross(Vec3::UnitZ()); });
  HatchOptions o = small(320, 320);
  o.style.tone = {0.35, 0.8, 1.0};
  Hatcher h(field, o);
  const Image img = h.still();
  const GBuffer& g = h.gbuffer();
  const std::vector<double> lum = luminance(img);
  const int W = 320, H = 320;
  std::vector<double> errors;
  for (int y = 8; y < H - 8; y += 3)
    for (int x = 8; x < W - 8; x += 3) {
      const int k = y * W + x;
      if (g.face[k] < 0 || g.field[k].norm() < 1e-9) continue;
      bool interior = true;
      for (int dy = -6; dy <= 6 && interior; ++dy)
        for (int dx = -6; dx <= 6 && interior; ++dx) interior = g.face[k + dy * W + dx] >= 0;
      if (!interior) continue;
      const auto t = structureTensor(lum, W, H, [&](int qx, int qy) {
        return std::abs(qx - x) <= 4 && std::abs(qy - y) <= 4;
      });
      if (t.xx + t.yy < 1e-4 || t.coherence() < 0.3) continue;  // no visible streaks
      errors.push_back(orientationError(t.streakAngle(), lineAngle(g.field[k])));
    }
  ASSERT_GT(errors.size(), 1500u);
  std::nth_element(errors.begin(), errors.begin() + errors.size() / 2, errors.end());
  EXPECT_LT(errors[errors.size() / 2], 10 * kDeg);
}

// Off the surface every pixel is exactly the paper colour (for each preset),
// and a covered pixel is never darker than the medium.
TEST(Hatching, BackgroundIsExactlyPaper) {
  auto sphere = std::make_shared<const Mesh>(makeIcosphere(1.0, 3));
  const VectorField field =
      tangentField(sphere, [](const Vec3& p) -> Vec3 { return Vec3::UnitY().cross(p); });
  for (HatchPreset preset : {HatchPreset::Pencil, HatchPreset::Ink, HatchPreset::Charcoal}) {
    HatchOptions o = small(200, 160);
    o.style = hatchStyle(preset);
    o.cross = true;
    Hatcher h(field, o);
    const Image img = h.still();
    const GBuffer& g = h.gbuffer();
    int background = 0, inked = 0;
    for (size_t k = 0; k < g.face.size(); ++k) {
      const float* px = &img.pixels[k * 3];
      if (g.face[k] < 0) {
        ASSERT_EQ(px[0], o.style.paper.r);
        ASSERT_EQ(px[1], o.style.paper.g);
        ASSERT_EQ(px[2], o.style.paper.b);
        ++background;
      } else {
        EXPECT_GE(px[0], std::min(o.style.medium.r, o.style.paper.r) - 1e-6f);
        inked += px[0] < o.style.paper.r - 0.05f;
      }
    }
    EXPECT_GT(background, 10000) << toString(preset);
    EXPECT_GT(inked, 1000) << toString(preset);
  }
}

/// A unit sphere in front of a plane at z = -1.5, head-on, the plane's field
/// pointing along +x (into and out of the sphere's outline).
struct Occlusion {
  std::shared_ptr<const Mesh> mesh;
  int plane_faces = 0, plane_vertices = 0;
  Occlusion() {
    const Mesh plane = test::translated(makePlaneGrid(6.0, 6.0, 24, 24), Vec3(-3, -3, -1.5));
    plane_faces = plane.numFaces();
    plane_vertices = plane.numVertices();
    mesh = std::make_shared<const Mesh>(test::joined(plane, makeIcosphere(1.0, 4)));
  }
  /// The plane flows along +x; the sphere swirls about `axis`.
  VectorField field(const Vec3& axis, const Vec3& plane_flow) const {
    return tangentField(mesh, [&](const Vec3& p) -> Vec3 {
      return p.z() < -1.4 ? plane_flow : Vec3(axis.cross(p));
    });
  }
};

// Streaks do not cross the sphere's silhouette: in a band of 10 pixels either
// side of it, the texture of each surface is bit-for-bit the same whatever the
// other surface's field is.
TEST(Hatching, NoStreaksCrossTheSilhouette) {
  const Occlusion scene;
  HatchOptions o = small(220, 220);
  o.steps = 48;
  auto textureOf = [&](const VectorField& f) {
    Hatcher h(f, o);
    h.still();
    return std::make_pair(h.texture(), h.gbuffer());
  };
  // Not a structured binding: clang 14 (the style check's parser) cannot capture one in a lambda.
  const auto base_and_gbuffer = textureOf(scene.field(Vec3::UnitY(), Vec3::UnitX()));
  const auto& base = base_and_gbuffer.first;
  const auto& g = base_and_gbuffer.second;
  const auto other_sphere = textureOf(scene.field(Vec3::UnitX(), Vec3::UnitX())).first;
  const auto other_plane = textureOf(scene.field(Vec3::UnitY(), Vec3(1, 1, 0))).first;
  auto onSphere = [&](int k) { return g.face[k] >= scene.plane_faces; };
  // Distance (in pixels, up to 10) to the nearest pixel of the other surface.
  int plane_band = 0, sphere_band = 0, plane_changed_far = 0;
  for (int y = 10; y < 210; ++y)
    for (int x = 10; x < 210; ++x) {
      const int k = y * 220 + x;
      if (g.face[k] < 0) continue;
      bool near_other = false;
      for (int dy = -10; dy <= 10 && !near_other; ++dy)
        for (int dx = -10; dx <= 10 && !near_other; ++dx) {
          const int q = k + dy * 220 + dx;
          near_other = g.face[q] >= 0 && onSphere(q) != onSphere(k);
        }
      if (onSphere(k)) {
        ASSERT_EQ(base[k], other_plane[k]) << "sphere pixel " << x << "," << y;
        sphere_band += near_other;
      } else {
        ASSERT_EQ(base[k], other_sphere[k]) << "plane pixel " << x << "," << y;
        plane_band += near_other;
        plane_changed_far += base[k] != other_plane[k];
      }
    }
  EXPECT_GT(plane_band, 1000);
  EXPECT_GT(sphere_band, 1000);
  EXPECT_GT(plane_changed_far, 10000);  // the plane's own field does change its streaks
}

// Mean darkness rises monotonically with 1 - N.L over bins of pixels.
TEST(Hatching, ToneRisesWithUnlitAmount) {
  auto sphere = std::make_shared<const Mesh>(makeIcosphere(1.0, 4));
  const VectorField field = tangentField(sphere, [](const Vec3& p) -> Vec3 {
    return Vec3::UnitY().cross(p) + 0.2 * p.cross(Vec3::UnitX());
  });
  for (HatchPreset preset : {HatchPreset::Pencil, HatchPreset::Ink, HatchPreset::Charcoal}) {
    HatchOptions o = small(320, 320);
    o.style = hatchStyle(preset);
    Hatcher h(field, o);
    const Image img = h.still();
    const std::vector<double> lum = luminance(img);
    const GBuffer& g = h.gbuffer();
    const double paper =
        0.2126 * o.style.paper.r + 0.7152 * o.style.paper.g + 0.0722 * o.style.paper.b;
    const int kBins = 8;
    std::vector<double> sum(kBins, 0);
    std::vector<int> count(kBins, 0);
    for (size_t k = 0; k < g.face.size(); ++k) {
      if (g.face[k] < 0) continue;
      const int b = std::min(kBins - 1, static_cast<int>(h.unlit()[k] / 2.0 * kBins));
      sum[b] += paper - lum[k];
      ++count[b];
    }
    double previous = -1;
    int bins = 0;
    for (int b = 0; b < kBins; ++b) {
      if (count[b] < 300) continue;
      const double mean = sum[b] / count[b];
      EXPECT_GT(mean, previous + 0.005) << toString(preset) << " bin " << b;
      previous = mean;
      ++bins;
    }
    EXPECT_GE(bins, 4) << toString(preset);
  }
}

// Same seed, same bytes, for 1, 2 and 3 threads; another seed, other strokes.
TEST(Hatching, SameSeedSameBytesForAnyThreads) {
  auto sphere = std::make_shared<const Mesh>(makeIcosphere(1.0, 3));
  const VectorField field =
      tangentField(sphere, [](const Vec3& p) -> Vec3 { return Vec3::UnitY().cross(p); });
  HatchOptions o = small(150, 130);
  o.cross = true;
  const Image a = hatch(field, o);
  for (int threads : {2, 3}) {
    o.threads = threads;
    EXPECT_EQ(hatch(field, o).pixels, a.pixels) << threads;
  }
  o.seed = 2;
  EXPECT_NE(hatch(field, o).pixels, a.pixels);
}

// The preparation's parts run in parallel and grain is made only where
// graphite can land: the same values as the serial, whole-picture versions.
TEST(Hatching, PreparationIsTheSameForAnyThreads) {
  auto sphere = std::make_shared<const Mesh>(makeIcosphere(1.0, 3));
  const GBuffer g = rasterize(*sphere, makeCamera(*sphere, 170, 150), 1);
  PaperGrainOptions grain;
  grain.seed = 9;
  const std::vector<float> whole = paperGrain(g.width, g.height, grain);
  FeatureLineOptions lines;
  lines.radius = 1.5;
  const std::vector<float> lines1 = featureLines(g, lines);
  const std::vector<float> unlit1 = unlitAmount(*sphere, makeCamera(*sphere, 170, 150), g, 1);
  int covered = 0, on_lines = 0;
  for (int threads : {1, 2, 3}) {
    grain.threads = threads;
    lines.threads = threads;
    const std::vector<float> on = paperGrain(g, grain);
    for (size_t k = 0; k < on.size(); ++k) {
      ASSERT_EQ(on[k], g.face[k] >= 0 ? whole[k] : 0.0f) << k;
      covered += g.face[k] >= 0;
    }
    EXPECT_EQ(paperGrain(g.width, g.height, grain), whole);
    const std::vector<float> l = featureLines(g, lines);
    EXPECT_EQ(l, lines1);
    for (float v : l) on_lines += v > 0;
    EXPECT_EQ(unlitAmount(*sphere, makeCamera(*sphere, 170, 150), g, threads), unlit1);
  }
  EXPECT_GT(covered, 3 * 5000);
  EXPECT_GT(on_lines, 3 * 300);  // the outline, about two pixels wide
}

/// Share of covered pixels whose darkness is between 15% and 85% of the medium.
double midtoneShare(const Image& img, const GBuffer& g, const HatchStyle& s) {
  int mid = 0, covered = 0;
  for (size_t k = 0; k < g.face.size(); ++k) {
    if (g.face[k] < 0) continue;
    ++covered;
    const double d = (s.paper.r - img.pixels[k * 3]) / (s.paper.r - s.medium.r);
    mid += d > 0.15 && d < 0.85;
  }
  return double(mid) / covered;
}

// Ink is hard-edged black on white; pencil is soft grey graphite; charcoal is
// darker and broader than pencil at the same tone; --cross lays a second
// orientation over the darkest tones only.
TEST(Hatching, PresetsAndCrossHatchingLookAsNamed) {
  auto sphere = std::make_shared<const Mesh>(makeIcosphere(1.0, 4));
  const VectorField field =
      tangentField(sphere, [](const Vec3& p) -> Vec3 { return Vec3::UnitY().cross(p); });
  HatchOptions o = small(256, 256);
  Hatcher pencil(field, o);
  const Image p = pencil.still();
  o.style = hatchStyle(HatchPreset::Ink);
  Hatcher ink(field, o);
  const Image i = ink.still();
  o.style = hatchStyle(HatchPreset::Charcoal);
  Hatcher charcoal(field, o);
  const Image c = charcoal.still();
  const GBuffer& g = pencil.gbuffer();
  EXPECT_LT(midtoneShare(i, g, hatchStyle(HatchPreset::Ink)), 0.12);
  EXPECT_GT(midtoneShare(p, g, hatchStyle(HatchPreset::Pencil)), 0.2);
  EXPECT_EQ(hatchStyle(HatchPreset::Ink).paper.r, 1.0f);
  EXPECT_LT(hatchStyle(HatchPreset::Ink).medium.r, 0.1f);
  EXPECT_GT(hatchStyle(HatchPreset::Pencil).medium.r, 0.2f);  // graphite grey, not black
  double mean_p = 0, mean_c = 0;
  for (size_t k = 0; k < g.face.size(); ++k)
    if (g.face[k] >= 0) {
      mean_p += p.pixels[k * 3];
      mean_c += c.pixels[k * 3];
    }
  EXPECT_LT(mean_c, mean_p);

  // Cross-hatching on a plane in a dark tone: the streaks lose their single
  // orientation; in a light tone nothing changes.
  auto plane = std::make_shared<const Mesh>(makePlaneGrid(2.0, 2.0, 16, 16));
  const VectorField flow = tangentField(plane, [](const Vec3&) -> Vec3 { return Vec3(1, 0.3, 0); });
  auto coherence = [&](double tone, bool cross, Image* out) {
    HatchOptions q = small(200, 200);
    q.style.tone = {tone, tone, 1.0};
    q.cross = cross;
    Hatcher h(flow, q);
    *out = h.still();
    const std::vector<double> lum = luminance(*out);
    return structureTensor(lum, 200, 200,
                           [](int x, int y) { return x > 40 && x < 160 && y > 40 && y < 160; })
        .coherence();
  };
  Image dark_single, dark_cross, light_single, light_cross;
  const double single = coherence(0.85, false, &dark_single);
  const double crossed = coherence(0.85, true, &dark_cross);
  EXPECT_GT(single, 0.4);
  EXPECT_LT(crossed, 0.6 * single);
  coherence(0.3, false, &light_single);
  coherence(0.3, true, &light_cross);
  EXPECT_EQ(light_single.pixels, light_cross.pixels);
}

TEST(Hatching, RejectsBadOptions) {
  auto sphere = std::make_shared<const Mesh>(makeIcosphere(1.0, 2));
  const VectorField field(sphere);
  HatchOptions o = small(0, 5);
  EXPECT_THROW(Hatcher(field, o), InvalidInputError);
  o = small(10, 10);
  o.steps = -1;
  EXPECT_THROW(Hatcher(field, o), InvalidInputError);
  o = small(10, 10);
  o.camera.elevation = 2.0;
  EXPECT_THROW(Hatcher(field, o), InvalidInputError);
}

}  // namespace
}  // namespace vfd
