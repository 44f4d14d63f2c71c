// Cancelling a texture synthesis through SynthesisOptions::cancel: nothing is
// returned, the search stops at the next pixel (planar) or vertex (surface),
// and a flag that is never set changes no byte.
#include <gtest/gtest.h>

#include <memory>
#include <string>
#include <vector>

#include "cancel_probe.hpp"
#include "texsynth_test_util.hpp"
#include "vfd/core/mesh/generators.hpp"
#include "vfd/core/utilities/errors.hpp"
#include "vfd/texsynth/planar_synthesis.hpp"
#include "vfd/texsynth/stripe_exemplar.hpp"
#include "vfd/texsynth/surface_synthesis.hpp"

namespace vfd::test {
namespace {

using texsynth::PlanarSynthesisOptions;
using texsynth::SurfaceSynthesisOptions;

// CPU time allowed after the request, as a share of the whole synthesis: the
// rest of the pass's sub-passes with no pixel searched (a colour refresh
// each), or the rest of the level with no vertex searched.
constexpr double kSynthesisCancelShare = 0.1;

TEST(SynthesisCancel, PlanarStopsAtTheNextPixel) {
  const Image ex = texsynth::stripeExemplar({64, 64, 16, 0.5});
  const FieldGrid field = centerField(96, 96, 45, 50);
  PlanarSynthesisOptions o;
  o.threads = 1;
  o.seed = 3;
  texsynth::PlanarSynthesis whole;
  const double wholeMs = cpuMillisecondsOf([&] { whole = synthesizePlanar(ex, field, o); });

  CancelFlag never{false};
  PlanarSynthesisOptions same = o;
  same.threads = 2;
  same.cancel = &never;
  EXPECT_EQ(synthesizePlanar(ex, field, same).image.pixels, whole.image.pixels);

  CancelProbe probe;
  PlanarSynthesisOptions c = o;
  c.progress = probe.callback();
  c.cancel = &probe.flag;
  try {
    (void)synthesizePlanar(ex, field, c);
    FAIL() << "no CancelledError";
  } catch (const CancelledError& e) {
    EXPECT_STREQ(e.what(), "texsynth: cancelled");
  }
  EXPECT_EQ(probe.reports_after, 0);
  EXPECT_LT(probe.cpuSinceCancel(), kSynthesisCancelShare * wholeMs)
      << "whole " << wholeMs << " ms";
  RecordProperty("cpu_ms_whole", std::to_string(wholeMs));
  RecordProperty("cpu_ms_after_cancel", std::to_string(probe.cpuSinceCancel()));
}

TEST(SynthesisCancel, SurfaceStopsAtTheNextVertex) {
  auto m = std::make_shared<const Mesh>(makePlaneGrid(48, 48, 24, 24));
  std::vector<Vec2> values(m->numVertices());
  for (int v = 0; v < m->numVertices(); ++v) values[v] = m->vertexFrame(v).toLocal(Vec3(1, 0.3, 0));
  const VectorField field(m, values);
  const Image ex = texsynth::stripeExemplar({64, 64, 8, 0.5});
  SurfaceSynthesisOptions o;
  o.levels = 2;
  o.points = 1200;
  o.threads = 1;
  texsynth::SurfaceSynthesis whole;
  const double wholeMs = cpuMillisecondsOf([&] { whole = synthesizeSurface(ex, field, o); });

  CancelFlag never{false};
  SurfaceSynthesisOptions same = o;
  same.threads = 2;
  same.cancel = &never;
  EXPECT_EQ(synthesizeSurface(ex, field, same).colors, whole.colors);

  CancelProbe probe;
  SurfaceSynthesisOptions c = o;
  c.progress = probe.callback();
  c.cancel = &probe.flag;
  EXPECT_THROW((void)synthesizeSurface(ex, field, c), CancelledError);
  EXPECT_EQ(probe.reports_after, 0);
  EXPECT_LT(probe.cpuSinceCancel(), kSynthesisCancelShare * wholeMs)
      << "whole " << wholeMs << " ms";
  RecordProperty("cpu_ms_whole", std::to_string(wholeMs));
  RecordProperty("cpu_ms_after_cancel", std::to_string(probe.cpuSinceCancel()));
}

}  // namespace
}  // namespace vfd::test
